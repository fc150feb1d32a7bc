"""The planner: the fastest rest-to-rest profile of the family that meets the
limits, found by simulating candidates through the FMU.

Variables, for each ramp shape: the start ramp (one for both drives, which
start together from rest at the same configuration) and each moving drive's
stop ramp, in periods of the local f1 (harness.motion.rest_to_rest times each
ramp to the f1 of the configurations it passes); for zv and zvd they are the
base ramps the shaper is applied to. The cruise speeds are the speed limits.
A variable's lower bound is the shortest ramp the drive's acceleration limit
allows at the highest f1 of the motion, its upper bound MAX_PERIODS.

Merit: the time to destination plus PENALTY seconds per 100 % by which a
limit is exceeded, so a run that breaks no limit always beats one that
does, by any margin, and an infeasible request ends at its least bad profile.
With a range of m_P, each candidate runs at its ends and its middle, and the
worst of the three counts. The search (harness.planning.search): a 2 x 2 grid
of start and stop ramps per shape in one set of runs, then a compass search
from the best grid point of the best shape.
"""

from dataclasses import dataclass, field, replace
import math

from harness.errors import HarnessError
from harness.master.frequency import FrequencyLookup, travel_map
from harness.motion import stages
from harness.motion.ramps import SHAPED, SHAPES, shaper_impulses
from harness.motion.rest_to_rest import RampSpec, rest_to_rest_motion, uniform_spec
from harness.planning.problem import DRIVE_LIMITS, VIBRATION_LIMITS
from harness.planning.search import grid, minimise

PENALTY = 10.0        # s of merit per 100 % excess over a limit
MAX_PERIODS = 4.0     # longest ramp searched [periods of f1]
STEP = 0.25           # first compass step [periods]
STEP_MIN = 0.01       # last compass step [periods], about 10 ms
SETTLE_PERIODS = 1.5  # settle window after the stop [periods of f1 at the destination]
MIN_SETTLE = 1.0      # s
DEFAULT_BUDGET = 40
GRID_PERIODS = {"linear": (0.5, 1.0), "scurve": (1.0, 2.0)}  # the |sinc| zeros sit at whole periods
NAIVE_RAMP = 0.2      # s: the default ramp of run/table, from rest


@dataclass
class Problem:
    """One planning request, ready to simulate."""
    name: str
    travel: object
    geometry: dict          # FMU parameters of the nominal run
    overrides: dict         # --set values (nominal m_P included when given)
    limits: object
    frequency_at: object    # FrequencyMap of the nominal run
    m_P_values: tuple = ()  # empty: the nominal m_P only
    zeta: float = 0.0
    settle: float = 2.0

    def variables(self):
        names = ["start"]
        if self.travel.D_P:
            names.append("stop_P")
        if self.travel.D_B:
            names.append("stop_B")
        return names


@dataclass
class Candidate:
    shape: str
    x: tuple
    spec: RampSpec = None
    motion: object = None
    time: float = math.inf
    values: dict = field(default_factory=dict)   # limited figures of merit, worst over m_P
    metrics: dict = field(default_factory=dict)  # all figures of merit, nominal run
    frequencies: dict = field(default_factory=dict)
    error: str = ""
    merit: float = math.inf

    def violations(self, limits):
        """[(limit name, value, limit)] exceeded."""
        out = []
        for name, (key, _, _, _) in {**VIBRATION_LIMITS, **DRIVE_LIMITS}.items():
            limit = getattr(limits, name)
            if limit is not None and key in self.values and self.values[key] > limit * (1 + 1e-9):
                out.append((name, self.values[key], limit))
        return out


def make_problem(name, fmu, travel, geometry, overrides, limits, m_P_range=None):
    """A Problem with its f1 map over the motion's configurations (nominal m_P,
    or the middle of the range) and its settle window."""
    overrides = dict(overrides)
    m_P_values = ()
    if m_P_range is not None:
        lo, hi = m_P_range
        mid = 0.5 * (lo + hi)
        m_P_values = (lo, mid, hi) if hi > lo else (lo,)
        overrides["m_P"] = mid
        geometry = dict(geometry, m_P=mid)
    lookup = FrequencyLookup(fmu, overrides)
    try:
        fmap = travel_map(lookup, travel)
    finally:
        lookup.close()
    f_end = fmap(travel.L2e0 + travel.D_B, travel.start + travel.D_P + travel.carried * travel.D_B)
    settle = max(MIN_SETTLE, SETTLE_PERIODS / f_end)
    return Problem(name, travel, geometry, overrides, limits, fmap, m_P_values,
                   float(geometry.get("zeta", 0.0) or 0.0), settle)


def _f_max(problem):
    return max(problem.frequency_at.corners())


