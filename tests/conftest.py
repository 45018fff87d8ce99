import numpy as np
import pytest


@pytest.fixture
def rng():
    return np.random.default_rng(20041)


def pytest_addoption(parser):
    parser.addoption("--update-golden", action="store_true", help="rewrite generated/ instead of diffing it")
