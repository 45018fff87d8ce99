"""Helpers of the test suite (a package: ``from tests.helpers import DATA``).

``DATA``: the real trials the data tests read. They live beside the project checkout, in
``../shared/data`` (the developers' reference data, not shipped); tests that need a file that is
absent skip, saying which.
"""

from pathlib import Path

DATA = Path(__file__).resolve().parents[2].parent / "shared" / "data"
