// What the generic FMI wrapper needs from a model (the per-model part of the
// Reference-FMUs layout). fmu_src/model.cpp implements it for the telescopic
// beam; the wrapper calls it only after its own checks (state machine, value
// reference, type, causality, variability, finiteness, XML range).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "byte_stream.h"
#include "logging.h"
#include "variable_table.h"

namespace tb_fmi {

enum class StepStatus { ok, warning, error };

struct StepResult {
    StepStatus status = StepStatus::ok;
    std::string message;  // why, for warning and error
};

// What a restored state must be: taken before fmi2ExitInitializationMode
// (no integrator state), after it, or either (a state taken in the error state).
enum class SteppingRequirement { not_stepping, stepping, either };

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
    // Advances by h > 0 with the inputs (and derivatives) set last.
    virtual StepResult step(double h, const Logger& log) = 0;

    // The FMU state: save() appends everything needed to continue bit for
    // bit; check() reads and validates such bytes without applying them;
    // restore() applies them completely or, returning a message, not at all.
    virtual void save(ByteWriter& w) const = 0;
    virtual std::string check(ByteReader& r, SteppingRequirement need) const = 0;
    virtual std::string restore(ByteReader& r, SteppingRequirement need) = 0;
};

std::unique_ptr<Model> make_model();

}  // namespace tb_fmi
