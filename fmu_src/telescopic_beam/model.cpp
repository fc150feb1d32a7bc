// The adapter between the FMI wrapper and the physics core: value references
// of modelDescription.xml onto tb::Parameters, tb::DriveInputs, tb::Outputs
// and tb::BeamModel, and the model part of the FMU state.
#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "hidden_symbols.h"
#include "beam_model.h"
#include "model_api.h"
#include "parameters.h"
#include "table_cache.h"
#include "value_refs.h"

namespace tb_fmi TB_HIDDEN {

namespace {

// Everything the model part of an FMU state holds (fmi/fmu_state.h gives the
// envelope around it).
struct Snapshot {
    tb::Parameters params;
    tb::DriveInputs inputs;  // the values and derivatives set last, not yet applied
    bool stepping = false;
    double start_time = 0.0;
    tb::IntegratorState integrator;  // only when stepping
};

// The Real outputs that are not finite ("" when all are): the FMU never hands
// out a NaN, whatever parameters the core admitted.
std::string non_finite_outputs(const tb::Outputs& o) {
    std::string names;
    const std::pair<const char*, double> all[] = {
        {"u_tip", o.u_tip}, {"v_tip", o.v_tip}, {"a_tip", o.a_tip}, {"u_static", o.u_static}, {"u_dyn", o.u_dyn},
        {"u_P", o.u_P},     {"x_P", o.x_P},     {"L2e", o.L2e},     {"L_tip", o.L_tip},       {"f1", o.f1},
        {"F_root", o.F_root}, {"M_root", o.M_root}, {"m_boom", o.m_boom}, {"S_root", o.S_root}, {"J_root", o.J_root},
        {"N_root", o.N_root}, {"F_drive_P", o.F_drive_P}, {"F_drive_B", o.F_drive_B}};
    for (const auto& [name, value] : all)
        if (!std::isfinite(value)) names += (names.empty() ? "" : ", ") + std::string(name);
    return names;
}

bool same_parameters(const tb::Parameters& a, const tb::Parameters& b) {
    return a.L1 == b.L1 && a.L2 == b.L2 && a.rhoA1 == b.rhoA1 && a.rhoA2 == b.rhoA2 && a.EI1 == b.EI1 &&
           a.EI2 == b.EI2 && a.m_P == b.m_P && a.g == b.g && a.L_max == b.L_max && a.L2e_min == b.L2e_min &&
           a.L2e0 == b.L2e0 && a.xP0 == b.xP0 && a.n_modes == b.n_modes && a.dt == b.dt && a.zeta == b.zeta &&
           a.formulation == b.formulation && a.initial_state == b.initial_state && a.tabulate == b.tabulate;
}

void write_parameters(ByteWriter& w, const tb::Parameters& p) {
    for (double x : {p.L1, p.L2, p.rhoA1, p.rhoA2, p.EI1, p.EI2, p.m_P, p.g, p.L_max, p.L2e_min, p.L2e0, p.xP0, p.dt,
                     p.zeta})
        w.f64(x);
    w.i32(p.n_modes);
    w.i32(static_cast<std::int32_t>(p.formulation));
    w.i32(static_cast<std::int32_t>(p.initial_state));
    w.boolean(p.tabulate);
}

void write_base(ByteWriter& w, const tb::BaseMotion& b) {
    w.f64(b.a);
    w.f64(b.omega);
    w.f64(b.alpha);
    w.f64(b.ax);
    w.f64(b.theta);
}

void write_inputs(ByteWriter& w, const tb::DriveInputs& in) {
    w.f64(in.v_P);
    w.f64(in.v_B);
    w.f64(in.dv_P);
    w.f64(in.dv_B);
    write_base(w, in.base);
    write_base(w, in.dbase);
    w.boolean(in.has_derivatives);
}

void write_vector(ByteWriter& w, const std::vector<double>& v) {
    for (double x : v) w.f64(x);
}

void write_integrator(ByteWriter& w, const tb::IntegratorState& s) {
    for (double x : {s.time, s.L2e, s.x_P, s.v_B, s.v_P, s.v, s.a_B, s.a, s.a_P}) w.f64(x);
    write_base(w, s.base);
    w.u32(static_cast<std::uint32_t>(s.q.size()));
    write_vector(w, s.q);
    write_vector(w, s.qd);
    write_vector(w, s.qdd);
    write_inputs(w, s.last_inputs);
    w.boolean(s.extension_stopped);
    w.boolean(s.mass_stopped);
    for (double x : {s.axial.sum.N_root, s.axial.sum.F_drive_P, s.axial.sum.F_drive_B, s.axial.span}) w.f64(x);
}

void read_parameters(ByteReader& r, tb::Parameters& p) {
    for (double* x : {&p.L1, &p.L2, &p.rhoA1, &p.rhoA2, &p.EI1, &p.EI2, &p.m_P, &p.g, &p.L_max, &p.L2e_min, &p.L2e0,
                      &p.xP0, &p.dt, &p.zeta}) {
        *x = r.f64();
        if (r.ok() && !std::isfinite(*x)) r.fail("a parameter is not finite");
    }
    p.n_modes = r.i32();
    const std::int32_t formulation = r.i32();
    const std::int32_t initial_state = r.i32();
    p.tabulate = r.boolean();
    if (!r.ok()) return;
    // The setters never let these out of their XML ranges, so neither may a state.
    if (p.n_modes < tb::kMinModes || p.n_modes > tb::kMaxModes)
        r.fail("n_modes = " + std::to_string(p.n_modes) + " is out of range [" + std::to_string(tb::kMinModes) +
               ", " + std::to_string(tb::kMaxModes) + "]");
    else if (formulation != 1 && formulation != 2)
        r.fail("formulation = " + std::to_string(formulation) + " is out of range {1, 2}");
    else if (initial_state != 1 && initial_state != 2)
        r.fail("initial_state = " + std::to_string(initial_state) + " is out of range {1, 2}");
    p.formulation = static_cast<tb::Formulation>(formulation);
    p.initial_state = static_cast<tb::InitialState>(initial_state);
}

void read_inputs(ByteReader& r, tb::DriveInputs& in) {
    for (double* x : {&in.v_P, &in.v_B, &in.dv_P, &in.dv_B, &in.base.a, &in.base.omega, &in.base.alpha, &in.base.ax,
                      &in.base.theta, &in.dbase.a, &in.dbase.omega, &in.dbase.alpha, &in.dbase.ax,
                      &in.dbase.theta}) {
        *x = r.f64();
        if (r.ok() && !std::isfinite(*x)) r.fail("an input or input derivative is not finite");
    }
    in.has_derivatives = r.boolean();
}

void read_vector(ByteReader& r, std::vector<double>& v, std::size_t n) {
    v.assign(n, 0.0);
    for (double& x : v) {
        x = r.f64();
        if (r.ok() && !std::isfinite(x)) r.fail("a modal coordinate is not finite");
    }
}

void read_integrator(ByteReader& r, const tb::Parameters& p, tb::IntegratorState& s) {
    for (double* x : {&s.time, &s.L2e, &s.x_P, &s.v_B, &s.v_P, &s.v, &s.a_B, &s.a, &s.a_P, &s.base.a,
                      &s.base.omega, &s.base.alpha, &s.base.ax, &s.base.theta}) {
        *x = r.f64();
        if (r.ok() && !std::isfinite(*x)) r.fail("the time, a position, a velocity or an acceleration is not finite");
    }
    const std::uint32_t n = r.u32();
    if (r.ok() && n != static_cast<std::uint32_t>(p.n_modes)) {
        r.fail("the state has " + std::to_string(n) + " modal coordinates, its n_modes is " +
               std::to_string(p.n_modes));
        return;
    }
    read_vector(r, s.q, n);
    read_vector(r, s.qd, n);
    read_vector(r, s.qdd, n);
    read_inputs(r, s.last_inputs);
    s.extension_stopped = r.boolean();
    s.mass_stopped = r.boolean();
    for (double* x : {&s.axial.sum.N_root, &s.axial.sum.F_drive_P, &s.axial.sum.F_drive_B, &s.axial.span}) {
        *x = r.f64();
        if (r.ok() && !std::isfinite(*x)) r.fail("an axial impulse or its interval is not finite");
    }
    if (!r.ok()) return;
    // The same ranges as tb::BeamModel::restore, checked here already so that
    // fmi2DeSerializeFMUstate rejects such bytes instead of fmi2SetFMUstate.
    if (!(s.L2e >= p.L2e_min && s.L2e <= p.L2e_max()))
        r.fail("L2e = " + std::to_string(s.L2e) + " is outside [L2e_min, L2e_max]");
    else if (!(s.x_P >= 0.0 && s.x_P <= p.L1 + s.L2e))
        r.fail("x_P = " + std::to_string(s.x_P) + " is off the boom");
    else if (!(s.axial.span >= 0.0))
        r.fail("the axial outputs' interval = " + std::to_string(s.axial.span) + " s is negative (allowed >= 0)");
}

std::string parse_snapshot(ByteReader& r, SteppingRequirement need, Snapshot& s) {
    read_parameters(r, s.params);
    read_inputs(r, s.inputs);
    const std::string machine = read_machine_part(r, need, s.stepping, s.start_time);
    if (!machine.empty()) return machine;
    if (s.stepping) {
        const std::vector<std::string> errors = tb::parameter_errors(s.params);
        if (!errors.empty()) return "the state's parameters are not admissible: " + errors.front();
        read_integrator(r, s.params, s.integrator);
        if (!r.ok()) return r.error();
    }
    if (r.remaining() != 0) return std::to_string(r.remaining()) + " unexpected bytes after the model state";
    return "";
}

// An intermediate update around the internal steps: the master may set the
// inputs during hook.inputs_at(t); they are the values the internal step ending
// at t ramps to, and stay until set again.
class HookedInputs final : public tb::InputUpdate {
public:
    HookedInputs(IntermediateHook* hook, const tb::DriveInputs& inputs) : hook_(hook), inputs_(inputs) {}
    void inputs_at(double t, tb::DriveInputs& in) override {
        hook_->inputs_at(t);
        in = inputs_;
    }
    bool wants_outputs() const override { return hook_->wants_outputs(); }
    void step_finished(double t) override { hook_->step_finished(t); }

private:
    IntermediateHook* hook_;
    const tb::DriveInputs& inputs_;
};

class TelescopicBeamModel final : public Model {
public:
    void set_real(ValueRef vr, double value) override {
        switch (vr) {
            case vr::v_P: set_input(inputs_.v_P, value); return;
            case vr::v_B: set_input(inputs_.v_B, value); return;
            case vr::a_base: set_input(inputs_.base.a, value); return;
            case vr::omega_base: set_input(inputs_.base.omega, value); return;
            case vr::alpha_base: set_input(inputs_.base.alpha, value); return;
            case vr::ax_base: set_input(inputs_.base.ax, value); return;
            case vr::theta_base: set_input(inputs_.base.theta, value); return;
            case vr::L1: set_parameter(params_.L1, value); return;
            case vr::L2: set_parameter(params_.L2, value); return;
            case vr::rhoA1: set_parameter(params_.rhoA1, value); return;
            case vr::rhoA2: set_parameter(params_.rhoA2, value); return;
            case vr::EI1: set_parameter(params_.EI1, value); return;
            case vr::EI2: set_parameter(params_.EI2, value); return;
            case vr::m_P: set_parameter(params_.m_P, value); return;
            case vr::g: set_parameter(params_.g, value); return;
            case vr::L_max: set_parameter(params_.L_max, value); return;
            case vr::L2e_min: set_parameter(params_.L2e_min, value); return;
            case vr::L2e0: set_parameter(params_.L2e0, value); return;
            case vr::xP0: set_parameter(params_.xP0, value); return;
            case vr::dt: set_parameter(params_.dt, value); return;
            case vr::zeta: set_parameter(params_.zeta, value); return;
            default: throw std::logic_error("set_real: no settable Real with value reference " + std::to_string(vr));
        }
    }

