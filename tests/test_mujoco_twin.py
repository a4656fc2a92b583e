"""The MuJoCo twin (urs6_pin.description.mjcf) against the Pinocchio closed-loop model.

Two independent engines on the same rigid-body system: any disagreement beyond
MuJoCo's documented softness points at the URDF generator, closed_loop.py or
dynamics.py.  Units SI (m, rad, s, kg, N, Nm); MuJoCo's world frame is the base
frame.  MuJoCo >= 3.7 is required: earlier versions leave the J_dot v term out
of the connect constraints, which changes the accelerations at nonzero speed.
"""
from types import SimpleNamespace

import numpy as np
import pinocchio as pin
import pytest

mujoco = pytest.importorskip("mujoco", minversion="3.7")

import urs6_pin as u  # noqa: E402
from urs6_pin.analysis.workspace import TargetWorkspace  # noqa: E402
from urs6_pin.description.mjcf import StateMap, mjcf_string  # noqa: E402
from urs6_pin.description.urdf import leg_names  # noqa: E402
from urs6_pin.dynamics import MotorDynamics  # noqa: E402
from urs6_pin.dynamics.closed_loop import ClosedLoopModel  # noqa: E402
from urs6_pin.model.kinematics import singularity_measures  # noqa: E402

N_EQ_ROWS = 18          # 6 connect constraints x 3 rows: more rows means a joint limit is active


def make_twin(design, clm, **options):
    # exact: the numbers of the design to the last bit, as ClosedLoopModel's (the file rounds to 12 digits)
    m = mujoco.MjModel.from_xml_string(mjcf_string(design, exact=True, **options))
    return SimpleNamespace(m=m, d=mujoco.MjData(m), map=StateMap(clm, m))


@pytest.fixture(scope="module")
def pin_side(design):
    clm = ClosedLoopModel(design)
    md = MotorDynamics(design, clm)                 # owns the dynamics model, gravity along -z
    pin.initConstraintDynamics(md.model, md.data, clm.constraint_models, clm.constraint_datas)
    return SimpleNamespace(clm=clm, md=md, model=md.model, data=md.data)


@pytest.fixture(scope="module")
def twin(design, pin_side):
    """The twin as shipped (robot_description/urs6.xml options)."""
    return make_twin(design, pin_side.clm)


def body_joint(body: str) -> str:
    """Pinocchio joint that carries a MuJoCo body of the twin."""
    if body == "platform":
        return "platform_free"
    return body.replace("_yoke", "_motor").replace("_proximal", "_spin").replace("_distal", "_elbow")


def set_state(tw, q, v=None, tau=None):
    tw.d.qpos[:] = tw.map.qpos_from_q(q)
    tw.d.qvel[:] = 0.0 if v is None else tw.map.qvel_from_v(q, v)
    tw.d.ctrl[:] = 0.0 if tau is None else tw.map.ctrl_from_torques(tau)
    mujoco.mj_forward(tw.m, tw.d)


def constraint_dynamics(ps, q, v, tau):
    """Pinocchio ddq (nv,) under motor torques tau (6,), Nm (rigid closures)."""
    tf = np.zeros(ps.model.nv)
    tf[ps.clm.motor_v] = tau
    return pin.constraintDynamics(ps.model, ps.data, q, v, tf, ps.clm.constraint_models,
                                  ps.clm.constraint_datas).copy()


def project_on_loop(ps, q, v, a):
    """The acceleration nearest to ``a`` in the kinetic metric M that satisfies the
    rigid closures ``Jc a + gamma = 0``: removes exactly a constraint-force
    error ``M^-1 Jc^T df`` (MuJoCo's softness) and nothing else."""
    M = pin.crba(ps.model, ps.data, q)
    M = np.triu(M) + np.triu(M, 1).T
    J = ps.clm.constraint_jacobian(q)
    MiJt = np.linalg.solve(M, J.T)
    return a - MiJt @ np.linalg.solve(J @ MiJt, J @ a + ps.clm.constraint_drift(q, v))


