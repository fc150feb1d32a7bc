// What the generic FMI wrapper needs from a model (the per-model part of the
// Reference-FMUs layout): each model folder's model.cpp implements it. The
// wrapper calls it only after its own checks (state machine, value
// reference, type, causality, variability, finiteness, XML range).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "hidden_symbols.h"
#include "byte_stream.h"
#include "logging.h"
#include "variable_table.h"

namespace tb_fmi TB_HIDDEN {

enum class StepStatus { ok, warning, error };

struct StepResult {
    StepStatus status = StepStatus::ok;
    std::string message;  // why, for warning and error
};

// Around the internal steps of step() (FMI 3.0 intermediate update): before
// each internal step, inputs_at(t) with t the time that step ends at, where
// inputs set during the call are the values the step ramps the drives to;
// after each internal step but the last, when wants_outputs(), step_finished(t)
// with the outputs brought up to t.
class IntermediateHook {
public:
    virtual ~IntermediateHook() = default;
    virtual void inputs_at(double t) = 0;
    virtual bool wants_outputs() const = 0;
    virtual void step_finished(double t) = 0;
};

// What a restored state must be: taken before initialization mode ended
// (no integrator state), after it, or either (a state taken in the error state).
enum class SteppingRequirement { not_stepping, stepping, either };

// Why a state taken while stepping (or not) cannot be restored where `need`
// holds, or "" when it can.
inline std::string stepping_mismatch(SteppingRequirement need, bool stepping) {
    if (need == SteppingRequirement::stepping && !stepping)
        return "the state was taken before initialization mode ended but its machine state is after it";
    if (need == SteppingRequirement::not_stepping && stepping)
        return "the state was taken after initialization mode ended but its machine state is before it";
    return "";
}

// The machine's part of every model's snapshot, after the model's own
// parameters and inputs: whether it was stepping and its time (`what` names
// that time in the message). "" when the state can be restored where `need`
// holds, else why not.
inline std::string read_machine_part(ByteReader& r, SteppingRequirement need, bool& stepping, double& time,
                                     const char* what = "the start time") {
    stepping = r.boolean();
    time = r.f64();
    if (!r.ok()) return r.error();
    if (!std::isfinite(time)) return std::string(what) + " is not finite";
    return stepping_mismatch(need, stepping);
}

class Model {
public:
    virtual ~Model() = default;

    virtual void set_real(ValueRef vr, double value) = 0;
    virtual void set_integer(ValueRef vr, int value) = 0;
    virtual void set_boolean(ValueRef vr, bool value) = 0;
    virtual double get_real(ValueRef vr) const = 0;
    virtual int get_integer(ValueRef vr) const = 0;
    virtual bool get_boolean(ValueRef vr) const = 0;
    // Order-1 time derivative of a Real input at the communication point;
    // false when that input takes none.
    virtual bool set_input_derivative(ValueRef vr, double value) = 0;

    // Builds the model from the current parameters and inputs at start_time
    // (again only when one of them changed since). One message per problem,
    // empty on success. Outputs are valid after a successful prepare().
    virtual std::vector<std::string> prepare(double start_time) = 0;
    // Leaves initialization: parameters are fixed from now on and a change of
    // an input is applied by the next step() instead of rebuilding the start.
    virtual void start_stepping() = 0;
    virtual bool stepping() const = 0;
    virtual double time() const = 0;
    // Advances by h > 0 with the inputs (and derivatives) set last; hook, when
    // given, between the internal steps. t is the master's communication point,
    // which the wrapper has found equal to time() up to rounding: the step
    // covers exactly h, and time() is t + h afterwards (on success), so the
    // model's clock follows the master's instead of summing the step sizes.
    virtual StepResult step(double t, double h, const Logger& log, IntermediateHook* hook = nullptr) = 0;

    // Capabilities only some models have; the wrapper asks for them only
    // where the model description declares such variables. UInt64 variables
    // (FMI 3.0: structural parameters, the lengths of arrays) and Real arrays
    // (whose length is the UInt64 their <Dimension> names).
    virtual void set_uint64(ValueRef vr, std::uint64_t) {
        throw std::logic_error("set_uint64: no UInt64 with value reference " + std::to_string(vr));
    }
    virtual std::uint64_t get_uint64(ValueRef vr) const {
        throw std::logic_error("get_uint64: no UInt64 with value reference " + std::to_string(vr));
    }
    virtual void get_real_array(ValueRef vr, double*, std::size_t) const {
        throw std::logic_error("get_real_array: no Real array with value reference " + std::to_string(vr));
    }

    // The FMU state: save() appends everything needed to continue bit for
    // bit; check() reads and validates such bytes without applying them;
    // restore() applies them completely or, returning a message, not at all.
    virtual void save(ByteWriter& w) const = 0;
    virtual std::string check(ByteReader& r, SteppingRequirement need) const = 0;
    virtual std::string restore(ByteReader& r, SteppingRequirement need) = 0;
};

// The model an instance of this FMU wraps: each model folder's adapter
// defines it (fmu_src/<model>/model.cpp).
std::unique_ptr<Model> make_model();

}  // namespace tb_fmi
