// The adapter between the FMI wrapper and the chassis core: value references
// of truck_chassis/modelDescription.xml onto truck::ChassisParameters,
// truck::BoomLoads and truck::ChassisModel, and the model part of the FMU
// state. The wrapper has checked every value against the XML (type,
// causality, variability, finiteness, range) before it gets here.
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "chassis_model.h"
#include "model_api.h"
#include "value_refs.h"

namespace tb_fmi TB_HIDDEN {

namespace {

// Everything the model part of an FMU state holds (fmi/fmu_state.h gives the
// envelope around it).
struct Snapshot {
    truck::ChassisParameters params;
    truck::BoomLoads loads;
    bool stepping = false;
    double start_time = 0.0;
    truck::ChassisState state;  // only when stepping
    bool lifted = false;        // only when stepping
    bool at_start = false;      // only when stepping: no step taken yet
};

// The field of a Real parameter or input, nullptr for any other value
// reference (const or not, as the struct is).
template <class Parameters>
auto parameter_field(Parameters& p, ValueRef vr) -> decltype(&p.mass) {
    switch (vr) {
        case vr::chassis_mass: return &p.mass;
        case vr::roll_inertia: return &p.roll_inertia;
        case vr::half_track: return &p.half_track;
        case vr::spring: return &p.spring;
        case vr::damper: return &p.damper;
        case vr::turret_height: return &p.turret_height;
        case vr::turret_offset: return &p.turret_offset;
        case vr::g: return &p.g;
        case vr::start_F_root: return &p.start_F_root;
        case vr::start_M_root: return &p.start_M_root;
        case vr::start_m_boom: return &p.start_m_boom;
        default: return nullptr;
    }
}

template <class Loads>
auto load_field(Loads& b, ValueRef vr) -> decltype(&b.F_root) {
    switch (vr) {
        case vr::F_root: return &b.F_root;
        case vr::M_root: return &b.M_root;
        case vr::m_boom: return &b.m_boom;
        case vr::S_root: return &b.S_root;
        case vr::J_root: return &b.J_root;
        case vr::N_root: return &b.N_root;
        default: return nullptr;
    }
}

std::vector<double*> parameter_values(truck::ChassisParameters& p) {
    return {&p.mass,          &p.roll_inertia, &p.half_track,   &p.spring,      &p.damper,
            &p.turret_height, &p.turret_offset, &p.g,          &p.start_F_root, &p.start_M_root,
            &p.start_m_boom};
}

std::vector<double*> load_values(truck::BoomLoads& b) {
    return {&b.F_root, &b.M_root, &b.m_boom, &b.S_root, &b.J_root, &b.N_root};
}

std::vector<double*> state_values(truck::ChassisState& s) {
    return {&s.time, &s.z, &s.phi, &s.z_rate, &s.phi_rate, &s.a_base_held, &s.alpha_base_held, &s.theta_base_held};
}

// The writers take copies: the field lists hand out pointers.
void write_all(ByteWriter& w, const std::vector<double*>& values) {
    for (const double* x : values) w.f64(*x);
}

void read_all(ByteReader& r, const std::vector<double*>& values, const char* what) {
    for (double* x : values) {
        *x = r.f64();
        if (r.ok() && !std::isfinite(*x)) r.fail(std::string(what) + " is not finite");
    }
}

std::string parse_snapshot(ByteReader& r, SteppingRequirement need, Snapshot& s) {
    read_all(r, parameter_values(s.params), "a parameter");
    s.params.boom_inertia_on_chassis = r.boolean();
    s.params.start_loads = r.i32();
    if (r.ok() && s.params.start_loads != truck::kStartFromInputs && s.params.start_loads != truck::kStartFromParameters)
        r.fail("start_loads = " + std::to_string(s.params.start_loads) + " is neither 0 nor 1");
    read_all(r, load_values(s.loads), "an input");
    const std::string machine = read_machine_part(r, need, s.stepping, s.start_time);
    if (!machine.empty()) return machine;
    if (s.stepping) {
        const std::vector<std::string> errors = truck::parameter_errors(s.params);
        if (!errors.empty()) return "the state's parameters are not admissible: " + errors.front();
        read_all(r, state_values(s.state), "the time, the roll, the heave or a rate");
        s.lifted = r.boolean();
        s.at_start = r.boolean();
        if (!r.ok()) return r.error();
    }
    if (r.remaining() != 0) return std::to_string(r.remaining()) + " unexpected bytes after the model state";
    return "";
}

class TruckChassisModel final : public Model {
public:
    void set_real(ValueRef vr, double value) override {
        if (double* load = load_field(loads_, vr)) {
            *load = value;
            if (!stepping_) dirty_ = true;  // in initialization the loads set the start equilibrium
            return;
        }
        if (double* field = parameter_field(params_, vr)) {
            *field = value;
            dirty_ = true;
            return;
        }
        throw std::logic_error("set_real: no settable Real with value reference " + std::to_string(vr));
    }

