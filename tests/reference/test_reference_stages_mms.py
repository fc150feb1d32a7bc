"""Manufactured solution for the three-stage reference (docs/model.md#more-stages).

As tests/reference/test_reference_mms.py does for two stages: u*(x, t) = sum_j A_j(t) phi_j(x / l(t)) on the
moving domain, l(t) the tip X_3 = L1 + L2e + L3e, which moves at 2 v_B (synchronous telescoping);
EI is the same on every stage, so u* is smooth across the joints. Its residual of the equation of
motion of docs/model.md#more-stages is the extra load: on segment k rhoA_k (u_tt + 2 w u_xt + w^2 u_xx
+ (k - 1) a_B u_x + g) + EI u'''' with w = (k - 1) v_B; m_e,2 at X_1 at rest; m_e,3 riding on the
joint X_2 at c = v_B; m_P with the speed of its stage. The numerical solution must follow u* with an
error that falls at second order in dt: a wrong material speed, a wrong joint motion or a wrong stretch
of segment 3 leaves an O(1) floor.
"""

import numpy as np
import pytest

from harness.reference import solver as R
from harness.reference.mesh import node_positions
# the two-stage test's manufactured shapes (clamped at 0, free at 1) and amplitudes
from test_reference_mms import amplitudes, shape_functions

EI = 2.2e7
BASE = dict(n_stages=3, L1=7.5, L2=7.2, L3=6.9, rhoA1=85.0, rhoA2=55.0, rhoA3=35.0, EI1=EI, EI2=EI, EI3=EI,
            m_P=400.0, g=9.81, L_max=20.0, L2e_min=0.5, L3e_min=0.5, L2e0=3.0, L3e0=2.5)
OFFSET = BASE["L3e0"] - BASE["L2e0"]
V_B0, A_B, V_P0, A_P = 1.2, 0.8, 0.5, -0.6     # extension and relative mass drive: v0 + a t


def extension(t):
    """L2e and v_B; L3e = L2e + OFFSET."""
    return BASE["L2e0"] + V_B0 * t + 0.5 * A_B * t * t, V_B0 + A_B * t


def joints(t):
    L2e = extension(t)[0]
    X1 = BASE["L1"]
    X2 = X1 + L2e
    return X1, X2, X2 + L2e + OFFSET


def mass_motion(stage, xP0, t):
    """Ground position, speed, acceleration of the mass riding on `stage` all along."""
    v0, a = V_P0 + (stage - 1) * V_B0, A_P + (stage - 1) * A_B
    return xP0 + v0 * t + 0.5 * a * t * t, v0 + a * t, a


def u_star(x, t):
    """u* and the derivatives the equation needs, by the chain rule through xi = x / l(t)."""
    _, v_B = extension(t)
    l, l1, l2 = joints(t)[2], 2 * v_B, 2 * A_B
    xi = np.asarray(x, float) / l
    S = shape_functions(xi)
    A, A1, A2 = (c.reshape((2,) + (1,) * xi.ndim) for c in amplitudes(t))
    xi_t = -xi * l1 / l
    xi_tt = -xi * (l2 / l - 2 * l1 ** 2 / l ** 2)
    return {
        "u": (A * S[:, 0]).sum(0),
        "ux": (A * S[:, 1]).sum(0) / l,
        "uxx": (A * S[:, 2]).sum(0) / l ** 2,
        "uxxxx": (A * S[:, 4]).sum(0) / l ** 4,
        "ut": (A1 * S[:, 0] + A * S[:, 1] * xi_t).sum(0),
        "utt": (A2 * S[:, 0] + 2 * A1 * S[:, 1] * xi_t + A * (S[:, 2] * xi_t ** 2 + S[:, 1] * xi_tt)).sum(0),
        "uxt": (A1 * S[:, 1] / l + A * S[:, 2] * xi_t / l - A * S[:, 1] * l1 / l ** 2).sum(0),
    }


def material_acceleration(U, w, dw):
    """D u = u_tt + 2 w u_xt + w^2 u_xx + dw u_x of a point moving along the boom at w."""
    return U["utt"] + 2 * w * U["uxt"] + w * w * U["uxx"] + dw * U["ux"]


def lumped_mass(rhoA, X, a):
    """Eq. 4 at the joint X (docs/model.md#more-stages), written out here."""
    return rhoA * (3 * X ** 4 - 4 * X * a ** 3 + a ** 4) / (8 * X ** 3)


