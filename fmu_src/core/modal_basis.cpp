#include "modal_basis.h"

#include "quadrature.h"

namespace tb {

BasisAtLength basis_by_differences(const BeamSegments& b, double L2e, int n, double h) {
    std::vector<Mode> s[5];
    for (int k = 0; k < 5; ++k) s[k] = stepped_modes(b, L2e + (k - 2) * h, n);
    auto jet = [h](double fm2, double fm1, double f0, double fp1, double fp2) {
        return Jet(f0, (fm2 - 8.0 * fm1 + 8.0 * fp1 - fp2) / (12.0 * h),
                   (-fm2 + 16.0 * fm1 - 30.0 * f0 + 16.0 * fp1 - fp2) / (12.0 * h * h));
    };
    BasisAtLength out;
    out.L2e = L2e;
    out.modes.resize(n);
    for (int i = 0; i < n; ++i) {
        out.modes[i].omega = jet(s[0][i].omega, s[1][i].omega, s[2][i].omega, s[3][i].omega, s[4][i].omega);
        for (int k = 0; k < 8; ++k)
            out.modes[i].coef[k] =
                jet(s[0][i].coef[k], s[1][i].coef[k], s[2][i].coef[k], s[3][i].coef[k], s[4][i].coef[k]);
    }
    return out;
}

double overlap_mass(double L1, double L2, double rhoA2, double L2e) {
    const double a = L1 - L2 + L2e;
    return rhoA2 * (3.0 * std::pow(L1, 4) - 4.0 * L1 * a * a * a + std::pow(a, 4)) / (8.0 * std::pow(L1, 3));
}

namespace {

// U^(m) at a fixed x (the jet carries U_L, U_LL there).
Jet field(const BeamSegments& b, const BasisAtLength& basis, int i, double x, int m) {
    const ModeJet& md = basis.modes[i];
    return shape_derivative<Jet>(b, md.omega, md.coef, Jet(basis.L2e, 1.0, 0.0), Jet(x), x > b.L1, m);
}

double beta(const BeamSegments& b, double omega, bool telescopic) {
    return telescopic ? std::pow(omega * omega * b.rhoA2 / b.EI2, 0.25)
                      : std::pow(omega * omega * b.rhoA1 / b.EI1, 0.25);
}

}  // namespace

LengthTerms length_terms(const BeamSegments& b, double L2, const BasisAtLength& basis) {
    const int n = static_cast<int>(basis.modes.size());
    const double L = basis.L2e;
    LengthTerms t;
    t.L2e = L;
    t.m_e = overlap_mass(b.L1, L2, b.rhoA2, L);
    t.omega.resize(n);
    for (int i = 0; i < n; ++i) t.omega[i] = basis.modes[i].omega.v;
    for (Mat* m : {&t.Mb, &t.Kb, &t.S1, &t.S2, &t.G1, &t.G2, &t.G3}) m->setZero(n, n);
    t.fb.setZero(n);

    const QuadratureRule g = gauss_legendre(12);
    const double wmax = t.omega[n - 1];
    for (int seg = 0; seg < 2; ++seg) {
        const bool tele = seg == 1;
        const double a = tele ? b.L1 : 0.0, len = tele ? L : b.L1;
        const double rhoA = tele ? b.rhoA2 : b.rhoA1, EI = tele ? b.EI2 : b.EI1;
        const QuadratureRule r = composite_rule(g, quadrature_panels(beta(b, wmax, tele), len), a, a + len);
        Vec U(n), U_L(n), U_LL(n), Ux(n), Ux_L(n), Uxx(n);
        for (std::size_t k = 0; k < r.x.size(); ++k) {
            // Nodes of the telescopic part sit strictly inside it, never at x = L1.
            for (int i = 0; i < n; ++i) {
                const Jet u = field(b, basis, i, r.x[k], 0);
                U[i] = u.v;
                U_L[i] = u.d;
                U_LL[i] = u.dd;
                const Jet ux = field(b, basis, i, r.x[k], 1);
                Ux[i] = ux.v;
                Ux_L[i] = ux.d;
                Uxx[i] = field(b, basis, i, r.x[k], 2).v;
            }
            const double w = r.w[k];
            t.Mb.noalias() += (w * rhoA) * U * U.transpose();
            t.Kb.noalias() += (w * EI) * Uxx * Uxx.transpose();
            t.S1.noalias() += (w * rhoA) * U * U_L.transpose();
            t.S2.noalias() += (w * rhoA) * U * U_LL.transpose();
            t.fb += (w * rhoA) * U;
            if (tele) {
                t.G1.noalias() += (w * rhoA) * U * Ux.transpose();
                t.G2.noalias() += (w * rhoA) * U * Ux_L.transpose();
                t.G3.noalias() += (w * rhoA) * U * Uxx.transpose();
            }
        }
    }
    t.UJ.resize(n); t.UJ_L.resize(n); t.UJ_LL.resize(n);
    t.Ut.resize(n); t.Ut_L.resize(n); t.Ut_LL.resize(n);
    for (int i = 0; i < n; ++i) {
        const Jet uj = field(b, basis, i, b.L1, 0);
        t.UJ[i] = uj.v; t.UJ_L[i] = uj.d; t.UJ_LL[i] = uj.dd;
        // Along the tip x = L1 + L2e the jet's d/dL is the total derivative U' + U_L.
        const ModeJet& md = basis.modes[i];
        const Jet ut = shape_derivative<Jet>(b, md.omega, md.coef, Jet(L, 1.0, 0.0), Jet(b.L1 + L, 1.0, 0.0), true, 0);
        t.Ut[i] = ut.v; t.Ut_L[i] = ut.d; t.Ut_LL[i] = ut.dd;
    }
    return t;
}

PointTerms point_terms(const BeamSegments& b, const BasisAtLength& basis, double x) {
    const int n = static_cast<int>(basis.modes.size());
    PointTerms p;
    p.telescopic = x > b.L1;
    for (Vec* v : {&p.U, &p.U_L, &p.U_LL, &p.Ux, &p.Ux_L, &p.Uxx}) v->resize(n);
    for (int i = 0; i < n; ++i) {
        const Jet u = field(b, basis, i, x, 0);
        const Jet ux = field(b, basis, i, x, 1);
        p.U[i] = u.v; p.U_L[i] = u.d; p.U_LL[i] = u.dd;
        p.Ux[i] = ux.v; p.Ux_L[i] = ux.d;
        p.Uxx[i] = field(b, basis, i, x, 2).v;
    }
    return p;
}

}  // namespace tb
