// fmi2Get*/fmi2Set* and fmi2SetRealInputDerivatives: every value reference,
// type, causality, variability and value is checked against the table
// generated from modelDescription.xml before the model sees it.
#include <cmath>
#include <string>
#include <vector>

#include "operations.h"
#include "value_refs.h"

namespace tb_fmi {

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

// Why v cannot be set now, or "". The call rules already limit fmi2Set* to
// instantiated, initializationMode and stepComplete.
std::string settable_problem(const Instance& inst, const VariableInfo& v) {
    if (v.causality == Causality::input) return "";
    if (v.causality == Causality::parameter) {
        if (v.variability == Variability::fixed && inst.state == MachineState::step_complete)
            return std::string(v.name) +
                   " is a fixed parameter: it can be set only before fmi2ExitInitializationMode";
        return "";
    }
    return std::string(v.name) + " is " + causality_name(v.causality) + " and cannot be set";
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
    using Value = fmi2Real;
    static constexpr VarType type = VarType::real;
    static std::string problem(const VariableInfo& v, fmi2Real x) {
        if (!std::isfinite(x))
            return std::string(v.name) + " = " + number(x) + " is not finite (allowed: a finite value in " +
                   xml_range(v) + ")";
        if (!within_xml_range(v, x))
            return std::string(v.name) + " = " + number(x) + " is out of range " + xml_range(v);
        return "";
    }
    static void apply(Model& m, ValueRef vr, fmi2Real x) { m.set_real(vr, x); }
    static fmi2Real read(const Model& m, ValueRef vr) { return m.get_real(vr); }
};

struct IntegerKind {
    using Value = fmi2Integer;
    static constexpr VarType type = VarType::integer;
    static std::string problem(const VariableInfo& v, fmi2Integer x) {
        if (!within_xml_range(v, x))
            return std::string(v.name) + " = " + std::to_string(x) + " is out of range " + xml_range(v);
        return "";
    }
    static void apply(Model& m, ValueRef vr, fmi2Integer x) { m.set_integer(vr, x); }
    static fmi2Integer read(const Model& m, ValueRef vr) { return m.get_integer(vr); }
};

struct BooleanKind {
    using Value = fmi2Boolean;
    static constexpr VarType type = VarType::boolean;
    static std::string problem(const VariableInfo& v, fmi2Boolean x) {
        if (x != fmi2True && x != fmi2False)
            return std::string(v.name) + " = " + std::to_string(x) +
                   " is not a Boolean (allowed: fmi2False = 0, fmi2True = 1)";
        return "";
    }
    static void apply(Model& m, ValueRef vr, fmi2Boolean x) { m.set_boolean(vr, x == fmi2True); }
    static fmi2Boolean read(const Model& m, ValueRef vr) { return m.get_boolean(vr) ? fmi2True : fmi2False; }
};

std::string null_arguments(const void* vr, const void* value, std::size_t n) {
    if (n == 0) return "";
    if (vr == nullptr) return "vr is NULL with nvr = " + std::to_string(n);
    if (value == nullptr) return "value is NULL with nvr = " + std::to_string(n);
    return "";
}

// In initialization mode the outputs are initial unknowns: computed from the
// parameters and start inputs set so far.
fmi2Status prepare_initial_unknowns(Instance& inst, Call call) {
    const std::vector<std::string> errors = inst.model->prepare(inst.experiment.start_time);
    return errors.empty() ? fmi2OK : fail(inst, call, errors);
}

template <class Kind>
fmi2Status get_values(Instance& inst, Call call, const fmi2ValueReference vr[], std::size_t n,
                      typename Kind::Value value[]) {
    const std::string null_problem = null_arguments(vr, value, n);
    if (!null_problem.empty()) return fail(inst, call, null_problem);
    bool wants_output = false;
    for (std::size_t i = 0; i < n; ++i) {
        std::string problem;
        const VariableInfo* v = lookup(Kind::type, vr[i], problem);
        if (v == nullptr) return fail(inst, call, problem);
        wants_output = wants_output || v->causality == Causality::output;
    }
    if (wants_output && inst.state == MachineState::initialization_mode &&
        prepare_initial_unknowns(inst, call) != fmi2OK)
        return fmi2Error;
    for (std::size_t i = 0; i < n; ++i) value[i] = Kind::read(*inst.model, vr[i]);
    return fmi2OK;
}

// All values are checked before any is applied, so a rejected call changes nothing.
template <class Kind>
fmi2Status set_values(Instance& inst, Call call, const fmi2ValueReference vr[], std::size_t n,
                      const typename Kind::Value value[]) {
    const std::string null_problem = null_arguments(vr, value, n);
    if (!null_problem.empty()) return fail(inst, call, null_problem);
    for (std::size_t i = 0; i < n; ++i) {
        std::string problem;
        const VariableInfo* v = lookup(Kind::type, vr[i], problem);
        if (v != nullptr) problem = settable_problem(inst, *v);
        if (problem.empty()) problem = Kind::problem(*v, value[i]);
        if (!problem.empty()) return fail(inst, call, problem);
    }
    for (std::size_t i = 0; i < n; ++i) Kind::apply(*inst.model, vr[i], value[i]);
    return fmi2OK;
}

}  // namespace