    void set_integer(ValueRef vr, int value) override {
        // The wrapper has checked value against the XML's min and max, so the
        // enum casts below only ever see 1 or 2.
        switch (vr) {
            case vr::n_modes: set_parameter(params_.n_modes, value); return;
            case vr::formulation: set_parameter(params_.formulation, static_cast<tb::Formulation>(value)); return;
            case vr::initial_state:
                set_parameter(params_.initial_state, static_cast<tb::InitialState>(value));
                return;
            default:
                throw std::logic_error("set_integer: no settable Integer with value reference " + std::to_string(vr));
        }
    }

    void set_boolean(ValueRef vr, bool value) override {
        if (vr != vr::tabulate)
            throw std::logic_error("set_boolean: no settable Boolean with value reference " + std::to_string(vr));
        set_parameter(params_.tabulate, value);
    }

    double get_real(ValueRef vr) const override {
        const tb::Outputs& o = outputs();
        switch (vr) {
            case vr::v_P: return inputs_.v_P;
            case vr::v_B: return inputs_.v_B;
            case vr::a_base: return inputs_.base.a;
            case vr::omega_base: return inputs_.base.omega;
            case vr::alpha_base: return inputs_.base.alpha;
            case vr::ax_base: return inputs_.base.ax;
            case vr::theta_base: return inputs_.base.theta;
            case vr::u_tip: return o.u_tip;
            case vr::v_tip: return o.v_tip;
            case vr::a_tip: return o.a_tip;
            case vr::u_static: return o.u_static;
            case vr::u_dyn: return o.u_dyn;
            case vr::u_P: return o.u_P;
            case vr::x_P: return o.x_P;
            case vr::L2e: return o.L2e;
            case vr::L_tip: return o.L_tip;
            case vr::f1: return o.f1;
            case vr::F_root: return o.F_root;
            case vr::M_root: return o.M_root;
            case vr::m_boom: return o.m_boom;
            case vr::S_root: return o.S_root;
            case vr::J_root: return o.J_root;
            case vr::N_root: return o.N_root;
            case vr::F_drive_P: return o.F_drive_P;
            case vr::F_drive_B: return o.F_drive_B;
            case vr::L1: return params_.L1;
            case vr::L2: return params_.L2;
            case vr::rhoA1: return params_.rhoA1;
            case vr::rhoA2: return params_.rhoA2;
            case vr::EI1: return params_.EI1;
            case vr::EI2: return params_.EI2;
            case vr::m_P: return params_.m_P;
            case vr::g: return params_.g;
            case vr::L_max: return params_.L_max;
            case vr::L2e_min: return params_.L2e_min;
            case vr::L2e0: return params_.L2e0;
            case vr::xP0: return params_.xP0;
            case vr::dt: return params_.dt;
            case vr::zeta: return params_.zeta;
            default: throw std::logic_error("get_real: no Real with value reference " + std::to_string(vr));
        }
    }

