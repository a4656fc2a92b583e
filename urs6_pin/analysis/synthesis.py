"""Design synthesis: choose the geometry (paper sections 4-5, and its title).

The geometric parameters (urs6_pin.analysis.geometry: base points, motor axes, crank
lengths and angles, platform points, home height; three-fold symmetric or
free per leg) are optimised with CMA-ES (the ``cma`` package) to meet the
targets of :class:`Targets` with margins, then to cover the most of the
stretch goal.  A candidate is scored on fixed pose samples drawn from the
seed (:class:`Problem`), so an evaluation is a pure function of the
parameters: the local process pool, a Dask cluster and a plain loop give the
same numbers, and a run is reproducible from its seed.

Score of a candidate (lower is better)::

    cost = -(min(margins) + 0.2 softmin_8(margins)) - 0.3 goal_fraction + 0.3 max(0, home_height - max_height) / 0.05

(feasibility first: the worst margin, the soft minimum spreading the effort
over the others).  ``margins`` are normalised so that 0 is the target and 1 comfortable: on the
12 cm sphere at the home orientation ("home") and on the tilt/torsion set
over the orientation sphere, enlarged by the targets' ``orientation_margin``
("orient"), the leg margin min |K_ii|/(b h), the sigma_min of the
dimensionless J (with the home sign of det J), the motor range (max |theta|
against the template's upper stop: the search treats the range as
symmetric), the elbow range and the ball-joint cone (each with its margin), the clearance between
parts (urs6_pin.collision.clearance, conservative against the coal shapes), and on
"home" the force guaranteed in every direction (with its margin).  ``goal_fraction`` is the share of
the stretch-goal samples (the tilt/torsion set over the 12 cm sphere) that
pass every criterion.  The last term keeps the robot compact (a person
carries it on a passive arm): a home height above ``max_height`` costs.  Each
ball-joint socket is centred on the distal directions the samples need
(the axis of the narrowest cone holding them, :func:`socket_axes`), which
is how a designer mounts it.

The result is checked afterwards with the full tools (urs6_pin.analysis.workspace on
dense grids and on shells, coal for interference): :func:`verify_design`.
That check uses the template's stops as they are, lower and upper: lower
stops chosen after the search from the found geometry (the shipped design's
-52 deg, the lowest its homing path reaches, README "The robot as built")
leave the search unchanged and bind only there.
"""
from __future__ import annotations

import json
import math
import os
from concurrent.futures import ProcessPoolExecutor
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np

from urs6_pin.analysis.geometry import LegGeometry, SymmetricGeometry, build_design
from urs6_pin.analysis.workspace import (
    TargetWorkspace,
    WorkspaceClassification,
    ball_grid,
    classify,
    fibonacci_sphere,
    guaranteed_force_moment,
    interference_free,
    leg_state_batch,
    orientation_sphere_by_shells,
    pose_measures,
    shell_points,
    tilt_torsion_set,
    useful_region,
)
from urs6_pin.collision.clearance import clearances
from urs6_pin.exceptions import DesignError, InvalidInput, Urs6Error
from urs6_pin.inputs import read_only_copy
from urs6_pin.model.design import Design
from urs6_pin.model.design_writer import write_design
from urs6_pin.model.kinematics import dimensionless_jacobian
from urs6_pin.model.statics import load_torques_along_vertical

__all__ = ["SymmetricGeometry", "Targets", "Problem", "synthesise", "SynthesisResult", "verify_design", "Verification",
           "SerialEvaluator", "ProcessEvaluator", "DaskEvaluator", "SchedulerUnreachable", "write_outputs"]

BAD = 100.0        # cost of a degenerate candidate (no valid design)


class SchedulerUnreachable(Urs6Error):
    """The Dask scheduler given to :class:`DaskEvaluator` did not answer."""
PAPER_FIG6_TORQUE = 0.1     # Nm: the paper's figure 6, 3 N on the effector, "a little more than 0.1 Nm"
# the orientation set of verify_design's shells (workspace.orientation_sphere_by_shells): full tilt and torsion in
SHELL_ORIENTATIONS = {"n_azimuth": 24, "n_tilt": 3, "n_torsion": 5}

# bounds of SymmetricGeometry's fields (m, rad)
SYMMETRIC_BOUNDS = np.array([(0.08, 0.22), (math.radians(5), math.radians(55)), (-math.pi, math.pi), (-1.2, 1.2),
                             (0.04, 0.20), (-math.pi, math.pi), (0.015, 0.08), (math.radians(5), math.radians(55)),
                             (0.15, 0.50)])
# half-widths around a start point for the free per-leg parameters (LEG_PARAMETERS order)
LEG_SPANS = np.array([0.03, 0.3, 0.5, 0.3, 0.03, 0.5, 0.01, 0.3])


