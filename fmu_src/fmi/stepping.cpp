// fmi2DoStep and the co-simulation status queries.
#include <algorithm>
#include <cmath>
#include <string>

#include "operations.h"

namespace tb_fmi {

namespace {

// currentCommunicationPoint must be the time the FMU has reached. A master
// that sums step sizes may differ from it by rounding; 1e-9 relative (1 ns
// below 1 s) accepts that and still refuses any real gap or overlap, which
// are at least one step (the internal step dt is >= 1e-7 s).
double time_tolerance(double t) { return 1e-9 * std::max(1.0, std::fabs(t)); }

std::string step_problem(const Instance& inst, double t, double h) {
    if (!std::isfinite(t))
        return "currentCommunicationPoint = " + number(t) + " is not finite";
    if (!(std::isfinite(h) && h > 0.0))
        return "communicationStepSize = " + number(h) + " is out of range (allowed: finite and > 0)";
    const double now = inst.model->time();
    if (std::fabs(t - now) > time_tolerance(now))
        return "currentCommunicationPoint = " + number(t) + " is not the time the FMU has reached, " + number(now) +
               " (allowed: within " + number(time_tolerance(now)) +
               "; use fmi2SetFMUstate to go back in time)";
    if (inst.experiment.stop_time_defined && t + h > inst.experiment.stop_time + time_tolerance(t + h))
        return "currentCommunicationPoint + communicationStepSize = " + number(t + h) + " is past stopTime = " +
               number(inst.experiment.stop_time) + " (set in fmi2SetupExperiment)";
    return "";
}

}  // namespace

fmi2Status do_step(Instance& inst, fmi2Real current_communication_point, fmi2Real communication_step_size) {
    const std::string problem = step_problem(inst, current_communication_point, communication_step_size);
    if (!problem.empty()) return fail(inst, Call::DoStep, problem);
    StepResult result = inst.model->step(communication_step_size, inst.log);
    switch (result.status) {
        case StepStatus::ok: return fmi2OK;
        case StepStatus::warning:
            inst.log.log(fmi2Warning, LogCategory::status_warning, "fmi2DoStep: " + result.message);
            return fmi2Warning;
        case StepStatus::error: break;
    }
    return fail(inst, Call::DoStep, result.message);
}

fmi2Status get_status(Instance& inst, Call call, int kind, void* value) {
    if (value == nullptr) return fail(inst, call, "value is NULL");
    // fmi2DoStep never returns fmi2Pending or fmi2Discard, so only the last
    // successful time and "not terminated" are meaningful.
    if (call == Call::GetRealStatus && kind == fmi2LastSuccessfulTime) {
        *static_cast<fmi2Real*>(value) = inst.model->time();
        return fmi2OK;
    }
    if (call == Call::GetBooleanStatus && kind == fmi2Terminated) {
        *static_cast<fmi2Boolean*>(value) = fmi2False;
        return fmi2OK;
    }
    inst.log.log(fmi2Discard, LogCategory::status_warning,
                 std::string(call_name(call)) + ": status kind " + std::to_string(kind) +
                     " is not available (this FMU steps synchronously and never returns fmi2Pending)");
    return fmi2Discard;
}

}  // namespace tb_fmi