def random_states(design, ps, n, rng):
    """(q, v, tau): target-workspace poses, twists of 0.2 m/s and 1 rad/s per
    axis (rms), gravity torques plus 0.2 Nm rms."""
    for pose in TargetWorkspace().sample_poses(design, n, rng):
        q = ps.clm.q_from_pose(pose)
        twist = np.concatenate([0.2 * rng.normal(size=3), 1.0 * rng.normal(size=3)])
        v = ps.clm.v_from_twist(q, twist)
        yield q, v, ps.md.gravity_torques(q) + 0.2 * rng.normal(size=6)


# ------------------------------------------------------------ model and state map
def test_masses_coms_inertias_and_armature_equal_the_urdf(twin, pin_side):
    """Compiled MuJoCo bodies carry the URDF inertials (MuJoCo diagonalises the
    fullinertia: equal to 1e-13 relative) and the rotor inertia as armature."""
    m, pm = twin.m, pin_side.model
    for b in range(1, m.nbody):
        I = pm.inertias[pm.getJointId(body_joint(m.body(b).name))]
        R = np.zeros(9)
        mujoco.mju_quat2Mat(R, m.body_iquat[b])
        R = R.reshape(3, 3)
        assert m.body_mass[b] == pytest.approx(I.mass, rel=1e-15)
        assert np.abs(m.body_ipos[b] - I.lever).max() < 1e-15
        assert np.abs(R @ np.diag(m.body_inertia[b]) @ R.T - I.inertia).max() < 1e-13 * np.abs(I.inertia).max()
    arm = np.zeros(m.nv)
    arm[twin.map.mj_v] = pm.armature[twin.map.pin_v]
    assert np.array_equal(m.dof_armature, arm)
    assert (m.dof_damping == 0).all() and (m.dof_frictionloss == 0).all()
    assert np.allclose(m.opt.gravity, pin_side.md.gravity, rtol=0, atol=0)


def test_free_joint_convention_of_this_mujoco(twin, pin_side, rng):
    """Checked, not assumed: MuJoCo's free-joint qvel is [linear velocity of the
    body origin in the WORLD frame, angular velocity in the BODY frame]
    (finite difference of mj_integratePos), which is what StateMap uses."""
    m, sm = twin.m, twin.map
    q = pin_side.clm.q_from_pose(TargetWorkspace().sample_poses(pin_side.clm.design, 1, rng)[0])
    qpos = sm.qpos_from_q(q)
    qvel = rng.normal(size=m.nv)
    h = 1e-7
    q1 = qpos.copy()
    mujoco.mj_integratePos(m, q1, qvel, h)
    R0, R1 = sm.platform_rotation_mj(qpos), sm.platform_rotation_mj(q1)
    assert np.abs((q1[sm.mj_pos] - qpos[sm.mj_pos]) / h - qvel[sm.mj_lin]).max() < 1e-6
    assert np.abs(pin.log3(R0.T @ R1) / h - qvel[sm.mj_ang]).max() < 1e-6
    assert np.abs(pin.log3(R1 @ R0.T) / h - qvel[sm.mj_ang]).max() > 1e-2      # not the world frame


def test_state_maps_round_trip_and_give_the_same_point_velocities(twin, pin_side, rng):
    """q <-> qpos, v <-> qvel, a <-> qacc round trips; the velocities of the tip
    and ball points agree between the engines (1e-14)."""
    m, d, sm = twin.m, twin.d, twin.map
    pm, pd = pin_side.model, pin_side.data
    for pose in TargetWorkspace().sample_poses(pin_side.clm.design, 5, rng):
        q = pin_side.clm.q_from_pose(pose)
        v, a = rng.normal(size=pm.nv), rng.normal(size=pm.nv)
        assert np.abs(sm.q_from_qpos(sm.qpos_from_q(q)) - q).max() < 1e-15
        assert np.abs(sm.v_from_qvel(sm.qpos_from_q(q), sm.qvel_from_v(q, v)) - v).max() < 1e-14
        assert np.abs(sm.a_from_qacc(sm.qpos_from_q(q), sm.qvel_from_v(q, v), sm.qacc_from_a(q, v, a)) - a).max() < 1e-13
        set_state(twin, q, v)
        pin.forwardKinematics(pm, pd, q, v)
        pin.updateFramePlacements(pm, pd)
        for i in range(6):
            for key in ("tip", "ball"):
                res = np.zeros(6)      # [angular, linear], world frame, at the site
                mujoco.mj_objectVelocity(m, d, mujoco.mjtObj.mjOBJ_SITE, m.site(leg_names(i)[key]).id, res, 0)
                vp = pin.getFrameVelocity(pm, pd, pm.getFrameId(leg_names(i)[key]), pin.LOCAL_WORLD_ALIGNED)
                assert np.abs(res[3:] - vp.linear).max() < 1e-13
                assert np.abs(res[:3] - vp.angular).max() < 1e-13


