"""The interface controllers talk to: encoder counts in, motor currents out.

The simulator (:class:`urs6_pin.sim.simulator.Simulator`) implements it; a hardware
backend (drives on a fieldbus, encoder counters) can implement the same four
members later.  Encoders are incremental, zeroed at the home pose (theta = 0),
counting ``counts_per_turn`` per revolution of the motor in the positive
theta direction.
"""
from __future__ import annotations

import math
from abc import ABC, abstractmethod

import numpy as np

__all__ = ["Robot", "counts_to_angles", "angles_to_counts"]


def counts_to_angles(counts, counts_per_turn: int) -> np.ndarray:
    """Encoder counts (6,) to motor angles (rad)."""
    return np.asarray(counts, dtype=float) * (2.0 * math.pi / counts_per_turn)


def angles_to_counts(theta, counts_per_turn: int) -> np.ndarray:
    """Motor angles (rad) to the counts an ideal encoder reads (floor)."""
    return np.floor(np.asarray(theta, dtype=float) * (counts_per_turn / (2.0 * math.pi))).astype(np.int64)


class Robot(ABC):
    """A 6-URS robot seen from its controller."""

    #: control period, s
    dt: float
    #: encoder resolution, counts per motor turn
    counts_per_turn: int

    @property
    @abstractmethod
    def time(self) -> float:
        """Robot time, s."""

    @abstractmethod
    def read_encoders(self) -> np.ndarray:
        """Encoder counts (6,) int64 at the current time."""

    @abstractmethod
    def command_currents(self, currents) -> None:
        """Motor current set-points (6,), A, held until the next command.
        Values beyond the drive limits are saturated by the drive and flagged
        in :attr:`saturated`; NaN or a wrong shape raise InvalidInput."""

    @abstractmethod
    def advance(self, dt: float | None = None) -> None:
        """Let time run for dt (default: one control period)."""

    @property
    @abstractmethod
    def saturated(self) -> np.ndarray:
        """(6,) bool: which drives limited the last current command."""
