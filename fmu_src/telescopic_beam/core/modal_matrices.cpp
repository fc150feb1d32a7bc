#include "hidden_symbols.h"
#include "modal_matrices.h"

#include <stdexcept>

#include "fixed_size.h"

namespace tb TB_HIDDEN {
namespace {

// What M, C, K and F are assembled from, whichever form they come in:
// K = K_b + v_B^2 K2 + a_B A + rank-one terms, C = 2 v_B Cv + rank-one terms
// (step_terms.h). Mb, Kb null: I and diag(omega^2).
struct SystemTerms {
    const Mat* Mb;
    const Mat* Kb;
    const Mat& A;
    const Mat& K2;
    const Mat& Cv;
    double m_e;
    const Vec &omega, &UJ, &UJ_L, &UJ_LL, &fb, &fx, &f2;
    // docs/model.md#more-stages-equation: the lumped hidden parts of stages 3
    // and 4, point masses riding on their joints X_(k-1) at (k - 2) v_B. The
    // modes' jets along the moving joint (UK_L, UK_LL: total derivatives) give
    // the acceleration of the point that follows it, as UJ's do at the fixed
    // joint: M += m UK UK^T, C += 2 m v_B UK UK_L^T, K += m UK (v_B^2 UK_LL +
    // a_B UK_L)^T, F -= m UK (g + a_base + alpha_base X + 2 omega_base (k - 2) v_B).
    struct Joint {
        double m, X;
        int k;  // the stage, 3 or 4
        const Vec *U, *U_L, *U_LL;
    };
    int joints = 0;
    Joint joint[kMaxStages - 2] = {};
};

template <class Terms>
void add_joints(SystemTerms& s, const Terms& t, const double* m_more, const double* X_more) {
    s.joints = t.stages - 2;
    for (int j = 0; j < s.joints; ++j) s.joint[j] = {m_more[j], X_more[j], j + 3, &t.UK[j], &t.UK_L[j], &t.UK_LL[j]};
}

// The joints' rank-one terms of M, C and K (two stages: none).
void add_joint_terms(const SystemTerms& t, const Motion& mo, ModalSystem& s) {
    const double vB = mo.v_B, aB = mo.a_B;
    for (int j = 0; j < t.joints; ++j) {
        const SystemTerms::Joint& J = t.joint[j];
        const Vec c = (2.0 * J.m * vB) * *J.U_L;
        const Vec k = J.m * (vB * vB * *J.U_LL + aB * *J.U_L);
        s.M.noalias() += J.m * *J.U * J.U->transpose();
        s.C.noalias() += *J.U * c.transpose();
        s.K.noalias() += *J.U * k.transpose();
    }
}

// Column j of the L2e-only matrices, and the modes at the joint and at the mass.
struct ColumnTerms {
    const double *Mb, *Kb, *A, *K2, *Cv, *UJ, *U;
};
// What multiplies them in column j of M, C and K.
struct ColumnWeights {
    double mJ, mU;          // M: m_e U_J[j], m_P U[j]
    double Cv, cJ, cP;      // C
    double K2, A, kJ, kP;   // K
    double diag_M, diag_K;  // on the diagonal when Mb, Kb are I, diag(omega^2)
};

// One column of M, C and K in one pass. Separate arrays, said so with
// __restrict: the loop then runs on vector registers, which it did not inline.
void assemble_column(Eigen::Index n, Eigen::Index j, const ColumnTerms& t, const ColumnWeights& w,
                     double* __restrict M, double* __restrict C, double* __restrict K) {
    if (t.Mb != nullptr) {
        for (Eigen::Index i = 0; i < n; ++i) {
            M[i] = t.Mb[i];
            K[i] = t.Kb[i];
        }
    } else {
        for (Eigen::Index i = 0; i < n; ++i) M[i] = K[i] = 0.0;
        M[j] = w.diag_M;
        K[j] = w.diag_K;
    }
    for (Eigen::Index i = 0; i < n; ++i) {
        const double uJ = t.UJ[i], u = t.U[i];
        M[i] = M[i] + uJ * w.mJ + u * w.mU;
        C[i] = w.Cv * t.Cv[i] + uJ * w.cJ + u * w.cP;
        K[i] = K[i] + w.K2 * t.K2[i] + w.A * t.A[i] + uJ * w.kJ + u * w.kP;
    }
}

void assemble(const SystemTerms& t, const PointTerms& p, const Motion& mo, const LoadCase& lc, ModalSystem& s) {
    const bool printed = lc.formulation == Formulation::printed;
    const double vB = mo.v_B, aB = mo.a_B;
    // The paper uses (v + v_B) in place of v for the mass on the telescopic
    // beam (docs/model.md#galerkin); its other departures are in K2 and Cv.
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
    const Eigen::Index n = t.A.rows();
    s.M.resize(n, n);
    s.C.resize(n, n);
    s.K.resize(n, n);
    const double* UJ = t.UJ.data();
    const double* U = p.U.data();
    for (Eigen::Index j = 0; j < n; ++j) {
        const ColumnTerms c{t.Mb ? t.Mb->col(j).data() : nullptr, t.Kb ? t.Kb->col(j).data() : nullptr,
                            t.A.col(j).data(), t.K2.col(j).data(), t.Cv.col(j).data(), UJ, U};
        const ColumnWeights wt{me * UJ[j], mP * U[j], 2.0 * vB, cJ[j], cP[j], vB2, aB, kJ[j], kP[j],
                               1.0, t.omega[j] * t.omega[j]};
        assemble_column(n, j, c, wt, s.M.col(j).data(), s.C.col(j).data(), s.K.col(j).data());
    }
    add_joint_terms(t, mo, s);
    if (lc.zeta > 0.0) s.C.diagonal() += (2.0 * lc.zeta) * t.omega;
}

Vec load(const SystemTerms& t, const PointTerms& p, const Motion& mo, const LoadCase& lc) {
    // g + A(x, w) with A = a_base + alpha_base x + 2 omega_base w: the uniform
    // part acts like gravity; the rest weighs the modes by x and by the
    // material's speed (0 for the constant beam and m_e, v_B for the exposed
    // telescopic beam, v for the mass).
    const BaseMotion& b = mo.base;
    const double me = t.m_e, mP = lc.m_P;
    Vec F = -(lc.g + b.a) * (t.fb + me * t.UJ + mP * p.U);
    if (b.alpha != 0.0) F -= b.alpha * (t.fx + (me * lc.L1) * t.UJ + (mP * p.x) * p.U);
    if (b.omega != 0.0) F -= (2.0 * b.omega) * (mo.v_B * t.f2 + (mP * mo.v) * p.U);
    for (int j = 0; j < t.joints; ++j) {
        const SystemTerms::Joint& J = t.joint[j];
        const double c = (J.k - 2) * mo.v_B;  // the joint's speed
        F -= (J.m * (lc.g + b.a + b.alpha * J.X + 2.0 * b.omega * c)) * *J.U;
    }
    return F;
}

// LengthTerms combined as StepTerms combines them (step_terms.h).
struct Combined {
    Mat A, K2, Cv;
    Combined(const LengthTerms& t, Formulation f) {
        const bool printed = f == Formulation::printed;
        A = t.S1 + t.G1;
        K2 = t.S2 + (printed ? 4.0 : 2.0) * t.G2 + (printed ? 4.0 : 1.0) * t.G3;
        Cv = printed ? Mat(t.S1 + 2.0 * t.G1) : A;
    }
};

SystemTerms of(const LengthTerms& t, const Combined& c) {
    SystemTerms s{&t.Mb, &t.Kb, c.A, c.K2, c.Cv, t.m_e, t.omega, t.UJ, t.UJ_L, t.UJ_LL, t.fb, t.fx, t.f2};
    add_joints(s, t, t.m_e_more.data(), t.X_more.data());
    return s;
}

SystemTerms of(const StepTerms& t, const LoadCase& lc) {
    if (t.printed != (lc.formulation == Formulation::printed))
        throw std::logic_error("step terms combined for another formulation");
    SystemTerms s{t.Mb, t.Kb, t.A, t.K2, t.C_matrix(), t.m_e, t.omega, t.UJ, t.UJ_L, t.UJ_LL, t.fb, t.fx, t.f2};
    add_joints(s, t, t.m_e_more, t.X_more);
    return s;
}

// Column j of the step matrix: a_A A + a_K2 K2 + U_J rJ_j + U rP_j, over n
// entries. Separate arrays, said so with __restrict (vector registers).
template <int n>
void step_matrix_column(double a_A, const double* __restrict A, double a_K2, const double* __restrict K2,
                        const double* __restrict UJ, double rJ, const double* __restrict U, double rP,
                        double* __restrict out) {
    for (int i = 0; i < n; ++i) out[i] = a_A * A[i] + a_K2 * K2[i] + UJ[i] * rJ + U[i] * rP;
}
template <int n>
void add_column(double a, const double* __restrict X, double* __restrict out) {
    for (int i = 0; i < n; ++i) out[i] += a * X[i];
}

// newmark_system for n modes known to the compiler.
template <int n>
void newmark_system_fixed(const SystemTerms& st, const StepTerms& t, const PointTerms& p, const Motion& mo,
                          const LoadCase& lc, double h, const double* q, const double* qd, double* A, double* r) {
    const bool printed = lc.formulation == Formulation::printed;
    const double vB = mo.v_B, aB = mo.a_B, vB2 = vB * vB;
    const double w = (printed && p.telescopic) ? mo.v + vB : mo.v;  // as in assemble
    const double mP = lc.m_P, me = t.m_e, zeta2 = 2.0 * lc.zeta;
    const double hc = 0.5 * h, hk = 0.25 * h * h;  // the weights of C and K
    // The rank-one rows of assemble (C gets U_J cJ^T + U cP^T, K U_J kJ^T +
    // U kP^T), their dot products with qd and q, and the rows of the step
    // matrix rJ = m_e U_J + h/2 cJ + h^2/4 kJ, rP likewise.
    double rJ[n], rP[n];
    double dJ = 0.0, dP = 0.0;  // cJ.qd + kJ.q, cP.qd + kP.q
    for (int i = 0; i < n; ++i) {
        const double cJ = (2.0 * me * vB) * t.UJ_L[i];
        const double cP = (2.0 * mP) * (vB * p.U_L[i] + w * p.Ux[i]);
        const double kJ = me * (vB2 * t.UJ_LL[i] + aB * t.UJ_L[i]);
        const double kP = mP * (vB2 * p.U_LL[i] + aB * p.U_L[i] + (2.0 * w * vB) * p.Ux_L[i] + (w * w) * p.Uxx[i] +
                                mo.a * p.Ux[i]);
        rJ[i] = me * t.UJ[i] + hc * cJ + hk * kJ;
        rP[i] = mP * p.U[i] + hc * cP + hk * kP;
        dJ += cJ * qd[i] + kJ * q[i];
        dP += cP * qd[i] + kP * q[i];
    }
    // C = 2 v_B Cv + ..., K = diag(omega^2) + v_B^2 K2 + a_B A + ...; consistent Cv = A.
    const double a_Cv = hc * 2.0 * vB;
    const double a_A = printed ? hk * aB : a_Cv + hk * aB, a_K2 = hk * vB2;
    const double *Am = t.A.data(), *K2 = t.K2.data(), *Cv = st.Cv.data(), *UJ = t.UJ.data(), *U = p.U.data();
    for (int j = 0; j < n; ++j) {
        double* col = A + j * n;
        step_matrix_column<n>(a_A, Am + j * n, a_K2, K2 + j * n, UJ, rJ[j], U, rP[j], col);
        if (printed) add_column<n>(a_Cv, Cv + j * n, col);
        const double wj = t.omega[j];
        if (st.Mb != nullptr) {
            add_column<n>(1.0, st.Mb->col(j).data(), col);
            add_column<n>(hk, st.Kb->col(j).data(), col);
            col[j] += hc * (zeta2 * wj);
        } else {
            col[j] += 1.0 + hc * (zeta2 * wj) + hk * (wj * wj);
        }
        // F - C qd - K q, column by column of C and K's matrices.
        const double xA = printed ? aB * q[j] : 2.0 * vB * qd[j] + aB * q[j];
        add_column<n>(-xA, Am + j * n, r);
        add_column<n>(-vB2 * q[j], K2 + j * n, r);
        if (printed) add_column<n>(-2.0 * vB * qd[j], Cv + j * n, r);
        if (st.Kb != nullptr) {
            add_column<n>(-q[j], st.Kb->col(j).data(), r);
            r[j] -= (zeta2 * wj) * qd[j];
        } else {
            r[j] -= (wj * wj) * q[j] + (zeta2 * wj) * qd[j];
        }
    }
    for (int i = 0; i < n; ++i) r[i] -= dJ * UJ[i] + dP * U[i];
}

// The joints of stages 3 and 4 in Newmark's matrix and right-hand side, as
// m_e in newmark_system_fixed (kept apart: two stages run that as it was).
void add_joints_to_newmark(const SystemTerms& st, const Motion& mo, double h, const double* q, const double* qd,
                           int n, double* A, double* r) {
    const double vB = mo.v_B, aB = mo.a_B, vB2 = vB * vB, hc = 0.5 * h, hk = 0.25 * h * h;
    for (int k = 0; k < st.joints; ++k) {
        const SystemTerms::Joint& J = st.joint[k];
        const double *UK = J.U->data(), *UK_L = J.U_L->data(), *UK_LL = J.U_LL->data();
        double rK[kMaxModes], dK = 0.0;
        for (int i = 0; i < n; ++i) {
            const double cK = (2.0 * J.m * vB) * UK_L[i];
            const double kK = J.m * (vB2 * UK_LL[i] + aB * UK_L[i]);
            rK[i] = J.m * UK[i] + hc * cK + hk * kK;
            dK += cK * qd[i] + kK * q[i];
        }
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) A[j * n + i] += rK[j] * UK[i];
        for (int i = 0; i < n; ++i) r[i] -= dK * UK[i];
    }
}

}  // namespace