def test_geoms_are_the_parts_pinocchio_builds_from_the_urdf(design, twin, pin_side):
    """One description, seen by both engines: at qpos0 (MuJoCo) and q = 0
    (Pinocchio, the URDF's collision shapes) every part has the same type,
    size, world placement (1e-15) and colour (urs6_pin.description.parts.MATERIALS)."""
    import coal

    from urs6_pin.description.parts import MATERIALS, robot_parts
    from urs6_pin.description.urdf import urdf_geometry_model
    m, d = twin.m, mujoco.MjData(twin.m)
    mujoco.mj_forward(m, d)
    pm = pin_side.model
    gm = urdf_geometry_model(design, pm)
    pd, gd = pm.createData(), gm.createData()
    pin.forwardKinematics(pm, pd, pin.neutral(pm))
    pin.updateGeometryPlacements(pm, pd, gm, gd)
    types = {coal.Capsule: mujoco.mjtGeom.mjGEOM_CAPSULE, coal.Cylinder: mujoco.mjtGeom.mjGEOM_CYLINDER,
             coal.Box: mujoco.mjtGeom.mjGEOM_BOX}
    parts = robot_parts(design)
    assert m.ngeom == len(parts) == gm.ngeoms
    for p in parts:
        k, g = gm.getGeometryId(p.name), m.geom(p.name)
        shape = gm.geometryObjects[k].geometry
        assert m.geom_type[g.id] == types[type(shape)], p.name
        half = shape.halfSide if isinstance(shape, coal.Box) else [shape.radius, shape.halfLength]
        assert np.abs(m.geom_size[g.id][:len(half)] - half).max() < 1e-15, p.name
        assert np.abs(d.geom_xpos[g.id] - gd.oMg[k].translation).max() < 1e-15, p.name
        assert np.abs(d.geom_xmat[g.id].reshape(3, 3) - gd.oMg[k].rotation).max() < 1e-15, p.name
        assert np.abs(m.geom_rgba[g.id] - MATERIALS[p.material]).max() < 1e-7        # float32
    assert (m.geom_contype == 0).all() and (m.geom_conaffinity == 0).all()      # visual only


def test_mujoco_reads_the_urdf_itself_with_the_same_parts_at_its_zero(design, pin_side):
    """MuJoCo's own URDF importer on the checked-in urs6.urdf: a free joint
    and 18 hinges, the collision elements as named geoms (the links'
    cylinders: MuJoCo ignores Pinocchio's capsule extension) placed at qpos0
    where Pinocchio puts the parts at q = 0, the platform at home."""
    import coal

    from urs6_pin.description.urdf import urdf_geometry_model
    from urs6_pin.model.design import ROBOT_DESCRIPTION
    m = mujoco.MjModel.from_xml_path(str(ROBOT_DESCRIPTION / "urs6.urdf"))
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    assert sorted(m.jnt_type.tolist()) == [0] + [3] * 18                  # free + hinges
    assert np.abs(d.xpos[m.body("platform").id] - design.home.translation).max() < 1e-12   # the file's 12 digits
    pm = pin_side.model
    gm = urdf_geometry_model(design, pm)
    pd, gd = pm.createData(), gm.createData()
    pin.forwardKinematics(pm, pd, pin.neutral(pm))
    pin.updateGeometryPlacements(pm, pd, gm, gd)
    assert m.ngeom == gm.ngeoms
    for k, obj in enumerate(gm.geometryObjects):
        g = m.geom(obj.name).id
        kind = {coal.Capsule: mujoco.mjtGeom.mjGEOM_CYLINDER, coal.Cylinder: mujoco.mjtGeom.mjGEOM_CYLINDER,
                coal.Box: mujoco.mjtGeom.mjGEOM_BOX}[type(obj.geometry)]
        assert m.geom_type[g] == kind, obj.name
        assert np.abs(d.geom_xpos[g] - gd.oMg[k].translation).max() < 1e-12, obj.name
        assert np.abs(d.geom_xmat[g].reshape(3, 3) - gd.oMg[k].rotation).max() < 1e-12, obj.name


