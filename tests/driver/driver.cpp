// A small FMI 2.0 master that loads TelescopicBeam.so with dlopen, for what
// fmpy cannot express or should not be trusted with: threads, NULL pointers,
// and long allocation loops under AddressSanitizer/LeakSanitizer.
//
//   fmu_driver SO_PATH threads N     N instances on N threads == the same runs one after another
//   fmu_driver SO_PATH cycles N      N instantiate/initialize/step/state/free cycles
//   fmu_driver SO_PATH contract      NULL pointers, bad handles, wrong array sizes
//
// Prints one line per check and exits non-zero when one fails.
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <exception>
#include <mutex>
#include <string>
#include <vector>

#include "fmu_library.h"
#include "threads.h"
#include "value_refs.h"

namespace {

using driver::FmuLibrary;
namespace vr = tb_fmi::vr;

// What one instance's logger received.
struct LogSink {
    std::vector<std::string> messages;
    bool contains(const std::string& part) const {
        for (const std::string& m : messages)
            if (m.find(part) != std::string::npos) return true;
        return false;
    }
};

void record_message(fmi2ComponentEnvironment env, fmi2String, fmi2Status, fmi2String category, fmi2String format,
                    ...) {
    char text[4096];
    va_list args;
    va_start(args, format);
    std::vsnprintf(text, sizeof text, format, args);
    va_end(args);
    if (env != nullptr) static_cast<LogSink*>(env)->messages.push_back(std::string(category) + ": " + text);
}

fmi2CallbackFunctions callbacks_for(LogSink* sink) {
    fmi2CallbackFunctions f{};
    f.logger = record_message;
    f.componentEnvironment = sink;
    return f;
}

int g_failures = 0;

void check(bool ok, const std::string& what) {
    std::printf("%s: %s\n", ok ? "ok" : "FAILED", what.c_str());
    if (!ok) ++g_failures;
}

constexpr const char* kResources = "file:///tmp/TelescopicBeam/resources";

fmi2Component instantiate(const FmuLibrary& fmu, const fmi2CallbackFunctions& f, const char* name = "driver") {
    return fmu.Instantiate(name, fmi2CoSimulation, tb_fmi::kGuid, kResources, &f, fmi2False, fmi2False);
}

// ------------------------------------------------------------------ threads

// The outputs after every communication step of one run; empty on failure.
std::vector<double> run_scenario(const FmuLibrary& fmu, const driver::Scenario& s, double stop, double h) {
    LogSink sink;
    const fmi2CallbackFunctions f = callbacks_for(&sink);
    fmi2Component c = instantiate(fmu, f);
    std::vector<double> trace;
    if (c == nullptr) return trace;
    const fmi2ValueReference in_vr[] = {vr::v_P, vr::v_B};
    const double in[] = {s.v_P, s.v_B};
    const fmi2ValueReference modes_vr[] = {vr::n_modes};
    const fmi2Integer modes[] = {s.n_modes};
    const fmi2ValueReference out_vr[] = {vr::u_tip, vr::v_tip, vr::a_tip, vr::u_P, vr::x_P, vr::L2e};
    double out[6];
    bool ok = fmu.SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) == fmi2OK &&
              fmu.SetInteger(c, modes_vr, 1, modes) == fmi2OK && fmu.SetReal(c, in_vr, 2, in) == fmi2OK &&
              fmu.EnterInitializationMode(c) == fmi2OK && fmu.ExitInitializationMode(c) == fmi2OK;
    const int n = static_cast<int>(stop / h + 0.5);
    for (int k = 0; ok && k < n; ++k) {
        ok = fmu.DoStep(c, k * h, h, fmi2True) <= fmi2Warning && fmu.GetReal(c, out_vr, 6, out) == fmi2OK;
        trace.insert(trace.end(), out, out + 6);
    }
    fmu.FreeInstance(c);
    if (!ok) trace.clear();
    return trace;
}

void run_threads(const FmuLibrary& fmu, int n) {
    driver::compare_threads(
        n, [&](const driver::Scenario& s) { return run_scenario(fmu, s, 1.0, 0.01); }, check);
}

// ------------------------------------------------------------------ cycles

