"""urs6 controllers: QP-based position, RCC (impedance) and vision-guided control.

Controllers talk to the robot only through the ``Robot`` interface of
``urs6_pin.sim`` (encoder counts in, motor currents out); they arrive with the
dynamics and control issues.

:mod:`controllers.trajectory`: reference trajectories of the platform (pose,
twist and twist acceleration for the feedforward): minimum-jerk moves,
circle, spiral, dwell, sequences, pick-and-place.
"""
from . import trajectory  # noqa: F401  (ctl.trajectory.Circle after `import controllers as ctl`)
