// The adapter between the FMI wrapper and the physics core: value references
// of modelDescription.xml onto tb::Parameters, tb::DriveInputs, tb::Outputs
// and tb::BeamModel, and the model part of the FMU state. The FMI 3.0 FMU's
// model description (generated from the FMI 2.0 one) adds the deflection
// line, which StationModel shows.
#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "hidden_symbols.h"
#include "beam_model.h"
#include "field_table.h"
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

// The boom's parameters, once, in the order of the FMU state's bytes: get,
// set, save, load, compare and the loaded values' ranges follow from this
// list (field_table.h).
struct ParameterTable {
    template <class P, class F>
    static void visit(P& p, F&& f) {
        f(vr::L1, p.L1);
        f(vr::L2, p.L2);
        f(vr::rhoA1, p.rhoA1);
        f(vr::rhoA2, p.rhoA2);
        f(vr::EI1, p.EI1);
        f(vr::EI2, p.EI2);
        f(vr::m_P, p.m_P);
        f(vr::g, p.g);
        f(vr::L_max, p.L_max);
        f(vr::L2e_min, p.L2e_min);
        f(vr::L2e0, p.L2e0);
        f(vr::xP0, p.xP0);
        f(vr::dt, p.dt);
        f(vr::zeta, p.zeta);
        f(vr::n_modes, p.n_modes);
        f(vr::formulation, p.formulation);
        f(vr::initial_state, p.initial_state);
        f(vr::tabulate, p.tabulate);
        // docs/model.md#more-stages-parameters
        f(vr::n_stages, p.n_stages);
        f(vr::L3, p.upper[0].L);
        f(vr::rhoA3, p.upper[0].rhoA);
        f(vr::EI3, p.upper[0].EI);
        f(vr::L3e0, p.upper[0].Le0);
        f(vr::L3e_min, p.upper[0].Le_min);
        f(vr::L4, p.upper[1].L);
        f(vr::rhoA4, p.upper[1].rhoA);
        f(vr::EI4, p.upper[1].EI);
        f(vr::L4e0, p.upper[1].Le0);
        f(vr::L4e_min, p.upper[1].Le_min);
    }
};

// The inputs: f(vr, value, its time derivative) for each (docs/model.md#kinematics:
// the derivatives of v_P and v_B are the drive accelerations; those of the
// base's motion, docs/model.md#base-coupling, its jerk and angular acceleration;
// ax_base's its jerk and theta_base's its pitch rate, docs/model.md#axial-load).
template <class Inputs, class F>
void visit_inputs(Inputs& in, F&& f) {
    f(vr::v_P, in.v_P, in.dv_P);
    f(vr::v_B, in.v_B, in.dv_B);
    f(vr::a_base, in.base.a, in.dbase.a);
    f(vr::omega_base, in.base.omega, in.dbase.omega);
    f(vr::alpha_base, in.base.alpha, in.dbase.alpha);
    f(vr::ax_base, in.base.ax, in.dbase.ax);
    f(vr::theta_base, in.base.theta, in.dbase.theta);
}

// The outputs: f(vr, value) for each.
template <class F>
void visit_outputs(const tb::Outputs& o, F&& f) {
    f(vr::u_tip, o.u_tip);
    f(vr::v_tip, o.v_tip);
    f(vr::a_tip, o.a_tip);
    f(vr::u_static, o.u_static);
    f(vr::u_dyn, o.u_dyn);
    f(vr::u_P, o.u_P);
    f(vr::x_P, o.x_P);
    f(vr::L2e, o.L2e);
    f(vr::L_tip, o.L_tip);
    f(vr::f1, o.f1);
    f(vr::F_root, o.F_root);
    f(vr::M_root, o.M_root);
    f(vr::m_boom, o.m_boom);
    f(vr::S_root, o.S_root);
    f(vr::J_root, o.J_root);
    f(vr::N_root, o.N_root);
    f(vr::F_drive_P, o.F_drive_P);
    f(vr::F_drive_B, o.F_drive_B);
    f(vr::on_telescopic, o.on_telescopic);
    f(vr::at_end_stop, o.at_end_stop);
    f(vr::L3e, o.L3e);
    f(vr::L4e, o.L4e);
    f(vr::stage_P, o.stage_P);
}

