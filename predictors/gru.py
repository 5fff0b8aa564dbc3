"""The GRU state update shared by the models' hand-written recurrent cells."""

from __future__ import annotations

import torch


def gru_update(
    input_gates: torch.Tensor, state_gates: torch.Tensor, h: torch.Tensor
) -> torch.Tensor:
    """One GRU step from already projected gates (Cho et al., 2014).

    Args:
        input_gates: ``(..., 3H)`` input projection, reset/update/new chunks.
        state_gates: ``(..., 3H)`` state projection, same layout.
        h: ``(..., H)`` previous state.

    Returns:
        ``(..., H)`` new state.
    """
    i_r, i_z, i_n = input_gates.chunk(3, dim=-1)
    h_r, h_z, h_n = state_gates.chunk(3, dim=-1)
    reset = torch.sigmoid(i_r + h_r)
    update = torch.sigmoid(i_z + h_z)
    new = torch.tanh(i_n + reset * h_n)
    return (1.0 - update) * new + update * h
