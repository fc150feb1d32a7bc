"""C1 Hermite cubic beam element: shape functions and their x-derivatives.

The reference solver's basis is independent of the FMU's eigenfunctions, so
that an error in them cannot hide in both: piecewise cubics with nodal DOFs (w, w' = dw/dx) at each node.
"""

import numpy as np

# Power of the element length h that multiplies each local shape function:
# the slope DOFs carry h so that dN/dx = 1 at their node.
LENGTH_POWER = np.array([0, 1, 0, 1])


def hermite_reference(xi):
    """The four cubics on xi in [0, 1] and their xi-derivatives of order 0..3.

    Returns an array of shape (4, 4) + shape(xi): [order, function, ...].
    Functions: value at node a, slope at a, value at node b, slope at b.
    """
    xi = np.asarray(xi, dtype=float)
    one = np.ones_like(xi)
    x2 = xi * xi
    x3 = x2 * xi
    return np.array([
        [1 - 3 * x2 + 2 * x3, xi - 2 * x2 + x3, 3 * x2 - 2 * x3, -x2 + x3],
        [-6 * xi + 6 * x2, one - 4 * xi + 3 * x2, 6 * xi - 6 * x2, -2 * xi + 3 * x2],
        [-6 * one + 12 * xi, -4 * one + 6 * xi, 6 * one - 12 * xi, -2 * one + 6 * xi],
        [12 * one, 6 * one, -12 * one, 6 * one],
    ])


def hermite_element(xi, h):
    """Element shape functions N_i(x) and d^m N_i / dx^m, m = 0..3, for length h.

    x = x_a + h xi; N = [H1, h H2, H3, h H4], so d^m/dx^m scales by h^(-m).
    Returns shape (4, 4) + shape(xi): [order, function, ...].
    """
    ref = hermite_reference(xi)
    h = float(h)
    out = np.empty_like(ref)
    for m in range(4):
        scale = h ** (LENGTH_POWER - m)
        out[m] = ref[m] * scale.reshape((4,) + (1,) * (ref.ndim - 2))
    return out