    int get_integer(ValueRef vr) const override {
        switch (vr) {
            case vr::n_modes: return params_.n_modes;
            case vr::formulation: return static_cast<int>(params_.formulation);
            case vr::initial_state: return static_cast<int>(params_.initial_state);
            default: throw std::logic_error("get_integer: no Integer with value reference " + std::to_string(vr));
        }
    }

    bool get_boolean(ValueRef vr) const override {
        switch (vr) {
            case vr::on_telescopic: return outputs().on_telescopic;
            case vr::at_end_stop: return outputs().at_end_stop;
            case vr::tabulate: return params_.tabulate;
            default: throw std::logic_error("get_boolean: no Boolean with value reference " + std::to_string(vr));
        }
    }

    bool set_input_derivative(ValueRef vr, double value) override {
        // docs/model.md#kinematics: the derivatives of v_P and v_B are the drive
        // accelerations; those of the base's motion (docs/model.md#base-coupling) its jerk and
        // angular acceleration; ax_base's its jerk and theta_base's its pitch rate
        // (docs/model.md#axial-load). The core applies input + derivative * (t - t_c).
        double* target = nullptr;
        switch (vr) {
            case vr::v_P: target = &inputs_.dv_P; break;
            case vr::v_B: target = &inputs_.dv_B; break;
            case vr::a_base: target = &inputs_.dbase.a; break;
            case vr::omega_base: target = &inputs_.dbase.omega; break;
            case vr::alpha_base: target = &inputs_.dbase.alpha; break;
            case vr::ax_base: target = &inputs_.dbase.ax; break;
            case vr::theta_base: target = &inputs_.dbase.theta; break;
            default: return false;
        }
        set_input(*target, value);
        inputs_.has_derivatives = true;
        return true;
    }