// One life of an instance, through the success and the failure paths that
// allocate: states, serialization, a rejected parameter, reset.
bool one_cycle(const FmuLibrary& fmu, int k) {
    LogSink sink;
    const fmi2CallbackFunctions f = callbacks_for(&sink);
    fmi2Component c = instantiate(fmu, f);
    if (c == nullptr) return false;
    const fmi2ValueReference modes_vr[] = {vr::n_modes};
    const fmi2Integer modes[] = {1 + k % 4};
    const fmi2ValueReference tab_vr[] = {vr::tabulate};
    // The table takes most of an initialization; build it now and then only,
    // the allocations of both paths are exercised either way.
    const fmi2Boolean tab[] = {k % 50 == 0 ? fmi2True : fmi2False};
    // The mass moves, the extension stays (a changing L2e without the table
    // costs a full basis evaluation per internal step).
    const fmi2ValueReference in_vr[] = {vr::v_P, vr::v_B};
    const double in[] = {1.5, 0.0};
    bool ok = fmu.SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) == fmi2OK &&
              fmu.SetInteger(c, modes_vr, 1, modes) == fmi2OK && fmu.SetBoolean(c, tab_vr, 1, tab) == fmi2OK &&
              fmu.SetReal(c, in_vr, 2, in) == fmi2OK && fmu.EnterInitializationMode(c) == fmi2OK;
    if (ok && k % 10 == 9) {
        // A rejected parameter, then reset and start again.
        const fmi2ValueReference L1_vr[] = {vr::L1};
        const double bad[] = {-1.0};
        ok = fmu.SetReal(c, L1_vr, 1, bad) == fmi2OK && fmu.ExitInitializationMode(c) == fmi2Error &&
             fmu.Reset(c) == fmi2OK && fmu.EnterInitializationMode(c) == fmi2OK;
    }
    ok = ok && fmu.ExitInitializationMode(c) == fmi2OK;
    fmi2FMUstate state = nullptr, copy = nullptr;
    for (int s = 0; ok && s < 3; ++s) ok = fmu.DoStep(c, s * 0.01, 0.01, fmi2False) <= fmi2Warning;
    ok = ok && fmu.GetFMUstate(c, &state) == fmi2OK;
    std::size_t size = 0;
    ok = ok && fmu.SerializedFMUstateSize(c, state, &size) == fmi2OK;
    std::vector<fmi2Byte> bytes(size);
    ok = ok && fmu.SerializeFMUstate(c, state, bytes.data(), size) == fmi2OK &&
         fmu.DeSerializeFMUstate(c, bytes.data(), size, &copy) == fmi2OK &&
         fmu.DoStep(c, 0.03, 0.01, fmi2False) <= fmi2Warning && fmu.SetFMUstate(c, copy) == fmi2OK;
    // Truncated bytes are refused; the instance is then in the error state
    // and a good state brings it back.
    ok = ok && fmu.DeSerializeFMUstate(c, bytes.data(), size / 2, &copy) == fmi2Error &&
         fmu.SetFMUstate(c, state) == fmi2OK && fmu.DoStep(c, 0.03, 0.01, fmi2False) <= fmi2Warning;
    ok = ok && fmu.FreeFMUstate(c, &copy) == fmi2OK;
    // `state` is left for fmi2FreeInstance to free, as a careless master would.
    ok = ok && fmu.Terminate(c) == fmi2OK;
    fmu.FreeInstance(c);
    return ok;
}

void run_cycles(const FmuLibrary& fmu, int n) {
    int failed = 0;
    for (int k = 0; k < n; ++k)
        if (!one_cycle(fmu, k)) ++failed;
    check(failed == 0, std::to_string(n) + " instantiate/initialize/step/state/free cycles (" +
                           std::to_string(failed) + " failed)");
}

// ------------------------------------------------------------------ contract

