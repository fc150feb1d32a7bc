#include "hidden_symbols.h"
#include "instance.h"

#include <cstdio>

#include "model_identity.h"

namespace tb_fmi TB_HIDDEN {

Instance::Instance(const std::string& name, LogSink sink, bool logging_on, const CallTable& call_table)
    : calls(call_table), log(sink, name, logging_on), model(make_model_at_start_values()) {}

Instance::~Instance() {
    // fmi2FreeInstance frees everything the FMU allocated, states the master
    // never freed included.
    for (FmuStateBlob* s : fmu_states) {
        s->tag = 0;
        delete s;
    }
    tag = 0;
}

Instance* as_instance(void* c) {
    auto* inst = static_cast<Instance*>(c);
    return (inst != nullptr && inst->tag == Instance::kTag) ? inst : nullptr;
}

std::unique_ptr<Model> make_model_at_start_values() {
    std::unique_ptr<Model> model = make_model();
    for (const VariableInfo& v : model_identity()) {
        if (!v.has_start || (v.causality != Causality::parameter && v.causality != Causality::structuralParameter &&
                             v.causality != Causality::input))
            continue;
        switch (v.type) {
            case VarType::real: model->set_real(v.vr, v.start_real); break;
            case VarType::integer: model->set_integer(v.vr, v.start_integer); break;
            case VarType::boolean: model->set_boolean(v.vr, v.start_boolean); break;
            case VarType::uint64: model->set_uint64(v.vr, static_cast<std::uint64_t>(v.start_integer)); break;
            case VarType::string: break;  // the generator refuses String variables
        }
    }
    return model;
}

const char* name_of(const Instance& inst, Call call) { return call_name(inst.calls, call); }

Status fail(Instance& inst, Call call, const std::string& message) {
    inst.log.log(Status::error, LogCategory::status_error, std::string(name_of(inst, call)) + ": " + message);
    inst.state = MachineState::error;
    return Status::error;
}

Status fail(Instance& inst, Call call, const std::vector<std::string>& messages) {
    for (const std::string& m : messages)
        inst.log.log(Status::error, LogCategory::status_error, std::string(name_of(inst, call)) + ": " + m);
    inst.state = MachineState::error;
    return Status::error;
}

bool call_permitted(Instance& inst, Call call) {
    if (call_allowed(inst.calls, call, inst.state)) return true;
    fail(inst, call,
         std::string("not allowed in state ") + state_name(inst.calls, inst.state) +
             " (allowed in: " + allowed_states(inst.calls, call) + ")");
    return false;
}

std::string number(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    return buf;
}

}  // namespace tb_fmi