    std::vector<std::string> prepare(double start_time) override {
        if (stepping_ || (beam_ && !dirty_ && start_time == start_time_)) return {};
        std::vector<std::string> errors = tb::parameter_errors(params_);
        if (!errors.empty()) return errors;
        beam_.reset();
        std::unique_ptr<tb::BeamModel> built;
        try {
            // The inputs set so far are the drive speeds at start_time (docs/model.md#table-1:
            // drives already at speed, no ramp from zero).
            built = std::make_unique<tb::BeamModel>(params_, inputs_, start_time);
        } catch (const std::exception& e) {
            return {std::string("the model could not be built: ") + e.what()};
        }
        const std::string bad = non_finite_outputs(built->outputs());
        if (!bad.empty())
            return {"the initial state has non-finite outputs (" + bad +
                    "): the parameters are outside what the model can compute"};
        beam_ = std::move(built);
        start_time_ = start_time;
        dirty_ = false;
        return {};
    }

    void start_stepping() override { stepping_ = true; }
    bool stepping() const override { return stepping_; }
    double time() const override { return (beam_ && stepping_) ? beam_->time() : start_time_; }

    StepResult step(double t, double h, const Logger& log, IntermediateHook* hook) override {
        StepResult result;
        const bool was_on_telescopic = beam_->outputs().on_telescopic;
        const bool was_at_stop = beam_->outputs().at_end_stop;
        // Plain data, no allocation: what the getters show if this step fails.
        const tb::Outputs before = beam_->outputs();
        if (log.enabled(LogCategory::events)) {
            log_fast_rotation(log, h);
            log_steep_pitch(log, h);
        }
        HookedInputs update(hook, inputs_);
        tb::StepReport report = beam_->advance_from(t, h, inputs_, hook != nullptr ? &update : nullptr);
        if (report.ok && !non_finite_outputs(beam_->outputs()).empty()) {
            report.ok = false;
            report.message = "the outputs became non-finite (" + non_finite_outputs(beam_->outputs()) +
                             "); they keep their last finite values";
        }
        if (!report.ok) {
            frozen_outputs_ = before;
            frozen_ = true;
            result.status = StepStatus::error;
            result.message = std::move(report.message);
            return result;
        }
        // A drive reaching its end stop is normal operation (at_end_stop reports
        // it): an event, not an fmi2Warning, since strict masters end the run
        // at the first warning from fmi2DoStep.
        if (log.enabled(LogCategory::events)) log_events(log, was_on_telescopic, was_at_stop, report);
        return result;
    }

