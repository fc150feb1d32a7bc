"""Manufactured solution for the time-dependent terms of the reference solver.

u*(x, t) = sum_j A_j(t) phi_j(x / l(t)), l = L1 + L2e(t), meets the boundary
conditions of paper Eq. 8 (docs/model.md#equation-of-motion) on the moving domain (u = u' = 0 at the root,
u'' = u''' = 0 at the moving tip; EI1 = EI2 so it is smooth across L1). Its
residual of Eq. 7 is added as an extra load (distributed, plus point loads at
L1 for m_e and at x_P for m_P); the numerical solution must follow u* with an
error that falls at second order in dt.

The drives have constant accelerations (a_B, a != 0): the shared kinematics
(trapezoidal positions, step-slope accelerations) are then exact, so the error
measured is that of the matrices and the Newmark scheme alone.
"""

import math

import numpy as np
import pytest

from harness.reference import solver as R
from harness.reference.mesh import node_positions
from harness.motion.kinematics import overlap_mass

BASE = dict(L1=10.7, L2=10.7, rhoA1=85.0, rhoA2=46.0, EI1=3.5e7, EI2=3.5e7, m_P=400.0, g=9.81,
            L_max=20.0, L2e_min=0.5, L2e0=6.0)
V_B0, A_B, V_P0, A_P = 1.2, 0.8, 0.5, -0.6     # extension and relative mass drive: v0 + a t
W1, W2 = 6.0, 11.0                              # rad/s of the two manufactured amplitudes


def shape_functions(xi):
    """phi_j(xi) and its xi-derivatives 0..4; each has phi(0) = phi'(0) = 0 and
    phi''(1) = phi'''(1) = 0. phi_1 is the uniform-load cantilever shape, phi_2 =
    16 xi^2 (1 - xi)^4 is not a cubic-per-element function of x either."""
    y = 1.0 - xi
    phi1 = [xi ** 2 * (6 - 4 * xi + xi ** 2) / 3, (12 * xi - 12 * xi ** 2 + 4 * xi ** 3) / 3,
            4 * y ** 2, -8 * y, 8 + 0 * xi]
    phi2 = [xi ** 2 * y ** 4, 2 * xi * y ** 4 - 4 * xi ** 2 * y ** 3,
            2 * y ** 4 - 16 * xi * y ** 3 + 12 * xi ** 2 * y ** 2,
            -24 * y ** 3 + 72 * xi * y ** 2 - 24 * xi ** 2 * y,
            144 * y ** 2 - 192 * xi * y + 24 * xi ** 2]
    return np.array([phi1, [16 * f for f in phi2]])


def amplitudes(t):
    A = np.array([-0.25 + 0.03 * math.sin(W1 * t), 0.02 * math.sin(W2 * t + 0.3)])
    A1 = np.array([0.03 * W1 * math.cos(W1 * t), 0.02 * W2 * math.cos(W2 * t + 0.3)])
    A2 = np.array([-0.03 * W1 ** 2 * math.sin(W1 * t), -0.02 * W2 ** 2 * math.sin(W2 * t + 0.3)])
    return A, A1, A2


def extension(t):
    return BASE["L2e0"] + V_B0 * t + 0.5 * A_B * t * t, V_B0 + A_B * t


def mass_motion(xP0, t):
    """Ground position, speed, acceleration (the mass stays on its starting beam)."""
    tele = xP0 > BASE["L1"]
    v0, a = V_P0 + (V_B0 if tele else 0.0), A_P + (A_B if tele else 0.0)
    return xP0 + v0 * t + 0.5 * a * t * t, v0 + a * t, a


def u_star(x, t):
    """u* and the derivatives Eq. 7 needs, by the chain rule through xi = x / l(t)."""
    L2e, v_B = extension(t)
    l, l1, l2 = BASE["L1"] + L2e, v_B, A_B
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


def residual_load(xP0):
    """Eq. 7 applied to u*: the load under which u* is the exact solution."""
    p = BASE
    g, L1 = p["g"], p["L1"]

    def load(t, L2e, x_P):
        _, v_B = extension(t)

        def distributed(x):
            U = u_star(x, t)
            tele = x > L1
            convective = np.where(tele, 2 * v_B * U["uxt"] + v_B ** 2 * U["uxx"] + A_B * U["ux"], 0.0)
            rhoA = np.where(tele, p["rhoA2"], p["rhoA1"])
            return rhoA * (U["utt"] + convective + g) + p["EI1"] * U["uxxxx"]

        _, v, a = mass_motion(xP0, t)
        Ue, Um = u_star(L1, t), u_star(x_P, t)
        f_e = overlap_mass(p, L2e) * (Ue["utt"] + g)
        f_P = p["m_P"] * (Um["utt"] + 2 * v * Um["uxt"] + v * v * Um["uxx"] + a * Um["ux"] + g)
        return distributed, [(L1, float(f_e)), (x_P, float(f_P))]

    return load