def test_connects_tie_the_named_sites_so_a_wrong_site_reads_as_a_residual(design, pin_side):
    """Each connect names its tip and ball sites: zero residual at qpos0
    (home, 1e-15 m); the ball site of leg 3 moved by 1 mm in the file gives
    that leg's connect a 1 mm residual at qpos0 (with an anchor computed
    from qpos0 it would read 0) and leaves the others at 0."""
    import xml.etree.ElementTree as ET
    text = mjcf_string(design, exact=True)
    for c in ET.fromstring(text).iter("connect"):
        assert c.get("site1").endswith("_tip") and c.get("site2").endswith("_ball") and c.get("anchor") is None
    m = mujoco.MjModel.from_xml_string(text)
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    assert d.nefc == N_EQ_ROWS and np.abs(d.efc_pos[:N_EQ_ROWS]).max() < 1e-15
    ball = leg_names(2)["ball"]
    root = ET.fromstring(text)
    site = next(s for s in root.iter("site") if s.get("name") == ball)
    site.set("pos", " ".join(repr(float(x)) for x in np.array(site.get("pos").split(), float) + [1e-3, 0.0, 0.0]))
    m2 = mujoco.MjModel.from_xml_string(ET.tostring(root, encoding="unicode"))
    d2 = mujoco.MjData(m2)
    mujoco.mj_forward(m2, d2)
    res = np.abs(d2.efc_pos[:N_EQ_ROWS]).reshape(6, 3)
    assert np.linalg.norm(res[2]) == pytest.approx(1e-3, rel=1e-9)
    assert np.delete(res, 2, axis=0).max() < 1e-15


# ------------------------------------------------------------------ (a) kinematics
def test_kinematics_tips_reach_the_balls_and_motors_read_the_ikp(design, twin, pin_side, rng):
    """At home and 20 target poses, q from ClosedLoopModel.q_from_pose: MuJoCo
    puts every distal tip (and ball site) at the platform's C_i (1e-12 m), its
    connect residual efc_pos is ~0, the motor joints read the IKP angles and
    every body frame is where Pinocchio puts the joint that carries it."""
    m, d, sm = twin.m, twin.d, twin.map
    clm, pd = pin_side.clm, pin_side.data
    for pose in [design.home] + TargetWorkspace().sample_poses(design, 20, rng):
        q = clm.q_from_pose(pose)
        set_state(twin, q)
        c = design.c_platform @ pose.rotation.T + pose.translation
        tips = np.array([d.site(leg_names(i)["tip"]).xpos for i in range(6)])
        balls = np.array([d.site(leg_names(i)["ball"]).xpos for i in range(6)])
        assert np.abs(tips - c).max() < 1e-12
        assert np.abs(balls - c).max() < 1e-12
        assert d.nefc == N_EQ_ROWS and np.abs(d.efc_pos[:N_EQ_ROWS]).max() < 1e-12
        assert np.abs(d.qpos[sm.mj_motor_q] - u.inverse_kinematics(design, pose)).max() < 1e-12
        pin.forwardKinematics(pin_side.model, pd, q)
        for b in range(1, m.nbody):
            oMi = pd.oMi[pin_side.model.getJointId(body_joint(m.body(b).name))]
            assert np.abs(d.xpos[b] - oMi.translation).max() < 1e-12
            assert np.abs(d.xmat[b].reshape(3, 3) - oMi.rotation).max() < 1e-12


# --------------------------------------------------------------- (b) accelerations
RAW_ACC_RTOL = 1e-2          # motor joints; measured <= 1.8e-3 (median 3e-4) over 300 states
RAW_PLATFORM_ACC_RTOL = 5e-3  # platform;     measured <= 4.4e-4 (median 7e-5)
PROJECTED_ACC_RTOL = 1e-9    # measured <= 4e-11


