// Cost of the FMU's internal step and of its initialization, measured from a
// master that costs nothing: the FMU's shared library is loaded with dlopen and
// stepped with long communication steps, so nearly all the time timed is the
// model's own.
//
//   step_cost SO GUID RESOURCE_URI REPS T_END H SPEC...
//
// SPEC is TYPE:VR:VALUE with TYPE r (Real parameter), i (Integer parameter),
// b (Boolean parameter), u (Real input, set before initialization ends so the
// drives are at speed from t0), or o:VR (a Real output printed at the end).
// The value references come from the caller, who reads modelDescription.xml.
//
// One warm-up run (page faults, first dlopen'd code paths), then REPS runs,
// each printed as one line:
//   run K INIT_NS INIT_CPU_NS STEP_NS STEP_CPU_NS CALLS OUTPUT...
// INIT spans fmi2Instantiate to fmi2ExitInitializationMode (parameters set in
// between); STEP sums only the fmi2DoStep calls. *_NS is wall (monotonic)
// time, *_CPU_NS the process CPU time over the same spans: on a shared
// machine the CPU time is the less disturbed of the two. With
// STEP_COST_HOLD=1 in the environment a first instance of the same
// parameters is held alive over all runs: INIT is then a second instance's.
#include <dlfcn.h>
#include <time.h>

#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "fmi2Functions.h"

