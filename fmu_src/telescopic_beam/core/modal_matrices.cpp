#include "hidden_symbols.h"
#include "modal_matrices.h"

namespace tb TB_HIDDEN {
namespace {

// Column j of the L2e-only matrices, and the modes at the joint and at the mass.
struct ColumnTerms {
    const double *Mb, *Kb, *S1, *S2, *G1, *G2, *G3, *UJ, *U;
};
// What multiplies them in column j of M, C and K.
struct ColumnWeights {
    double mJ, mU;                  // M: m_e U_J[j], m_P U[j]
    double S1, G1, cJ, cP;          // C
    double S2, aB, G2, G3, kJ, kP;  // K (aB weighs S1 + G1)
};

// One column of M, C and K in one pass. Separate arrays, said so with
// __restrict: the loop then runs on vector registers, which it did not inline.
void assemble_column(Eigen::Index n, const ColumnTerms& t, const ColumnWeights& w, double* __restrict M,
                     double* __restrict C, double* __restrict K) {
    for (Eigen::Index i = 0; i < n; ++i) {
        const double uJ = t.UJ[i], u = t.U[i];
        M[i] = t.Mb[i] + uJ * w.mJ + u * w.mU;
        C[i] = w.S1 * t.S1[i] + w.G1 * t.G1[i] + uJ * w.cJ + u * w.cP;
        K[i] = t.Kb[i] + w.S2 * t.S2[i] + w.aB * (t.S1[i] + t.G1[i]) + w.G2 * t.G2[i] + w.G3 * t.G3[i] + uJ * w.kJ +
               u * w.kP;
    }
}

}  // namespace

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
    const double* UJ = t.UJ.data();
    const double* U = p.U.data();
    for (Eigen::Index j = 0; j < n; ++j) {
        const ColumnTerms c{t.Mb.col(j).data(), t.Kb.col(j).data(), t.S1.col(j).data(), t.S2.col(j).data(),
                            t.G1.col(j).data(), t.G2.col(j).data(), t.G3.col(j).data(), UJ, U};
        const ColumnWeights wt{me * UJ[j], mP * U[j], c_S1, c_G1, cJ[j], cP[j], vB2, aB, k_G2, k_G3, kJ[j], kP[j]};
        assemble_column(n, c, wt, s.M.col(j).data(), s.C.col(j).data(), s.K.col(j).data());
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