// The Real outputs that are not finite ("" when all are): the FMU never hands
// out a NaN, whatever parameters the core admitted.
std::string non_finite_outputs(const tb::Outputs& o) {
    std::string names;
    visit_outputs(o, [&](ValueRef vr, auto value) {
        if constexpr (std::is_same_v<decltype(value), double>)
            if (!std::isfinite(value)) names += (names.empty() ? "" : ", ") + std::string(find_any_variable(vr)->name);
    });
    return names;
}

// The saved integrator state and inputs, field by field (tb::visit_state_fields).
struct StateWriter {
    ByteWriter& w;
    void operator()(double x, const char*) const { w.f64(x); }
    void operator()(bool b, const char*) const { w.boolean(b); }
    void operator()(const tb::Vec& q, const tb::Vec& qd, const tb::Vec& qdd) const {
        w.u32(static_cast<std::uint32_t>(q.size()));
        for (const tb::Vec* v : {&q, &qd, &qdd})
            for (Eigen::Index i = 0; i < v->size(); ++i) w.f64((*v)[i]);
    }
};

struct StateReader {
    ByteReader& r;
    int n_modes;  // of the state's parameters
    void operator()(double& x, const char* what) const {
        x = r.f64();
        if (r.ok() && !std::isfinite(x)) r.fail(std::string(what) + " is not finite");
    }
    void operator()(bool& b, const char*) const { b = r.boolean(); }
    void operator()(tb::Vec& q, tb::Vec& qd, tb::Vec& qdd) const {
        const std::uint32_t n = r.u32();
        if (n != static_cast<std::uint32_t>(n_modes)) {  // also after an earlier error: a Vec holds at most kMaxModes
            r.fail("the state has " + std::to_string(n) + " modal coordinates, its n_modes is " +
                   std::to_string(n_modes));
            return;
        }
        for (tb::Vec* v : {&q, &qd, &qdd}) {
            v->setZero(n);
            for (Eigen::Index i = 0; i < v->size(); ++i) (*this)((*v)[i], "a modal coordinate");
        }
    }
};

void read_integrator(ByteReader& r, const tb::Parameters& p, tb::IntegratorState& s) {
    tb::visit_state_fields(s, StateReader{r, p.n_modes});
    if (!r.ok()) return;
    // The same ranges as tb::BeamModel::restore, checked here already so that
    // fmi2DeSerializeFMUstate rejects such bytes instead of fmi2SetFMUstate.
    const tb::DriveState& d = s.drive;
    const tb::DriveLimits lim = tb::drive_limits(p);
    if (!(d.L2e >= lim.L2e_min && d.L2e <= lim.L2e_max))
        r.fail("L2e = " + std::to_string(d.L2e) + " is outside [L2e_min, L2e_max]");
    else if (!(d.x_P >= 0.0 && d.x_P <= tb::joint_position(lim, lim.stages, d.L2e)))
        r.fail("x_P = " + std::to_string(d.x_P) + " is off the boom");
    else if (!(s.axial.span >= 0.0))
        r.fail("the axial outputs' interval = " + std::to_string(s.axial.span) + " s is negative (allowed >= 0)");
}

