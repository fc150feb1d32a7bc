// The FMI 3.0 table of the shared state machine.
#pragma once

#include "call_sequence.h"

namespace tb_fmi {

const CallTable& fmi3_calls();

}  // namespace tb_fmi