    void set_integer(ValueRef vr, int value) override {
        if (vr != vr::start_loads)
            throw std::logic_error("set_integer: no settable Integer with value reference " + std::to_string(vr));
        params_.start_loads = value;  // 0 or 1: the wrapper checked the XML's range
        dirty_ = true;
    }

    void set_boolean(ValueRef vr, bool value) override {
        if (vr != vr::boom_inertia_on_chassis)
            throw std::logic_error("set_boolean: no settable Boolean with value reference " + std::to_string(vr));
        params_.boom_inertia_on_chassis = value;
        dirty_ = true;
    }

    double get_real(ValueRef vr) const override {
        if (const double* load = load_field(loads_, vr)) return *load;
        if (const double* field = parameter_field(params_, vr)) return *field;
        // Before the model is built (or with loads it cannot take) the outputs read as zeros.
        if (!chassis_) return 0.0;
        const truck::ChassisState& s = chassis_->state();
        switch (vr) {
            case vr::a_base: return motion().a_base;
            case vr::omega_base: return s.phi_rate;
            case vr::alpha_base: return motion().alpha_base;
            case vr::ax_base: return motion().ax_base;
            case vr::theta_base: return s.phi;
            case vr::phi: return s.phi;
            case vr::z: return s.z;
            case vr::W_far: return chassis_->wheel_loads().far;
            case vr::W_boom: return chassis_->wheel_loads().boom;
            case vr::W_min: return chassis_->wheel_loads().smallest();
            default: throw std::logic_error("get_real: no Real with value reference " + std::to_string(vr));
        }
    }

    int get_integer(ValueRef vr) const override {
        if (vr != vr::start_loads) throw std::logic_error("get_integer: no Integer with value reference " + std::to_string(vr));
        return params_.start_loads;
    }

    bool get_boolean(ValueRef vr) const override {
        switch (vr) {
            case vr::lift_off: return chassis_ && chassis_->wheel_loads().smallest() < 0.0;
            case vr::boom_inertia_on_chassis: return params_.boom_inertia_on_chassis;
            default: throw std::logic_error("get_boolean: no Boolean with value reference " + std::to_string(vr));
        }
    }

    // canInterpolateInputs="false": the loads are held over a step.
    bool set_input_derivative(ValueRef, double) override { return false; }

    std::vector<std::string> prepare(double start_time) override {
        if (stepping_ || (chassis_ && !dirty_ && start_time == start_time_)) return {};
        std::vector<std::string> errors = truck::parameter_errors(params_);
        if (!errors.empty()) return errors;
        chassis_.reset();
        try {
            chassis_ = std::make_unique<truck::ChassisModel>(params_, truck::start_loads(params_, loads_), start_time);
        } catch (const std::invalid_argument& e) {
            const char* from = params_.start_loads == truck::kStartFromParameters
                                   ? " (start_loads = 1: the start's m_boom is start_m_boom)"
                                   : "";
            return {std::string("the chassis has no static equilibrium under the boom's loads: ") + e.what() + from};
        }
        start_time_ = start_time;
        dirty_ = false;
        lifted_ = false;
        at_start_ = true;
        return {};
    }

    void start_stepping() override { stepping_ = true; }
    bool stepping() const override { return stepping_; }
    double time() const override { return (chassis_ && stepping_) ? chassis_->state().time : start_time_; }