def residual_load(stage, xP0):
    p, g = BASE, BASE["g"]

    def load(t, L2e, x_P):
        _, v_B = extension(t)
        X1, X2, _ = joints(t)

        def distributed(x):
            U = u_star(x, t)
            k = np.where(x > X2, 3, np.where(x > X1, 2, 1))
            rhoA = np.choose(k - 1, [p["rhoA1"], p["rhoA2"], p["rhoA3"]])
            return rhoA * (material_acceleration(U, (k - 1) * v_B, (k - 1) * A_B) + g) + EI * U["uxxxx"]

        a2 = X1 - p["L2"] + L2e
        a3 = X2 - p["L3"] + L2e + OFFSET
        m_e2, m_e3 = lumped_mass(p["rhoA2"], X1, a2), lumped_mass(p["rhoA3"], X2, a3)
        f_e2 = m_e2 * (u_star(X1, t)["utt"] + g)
        f_e3 = m_e3 * (material_acceleration(u_star(X2, t), v_B, A_B) + g)
        _, v, a = mass_motion(stage, xP0, t)
        f_P = p["m_P"] * (material_acceleration(u_star(x_P, t), v, a) + g)
        return distributed, [(X1, float(f_e2)), (X2, float(f_e3)), (x_P, float(f_P))]

    return load


def test_manufactured_derivatives_are_right():
    """Central differences of u* itself (so that the load is the residual of u*), the fourth
    x-derivative from the second, and the boundary conditions on the moving domain."""
    x, t, d = np.array([3.0, 9.5, 12.2]), 0.37, 1e-5
    U = u_star(x, t)
    for value, derivative, along, tol in (("u", "ux", "x", 1e-9), ("ux", "uxx", "x", 1e-9), ("u", "ut", "t", 1e-8),
                                          ("ut", "utt", "t", 1e-7), ("ux", "uxt", "t", 1e-8)):
        shifted = [u_star(x + e, t) if along == "x" else u_star(x, t + e) for e in (d, -d)]
        assert np.allclose((shifted[0][value] - shifted[1][value]) / (2 * d), U[derivative], rtol=0, atol=tol)
    h = 1e-2
    second = [u_star(x + e, t)["uxx"] for e in (2 * h, -2 * h)]
    assert np.allclose((second[0] - 2 * U["uxx"] + second[1]) / (4 * h * h), U["uxxxx"], rtol=0, atol=5e-9)
    for tt in (0.0, 0.6):
        root, tip = u_star(0.0, tt), u_star(joints(tt)[2], tt)
        assert max(abs(root["u"]), abs(root["ux"]), abs(tip["uxx"])) < 1e-15


def max_nodal_error(stage, xP0, dt, n_elements=6, T=1.0):
    p = R.resolve_parameters(dict(BASE, xP0=xP0, dt=dt))
    ops = R.make_operators(p, n_elements)
    mesh = ops.mesh
    # q(t) = nodal values of u* at the moving nodes: dq/dt = u*_t + (dx_node/dt) u*_x, a node of
    # segment j (stage j + 2) at s moving at (j + s) v_B
    x0 = node_positions(mesh, BASE["L2e0"])[1:]
    speed = np.concatenate([np.zeros(mesh.n_const)] + [j + s[1:] for j, s in enumerate(mesh.segments)])
    U = u_star(x0, 0.0)
    q0 = np.column_stack([U["u"], U["ux"]]).ravel()
    qd0 = np.column_stack([U["ut"] + V_B0 * speed * U["ux"], U["uxt"] + V_B0 * speed * U["uxx"]]).ravel()
    _, _, a0 = mass_motion(stage, xP0, 0.0)
    run = R.start_run(None, V_P0, V_B0, n_elements, q0=q0, qd0=qd0, a_B0=A_B, a0=a0,
                      extra_load=residual_load(stage, xP0), p=p)
    err = 0.0
    for k in range(round(T / dt)):
        t1 = (k + 1) * dt
        R.advance(run, dt, V_P0 + A_P * t1, V_B0 + A_B * t1)
        assert run.drive.x_P == pytest.approx(mass_motion(stage, xP0, t1)[0], abs=1e-12)
        assert run.drive.L2e == pytest.approx(extension(t1)[0], abs=1e-12)
        xs = node_positions(mesh, run.drive.L2e)[1:]
        assert xs[-1] == pytest.approx(joints(t1)[2], abs=1e-12)
        err = max(err, np.abs(run.q[0::2] - u_star(xs, run.time)["u"]).max())
    return err


@pytest.mark.parametrize("stage, xP0", [(3, 12.0), (2, 9.0)], ids=["mass_on_stage_3", "mass_on_stage_2"])
def test_error_falls_at_second_order_in_dt(stage, xP0):
    errors = [max_nodal_error(stage, xP0, dt) for dt in (0.02, 0.01, 0.005)]
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert errors[-1] < 2e-5, errors
    assert np.all((orders > 1.9) & (orders < 2.15)), (errors, orders)
