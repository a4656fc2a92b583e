"""Exceptions raised by urs6_pin.  All derive from :class:`Urs6Error`."""


class Urs6Error(Exception):
    """Base class of every error this package raises on purpose."""


class InvalidInput(Urs6Error, ValueError):
    """An argument has the wrong shape, is not finite, or is not a valid pose
    (e.g. a rotation that is not orthonormal)."""


class DesignError(Urs6Error, ValueError):
    """The design file or Design data is malformed or inconsistent.

    ``field`` names the offending entry (e.g. ``"legs[2].u"``)."""

    def __init__(self, field: str, message: str):
        self.field = field
        super().__init__(f"design field '{field}': {message}")


class UnreachablePose(Urs6Error):
    """The inverse kinematic problem has no real solution for some legs.

    Attributes: ``legs`` (indices 0..5 of the failing legs) and
    ``discriminant`` (the eq. 25 value L^2 + M^2 - K^2 of each leg, in m^4,
    negative for the failing ones)."""

    def __init__(self, message: str, legs=(), discriminant=None):
        self.legs = tuple(int(i) for i in legs)
        self.discriminant = discriminant
        super().__init__(message)


class NoConvergence(Urs6Error):
    """An iterative solver (the DKP Newton) did not converge.

    Attributes: ``iterations`` and ``residual`` (max abs of the equations)."""

    def __init__(self, message: str, iterations: int = 0, residual: float = float("nan")):
        self.iterations = iterations
        self.residual = residual
        super().__init__(message)


class SingularConfiguration(Urs6Error):
    """The configuration is (numerically) singular: a K_ii or det J is zero,
    so the requested velocity or force mapping does not exist."""


class SimulationDiverged(Urs6Error):
    """The simulator could not keep a physical state: a non-finite or runaway
    velocity, or a loop closure it could not restore (``cause`` says which;
    ``time`` is the simulated time, s)."""

    def __init__(self, message: str, cause: str = "", time: float = float("nan")):
        self.cause = cause
        self.time = time
        super().__init__(message)


class MotionError(Urs6Error):
    """A guarded joint motion (:func:`urs6_pin.calibration.motion.move_joints`) stopped on a sign of trouble: a
    tracking error, a rate or a current beyond its limit, a motion that did not end in time.  The drives were
    switched off (zero currents) before it was raised.

    Attributes: ``legs`` (indices 0..5 of the motors concerned) and ``time`` (robot time, s)."""

    def __init__(self, message: str, legs=(), time: float = float("nan")):
        self.legs = tuple(int(i) for i in legs)
        self.time = time
        super().__init__(message)


class HomingError(Urs6Error):
    """Homing (:func:`urs6_pin.calibration.homing.home`) refused to start or stopped: the design's path to
    the end stops is not safe, or a crank did not behave as one that reaches its stop (it stopped early,
    moved too fast, left its stop unpowered).  The drives were switched off (zero currents) before it was
    raised.

    Attributes: ``legs`` (indices 0..5 of the motors concerned, empty when it concerns the design) and
    ``time`` (robot time, s; NaN before any motion)."""

    def __init__(self, message: str, legs=(), time: float = float("nan")):
        self.legs = tuple(int(i) for i in legs)
        self.time = time
        super().__init__(message)


class CalibrationError(Urs6Error):
    """The kinematic calibration (:func:`urs6_pin.calibration.calibrate.calibrate`,
    :func:`urs6_pin.calibration.identification.identify`) refused its data or its fit: too few poses seen,
    measurements the model cannot explain (a wrong marker, outliers beyond what it rejects, residuals far above
    the assumed noise), or parameters beyond what a build could be off.  The message names what is wrong and
    the numbers behind it; no design is returned."""
