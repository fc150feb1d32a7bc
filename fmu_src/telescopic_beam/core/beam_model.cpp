#include "hidden_symbols.h"
#include "beam_model.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "axial_load.h"
#include "basis_source.h"
#include "fundamental_frequency.h"
#include "kinematics.h"
#include "modal_matrices.h"
#include "newmark.h"

namespace tb TB_HIDDEN {
namespace {
// Formats the parts as an ostream does, only when there is something to say
// (a stream per communication step would be a cost of every step).
template <typename... Parts>
void append(std::string& text, const Parts&... parts) {
    std::ostringstream o;
    (o << ... << parts);
    text += o.str();
}
}  // namespace

// The integrator state (time, drive, nm, base, ...) is the IntegratorState
// base, so that state() is a copy of it and restore() an assignment; the
// members below are the parameters, what is built from them, and what
// follows from the state.
struct BeamModel::Impl : IntegratorState {
    Parameters p;
    BeamSegments seg;
    DriveLimits lim;
    LoadCase load;
    AxialBodies bodies;  // the rigid stages: the axial balances of every internal step, the rigid inertia
    BasisSource source;

    ModalSystem sys;
    PointTerms point;  // at the mass, of the last assembly
    Outputs out;

    explicit Impl(const Parameters& prm)
        : p(prm),
          seg(beam_segments(prm)),
          lim(drive_limits(prm)),
          load{prm.m_P, prm.g, prm.zeta, prm.formulation, prm.L1},
          bodies(prm),
          source(seg, prm.L2, prm.n_modes, prm.tabulate, prm.L2e_lower(), prm.L2e_max(), prm.formulation) {}

    // Commanded drive velocities and base motion at tau after the start of the communication step.
    static void commanded(const DriveInputs& in, double tau, double& vP, double& vB, BaseMotion& base) {
        const double s = in.has_derivatives ? tau : 0.0;
        vP = in.v_P + in.dv_P * s;
        vB = in.v_B + in.dv_B * s;
        base = BaseMotion{in.base.a + in.dbase.a * s, in.base.omega + in.dbase.omega * s,
                          in.base.alpha + in.dbase.alpha * s, in.base.ax + in.dbase.ax * s,
                          in.base.theta + in.dbase.theta * s};
    }

    // What the step interpolates at L2e, with the jets of x's segment, and
    // the tip's values for the outputs.
    const StepTerms& step_terms(double L2e, double x, unsigned more = 0) {
        return source.step_terms(L2e, segment_part(segment_of(seg, x, L2e)) | more);
    }

    // K_bend = diag(omega^2): the modes are K_bend-orthonormal (docs/model.md#galerkin).
    // The direct path keeps the quadrature's K_bend (step_terms.h).
    static Mat bending_stiffness(const StepTerms& t) {
        if (t.Kb != nullptr) return *t.Kb;
        return t.omega.array().square().matrix().asDiagonal();
    }

    void assemble_at(const DriveState& d, double aB, double a_mass, const BaseMotion& b) {
        const StepTerms& st = step_terms(d.L2e, d.x_P);
        point_terms(seg, st, d.x_P, point);
        assemble_system(st, point, Motion{d.v_B, aB, d.v, a_mass, b}, load, sys);
    }

    // One Newmark step of length h to the drive state d (the point terms
    // there too): the step's matrix and right-hand side from their factors,
    // the same system as assemble_at's to rounding (modal_matrices.h).
    void newmark_at(const DriveState& d, double aB, double a_mass, const BaseMotion& b, double h) {
        const StepTerms& st = step_terms(d.L2e, d.x_P);
        point_terms(seg, st, d.x_P, point);
        Vec q_pred, qd_pred, rhs;
        Mat A;
        newmark_predict(h, nm, q_pred, qd_pred);
        newmark_system(st, point, Motion{d.v_B, aB, d.v, a_mass, b}, load, h, q_pred, qd_pred, A, rhs);
        newmark_correct(h, A, rhs, q_pred, qd_pred, nm);
    }

