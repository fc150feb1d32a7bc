// Getting and setting values (fmi2Get*/fmi2Set*, fmi3Get*/fmi3Set*) and
// fmi2SetRealInputDerivatives: every value reference, type, causality,
// variability and value is checked against the table generated from the
// model description before the model sees it.
#include <cmath>
#include <string>
#include <vector>

#include "hidden_symbols.h"
#include "operations.h"
#include "variable_table.h"

namespace tb_fmi TB_HIDDEN {

namespace {

std::string describe_vr(ValueRef vr) { return "value reference " + std::to_string(vr); }

// The variable of that type, or a message saying what the value reference is.
const VariableInfo* lookup(VarType type, ValueRef vr, std::string& problem) {
    if (const VariableInfo* v = find_variable(type, vr)) return v;
    const VariableInfo* other = find_any_variable(vr);
    problem = other == nullptr
                  ? "no variable has " + describe_vr(vr)
                  : describe_vr(vr) + " is the " + type_name(other->type) + " " + other->name + ", not a " +
                        type_name(type);
    return nullptr;
}

// Why v cannot be got or set in FMI 3.0 Intermediate Update Mode, or "": only
// the variables with intermediateUpdate = true that the master named in
// requiredIntermediateVariables, got when the FMU allows it (the internal step
// is finished) and, for the inputs, set when it requests them.
std::string intermediate_problem(const Instance& inst, const VariableInfo& v, bool setting) {
    const IntermediateAccess& access = inst.intermediate;
    const std::string name = std::string(v.name) + " (value reference " + std::to_string(v.vr) + ")";
    const std::string at = " at intermediateUpdateTime = " + number(access.time);
    if (!v.intermediate_update)
        return name + " has intermediateUpdate = false: it cannot be " + (setting ? "set" : "read") +
               " in intermediate update mode";
    bool required = false;
    for (ValueRef r : access.required) required = required || r == v.vr;
    if (!required)
        return name + " is not among the requiredIntermediateVariables given to fmi3InstantiateCoSimulation: "
                      "only those can be " + (setting ? "set" : "read") + " in intermediate update mode";
    if (setting && v.causality != Causality::input)
        return name + " is " + causality_name(v.causality) + ": only inputs can be set in intermediate update mode";
    if (setting && !access.set_requested)
        return name + " cannot be set" + at + ": intermediateVariableSetRequested = false (the FMU asks for the "
                      "inputs before each internal step)";
    if (!setting && !access.get_allowed)
        return name + " cannot be read" + at + ": intermediateVariableGetAllowed = false (the FMU allows it after "
                      "each finished internal step)";
    return "";
}

// Why v cannot be set now, or "". The call rules already limit the setters to
// instantiated, initializationMode, stepComplete (stepMode) and, in FMI 3.0,
// configurationMode and intermediateUpdateMode.
std::string settable_problem(const Instance& inst, const VariableInfo& v) {
    const std::string name = v.name;
    if (inst.state == MachineState::intermediate_update) return intermediate_problem(inst, v, true);
    if (v.causality == Causality::structuralParameter)
        return inst.state == MachineState::instantiated || inst.state == MachineState::configuration_mode
                   ? ""
                   : name + " is a structural parameter: it can be set only before " +
                         name_of(inst, Call::EnterInitializationMode);
    if (inst.state == MachineState::configuration_mode)
        return name + " is not a structural parameter: configuration mode sets only those";
    if (v.causality == Causality::input) return "";
    if (v.causality == Causality::parameter) {
        if (v.variability == Variability::fixed && inst.state == MachineState::step_complete)
            return name + " is a fixed parameter: it can be set only before " +
                   name_of(inst, Call::ExitInitializationMode);
        return "";
    }
    return name + " is " + causality_name(v.causality) + " and cannot be set";
}

std::string xml_range(const VariableInfo& v) {
    return "[" + (v.has_min ? number(v.min) : std::string("-inf")) + ", " +
           (v.has_max ? number(v.max) : std::string("inf")) + "]";
}

bool within_xml_range(const VariableInfo& v, double x) {
    return (!v.has_min || x >= v.min) && (!v.has_max || x <= v.max);
}

// fmi2Integer and fmi2Boolean are both int, so each kind of variable is a
// traits struct rather than an overload on the value type.
struct RealKind {
    using Value = double;
    static constexpr VarType type = VarType::real;
    static std::string problem(const VariableInfo& v, double x) {
        if (!std::isfinite(x))
            return std::string(v.name) + " = " + number(x) + " is not finite (allowed: a finite value in " +
                   xml_range(v) + ")";
        if (!within_xml_range(v, x))
            return std::string(v.name) + " = " + number(x) + " is out of range " + xml_range(v);
        return "";
    }
    static void apply(Model& m, ValueRef vr, double x) { m.set_real(vr, x); }
    static double read(const Model& m, ValueRef vr) { return m.get_real(vr); }
};

struct IntegerKind {
    using Value = int;
    static constexpr VarType type = VarType::integer;
    static std::string problem(const VariableInfo& v, int x) {
        if (!within_xml_range(v, x))
            return std::string(v.name) + " = " + std::to_string(x) + " is out of range " + xml_range(v);
        return "";
    }
    static void apply(Model& m, ValueRef vr, int x) { m.set_integer(vr, x); }
    static int read(const Model& m, ValueRef vr) { return m.get_integer(vr); }
};

struct UInt64Kind {
    using Value = std::uint64_t;
    static constexpr VarType type = VarType::uint64;
    static std::string problem(const VariableInfo& v, std::uint64_t x) {
        // Every XML range of the table is exact in a double; a larger value is out of it anyway.
        if (!within_xml_range(v, static_cast<double>(x)))
            return std::string(v.name) + " = " + std::to_string(x) + " is out of range " + xml_range(v);
        return "";
    }
    static void apply(Model& m, ValueRef vr, std::uint64_t x) { m.set_uint64(vr, x); }
    static std::uint64_t read(const Model& m, ValueRef vr) { return m.get_uint64(vr); }
};

// FMI 2.0 fmi2Boolean: an int that must be 0 or 1.
struct IntBooleanKind {
    using Value = int;
    static constexpr VarType type = VarType::boolean;
    static std::string problem(const VariableInfo& v, int x) {
        if (x != 0 && x != 1)
            return std::string(v.name) + " = " + std::to_string(x) +
                   " is not a Boolean (allowed: fmi2False = 0, fmi2True = 1)";
        return "";
    }
    static void apply(Model& m, ValueRef vr, int x) { m.set_boolean(vr, x == 1); }
    static int read(const Model& m, ValueRef vr) { return m.get_boolean(vr) ? 1 : 0; }
};

// FMI 3.0 fmi3Boolean: a C++ bool.
struct BoolKind {
    using Value = bool;
    static constexpr VarType type = VarType::boolean;
    static std::string problem(const VariableInfo&, bool) { return ""; }
    static void apply(Model& m, ValueRef vr, bool x) { m.set_boolean(vr, x); }
    static bool read(const Model& m, ValueRef vr) { return m.get_boolean(vr); }
};

std::string null_arguments(const void* vr, const void* value, std::size_t n) {
    if (n == 0) return "";
    if (vr == nullptr) return "vr is NULL with nvr = " + std::to_string(n);
    if (value == nullptr) return "value is NULL with nvr = " + std::to_string(n);
    return "";
}

// In initialization mode the outputs are initial unknowns: computed from the
// parameters and start inputs set so far.
Status prepare_initial_unknowns(Instance& inst, Call call) {
    const std::vector<std::string> errors = inst.model->prepare(inst.experiment.start_time);
    return errors.empty() ? Status::ok : fail(inst, call, errors);
}

// Elements of v: 1 for a scalar, the structural parameter's value for an array.
std::size_t element_count(const Instance& inst, const VariableInfo& v) {
    return v.has_dimension ? static_cast<std::size_t>(inst.model->get_uint64(v.dimension)) : 1;
}

std::string count_problem(std::size_t expected, std::size_t n_values) {
    if (expected == n_values) return "";
    return "nValues = " + std::to_string(n_values) + " does not match the " + std::to_string(expected) +
           " values of the variables given";
}

template <class Kind>
Status get_values(Instance& inst, Call call, const ValueRef vr[], std::size_t n, typename Kind::Value value[],
                  std::size_t n_values) {
    const std::string null_problem = null_arguments(vr, value, n);
    if (!null_problem.empty()) return fail(inst, call, null_problem);
    bool wants_output = false;
    std::size_t expected = 0;
    for (std::size_t i = 0; i < n; ++i) {
        std::string problem;
        const VariableInfo* v = lookup(Kind::type, vr[i], problem);
        if (v != nullptr && inst.state == MachineState::intermediate_update)
            problem = intermediate_problem(inst, *v, false);
        if (!problem.empty()) return fail(inst, call, problem);
        wants_output = wants_output || v->causality == Causality::output;
        expected += element_count(inst, *v);
    }
    const std::string count = count_problem(expected, n_values);
    if (!count.empty()) return fail(inst, call, count);
    if (wants_output && inst.state == MachineState::initialization_mode &&
        prepare_initial_unknowns(inst, call) != Status::ok)
        return Status::error;
    std::size_t k = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const VariableInfo* v = find_variable(Kind::type, vr[i]);
        if constexpr (Kind::type == VarType::real) {
            if (v->has_dimension) {
                const std::size_t m = element_count(inst, *v);
                inst.model->get_real_array(vr[i], value + k, m);
                k += m;
                continue;
            }
        }
        value[k++] = Kind::read(*inst.model, vr[i]);
    }
    return Status::ok;
}

// All values are checked before any is applied, so a rejected call changes
// nothing. Arrays are outputs only, so every settable variable is a scalar.
template <class Kind>
Status set_values(Instance& inst, Call call, const ValueRef vr[], std::size_t n, const typename Kind::Value value[],
                  std::size_t n_values) {
    const std::string null_problem = null_arguments(vr, value, n);
    if (!null_problem.empty()) return fail(inst, call, null_problem);
    for (std::size_t i = 0; i < n; ++i) {
        std::string problem;
        const VariableInfo* v = lookup(Kind::type, vr[i], problem);
        if (v != nullptr) problem = settable_problem(inst, *v);
        if (problem.empty() && i < n_values) problem = Kind::problem(*v, value[i]);
        if (!problem.empty()) return fail(inst, call, problem);
    }
    const std::string count = count_problem(n, n_values);
    if (!count.empty()) return fail(inst, call, count);
    for (std::size_t i = 0; i < n; ++i) Kind::apply(*inst.model, vr[i], value[i]);
    return Status::ok;
}

}  // namespace

