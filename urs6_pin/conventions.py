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

Twists and wrenches  (Pinocchio's order: linear first, then angular)
    twist ``xdot = [pdot, omega]`` (6,): ``pdot`` the velocity of point P and
    ``omega`` the angular velocity of the platform, both expressed in the base
    frame (Pinocchio's LOCAL_WORLD_ALIGNED twist of the platform frame).

    wrench ``f = [force, moment]`` (6,): the force applied *by the platform on
    its environment* and the moment of that force about P, both in base-frame
    axes.  With this order the virtual power is ``xdot @ f``.

    twist acceleration ``xddot = [pddot, omegadot]``: the plain time
    derivatives of the two base-frame vectors above.

    The paper (Landure & Gosselin) orders its eq. 22 twist as [omega, pdot];
    every matrix of this package uses the order above instead, i.e. the
    paper's J with its two column blocks swapped.

Joints
    ``theta`` (6,): the actuated joint angles, leg i = 0..5 (the paper's
    legs 1..6), zero at the design's ``b0`` (home) configuration, positive
    counter-clockwise about the motor axis ``u_i``.

Quaternions
    ``[x, y, z, w]`` as in Pinocchio's free-flyer configuration and
    ``pinocchio.Quaternion.coeffs()``; canonical sign ``w >= 0``.

Orientation angles
    Bonev's tilt-and-torsion angles ``(azimuth phi, tilt theta, torsion
    sigma)``: ``R = Rz(phi) Ry(theta) Rz(sigma - phi)``, measured relative to
    the home orientation of the platform (``R_home^T R``).
"""

TWIST_ORDER = ("vx", "vy", "vz", "wx", "wy", "wz")
WRENCH_ORDER = ("fx", "fy", "fz", "mx", "my", "mz")
QUATERNION_ORDER = ("x", "y", "z", "w")
N_LEGS = 6
LINEAR = slice(0, 3)
ANGULAR = slice(3, 6)
