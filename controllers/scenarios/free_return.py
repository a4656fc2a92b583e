"""The RCC's free return after a push: a simulated release whose motion
:func:`urs6_pin.analysis.response.fit_damped_oscillation` turns into a natural
frequency and a damping ratio, to compare with
:func:`controllers.rcc.linearised_mode` (offline, not in the 1 kHz loop).
"""
from __future__ import annotations

import numpy as np
import pinocchio as pin

from controllers.rcc import RCCController
from urs6_pin.analysis.response import fit_damped_oscillation
from urs6_pin.sim import Simulator

__all__ = ["free_return_mode"]


def free_return_mode(design, compliance, push: float = 2.0, hold_ticks: int = 300,
                     return_ticks: int = 1000) -> tuple[float, float]:
    """``(omega_n rad/s, zeta)`` fitted (:func:`fit_damped_oscillation`) to the
    free return along the base X axis of an RCC about ``compliance`` after a
    push of ``push`` N along X at P, held ``hold_ticks`` ticks of 1 ms, then
    released for ``return_ticks``: friction-free simulated plant, no friction
    compensation (the impedance alone), from and towards ``design.home``."""
    sim = Simulator(design, friction=False)
    rcc = RCCController(design, target=design.home, compliance=compliance, friction_compensation=False)
    sim.external_wrench = np.array([push, 0.0, 0.0, 0.0, 0.0, 0.0])
    x = []
    for k in range(hold_ticks + return_ticks):
        if k == hold_ticks:
            sim.external_wrench = np.zeros(6)
        rcc.step(sim)
        sim.advance()
        if k >= hold_ticks:
            x.append(pin.log6(design.home.actInv(sim.platform_pose)).vector[0])
    return fit_damped_oscillation(np.arange(len(x)) * sim.dt, x)