Status get_reals(Instance& inst, const ValueRef vr[], std::size_t n, double value[], std::size_t n_values) {
    return get_values<RealKind>(inst, Call::GetReal, vr, n, value, n_values);
}

Status get_integers(Instance& inst, const ValueRef vr[], std::size_t n, int value[], std::size_t n_values) {
    return get_values<IntegerKind>(inst, Call::GetInteger, vr, n, value, n_values);
}

Status get_booleans(Instance& inst, const ValueRef vr[], std::size_t n, int value[]) {
    return get_values<IntBooleanKind>(inst, Call::GetBoolean, vr, n, value, n);
}

Status get_booleans(Instance& inst, const ValueRef vr[], std::size_t n, bool value[], std::size_t n_values) {
    return get_values<BoolKind>(inst, Call::GetBoolean, vr, n, value, n_values);
}

Status get_uint64s(Instance& inst, const ValueRef vr[], std::size_t n, std::uint64_t value[], std::size_t n_values) {
    return get_values<UInt64Kind>(inst, Call::GetUInt64, vr, n, value, n_values);
}

Status get_strings(Instance& inst, const ValueRef vr[], std::size_t n, const char* value[]) {
    const std::string null_problem = null_arguments(vr, value, n);
    if (!null_problem.empty()) return fail(inst, Call::GetString, null_problem);
    std::string problem;
    // The model has no String variables: any value reference is wrong.
    if (n > 0 && lookup(VarType::string, vr[0], problem) == nullptr) return fail(inst, Call::GetString, problem);
    return Status::ok;
}