def _force_needs(problem, factor):
    """{variable: shortest ramp [s]} that the drive-force limits allow where a ramp's forces
    follow from its own accelerations alone (docs/model.md#axial-load, the base at rest:
    F_drive_P = m_P (a_P + a_B on the telescopic beam), F_drive_B = m_2 a_B + F_drive_P on
    the telescopic beam; with more stages, docs/model.md#more-stages-loads, m_P (a_P + (k - 1) a_B)
    on stage k and sum_k (k - 1) m_k a_B): the start, where both drives ramp together over the same time,
    and each stop unless the other drive's stop may overlap it through the telescopic beam.
    The peak acceleration of a ramp is factor times its speed change over its duration.
    Elsewhere the simulated peaks hold the limits, through the merit."""
    limits, travel, g = problem.limits, problem.travel, problem.geometry
    m_P = max(problem.m_P_values or (g["m_P"],))
    m_2 = 0.0   # the telescopic stages' mass, each weighted by its acceleration factor k - 1
    for k in range(2, stages.n_stages(g) + 1):
        m_2 += g[f"rhoA{k}"] * g[f"L{k}"] * (k - 1)
    s_P = math.copysign(travel.V_P, travel.D_P) if travel.D_P else 0.0
    s_B = math.copysign(travel.V_B, travel.D_B) if travel.D_B else 0.0
    tele = 1.0 if travel.telescopic else 0.0
    carried = float(travel.carried)

    def force_P(a_P, a_B):
        return m_P * (a_P + carried * a_B)

    def force_B(a_P, a_B):
        return m_2 * a_B + tele * force_P(a_P, a_B)

    # Per unit peak acceleration factor / duration: each ramp's speed changes.
    ramps = {"start": (s_P, s_B)}
    # A stop alone sets its forces unless the other drive's stop can overlap it and
    # couple through the telescopic beam (its mass, or the mass riding on it).
    if not (travel.telescopic and s_B):
        ramps["stop_P"] = (s_P, 0.0)
    if not (travel.telescopic and s_P):
        ramps["stop_B"] = (0.0, s_B)
    needs = {"start": 0.0, "stop_P": 0.0, "stop_B": 0.0}
    for name, (d_P, d_B) in ramps.items():
        for limit, force in ((limits.F_P, force_P), (limits.F_B, force_B)):
            if limit is not None:
                needs[name] = max(needs[name], factor * abs(force(d_P, d_B)) / limit)
    return needs


def lower_bounds(problem, shape):
    """Shortest ramp per variable [periods] that the acceleration limits and, where a
    ramp alone sets it, the drive-force limits allow."""
    f = _f_max(problem)
    limits = problem.limits
    if shape == "linear":
        factor = 1.0
    elif shape == "scurve":
        factor = 2.0
    else:  # the base ramp of a shaper carries the largest impulse at most
        factor = max(a for _, a in shaper_impulses(shape, f, problem.zeta))
    forces = _force_needs(problem, factor)
    bounds = []
    for name in problem.variables():
        if name == "start":
            need = max(factor * problem.travel.V_P / limits.a_P if problem.travel.D_P else 0.0,
                       factor * problem.travel.V_B / limits.a_B if problem.travel.D_B else 0.0)
        elif name == "stop_P":
            need = factor * problem.travel.V_P / limits.a_P
        else:
            need = factor * problem.travel.V_B / limits.a_B
        need = max(need, forces[name])
        bounds.append(max(need * f, 0.02))
    return bounds


def spec_of(problem, shape, x):
    values = dict(zip(problem.variables(), x))
    stop_P = values.get("stop_P", values.get("stop_B"))
    stop_B = values.get("stop_B", stop_P)
    return RampSpec(shape, values["start"], stop_P, values["start"], stop_B, "period")


def candidate_motions(problem, candidate):
    """Build the candidate's Motion(s): one per m_P value (nominal first)."""
    spec = candidate.spec or spec_of(problem, candidate.shape, candidate.x)
    motion, frequencies, moves = rest_to_rest_motion(
        f"{problem.name} {spec.label()}", spec, problem.travel, problem.geometry, problem.frequency_at,
        problem.settle, problem.overrides, problem.zeta)
    candidate.spec, candidate.motion, candidate.frequencies = spec, motion, frequencies
    candidate.time = motion.t_arrival
    candidate.values = {"accel_P": moves["P"].peak_acceleration, "accel_B": moves["B"].peak_acceleration}
    motions = [motion]
    for m_P in problem.m_P_values:
        if m_P == problem.overrides.get("m_P"):
            continue
        motions.append(replace(motion, parameters=dict(motion.parameters, m_P=m_P)))
    return motions


def _limited(metrics):
    # The drive forces too (NaN for an FMU without them: plan_command refuses a force limit then).
    return {"u_dyn_p2p_settle": metrics["u_dyn_p2p_settle"],
            "u_dyn_p2p_motion": metrics["u_dyn_p2p_motion"],
            "a_tip_peak": max(metrics["a_tip_peak_motion"], metrics["a_tip_peak_settle"]),
            "F_drive_P_peak": metrics.get("F_drive_P_peak", math.nan),
            "F_drive_B_peak": metrics.get("F_drive_B_peak", math.nan)}