def test_accelerations_agree_up_to_mujocos_constraint_softness(design, twin, pin_side, rng):
    """Same state (q, v on the loop) and motor torques: MuJoCo's mj_forward qacc
    (mapped to Pinocchio's convention) against ``pin.constraintDynamics``.

    Relative error = max |a_mj - a_pin| / max |a_pin| over the six motor joints
    (rad/s^2) and, separately, the platform's 6 free-flyer components.  MuJoCo's
    equalities are soft: with impedance d the constrained acceleration keeps a
    part R (A + R)^-1 of the unconstrained one, R = (1 - d)/d diag(A), and d is
    capped at 0.9999 (the twin's solimp), so errors of 1e-4 x (anisotropy of
    A = Jc M^-1 Jc^T) are expected: seen up to 1.8e-3 on the motors, 4.4e-4
    on the platform; tolerances 1e-2 and 5e-3.

    That softness is a constraint-force error only, ``M^-1 Jc^T df``: projecting
    MuJoCo's qacc in the kinetic metric onto the rigid closures
    ``Jc a + gamma = 0`` removes it and leaves the engines equal to 4e-11
    relative (tolerance 1e-9) -- mass matrix, bias forces, gravity, armature
    and the closures' J_dot v all agree."""
    worst = dict(motor=0.0, platform=0.0, projected=0.0)
    for q, v, tau in random_states(design, pin_side, 30, rng):
        a_pin = constraint_dynamics(pin_side, q, v, tau)
        set_state(twin, q, v, tau)
        assert twin.d.nefc == N_EQ_ROWS
        a_mj = twin.map.a_from_qacc(twin.d.qpos, twin.d.qvel, twin.d.qacc)
        mv, pv = pin_side.clm.motor_v, pin_side.clm.platform_v
        worst["motor"] = max(worst["motor"], np.abs(a_mj - a_pin)[mv].max() / np.abs(a_pin[mv]).max())
        worst["platform"] = max(worst["platform"], np.abs(a_mj - a_pin)[pv].max() / np.abs(a_pin[pv]).max())
        a_proj = project_on_loop(pin_side, q, v, a_mj)
        worst["projected"] = max(worst["projected"], np.abs(a_proj - a_pin).max() / np.abs(a_pin).max())
    assert worst["motor"] < RAW_ACC_RTOL, worst
    assert worst["platform"] < RAW_PLATFORM_ACC_RTOL, worst
    assert worst["projected"] < PROJECTED_ACC_RTOL, worst


def test_the_raw_difference_is_the_softness(design, pin_side, rng):
    """Ten times softer equalities (1 - d = 1e-3 instead of 1e-4) give a raw
    acceleration difference about ten times larger (seen 8x): it is MuJoCo's
    impedance, not a modelling difference."""
    states = list(random_states(design, pin_side, 10, rng))
    err = []
    for imp in (0.9999, 0.999):
        tw = make_twin(design, pin_side.clm, eq_solimp=(imp, imp, 0.001, 0.5, 2.0))
        e = 0.0
        for q, v, tau in states:
            a_pin = constraint_dynamics(pin_side, q, v, tau)
            set_state(tw, q, v, tau)
            a_mj = tw.map.a_from_qacc(tw.d.qpos, tw.d.qvel, tw.d.qacc)
            e = max(e, np.abs(a_mj - a_pin).max() / np.abs(a_pin).max())
        err.append(e)
    assert 4.0 < err[1] / err[0] < 25.0, err