void newmark_system(const StepTerms& t, const PointTerms& p, const Motion& mo, const LoadCase& lc, double h,
                    const Vec& q, const Vec& qd, Mat& A, Vec& rhs) {
    const SystemTerms st = of(t, lc);
    const Eigen::Index n = t.A.rows();
    A.resize(n, n);
    rhs = load(st, p, mo, lc);
    with_fixed_size(static_cast<int>(n), [&](auto size) {
        newmark_system_fixed<decltype(size)::value>(st, t, p, mo, lc, h, q.data(), qd.data(), A.data(), rhs.data());
    });
    if (st.joints > 0) add_joints_to_newmark(st, mo, h, q.data(), qd.data(), static_cast<int>(n), A.data(), rhs.data());
}

namespace {
// Column j of M = I + m_e U_J U_J^T + m_P U U^T, summed as assemble sums it.
void mass_column(Eigen::Index n, Eigen::Index j, const double* __restrict UJ, double mJ, const double* __restrict U,
                 double mU, double* __restrict M) {
    for (Eigen::Index i = 0; i < n; ++i) M[i] = ((i == j) ? 1.0 : 0.0) + UJ[i] * mJ + U[i] * mU;
}
}  // namespace

void mass_matrix(const StepTerms& t, const PointTerms& p, double m_P, Mat& M) {
    const Eigen::Index n = t.A.rows();
    if (t.Mb != nullptr) {
        M = *t.Mb;
        for (Eigen::Index j = 0; j < n; ++j)
            for (Eigen::Index i = 0; i < n; ++i) M(i, j) = M(i, j) + t.UJ[i] * (t.m_e * t.UJ[j]) + p.U[i] * (m_P * p.U[j]);
    } else {
        M.resize(n, n);
        for (Eigen::Index j = 0; j < n; ++j)
            mass_column(n, j, t.UJ.data(), t.m_e * t.UJ[j], p.U.data(), m_P * p.U[j], M.col(j).data());
    }
    for (int j = 0; j + 2 < t.stages; ++j) M.noalias() += t.m_e_more[j] * t.UK[j] * t.UK[j].transpose();
}

void assemble_system(const LengthTerms& t, const PointTerms& p, const Motion& mo, const LoadCase& lc,
                     ModalSystem& s) {
    const Combined c(t, lc.formulation);
    assemble(of(t, c), p, mo, lc, s);
    s.F = load(of(t, c), p, mo, lc);
}

void assemble_system(const StepTerms& t, const PointTerms& p, const Motion& mo, const LoadCase& lc,
                     ModalSystem& s) {
    const SystemTerms st = of(t, lc);
    assemble(st, p, mo, lc, s);
    s.F = load(st, p, mo, lc);
}

Vec load_vector(const LengthTerms& t, const PointTerms& p, const Motion& mo, const LoadCase& lc) {
    const Combined c(t, lc.formulation);
    return load(of(t, c), p, mo, lc);
}

Vec load_vector(const StepTerms& t, const PointTerms& p, const Motion& mo, const LoadCase& lc) {
    return load(of(t, lc), p, mo, lc);
}

}  // namespace tb
