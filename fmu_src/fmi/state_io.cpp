// fmi2GetFMUstate and friends. An fmi2FMUstate is an FmuStateBlob holding the
// serialized bytes, registered with the instance that made it, so a pointer
// that is stale, foreign or garbage is refused instead of dereferenced.
#include <cstring>
#include <memory>
#include <new>
#include <string>

#include "operations.h"

namespace tb_fmi {

namespace {

FmuStateBlob* owned_state(Instance& inst, fmi2FMUstate state) {
    auto* blob = static_cast<FmuStateBlob*>(state);
    return inst.fmu_states.count(blob) != 0 ? blob : nullptr;
}

std::string not_owned(fmi2FMUstate state) {
    return state == nullptr ? std::string("FMUstate is NULL")
                            : std::string("FMUstate is not a live state of this instance (freed, or from another "
                                          "instance; use fmi2SerializeFMUstate to move a state between instances)");
}

// Validates bytes completely: envelope, then the model payload.
std::string check_bytes(const Instance& inst, const std::uint8_t* data, std::size_t size, DecodedEnvelope& env) {
    std::string problem = decode_envelope(data, size, env);
    if (!problem.empty()) return problem;
    ByteReader payload(data + env.payload_begin, env.payload_end - env.payload_begin);
    return inst.model->check(payload, stepping_requirement(env.state));
}

}  // namespace

fmi2Status get_fmu_state(Instance& inst, fmi2FMUstate* state) {
    if (state == nullptr) return fail(inst, Call::GetFMUstate, "FMUstate is NULL (expected a pointer to a state)");
    FmuStateBlob* blob = nullptr;
    if (*state != nullptr) {
        // A state handed out before is overwritten in place (FMI 2.0).
        blob = owned_state(inst, *state);
        if (blob == nullptr) return fail(inst, Call::GetFMUstate, "*" + not_owned(*state));
    } else {
        auto fresh = std::make_unique<FmuStateBlob>();
        inst.fmu_states.insert(fresh.get());
        blob = fresh.release();
    }
    encode_state(inst.state, inst.experiment, *inst.model, blob->bytes);
    *state = blob;
    if (inst.log.enabled(LogCategory::events))
        inst.log.log(fmi2OK, LogCategory::events,
                     "fmi2GetFMUstate: state saved at t = " + number(inst.model->time()) + " s in state " +
                         state_name(inst.state));
    return fmi2OK;
}

fmi2Status set_fmu_state(Instance& inst, fmi2FMUstate state) {
    FmuStateBlob* blob = owned_state(inst, state);
    if (blob == nullptr) return fail(inst, Call::SetFMUstate, not_owned(state));
    DecodedEnvelope env;
    std::string problem = decode_envelope(blob->bytes.data(), blob->bytes.size(), env);
    if (problem.empty()) {
        ByteReader payload(blob->bytes.data() + env.payload_begin, env.payload_end - env.payload_begin);
        problem = inst.model->restore(payload, stepping_requirement(env.state));
    }
    if (!problem.empty()) return fail(inst, Call::SetFMUstate, "the state cannot be restored: " + problem);
    inst.state = env.state;
    inst.experiment = env.experiment;
    if (inst.log.enabled(LogCategory::events))
        inst.log.log(fmi2OK, LogCategory::events,
                     "fmi2SetFMUstate: restored t = " + number(inst.model->time()) + " s in state " +
                         state_name(inst.state));
    return fmi2OK;
}

fmi2Status free_fmu_state(Instance& inst, fmi2FMUstate* state) {
    // FMI 2.0: freeing NULL is ignored.
    if (state == nullptr || *state == nullptr) return fmi2OK;
    FmuStateBlob* blob = owned_state(inst, *state);
    if (blob == nullptr) return fail(inst, Call::FreeFMUstate, not_owned(*state));
    inst.fmu_states.erase(blob);
    blob->tag = 0;
    delete blob;
    *state = nullptr;
    return fmi2OK;
}

fmi2Status serialized_fmu_state_size(Instance& inst, fmi2FMUstate state, std::size_t* size) {
    FmuStateBlob* blob = owned_state(inst, state);
    if (blob == nullptr) return fail(inst, Call::SerializedFMUstateSize, not_owned(state));
    if (size == nullptr) return fail(inst, Call::SerializedFMUstateSize, "size is NULL");
    *size = blob->bytes.size();
    return fmi2OK;
}

fmi2Status serialize_fmu_state(Instance& inst, fmi2FMUstate state, fmi2Byte bytes[], std::size_t size) {
    FmuStateBlob* blob = owned_state(inst, state);
    if (blob == nullptr) return fail(inst, Call::SerializeFMUstate, not_owned(state));
    if (bytes == nullptr) return fail(inst, Call::SerializeFMUstate, "serializedState is NULL");
    if (size != blob->bytes.size())
        return fail(inst, Call::SerializeFMUstate,
                    "size = " + std::to_string(size) + " does not match the serialized state's " +
                        std::to_string(blob->bytes.size()) + " bytes (from fmi2SerializedFMUstateSize)");
    std::memcpy(bytes, blob->bytes.data(), size);
    return fmi2OK;
}

fmi2Status deserialize_fmu_state(Instance& inst, const fmi2Byte bytes[], std::size_t size, fmi2FMUstate* state) {
    if (bytes == nullptr) return fail(inst, Call::DeSerializeFMUstate, "serializedState is NULL");
    if (state == nullptr) return fail(inst, Call::DeSerializeFMUstate, "FMUstate is NULL");
    FmuStateBlob* reuse = nullptr;
    if (*state != nullptr) {
        reuse = owned_state(inst, *state);
        if (reuse == nullptr) return fail(inst, Call::DeSerializeFMUstate, "*" + not_owned(*state));
    }
    const auto* data = reinterpret_cast<const std::uint8_t*>(bytes);
    DecodedEnvelope env;
    const std::string problem = check_bytes(inst, data, size, env);
    if (!problem.empty())
        return fail(inst, Call::DeSerializeFMUstate, "the serialized state is rejected: " + problem);
    if (reuse != nullptr) {
        reuse->bytes.assign(data, data + size);
        return fmi2OK;
    }
    auto fresh = std::make_unique<FmuStateBlob>();
    fresh->bytes.assign(data, data + size);
    inst.fmu_states.insert(fresh.get());
    *state = fresh.release();
    return fmi2OK;
}

}  // namespace tb_fmi
