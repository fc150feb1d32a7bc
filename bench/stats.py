"""The median of repeated timings and their spread, and how they are printed."""

from dataclasses import dataclass
import statistics


@dataclass(frozen=True)
class Summary:
    median: float
    low: float     # smallest sample
    high: float    # largest sample
    q1: float
    q3: float
    n: int

    def scaled(self, factor):
        return Summary(self.median * factor, self.low * factor, self.high * factor,
                       self.q1 * factor, self.q3 * factor, self.n)


def summarize(samples):
    values = sorted(float(v) for v in samples)
    if not values:
        raise ValueError("no samples to summarize")
    if len(values) >= 2:
        q1, _, q3 = statistics.quantiles(values, n=4, method="inclusive")
    else:
        q1 = q3 = values[0]
    return Summary(statistics.median(values), values[0], values[-1], q1, q3, len(values))


def _number(value, digits):
    return f"{value:.{digits}f}" if abs(value) < 1e6 else f"{value:.3g}"


def show(summary, digits=1):
    """'median (min-max, n)' in the units the summary is already scaled to."""
    return (f"{_number(summary.median, digits)} ({_number(summary.low, digits)}-"
            f"{_number(summary.high, digits)}, n={summary.n})")