def test_manufactured_derivatives_are_right():
    """Finite differences of u* itself, so that the load is the residual of u*."""
    x, t, d = np.array([3.0, 12.5, 16.0]), 0.37, 1e-5
    U = u_star(x, t)
    central = lambda f: (f(d) - f(-d)) / (2 * d)
    assert np.allclose(central(lambda e: u_star(x + e, t)["u"]), U["ux"], rtol=0, atol=1e-9)
    assert np.allclose(central(lambda e: u_star(x + e, t)["ux"]), U["uxx"], rtol=0, atol=1e-9)
    assert np.allclose(central(lambda e: u_star(x, t + e)["u"]), U["ut"], rtol=0, atol=1e-8)
    assert np.allclose(central(lambda e: u_star(x, t + e)["ut"]), U["utt"], rtol=0, atol=1e-7)
    assert np.allclose(central(lambda e: u_star(x, t + e)["ux"]), U["uxt"], rtol=0, atol=1e-8)
    h = 1e-2
    fourth = (u_star(x + 2 * h, t)["uxx"] - 2 * U["uxx"] + u_star(x - 2 * h, t)["uxx"]) / (4 * h * h)
    assert np.allclose(fourth, U["uxxxx"], rtol=0, atol=2e-9)   # values ~1e-4; FD error ~ h^2 u^(6)/6
    # boundary conditions on the moving domain
    for tt in (0.0, 0.6):
        tip = BASE["L1"] + extension(tt)[0]
        assert abs(u_star(0.0, tt)["u"]) < 1e-15 and abs(u_star(0.0, tt)["ux"]) < 1e-15
        assert abs(u_star(tip, tt)["uxx"]) < 1e-15
        assert abs((u_star(tip, tt)["uxx"] - u_star(tip - 1e-4, tt)["uxx"]) / 1e-4) < 1e-7


def max_nodal_error(xP0, dt, n_elements=8, T=1.0):
    p = R.resolve_parameters(dict(BASE, xP0=xP0, dt=dt))
    ops = R.make_operators(p, n_elements)
    mesh = ops.mesh
    # q(t) = nodal values of u* at the moving nodes: dq/dt = u*_t + (dx_node/dt) u*_x
    x0 = node_positions(mesh, BASE["L2e0"])[1:]
    s = np.concatenate([np.zeros(mesh.n_const), mesh.s_tele[1:]])
    U = u_star(x0, 0.0)
    q0 = np.column_stack([U["u"], U["ux"]]).ravel()
    qd0 = np.column_stack([U["ut"] + V_B0 * s * U["ux"], U["uxt"] + V_B0 * s * U["uxx"]]).ravel()
    _, _, a0 = mass_motion(xP0, 0.0)
    run = R.start_run(None, V_P0, V_B0, n_elements, q0=q0, qd0=qd0, a_B0=A_B, a0=a0,
                      extra_load=residual_load(xP0), p=p)
    err = 0.0
    for k in range(round(T / dt)):
        t1 = (k + 1) * dt
        R.advance(run, dt, V_P0 + A_P * t1, V_B0 + A_B * t1)
        assert run.drive.x_P == pytest.approx(mass_motion(xP0, t1)[0], abs=1e-12)
        assert run.drive.L2e == pytest.approx(extension(t1)[0], abs=1e-12)
        xs = node_positions(mesh, run.drive.L2e)[1:]
        err = max(err, np.abs(run.q[0::2] - u_star(xs, run.time)["u"]).max())
    return err


@pytest.mark.parametrize("xP0", [12.0, 4.0], ids=["mass_on_telescopic_beam", "mass_on_constant_beam"])
def test_error_falls_at_second_order_in_dt(xP0):
    errors = [max_nodal_error(xP0, dt) for dt in (0.02, 0.01, 0.005)]
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    # the numerical solution follows u* (amplitude 0.25 m) ...
    assert errors[-1] < 2e-5
    # ... and the error is the time error of a second-order scheme: a wrong
    # time-dependent term leaves an O(1) floor that bends these orders down.
    assert np.all((orders > 1.9) & (orders < 2.15)), (errors, orders)
