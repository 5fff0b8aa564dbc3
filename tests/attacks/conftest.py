"""Fixtures shared by the attack tests."""

import pytest
import torch

from tests.attacks.helpers import LinearPredictor


@pytest.fixture(scope="module")
def model() -> LinearPredictor:
    """A real torch model of 6 observed and 6 predicted frames at 0.5 s, on one thread."""
    torch.set_num_threads(1)
    return LinearPredictor(6, 6).eval()