@dataclass(frozen=True)
class Targets:
    """What the design must reach (paper sections 4-5 and issue 4).

    ``position_radius``: the sphere at the home orientation that must be all
    useful and where ``force`` (N, every direction, motors at their
    continuous torque) must be guaranteed; ``orientation_radius``: the
    sphere throughout which tilt <= ``tilt`` (any azimuth) and |torsion| <=
    ``torsion`` must hold; ``goal_radius`` the stretch goal for the same;
    ``clearance`` (m) between parts; ``sigma_threshold`` and ``k_threshold``
    the regularity thresholds of urs6_pin.analysis.workspace.classify; ``max_height``
    (m) the home height of P above the base beyond which the size costs;
    ``cone_margin`` (rad), ``elbow_margin`` (rad) and ``force_margin`` (N)
    are kept from the cone and elbow limits and the force target during the
    search, because its samples miss the worst pose of the dense check by a
    fraction of a degree and of a newton; for the same reason the search
    samples the tilt/torsion set on a sphere ``orientation_margin`` (m)
    larger than ``orientation_radius`` (near the sphere's top the legs reach
    full extension, where the elbow angle grows by degrees per millimetre)."""
    position_radius: float = 0.06
    orientation_radius: float = 0.05
    goal_radius: float = 0.06
    tilt: float = math.radians(30.0)
    torsion: float = math.radians(60.0)
    force: float = 10.0
    clearance: float = 0.001
    sigma_threshold: float = 0.05
    k_threshold: float = 0.1
    max_height: float = 0.50
    cone_margin: float = math.radians(0.5)
    force_margin: float = 0.2
    elbow_margin: float = math.radians(0.5)
    orientation_margin: float = 0.0025

    def as_dict(self):
        return {k: float(v) for k, v in asdict(self).items()}


