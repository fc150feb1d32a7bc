// A model with no physics behind the shared FMI wrapper: it keeps only the
// time, as the Model interface says (time() is the master's point plus the
// step after every step), so that tens of millions of communication steps
// through fmi2DoStep or fmi3DoStep cost seconds. Every variable reads 0.
#include <memory>
#include <string>
#include <vector>

#include "model_api.h"

namespace tb_fmi {

namespace {

class NullModel final : public Model {
public:
    void set_real(ValueRef, double) override {}
    void set_integer(ValueRef, int) override {}
    void set_boolean(ValueRef, bool) override {}
    double get_real(ValueRef) const override { return 0.0; }
    int get_integer(ValueRef) const override { return 0; }
    bool get_boolean(ValueRef) const override { return false; }
    bool set_input_derivative(ValueRef, double) override { return true; }
    void set_uint64(ValueRef, std::uint64_t) override {}
    std::uint64_t get_uint64(ValueRef) const override { return 0; }
    void get_real_array(ValueRef, double* out, std::size_t n) const override {
        for (std::size_t i = 0; i < n; ++i) out[i] = 0.0;
    }

    std::vector<std::string> prepare(double start_time) override {
        time_ = start_time;
        return {};
    }
    void start_stepping() override { stepping_ = true; }
    bool stepping() const override { return stepping_; }
    double time() const override { return time_; }
    StepResult step(double t, double h, const Logger&, IntermediateHook*) override {
        time_ = t + h;
        return {};
    }

    void save(ByteWriter& w) const override {
        w.boolean(stepping_);
        w.f64(time_);
    }
    std::string check(ByteReader& r, SteppingRequirement) const override {
        r.boolean();
        r.f64();
        return r.ok() ? "" : r.error();
    }
    std::string restore(ByteReader& r, SteppingRequirement) override {
        const bool stepping = r.boolean();
        const double t = r.f64();
        if (!r.ok()) return r.error();
        stepping_ = stepping;
        time_ = t;
        return "";
    }

private:
    bool stepping_ = false;
    double time_ = 0.0;
};

}  // namespace

std::unique_ptr<Model> make_model() { return std::make_unique<NullModel>(); }

}  // namespace tb_fmi