void run_contract(const FmuLibrary& fmu) {
    LogSink sink;
    const fmi2CallbackFunctions f = callbacks_for(&sink);
    check(fmu.Instantiate("x", fmi2CoSimulation, tb_fmi::kGuid, kResources, nullptr, 0, 0) == nullptr,
          "fmi2Instantiate with functions = NULL returns NULL");
    check(fmu.Instantiate(nullptr, fmi2CoSimulation, tb_fmi::kGuid, kResources, &f, 0, 0) == nullptr &&
              sink.contains("instanceName is NULL"),
          "fmi2Instantiate with instanceName = NULL returns NULL and says so");
    check(fmu.Instantiate("x", fmi2CoSimulation, nullptr, kResources, &f, 0, 0) == nullptr &&
              sink.contains("fmuGUID is NULL"),
          "fmi2Instantiate with fmuGUID = NULL returns NULL and says so");
    fmi2Component no_resources = fmu.Instantiate("x", fmi2CoSimulation, tb_fmi::kGuid, nullptr, &f, 0, 0);
    check(no_resources != nullptr, "fmi2Instantiate accepts fmuResourceLocation = NULL (the FMU needs no resources)");
    fmu.FreeInstance(no_resources);
    fmi2Component c = instantiate(fmu, f);
    check(c != nullptr, "fmi2Instantiate with good arguments");
    if (c == nullptr) return;

    const fmi2ValueReference vr1[] = {vr::u_tip};
    double value = 0.0;
    check(fmu.DoStep(nullptr, 0.0, 0.01, fmi2False) == fmi2Error, "fmi2DoStep(NULL component) returns fmi2Error");
    check(fmu.GetReal(nullptr, vr1, 1, &value) == fmi2Error, "fmi2GetReal(NULL component) returns fmi2Error");
    check(fmu.EnterInitializationMode(c) == fmi2OK, "fmi2EnterInitializationMode");
    check(fmu.GetReal(c, nullptr, 1, &value) == fmi2Error && sink.contains("vr is NULL with nvr = 1"),
          "fmi2GetReal with vr = NULL and nvr = 1: fmi2Error, logged");
    check(fmu.Reset(c) == fmi2OK && fmu.EnterInitializationMode(c) == fmi2OK, "fmi2Reset after the error");
    check(fmu.GetReal(c, vr1, 1, nullptr) == fmi2Error && sink.contains("value is NULL with nvr = 1"),
          "fmi2GetReal with value = NULL: fmi2Error, logged");
    check(fmu.Reset(c) == fmi2OK && fmu.EnterInitializationMode(c) == fmi2OK, "fmi2Reset after the error");
    check(fmu.GetReal(c, nullptr, 0, nullptr) == fmi2OK, "fmi2GetReal with nvr = 0 and NULL arrays is a no-op");
    check(fmu.SetDebugLogging(c, fmi2True, 2, nullptr) == fmi2Error && sink.contains("categories is NULL"),
          "fmi2SetDebugLogging with categories = NULL and nCategories = 2: fmi2Error");
    check(fmu.Reset(c) == fmi2OK && fmu.EnterInitializationMode(c) == fmi2OK &&
              fmu.ExitInitializationMode(c) == fmi2OK,
          "initialized");
    fmi2FMUstate state = nullptr;
    check(fmu.GetFMUstate(c, nullptr) == fmi2Error, "fmi2GetFMUstate(NULL) returns fmi2Error");
    check(fmu.Reset(c) == fmi2OK && fmu.EnterInitializationMode(c) == fmi2OK &&
              fmu.ExitInitializationMode(c) == fmi2OK && fmu.GetFMUstate(c, &state) == fmi2OK,
          "fmi2GetFMUstate");
    std::size_t size = 0;
    check(fmu.SerializedFMUstateSize(c, state, nullptr) == fmi2Error,
          "fmi2SerializedFMUstateSize(size = NULL) returns fmi2Error");
    check(fmu.SetFMUstate(c, state) == fmi2OK && fmu.SerializedFMUstateSize(c, state, &size) == fmi2OK && size > 0,
          "fmi2SerializedFMUstateSize");
    std::vector<fmi2Byte> bytes(size + 8);
    check(fmu.SerializeFMUstate(c, state, bytes.data(), size - 1) == fmi2Error && sink.contains("does not match"),
          "fmi2SerializeFMUstate with a buffer one byte short: fmi2Error");
    check(fmu.SetFMUstate(c, state) == fmi2OK && fmu.SerializeFMUstate(c, state, bytes.data(), size) == fmi2OK,
          "fmi2SetFMUstate brings the instance back from the error state");
    fmi2FMUstate foreign = &value;  // not a state of this instance
    check(fmu.SetFMUstate(c, foreign) == fmi2Error && sink.contains("not a live state"),
          "fmi2SetFMUstate with a pointer the FMU never handed out: fmi2Error, no crash");
    check(fmu.SetFMUstate(c, state) == fmi2OK && fmu.FreeFMUstate(c, nullptr) == fmi2OK,
          "fmi2FreeFMUstate(NULL) is ignored");
    fmi2FMUstate copy = nullptr;
    check(fmu.DeSerializeFMUstate(c, bytes.data(), size, nullptr) == fmi2Error,
          "fmi2DeSerializeFMUstate(FMUstate = NULL) returns fmi2Error");
    check(fmu.SetFMUstate(c, state) == fmi2OK && fmu.DeSerializeFMUstate(c, nullptr, size, &copy) == fmi2Error,
          "fmi2DeSerializeFMUstate(serializedState = NULL) returns fmi2Error");
    check(fmu.SetFMUstate(c, state) == fmi2OK && fmu.DeSerializeFMUstate(c, bytes.data(), size + 8, &copy) ==
                                                     fmi2Error &&
              sink.contains("padded"),
          "fmi2DeSerializeFMUstate with 8 bytes too many: fmi2Error, 'padded'");
    fmi2FMUstate freed = state;
    check(fmu.SetFMUstate(c, state) == fmi2OK && fmu.FreeFMUstate(c, &state) == fmi2OK && state == nullptr,
          "fmi2FreeFMUstate sets the pointer to NULL");
    check(fmu.SetFMUstate(c, freed) == fmi2Error, "fmi2SetFMUstate with a freed state: fmi2Error, no crash");
    fmu.FreeInstance(c);
    fmu.FreeInstance(nullptr);
    check(true, "fmi2FreeInstance(NULL) is ignored");
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: %s SO_PATH threads N | cycles N | contract\n", argv[0]);
        return 2;
    }
    try {
        const FmuLibrary fmu(argv[1]);
        const std::string command = argv[2];
        const int n = argc > 3 ? std::atoi(argv[3]) : 8;
        if (command == "threads")
            run_threads(fmu, n);
        else if (command == "cycles")
            run_cycles(fmu, n);
        else if (command == "contract")
            run_contract(fmu);
        else {
            std::fprintf(stderr, "%s: unknown command %s\n", argv[0], command.c_str());
            return 2;
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: %s\n", argv[0], e.what());
        return 1;
    }
    return g_failures == 0 ? 0 : 1;
}
