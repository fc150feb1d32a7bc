"""The performance targets (docs/performance.md) beside the measured numbers.

A target is judged on the median wall time, as the target is stated; the
process CPU time is shown beside it, since on a shared machine wall time also
counts the other processes that ran on the benchmark core.
"""

from dataclasses import dataclass


@dataclass
class Verdict:
    target: str
    measured: str
    met: object           # on the median wall time: True, False or None (not measured)
    met_cpu: object = None  # the same judged on the median process CPU time


def _state(met):
    return {True: "met", False: "not met", None: "not measured"}[met]


def _straddle(summary, limit):
    """A note when the repetitions fall on both sides of the target."""
    if summary.low <= limit <= summary.high:
        return f"; the repetitions straddle the target (min {summary.low:.3g}, max {summary.high:.3g})"
    return ""


def judge(results):
    verdicts = []
    steps = {c.n_modes: c for c in results.get("step_costs") or []}
    c8 = steps.get(8)
    if c8 is not None:
        w, c = c8.ns_per_step.median, c8.ns_per_step_cpu.median
        verdicts.append(Verdict("internal step at n_modes = 8, dt = 1 ms: <= 2 us (aim 1 us)",
                                f"{w / 1e3:.2f} us wall, {c / 1e3:.2f} us CPU "
                                f"(real-time factor of the model alone {1e6 / w:.0f})"
                                f"{_straddle(c8.ns_per_step.scaled(1e-3), 2.0)}", w <= 2000.0,
                                c <= 2000.0))
    else:
        verdicts.append(Verdict("internal step at n_modes = 8, dt = 1 ms: <= 2 us (aim 1 us)", "-", None))

    api10 = [t for t in results.get("table") or [] if t.how.startswith("harness API") and abs(t.step - 1e-2) < 1e-12]
    if api10:
        t = api10[0]
        verdicts.append(Verdict("whole Table 1 through fmpy at 10 ms communication steps: < 2 s wall",
                                f"{t.wall_s.median:.2f} s wall, {t.cpu_s.median:.2f} s CPU (serial, one process)"
                                f"{_straddle(t.wall_s, 2.0)}",
                                t.wall_s.median < 2.0, t.cpu_s.median < 2.0))
    else:
        verdicts.append(Verdict("whole Table 1 through fmpy at 10 ms communication steps: < 2 s wall", "-", None))

    c12 = steps.get(12)
    if c12 is not None:
        verdicts.append(Verdict("initialization at n_modes = 12: < 50 ms",
                                f"{c12.init_ms.median:.1f} ms wall, {c12.init_ms_cpu.median:.1f} ms CPU"
                                f"{_straddle(c12.init_ms, 50.0)}",
                                c12.init_ms.median < 50.0, c12.init_ms_cpu.median < 50.0))
    else:
        verdicts.append(Verdict("initialization at n_modes = 12: < 50 ms", "-", None))

    accuracy = results.get("reference")
    if accuracy is not None and accuracy.matches:
        m = accuracy.matches[0]
        model = m.reference_s.median / m.fmu_model_s.median
        model_cpu = m.reference_cpu_s.median / m.fmu_model_cpu_s.median
        through_fmpy = m.reference_s.median / m.fmu_fmpy_s.median
        verdicts.append(Verdict("at least 1000 times faster than the Python reference at matched accuracy",
                                f"{model:.1f} x (model alone), {through_fmpy:.1f} x (through fmpy); "
                                f"{m.label}: {m.elements} element(s) per beam vs n_modes = {m.n_modes}",
                                model >= 1000.0, model_cpu >= 1000.0))
    else:
        verdicts.append(Verdict("at least 1000 times faster than the Python reference at matched accuracy",
                                "-", None))
    return verdicts


def table_lines(verdicts):
    lines = ["| target | measured (median) | on wall time | on CPU time |", "| --- | --- | --- | --- |"]
    lines += [f"| {v.target} | {v.measured} | {_state(v.met)} | {_state(v.met_cpu)} |" for v in verdicts]
    return lines