namespace {

struct Api {
    fmi2InstantiateTYPE* instantiate;
    fmi2FreeInstanceTYPE* free_instance;
    fmi2SetupExperimentTYPE* setup_experiment;
    fmi2EnterInitializationModeTYPE* enter_init;
    fmi2ExitInitializationModeTYPE* exit_init;
    fmi2TerminateTYPE* terminate;
    fmi2SetRealTYPE* set_real;
    fmi2SetIntegerTYPE* set_integer;
    fmi2SetBooleanTYPE* set_boolean;
    fmi2GetRealTYPE* get_real;
    fmi2DoStepTYPE* do_step;
};

template <typename F>
F* symbol(void* lib, const char* name) {
    void* p = dlsym(lib, name);
    if (p == nullptr) {
        std::fprintf(stderr, "step_cost: %s not exported by the FMU\n", name);
        std::exit(2);
    }
    return reinterpret_cast<F*>(p);
}

Api load(const char* so_path) {
    void* lib = dlopen(so_path, RTLD_NOW | RTLD_LOCAL);
    if (lib == nullptr) {
        std::fprintf(stderr, "step_cost: cannot load %s: %s\n", so_path, dlerror());
        std::exit(2);
    }
    return Api{symbol<fmi2InstantiateTYPE>(lib, "fmi2Instantiate"),
               symbol<fmi2FreeInstanceTYPE>(lib, "fmi2FreeInstance"),
               symbol<fmi2SetupExperimentTYPE>(lib, "fmi2SetupExperiment"),
               symbol<fmi2EnterInitializationModeTYPE>(lib, "fmi2EnterInitializationMode"),
               symbol<fmi2ExitInitializationModeTYPE>(lib, "fmi2ExitInitializationMode"),
               symbol<fmi2TerminateTYPE>(lib, "fmi2Terminate"),
               symbol<fmi2SetRealTYPE>(lib, "fmi2SetReal"),
               symbol<fmi2SetIntegerTYPE>(lib, "fmi2SetInteger"),
               symbol<fmi2SetBooleanTYPE>(lib, "fmi2SetBoolean"),
               symbol<fmi2GetRealTYPE>(lib, "fmi2GetReal"),
               symbol<fmi2DoStepTYPE>(lib, "fmi2DoStep")};
}

// Errors only: an end stop (an event, fmi2OK) or a warning is part of the run, not a failure.
void print_errors(fmi2ComponentEnvironment, fmi2String, fmi2Status status, fmi2String, fmi2String format, ...) {
    if (status < fmi2Error) return;
    va_list args;
    va_start(args, format);
    std::vfprintf(stderr, format, args);
    va_end(args);
    std::fputc('\n', stderr);
}

void* allocate(size_t n, size_t size) { return std::calloc(n, size); }

struct Spec {
    char type;
    fmi2ValueReference vr;
    double value;
};

std::vector<Spec> parse_specs(int argc, char** argv, int first) {
    std::vector<Spec> specs;
    for (int k = first; k < argc; ++k) {
        Spec s{};
        char type = 0;
        unsigned vr = 0;
        int used = std::sscanf(argv[k], "%c:%u:%lf", &type, &vr, &s.value);
        if (used < 2 || (type != 'o' && used != 3) || std::string("ribuo").find(type) == std::string::npos) {
            std::fprintf(stderr, "step_cost: bad spec '%s' (want TYPE:VR:VALUE, TYPE one of r i b u o)\n", argv[k]);
            std::exit(2);
        }
        s.type = type;
        s.vr = vr;
        specs.push_back(s);
    }
    return specs;
}

long long clock_ns(clockid_t clock) {
    timespec ts{};
    clock_gettime(clock, &ts);
    return static_cast<long long>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

long long now_ns() { return clock_ns(CLOCK_MONOTONIC); }
long long cpu_ns() { return clock_ns(CLOCK_PROCESS_CPUTIME_ID); }

void require(fmi2Status status, const char* call) {
    if (status > fmi2Warning) {
        std::fprintf(stderr, "step_cost: %s failed (status %d)\n", call, static_cast<int>(status));
        std::exit(3);
    }
}

struct RunTimes {
    long long init_ns;
    long long init_cpu_ns;
    long long step_ns;
    long long step_cpu_ns;
    int calls;
    std::vector<double> outputs;
};

const fmi2CallbackFunctions kCallbacks{print_errors, allocate, std::free, nullptr, nullptr};

// An instance through fmi2ExitInitializationMode with the specs' parameters and inputs.
fmi2Component initialized(const Api& api, const char* guid, const char* resources, const std::vector<Spec>& specs,
                          double t_end) {
    fmi2Component c = api.instantiate("bench", fmi2CoSimulation, guid, resources, &kCallbacks, fmi2False, fmi2False);
    if (c == nullptr) {
        std::fprintf(stderr, "step_cost: fmi2Instantiate failed\n");
        std::exit(3);
    }
    require(api.setup_experiment(c, fmi2False, 0.0, 0.0, fmi2True, t_end), "fmi2SetupExperiment");
    require(api.enter_init(c), "fmi2EnterInitializationMode");
    for (const Spec& s : specs) {
        if (s.type == 'r' || s.type == 'u') {
            require(api.set_real(c, &s.vr, 1, &s.value), "fmi2SetReal");
        } else if (s.type == 'i') {
            fmi2Integer v = static_cast<fmi2Integer>(s.value);
            require(api.set_integer(c, &s.vr, 1, &v), "fmi2SetInteger");
        } else if (s.type == 'b') {
            fmi2Boolean v = s.value != 0.0 ? fmi2True : fmi2False;
            require(api.set_boolean(c, &s.vr, 1, &v), "fmi2SetBoolean");
        }
    }
    require(api.exit_init(c), "fmi2ExitInitializationMode");
    return c;
}

RunTimes one_run(const Api& api, const char* guid, const char* resources, const std::vector<Spec>& specs,
                 double t_end, double h) {
    RunTimes r{};
    long long c0 = cpu_ns();
    long long t0 = now_ns();
    fmi2Component c = initialized(api, guid, resources, specs, t_end);
    r.init_ns = now_ns() - t0;
    r.init_cpu_ns = cpu_ns() - c0;

    // Communication points counted, not accumulated, so the last one lands on t_end.
    int n = static_cast<int>(t_end / h + 0.5);
    for (int k = 0; k < n; ++k) {
        double t = k * h;
        double step = (k + 1 == n) ? t_end - t : h;
        long long p0 = cpu_ns();
        long long s0 = now_ns();
        fmi2Status status = api.do_step(c, t, step, fmi2True);
        r.step_ns += now_ns() - s0;
        r.step_cpu_ns += cpu_ns() - p0;
        require(status, "fmi2DoStep");
        ++r.calls;
    }
    for (const Spec& s : specs) {
        if (s.type != 'o') continue;
        double v = 0.0;
        require(api.get_real(c, &s.vr, 1, &v), "fmi2GetReal");
        r.outputs.push_back(v);
    }
    api.terminate(c);
    api.free_instance(c);
    return r;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 7) {
        std::fprintf(stderr, "usage: step_cost SO GUID RESOURCE_URI REPS T_END H SPEC...\n");
        return 2;
    }
    Api api = load(argv[1]);
    int reps = std::atoi(argv[4]);
    double t_end = std::atof(argv[5]);
    double h = std::atof(argv[6]);
    if (reps < 1 || !(t_end > 0.0) || !(h > 0.0)) {
        std::fprintf(stderr, "step_cost: REPS must be >= 1, T_END and H > 0\n");
        return 2;
    }
    std::vector<Spec> specs = parse_specs(argc, argv, 7);
    // STEP_COST_HOLD=1: a first instance of the same parameters stays alive
    // through all runs, so that each run's instance is a second instance
    // (docs/performance.md#one-table-per-geometry).
    const char* hold_env = std::getenv("STEP_COST_HOLD");
    fmi2Component held = (hold_env && *hold_env == '1') ? initialized(api, argv[2], argv[3], specs, t_end) : nullptr;
    one_run(api, argv[2], argv[3], specs, t_end, h);  // warm-up, not reported
    for (int k = 0; k < reps; ++k) {
        RunTimes r = one_run(api, argv[2], argv[3], specs, t_end, h);
        std::printf("run %d %lld %lld %lld %lld %d", k, r.init_ns, r.init_cpu_ns, r.step_ns, r.step_cpu_ns, r.calls);
        for (double v : r.outputs) std::printf(" %.12g", v);
        std::printf("\n");
    }
    if (held != nullptr) {
        api.terminate(held);
        api.free_instance(held);
    }
    return 0;
}
