// Instantiation, debug logging, experiment set-up, initialization, terminate
// and reset.
#include <cctype>
#include <cmath>
#include <cstring>
#include <new>
#include <string>
#include <vector>

#include "operations.h"
#include "value_refs.h"

namespace tb_fmi {

namespace {

// RFC 3986: scheme ":" ..., scheme = ALPHA *( ALPHA / DIGIT / "+" / "-" / "." ).
bool looks_like_uri(const char* s) {
    if (!std::isalpha(static_cast<unsigned char>(s[0]))) return false;
    std::size_t i = 1;
    while (std::isalnum(static_cast<unsigned char>(s[i])) || s[i] == '+' || s[i] == '-' || s[i] == '.') ++i;
    return s[i] == ':';
}

// Why fmi2Instantiate must refuse, or "" when the arguments are usable.
std::string instantiate_problem(fmi2String instance_name, fmi2Type type, fmi2String guid,
                                fmi2String resource_location) {
    if (instance_name == nullptr || instance_name[0] == '\0') return "instanceName is NULL or empty";
    if (type != fmi2CoSimulation)
        return "fmuType = " + std::to_string(static_cast<int>(type)) +
               " is not supported (allowed: fmi2CoSimulation = 1; this FMU has no model-exchange interface)";
    if (guid == nullptr) return "fmuGUID is NULL (expected " + std::string(kGuid) + ")";
    if (std::strcmp(guid, kGuid) != 0)
        return "fmuGUID = " + std::string(guid) + " does not match this FMU's " + kGuid +
               " (the binary and modelDescription.xml come from different builds)";
    // The FMU needs no resources, so NULL is accepted; a value given must be a
    // URI such as file:///path/to/resources, not a plain path.
    if (resource_location != nullptr && !looks_like_uri(resource_location))
        return "fmuResourceLocation = \"" + std::string(resource_location) +
               "\" is not a URI (expected e.g. file:///path/to/extracted/resources)";
    return "";
}

}  // namespace

fmi2Component instantiate(fmi2String instance_name, fmi2Type type, fmi2String guid, fmi2String resource_location,
                          const fmi2CallbackFunctions* functions, fmi2Boolean logging_on) {
    // Without the callback structure there is nobody to tell.
    if (functions == nullptr) return nullptr;
    const std::string problem = instantiate_problem(instance_name, type, guid, resource_location);
    if (!problem.empty()) {
        const Logger logger(functions->logger, functions->componentEnvironment,
                            instance_name != nullptr ? instance_name : "", true);
        logger.log(fmi2Error, LogCategory::status_error, "fmi2Instantiate: " + problem);
        return nullptr;
    }
    try {
        auto* inst = new Instance(instance_name, *functions, logging_on != fmi2False);
        inst->log.log(fmi2OK, LogCategory::all,
                      "fmi2Instantiate(instanceName = \"" + std::string(instance_name) + "\", fmuGUID = " + guid +
                          ", fmuResourceLocation = " + (resource_location ? resource_location : "NULL") + ")");
        return inst;
    } catch (const std::exception& e) {
        const Logger logger(functions->logger, functions->componentEnvironment, instance_name, true);
        logger.log(fmi2Error, LogCategory::status_error, std::string("fmi2Instantiate: ") + e.what());
        return nullptr;
    }
}

fmi2Status set_debug_logging(Instance& inst, fmi2Boolean logging_on, std::size_t n, const fmi2String categories[]) {
    if (n > 0 && categories == nullptr)
        return fail(inst, Call::SetDebugLogging, "categories is NULL with nCategories = " + std::to_string(n));
    std::vector<std::string> names;
    for (std::size_t i = 0; i < n; ++i) {
        if (categories[i] == nullptr)
            return fail(inst, Call::SetDebugLogging, "categories[" + std::to_string(i) + "] is NULL");
        names.emplace_back(categories[i]);
    }
    std::string unknown;
    if (!inst.log.set_categories(logging_on != fmi2False, names, unknown))
        return fail(inst, Call::SetDebugLogging,
                    "unknown log category \"" + unknown + "\" (declared: " + category_list() + ")");
    return fmi2OK;
}

fmi2Status setup_experiment(Instance& inst, fmi2Boolean tolerance_defined, fmi2Real tolerance, fmi2Real start_time,
                            fmi2Boolean stop_time_defined, fmi2Real stop_time) {
    // The internal step is the parameter dt, so the tolerance is not used;
    // a defined one must still be a tolerance.
    if (tolerance_defined && !(std::isfinite(tolerance) && tolerance > 0.0))
        return fail(inst, Call::SetupExperiment,
                    "tolerance = " + number(tolerance) + " is out of range (allowed: finite and > 0)");
    if (!std::isfinite(start_time))
        return fail(inst, Call::SetupExperiment,
                    "startTime = " + number(start_time) + " is out of range (allowed: finite)");
    if (stop_time_defined && !(std::isfinite(stop_time) && stop_time >= start_time))
        return fail(inst, Call::SetupExperiment,
                    "stopTime = " + number(stop_time) + " is out of range (allowed: finite and >= startTime = " +
                        number(start_time) + ")");
    inst.experiment.start_time = start_time;
    inst.experiment.stop_time_defined = stop_time_defined != fmi2False;
    inst.experiment.stop_time = stop_time_defined ? stop_time : 0.0;
    return fmi2OK;
}

fmi2Status enter_initialization_mode(Instance& inst) {
    inst.state = MachineState::initialization_mode;
    return fmi2OK;
}

fmi2Status exit_initialization_mode(Instance& inst) {
    // The parameter ranges are checked here, once all of them are set
    // (tb::parameter_errors names each variable, its value and its range).
    const std::vector<std::string> errors = inst.model->prepare(inst.experiment.start_time);
    if (!errors.empty()) return fail(inst, Call::ExitInitializationMode, errors);
    inst.model->start_stepping();
    inst.state = MachineState::step_complete;
    return fmi2OK;
}

fmi2Status terminate(Instance& inst) {
    inst.state = MachineState::terminated;
    return fmi2OK;
}

fmi2Status reset(Instance& inst) {
    // Exactly as after fmi2Instantiate: start values, no experiment, the
    // logging that loggingOn gave. FMU states handed out stay valid.
    inst.model = make_model_at_start_values();
    inst.experiment = Experiment{};
    inst.log.restore_initial();
    inst.state = MachineState::instantiated;
    return fmi2OK;
}

}  // namespace tb_fmi
