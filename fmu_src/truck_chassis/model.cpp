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
#include "field_table.h"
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

// The chassis's parameters and the boom's loads on it, each once, in the order
// of the FMU state's bytes: get, set, save, load and the loaded values' ranges
// follow from these lists (field_table.h).
struct ParameterTable {
    template <class P, class F>
    static void visit(P& p, F&& f) {
        f(vr::chassis_mass, p.mass);
        f(vr::roll_inertia, p.roll_inertia);
        f(vr::half_track, p.half_track);
        f(vr::spring, p.spring);
        f(vr::damper, p.damper);
        f(vr::turret_height, p.turret_height);
        f(vr::turret_offset, p.turret_offset);
        f(vr::g, p.g);
        f(vr::start_F_root, p.start_F_root);
        f(vr::start_M_root, p.start_M_root);
        f(vr::start_m_boom, p.start_m_boom);
        f(vr::boom_inertia_on_chassis, p.boom_inertia_on_chassis);
        f(vr::start_loads, p.start_loads);
    }
};

struct LoadTable {
    template <class Loads, class F>
    static void visit(Loads& b, F&& f) {
        f(vr::F_root, b.F_root);
        f(vr::M_root, b.M_root);
        f(vr::m_boom, b.m_boom);
        f(vr::S_root, b.S_root);
        f(vr::J_root, b.J_root);
        f(vr::N_root, b.N_root);
    }
};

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
    read_fields<ParameterTable>(r, s.params);
    read_fields<LoadTable>(r, s.loads);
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
        if (set_field<LoadTable>(loads_, vr, value)) {
            if (!stepping_) dirty_ = true;  // in initialization the loads set the start equilibrium
            return;
        }
        if (!set_field<ParameterTable>(params_, vr, value))
            throw std::logic_error("set_real: no settable Real with value reference " + std::to_string(vr));
        dirty_ = true;
    }

    void set_integer(ValueRef vr, int value) override {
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
        if (get_field<LoadTable>(loads_, vr, value) || get_field<ParameterTable>(params_, vr, value)) return value;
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
        int value = 0;
        if (get_field<ParameterTable>(params_, vr, value)) return value;
        throw std::logic_error("get_integer: no Integer with value reference " + std::to_string(vr));
    }

    bool get_boolean(ValueRef vr) const override {
        bool value = false;
        if (get_field<ParameterTable>(params_, vr, value)) return value;
        switch (vr) {
            case vr::lift_off: return chassis_ && chassis_->wheel_loads().smallest() < 0.0;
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
        write_fields<ParameterTable>(w, params_);
        write_fields<LoadTable>(w, loads_);
        w.boolean(stepping_);
        w.f64(start_time_);
        if (stepping_) {
            truck::ChassisState state = chassis_->state();
            write_all(w, state_values(state));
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