    // Static solution K_bend q = F of the configuration (L2e, x_P) with the
    // base's motion b held and the material speeds v_B, v (docs/model.md#base-coupling:
    // the Coriolis load is part of F).
    Vec static_solution(double L2e, double x_P, const BaseMotion& b, double vB, double v) {
        const StepTerms& st = step_terms(L2e, x_P);
        PointTerms pt;
        point_terms(seg, st, x_P, pt);
        return bending_stiffness(st).ldlt().solve(load_vector(st, pt, Motion{vB, 0.0, v, 0.0, b}, load));
    }

    // d/dt of the static solution along the initial motion of the drives. With
    // the drives at speed, q' = 0 would describe a different velocity field in
    // every basis (u_t = U q' + U_L v_B q); following the static shape,
    // u_t = d(u_static)/dt, is the same field in any basis and is q' = 0 when
    // the drives are at rest (docs/model.md#time-integration).
    // The base's motion is held at its value at t0 (docs/model.md#base-coupling: the
    // boom does not anticipate the base), so only the drives move the shape.
    Vec quasi_static_rate(const DriveState& d, const BaseMotion& b) {
        const int n = p.n_modes;
        Vec rate = Vec::Zero(n);
        if (d.v_B != 0.0) {
            const double delta = 1e-4;  // [m]: truncation delta^2, round-off eps/delta, both < 1e-8
            const double lo = std::max(lim.L2e_min, d.L2e - delta), hi = std::min(lim.L2e_max, d.L2e + delta);
            // The mass keeps its ground position while only the extension changes.
            rate += (static_solution(hi, d.x_P, b, d.v_B, d.v) - static_solution(lo, d.x_P, b, d.v_B, d.v)) /
                    (hi - lo) * d.v_B;
        }
        if (d.v != 0.0) {
            // dF/dx_P = -m_P ((g + A) U'(x_P) + alpha_base U(x_P)), A = A(x_P, v): U' is continuous across the joint.
            const StepTerms& st = step_terms(d.L2e, d.x_P);
            PointTerms pt;
            point_terms(seg, st, d.x_P, pt);
            const double gA = p.g + b.a + b.alpha * d.x_P + 2.0 * b.omega * d.v;
            Vec dF = -gA * p.m_P * pt.Ux;
            if (b.alpha != 0.0) dF -= (b.alpha * p.m_P) * pt.U;
            rate += bending_stiffness(st).ldlt().solve(dF) * d.v;
        }
        return rate;
    }

    void initialize(const DriveInputs& in) {
        drive = initial_drive_state(p.L2e0, p.xP0, in.v_P, in.v_B, lim);
        last_inputs = in;
        a_B = 0.0;
        a = 0.0;
        a_P = 0.0;
        base = in.base;
        axial = AxialImpulse{};
        const int n = p.n_modes;
        if (p.initial_state == InitialState::static_equilibrium) {
            // K_bend q0 = F (docs/model.md#time-integration and #base-coupling: F with the base's motion at t0)
            nm.q = static_solution(drive.L2e, drive.x_P, base, drive.v_B, drive.v);
            nm.qd = quasi_static_rate(drive, base);
        } else {
            nm.q.setZero(n);
            nm.qd.setZero(n);
        }
        assemble_at(drive, 0.0, 0.0, base);
        nm.qdd = sys.M.partialPivLu().solve(sys.F - sys.C * nm.qd - sys.K * nm.q);
        update_outputs();
    }

    bool state_is_finite() const {
        return nm.q.allFinite() && nm.qd.allFinite() && nm.qdd.allFinite() && std::isfinite(drive.L2e) &&
               std::isfinite(drive.x_P);
    }

