#include "hidden_symbols.h"
#include "parameters.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tb TB_HIDDEN {

namespace {

// L_ke0 - L2e0: stage k's exposed length minus stage 2's, fixed by synchronous telescoping.
double offset(const Parameters& p, int k) { return p.upper[k - 3].Le0 - p.L2e0; }

// The bounds on L2e of stages 3.. (docs/model.md#more-stages-kinematics): L_ke in
// [L_ke_min, L_k]; a_k >= a_(k-1), i.e. the hidden part of stage k fits in
// stage k - 1: L_ke >= L_k - L_(k-1); the tip within L_max.
void upper_stage_bounds(const Parameters& p, double& lo, double& hi) {
    double offsets = 0.0;
    for (int k = 3; k <= p.n_stages; ++k) {
        const UpperStage& u = p.upper[k - 3];
        const double d = offset(p, k), inner_L = k == 3 ? p.L2 : p.upper[k - 4].L;
        lo = std::max({lo, u.Le_min - d, u.L - inner_L - d});
        hi = std::min(hi, u.L - d);
        offsets += d;
    }
    hi = std::min(hi, (p.L_max - p.L1 - offsets) / (p.n_stages - 1));
}

}  // namespace

double Parameters::L2e_max() const {
    double lo = L2e_min, hi = std::min(L2, L_max - L1);
    if (n_stages > 2) upper_stage_bounds(*this, lo, hi);
    return hi;
}

double Parameters::L2e_lower() const {
    double lo = L2e_min, hi = std::min(L2, L_max - L1);
    if (n_stages > 2) upper_stage_bounds(*this, lo, hi);
    return lo;
}

BeamSegments beam_segments(const Parameters& p) {
    BeamSegments b{p.L1, p.rhoA1, p.EI1, p.rhoA2, p.EI2};
    b.stages = p.n_stages;
    for (int k = 3; k <= p.n_stages; ++k) {
        const UpperStage& u = p.upper[k - 3];
        b.offset[k - 3] = offset(p, k);
        b.rhoA_more[k - 3] = u.rhoA;
        b.EI_more[k - 3] = u.EI;
        b.L_more[k - 3] = u.L;
    }
    return b;
}

DriveLimits drive_limits(const Parameters& p) {
    DriveLimits lim{p.L1, p.L2e_lower(), p.L2e_max()};
    lim.stages = p.n_stages;
    lim.offset = beam_segments(p).offset;
    return lim;
}

namespace {

std::string fmt(double x) {
    std::ostringstream s;
    s.precision(10);
    s << x;
    return s.str();
}

void require_in(std::vector<std::string>& out, const char* name, double x, double lo, double hi,
                const std::string& why = "") {
    if (!(std::isfinite(x) && x >= lo && x <= hi))
        out.push_back(std::string(name) + " = " + fmt(x) + " is out of range [" + fmt(lo) + ", " + fmt(hi) +
                      "]" + (why.empty() ? "" : " (" + why + ")"));
}

}  // namespace

