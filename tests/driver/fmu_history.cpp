// The same fmi2 calls on any platform's binary, written as one CSV history, so
// that two binaries (linux64 natively, win64 under Wine) can be compared row
// by row. Built for the host and, with the MinGW-w64 toolchain, for win64.
//
//   fmu_history BINARY OUT_CSV STOP STEP
//
// Runs, each from t = 0 with communication step STEP:
//   default     the start values, until STOP (the default experiment)
//   moving      MOCB-PFM-2 of Table 1 (tip at 19 m, mass from 2 m, v_P = 1.5 m/s,
//               v_B = 0.5 m/s), until STOP: the extension reaches its stop at 2 s
//   continued   the moving run to STOP / 2, its state saved with fmi2GetFMUstate
//               and serialized, then on to STOP
//   restored    a second instance given that serialized state
//               (fmi2DeSerializeFMUstate, fmi2SetFMUstate), from STOP / 2 to STOP
// Every call must return fmi2OK, and restored must equal continued bit for bit;
// otherwise the program says which call failed and exits with 1.
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "fmu_library.h"
#include "value_refs.h"

namespace {

using driver::FmuLibrary;
namespace vr = tb_fmi::vr;

void print_message(fmi2ComponentEnvironment, fmi2String instance, fmi2Status status, fmi2String category,
                   fmi2String format, ...) {
    char text[4096];
    va_list args;
    va_start(args, format);
    std::vsnprintf(text, sizeof text, format, args);
    va_end(args);
    std::fprintf(stderr, "[%s %d %s] %s\n", instance, static_cast<int>(status), category, text);
}

void require(fmi2Status status, const std::string& call) {
    if (status != fmi2OK) throw std::runtime_error(call + " returned status " + std::to_string(status));
}

const fmi2ValueReference kRealOutputs[] = {vr::u_tip, vr::v_tip, vr::a_tip, vr::u_P, vr::x_P, vr::L2e};
constexpr int kNumRealOutputs = sizeof kRealOutputs / sizeof kRealOutputs[0];
constexpr const char* kHeader = "run,time,u_tip,v_tip,a_tip,u_P,x_P,L2e,at_end_stop";

struct Row {
    double time;
    double real[kNumRealOutputs];
    fmi2Boolean at_end_stop;
};

class Run {
public:
    Run(const FmuLibrary& fmu, const char* name) : fmu_(fmu) {
        callbacks_.logger = print_message;
        c_ = fmu.Instantiate(name, fmi2CoSimulation, tb_fmi::kGuid, "file:///TelescopicBeam/resources", &callbacks_,
                             fmi2False, fmi2False);
        if (c_ == nullptr) throw std::runtime_error("fmi2Instantiate returned NULL");
    }
    ~Run() { fmu_.FreeInstance(c_); }
    Run(const Run&) = delete;
    Run& operator=(const Run&) = delete;

    // Table 1's tip position L1 + L2e, start of the mass, and drive speeds.
    void initialize(bool moving) {
        require(fmu_.SetupExperiment(c_, fmi2False, 0.0, 0.0, fmi2False, 0.0), "fmi2SetupExperiment");
        require(fmu_.EnterInitializationMode(c_), "fmi2EnterInitializationMode");
        if (moving) {
            const fmi2ValueReference refs[] = {vr::L2e0, vr::xP0, vr::v_P, vr::v_B};
            const fmi2Real values[] = {19.0 - 10.7, 2.0, 1.5, 0.5};
            require(fmu_.SetReal(c_, refs, 4, values), "fmi2SetReal");
        }
        require(fmu_.ExitInitializationMode(c_), "fmi2ExitInitializationMode");
    }

    // Steps from t0 to t1 and returns the outputs after every step.
    std::vector<Row> steps(double t0, double t1, double h) {
        std::vector<Row> rows;
        const long n = static_cast<long>((t1 - t0) / h + 0.5);
        for (long k = 0; k < n; ++k) {
            const double t = t0 + k * h;
            require(fmu_.DoStep(c_, t, h, fmi2True), "fmi2DoStep at t = " + std::to_string(t));
            Row row{t + h, {}, fmi2False};
            require(fmu_.GetReal(c_, kRealOutputs, kNumRealOutputs, row.real), "fmi2GetReal");
            const fmi2ValueReference stop_vr[] = {vr::at_end_stop};
            require(fmu_.GetBoolean(c_, stop_vr, 1, &row.at_end_stop), "fmi2GetBoolean");
            rows.push_back(row);
        }
        return rows;
    }

