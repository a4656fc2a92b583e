"""Peg-in-hole with a spiral search under RCC impedance (paper section 8, fig.
14; section 9), in the simulator.

The scene of the paper: the robot mounted sideways, gravity along the base's
-Y; the peg is the tool (``design.shapes``: radius ``tool_radius``, along the
platform's +z from P); a chamfered hole block (:class:`urs6_pin.sim.contact.HoleBlock`,
10.4 mm hole for the 10 mm peg, 1.5 mm x 45 deg chamfer) ahead along the
base's +Z, its top face ``gap`` beyond the peg tip at home, the hole offset
``(dx, dy)`` in the base X-Y plane from the tip.

The law is :class:`controllers.rcc.RCCController` with the paper's gains
(500/500/1000 N/m along X/Y/Z, damping 10 Ns/m, PD, no integral term) about
a centre of compliance ``centre_offset`` m along the tool axis (> 0: beyond
the effector, towards the hole), the translational damping acting at the
centre as in the paper (``damping_at="centre"``: stable at 1 kHz with the
model-based rates of :mod:`controllers.state`, whose measured limit for a
centre 15 cm away is 11.6-15.2 Ns/m; with encoder-only rates it would not be;
``damping_at="platform"`` puts the damper at P).  The rotational stiffness
about the centre is not given by the paper: the search uses 5 Nm/rad.  With
1 Nm/rad the friction on the block's face (0.3 x ~6 N at the tip, 10 cm from
a centre 15 cm in front of the effector) tilted the peg by up to ~15 deg and
its tip cut inside the commanded spiral, so 5 of 24 holes 6-8 mm off were
never reached; with 5 Nm/rad those three tried were entered in 11-13 s.  The
centre-of-compliance experiment of the example keeps the soft 1 Nm/rad, so
that the peg can turn about the centre on contact.  The target
follows an Archimedean spiral in the X-Y plane (pitch ``pitch``, path speed
``speed``) at a depth ``push_depth`` past the block's top face, so that the
Z stiffness presses the peg on the face with about ``k_z push_depth``; when the
spiral brings the peg over the hole the chamfer guides it in.

A trial succeeds when the peg tip is ``success_depth`` m inside the hole (in
the hole's own axis, within the hole's radius of its axis) before
``duration``; :func:`run_trial` returns the log, the time to insert, and the
peak contact force.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from controllers import trajectory as tr
from controllers.observer import MomentumObserver
from controllers.rcc import Compliance, RCCController
from controllers.runner import RunLog, run
from controllers.state import StateEstimator
from urs6_pin.conventions import STANDARD_GRAVITY
from urs6_pin.model.design import Design
from urs6_pin.sim import Simulator
from urs6_pin.sim.contact import CompliantContact, HoleBlock

__all__ = ["PegInHoleTrial", "run_trial", "hole_block", "peg_tip", "peg_axis", "SIDEWAYS_GRAVITY",
           "SEARCH_STIFFNESS", "SEARCH_DAMPING", "figure_14"]

SIDEWAYS_GRAVITY = (0.0, -STANDARD_GRAVITY, 0.0)   # the paper's set-up: the robot on its side
#: the search's stiffness about the centre ((N/m along X, Y, Z), (Nm/rad about X, Y, Z), centre axes) and damping
#: ((N s/m), (Nm s/rad)): the paper's 500/500/1000 N/m and 10 N s/m; the rotation's (not in the paper) as the
#: module docstring says
SEARCH_STIFFNESS = ((500.0, 500.0, 1000.0), (5.0, 5.0, 5.0))
SEARCH_DAMPING = ((10.0, 10.0, 10.0), (0.03, 0.03, 0.03))


@dataclass
class PegInHoleTrial:
    """One trial: ``success``; ``time_to_insert`` (s, NaN if it did not);
    ``peak_force`` (N, the largest contact force of the block on the peg);
    ``tilt_at_contact`` and ``tilt_after`` (rad, angle between the peg axis and
    the hole axis at the first contact and ``alignment_window`` s later);
    ``alignment_change`` = ``tilt_after - tilt_at_contact`` (< 0: the peg
    aligned itself); ``log`` the :class:`controllers.runner.RunLog` (its
    ``extra`` holds ``target`` (N, 3), ``deflection`` (N, 6), ``impedance_wrench``
    (N, 6), ``contact_force`` (N, 3), ``tip_depth`` (N,)); ``block``."""
    success: bool
    time_to_insert: float
    peak_force: float
    tilt_at_contact: float
    tilt_after: float
    alignment_change: float
    log: RunLog
    block: HoleBlock


def peg_tip(design: Design, pose: pin.SE3) -> np.ndarray:
    """Peg tip (3,), base frame: P + tool_length z_P."""
    return pose.act(np.array([0.0, 0.0, design.shapes.tool_length]))


def peg_axis(pose: pin.SE3) -> np.ndarray:
    """Unit peg axis (3,), base frame (the platform's z)."""
    return pose.rotation[:, 2].copy()


def hole_block(design: Design, hole_offset=(0.0, 0.0), gap: float = 0.002) -> HoleBlock:
    """The block of the scene: hole axis along the base's Z, top face ``gap``
    m beyond the peg tip at home, hole centre offset ``hole_offset`` (m) in X-Y."""
    tip = peg_tip(design, design.home)
    origin = tip + np.array([hole_offset[0], hole_offset[1], gap])
    return HoleBlock(pin.SE3(pin.rpy.rpyToMatrix(math.pi, 0.0, 0.0), origin))   # z_K = -z_B: out of the block


class _PegRCC(RCCController):
    """The RCC law of the trial, logging what figure 14 shows."""

    def __init__(self, *a, block, **kw):
        self.block = block
        super().__init__(*a, **kw)

    def record_extra(self) -> dict:
        s = self.state
        target = self.desired_pose if self.desired_pose is not None else s.pose
        K = self.block.pose
        tip_k = K.actInv(peg_tip(self.design, s.pose))
        e_t, e_r = self.deflection
        return {"target": target.translation, "deflection": np.concatenate([e_t, e_r]),
                "impedance_wrench": self.impedance_wrench, "tip_depth": -tip_k[2]}


def run_trial(design: Design, hole_offset=(0.0, 0.0), peg_tilt: float = 0.0, centre_offset: float = 0.15,
              seed: int = 0, *, duration: float = 20.0, search: bool = True, pitch: float = 0.002,
              speed: float = 0.01, max_radius: float = 0.009, push_depth: float = 0.006, gap: float = 0.002,
              stiffness=SEARCH_STIFFNESS, damping=SEARCH_DAMPING,
              success_depth: float = 0.004, alignment_window: float = 0.3, encoder_noise: float = 0.0,
              friction: float = 0.3, observer_gain: float = 40.0, substeps: int = 4,
              damping_at: str = "centre") -> PegInHoleTrial:
    """Run one peg-in-hole trial (module docstring); deterministic for a seed.

    ``hole_offset`` (m, X-Y) of the hole from the peg tip at home;
    ``peg_tilt`` (rad) of the peg (and of the target orientation) about the
    base X axis; ``centre_offset`` (m) of the centre of compliance along the
    tool axis; ``search``: follow the spiral (else the target is fixed over
    the tip, ``push_depth`` into the block: the centre-of-compliance
    experiment); ``friction`` the peg-block friction coefficient."""
    rng = np.random.default_rng(seed)
    block = hole_block(design, hole_offset, gap)
    R0 = design.home.rotation @ pin.rpy.rpyToMatrix(float(peg_tilt), 0.0, 0.0)
    start = pin.SE3(R0, design.home.translation.copy())
    contact = CompliantContact(block, friction=friction)
    # four physics steps a tick: the peg's contact (2e4 N/m at the tip, 5 cm from P) on the platform's small
    # rotational inertia (2e-4 kg m^2) rings at ~500 rad/s, too fast for one explicit step of 1 ms
    sim = Simulator(design, dt=1e-3, substeps=substeps, world_gravity=SIDEWAYS_GRAVITY, environment=[contact],
                    encoder_noise=encoder_noise, seed=int(rng.integers(1 << 31)), initial_pose=start)
    depth = gap + push_depth
    pushed = pin.SE3(R0, start.translation + np.array([0.0, 0.0, depth]))
    approach = tr.MinimumJerk(start, pushed, max_speed=0.02)
    if search:
        spiral = tr.Spiral(pushed, pitch=pitch, speed=speed, max_radius=max_radius,
                           start_angle=float(rng.uniform(0.0, 2 * math.pi)))
        target = tr.Sequence([approach, spiral])
    else:
        target = approach
    compliance = Compliance.along_tool(centre_offset, stiffness=stiffness, damping=damping, damping_at=damping_at)
    estimator = StateEstimator(design, gravity=SIDEWAYS_GRAVITY, initial_pose=start)   # encoders zeroed at home
    ctl = _PegRCC(design, target=target, compliance=compliance, estimator=estimator, block=block,
                  observer=MomentumObserver(design, gain=observer_gain))
    log = run(sim, ctl, duration)
    tips = np.array([peg_tip(design, pin.SE3(T)) for T in log.true_pose])
    tip_k = (tips - block.pose.translation) @ block.pose.rotation          # block frame
    depth_k = -tip_k[:, 2]
    radial = np.linalg.norm(tip_k[:, :2], axis=1)
    inside = (depth_k > success_depth) & (radial < block.hole_radius)
    k_in = int(np.argmax(inside)) if inside.any() else -1
    forces = log.true_wrench[:, :3]                                        # the contact's (no other push)
    log.extra["contact_force"] = forces
    axes = np.array([T[:3, 2] for T in log.true_pose])
    hole_axis = -block.pose.rotation[:, 2]                                 # into the block
    tilt = np.arccos(np.clip(axes @ hole_axis, -1.0, 1.0))
    touching = np.linalg.norm(forces, axis=1) > 0.05
    k_c = int(np.argmax(touching)) if touching.any() else -1
    if k_c >= 0:
        k_a = min(len(tilt) - 1, k_c + int(round(alignment_window / sim.dt)))
        t_c, t_a = float(tilt[k_c]), float(tilt[k_a])
    else:
        t_c = t_a = math.nan
    return PegInHoleTrial(success=k_in >= 0, time_to_insert=float(log.t[k_in]) if k_in >= 0 else math.nan,
                          peak_force=float(np.linalg.norm(forces, axis=1).max()), tilt_at_contact=t_c,
                          tilt_after=t_a, alignment_change=t_a - t_c, log=log, block=block)


def figure_14(trial: PegInHoleTrial, path) -> None:
    """The paper's figure 14 for a trial: desired (target) and measured
    positions of P along X, Y, Z, and the forces: the impedance's (what the
    controller computes, the paper's 'computed forces'), the momentum
    observer's estimate, and the simulator's true contact force; PNG."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    log = trial.log
    t = log.t
    meas = log.pose[:, :3, 3]
    target = log.extra["target"]
    fig, ax = plt.subplots(2, 1, figsize=(9, 7), sharex=True)
    win = max(1, int(round(0.02 / (t[1] - t[0])))) if len(t) > 1 else 1      # 20 ms: the friction's chatter
    true_force = np.array([np.convolve(f, np.ones(win) / win, mode="same") for f in log.extra["contact_force"].T]).T
    for k, (name, col) in enumerate(zip("XYZ", ("C0", "C1", "C2"))):
        ax[0].plot(t, 1e3 * (target[:, k] - target[0, k]), "--", color=col, label=f"desired {name}")
        ax[0].plot(t, 1e3 * (meas[:, k] - target[0, k]), color=col, label=f"measured {name}")
        ax[1].plot(t, -log.extra["impedance_wrench"][:, k], color=col, label=f"impedance {name}")
        ax[1].plot(t, log.wrench_estimate[:, k], ":", color=col, label=f"estimated {name}")
        ax[1].plot(t, true_force[:, k], color=col, alpha=0.35, lw=3, label=f"true contact {name} (20 ms mean)")
    if trial.success:
        for a in ax:
            a.axvline(trial.time_to_insert, color="k", lw=0.8)
        ax[0].text(trial.time_to_insert, ax[0].get_ylim()[1], " inserted", va="top")
    ax[0].set_ylabel("position of P from the start (mm)")
    ax[1].set_ylabel("force on the platform (N)")
    ax[1].set_xlabel("t (s)")
    ax[0].set_title("Peg-in-hole with a spiral search (paper fig. 14): desired and measured positions")
    ax[1].set_title("forces: impedance (-spring), momentum-observer estimate, true contact")
    for a in ax:
        a.legend(ncol=3, fontsize=7)
        a.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