Status set_reals(Instance& inst, const ValueRef vr[], std::size_t n, const double value[], std::size_t n_values) {
    return set_values<RealKind>(inst, Call::SetReal, vr, n, value, n_values);
}

Status set_integers(Instance& inst, const ValueRef vr[], std::size_t n, const int value[], std::size_t n_values) {
    return set_values<IntegerKind>(inst, Call::SetInteger, vr, n, value, n_values);
}

Status set_booleans(Instance& inst, const ValueRef vr[], std::size_t n, const int value[]) {
    return set_values<IntBooleanKind>(inst, Call::SetBoolean, vr, n, value, n);
}

Status set_booleans(Instance& inst, const ValueRef vr[], std::size_t n, const bool value[], std::size_t n_values) {
    return set_values<BoolKind>(inst, Call::SetBoolean, vr, n, value, n_values);
}

Status set_uint64s(Instance& inst, const ValueRef vr[], std::size_t n, const std::uint64_t value[],
                   std::size_t n_values) {
    return set_values<UInt64Kind>(inst, Call::SetUInt64, vr, n, value, n_values);
}

Status set_strings(Instance& inst, const ValueRef vr[], std::size_t n, const char* const value[]) {
    const std::string null_problem = null_arguments(vr, value, n);
    if (!null_problem.empty()) return fail(inst, Call::SetString, null_problem);
    std::string problem;
    if (n > 0 && lookup(VarType::string, vr[0], problem) == nullptr) return fail(inst, Call::SetString, problem);
    return Status::ok;
}