def merit(candidate, limits):
    if candidate.error:
        return math.inf
    excess = sum(value / limit - 1 for _, value, limit in candidate.violations(limits))
    return candidate.time + PENALTY * excess


def assess(problem, evaluator, candidates):
    """Simulate the candidates (every m_P of each) in one set of runs."""
    jobs, owners = [], []
    for c in candidates:
        try:
            motions = candidate_motions(problem, c)
        except HarnessError as exc:
            c.error = str(exc)
            continue
        jobs += motions
        owners += [c] * len(motions)
    results = evaluator.run(jobs)
    for c, (metrics, error) in zip(owners, results):
        if error:
            c.error = error
            continue
        if not c.metrics:
            c.metrics = metrics
        for key, value in _limited(metrics).items():
            c.values[key] = max(c.values.get(key, -math.inf), value)
    for c in candidates:
        c.merit = merit(c, problem.limits)
    return candidates


@dataclass
class PlanResult:
    best: Candidate
    best_of_shape: dict      # shape -> Candidate
    candidates: list
    feasible: bool
    shortfalls: list         # [(limit name, best achievable value, limit)] when infeasible


def plan(problem, evaluator, shapes=SHAPES, budget=DEFAULT_BUDGET):
    """Search every shape's grid, refine the best shape by compass search."""
    for s in shapes:
        if s not in SHAPES:
            raise HarnessError(f"unknown ramp shape '{s}' (known: {', '.join(SHAPES)})")
    if budget < 4 * len(shapes):
        raise HarnessError(f"--budget must be at least {4 * len(shapes)} runs for {len(shapes)} shapes, got {budget}")
    every = []
    bounds = {s: lower_bounds(problem, s) for s in shapes}
    starts = {}
    for shape in shapes:
        lo = bounds[shape]
        if shape in SHAPED:
            axis = lambda b: (b, b + STEP)
        else:
            axis = lambda b, g=GRID_PERIODS[shape]: tuple(sorted({max(b, v) for v in g}))
        start_axis = axis(lo[0])
        stop_axis = axis(max(lo[1:]))
        starts[shape] = [(a,) + (b,) * (len(lo) - 1) for a, b in grid([start_axis, stop_axis])]
    first = [Candidate(shape, tuple(x)) for shape in shapes for x in starts[shape]]
    every += assess(problem, evaluator, first)
    best_shape = min(first, key=lambda c: c.merit).shape
    lower = bounds[best_shape]
    upper = [MAX_PERIODS] * len(lower)

    def merit_of(points):
        fresh = [Candidate(best_shape, tuple(p)) for p in points]
        assess(problem, evaluator, fresh)
        every.extend(fresh)
        return [c.merit for c in fresh]

    # The grid's runs of this shape are the search's start; they are not run again.
    seed = [c.x for c in first if c.shape == best_shape]
    remaining = budget - len(first) + len(seed)
    cached = {tuple(round(v, 9) for v in c.x): c.merit for c in first if c.shape == best_shape}

    def merit_with_seed(points):
        out, todo = [None] * len(points), []
        for i, p in enumerate(points):
            key = tuple(round(v, 9) for v in p)
            if key in cached:
                out[i] = cached.pop(key)
            else:
                todo.append(i)
        for i, m in zip(todo, merit_of([points[i] for i in todo]) if todo else []):
            out[i] = m
        return out

    minimise(merit_with_seed, seed, lower, upper, [STEP] * len(lower), [STEP_MIN] * len(lower), remaining)
    ranked = sorted((c for c in every if math.isfinite(c.merit)), key=lambda c: c.merit)
    if not ranked:
        errors = sorted({c.error for c in every if c.error})
        raise HarnessError(f"no candidate profile could be run: {errors[0] if errors else 'unknown error'}")
    best = ranked[0]
    best_of_shape = {}
    for c in ranked:
        best_of_shape.setdefault(c.shape, c)
    violated = best.violations(problem.limits)
    shortfalls = []
    for name, _, limit in violated:
        key = {**VIBRATION_LIMITS, **DRIVE_LIMITS}[name][0]
        achievable = min(c.values[key] for c in ranked if key in c.values)
        shortfalls.append((name, achievable, limit))
    return PlanResult(best, best_of_shape, every, not violated, shortfalls)


def naive_candidate():
    """Both drives with the 0.2 s linear ramps of `run`, from rest to rest."""
    return Candidate("linear", (), spec=uniform_spec("linear", NAIVE_RAMP, NAIVE_RAMP))


def timed_candidate(problem):
    """Linear ramps of one period of the local f1 on both drives (the |sinc| zero)."""
    return Candidate("linear", (1.0,) * len(problem.variables()))
