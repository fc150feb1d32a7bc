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

MIN_STAGES, MAX_STAGES = 2, 4


def n_stages(p):
    """N of the parameter set (2 when it does not say: the two-stage model)."""
    return int(p.get("n_stages", 2))


def stage_value(p, name, k):
    """A stage's parameter: stage_value(p, "rhoA", 3) is rhoA3."""
    return p[f"{name}{k}"]


def offsets(p):
    """L_ke - L2e for k = 2..N, constant under synchronous telescoping (0 for stage 2)."""
    return (0.0,) + tuple(p[f"L{k}e0"] - p["L2e0"] for k in range(3, n_stages(p) + 1))


def exposed_lengths(p, L2e):
    """(L2e, L3e, ...): the exposed length of every telescopic stage."""
    return tuple(L2e + d for d in offsets(p))


def joints(p, L2e):
    """(X_1, ..., X_N): the joints, X_1 = L1, and the tip X_N."""
    X = [p["L1"]]
    for length in exposed_lengths(p, L2e):
        X.append(X[-1] + length)
    return tuple(X)


def hidden_starts(p, L2e):
    """(a_2, ..., a_N): where each telescopic stage begins, a_k = X_(k-1) - L_k + L_ke."""
    X = joints(p, L2e)
    return tuple(X[k - 2] - stage_value(p, "L", k) + length
                 for k, length in enumerate(exposed_lengths(p, L2e), start=2))


def joint_speed_factor(k):
    """The joint X_(k-1), where stage k's hidden part is lumped, moves at (k - 2) v_B."""
    return k - 2


def material_speed_factor(k):
    """Stage k's material moves at (k - 1) v_B (stage 1, the constant beam, is at rest)."""
    return k - 1


def lumped_masses(p, L2e):
    """(m_e,2, ..., m_e,N): stage k's hidden part lumped at X = X_(k-1) (paper Eq. 4 with X for L1):
    m_e,k = rhoA_k (3 X^4 - 4 X a_k^3 + a_k^4) / (8 X^3)."""
    X, a = joints(p, L2e), hidden_starts(p, L2e)
    return tuple(stage_value(p, "rhoA", k) * (3 * X[k - 2] ** 4 - 4 * X[k - 2] * a[k - 2] ** 3 + a[k - 2] ** 4)
                 / (8 * X[k - 2] ** 3) for k in range(2, n_stages(p) + 1))


def lumped_mass_rates(p, L2e):
    """d m_e,k / d L2e along the synchronous motion: da_k/dL2e = k - 1, dX_(k-1)/dL2e = k - 2."""
    X, a = joints(p, L2e), hidden_starts(p, L2e)
    rates = []
    for k in range(2, n_stages(p) + 1):
        Xk, ak, rho = X[k - 2], a[k - 2], stage_value(p, "rhoA", k)
        d_da = rho * (-12 * Xk * ak ** 2 + 4 * ak ** 3) / (8 * Xk ** 3)
        d_dX = rho * (3.0 / 8.0 + ak ** 3 / Xk ** 3 - 3 * ak ** 4 / (8 * Xk ** 4))
        rates.append(d_da * material_speed_factor(k) + d_dX * joint_speed_factor(k))
    return tuple(rates)


def stage_of(p, x, L2e):
    """The stage a point x is on: 1 + the joints strictly behind it (a point on a joint
    is on the inner stage, as x = L1 is on the constant beam)."""
    return 1 + sum(1 for X in joints(p, L2e)[:-1] if x > X)


def extension_bounds(p):
    """Every limit of the synchronous extension as a bound on L2e, with the rule it comes from:
    (lower, upper), each a list of (value, rule). docs/model.md#more-stages: L_ke in
    [L_ke_min, L_k], a_k >= a_(k-1) (the hidden part of stage k fits in stage k - 1, that is
    L_ke >= L_k - L_(k-1), with a_1 = 0), the tip X_N <= L_max."""
    N, d = n_stages(p), offsets(p)
    lower, upper = [], []
    for k in range(2, N + 1):
        dk = d[k - 2]
        lower.append((p[f"L{k}e_min"] - dk, f"L{k}e >= L{k}e_min = {p[f'L{k}e_min']:g}"))
        lower.append((stage_value(p, "L", k) - stage_value(p, "L", k - 1) - dk,
                      f"a_{k} >= a_{k - 1} (stage {k} stays inside stage {k - 1})"))
        upper.append((stage_value(p, "L", k) - dk, f"L{k}e <= L{k} = {stage_value(p, 'L', k):g}"))
    upper.append(((p["L_max"] - p["L1"] - sum(d)) / (N - 1), f"tip <= L_max = {p['L_max']:g}"))
    return lower, upper


def extension_limits(p):
    """[lo, hi] of L2e: the first limit of any stage stops the extension (the stages are locked
    together). At N = 2: [max(L2e_min, L2 - L1), min(L2, L_max - L1)]."""
    lower, upper = extension_bounds(p)
    return max(v for v, _ in lower), min(v for v, _ in upper)
