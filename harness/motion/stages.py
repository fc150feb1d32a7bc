"""The geometry of a boom of N stages with synchronous telescoping (docs/model.md#more-stages).

Stage 1 is the constant beam [0, L1]; stage k >= 2 slides inside stage k - 1 and sticks out of it
by L_ke. One extension drive moves every stage out of the one before it at the same rate v_B, so
L_ke - L2e stays at its start value L_ke0 - L2e0 and the whole configuration is a function of the
one number L2e: every function here takes L2e as the configuration, as the two-stage model does.

Joints X_1 = L1, X_k = X_(k-1) + L_ke; the tip is X_N. Stage k spans [a_k, X_k] with
a_k = X_(k-1) - L_k + L_ke; its hidden part [a_k, X_(k-1)] is lumped at the joint X_(k-1) with
the weighting of the paper's Eq. 4. The material of stage k moves at (k - 1) v_B, the joint
X_(k-1) at (k - 2) v_B. At N = 2 every value equals the two-stage formulas to the last bit.
"""

import functools
import operator
from dataclasses import dataclass

MIN_STAGES, MAX_STAGES = 2, 4


def n_stages(p):
    """N of the parameter set (2 when it does not say: the two-stage model)."""
    return int(p.get("n_stages", 2))


def stage_value(p, name, k):
    """A stage's parameter: stage_value(p, "rhoA", 3) is rhoA3."""
    return p[f"{name}{k}"]


def material_speed_factor(k):
    """Stage k's material moves at (k - 1) v_B (stage 1, the constant beam, is at rest)."""
    return k - 1


def joint_speed_factor(k):
    """The joint X_(k-1), where stage k's hidden part is lumped, moves at (k - 2) v_B."""
    return k - 2


def _keys(n):
    """The parameters the geometry of n stages depends on, in StageGeometry.build's order."""
    return (("L1", "L_max", "L2e0")
            + tuple(f"L{k}" for k in range(2, n + 1)) + tuple(f"rhoA{k}" for k in range(2, n + 1))
            + tuple(f"L{k}e_min" for k in range(2, n + 1)) + tuple(f"L{k}e0" for k in range(3, n + 1)))


_KEYS = {n: operator.itemgetter(*_keys(n)) for n in range(MIN_STAGES, MAX_STAGES + 1)}
_GEOMETRIES = {}     # (n, values) -> StageGeometry


@dataclass(frozen=True)
class StageGeometry:
    """The constants of one parameter set's stages (built once per set: geometry(p))."""
    n: int
    L1: float
    L_max: float
    lengths: tuple      # L_1 .. L_N
    rhoA: tuple         # rhoA_2 .. rhoA_N
    minima: tuple       # L_2e_min .. L_Ne_min
    offsets: tuple      # L_ke - L2e = L_ke0 - L2e0, k = 2..N (0 for stage 2)

    @staticmethod
    def build(n, values):
        L1, L_max, L2e0 = values[:3]
        m = n - 1
        lengths, rhoA, minima, starts = (values[3:3 + m], values[3 + m:3 + 2 * m], values[3 + 2 * m:3 + 3 * m],
                                         values[3 + 3 * m:])
        offsets = (0.0,) + tuple(L_ke0 - L2e0 for L_ke0 in starts)
        return StageGeometry(n, L1, L_max, (L1,) + lengths, rhoA, minima, offsets)

    def exposed_lengths(self, L2e):
        return tuple(L2e + d for d in self.offsets)

    def joints(self, L2e):
        X = [self.L1]
        for d in self.offsets:
            X.append(X[-1] + (L2e + d))
        return tuple(X)

    def hidden_starts(self, L2e):
        X = self.joints(L2e)
        return tuple(X[k - 2] - self.lengths[k - 1] + length
                     for k, length in enumerate(self.exposed_lengths(L2e), start=2))


def geometry(p):
    """The StageGeometry of a parameter set (cached on the values it depends on)."""
    n = int(p.get("n_stages", 2))
    values = _KEYS[n](p) if n in _KEYS else None
    if values is None:
        raise ValueError(f"n_stages = {n} must be from {MIN_STAGES} to {MAX_STAGES}")
    key = (n, values)
    geo = _GEOMETRIES.get(key)
    if geo is None:
        if len(_GEOMETRIES) > 1024:
            _GEOMETRIES.clear()
        geo = _GEOMETRIES[key] = StageGeometry.build(n, values)
    return geo


def offsets(p):
    """L_ke - L2e for k = 2..N, constant under synchronous telescoping (0 for stage 2)."""
    return geometry(p).offsets