def test_motor_space_dynamics_of_dynamics_py_agree_with_mujoco(design, twin, pin_side, rng):
    """MotorDynamics against the other engine: the motor-space mass matrix
    ``G^T M G`` from MuJoCo's M (1e-13 relative; seen 4e-15); gravity_torques
    hold the robot still (projected qacc 1e-9, seen 2e-12); inverse_dynamics
    torques make MuJoCo's platform follow the commanded twist derivative
    (projected, 1e-8 relative, seen 4e-10) with closure forces equal to
    MuJoCo's connect forces efc_force (softness: 5e-3 relative, seen 6e-4)."""
    m, d, sm = twin.m, twin.d, twin.map
    clm, md = pin_side.clm, pin_side.md
    nv = m.nv
    for pose in TargetWorkspace().sample_poses(design, 10, rng):
        q = clm.q_from_pose(pose)
        set_state(twin, q)
        M_mj = np.zeros((nv, nv))
        for j in range(nv):         # column by column: mj_fullM changed signature across versions
            col, e = np.zeros(nv), np.zeros(nv)
            e[j] = 1.0
            mujoco.mj_mulM(m, d, col, e)
            M_mj[:, j] = col
        T = np.zeros((nv, clm.model.nv))            # qvel = T v
        T[sm.mj_v, sm.pin_v] = 1.0
        T[sm.mj_lin, sm.pin_lin] = pose.rotation
        T[sm.mj_ang, sm.pin_ang] = np.eye(3)
        G = clm.velocity_map(q)
        Mp = md.mass_matrix(q)
        assert np.abs(G.T @ T.T @ M_mj @ T @ G - Mp).max() < 1e-13 * np.abs(Mp).max()

        set_state(twin, q, None, md.gravity_torques(q))
        a = sm.a_from_qacc(d.qpos, d.qvel, d.qacc)
        assert np.abs(project_on_loop(pin_side, q, np.zeros(clm.model.nv), a)).max() < 1e-9

        twist = np.concatenate([0.2 * rng.normal(size=3), rng.normal(size=3)])
        twist_dot = np.concatenate([2.0 * rng.normal(size=3), 10.0 * rng.normal(size=3)])
        res = md.inverse_dynamics(pose, twist, twist_dot, friction=False)
        qs, vs, a_s = md.tree_state(pose, twist, twist_dot)
        set_state(twin, qs, vs, res.torques)
        a = project_on_loop(pin_side, qs, vs, sm.a_from_qacc(d.qpos, d.qvel, d.qacc))
        R = pose.rotation
        vl, w = vs[clm.platform_v][:3], vs[clm.platform_v][3:]
        al, aw = a[clm.platform_v][:3], a[clm.platform_v][3:]
        twist_dot_mj = np.concatenate([R @ (al + np.cross(w, vl)), R @ aw])     # base frame [pddot, omegadot]
        assert np.abs(twist_dot_mj - twist_dot).max() < 1e-8 * np.abs(twist_dot).max()
        f_mj = d.efc_force[:N_EQ_ROWS].reshape(6, 3)   # connect i: force on body1 (distal) along pos1 - pos2
        assert np.abs(f_mj - res.closure_forces).max() < 5e-3 * np.abs(res.closure_forces).max()


# ------------------------------------------------------------------ (c) trajectories
STEP = 1e-3                  # s, both engines
KP, KD = 100.0, 20.0         # Baumgarte gains, 1/s^2 and 1/s (critically damped, KD * STEP = 0.02)
TRAJ_POS_TOL = 5e-7          # m, platform position
TRAJ_ANGLE_TOL = 1e-6        # rad, motor angles


def rkmk4(ps, q, v, tau, h, damping=0.0):
    """One Runge-Kutta-Munthe-Kaas step of 4th order on Pinocchio's
    configuration space: classical RK4 in the tangent space at q, with the
    free-flyer stage velocities pulled back through the SE(3) dexp^-1
    (``Jlog6``), since a plain RK4 that adds LOCAL twists from different
    stages is only second order for the platform."""
    pm, ff = ps.model, ps.clm.platform_v

    def rate(u, vel):
        k = vel.copy()
        k[ff] = pin.Jlog6(pin.exp6(u[ff])) @ vel[ff]
        return k

    mv = ps.clm.motor_v
    a1 = constraint_dynamics(ps, q, v, tau - damping * v[mv])
    u2, v2 = 0.5 * h * v, v + 0.5 * h * a1
    a2 = constraint_dynamics(ps, pin.integrate(pm, q, u2), v2, tau - damping * v2[mv])
    k2 = rate(u2, v2)
    u3, v3 = 0.5 * h * k2, v + 0.5 * h * a2
    a3 = constraint_dynamics(ps, pin.integrate(pm, q, u3), v3, tau - damping * v3[mv])
    k3 = rate(u3, v3)
    u4, v4 = h * k3, v + h * a3
    a4 = constraint_dynamics(ps, pin.integrate(pm, q, u4), v4, tau - damping * v4[mv])
    k4 = rate(u4, v4)
    return pin.integrate(pm, q, h / 6 * (v + 2 * k2 + 2 * k3 + k4)), v + h / 6 * (a1 + 2 * a2 + 2 * a3 + a4)