    void deflection_line(std::size_t n, double x[], double u[]) const override {
        const double tip = outputs().L_tip;
        // i / (n - 1) reaches 1 exactly at the last station: x[n - 1] is the tip.
        for (std::size_t i = 0; i < n; ++i) x[i] = tip * (static_cast<double>(i) / static_cast<double>(n - 1));
        if (!beam_) {
            for (std::size_t i = 0; i < n; ++i) u[i] = 0.0;
            return;
        }
        beam_->deflection(n, x, u);
    }

    void save(ByteWriter& w) const override {
        write_parameters(w, params_);
        write_inputs(w, inputs_);
        w.boolean(stepping_);
        w.f64(start_time_);
        if (stepping_) write_integrator(w, beam_->state());
    }

    std::string check(ByteReader& r, SteppingRequirement need) const override {
        Snapshot s;
        return parse_snapshot(r, need, s);
    }

    std::string restore(ByteReader& r, SteppingRequirement need) override {
        Snapshot s;
        std::string error = parse_snapshot(r, need, s);
        if (!error.empty()) return error;
        if (!s.stepping) {
            // Before initialization mode ends there is no integrator state: the
            // model is built again from these parameters when it is needed.
            beam_.reset();
            dirty_ = true;
        } else {
            error = restore_integrator(s);
            if (!error.empty()) return error;
            dirty_ = false;
        }
        params_ = s.params;
        inputs_ = s.inputs;
        stepping_ = s.stepping;
        start_time_ = s.start_time;
        frozen_ = false;
        return "";
    }

private:
    // Before the model is built the outputs read as zeros, never garbage.
    // After a failed step: the last finite outputs, whatever the core holds.
    const tb::Outputs& outputs() const {
        if (frozen_) return frozen_outputs_;
        return beam_ ? beam_->outputs() : no_outputs_;
    }

