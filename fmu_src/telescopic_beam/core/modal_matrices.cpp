#include "hidden_symbols.h"
#include "modal_matrices.h"

namespace tb TB_HIDDEN {

void assemble_system(const LengthTerms& t, const PointTerms& p, const Motion& mo, const LoadCase& lc,
                     ModalSystem& s) {
    const bool printed = lc.formulation == Formulation::printed;
    const double vB = mo.v_B, aB = mo.a_B;
    // The paper's Eq. 15-16 carry 4 v_B in C and 4 v_B^2 U'', 4 v_B U'_t in K
    // where the projection of its Eq. 7 gives 2, 1 and 2 (docs/model.md#galerkin).
    const double c_conv = printed ? 4.0 : 2.0;
    const double k_curv = printed ? 4.0 : 1.0;
    const double k_mixed = printed ? 4.0 : 2.0;
    // ... and (v + v_B) in place of v for the mass on the telescopic beam.
    const double w = (printed && p.telescopic) ? mo.v + vB : mo.v;
    const double mP = lc.m_P, me = t.m_e;
    const double vB2 = vB * vB;

    // The rank-one terms of m_e at the joint and of the mass, as row factors:
    // M gets m_e U_J U_J^T + m_P U U^T, C and K the same columns U_J, U times
    // these rows. All of M, C and K in one pass over the entries: Eigen's
    // outer products at this size cost more than the sums they feed.
    const Vec cJ = (2.0 * me * vB) * t.UJ_L;
    const Vec cP = (2.0 * mP) * (vB * p.U_L + w * p.Ux);
    const Vec kJ = me * (vB2 * t.UJ_LL + aB * t.UJ_L);
    const Vec kP = mP * (vB2 * p.U_LL + aB * p.U_L + (2.0 * w * vB) * p.Ux_L + (w * w) * p.Uxx + mo.a * p.Ux);
    const double c_S1 = 2.0 * vB, c_G1 = c_conv * vB;
    const double k_G2 = k_mixed * vB2, k_G3 = k_curv * vB2;
    const Eigen::Index n = t.Mb.rows();
    s.M.resize(n, n);
    s.C.resize(n, n);
    s.K.resize(n, n);
    // Column-major n x n, none overlapping: said so, the inner loop runs on vector registers.
    double* __restrict M = s.M.data();
    double* __restrict C = s.C.data();
    double* __restrict K = s.K.data();
    const double *Mb = t.Mb.data(), *Kb = t.Kb.data(), *S1 = t.S1.data(), *S2 = t.S2.data();
    const double *G1 = t.G1.data(), *G2 = t.G2.data(), *G3 = t.G3.data();
    const double *UJ = t.UJ.data(), *U = p.U.data();
    for (Eigen::Index j = 0; j < n; ++j) {
        const double mJ = me * UJ[j], mU = mP * U[j], cj = cJ[j], cp = cP[j], kj = kJ[j], kp = kP[j];
        for (Eigen::Index i = 0; i < n; ++i) {
            const Eigen::Index e = j * n + i;
            M[e] = Mb[e] + UJ[i] * mJ + U[i] * mU;
            C[e] = c_S1 * S1[e] + c_G1 * G1[e] + UJ[i] * cj + U[i] * cp;
            K[e] = Kb[e] + vB2 * S2[e] + aB * (S1[e] + G1[e]) + k_G2 * G2[e] + k_G3 * G3[e] + UJ[i] * kj + U[i] * kp;
        }
    }
    if (lc.zeta > 0.0) s.C.diagonal() += (2.0 * lc.zeta) * t.omega;

    s.F = load_vector(t, p, mo, lc);
}

Vec load_vector(const LengthTerms& t, const PointTerms& p, const Motion& mo, const LoadCase& lc) {
    // g + A(x, w) with A = a_base + alpha_base x + 2 omega_base w: the uniform
    // part acts like gravity; the rest weighs the modes by x and by the
    // material's speed (0 for the constant beam and m_e, v_B for the exposed
    // telescopic beam, v for the mass).
    const BaseMotion& b = mo.base;
    const double me = t.m_e, mP = lc.m_P;
    Vec F = -(lc.g + b.a) * (t.fb + me * t.UJ + mP * p.U);
    if (b.alpha != 0.0) F -= b.alpha * (t.fx + (me * lc.L1) * t.UJ + (mP * p.x) * p.U);
    if (b.omega != 0.0) F -= (2.0 * b.omega) * (mo.v_B * t.f2 + (mP * mo.v) * p.U);
    return F;
}

}  // namespace tb