@pytest.fixture
def baumgarte(pin_side):
    for cm in pin_side.clm.constraint_list:            # the same objects as in constraint_models
        cm.m_baumgarte_parameters.Kp = KP
        cm.m_baumgarte_parameters.Kd = KD
    yield
    for cm in pin_side.clm.constraint_list:
        cm.m_baumgarte_parameters.Kp = 0.0
        cm.m_baumgarte_parameters.Kd = 0.0


def simulate_both(design, ps, q0, v0, torque, duration, damping=0.0):
    """Run both engines from (q0, v0) for ``duration`` s at STEP with motor
    torques ``torque(t, q)`` (Nm, held over each step, evaluated on each
    engine's own state).  Returns the logs [p_P (3), theta (6)] (n, 9) of
    Pinocchio and MuJoCo, the last closure residuals (m) and the smallest
    sigma_min seen (MuJoCo side).  ``damping`` (Nm s/rad) adds the same
    viscous torque at the motors on both sides (MJCF joint damping)."""
    if damping:
        m = design.motor
        design = design.replace(motor=type(m)(**{**m.__dict__, "viscous_friction": damping, "coulomb_friction": 0.0}))
    tw = make_twin(design, ps.clm, timestep=STEP, integrator="RK4", eq_solref=(2 * STEP, 1.0),
                   friction=bool(damping))
    sm, d = tw.map, tw.d
    d.qpos[:], d.qvel[:] = sm.qpos_from_q(q0), sm.qvel_from_v(q0, v0)
    q, v = q0.copy(), v0.copy()
    n = int(round(duration / STEP))
    log_pin, log_mj = np.zeros((n, 9)), np.zeros((n, 9))
    sigma = np.inf
    peak = design.motor.peak_torque
    for k in range(n):
        t = k * STEP
        tau = torque(t, q)
        q, v = rkmk4(ps, q, v, tau, STEP, damping)
        log_pin[k] = np.concatenate([ps.clm.platform_pose(q).translation, q[ps.clm.motor_q]])
        q_mj = sm.q_from_qpos(d.qpos)
        tau_mj = torque(t, q_mj)
        assert np.abs(tau_mj).max() < peak            # ctrlrange would clamp the MuJoCo side only
        d.ctrl[:] = sm.ctrl_from_torques(tau_mj)
        mujoco.mj_step(tw.m, d)
        assert d.nefc == N_EQ_ROWS, f"a joint limit became active at t = {d.time:.3f} s"
        log_mj[k] = np.concatenate([d.qpos[sm.mj_pos], d.qpos[sm.mj_motor_q]])
        if k % 20 == 19:
            sigma = min(sigma, singularity_measures(design, ps.clm.platform_pose(q), q[ps.clm.motor_q]).sigma_min)
    residuals = (np.abs(ps.clm.constraint_residual(q)).max(), np.abs(d.efc_pos[:N_EQ_ROWS]).max())
    return log_pin, log_mj, residuals, sigma


def asymmetric_start(design, ps):
    """A start away from home's symmetry: 2 cm off, rpy (0.15, -0.1, 0.3) rad,
    moving at [0.02, 0.01, -0.01] m/s, [0.1, -0.05, 0.1] rad/s (base frame)."""
    pose = pin.SE3(pin.rpy.rpyToMatrix(0.15, -0.1, 0.3), design.home.translation + np.array([0.02, -0.015, 0.01]))
    q0 = ps.clm.q_from_pose(pose)
    return q0, ps.clm.v_from_twist(q0, np.array([0.02, 0.01, -0.01, 0.1, -0.05, 0.1]))


def test_one_second_fall_with_braked_motors(design, pin_side, baumgarte):
    """Zero motor torque for 1 s with the drives braking the motors (a viscous
    1 Nm s/rad at each motor, the same on both sides; the most that explicit
    RK4 at 1 ms takes with the rotor inertia): gravity alone pulls the robot
    down slowly enough that no joint limit is reached within the second
    (sigma_min of J goes down to about 0.02).  Same integrators as the free
    fall; tolerances 2e-6 m and 4e-6 rad (4x the free fall's, see below)."""
    q0, v0 = asymmetric_start(design, pin_side)
    log_pin, log_mj, res, sigma = simulate_both(design, pin_side, q0, v0, lambda t, q: np.zeros(6), 1.0,
                                                damping=1.0)
    assert log_pin[-1, 2] < pin_side.clm.platform_pose(q0).translation[2] - 0.001           # it did sink (2 mm seen)
    assert sigma > 0.01
    # near sigma_min ~ 0.02 the engines' difference (MuJoCo's soft closures) is
    # amplified: seen 6e-7 m on the platform; tolerances 4x the free fall's
    assert np.abs(log_pin[:, :3] - log_mj[:, :3]).max() < 4 * TRAJ_POS_TOL
    assert np.abs(log_pin[:, 3:] - log_mj[:, 3:]).max() < 4 * TRAJ_ANGLE_TOL
    assert res[0] < 1e-9 and res[1] < 1e-6, res