    template <class T>
    void set_parameter(T& field, T value) {
        field = value;
        dirty_ = true;
    }

    void set_input(double& field, double value) {
        field = value;
        if (!stepping_) dirty_ = true;  // in initialization the inputs are the start speeds
    }

    // Reuses the built model when the parameters are the same (a rollback),
    // otherwise builds one for the state's parameters (a fresh instance).
    // Leaves beam_ untouched on failure.
    std::string restore_integrator(const Snapshot& s) {
        if (beam_ && same_parameters(beam_->parameters(), s.params)) {
            const tb::IntegratorState previous = beam_->state();
            std::string error = beam_->restore(s.integrator);
            if (error.empty()) error = finite_outputs_problem(*beam_);
            if (!error.empty()) beam_->restore(previous);  // it was a valid state of this model
            return error;
        }
        std::unique_ptr<tb::BeamModel> fresh;
        try {
            fresh = std::make_unique<tb::BeamModel>(s.params, s.integrator.last_inputs, s.start_time);
        } catch (const std::exception& e) {
            return std::string("the state's model could not be built: ") + e.what();
        }
        std::string error = fresh->restore(s.integrator);
        if (error.empty()) error = finite_outputs_problem(*fresh);
        if (!error.empty()) return error;
        beam_ = std::move(fresh);
        return "";
    }

    static std::string finite_outputs_problem(const tb::BeamModel& beam) {
        const std::string bad = non_finite_outputs(beam.outputs());
        return bad.empty() ? "" : "the state gives non-finite outputs (" + bad + ")";
    }

    // docs/model.md#base-coupling takes the base's rotation as small: the frame turns
    // by omega_base h within a step while the model keeps g along -u and
    // neglects the axial components. Past kFastRotation the results are
    // still computable but leave that assumption: one message when a run
    // enters that regime (again only after it has left it), not an error and
    // not a warning status, since nothing is wrong with the call.
    void log_fast_rotation(const Logger& log, double h) {
        const double w0 = inputs_.base.omega;
        const double w1 = w0 + (inputs_.has_derivatives ? inputs_.dbase.omega * h : 0.0);
        const double turn = std::max(std::abs(w0), std::abs(w1)) * h;
        const bool fast = turn > kFastRotation;
        if (fast && !fast_rotation_logged_)
            log.log(Status::ok, LogCategory::events,
                    "t = " + std::to_string(beam_->time()) + " s: omega_base = " + std::to_string(w0) +
                        " rad/s turns the base by " + std::to_string(turn) + " rad within this communication step of " +
                        std::to_string(h) + " s (small-angle model: up to " + std::to_string(kFastRotation) +
                        " rad per step); the results leave the small-angle assumption");
        fast_rotation_logged_ = fast;
    }