std::string parse_snapshot(ByteReader& r, SteppingRequirement need, Snapshot& s) {
    read_fields<ParameterTable>(r, s.params);
    tb::visit_input_fields(s.inputs, StateReader{r, 0});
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
        if (double* input = input_field(inputs_, vr)) {
            set_input(*input, value);
            return;
        }
        if (!set_field<ParameterTable>(params_, vr, value))
            throw std::logic_error("set_real: no settable Real with value reference " + std::to_string(vr));
        dirty_ = true;
    }

    void set_integer(ValueRef vr, int value) override {
        // The wrapper has checked value against the XML's min and max, so the
        // enum fields only ever see values of their enum.
        if (!set_field<ParameterTable>(params_, vr, value))
            throw std::logic_error("set_integer: no settable Integer with value reference " + std::to_string(vr));
        dirty_ = true;
    }

    void set_boolean(ValueRef vr, bool value) override {
        if (!set_field<ParameterTable>(params_, vr, value))
            throw std::logic_error("set_boolean: no settable Boolean with value reference " + std::to_string(vr));
        dirty_ = true;
    }

    double get_real(ValueRef vr) const override {
        double value = 0.0;
        if (const double* input = input_field(inputs_, vr)) return *input;
        if (get_output(vr, value) || get_field<ParameterTable>(params_, vr, value)) return value;
        throw std::logic_error("get_real: no Real with value reference " + std::to_string(vr));
    }

    int get_integer(ValueRef vr) const override {
        int value = 0;
        if (get_output(vr, value) || get_field<ParameterTable>(params_, vr, value)) return value;
        throw std::logic_error("get_integer: no Integer with value reference " + std::to_string(vr));
    }

    bool get_boolean(ValueRef vr) const override {
        bool value = false;
        if (get_output(vr, value) || get_field<ParameterTable>(params_, vr, value)) return value;
        throw std::logic_error("get_boolean: no Boolean with value reference " + std::to_string(vr));
    }

    bool set_input_derivative(ValueRef vr, double value) override {
        // The core applies input + derivative * (t - t_c).
        double* target = nullptr;
        visit_inputs(inputs_, [&](ValueRef r, double&, double& derivative) {
            if (r == vr) target = &derivative;
        });
        if (target == nullptr) return false;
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
        if (log.enabled(LogCategory::events)) log_events(log, was_on_telescopic, before.stage_P, was_at_stop, report);
        return result;
    }

    // The deflection at n >= 2 stations evenly spaced from the root to the tip
    // of the current configuration (the last is u_tip), and their positions.
    // Zeros before the model is built.
    void deflection_line(std::size_t n, double x[], double u[]) const {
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
        write_fields<ParameterTable>(w, params_);
        tb::visit_input_fields(inputs_, StateWriter{w});
        w.boolean(stepping_);
        w.f64(start_time_);
        if (stepping_) {
            const tb::IntegratorState state = beam_->state();
            tb::visit_state_fields(state, StateWriter{w});
        }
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
    // The input of vr (const or not, as the inputs are), or nullptr.
    template <class Inputs>
    static auto input_field(Inputs& in, ValueRef vr) -> decltype(&in.v_P) {
        decltype(&in.v_P) field = nullptr;
        visit_inputs(in, [&](ValueRef r, auto& value, auto&) {
            if (r == vr) field = &value;
        });
        return field;
    }

    template <class Value>
    bool get_output(ValueRef vr, Value& out) const {
        bool found = false;
        visit_outputs(outputs(), [&](ValueRef r, auto value) {
            if constexpr (std::is_same_v<decltype(value), Value>)
                if (r == vr) {
                    out = value;
                    found = true;
                }
        });
        return found;
    }

    // Before the model is built the outputs read as zeros, never garbage.
    // After a failed step: the last finite outputs, whatever the core holds.
    const tb::Outputs& outputs() const {
        if (frozen_) return frozen_outputs_;
        return beam_ ? beam_->outputs() : no_outputs_;
    }

    void set_input(double& field, double value) {
        field = value;
        if (!stepping_) dirty_ = true;  // in initialization the inputs are the start speeds
    }

    // Reuses the built model when the parameters are the same (a rollback),
    // otherwise builds one for the state's parameters (a fresh instance).
    // Leaves beam_ untouched on failure.
    std::string restore_integrator(const Snapshot& s) {
        if (beam_ && same_fields<ParameterTable>(beam_->parameters(), s.params)) {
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

    void log_events(const Logger& log, bool was_on_telescopic, int was_stage, bool was_at_stop,
                    const tb::StepReport& report) const {
        const tb::Outputs& o = beam_->outputs();
        const std::string at = "t = " + std::to_string(beam_->time()) + " s: ";
        if (report.end_stop_hit) {
            std::string what = report.message;
            while (!what.empty() && what.back() == ' ') what.pop_back();
            log.log(Status::ok, LogCategory::events, what);
        }
        if (beam_->parameters().n_stages == 2) {
            if (o.on_telescopic != was_on_telescopic)
                log.log(Status::ok, LogCategory::events,
                        at + "the mass crossed the joint x = L1 onto the " +
                            (o.on_telescopic ? "telescopic" : "constant") + " beam (x_P = " + std::to_string(o.x_P) +
                            " m)");
        } else if (o.stage_P != was_stage) {
            log.log(Status::ok, LogCategory::events,
                    at + "the mass moved from stage " + std::to_string(was_stage) + " onto stage " +
                        std::to_string(o.stage_P) + " (x_P = " + std::to_string(o.x_P) + " m)");
        }
        if (report.joint_impulse_crossed)
            log.log(Status::ok, LogCategory::events,
                    at + (report.impulse_joint == 1 ? std::string("the mass crossed the joint x = L1 with the telescopic beam moving")
                                                     : "the mass crossed the joint X_" + std::to_string(report.impulse_joint) +
                                                           " at t = " + std::to_string(report.impulse_time) + " s with the stages moving") +
                        ": its ground speed stepped by v_B, an impulse m_P v_B = " + std::to_string(report.joint_impulse) +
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

#if TB_FMI_VERSION == 3

const VariableInfo& stations_variable() {
    const VariableInfo* v = find_variable(VarType::uint64, vr::n_stations);
    if (v == nullptr) throw std::logic_error("n_stations is missing from the variable table");
    return *v;
}

std::string stations_problem(std::uint64_t n) {
    const VariableInfo& v = stations_variable();
    const double x = static_cast<double>(n);
    if ((v.has_min && x < v.min) || (v.has_max && x > v.max))
        return "n_stations = " + std::to_string(n) + " is out of range [" + std::to_string(std::uint64_t(v.min)) +
               ", " + std::to_string(std::uint64_t(v.max)) + "]";
    return "";
}

// The model of the FMI 3.0 FMU: the beam plus the independent variable time,
// the structural parameter n_stations and the deflection line x_line, u_line
// (arrays of n_stations values). The FMU state carries n_stations ahead of the
// beam's own bytes.
class StationModel final : public Model {
public:
    void set_real(ValueRef vr, double value) override { beam_.set_real(vr, value); }
    void set_integer(ValueRef vr, int value) override { beam_.set_integer(vr, value); }
    void set_boolean(ValueRef vr, bool value) override { beam_.set_boolean(vr, value); }
    double get_real(ValueRef vr) const override { return vr == vr::time ? beam_.time() : beam_.get_real(vr); }
    int get_integer(ValueRef vr) const override { return beam_.get_integer(vr); }
    bool get_boolean(ValueRef vr) const override { return beam_.get_boolean(vr); }
    bool set_input_derivative(ValueRef vr, double value) override { return beam_.set_input_derivative(vr, value); }
    std::vector<std::string> prepare(double start_time) override { return beam_.prepare(start_time); }
    void start_stepping() override { beam_.start_stepping(); }
    bool stepping() const override { return beam_.stepping(); }
    double time() const override { return beam_.time(); }
    StepResult step(double t, double h, const Logger& log, IntermediateHook* hook) override {
        return beam_.step(t, h, log, hook);
    }

    void set_uint64(ValueRef vr, std::uint64_t value) override {
        if (vr != vr::n_stations) Model::set_uint64(vr, value);
        n_stations_ = value;
    }
    std::uint64_t get_uint64(ValueRef vr) const override {
        if (vr != vr::n_stations) return Model::get_uint64(vr);
        return n_stations_;
    }
    void get_real_array(ValueRef vr, double* out, std::size_t n) const override {
        if ((vr != vr::x_line && vr != vr::u_line) || n != n_stations_) Model::get_real_array(vr, out, n);
        std::vector<double> x(n), u(n);
        beam_.deflection_line(n, x.data(), u.data());
        const std::vector<double>& line = vr == vr::x_line ? x : u;
        std::copy(line.begin(), line.end(), out);
    }

    void save(ByteWriter& w) const override {
        w.u64(n_stations_);
        beam_.save(w);
    }
    std::string check(ByteReader& r, SteppingRequirement need) const override {
        std::string error = read_stations(r, nullptr);
        return error.empty() ? beam_.check(r, need) : error;
    }
    std::string restore(ByteReader& r, SteppingRequirement need) override {
        std::uint64_t n = 0;
        std::string error = read_stations(r, &n);
        if (error.empty()) error = beam_.restore(r, need);
        if (error.empty()) n_stations_ = n;
        return error;
    }

private:
    static std::string read_stations(ByteReader& r, std::uint64_t* out) {
        const std::uint64_t n = r.u64();
        if (!r.ok()) return r.error();
        const std::string problem = stations_problem(n);
        if (!problem.empty()) return problem;
        if (out != nullptr) *out = n;
        return "";
    }

    TelescopicBeamModel beam_;
    std::uint64_t n_stations_ = 2;  // the XML's start value is applied at instantiation
};

#endif

}  // namespace

#if TB_FMI_VERSION == 3
std::unique_ptr<Model> make_model() { return std::make_unique<StationModel>(); }
#else
std::unique_ptr<Model> make_model() { return std::make_unique<TelescopicBeamModel>(); }
#endif

}  // namespace tb_fmi
