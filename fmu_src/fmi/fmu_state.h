// The FMU state as plain bytes: the in-memory fmi2FMUstate and the serialized
// form are the same bytes, so every fmi2SetFMUstate goes through the same
// checks as fmi2DeSerializeFMUstate.
//
// Layout (little endian):
//   u32 magic "TBFS" | u32 format version | u64 total length in bytes
//   | string GUID | u32 machine state | f64 start time | u8 stop time defined
//   | f64 stop time | model payload (Model::save) | u32 CRC-32 of all bytes before it
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "hidden_symbols.h"
#include "call_sequence.h"
#include "model_api.h"

namespace tb_fmi TB_HIDDEN {

constexpr std::uint32_t kStateMagic = 0x53464254u;  // the bytes "TBFS"
// 2: the base's motion in the inputs and the integrator; 3: ax_base, theta_base
// and the slope of v_P (the drive forces of docs/model.md#axial-load); 4: the
// axial loads' impulses over the interval their outputs are the means of; 5:
// the boom's parameters of stages 3 and 4 (docs/model.md#more-stages).
constexpr std::uint32_t kStateFormatVersion = 5;

struct Experiment {
    double start_time = 0.0;
    bool stop_time_defined = false;
    double stop_time = 0.0;
};

// What fmi2GetFMUstate hands out; the tag tells a live state of this FMU from
// a stray pointer that happens to be registered nowhere.
struct FmuStateBlob {
    static constexpr std::uint64_t kTag = 0x54656c6553746174ull;
    std::uint64_t tag = kTag;
    std::vector<std::uint8_t> bytes;
};

void encode_state(MachineState state, const Experiment& experiment, const Model& model,
                  std::vector<std::uint8_t>& out);

struct DecodedEnvelope {
    MachineState state = MachineState::instantiated;
    Experiment experiment;
    std::size_t payload_begin = 0;  // the model's bytes: [payload_begin, payload_end)
    std::size_t payload_end = 0;
};

// Checks everything but the model payload (magic, version, length, checksum,
// GUID, machine state, times). Returns a message, empty when the bytes pass.
std::string decode_envelope(const std::uint8_t* data, std::size_t size, DecodedEnvelope& out);

// A state taken before fmi2ExitInitializationMode carries no integrator state.
SteppingRequirement stepping_requirement(MachineState s);

}  // namespace tb_fmi