def test_free_fall_with_motors_unpowered(design, pin_side, baumgarte):
    """Zero motor torque, gravity only, from the asymmetric start, for 0.12 s.

    Not 1 s: unpowered, the platform drops and the cranks swing down until the
    motors reach their joint limits, which MuJoCo enforces and Pinocchio's
    constraintDynamics does not, and sigma_min of J falls towards 0 (proximal
    links folded): with the default design sigma_min is 0.03 at 0.2 s.  Within
    0.12 s it stays above 0.05 and no limit is active (checked).

    Integrators: Pinocchio RKMK4 on constraintDynamics with Baumgarte
    Kp = 100 /s^2, Kd = 20 /s; MuJoCo RK4 (mj_step) with the equalities'
    solref time constant at its minimum 2 h.  Both at h = 1 ms.  Seen: 2e-8 m
    on the platform position, 5e-8 rad on the motors, the difference falling
    as h^2 with MuJoCo's constraint time constant (Pinocchio's own step error
    is 2e-11); tolerances 5e-7 m and 1e-6 rad."""
    q0, v0 = asymmetric_start(design, pin_side)
    log_pin, log_mj, res, sigma = simulate_both(design, pin_side, q0, v0, lambda t, q: np.zeros(6), 0.12)
    assert log_pin[-1, 2] < pin_side.clm.platform_pose(q0).translation[2] - 0.01            # it did fall (2.2 cm seen)
    assert np.abs(np.degrees(log_pin[:, 3:])).max() > 10.0                  # and the cranks swung
    assert sigma > 0.05
    assert np.abs(log_pin[:, :3] - log_mj[:, :3]).max() < TRAJ_POS_TOL
    assert np.abs(log_pin[:, 3:] - log_mj[:, 3:]).max() < TRAJ_ANGLE_TOL
    assert res[0] < 1e-9 and res[1] < 1e-6, res


def test_gravity_compensation_plus_a_small_sinusoid(design, pin_side, baumgarte):
    """0.9 s from the asymmetric start with tau_i = g_i(theta) + 0.02 cos(w_i t) Nm,
    w_i / 2 pi = 1.5, 2, 2.5, 1.7, 2.2, 1.9 Hz (cosines: no net drift);
    ``MotorDynamics.gravity_torques`` on each engine's own state, held over
    each 1 ms step (|tau| < 0.1 Nm).  The motors swing over -8..+32 deg, the
    platform over 2.8 cm of height, sigma_min of J stays above 0.08, no joint
    limit is reached (with the synthesised design of robot_description/synthesis
    the free drift meets a parallel singularity, sigma_min 0.01, at 0.96 s:
    hence 0.9 s).  Same integrators as the free fall; seen 7e-9 m on the
    platform and 2.6e-7 rad on the motors; tolerances 5e-7 m and 1e-6 rad."""
    md = pin_side.md
    w = 2 * np.pi * np.array([1.5, 2.0, 2.5, 1.7, 2.2, 1.9])
    q0, v0 = asymmetric_start(design, pin_side)
    log_pin, log_mj, res, sigma = simulate_both(
        design, pin_side, q0, v0, lambda t, q: md.gravity_torques(q) + 0.02 * np.cos(w * t), 0.9)
    assert np.ptp(log_pin[:, 3:], axis=0).min() > np.radians(5.0)            # every motor moved
    assert sigma > 0.05
    assert np.abs(log_pin[:, :3] - log_mj[:, :3]).max() < TRAJ_POS_TOL
    assert np.abs(log_pin[:, 3:] - log_mj[:, 3:]).max() < TRAJ_ANGLE_TOL
    assert res[0] < 1e-9 and res[1] < 1e-6, res
