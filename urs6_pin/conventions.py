"""Conventions shared by every module of urs6: units, frames, vector orders.

Units
    SI everywhere: metres, radians, seconds, kilograms, newtons, newton-metres,
    amperes.  Keys of the design file that end in ``_deg`` are the only
    exception; the loader converts them to radians.

Frames
    ``base`` (B): fixed to the base plate of the robot, origin O at the centre
    of the motor circle, z pointing from the base towards the platform.  The
    base itself is carried by a person on a passive arm, so gravity is *not*
    assumed along -z: every function that needs gravity takes it as a vector
    expressed in the base frame.

    ``platform`` (P): fixed to the moving platform, origin at the reference
    point P (the point whose position the pose gives), axes those of the
    platform plate.  At the design's home pose the platform axes are parallel
    to the base axes unless the design file says otherwise.

    A *pose* is the placement of the platform frame in the base frame, given as
    a ``pinocchio.SE3`` (a 4x4 homogeneous matrix is accepted at the edges):
    ``x_B = pose.rotation @ x_P + pose.translation``.

    Poses are handed around as values: ``pin.SE3`` is mutable, so an object
    keeps its own copy of a pose it is given and hands out copies, and
    ``inputs.as_pose`` always returns a new SE3 (the rule, and the one pose
    validator with its tolerance, are in :mod:`urs6_pin.inputs`).

Twists and wrenches  (Pinocchio's order: linear first, then angular)
    twist ``xdot = [pdot, omega]`` (6,): ``pdot`` the velocity of point P and
    ``omega`` the angular velocity of the platform, both expressed in the base
    frame (Pinocchio's LOCAL_WORLD_ALIGNED twist of the platform frame).

    wrench ``w = [force, moment]`` (6,): always a wrench *acting on the
    platform*, the force and its moment about P, both in base-frame axes.
    Who applies it is in the name:

    * ``external_wrench``: the environment on the platform (a person
      pushing it, a contact, a load hanging from it);
    * the *actuation* wrench: the motors on the platform through the legs,
      ``w = J^T K^-1 tau`` (eq. 32), ``tau = K J^-T w`` (eq. 30) for motor
      torques ``tau``.

    In static balance without gravity the two add up to zero, so the
    actuation wrench is also the wrench the platform exerts *on* its
    environment: the paper's ``f`` of eqs. 27-32.  With this order the
    virtual power of a wrench is ``xdot @ w``.

    twist acceleration ``xddot = [pddot, omegadot]``: the plain time
    derivatives of the two base-frame vectors above.

    The paper (Landure & Gosselin) orders its eq. 22 twist as [omega, pdot];
    every matrix of this package uses the order above instead, i.e. the
    paper's J with its two column blocks swapped.

Legs and joints
    Legs are indexed i = 0..5 in arrays; the paper, the URDF frames
    (``leg1`` .. ``leg6``) and every message count them 1..6, and messages
    give both (``leg 3 (index 2)``, :func:`leg_label`).

    ``theta`` (6,): the actuated joint angles, zero at the design's ``b0``
    (home) configuration, positive counter-clockwise about the motor axis
    ``u_i``.  The U joint's second rotation, about the proximal link's own
    axis A_i B_i, is its *spin*; the passive revolute at B_i is the *elbow*.

Quaternions
    ``[x, y, z, w]`` as in Pinocchio's free-flyer configuration and
    ``pinocchio.Quaternion.coeffs()``; canonical sign ``w >= 0``.

Orientation angles
    Bonev's tilt-and-torsion angles ``(azimuth, tilt, torsion)``:
    ``R = Rz(azimuth) Ry(tilt) Rz(torsion - azimuth)``, measured relative to
    the home orientation of the platform (``R_home^T R``).

Gravity
    A vector (3,) in m/s^2, expressed in the base frame, passed explicitly to
    whatever needs it; :data:`STANDARD_GRAVITY` is its magnitude on Earth.
"""

TWIST_ORDER = ("vx", "vy", "vz", "wx", "wy", "wz")
WRENCH_ORDER = ("fx", "fy", "fz", "mx", "my", "mz")
QUATERNION_ORDER = ("x", "y", "z", "w")
N_LEGS = 6
LINEAR = slice(0, 3)
ANGULAR = slice(3, 6)
STANDARD_GRAVITY = 9.80665          # m/s^2
GRAVITY_DOWN = (0.0, 0.0, -STANDARD_GRAVITY)   # base upright: gravity along -z of the base frame


def leg_label(i: int) -> str:
    """How messages name leg index ``i`` (0-based): ``"leg 3 (index 2)"``."""
    return f"leg {int(i) + 1} (index {int(i)})"
