#include "hidden_symbols.h"
#include "step_terms.h"

#include <algorithm>
#include <cmath>

#include "fixed_size.h"
#include "length_table.h"
#include "vector_math.h"

namespace tb TB_HIDDEN {
namespace {

// Where the fields lie in pack_length_data's row (length_table.h): per mode
// omega and the coefficients of each segment (each value, d, dd), m_e, the
// matrices S1, S2, G1, G2, G3, the vectors omega, fb, UJ, UJ_L, UJ_LL, Ut,
// Ut_L, Ut_LL, fx, f2, then the joints of stages 3 and 4.
struct FullLayout {
    std::size_t n;
    int stages;
    std::size_t mode() const { return mode_jet_width(stages); }
    std::size_t m_e() const { return mode() * n; }
    std::size_t matrix(int k) const { return m_e() + 1 + k * n * n; }  // S1, S2, G1, G2, G3
    std::size_t vector(int k) const { return m_e() + 1 + 5 * n * n + k * n; }
    std::size_t joint(int j) const { return vector(10) + j * (1 + 3 * n); }
};
enum FullMatrix { kS1, kS2, kG1, kG2, kG3 };
enum FullVector { kOmega, kFb, kUJ, kUJ_L, kUJ_LL, kUt, kUt_L, kUt_LL, kFx, kF2 };

}  // namespace

void step_rows(const double* full, const StepLayout& s, double* out) {
    const std::size_t n = static_cast<std::size_t>(s.n), nn = n * n;
    const FullLayout f{n, s.stages};
    out[0] = full[f.m_e()];
    double* o = out + 1;
    for (int v : {kOmega, kUJ, kUJ_L, kUJ_LL, kFb, kFx, kF2}) {
        std::copy(full + f.vector(v), full + f.vector(v) + n, o);
        o += n;
    }
    const double *S1 = full + f.matrix(kS1), *S2 = full + f.matrix(kS2), *G1 = full + f.matrix(kG1),
                 *G2 = full + f.matrix(kG2), *G3 = full + f.matrix(kG3);
    // docs/model.md#galerkin: the paper's Eq. 15-16 carry 4 v_B^2 U'' and 4 v_B U'_t
    // in K and 4 v_B in C where the projection of its Eq. 7 gives 1, 2 and 2.
    const double k_mixed = s.printed ? 4.0 : 2.0, k_curv = s.printed ? 4.0 : 1.0;
    for (std::size_t k = 0; k < nn; ++k) o[k] = S1[k] + G1[k];
    o += nn;
    for (std::size_t k = 0; k < nn; ++k) o[k] = S2[k] + k_mixed * G2[k] + k_curv * G3[k];
    o += nn;
    if (s.printed) {
        for (std::size_t k = 0; k < nn; ++k) o[k] = S1[k] + 2.0 * G1[k];
        o += nn;
    }
    for (int v : {kUt, kUt_L, kUt_LL}) {
        std::copy(full + f.vector(v), full + f.vector(v) + n, o);
        o += n;
    }
    // The jets mode by mode in the full row, component by component here
    // (StepTerms): the point terms run over the modes with unit stride.
    for (std::size_t k = 0; k < 3; ++k, o += n)
        for (std::size_t i = 0; i < n; ++i) o[i] = full[f.mode() * i + k];
    for (int seg = 0; seg < s.stages; ++seg)
        for (std::size_t m = 0; m < 12; ++m, o += n)  // coefficients 4 seg .. 4 seg + 3, each a jet
            for (std::size_t i = 0; i < n; ++i) o[i] = full[f.mode() * i + 3 + 12 * seg + m];
    for (int j = 0; j + 2 < s.stages; ++j) {  // m_e,k, UK, UK_L, UK_LL: as they lie
        std::copy(full + f.joint(j), full + f.joint(j) + 1 + 3 * n, o);
        o += 1 + 3 * n;
    }
}

void size_step_terms(const StepLayout& s, double L2e, StepTerms& t) {
    const int n = s.n;
    t.L2e = L2e;
    t.printed = s.printed;
    for (Vec* v : {&t.omega, &t.UJ, &t.UJ_L, &t.UJ_LL, &t.fb, &t.fx, &t.f2, &t.Ut, &t.Ut_L, &t.Ut_LL}) v->resize(n);
    t.A.resize(n, n);
    t.K2.resize(n, n);
    t.Cm.resize(s.printed ? n : 0, s.printed ? n : 0);
    t.stages = s.stages;
    for (int j = 0; j + 2 < s.stages; ++j)
        for (Vec* v : {&t.UK[j], &t.UK_L[j], &t.UK_LL[j]}) v->resize(n);
}

void unpack_step_terms(const double* r, const StepLayout& s, double L2e, StepTerms& t) {
    size_step_terms(s, L2e, t);
    const std::size_t n = static_cast<std::size_t>(s.n), nn = n * n;
    t.m_e = *r++;
    for (Vec* v : {&t.omega, &t.UJ, &t.UJ_L, &t.UJ_LL, &t.fb, &t.fx, &t.f2}) {
        std::copy(r, r + n, v->data());
        r += n;
    }
    for (Mat* m : {&t.A, &t.K2}) {
        std::copy(r, r + nn, m->data());
        r += nn;
    }
    if (s.printed) {
        std::copy(r, r + nn, t.Cm.data());
        r += nn;
    }
    for (Vec* v : {&t.Ut, &t.Ut_L, &t.Ut_LL}) {
        std::copy(r, r + n, v->data());
        r += n;
    }
    std::copy(r, r + 3 * n, t.omega_jets);
    r += 3 * n;
    for (int seg = 0; seg < s.stages; ++seg) {
        std::copy(r, r + 12 * n, t.coef_jets[seg]);
        r += 12 * n;
    }
    for (int j = 0; j + 2 < s.stages; ++j) {
        t.m_e_more[j] = *r++;
        for (Vec* v : {&t.UK[j], &t.UK_L[j], &t.UK_LL[j]}) {
            std::copy(r, r + n, v->data());
            r += n;
        }
    }
    t.parts = all_segment_parts(s.stages) | kTipPart;
    t.Mb = t.Kb = nullptr;
}

void step_terms_of(const BasisAtLength& basis, const LengthTerms& terms, Formulation f, StepTerms& t) {
    const StepLayout layout{static_cast<int>(basis.modes.size()), f == Formulation::printed, terms.stages};
    const std::vector<double> full = pack_length_data(basis, terms);
    double rows[kMaxStepWidth];
    step_rows(full.data(), layout, rows);
    unpack_step_terms(rows, layout, basis.L2e, t);
    for (int j = 0; j + 2 < terms.stages; ++j) t.X_more[j] = terms.X_more[j];
    t.Mb = &terms.Mb;
    t.Kb = &terms.Kb;
}

namespace {

// point_terms on one segment, n modes. A segment s >= 2 starts at a joint
// X_s that moves with L2e (d X_s / d L2e = s - 1), so xi = x - X_s changes
// with L2e at fixed x; on the first two xi_d = 0 and its terms add zeros.
// n known to the compiler: the loops over the modes run on vector registers
// without the checks and remainders of a count known only at run time (300
// instructions of 2200 at 8 modes). Each size its own function, not inlined
// into point_terms (docs/performance.md#more-stages-what-the-general-basis-costs-at-two-stages).
#if defined(__GNUC__) || defined(__clang__)
#define TB_NOINLINE __attribute__((noinline))
#elif defined(_MSC_VER)
#define TB_NOINLINE __declspec(noinline)
#else
#define TB_NOINLINE
#endif

template <int n>
TB_NOINLINE void point_terms_on(const BeamSegments& b, const StepTerms& t, double x, int segment, PointTerms& p) {
    // mode_shape.h's shape_derivatives in jets of L2e at fixed x, written
    // out: U = c1 cos(beta xi) + c2 sin(beta xi) + c3 exp(-beta xi) + c4 exp(-beta (l - xi))
    // with beta = kappa sqrt(omega) and l the segment's length. Three passes
    // over the modes, each free of calls so that it runs on vector registers:
    // the arguments, their sin, cos and exp (vector_math.h), the products.
    const double kappa = std::sqrt(std::sqrt(segment_rhoA(b, segment) / segment_EI(b, segment)));
    const double xi = segment == 0 ? x : x - segment_start(b, segment, t.L2e);
    const double l = segment_length(b, segment, t.L2e), l_d = segment == 0 ? 0.0 : 1.0;  // l and dl/dL2e
    const double xi_d = segment >= 2 ? -(segment - 1.0) : 0.0;                            // d xi / d L2e
    const double r = l - xi, r_d = l_d - xi_d;                                             // to the far end
    const double *__restrict wv = t.omega_jets, *__restrict wd = wv + n, *__restrict wdd = wv + 2 * n;
    double bv[kMaxModes], bd[kMaxModes], th[kMaxModes], th_d[kMaxModes], th_dd[kMaxModes];
    double near_arg[kMaxModes], far_arg[kMaxModes], a_d[kMaxModes], a_dd[kMaxModes];
    for (int i = 0; i < n; ++i) {
        const double sq = std::sqrt(wv[i]);
        const double v = kappa * sq, d = kappa * (wd[i] / (2.0 * sq)),
                     dd = kappa * (wdd[i] / (2.0 * sq) - wd[i] * wd[i] / (4.0 * sq * sq * sq));
        bv[i] = v;
        bd[i] = d;
        // theta = beta xi and its L2e-derivatives; the far end's exponent a = -beta (l - xi)
        th[i] = v * xi;
        near_arg[i] = -th[i];
        th_d[i] = d * xi + v * xi_d;
        th_dd[i] = dd * xi + 2.0 * d * xi_d;
        far_arg[i] = -(v * r);
        a_d[i] = -(d * r + v * r_d);
        a_dd[i] = -(dd * r + 2.0 * d * r_d);
    }
    double sn[kMaxModes], cs[kMaxModes], e3[kMaxModes], e4[kMaxModes];
    sin_cos_each(th, sn, cs, n);
    exp_each(near_arg, e3, n);
    exp_each(far_arg, e4, n);
    // The coefficient jets component by component (StepTerms): c_j's value,
    // d and dd of mode i at (3 (j - 1) + 0, 1, 2) n + i.
    // Into local arrays, copied out after: the compiler then knows that the
    // stores do not alias the jets it reads.
    const double* cj = t.coef_jets[segment];
    double U[kMaxModes], U_L[kMaxModes], U_LL[kMaxModes], Ux[kMaxModes], Ux_L[kMaxModes], Uxx[kMaxModes];
    for (int i = 0; i < n; ++i) {
        const double s = sn[i], c = cs[i], td = th_d[i], tdd = th_dd[i];
        const double C[3] = {c, -s * td, -c * td * td - s * tdd};
        const double S[3] = {s, c * td, -s * td * td + c * tdd};
        const double E3[3] = {e3[i], -e3[i] * td, e3[i] * (td * td - tdd)};
        const double E4[3] = {e4[i], e4[i] * a_d[i], e4[i] * (a_dd[i] + a_d[i] * a_d[i])};
        // jet products c * X: (v, d, dd)
        auto mul = [&](int j, const double* y, double* out) {
            const double c0 = cj[(3 * j) * n + i], c1 = cj[(3 * j + 1) * n + i], c2 = cj[(3 * j + 2) * n + i];
            out[0] = c0 * y[0];
            out[1] = c1 * y[0] + c0 * y[1];
            out[2] = c2 * y[0] + 2.0 * c1 * y[1] + c0 * y[2];
        };
        double c1C[3], c2S[3], c2C[3], c1S[3], p3[3], p4[3];
        mul(0, C, c1C);
        mul(1, S, c2S);
        mul(1, C, c2C);
        mul(0, S, c1S);
        mul(2, E3, p3);
        mul(3, E4, p4);
        double u[3];
        for (int k = 0; k < 3; ++k) u[k] = (c1C[k] + c2S[k]) + (p3[k] + p4[k]);
        const double a2v = (c2C[0] - c1S[0]) + (p4[0] - p3[0]), a2d = (c2C[1] - c1S[1]) + (p4[1] - p3[1]);
        const double v = bv[i];
        U[i] = u[0];
        U_L[i] = u[1];
        U_LL[i] = u[2];
        Ux[i] = v * a2v;
        Ux_L[i] = bd[i] * a2v + v * a2d;
        Uxx[i] = (v * v) * (-(c1C[0] + c2S[0]) + (p3[0] + p4[0]));
    }
    std::copy(U, U + n, p.U.data());
    std::copy(U_L, U_L + n, p.U_L.data());
    std::copy(U_LL, U_LL + n, p.U_LL.data());
    std::copy(Ux, Ux + n, p.Ux.data());
    std::copy(Ux_L, Ux_L + n, p.Ux_L.data());
    std::copy(Uxx, Uxx + n, p.Uxx.data());
}

}  // namespace

void point_terms(const BeamSegments& b, const StepTerms& t, double x, PointTerms& p) {
    const int n = static_cast<int>(t.omega.size());
    const int segment = segment_of(b, x, t.L2e);
    p.telescopic = segment > 0;
    p.x = x;
    for (Vec* v : {&p.U, &p.U_L, &p.U_LL, &p.Ux, &p.Ux_L, &p.Uxx}) v->resize(n);
    with_fixed_size(n, [&](auto size) { point_terms_on<decltype(size)::value>(b, t, x, segment, p); });
}

}  // namespace tb