def exposed_lengths(p, L2e):
    """(L2e, L3e, ...): the exposed length of every telescopic stage."""
    return geometry(p).exposed_lengths(L2e)


def joints(p, L2e):
    """(X_1, ..., X_N): the joints, X_1 = L1, and the tip X_N."""
    return geometry(p).joints(L2e)


def hidden_starts(p, L2e):
    """(a_2, ..., a_N): where each telescopic stage begins, a_k = X_(k-1) - L_k + L_ke."""
    return geometry(p).hidden_starts(L2e)


def lumped_masses(p, L2e):
    """(m_e,2, ..., m_e,N): stage k's hidden part lumped at X = X_(k-1) (paper Eq. 4 with X for L1):
    m_e,k = rhoA_k (3 X^4 - 4 X a_k^3 + a_k^4) / (8 X^3)."""
    geo = geometry(p)
    X, a = geo.joints(L2e), geo.hidden_starts(L2e)
    return tuple(geo.rhoA[k - 2] * (3 * X[k - 2] ** 4 - 4 * X[k - 2] * a[k - 2] ** 3 + a[k - 2] ** 4)
                 / (8 * X[k - 2] ** 3) for k in range(2, geo.n + 1))


def lumped_mass_rates(p, L2e):
    """d m_e,k / d L2e along the synchronous motion: da_k/dL2e = k - 1, dX_(k-1)/dL2e = k - 2."""
    geo = geometry(p)
    X, a = geo.joints(L2e), geo.hidden_starts(L2e)
    rates = []
    for k in range(2, geo.n + 1):
        Xk, ak, rho = X[k - 2], a[k - 2], geo.rhoA[k - 2]
        d_da = rho * (-12 * Xk * ak ** 2 + 4 * ak ** 3) / (8 * Xk ** 3)
        d_dX = rho * (3.0 / 8.0 + ak ** 3 / Xk ** 3 - 3 * ak ** 4 / (8 * Xk ** 4))
        rates.append(d_da * material_speed_factor(k) + d_dX * joint_speed_factor(k))
    return tuple(rates)


def stage_of(p, x, L2e):
    """The stage a point x is on: 1 + the joints strictly behind it (a point on a joint
    is on the inner stage, as x = L1 is on the constant beam)."""
    return stage_at(joints(p, L2e), x)


def stage_at(X, x):
    """stage_of with the joints X = joints(p, L2e) at hand."""
    k = 1
    for joint in X[:-1]:
        k += x > joint
    return k


def _bounds(geo):
    """(lower, upper): each limit of the synchronous extension as a bound on L2e, with a code
    (k, rule) naming it; rules "min", "inside", "length", "tip"."""
    lower, upper = [], []
    for k in range(2, geo.n + 1):
        dk = geo.offsets[k - 2]
        lower.append((geo.minima[k - 2] - dk, (k, "min")))
        lower.append((geo.lengths[k - 1] - geo.lengths[k - 2] - dk, (k, "inside")))
        upper.append((geo.lengths[k - 1] - dk, (k, "length")))
    upper.append(((geo.L_max - geo.L1 - sum(geo.offsets)) / (geo.n - 1), (geo.n, "tip")))
    return lower, upper


RULES = {"min": "L{k}e >= L{k}e_min", "inside": "a_{k} >= a_{j} (stage {k} stays inside stage {j})",
         "length": "L{k}e <= L{k}", "tip": "the tip X_{k} <= L_max"}


def extension_bounds(p):
    """Every limit of the synchronous extension as a bound on L2e, with the rule it comes from:
    (lower, upper), each a list of (value, rule). docs/model.md#more-stages: L_ke in
    [L_ke_min, L_k], a_k >= a_(k-1) (the hidden part of stage k fits in stage k - 1, that is
    L_ke >= L_k - L_(k-1), with a_1 = 0), the tip X_N <= L_max."""
    lower, upper = _bounds(geometry(p))
    return tuple([(v, RULES[rule].format(k=k, j=k - 1)) for v, (k, rule) in side] for side in (lower, upper))


@functools.lru_cache(maxsize=256)
def _limits(geo):
    lower, upper = _bounds(geo)
    return max(v for v, _ in lower), min(v for v, _ in upper)


def extension_limits(p):
    """[lo, hi] of L2e: the first limit of any stage stops the extension (the stages are locked
    together). At N = 2: [max(L2e_min, L2 - L1), min(L2, L_max - L1)]."""
    return _limits(geometry(p))
