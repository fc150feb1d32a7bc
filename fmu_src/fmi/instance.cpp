#include "instance.h"

#include <cstdio>

#include "value_refs.h"

namespace tb_fmi {

Instance::Instance(const std::string& name, const fmi2CallbackFunctions& callbacks, bool logging_on)
    : log(callbacks.logger, callbacks.componentEnvironment, name, logging_on), model(make_model_at_start_values()) {}

Instance::~Instance() {
    // fmi2FreeInstance frees everything the FMU allocated, states the master
    // never freed included.
    for (FmuStateBlob* s : fmu_states) {
        s->tag = 0;
        delete s;
    }
    tag = 0;
}

Instance* as_instance(fmi2Component c) {
    auto* inst = static_cast<Instance*>(c);
    return (inst != nullptr && inst->tag == Instance::kTag) ? inst : nullptr;
}

std::unique_ptr<Model> make_model_at_start_values() {
    std::unique_ptr<Model> model = make_model();
    for (const VariableInfo& v : kVariables) {
        if (!v.has_start || (v.causality != Causality::parameter && v.causality != Causality::input)) continue;
        switch (v.type) {
            case VarType::real: model->set_real(v.vr, v.start_real); break;
            case VarType::integer: model->set_integer(v.vr, v.start_integer); break;
            case VarType::boolean: model->set_boolean(v.vr, v.start_boolean); break;
            case VarType::string: break;  // the generator refuses String variables
        }
    }
    return model;
}

fmi2Status fail(Instance& inst, Call call, const std::string& message) {
    inst.log.log(fmi2Error, LogCategory::status_error, std::string(call_name(call)) + ": " + message);
    inst.state = MachineState::error;
    return fmi2Error;
}

fmi2Status fail(Instance& inst, Call call, const std::vector<std::string>& messages) {
    for (const std::string& m : messages)
        inst.log.log(fmi2Error, LogCategory::status_error, std::string(call_name(call)) + ": " + m);
    inst.state = MachineState::error;
    return fmi2Error;
}

bool call_permitted(Instance& inst, Call call) {
    if (call_allowed(call, inst.state)) return true;
    fail(inst, call,
         std::string("not allowed in state ") + state_name(inst.state) + " (allowed in: " + allowed_states(call) +
             ")");
    return false;
}

std::string number(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    return buf;
}

}  // namespace tb_fmi
