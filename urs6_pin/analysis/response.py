"""Fits of logged responses: what a step or a release measured, as the
figures a linear model predicts (offline analysis, not in the 1 kHz loop).

Used by the examples and the tests to compare a simulated run with
:func:`controllers.rcc.linearised_mode`
(:func:`controllers.scenarios.free_return.free_return_mode` is that run).
"""
from __future__ import annotations

import math

import numpy as np
from scipy.optimize import least_squares

from urs6_pin.exceptions import InvalidInput

__all__ = ["fit_damped_oscillation", "DAMPED_FREQUENCY_GUESSES"]

DAMPED_FREQUENCY_GUESSES = tuple(np.linspace(20.0, 120.0, 11))
"""rad/s: the starting damped frequencies of :func:`fit_damped_oscillation` (the RCC's modes lie there)."""


def fit_damped_oscillation(t, x, omega_guesses=DAMPED_FREQUENCY_GUESSES) -> tuple[float, float]:
    """``(omega_n rad/s, zeta)`` of ``x(t) = a exp(-s t) cos(w_d t + phi) + c``
    fitted by least squares to samples ``x`` (any unit) at times ``t`` (s),
    ``omega_n = hypot(s, w_d)``, ``zeta = s / omega_n``.  The fit is started
    from each damped frequency in ``omega_guesses`` (rad/s) and the best kept,
    so a free return of a few periods needs no initial guess from the caller.
    Raises ``InvalidInput`` for arrays of different lengths or fewer than 10
    samples."""
    t, x = np.asarray(t, float), np.asarray(x, float)
    if t.shape != x.shape or t.ndim != 1 or len(t) < 10:
        raise InvalidInput(f"fit_damped_oscillation: need t and x of one length >= 10, got {t.shape} and {x.shape}")

    def residual(p):
        a, s, wd, ph, c0 = p
        return a * np.exp(-s * t) * np.cos(wd * t + ph) + c0 - x

    fit = min((least_squares(residual, [x[0], 5.0, w0, 0.0, 0.0]) for w0 in omega_guesses), key=lambda r: r.cost)
    s, wd = fit.x[1], abs(fit.x[2])
    wn = math.hypot(s, wd)
    return wn, s / wn