    // After assemble_at or newmark_at at the current drive state (point belongs to it).
    void update_outputs() {
        const StepTerms& lt = step_terms(drive.L2e, drive.x_P, kTipPart);
        const PointTerms& pt = point;
        const double vB = drive.v_B;
        Outputs o;
        o.u_tip = lt.Ut.dot(nm.q);
        // Total time derivatives at the material tip point, which moves with v_B (docs/model.md#outputs).
        o.v_tip = lt.Ut.dot(nm.qd) + vB * lt.Ut_L.dot(nm.q);
        o.a_tip = lt.Ut.dot(nm.qdd) + 2.0 * vB * lt.Ut_L.dot(nm.qd) + (vB * vB * lt.Ut_LL + a_B * lt.Ut_L).dot(nm.q);
        // Gravity alone (docs/model.md#base-coupling): u_dyn then holds the response to the base's motion too.
        Vec F_gravity = -p.g * (lt.fb + lt.m_e * lt.UJ + p.m_P * pt.U);
        for (int j = 0; j + 2 < lt.stages; ++j) F_gravity -= (p.g * lt.m_e_more[j]) * lt.UK[j];  // docs/model.md#more-stages-equation
        const Mat Kb = bending_stiffness(lt);
        o.u_static = lt.Ut.dot(solve_bending(Kb, F_gravity));
        o.u_dyn = o.u_tip - o.u_static;
        o.u_P = pt.U.dot(nm.q);
        o.x_P = drive.x_P;
        o.L2e = drive.L2e;
        o.L_tip = joint_position(lim, lim.stages, drive.L2e);
        if (lim.stages >= 3) o.L3e = exposed_length(lim.offset, 2, drive.L2e);
        if (lim.stages >= 4) o.L4e = exposed_length(lim.offset, 3, drive.L2e);
        o.stage_P = mass_segment(lim, drive.x_P, drive.L2e) + 1;
        Mat M;
        mass_matrix(lt, pt, p.m_P, M);
        LoadedModes loaded{Kb, M, lt.UJ, lt.m_e, pt.U, p.m_P};
        // f1 with every point mass (docs/model.md#more-stages-equation).
        loaded.more = lt.stages - 2;
        for (int j = 0; j < loaded.more; ++j) loaded.UK[j] = &lt.UK[j], loaded.m_more[j] = lt.m_e_more[j];
        const double w2 = lowest_eigenvalue(loaded);
        o.f1 = std::sqrt(std::max(0.0, w2)) / (2.0 * std::acos(-1.0));
        o.on_telescopic = drive.x_P > p.L1;
        o.at_end_stop = drive.extension_stopped || drive.mass_stopped;
        loads_on_base(o);
        const AxialLoads ax = axial.span > 0.0 ? axial.mean() : axial_loads_now();
        o.N_root = ax.N_root;
        o.F_drive_P = ax.F_drive_P;
        o.F_drive_B = ax.F_drive_B;
        out = o;
    }

    // The axial balances of the last internal step: its drive accelerations
    // are constant over it, the configuration and the base's motion those at its end.
    AxialLoads axial_loads_now() const {
        return axial_loads(bodies, AxialMotion{drive.L2e, drive.x_P, a_B, a_P}, base);
    }

    // docs/model.md#base-coupling: the rigid inertia about the root, and F_root,
    // M_root summed over the real mass distribution: each material point's
    // g + A(x, w) and the acceleration of its deflection. Integrals of the
    // modal accelerations converge with the modes like the displacement does;
    // EI u''(0) would converge like the curvature at the clamp, far slower.
    // With more stages every stage's material moves at its own (k - 1) v_B
    // (docs/model.md#more-stages-loads).
    void loads_on_base(Outputs& o) {
        const double xP = drive.x_P, mP = p.m_P;
        const double vB = drive.v_B, v = drive.v, aB = a_B;
        const RigidInertia r = rigid_inertia(bodies, drive.L2e, xP);
        o.m_boom = r.m_boom;
        o.S_root = r.S_root;
        o.J_root = r.J_root;
        const double gz = p.g + base.a;
        // Rigid part: the uniform g + a_base, alpha_base x, and 2 omega_base w
        // of the telescopic material and of the mass.
        double F = o.m_boom * gz + base.alpha * o.S_root + 2.0 * base.omega * (r.momentum * vB + mP * v);
        double M = o.S_root * gz + base.alpha * o.J_root + 2.0 * base.omega * (r.momentum_moment * vB + mP * v * xP);
        // The deflection's accelerations: u_tt everywhere, D_B u - u_tt on the
        // telescopic material, D_v u at the mass (sections 3 and 9).
        const Vec &q = nm.q, &qd = nm.qd, &qdd = nm.qdd;
        const LoadTerms& ld = source.loads(drive.L2e);
        auto material = [&](const Vec& P, const Vec& P_L, const Vec& P_LL, const Vec& Tx, const Vec& Tx_L,
                            const Vec& Txx) {
            return P.dot(qdd) + 2.0 * vB * P_L.dot(qd) + (vB * vB) * P_LL.dot(q) + aB * P_L.dot(q) +
                   2.0 * vB * (Tx.dot(qd) + vB * Tx_L.dot(q)) + (vB * vB) * Txx.dot(q) + aB * Tx.dot(q);
        };
        F += material(ld.P0, ld.P0_L, ld.P0_LL, ld.T0x, ld.T0x_L, ld.T0xx);
        M += material(ld.P1, ld.P1_L, ld.P1_LL, ld.T1x, ld.T1x_L, ld.T1xx);
        const PointTerms& pt = point;
        const double Dv = pt.U.dot(qdd) + 2.0 * vB * pt.U_L.dot(qd) + (vB * vB) * pt.U_LL.dot(q) +
                          aB * pt.U_L.dot(q) + 2.0 * v * (pt.Ux.dot(qd) + vB * pt.Ux_L.dot(q)) +
                          (v * v) * pt.Uxx.dot(q) + a * pt.Ux.dot(q);
        o.F_root = F + mP * Dv;
        o.M_root = M + mP * xP * Dv;
    }