@dataclass
class Problem:
    """Everything an evaluation needs (picklable, sent once to the workers):
    the template design (masses, motors, limits), the parameterisation, the
    targets and the pose samples drawn from ``seed``."""
    template: Design
    symmetric: bool = True
    targets: Targets = field(default_factory=Targets)
    seed: int = 0
    n_samples: int = 3000
    shell_samples: int | None = None         # points of the structured orientation samples (see _draw); None:
                                             # n_samples // 50 (60 for the default 3000), at least 6
    start: np.ndarray | None = None          # physical parameters the free (per-leg) search is centred on
    samples: dict = field(default_factory=dict, repr=False)

    def __post_init__(self):
        if self.shell_samples is None:
            self.shell_samples = max(6, self.n_samples // 50)
        if not self.samples:
            self.samples = self._draw()
        if not self.symmetric and self.start is None:
            raise InvalidInput("the per-leg (non-symmetric) search needs a start geometry: run the symmetric "
                               "search first and pass its result")

    # ---------------------------------------------------------- parameters
    @property
    def bounds(self) -> np.ndarray:
        """(n, 2) physical bounds of the parameters."""
        if self.symmetric:
            return SYMMETRIC_BOUNDS
        x0 = np.asarray(self.start, dtype=float)
        spans = np.concatenate([np.tile(LEG_SPANS, 6), [0.03]])
        return np.stack([x0 - spans, x0 + spans], 1)

    @property
    def dimension(self) -> int:
        return len(self.bounds)

    def to_physical(self, z) -> np.ndarray:
        """Parameters from the optimiser's unit cube [0, 1]^n."""
        b = self.bounds
        return b[:, 0] + np.clip(np.asarray(z, dtype=float), 0.0, 1.0) * (b[:, 1] - b[:, 0])

    def to_unit(self, x) -> np.ndarray:
        b = self.bounds
        return (np.asarray(x, dtype=float) - b[:, 0]) / (b[:, 1] - b[:, 0])

    def geometry(self, x):
        """The geometry of physical parameters ``x``."""
        return SymmetricGeometry.from_vector(x) if self.symmetric else LegGeometry.from_vector(x)

    # ---------------------------------------------------------- samples
    def _draw(self):
        """Pose samples relative to home (rotations relative to the home
        orientation, position offsets): ``home`` the position sphere at the
        home orientation (60 % on its surface); ``orient`` the tilt/torsion
        set over the orientation sphere enlarged by the targets'
        ``orientation_margin``: a random part (30 % on the surface, 30 % at
        the 6D corners) and a structured part, ``shell_samples`` Fibonacci
        points on its surface (a third of them at 0.8 of its radius) times
        full tilt at 24 azimuths with 5 torsions from -max to +max (the
        poses the dense check finds hardest: the legs' reach and elbows near
        the top, the cranks against the base plate at the bottom);
        ``goal`` the same set over the goal sphere, a third at random and
        two thirds points of its surface times full tilt at 12 azimuths
        with torsion -max, 0, +max."""
        rng = np.random.default_rng(self.seed)
        t = self.targets
        n = self.n_samples
        R0, p0 = self.template.home.rotation, self.template.home.translation
        rel = lambda RP: (R0.T @ RP[0], RP[1] - p0)  # noqa: E731
        home = rel(TargetWorkspace(t.position_radius, 0.0, 0.0).sample(self.template, n // 4, rng,
                                                                        boundary_fraction=0.6))

        def mixed(radius, n_random, k, corners):
            Rr, Pr = rel(TargetWorkspace(radius, t.tilt, t.torsion).sample(
                self.template, n_random, rng, boundary_fraction=0.3, corner_fraction=0.3))
            v = fibonacci_sphere(k, rng.uniform(0, 2 * math.pi))
            v *= radius * np.where(np.arange(k) % 3 == 2, 0.8, 1.0)[:, None]     # a third on an inner shell
            Rs = np.tile(corners, (k, 1, 1))
            Ps = np.repeat(v, len(corners), axis=0)
            return np.concatenate([Rr, Rs]), np.concatenate([Pr, Ps])

        full_tilt = tilt_torsion_set(t.tilt, t.torsion, n_azimuth=24, n_tilt=1, n_torsion=5)[1:]   # (120, 3, 3)
        corners = tilt_torsion_set(t.tilt, t.torsion, n_azimuth=12, n_tilt=1, n_torsion=3)[1:]     # (36, 3, 3)
        goal = n // 4
        return {"home": home,
                "orient": mixed(t.orientation_radius + t.orientation_margin, n // 6, self.shell_samples, full_tilt),
                "goal": mixed(t.goal_radius, goal - 2 * goal // 3, max(2, (2 * goal // 3) // len(corners)), corners)}

    # ---------------------------------------------------------- evaluation
    def design(self, x, name: str | None = None, source: str = "<synthesis>", dense: bool = False) -> Design:
        """The candidate design of physical parameters ``x``, its sockets
        centred on the distal directions it needs: over the samples (what
        the search sees), or with ``dense`` over the poses the verification
        checks (grids of 1 cm over the position sphere at the home
        orientation and over the orientation sphere times
        workspace.tilt_torsion_set, and the orientation set of
        :func:`verify_design`'s shells on points 5 mm apart over the
        sphere the search samples it on), which is how the final design is
        written."""
        d = build_design(self.geometry(x), self.template, name=name, source=source)
        if dense:
            t = self.targets
            Ph, inside, _ = ball_grid(d, t.position_radius, 0.01)
            Po, inside_o, _ = ball_grid(d, t.orientation_radius, 0.01)
            rot = d.home.rotation @ tilt_torsion_set(t.tilt, t.torsion)
            Po = Po[inside_o]
            Ps = shell_points(d, t.orientation_radius + t.orientation_margin, 0.005)
            rot_s = d.home.rotation @ tilt_torsion_set(t.tilt, t.torsion, **SHELL_ORIENTATIONS)
            R = np.concatenate([np.broadcast_to(d.home.rotation, (int(inside.sum()), 3, 3)),
                                np.tile(rot, (len(Po), 1, 1)), np.tile(rot_s, (len(Ps), 1, 1))])
            P = np.concatenate([Ph[inside], np.repeat(Po, len(rot), axis=0), np.repeat(Ps, len(rot_s), axis=0)])
        else:
            R, P = self.poses(d)
        dl, reach = [], []
        for s0 in range(0, len(P), 50_000):                                        # blocks: bounded temporaries
            s = leg_state_batch(d, R[s0:s0 + 50_000], P[s0:s0 + 50_000])
            dl.append(-np.einsum("nji,nkj->nki", R[s0:s0 + 50_000], s.cmb))          # C -> B in the platform frame
            reach.append(s.reach_margin >= 0)
        dl, reach = np.concatenate(dl), np.concatenate(reach)
        dl /= np.linalg.norm(dl, axis=-1, keepdims=True)
        return d.replace(ball_axis=read_only_copy(socket_axes(dl[reach] if reach.any() else dl)))

    def poses(self, d: Design, names=("home", "orient")):
        """Rotations (N, 3, 3) and positions (N, 3), base frame, of the named sample sets for design ``d``."""
        R = np.concatenate([self.samples[k][0] for k in names])
        P = np.concatenate([self.samples[k][1] for k in names]) + d.home.translation
        return d.home.rotation @ R, P

    def metrics(self, x) -> dict:
        """Worst values over the samples of every criterion (see the module
        docstring), the margins, the goal fraction and the cost."""
        try:
            d = self.design(x)
        except (DesignError, np.linalg.LinAlgError, FloatingPointError):
            return {"cost": BAD, "valid": False}
        t = self.targets
        out = {"valid": True}
        terms = []
        lim = d.limits
        for name in ("home", "orient", "goal"):
            R, P = self.poses(d, (name,))
            m = _criteria(d, R, P, need_force=(name == "home"), need_clearance=(name != "goal"))
            if name == "goal":
                ok = ((m["k_signed"] > t.k_threshold) & (m["sigma_signed"] > t.sigma_threshold)
                      & (m["theta_max"] <= lim.theta[0, 1]) & (m["elbow_min"] >= lim.elbow[0])
                      & (m["elbow_max"] <= lim.elbow[1]) & (m["cone"] <= lim.ball_cone))
                out["goal_fraction"] = float(ok.mean())
                continue
            w = {k: float(np.min(v)) if k not in ("theta_max", "elbow_max", "cone") else float(np.max(v))
                 for k, v in m.items()}
            out.update({f"{name}_{k}": v for k, v in w.items()})
            terms += [(w["k_signed"] - t.k_threshold) / 0.2, (w["sigma_signed"] - t.sigma_threshold) / 0.1,
                      (lim.theta[0, 1] - w["theta_max"]) / 0.5, (w["elbow_min"] - lim.elbow[0] - t.elbow_margin) / 0.3,
                      (lim.elbow[1] - t.elbow_margin - w["elbow_max"]) / 0.3,
                      (lim.ball_cone - t.cone_margin - w["cone"]) / 0.2,
                      (w["clearance"] - t.clearance) / 0.003]
            if name == "home":
                terms.append((w["force"] - t.force - t.force_margin) / (0.5 * t.force))
        terms = np.array(terms)
        soft = -np.log(np.exp(-8.0 * terms).sum()) / 8.0
        out["softmin"] = float(soft)
        out["worst_margin"] = float(terms.min())
        out["home_height"] = float(d.home.translation[2])
        out["cost"] = float(-(terms.min() + 0.2 * soft) - 0.3 * out["goal_fraction"]
                            + 0.3 * max(0.0, out["home_height"] - t.max_height) / 0.05)
        return out

    def cost(self, z) -> float:
        """The score of a point of the unit cube (what the optimiser sees)."""
        return float(self.metrics(self.to_physical(z))["cost"])


def socket_axes(directions: np.ndarray, iterations: int = 50) -> np.ndarray:
    """Per leg, the axis of the narrowest cone that holds the unit distal
    directions ``directions`` (N, 6, 3) (platform frame): Badoiu-Clarkson
    iterations (move the axis towards the farthest direction by 1/(k+2)),
    started from the mean direction.  Returns (6, 3) unit axes."""
    ax = directions.mean(0)
    ax /= np.linalg.norm(ax, axis=1, keepdims=True)
    for k in range(iterations):
        cos = np.einsum("nij,ij->ni", directions, ax)
        far = directions[cos.argmin(0), np.arange(directions.shape[1])]
        ax = ax + (far - ax) / (k + 2)
        ax /= np.linalg.norm(ax, axis=1, keepdims=True)
    return ax


def _criteria(d: Design, R, P, *, need_force: bool, need_clearance: bool) -> dict:
    """Per-pose continuous criteria of a sample block (arrays (N,))."""
    s = leg_state_batch(d, R, P)
    k = d.legs
    m = s.reach_margin
    out = {"k_signed": np.sign(m) * np.sqrt(np.abs(m))}
    sig = np.linalg.svd(dimensionless_jacobian(d, s.J), compute_uv=False)[:, -1]
    det = np.linalg.det(s.J)
    out["sigma_signed"] = np.where(np.sign(det) == d.legs.home_det_sign, sig, -sig)
    out["theta_max"] = np.abs(s.theta).max(1)
    cos_el = np.clip(-np.einsum("nij,nij->ni", s.bma, s.cmb) / (k.blen * k.h), -1, 1)
    out["elbow_min"], out["elbow_max"] = np.arccos(cos_el.max(1)), np.arccos(cos_el.min(1))
    cc = np.clip(-np.einsum("nij,nij->ni", s.Rax, s.cmb) / k.h, -1, 1)
    out["cone"] = np.arccos(cc.min(1))
    if need_clearance:
        b = d.a + s.bma
        c = b + s.cmb
        cl = clearances(d, b, c, P, R)
        out["clearance"] = np.minimum.reduce([cl["links"], cl["link_motor"], cl["base_plate"],
                                              cl["platform_tool"], np.full(len(P), cl["motors"])])
    if need_force:
        with np.errstate(all="ignore"):
            try:
                out["force"] = guaranteed_force_moment(s, d.motor.continuous_torque)[0]
            except np.linalg.LinAlgError:
                out["force"] = np.zeros(len(P))
        out["force"] = np.where(m >= 0, out["force"], 0.0)
    return out


# ------------------------------------------------------------------ evaluators
_WORKER_PROBLEM: Problem | None = None


def _init_worker(problem: Problem):
    global _WORKER_PROBLEM
    _WORKER_PROBLEM = problem


def _worker_cost(z) -> float:
    return _WORKER_PROBLEM.cost(z)


def _cost_of(z, problem: Problem) -> float:
    return problem.cost(z)


class SerialEvaluator:
    """Evaluate candidates one after the other in this process."""

    def __init__(self, problem: Problem):
        self.problem = problem

    def map(self, Z) -> list[float]:
        return [self.problem.cost(z) for z in Z]

    def close(self):
        pass


class ProcessEvaluator:
    """Evaluate candidates in a local process pool of ``workers`` processes
    (default: the number of CPUs); the problem is sent once to each."""

    def __init__(self, problem: Problem, workers: int | None = None):
        self.problem = problem
        self.workers = int(workers or os.cpu_count() or 1)
        self.pool = ProcessPoolExecutor(max_workers=self.workers, initializer=_init_worker, initargs=(problem,))

    def map(self, Z) -> list[float]:
        return list(self.pool.map(_worker_cost, [np.asarray(z) for z in Z], chunksize=1))

    def close(self):
        self.pool.shutdown()


class DaskEvaluator:
    """Evaluate candidates on a Dask distributed cluster: ``address`` of its
    scheduler (e.g. ``tcp://127.0.0.1:8786``) or a ``distributed.Client``.
    The problem is scattered to every worker once."""

    def __init__(self, problem: Problem, address, timeout: float = 10.0):
        from distributed import Client
        self.problem = problem
        self._own = not isinstance(address, Client)
        if self._own:
            try:
                self.client = Client(address, timeout=timeout)
            except (OSError, TimeoutError) as e:
                raise SchedulerUnreachable(f"cannot reach the Dask scheduler at {address} within {timeout:g} s "
                                           f"({type(e).__name__}: {e}); start it (dask scheduler) or check "
                                           "the address, or use the local process pool") from None
        else:
            self.client = address
        self._problem_future = self.client.scatter(problem, broadcast=True)

    def map(self, Z) -> list[float]:
        futures = self.client.map(_cost_of, [np.asarray(z) for z in Z], problem=self._problem_future, pure=False)
        return [float(v) for v in self.client.gather(futures)]

    def close(self):
        if self._own:
            self.client.close()


# ------------------------------------------------------------------ the search
@dataclass
class SynthesisResult:
    """Best parameters found (physical ``x`` and the geometry), their
    metrics, the number of evaluations, the best cost after each generation,
    the settings of the run."""
    x: np.ndarray
    geometry: object
    metrics: dict
    evaluations: int
    history: list
    settings: dict


def synthesise(problem: Problem, *, max_evaluations: int = 3000, popsize: int | None = None,
               sigma0: float = 0.25, restarts: int = 1, evaluator=None, progress: bool = True,
               callback: Callable | None = None) -> SynthesisResult:
    """CMA-ES over the unit cube of the problem's parameters, ``restarts``
    restarts with doubled population (IPOP), within ``max_evaluations`` in
    all.  The first run starts from the problem's ``start`` if it has one
    (the free per-leg search always does), the others from points drawn from
    the problem's seed.  ``evaluator``: a SerialEvaluator (default),
    ProcessEvaluator or DaskEvaluator."""
    import cma
    ev = evaluator or SerialEvaluator(problem)
    n = problem.dimension
    rng = np.random.default_rng(problem.seed + 7919)
    best_z, best_f, history, used = None, math.inf, [], 0
    bar = None
    if progress:
        from tqdm import tqdm
        bar = tqdm(total=max_evaluations, desc="design synthesis", unit="design")
    lam0 = popsize or (4 + int(3 * math.log(n)))
    if problem.start is not None:              # the start itself competes: a refinement never ends worse
        z_start = problem.to_unit(problem.start)
        best_f, best_z, used = float(ev.map([z_start])[0]), z_start, 1
        history.append(best_f)
    for r in range(restarts + 1):
        if used >= max_evaluations:
            break
        if r == 0 and problem.start is not None:
            z0 = problem.to_unit(problem.start)
        else:
            z0 = rng.uniform(0.2, 0.8, n)
        opts = {"seed": int(problem.seed) * 100 + r + 1, "bounds": [0.0, 1.0], "popsize": lam0 * 2 ** r,
                "verbose": -9, "maxfevals": max_evaluations - used, "tolfun": 1e-7, "tolx": 1e-6}
        es = cma.CMAEvolutionStrategy(list(z0), sigma0 if r or problem.start is None else sigma0 / 2, opts)
        while not es.stop() and used < max_evaluations:
            Z = es.ask()
            f = ev.map(Z)
            es.tell(Z, f)
            used += len(Z)
            i = int(np.argmin(f))
            if f[i] < best_f:
                best_f, best_z = float(f[i]), np.array(Z[i])
            history.append(best_f)
            if bar is not None:
                bar.update(len(Z))
                bar.set_postfix(best=f"{best_f:.3f}", restart=r)
            if callback is not None:
                callback(used, best_f)
    if bar is not None:
        bar.close()
    x = problem.to_physical(best_z)
    settings = {"seed": problem.seed, "symmetric": problem.symmetric, "max_evaluations": max_evaluations,
                "popsize": lam0, "sigma0": sigma0, "restarts": restarts, "n_samples": problem.n_samples,
                "targets": problem.targets.as_dict()}
    return SynthesisResult(x, problem.geometry(x), problem.metrics(x), used, history, settings)


# ------------------------------------------------------------------ verification
@dataclass
class Verification:
    """The targets checked with the full tools on a design.

    ``home_useful_fraction``: share of the grid points of the position
    sphere, at the home orientation, that are useful (classify) and free of
    interference (coal), and ``home_connected`` whether they form one region
    around home; ``orientation_radius``: the largest sphere (m) throughout
    which the tilt/torsion set is useful and free of interference
    (workspace.orientation_sphere_by_shells, bisection on shells; without
    coal, interference is left out), ``orientation`` that check in full
    (:meth:`workspace.OrientationSphere.as_dict`: the radius without
    interference, the first failing shell and what fails there, the
    resolutions); ``orientation_failing`` the share of the poses of the set
    over the goal sphere (1 cm grid) failing each criterion (why it stops);
    ``min_force`` / ``min_moment``: guaranteed in every direction over the
    position sphere at home orientation (N, Nm); ``met``: per target."""
    home_useful_fraction: float
    home_connected: bool
    home_failing: dict
    interference_points: int
    orientation_radius: float
    orientation_failing: dict
    min_force: float
    min_moment: float
    met: dict
    settings: dict
    orientation: dict = field(default_factory=dict)

    def as_dict(self):
        return asdict(self)


def verify_design(design: Design, targets: Targets = Targets(), *, spacing: float = 0.004,
                  orientation_spacing: float = 0.01, coal: bool = True, progress: bool = False,
                  shells: dict | None = None) -> Verification:
    """Check ``design`` against ``targets`` with urs6_pin.analysis.workspace (grid of
    ``spacing`` m over the position sphere; the orientation sphere by
    workspace.orientation_sphere_by_shells with 0.5 mm radial resolution,
    points 5 mm apart, the set of :data:`SHELL_ORIENTATIONS`, up to 1 cm
    beyond the goal sphere; ``shells`` overrides its keywords; the failing
    shares on a grid of ``orientation_spacing``) and coal (interference at
    home orientation and on the shells, where the capsule clearances come
    within 1 mm: they bound coal's distance from below, so nothing is
    missed)."""
    t = targets
    P, inside, shape = ball_grid(design, t.position_radius, spacing)
    cls = classify(design, design.home.rotation, P, sigma_threshold=t.sigma_threshold, k_threshold=t.k_threshold)
    failing = WorkspaceClassification(*[f[inside] for f in cls]).failing()
    ok = cls.ok & inside
    n_coll = 0
    if coal:
        idx = np.flatnonzero(ok)
        free = interference_free(design, design.home.rotation, P[idx], margin=0.0, progress=progress, screen=1e-3)
        n_coll = int((~free).sum())
        ok[idx[~free]] = False
    region = useful_region(ok | ~inside, shape) & inside.reshape(shape)
    frac = float(ok[inside].mean())
    pm = pose_measures(design, design.home.rotation, P[inside])
    reach = pm.reach_margin >= 0
    f, mo = np.where(reach, pm.force, 0.0), np.where(reach, pm.moment, 0.0)     # out of reach: nothing
    kw = dict(SHELL_ORIENTATIONS, max_radius=t.goal_radius + 0.01, radial_resolution=0.5e-3, point_spacing=5e-3)
    kw.update(shells or {})
    sphere = orientation_sphere_by_shells(design, t.tilt, t.torsion, interference=coal,
                                          sigma_threshold=t.sigma_threshold, k_threshold=t.k_threshold, **kw)
    # why it stops: the criteria failing over the orientation set within the goal sphere
    rot = design.home.rotation @ tilt_torsion_set(t.tilt, t.torsion)
    Pg, inside_g, _ = ball_grid(design, t.goal_radius, orientation_spacing)
    Pg = Pg[inside_g]
    orientation_failing = classify(design, np.tile(rot, (len(Pg), 1, 1)), np.repeat(Pg, len(rot), axis=0),
                                   sigma_threshold=t.sigma_threshold, k_threshold=t.k_threshold).failing()
    eps = 1e-9                                          # radii are multiples of the radial resolution
    met = {"home_sphere_useful": frac == 1.0 and bool(region[inside.reshape(shape)].all()),
           "orientation_sphere": sphere.radius >= t.orientation_radius - eps,
           "orientation_goal": sphere.radius >= t.goal_radius - eps,
           "force": float(f.min()) >= t.force}
    return Verification(frac, bool(region[inside.reshape(shape)].all()), failing, n_coll, sphere.radius,
                        orientation_failing, float(f.min()), float(mo.min()), met,
                        {"spacing": spacing, "orientation_spacing": orientation_spacing, "coal": coal,
                         "targets": t.as_dict()}, sphere.as_dict())


# ------------------------------------------------------------------ outputs
def write_outputs(result: SynthesisResult, problem: Problem, out_dir, *, name: str = "urs6-synthesised",
                  verification: Verification | None = None, command: str = "", design: Design | None = None) -> dict:
    """Write ``design.yaml``, ``report.json`` and ``report.md`` to
    ``out_dir``; returns their paths.  ``design``: the written design if
    already built (``problem.design(result.x, name=name, dense=True)``)."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    d = problem.design(result.x, name=name, dense=True) if design is None else design
    d = d.replace(source=str(out / "design.yaml"))
    geo = result.geometry.as_dict()
    header = (f"Geometry from the design synthesis (urs6_pin.analysis.synthesis, CMA-ES), seed {problem.seed}:\n"
              f"  {command or 'urs6 design'}\n"
              f"{'three-fold symmetric' if problem.symmetric else 'free per leg'} parameters (m, rad):\n"
              + "\n".join(f"  {k} = {v}" for k, v in geo.items())
              + "\nSee report.md beside the synthesis output for the targets and what was reached.")
    write_design(d, out / "design.yaml", header)
    lim = problem.template.limits
    limits = {"theta_deg": float(np.degrees(lim.theta[0, 1])), "elbow_deg": [float(np.degrees(e)) for e in lim.elbow],
              "ball_cone_deg": float(np.degrees(lim.ball_cone)),
              "theta_stops_deg": np.degrees(lim.theta).tolist()}     # per motor [lower, upper], the check's
    try:                                                 # the paper's figure 6, to compare with it
        _, tau = load_torques_along_vertical(d, 3.0, 0.06)
        worst = {k: float(np.abs(v).max()) for k, v in tau.items()}
        top = max(worst, key=worst.get)
        fig6 = {"load": 3.0, "span": 0.06, "worst": worst[top], "worst_direction": top, "minus_x": worst["-X"]}
    except Urs6Error as e:                               # the vertical line leaves the workspace
        fig6 = {"load": 3.0, "span": 0.06, "error": str(e)}
    rep = {"command": command, "settings": result.settings, "limits": limits, "geometry": geo, "x": list(map(float, result.x)),
           "metrics": result.metrics, "evaluations": result.evaluations, "history": result.history,
           "verification": None if verification is None else verification.as_dict(), "figure6": fig6}
    (out / "report.json").write_text(json.dumps(rep, indent=1, default=float))
    (out / "report.md").write_text(_report_md(rep))
    return {"design": out / "design.yaml", "json": out / "report.json", "md": out / "report.md"}


def _report_md(rep: dict) -> str:
    m, t, L = rep["metrics"], rep["settings"]["targets"], rep["limits"]
    deg = math.degrees
    lines = ["# Design synthesis report", "", f"Command: `{rep['command']}`", "",
             f"Seed {rep['settings']['seed']}, {rep['evaluations']} evaluations, "
             f"{'three-fold symmetric' if rep['settings']['symmetric'] else 'free per-leg'} parameters.", "",
             "## Worst values over the synthesis samples", "",
             "(with the sockets centred on the samples; the written design centres them on the poses of the "
             "dense check below, `Problem.design(x, dense=True)`)", "",
             "| criterion | 12 cm sphere, home orientation | tilt/torsion set | limit |", "|---|---|---|---|"]
    if m.get("valid"):
        same = float
        rows = [("min \\|K_ii\\|/(b h)", "k_signed", same, f"> {t['k_threshold']}"),
                ("sigma_min (dimensionless J)", "sigma_signed", same, f"> {t['sigma_threshold']}"),
                ("max \\|theta\\| (deg)", "theta_max", deg, f"<= {L['theta_deg']:.0f}"),
                ("elbow min (deg)", "elbow_min", deg, f">= {L['elbow_deg'][0]:.0f}"),
                ("elbow max (deg)", "elbow_max", deg, f"<= {L['elbow_deg'][1]:.0f}"),
                ("ball cone (deg)", "cone", deg, f"<= {L['ball_cone_deg']:.0f}"),
                ("clearance (mm)", "clearance", lambda v: v * 1e3, f">= {t['clearance'] * 1e3:.1f}")]
        for label, key, f, limit in rows:
            lines.append(f"| {label} | {f(m['home_' + key]):.3f} | {f(m['orient_' + key]):.3f} | {limit} |")
        lower = np.array(L.get("theta_stops_deg", [[-L["theta_deg"], L["theta_deg"]]]))[:, 0]
        if (lower != -L["theta_deg"]).any():
            lines += ["", f"The search bounds \\|theta\\| by the upper stop ({L['theta_deg']:.0f} deg) alone; the lower "
                      f"stops ({', '.join(f'{v:g}' for v in sorted(set(lower.tolist())))} deg, chosen after the search) "
                      "bind only in the check with the full tools below (`theta_ok`)."]
        lines += ["", f"Guaranteed force at home orientation: {m['home_force']:.2f} N (target {t['force']:.1f} N).",
                  f"Share of the stretch-goal samples (12 cm sphere with tilt and torsion) passing: "
                  f"{100 * m['goal_fraction']:.1f} %.", f"Worst normalised margin: {m['worst_margin']:.3f} "
                  "(>= 0: every sampled target met)."]
    v = rep.get("verification")
    if v:
        lines += ["", "## Checked with the full tools", "",
                  f"- 12 cm sphere at home orientation: {100 * v['home_useful_fraction']:.2f} % of the grid points "
                  f"useful (spacing {v['settings']['spacing'] * 1e3:.0f} mm, coal {v['settings']['coal']}, "
                  f"{v['interference_points']} points in interference); one connected region: {v['home_connected']}.",
                  ] + _orientation_md(v, t) + [
                  f"- guaranteed in every direction over the 12 cm sphere at home orientation: "
                  f"{v['min_force']:.2f} N and {v['min_moment']:.3f} Nm (target {t['force']:.0f} N).",
                  "", "| target | met |", "|---|---|"] + [f"| {k} | {'yes' if ok else '**no**'} |"
                                                        for k, ok in v["met"].items()]
        if not all(v["met"].values()):
            of = v["orientation_failing"]
            lines += ["", "## Where a target is not met, and why", ""]
            if not v["met"]["orientation_goal"] or not v["met"]["orientation_sphere"]:
                limits = {k: f for k, f in of.items() if k not in ("reachable", "strong")}
                lines += [f"The tilt/torsion set holds within {200 * v['orientation_radius']:.1f} cm. Over the "
                          f"{200 * t['goal_radius']:.0f} cm sphere, {100 * of['reachable']:.2f} % of its poses are "
                          "out of reach of some leg, and of the reachable ones these fail a limit or the "
                          "regularity margins (shares of all poses, a pose may fail several): "
                          + ", ".join(f"{k} {100 * (f - of['reachable']):.2f} %" for k, f in limits.items()) + ".",
                          "`figures/orientation_failures.png` shows where, and which criterion fails first at "
                          "each position; `figures/orientation_map.png` the tilt and torsion ranges over a "
                          "slice; `figures/force_map.png` the force the search balances them against."]
            if not v["met"]["force"]:
                lines += [f"The guaranteed force is {v['min_force']:.2f} N against {t['force']:.1f} N: "
                          "`figures/force_map.png`."]
            if not v["met"]["home_sphere_useful"]:
                lines += ["Failing criteria over the 12 cm sphere at home orientation: "
                          + ", ".join(f"{k} {100 * f:.2f} %" for k, f in v["home_failing"].items() if f > 0) + "."]
        lines += _paper_md(rep, v, t)
    return "\n".join(lines) + "\n"


def _orientation_md(v: dict, t: dict) -> list:
    """The report's lines on the orientation sphere (the shells' check)."""
    deg = math.degrees
    o = v.get("orientation") or {}
    tilt, tor = deg(t["tilt"]), deg(t["torsion"])
    if not o:
        return [f"- tilt +-{tilt:.0f} deg and torsion +-{tor:.0f} deg hold throughout a sphere of "
                f"{200 * v['orientation_radius']:.1f} cm diameter."]
    st = o["settings"]
    coal = "interference counted (coal)" if o["interference"] else "interference not counted"
    top = " (the largest checked: at least)" if o["failing_radius"] is None else ""
    out = [f"- tilt +-{tilt:.0f} deg (any azimuth) with torsion +-{tor:.0f} deg hold throughout a sphere of "
           f"{200 * o['radius']:.1f} cm diameter{top}, {coal}; {200 * o['kinematic_radius']:.1f} cm without "
           f"interference (target {200 * t['orientation_radius']:.0f} cm, goal {200 * t['goal_radius']:.0f} cm).",
           f"  Resolution: bisection on spherical shells to {st['radial_resolution'] * 1e3:.1f} mm of radius, "
           f"every shell {st['inner_step'] * 1e3:.0f} mm apart checked from the centre out, points about "
           f"{st['point_spacing'] * 1e3:.0f} mm apart on each shell; at every point {st['n_orientations']} "
           f"orientations: {st['n_azimuth']} azimuths ({deg(st['azimuth_step']):.0f} deg apart) x {st['n_tilt']} "
           f"tilts ({deg(st['tilt_step']):.0f} deg steps up to {tilt:.0f} deg) x {st['n_torsion']} torsions "
           f"({deg(st['torsion_step']):.0f} deg steps from -{tor:.0f} to +{tor:.0f} deg), the corners full tilt x "
           f"full torsion included, and home orientation; {o['shells']} shells, {o['poses']:,} poses, coal on the "
           f"{o['coal_poses']:,} whose capsule clearance was below {st['screen_margin'] * 1e3:.0f} mm."]
    if o["failing_radius"] is not None:
        out.append(f"  What fails on the first failing shell ({200 * o['failing_radius']:.2f} cm diameter), the "
                   "worst pose of each criterion (leg indices 0..5, offsets from home; azimuth, tilt and torsion "
                   "from home orientation):")
        out += [f"  - {_failure_text(f)}" for f in o["failures"]]
        if o["interference"] and o["radius"] < o["kinematic_radius"] and o["kinematic_failures"]:
            out.append("  Without interference the first failing shell is at "
                       f"{200 * o['kinematic_failing_radius']:.2f} cm diameter:")
            out += [f"  - {_failure_text(f)}" for f in o["kinematic_failures"]]
    return out


def _failure_text(f: dict) -> str:
    deg = math.degrees
    o = np.asarray(f["offset"]) * 100
    if f["criterion"] in ("motor range", "elbow", "cone"):
        val = f"{deg(f['value']):.2f} deg (limit {deg(f['limit']):.1f} deg)"
    elif f["criterion"] == "interference":
        val = f"{f['value'] * 1e3:.2f} mm (coal distance)"
    else:
        val = f"{f['value']:.4g} (limit {f['limit']:.4g})"
    leg = "" if f["leg"] is None else f"leg index {f['leg']}, "
    return (f"{f['criterion']}, {f['detail']}: {leg}{val} at ({o[0]:.2f}, {o[1]:.2f}, {o[2]:.2f}) cm, azimuth "
            f"{deg(f['azimuth']):.0f} deg, tilt {deg(f['tilt']):.0f} deg, torsion {deg(f['torsion']):+.0f} deg "
            f"({f['count']} poses of the shell)")


def _paper_md(rep: dict, v: dict, t: dict) -> list:
    """Where the design stands against the paper's robot (section 5)."""
    f6 = rep.get("figure6")
    if not f6:
        return []
    if "error" in f6:
        return ["", "## Against the paper", "", f"Figure 6 could not be computed: {f6['error']}"]
    ratio = f6["worst"] / PAPER_FIG6_TORQUE
    o = v.get("orientation") or {}
    radius = o.get("radius", v["orientation_radius"])
    return ["", "## Against the paper", "",
            "| | paper (Landure, Gosselin et al., section 5) | this design |", "|---|---|---|",
            f"| tilt +-{math.degrees(t['tilt']):.0f} deg with torsion +-{math.degrees(t['torsion']):.0f} deg | "
            f"'throughout the position workspace' (estimated) | throughout {200 * radius:.1f} cm, checked on shells "
            f"as above, of the {200 * t['position_radius']:.0f} cm position sphere |",
            f"| figure 6: worst motor torque holding {f6['load']:g} N along a vertical of "
            f"+-{100 * f6['span']:.0f} cm | a little over {PAPER_FIG6_TORQUE:g} Nm (-X) | {f6['worst']:.3f} Nm "
            f"({f6['worst_direction']}; {f6['minus_x']:.3f} Nm in -X) |",
            "",
            f"Per newton on the effector our motors work about {ratio:.1f} times as hard as the paper's (its "
            f"'a little over {PAPER_FIG6_TORQUE:g} Nm' read as {PAPER_FIG6_TORQUE:g} Nm); both use 1 Nm "
            "continuous motors (the paper's Maxon EC90 flat), so along that line the paper's robot holds about "
            f"{ratio:.1f} times our load. The paper states no force guaranteed in every direction and no "
            "orientation workspace checked on a grid, so these two figures are the comparison it allows."]

