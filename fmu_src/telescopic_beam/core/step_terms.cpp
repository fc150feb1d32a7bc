#include "hidden_symbols.h"
#include "step_terms.h"

#include <algorithm>
#include <cmath>

#include "length_table.h"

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
    for (std::size_t i = 0; i < n; ++i, o += 3) std::copy(full + f.mode() * i, full + f.mode() * i + 3, o);
    for (int seg = 0; seg < s.stages; ++seg)
        for (std::size_t i = 0; i < n; ++i, o += 12) {
            const double* c = full + f.mode() * i + 3 + 12 * seg;  // coefficients 4 seg .. 4 seg + 3
            std::copy(c, c + 12, o);
        }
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
    t.segments = (1u << s.stages) - 1u;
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

// point_terms on one segment. moving: the segment starts at a joint that
// moves with L2e (segment s >= 2 starts at X_s, d X_s / d L2e = s - 1), so
// xi = x - X_s changes with L2e at fixed x; the first two segments do not,
// and keep the arithmetic they had.
// Each instantiation its own function: inlined together into point_terms,
// the two-segment loop compiled into more instructions than it had on its
// own (docs/performance.md#more-stages-what-the-general-basis-costs-at-two-stages).
#if defined(__GNUC__) || defined(__clang__)
#define TB_NOINLINE __attribute__((noinline))
#elif defined(_MSC_VER)
#define TB_NOINLINE __declspec(noinline)
#else
#define TB_NOINLINE
#endif

template <bool moving>
TB_NOINLINE void point_terms_on(const BeamSegments& b, const StepTerms& t, double x, int segment, PointTerms& p) {
    const int n = static_cast<int>(t.omega.size());
    // mode_shape.h's shape_derivatives in jets of L2e at fixed x, written
    // out: U = c1 cos(beta xi) + c2 sin(beta xi) + c3 exp(-beta xi) + c4 exp(-beta (l - xi))
    // with beta = kappa sqrt(omega) and l the segment's length.
    const double kappa = std::sqrt(std::sqrt(segment_rhoA(b, segment) / segment_EI(b, segment)));
    const double xi = segment == 0 ? x : x - segment_start(b, segment, t.L2e);
    const double l = segment_length(b, segment, t.L2e), l_d = segment == 0 ? 0.0 : 1.0;  // l and dl/dL2e
    const double xi_d = moving ? -(segment - 1.0) : 0.0;                                  // d xi / d L2e
    const double* cj = t.coef_jets[segment];
    for (int i = 0; i < n; ++i, cj += 12) {
        const double* w = t.omega_jets + 3 * i;
        const double sq = std::sqrt(w[0]);
        const double bv = kappa * sq, bd = kappa * (w[1] / (2.0 * sq)),
                     bdd = kappa * (w[2] / (2.0 * sq) - w[1] * w[1] / (4.0 * sq * sq * sq));
        // theta = beta xi and its L2e-derivatives
        const double th = bv * xi;
        double th_d = bd * xi, th_dd = bdd * xi;
        if (moving) th_d += bv * xi_d, th_dd += 2.0 * bd * xi_d;
        const double s = std::sin(th), c = std::cos(th);
        const double C[3] = {c, -s * th_d, -c * th_d * th_d - s * th_dd};
        const double S[3] = {s, c * th_d, -s * th_d * th_d + c * th_dd};
        const double e3 = std::exp(-th);
        const double E3[3] = {e3, -e3 * th_d, e3 * (th_d * th_d - th_dd)};
        // the far end's exponent a = -beta (l - xi)
        const double r = l - xi, r_d = moving ? l_d - xi_d : l_d;
        const double a_d = -(bd * r + bv * r_d), a_dd = -(bdd * r + 2.0 * bd * r_d);
        const double e4 = std::exp(-(bv * r));
        const double E4[3] = {e4, e4 * a_d, e4 * (a_dd + a_d * a_d)};
        // jet products c * X: (v, d, dd)
        auto mul = [](const double* a, const double* y, double* out) {
            out[0] = a[0] * y[0];
            out[1] = a[1] * y[0] + a[0] * y[1];
            out[2] = a[2] * y[0] + 2.0 * a[1] * y[1] + a[0] * y[2];
        };
        double c1C[3], c2S[3], c2C[3], c1S[3], p3[3], p4[3];
        mul(cj + 0, C, c1C);
        mul(cj + 3, S, c2S);
        mul(cj + 3, C, c2C);
        mul(cj + 0, S, c1S);
        mul(cj + 6, E3, p3);
        mul(cj + 9, E4, p4);
        double u[3], ux[2];
        for (int k = 0; k < 3; ++k) u[k] = (c1C[k] + c2S[k]) + (p3[k] + p4[k]);
        const double a2v = (c2C[0] - c1S[0]) + (p4[0] - p3[0]), a2d = (c2C[1] - c1S[1]) + (p4[1] - p3[1]);
        ux[0] = bv * a2v;
        ux[1] = bd * a2v + bv * a2d;
        p.U[i] = u[0];
        p.U_L[i] = u[1];
        p.U_LL[i] = u[2];
        p.Ux[i] = ux[0];
        p.Ux_L[i] = ux[1];
        p.Uxx[i] = (bv * bv) * (-(c1C[0] + c2S[0]) + (p3[0] + p4[0]));
    }
}

}  // namespace

void point_terms(const BeamSegments& b, const StepTerms& t, double x, PointTerms& p) {
    const int n = static_cast<int>(t.omega.size());
    const int segment = segment_of(b, x, t.L2e);
    p.telescopic = segment > 0;
    p.x = x;
    for (Vec* v : {&p.U, &p.U_L, &p.U_LL, &p.Ux, &p.Ux_L, &p.Uxx}) v->resize(n);
    if (segment >= 2)
        point_terms_on<true>(b, t, x, segment, p);
    else
        point_terms_on<false>(b, t, x, segment, p);
}

}  // namespace tb