    // The internal steps' ends tau are offsets from tc (the absolute time would
    // round them to its ulp); tc + tau only names a time.
    StepReport advance(double tc, double h, const DriveInputs& given, InputUpdate* update) {
        DriveInputs in = given;
        StepReport rep;
        const IntegratorState state0 = *this;  // kept if the step turns non-finite
        const Outputs out0 = out;
        axial = AxialImpulse{};  // the outputs were evaluated at tc
        const long n_steps = std::max(1L, static_cast<long>(std::ceil(h / p.dt - 1e-9)));
        std::string msg;
        double tau_prev = 0.0;
        for (long k = 0; k < n_steps; ++k) {
            const double tau_next = (k == n_steps - 1) ? h : (k + 1) * p.dt;
            const double t_next = tc + tau_next;
            if (update != nullptr) update->inputs_at(t_next, in);
            const double hk = tau_next - tau_prev;
            double vP, vB;
            BaseMotion b;
            commanded(in, tau_next, vP, vB, b);
            const DriveStep ds = drive_step(drive, vP, vB, hk, lim);
            if (ds.extension_stop_hit) {
                rep.end_stop_hit = true;
                append(msg, "extension reached its end stop at t = ", t_next, " s (L2e = ", ds.next.L2e, " m, allowed [",
                       lim.L2e_min, ", ", lim.L2e_max, "]); v_B held at 0. ");
            }
            if (ds.mass_stop_hit) {
                rep.end_stop_hit = true;
                append(msg, "the mass reached the end of the boom at t = ", t_next, " s (x_P = ", ds.next.x_P,
                       " m, allowed [0, ", joint_position(lim, lim.stages, ds.next.L2e), "]); v_P held at 0. ");
            }
            if (ds.crossed_joint && ds.joint_step != 0.0) {
                rep.joint_impulse_crossed = true;
                rep.joint_impulse = p.m_P * ds.joint_step;
                rep.impulse_joint = ds.joint;
                rep.impulse_time = t_next;
            }
            drive = ds.next;
            a_B = ds.a_B;
            a = ds.a;
            a_P = ds.a_P;
            base = b;
            newmark_at(drive, ds.a_B, ds.a, base, hk);
            if (!state_is_finite()) {
                static_cast<IntegratorState&>(*this) = state0;
                out = out0;
                assemble_at(drive, a_B, a, base);  // point terms, M and F of the kept state
                rep.ok = false;
                rep.message = "the modal state became non-finite at t = " + std::to_string(t_next) +
                              " s; outputs keep their last finite values";
                return rep;
            }
            axial.add(axial_loads_now(), hk);
            tau_prev = tau_next;
            if (update != nullptr && k < n_steps - 1 && update->wants_outputs()) {
                time = t_next;
                update_outputs();
                axial = AxialImpulse{};
                update->step_finished(t_next);
            }
        }
        time = tc + h;
        last_inputs = in;
        update_outputs();
        rep.message = msg;
        return rep;
    }
};

namespace {
const Parameters& checked(const Parameters& p) {
    const std::vector<std::string> errors = parameter_errors(p);
    if (!errors.empty()) {
        std::string all;
        for (const std::string& e : errors) all += (all.empty() ? "" : "; ") + e;
        throw std::invalid_argument(all);
    }
    return p;
}
}  // namespace

BeamModel::BeamModel(const Parameters& p, const DriveInputs& initial_inputs, double start_time)
    : impl_(std::make_unique<Impl>(checked(p))) {
    impl_->time = start_time;
    impl_->initialize(initial_inputs);
}

BeamModel::~BeamModel() = default;

StepReport BeamModel::advance(double h, const DriveInputs& inputs, InputUpdate* update) {
    return impl_->advance(impl_->time, h, inputs, update);
}

StepReport BeamModel::advance_from(double t_from, double h, const DriveInputs& inputs, InputUpdate* update) {
    return impl_->advance(t_from, h, inputs, update);
}

void BeamModel::deflection(std::size_t n, const double x[], double u[]) {
    Impl& m = *impl_;
    const double tip = joint_position(m.lim, m.lim.stages, m.drive.L2e);
    const StepTerms& st = m.source.step_terms(m.drive.L2e, all_segment_parts(m.seg.stages));
    PointTerms pt;
    for (std::size_t i = 0; i < n; ++i) {
        if (x[i] == tip) {
            u[i] = m.out.u_tip;
        } else {
            point_terms(m.seg, st, x[i], pt);
            u[i] = pt.U.dot(m.nm.q);
        }
    }
}
const Outputs& BeamModel::outputs() const { return impl_->out; }
const Parameters& BeamModel::parameters() const { return impl_->p; }
double BeamModel::time() const { return impl_->time; }

IntegratorState BeamModel::state() const { return *impl_; }

std::string BeamModel::restore(const IntegratorState& s) {
    Impl& m = *impl_;
    const Eigen::Index n = m.p.n_modes;
    if (s.nm.q.size() != n || s.nm.qd.size() != n || s.nm.qdd.size() != n)
        return "state has " + std::to_string(s.nm.q.size()) + " modes, this instance has n_modes = " +
               std::to_string(n);
    const double L2e = s.drive.L2e, x_P = s.drive.x_P, L2e_lo = m.lim.L2e_min, L2e_max = m.lim.L2e_max;
    if (!(std::isfinite(L2e) && L2e >= L2e_lo && L2e <= L2e_max))
        return "state L2e = " + std::to_string(L2e) + " is out of range [" + std::to_string(L2e_lo) + ", " +
               std::to_string(L2e_max) + "]";
    const double tip = joint_position(m.lim, m.lim.stages, L2e);
    if (!(std::isfinite(x_P) && x_P >= 0.0 && x_P <= tip))
        return "state x_P = " + std::to_string(x_P) + " is off the boom [0, " + std::to_string(tip) + "]";
    std::string non_finite;
    struct FiniteCheck {
        std::string& found;
        void operator()(double x, const char* what) const {
            if (found.empty() && !std::isfinite(x)) found = what;
        }
        void operator()(bool, const char*) const {}
        void operator()(const Vec& q, const Vec& qd, const Vec& qdd) const {
            if (found.empty() && !(q.allFinite() && qd.allFinite() && qdd.allFinite())) found = "a modal coordinate";
        }
    };
    visit_state_fields(s, FiniteCheck{non_finite});
    if (!non_finite.empty()) return "state holds a non-finite value: " + non_finite;
    if (!(s.axial.span >= 0.0))
        return "state holds a negative interval of the axial outputs (span = " + std::to_string(s.axial.span) +
               " s, allowed >= 0)";
    static_cast<IntegratorState&>(m) = s;
    m.assemble_at(m.drive, m.a_B, m.a, m.base);  // M, F and the point terms of the restored state
    m.update_outputs();
    return "";
}

}  // namespace tb