    StepResult step(double t, double h, const Logger& log, IntermediateHook*) override {
        StepResult result;
        const std::string problem = chassis_->advance_from(t, h, acting_loads());
        if (!problem.empty()) {
            result.status = StepStatus::error;
            result.message = problem;
            return result;
        }
        at_start_ = false;
        log_lift_off(log);
        return result;
    }

    void save(ByteWriter& w) const override {
        Snapshot s;
        s.params = params_;
        s.loads = loads_;
        write_all(w, parameter_values(s.params));
        w.boolean(s.params.boom_inertia_on_chassis);
        w.i32(s.params.start_loads);
        write_all(w, load_values(s.loads));
        w.boolean(stepping_);
        w.f64(start_time_);
        if (stepping_) {
            s.state = chassis_->state();
            write_all(w, state_values(s.state));
            w.boolean(lifted_);
            w.boolean(at_start_);
        }
    }

    std::string check(ByteReader& r, SteppingRequirement need) const override {
        Snapshot s;
        return parse_snapshot(r, need, s);
    }

    std::string restore(ByteReader& r, SteppingRequirement need) override {
        Snapshot s;
        const std::string error = parse_snapshot(r, need, s);
        if (!error.empty()) return error;
        if (!s.stepping) {
            // Before initialization mode ends the chassis is built again from
            // these parameters and loads when it is needed.
            chassis_.reset();
            dirty_ = true;
        } else {
            std::unique_ptr<truck::ChassisModel> fresh;
            try {
                fresh = std::make_unique<truck::ChassisModel>(s.params, truck::start_loads(s.params, s.loads),
                                                              s.start_time);
            } catch (const std::invalid_argument& e) {
                return std::string("the state's chassis could not be built: ") + e.what();
            }
            fresh->restore(s.state);
            chassis_ = std::move(fresh);
            dirty_ = false;
        }
        params_ = s.params;
        loads_ = s.loads;
        stepping_ = s.stepping;
        start_time_ = s.start_time;
        lifted_ = s.lifted;
        at_start_ = s.at_start;
        return "";
    }

private:
    // While initialization lasts the chassis rests in its start equilibrium,
    // whatever inputs a master sets in between (docs/vehicle.md#the-start).
    truck::TurretMotion motion() const {
        return stepping_ ? chassis_->turret_motion(acting_loads()) : chassis_->start_motion();
    }

    // The loads that act: the inputs, except over the first step with start_loads = 1,
    // where the start_* values are the boom's loads at the start time: every master
    // that initializes its connections sets them as the inputs (the build computes
    // both from the same boom), fmpy's SSP master sets 0 (docs/vehicle.md#the-start).
    truck::BoomLoads acting_loads() const { return at_start_ ? truck::start_loads(params_, loads_) : loads_; }

    // A wheel load below zero is where the linear model ends (the wheel would
    // pull the road): normal operation for the master, which wants to see the
    // run, so an event and lift_off, not a warning (strict masters stop at
    // the first fmi2Warning). One message each time a wheel lifts.
    void log_lift_off(const Logger& log) {
        const truck::WheelLoads w = chassis_->wheel_loads();
        const bool lifted = w.smallest() < 0.0;
        if (lifted && !lifted_ && log.enabled(LogCategory::events))
            log.log(Status::ok, LogCategory::events,
                    "t = " + std::to_string(chassis_->state().time) + " s: the " +
                        (w.far < w.boom ? "far-side" : "boom-side") + " wheel load is " + std::to_string(w.smallest()) +
                        " N: the wheel would lift off, where the linear model ends (lift_off is true while it is "
                        "below zero; the run goes on)");
        lifted_ = lifted;
    }

    truck::ChassisParameters params_;
    truck::BoomLoads loads_;
    std::unique_ptr<truck::ChassisModel> chassis_;
    bool dirty_ = true;  // a parameter or start load changed since chassis_ was built
    bool stepping_ = false;
    double start_time_ = 0.0;
    bool lifted_ = false;  // W_min < 0 at the last communication point
    bool at_start_ = true;  // no step taken since the start equilibrium
};

}  // namespace

std::unique_ptr<Model> make_model() { return std::make_unique<TruckChassisModel>(); }

}  // namespace tb_fmi
