"""The reference solver's mesh of the stepped boom.

Constant beam [0, L1]: nodes fixed in space. Exposed telescopic part
[L1, L1 + L2e]: nodes at x = L1 + L2e * s_k with s_k fixed in [0, 1], so the
grid stretches with L2e and the basis depends on L2e through the element
lengths only (docs/model.md#galerkin with shape functions as the basis U).

More stages (docs/model.md#more-stages): the exposed part of stage k >= 3,
[X_(k-1), X_k], has nodes at X_(k-1) + L_ke * s_j, with L_ke = L2e + d_k (the
offsets d_k of synchronous telescoping): every joint is a node that moves with
the joint, and each segment stretches with its own L_ke.

DOFs: node j carries (w_j, w'_j); the root node is clamped (paper Eq. 8 (docs/model.md#equation-of-motion)),
so the free DOF numbers of node j are 2j - 2 and 2j - 1.
"""

import bisect
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Mesh:
    L1: float
    x_const: np.ndarray   # nodes of the constant beam, 0 .. L1
    s_tele: np.ndarray    # reference nodes of the exposed telescopic part (stage 2), 0 .. 1
    s_upper: tuple = ()   # the same for the exposed parts of stages 3..N
    offsets: tuple = (0.0,)   # L_ke - L2e for k = 2..N (harness.motion.stages.offsets)

    def __post_init__(self):
        # plain-float copies for the per-step point location (bisect on tuples
        # is far cheaper than numpy calls on scalars)
        object.__setattr__(self, "x_nodes_const", tuple(float(v) for v in self.x_const))
        object.__setattr__(self, "s_nodes_tele", tuple(float(v) for v in self.s_tele))
        object.__setattr__(self, "s_nodes", tuple(tuple(float(v) for v in s) for s in self.segments))
        first = [self.n_const]
        for s_ref in self.segments:
            first.append(first[-1] + len(s_ref) - 1)
        # first element of each telescopic segment, and one past the last
        object.__setattr__(self, "segment_start", tuple(first))
        object.__setattr__(self, "joint_dofs", tuple(displacement_dof(node) for node in first[:-1]))
        object.__setattr__(self, "dofs", element_dofs(self))
        object.__setattr__(self, "point_memo", {})   # fe_matrices.point_basis's last point

    @property
    def n_const(self):
        return len(self.x_const) - 1

    @property
    def segments(self):
        """Reference nodes of the exposed part of every telescopic stage, 2..N."""
        return (self.s_tele,) + tuple(self.s_upper)

    @property
    def n_stages(self):
        return 1 + len(self.segments)

    @property
    def n_tele(self):
        """Elements on the exposed telescopic parts (all stages)."""
        return sum(len(s) - 1 for s in self.segments)

    @property
    def joint_nodes(self):
        """Nodes at the joints X_1 .. X_(N-1) (X_1 = L1)."""
        return self.segment_start[:-1]

    @property
    def n_elements(self):
        return self.n_const + self.n_tele

    @property
    def n_dof(self):
        return 2 * self.n_elements  # (n_elements + 1) nodes, root clamped

    @property
    def joint_node(self):
        return self.n_const

    @property
    def tip_node(self):
        return self.n_elements


def uniform_mesh(L1, n_const, n_tele, offsets=(0.0,)):
    """Equal elements on each beam: n_const on [0, L1], n_tele on the exposed part of
    every telescopic stage (offsets: L_ke - L2e for k = 2..N, one stage per entry)."""
    if int(n_const) < 1 or int(n_tele) < 1:
        raise ValueError(f"need at least one element per beam, got {n_const} + {n_tele}")
    s_ref = np.linspace(0.0, 1.0, int(n_tele) + 1)
    return Mesh(float(L1), np.linspace(0.0, float(L1), int(n_const) + 1), s_ref,
                tuple(s_ref.copy() for _ in offsets[1:]), tuple(float(d) for d in offsets))


def segment_lengths(mesh, L2e):
    """(L2e, L3e, ...): the exposed length of every telescopic segment."""
    return tuple(L2e + d for d in mesh.offsets)


def mesh_joints(mesh, L2e):
    """(X_1, ..., X_N): the joints and the tip at L2e."""
    X = [mesh.L1]
    for length in segment_lengths(mesh, L2e):
        X.append(X[-1] + length)
    return tuple(X)


def segment_of_element(mesh, e):
    """Index j (0 for stage 2) of the telescopic segment element e lies in; None on the constant beam."""
    if e < mesh.n_const:
        return None
    return bisect.bisect_right(mesh.segment_start, e) - 1


def segment_frame(mesh, j, L2e):
    """(X_(k-1), L_ke, c) of segment j (stage k = j + 2): its start, its length and the speed
    factor c = k - 2 of its start. At fixed x in the segment, r = x - X_(k-1) + c L_ke is constant
    in L2e (the nodes move at (c + s) dL2e), so the stretch derivatives take r (matrices)."""
    X = mesh_joints(mesh, L2e)
    return X[j], L2e + mesh.offsets[j], j


def displacement_dof(node):
    """Free DOF number of w at a node (the root node has none)."""
    return 2 * node - 2


def node_positions(mesh, L2e):
    X = mesh_joints(mesh, L2e)
    lengths = segment_lengths(mesh, L2e)
    return np.concatenate([mesh.x_const] + [X[j] + lengths[j] * s[1:] for j, s in enumerate(mesh.segments)])


def element_dofs(mesh):
    """(n_elements, 4) free DOF numbers of each element, -1 for a clamped DOF."""
    e = np.arange(mesh.n_elements)
    dofs = np.stack([2 * e - 2, 2 * e - 1, 2 * e, 2 * e + 1], axis=1)
    dofs[dofs < 0] = -1
    return dofs


def locate(mesh, x, L2e):
    """Element e, local coordinate xi and element length h of a point x on the boom.

    x <= L1 belongs to the constant beam (docs/model.md#kinematics: the mass at the
    joint is on the constant beam), x > L1 to the telescopic beam; with more stages
    a point on the joint X_k is on stage k (docs/model.md#more-stages). A point on
    a node is given to the element on its left, so x = L1 is the end of the
    last constant element. Raises ValueError off the boom."""
    X = mesh_joints(mesh, L2e)
    tip = X[-1]
    if not (0.0 <= x <= tip):
        raise ValueError(f"point x = {x!r} m is off the boom [0, {tip!r}]")
    if x <= mesh.L1:
        nodes = mesh.x_nodes_const
        e = min(max(bisect.bisect_left(nodes, x) - 1, 0), len(nodes) - 2)
        h = nodes[e + 1] - nodes[e]
        return e, (x - nodes[e]) / h, h
    j = min(bisect.bisect_left(X, x) - 1, len(mesh.offsets) - 1)   # x in (X_j, X_(j+1)]: segment j
    nodes = mesh.s_nodes[j]
    length = L2e + mesh.offsets[j]
    s = (x - X[j]) / length
    k = min(max(bisect.bisect_left(nodes, s) - 1, 0), len(nodes) - 2)
    ds = nodes[k + 1] - nodes[k]
    return mesh.segment_start[j] + k, min(max((s - nodes[k]) / ds, 0.0), 1.0), length * ds
