// The work behind each fmi2 entry point, after fmi2_functions.cpp has found
// the instance and checked the call against the state machine.
#pragma once

#include <cstddef>

#include "fmi2Functions.h"
#include "instance.h"

namespace tb_fmi {

// lifecycle.cpp
fmi2Component instantiate(fmi2String instance_name, fmi2Type type, fmi2String guid, fmi2String resource_location,
                          const fmi2CallbackFunctions* functions, fmi2Boolean logging_on);
fmi2Status set_debug_logging(Instance& inst, fmi2Boolean logging_on, std::size_t n, const fmi2String categories[]);
fmi2Status setup_experiment(Instance& inst, fmi2Boolean tolerance_defined, fmi2Real tolerance, fmi2Real start_time,
                            fmi2Boolean stop_time_defined, fmi2Real stop_time);
fmi2Status enter_initialization_mode(Instance& inst);
fmi2Status exit_initialization_mode(Instance& inst);
fmi2Status terminate(Instance& inst);
fmi2Status reset(Instance& inst);

// values.cpp
fmi2Status get_reals(Instance& inst, const fmi2ValueReference vr[], std::size_t n, fmi2Real value[]);
fmi2Status get_integers(Instance& inst, const fmi2ValueReference vr[], std::size_t n, fmi2Integer value[]);
fmi2Status get_booleans(Instance& inst, const fmi2ValueReference vr[], std::size_t n, fmi2Boolean value[]);
fmi2Status get_strings(Instance& inst, const fmi2ValueReference vr[], std::size_t n, fmi2String value[]);
fmi2Status set_reals(Instance& inst, const fmi2ValueReference vr[], std::size_t n, const fmi2Real value[]);
fmi2Status set_integers(Instance& inst, const fmi2ValueReference vr[], std::size_t n, const fmi2Integer value[]);
fmi2Status set_booleans(Instance& inst, const fmi2ValueReference vr[], std::size_t n, const fmi2Boolean value[]);
fmi2Status set_strings(Instance& inst, const fmi2ValueReference vr[], std::size_t n, const fmi2String value[]);
fmi2Status set_real_input_derivatives(Instance& inst, const fmi2ValueReference vr[], std::size_t n,
                                      const fmi2Integer order[], const fmi2Real value[]);

// stepping.cpp
fmi2Status do_step(Instance& inst, fmi2Real current_communication_point, fmi2Real communication_step_size);
fmi2Status get_status(Instance& inst, Call call, int kind, void* value);

// state_io.cpp
fmi2Status get_fmu_state(Instance& inst, fmi2FMUstate* state);
fmi2Status set_fmu_state(Instance& inst, fmi2FMUstate state);
fmi2Status free_fmu_state(Instance& inst, fmi2FMUstate* state);
fmi2Status serialized_fmu_state_size(Instance& inst, fmi2FMUstate state, std::size_t* size);
fmi2Status serialize_fmu_state(Instance& inst, fmi2FMUstate state, fmi2Byte bytes[], std::size_t size);
fmi2Status deserialize_fmu_state(Instance& inst, const fmi2Byte bytes[], std::size_t size, fmi2FMUstate* state);

}  // namespace tb_fmi