fmi2Status get_reals(Instance& inst, const fmi2ValueReference vr[], std::size_t n, fmi2Real value[]) {
    return get_values<RealKind>(inst, Call::GetReal, vr, n, value);
}

fmi2Status get_integers(Instance& inst, const fmi2ValueReference vr[], std::size_t n, fmi2Integer value[]) {
    return get_values<IntegerKind>(inst, Call::GetInteger, vr, n, value);
}

fmi2Status get_booleans(Instance& inst, const fmi2ValueReference vr[], std::size_t n, fmi2Boolean value[]) {
    return get_values<BooleanKind>(inst, Call::GetBoolean, vr, n, value);
}

fmi2Status get_strings(Instance& inst, const fmi2ValueReference vr[], std::size_t n, fmi2String value[]) {
    const std::string null_problem = null_arguments(vr, value, n);
    if (!null_problem.empty()) return fail(inst, Call::GetString, null_problem);
    std::string problem;
    // The model has no String variables: any value reference is wrong.
    if (n > 0 && lookup(VarType::string, vr[0], problem) == nullptr) return fail(inst, Call::GetString, problem);
    return fmi2OK;
}

fmi2Status set_reals(Instance& inst, const fmi2ValueReference vr[], std::size_t n, const fmi2Real value[]) {
    return set_values<RealKind>(inst, Call::SetReal, vr, n, value);
}

fmi2Status set_integers(Instance& inst, const fmi2ValueReference vr[], std::size_t n, const fmi2Integer value[]) {
    return set_values<IntegerKind>(inst, Call::SetInteger, vr, n, value);
}

fmi2Status set_booleans(Instance& inst, const fmi2ValueReference vr[], std::size_t n, const fmi2Boolean value[]) {
    return set_values<BooleanKind>(inst, Call::SetBoolean, vr, n, value);
}

fmi2Status set_strings(Instance& inst, const fmi2ValueReference vr[], std::size_t n, const fmi2String value[]) {
    const std::string null_problem = null_arguments(vr, value, n);
    if (!null_problem.empty()) return fail(inst, Call::SetString, null_problem);
    std::string problem;
    if (n > 0 && lookup(VarType::string, vr[0], problem) == nullptr) return fail(inst, Call::SetString, problem);
    return fmi2OK;
}

fmi2Status set_real_input_derivatives(Instance& inst, const fmi2ValueReference vr[], std::size_t n,
                                      const fmi2Integer order[], const fmi2Real value[]) {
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
        inst.log.log(fmi2Warning, LogCategory::status_warning,
                     "fmi2SetRealInputDerivatives: derivatives of order > 1 are ignored (the inputs are "
                     "interpolated to first order)");
        return fmi2Warning;
    }
    return fmi2OK;
}

}  // namespace tb_fmi