    // docs/model.md#axial-load uses theta_base only for gravity's axial
    // component; the transverse gravity stays g (#base-coupling's small
    // angles). Beyond a quarter turn the boom points downwards and that
    // reading of g no longer holds: one message when a run enters that
    // regime (again only after it has left it), an event with fmi2OK, since
    // the call itself is valid and strict masters stop at a warning.
    void log_steep_pitch(const Logger& log, double h) {
        const double th0 = inputs_.base.theta;
        const double th1 = th0 + (inputs_.has_derivatives ? inputs_.dbase.theta * h : 0.0);
        const double steepest = std::max(std::abs(th0), std::abs(th1));
        const bool steep = steepest > kQuarterTurn;
        if (steep && !steep_pitch_logged_)
            log.log(Status::ok, LogCategory::events,
                    "t = " + std::to_string(beam_->time()) + " s: theta_base = " + std::to_string(steepest) +
                        " rad is beyond a quarter turn (" + std::to_string(kQuarterTurn) +
                        " rad): the transverse gravity stays g (small-angle model), so the results leave it");
        steep_pitch_logged_ = steep;
    }

    void log_events(const Logger& log, bool was_on_telescopic, bool was_at_stop,
                    const tb::StepReport& report) const {
        const tb::Outputs& o = beam_->outputs();
        const std::string at = "t = " + std::to_string(beam_->time()) + " s: ";
        if (report.end_stop_hit) {
            std::string what = report.message;
            while (!what.empty() && what.back() == ' ') what.pop_back();
            log.log(Status::ok, LogCategory::events, what);
        }
        if (o.on_telescopic != was_on_telescopic)
            log.log(Status::ok, LogCategory::events,
                    at + "the mass crossed the joint x = L1 onto the " +
                        (o.on_telescopic ? "telescopic" : "constant") + " beam (x_P = " + std::to_string(o.x_P) +
                        " m)");
        if (report.joint_impulse_crossed)
            log.log(Status::ok, LogCategory::events,
                    at + "the mass crossed the joint x = L1 with the telescopic beam moving: its ground speed "
                         "stepped by v_B, an impulse m_P v_B = " + std::to_string(report.joint_impulse) +
                        " N s along +x, left out of F_drive_P, F_drive_B and N_root");
        if (was_at_stop && !o.at_end_stop)
            log.log(Status::ok, LogCategory::events, at + "the drives left the end stop");
    }

    // While the instance lives, the tables its models let go of are kept
    // (bounded): a run after fmi2Reset or with changed start values finds the
    // table of its geometry instead of building it again (table_cache.h).
    tb::TableKeeper keep_tables_;
    tb::Parameters params_;
    tb::DriveInputs inputs_;
    std::unique_ptr<tb::BeamModel> beam_;
    bool dirty_ = true;  // a parameter or start input changed since beam_ was built
    bool stepping_ = false;
    double start_time_ = 0.0;
    const tb::Outputs no_outputs_{};
    tb::Outputs frozen_outputs_{};
    bool frozen_ = false;  // a step failed: the getters show frozen_outputs_
    // About 3 degrees: cos of it is 1 - 0.00125 and sin of it the angle within 0.05 %.
    static constexpr double kFastRotation = 0.05;  // [rad] per communication step
    bool fast_rotation_logged_ = false;
    static constexpr double kQuarterTurn = 1.5707963267948966;  // [rad]
    bool steep_pitch_logged_ = false;
};

}  // namespace

std::unique_ptr<Model> make_beam_model() { return std::make_unique<TelescopicBeamModel>(); }

}  // namespace tb_fmi
