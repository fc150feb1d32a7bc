#include "hidden_symbols.h"
#include "fmu_state.h"

#include <cmath>

#include "model_identity.h"

namespace tb_fmi TB_HIDDEN {

namespace {

constexpr std::size_t kLengthOffset = 8;
constexpr std::size_t kHeaderSize = 16;  // magic, version, length
constexpr std::size_t kChecksumSize = 4;
constexpr std::size_t kMaxGuidLength = 64;

std::string hex32(std::uint32_t v) {
    static const char* digits = "0123456789abcdef";
    std::string s = "0x";
    for (int shift = 28; shift >= 0; shift -= 4) s += digits[(v >> shift) & 0xFu];
    return s;
}

}  // namespace

void encode_state(MachineState state, const Experiment& experiment, const Model& model,
                  std::vector<std::uint8_t>& out) {
    out.clear();
    ByteWriter w(out);
    w.u32(kStateMagic);
    w.u32(kStateFormatVersion);
    w.u64(0);  // total length, patched below
    w.text(model_identity().guid);
    w.u32(static_cast<std::uint32_t>(state));
    w.f64(experiment.start_time);
    w.boolean(experiment.stop_time_defined);
    w.f64(experiment.stop_time);
    model.save(w);
    w.patch_u64(kLengthOffset, w.size() + kChecksumSize);
    w.u32(crc32(out.data(), out.size()));
}

std::string decode_envelope(const std::uint8_t* data, std::size_t size, DecodedEnvelope& out) {
    if (data == nullptr) return "the state bytes are NULL";
    if (size < kHeaderSize + kChecksumSize)
        return "truncated: " + std::to_string(size) + " bytes, shorter than the " +
               std::to_string(kHeaderSize + kChecksumSize) + "-byte header and checksum";
    ByteReader header(data, kHeaderSize);
    const std::uint32_t magic = header.u32();
    const std::uint32_t version = header.u32();
    const std::uint64_t length = header.u64();
    if (magic != kStateMagic)
        return std::string("not a ") + model_identity().identifier + " FMU state: magic number " + hex32(magic) + ", expected " + hex32(kStateMagic);
    if (version != kStateFormatVersion)
        return "state format version " + std::to_string(version) + ", this FMU reads version " +
               std::to_string(kStateFormatVersion);
    if (length > size)
        return "truncated: " + std::to_string(size) + " bytes given, the state says it has " +
               std::to_string(length);
    if (length < size)
        return "padded: " + std::to_string(size) + " bytes given, the state says it has " + std::to_string(length);
    const std::size_t body = size - kChecksumSize;
    ByteReader tail(data + body, kChecksumSize);
    const std::uint32_t stored = tail.u32();
    const std::uint32_t actual = crc32(data, body);
    if (stored != actual) return "checksum mismatch: stored " + hex32(stored) + ", computed " + hex32(actual);

    ByteReader r(data, body);
    r.u32();
    r.u32();
    r.u64();
    const std::string guid = r.text(kMaxGuidLength);
    if (!r.ok()) return r.error();
    if (guid != model_identity().guid)
        return "the state belongs to the FMU with GUID " + guid + ", this FMU is " + model_identity().guid;
    const std::uint32_t code = r.u32();
    out.experiment.start_time = r.f64();
    out.experiment.stop_time_defined = r.boolean();
    out.experiment.stop_time = r.f64();
    if (!r.ok()) return r.error();
    if (!machine_state_from_code(code, out.state)) return "machine state code " + std::to_string(code) + " is unknown";
    if (!std::isfinite(out.experiment.start_time) || !std::isfinite(out.experiment.stop_time))
        return "the start or stop time is not finite";
    if (out.experiment.stop_time_defined && out.experiment.stop_time < out.experiment.start_time)
        return "the stop time precedes the start time";
    out.payload_begin = r.position();
    out.payload_end = body;
    return "";
}

SteppingRequirement stepping_requirement(MachineState s) {
    switch (s) {
        case MachineState::instantiated:
        case MachineState::initialization_mode: return SteppingRequirement::not_stepping;
        case MachineState::step_complete:
        case MachineState::terminated: return SteppingRequirement::stepping;
        case MachineState::error: return SteppingRequirement::either;
        case MachineState::configuration_mode: return SteppingRequirement::not_stepping;
        case MachineState::intermediate_update: return SteppingRequirement::stepping;
    }
    return SteppingRequirement::either;
}

}  // namespace tb_fmi