std::string no_variables_problem(const char* type, const ValueRef vr[], std::size_t n) {
    if (n == 0) return "";
    if (vr == nullptr) return "vr is NULL with nvr = " + std::to_string(n);
    const VariableInfo* other = find_any_variable(vr[0]);
    return other == nullptr ? "no variable has " + describe_vr(vr[0])
                            : describe_vr(vr[0]) + " is the " + type_name(other->type) + " " + other->name +
                                  ", not a " + type + " (this FMU has no " + type + " variables)";
}

Status set_real_input_derivatives(Instance& inst, const ValueRef vr[], std::size_t n, const int order[],
                                  const double value[]) {
    const Call call = Call::SetRealInputDerivatives;
    std::string problem = null_arguments(vr, value, n);
    if (problem.empty() && n > 0 && order == nullptr) problem = "order is NULL with nvr = " + std::to_string(n);
    if (!problem.empty()) return fail(inst, call, problem);
    bool ignored_higher_order = false;
    for (std::size_t i = 0; i < n; ++i) {
        const VariableInfo* v = lookup(VarType::real, vr[i], problem);
        if (v != nullptr && !(v->causality == Causality::input && v->variability == Variability::continuous))
            problem = std::string(v->name) + " is " + causality_name(v->causality) +
                      ": only continuous Real inputs take derivatives";
        else if (v != nullptr && order[i] < 1)
            problem = "order = " + std::to_string(order[i]) + " for " + v->name + " is out of range (allowed: >= 1)";
        else if (v != nullptr && !std::isfinite(value[i]))
            problem = "the derivative of " + std::string(v->name) + " = " + number(value[i]) +
                      " is not finite (allowed: finite)";
        if (!problem.empty()) return fail(inst, call, problem);
        ignored_higher_order = ignored_higher_order || order[i] > 1;
    }
    for (std::size_t i = 0; i < n; ++i)
        if (order[i] == 1 && !inst.model->set_input_derivative(vr[i], value[i]))
            return fail(inst, call, describe_vr(vr[i]) + " takes no input derivative");
    if (ignored_higher_order) {
        // canInterpolateInputs: the drives ramp linearly, so a higher
        // derivative carries nothing the model can use.
        inst.log.log(Status::warning, LogCategory::status_warning,
                     "fmi2SetRealInputDerivatives: derivatives of order > 1 are ignored (the inputs are "
                     "interpolated to first order)");
        return Status::warning;
    }
    return Status::ok;
}

}  // namespace tb_fmi
