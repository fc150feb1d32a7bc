// The FMI 2.0 FMU wraps the beam model as it is.
#include "model_api.h"

namespace tb_fmi {

std::unique_ptr<Model> make_model() { return make_beam_model(); }

}  // namespace tb_fmi