    std::vector<char> serialized_state() {
        fmi2FMUstate state = nullptr;
        require(fmu_.GetFMUstate(c_, &state), "fmi2GetFMUstate");
        size_t size = 0;
        require(fmu_.SerializedFMUstateSize(c_, state, &size), "fmi2SerializedFMUstateSize");
        std::vector<char> bytes(size);
        require(fmu_.SerializeFMUstate(c_, state, bytes.data(), size), "fmi2SerializeFMUstate");
        require(fmu_.FreeFMUstate(c_, &state), "fmi2FreeFMUstate");
        return bytes;
    }

    void restore(const std::vector<char>& bytes) {
        fmi2FMUstate state = nullptr;
        require(fmu_.DeSerializeFMUstate(c_, bytes.data(), bytes.size(), &state), "fmi2DeSerializeFMUstate");
        require(fmu_.SetFMUstate(c_, state), "fmi2SetFMUstate");
        require(fmu_.FreeFMUstate(c_, &state), "fmi2FreeFMUstate");
    }

private:
    const FmuLibrary& fmu_;
    fmi2CallbackFunctions callbacks_{};
    fmi2Component c_ = nullptr;
};

void write_rows(std::FILE* out, const char* run, const std::vector<Row>& rows) {
    for (const Row& r : rows) {
        std::fprintf(out, "%s,%.17g", run, r.time);
        for (double x : r.real) std::fprintf(out, ",%.17g", x);
        std::fprintf(out, ",%d\n", r.at_end_stop ? 1 : 0);
    }
}

bool same_bits(const std::vector<Row>& a, const std::vector<Row>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (std::memcmp(&a[i].time, &b[i].time, sizeof(double)) != 0 ||
            std::memcmp(a[i].real, b[i].real, sizeof a[i].real) != 0 || a[i].at_end_stop != b[i].at_end_stop)
            return false;
    return true;
}

void write_history(const FmuLibrary& fmu, std::FILE* out, double stop, double h) {
    std::fprintf(out, "%s\n", kHeader);
    {
        Run run(fmu, "default");
        run.initialize(false);
        write_rows(out, "default", run.steps(0.0, stop, h));
    }
    {
        Run run(fmu, "moving");
        run.initialize(true);
        write_rows(out, "moving", run.steps(0.0, stop, h));
    }
    // An even number of steps to the save point, so both halves end on the grid.
    const double t_save = static_cast<long>(stop / h / 2.0 + 0.5) * h;
    std::vector<char> saved;
    std::vector<Row> continued;
    {
        Run run(fmu, "continued");
        run.initialize(true);
        run.steps(0.0, t_save, h);
        saved = run.serialized_state();
        continued = run.steps(t_save, stop, h);
    }
    Run restored_run(fmu, "restored");
    restored_run.initialize(false);
    restored_run.restore(saved);
    const std::vector<Row> restored = restored_run.steps(t_save, stop, h);
    write_rows(out, "continued", continued);
    write_rows(out, "restored", restored);
    if (!same_bits(continued, restored))
        throw std::runtime_error("the run restored from the serialized state differs from the one that went on");
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 5) {
        std::fprintf(stderr, "usage: fmu_history BINARY OUT_CSV STOP STEP\n");
        return 2;
    }
    const double stop = std::atof(argv[3]);
    const double h = std::atof(argv[4]);
    if (!(stop > 0.0 && h > 0.0 && h <= stop)) {
        std::fprintf(stderr, "fmu_history: STOP = %s and STEP = %s must be > 0 with STEP <= STOP\n", argv[3], argv[4]);
        return 2;
    }
    const std::string tmp = std::string(argv[2]) + ".tmp";
    try {
        FmuLibrary fmu(argv[1]);
        std::FILE* out = std::fopen(tmp.c_str(), "w");
        if (out == nullptr) throw std::runtime_error("cannot write " + tmp);
        try {
            write_history(fmu, out, stop, h);
        } catch (...) {
            std::fclose(out);
            std::remove(tmp.c_str());
            throw;
        }
        if (std::fclose(out) != 0) throw std::runtime_error("cannot write " + tmp);
        std::remove(argv[2]);  // rename does not replace a file on Windows
        if (std::rename(tmp.c_str(), argv[2]) != 0) throw std::runtime_error(std::string("cannot write ") + argv[2]);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "fmu_history: %s\n", e.what());
        return 1;
    }
    return 0;
}