std::vector<std::string> parameter_errors(const Parameters& p) {
    std::vector<std::string> e;
    // Physical ranges wide enough for any boom, narrow enough that the
    // eigenproblem stays computable (subnormal or astronomic values are refused).
    require_in(e, "L1", p.L1, 1e-3, 1e3, "length, m");
    require_in(e, "L2", p.L2, 1e-3, 1e3, "length, m");
    require_in(e, "rhoA1", p.rhoA1, 1e-3, 1e6, "mass per length, kg/m");
    require_in(e, "rhoA2", p.rhoA2, 1e-3, 1e6, "mass per length, kg/m");
    require_in(e, "EI1", p.EI1, 1e-3, 1e13, "bending stiffness, N m2");
    require_in(e, "EI2", p.EI2, 1e-3, 1e13, "bending stiffness, N m2");
    require_in(e, "m_P", p.m_P, 0.0, 1e7, "a mass, kg");
    require_in(e, "g", p.g, 0.0, 100.0, "gravity, m/s2");
    require_in(e, "dt", p.dt, 1e-7, 0.1, "internal step, s");
    require_in(e, "zeta", p.zeta, 0.0, 0.99, "modal damping ratio");
    if (p.n_modes < kMinModes || p.n_modes > kMaxModes)
        e.push_back("n_modes = " + std::to_string(p.n_modes) + " is out of range [" + std::to_string(kMinModes) +
                    ", " + std::to_string(kMaxModes) + "]");
    const int f = static_cast<int>(p.formulation);
    if (f != 1 && f != 2)
        e.push_back("formulation = " + std::to_string(f) + " is out of range {1 (consistent), 2 (as printed)}");
    if (p.n_stages < kMinStages || p.n_stages > kMaxStages) {
        e.push_back("n_stages = " + std::to_string(p.n_stages) + " is out of range [" + std::to_string(kMinStages) +
                    ", " + std::to_string(kMaxStages) + "]");
        return e;
    }
    // docs/model.md#more-stages-parameters: stages 3 and 4, where they exist.
    static const char* const kNames[2][5] = {{"L3", "rhoA3", "EI3", "L3e0", "L3e_min"},
                                             {"L4", "rhoA4", "EI4", "L4e0", "L4e_min"}};
    for (int k = 3; k <= p.n_stages; ++k) {
        const UpperStage& u = p.upper[k - 3];
        const char* const* n = kNames[k - 3];
        require_in(e, n[0], u.L, 1e-3, 1e3, "length, m");
        require_in(e, n[1], u.rhoA, 1e-3, 1e6, "mass per length, kg/m");
        require_in(e, n[2], u.EI, 1e-3, 1e13, "bending stiffness, N m2");
    }
    if (p.formulation == Formulation::printed && p.n_stages > 2)
        e.push_back("formulation = 2 is not allowed with n_stages = " + std::to_string(p.n_stages) +
                    ": the paper's printed coefficients exist for two stages only");
    const int s = static_cast<int>(p.initial_state);
    if (s != 1 && s != 2)
        e.push_back("initial_state = " + std::to_string(s) +
                    " is out of range {1 (static equilibrium), 2 (undeformed at rest)}");
    if (!e.empty()) return e;  // the checks below need sane values

    // The segments' wavenumbers (rhoA/EI)^(1/4) at one frequency: a contrast
    // beyond 100 (1e8 in rhoA/EI) is no telescopic boom, and the boundary
    // system's scales would then span more than double precision resolves.
    const double contrast = std::pow((p.rhoA2 * p.EI1) / (p.rhoA1 * p.EI2), 0.25);
    if (!(contrast >= 1e-2 && contrast <= 1e2))
        e.push_back("rhoA2/EI2 against rhoA1/EI1: the wavenumber ratio ((rhoA2 EI1)/(rhoA1 EI2))^(1/4) = " +
                    fmt(contrast) + " is out of range [0.01, 100]");
    if (!e.empty()) return e;

    if (!(std::isfinite(p.L_max) && p.L_max > p.L1))
        e.push_back("L_max = " + fmt(p.L_max) + " is out of range: must exceed L1 = " + fmt(p.L1));
    if (!e.empty()) return e;
    double tip0 = p.L1 + p.L2e0;
    if (p.n_stages > 2) {
        // docs/model.md#more-stages-parameters: the start of stages 3 and 4.
        double a = p.L1 - p.L2 + p.L2e0;  // a_2 at the start; tip0 runs through the joints
        for (int k = 3; k <= p.n_stages; ++k) {
            const UpperStage& u = p.upper[k - 3];
            const char* const* n = kNames[k - 3];
            const std::string K = std::to_string(k), J = std::to_string(k - 1);
            if (!(std::isfinite(u.Le_min) && u.Le_min > 0.0 && u.Le_min < u.L))
                e.push_back(std::string(n[4]) + " = " + fmt(u.Le_min) + " is out of range: must be > 0 and < " + n[0] +
                            " = " + fmt(u.L));
            else if (!(std::isfinite(u.Le0) && u.Le0 >= u.Le_min && u.Le0 <= u.L))
                e.push_back(std::string(n[3]) + " = " + fmt(u.Le0) + " is out of range [" + n[4] + ", " + n[0] +
                            "] = [" + fmt(u.Le_min) + ", " + fmt(u.L) + "]");
            if (!e.empty()) return e;
            const double a_k = tip0 - (u.L - u.Le0);
            if (a_k < a)
                e.push_back(std::string(n[3]) + " = " + fmt(u.Le0) + " puts the overlap start a_" + K + " = X_" + J +
                            " - L" + K + " + L" + K + "e0 = " + fmt(a_k) + " below a_" + J + " = " + fmt(a) +
                            ": stage " + K + " would leave stage " + J + " (rule a_" + K + " >= a_" + J + ")");
            tip0 += u.Le0;
            a = a_k;
        }
        if (!e.empty()) return e;
        if (tip0 > p.L_max * (1.0 + 1e-12))
            e.push_back(std::string("L2e0 = ") + fmt(p.L2e0) + ": the start tip L1 + L2e0 + L3e0" +
                        (p.n_stages == 4 ? " + L4e0" : "") + " = " + fmt(tip0) + " is beyond L_max = " + fmt(p.L_max));
        if (!e.empty()) return e;
        const double lo = p.L2e_lower(), hi = p.L2e_max();
        if (!(lo < hi))
            e.push_back("L2e_min = " + fmt(p.L2e_min) + ": the stages leave no extension, L2e from " + fmt(lo) +
                        " to " + fmt(hi) + " (the first limit of L_ke_min, L_k, a_k >= a_(k-1) and L_max)");
        if (!e.empty()) return e;
    }
    const double L2e_max = p.L2e_max();
    // The overlap starts at a = L1 - L2 + L2e, which docs/model.md#geometry needs in [0, L1].
    const double L2e_lowest = std::max(0.0, p.L2 - p.L1);
    if (!(std::isfinite(p.L2e_min) && p.L2e_min > 0.0 && p.L2e_min >= L2e_lowest && p.L2e_min < L2e_max))
        e.push_back("L2e_min = " + fmt(p.L2e_min) + " is out of range: must be > 0, >= L2 - L1 = " +
                    fmt(p.L2 - p.L1) + " (overlap start a >= 0) and < L2e_max = min(L2, L_max - L1) = " +
                    fmt(L2e_max));
    if (!e.empty()) return e;
    require_in(e, "L2e0", p.L2e0, p.L2e_min, L2e_max,
               p.n_stages == 2 ? "between L2e_min and L2e_max = min(L2, L_max - L1)"
                               : "between L2e_min and L2e_max, the first limit of the stages");
    if (!e.empty()) return e;
    require_in(e, "xP0", p.xP0, 0.0, tip0, p.n_stages == 2 ? "on the boom, 0 <= xP0 <= L1 + L2e0" : "on the boom, 0 <= xP0 <= the start tip");
    return e;
}

}  // namespace tb
