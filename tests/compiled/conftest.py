"""Shared fixtures of the compiled-backend tests."""

import os

import pytest

from gidsym.compiled import cache as c_cache


@pytest.fixture(scope="module")
def private_cache(tmp_path_factory):
    """Build into a fresh cache: the test compiles, it does not reuse a user's libraries (a
    module uses it with ``pytest.mark.usefixtures("private_cache")``)."""
    old = os.environ.get(c_cache.ENV_CACHE_DIR)
    os.environ[c_cache.ENV_CACHE_DIR] = str(tmp_path_factory.mktemp("gidsym-cache"))
    yield
    if old is None:
        del os.environ[c_cache.ENV_CACHE_DIR]
    else:
        os.environ[c_cache.ENV_CACHE_DIR] = old
