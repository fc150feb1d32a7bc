// The drive-profile FMU: the boom's drive speeds v_P, v_B as a table whose
// times and speeds are parameters, so that an SSP parameter set holds a run's
// drives and every SSP master (which runs FMUs, not signal tables) can play
// them (docs/vehicle.md#the-system-as-ssp). The values are the table's
// linear interpolation at the FMU's time with the ends held, the drives of
// docs/model.md#kinematics: what the harness samples at each communication
// point, so both feed the boom the same speeds at the same points.
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "drive_table.h"
#include "model_api.h"
#include "value_refs.h"

namespace tb_fmi TB_HIDDEN {

namespace {

using tb_drive::DriveTable;
using tb_drive::kMaxPoints;
using tb_drive::table_errors;

// time_i, v_P_i, v_B_i: value references 101 + 3 (i - 1), 102 + ..., 103 + ...
// (the XML's layout); nullptr for any other value reference.
double* table_entry(DriveTable& t, ValueRef vr) {
    if (vr < vr::time_1 || vr > vr::v_B_8) return nullptr;
    const unsigned k = vr - vr::time_1;
    std::array<double, kMaxPoints>* columns[] = {&t.time, &t.v_P, &t.v_B};
    return &(*columns[k % 3])[k / 3];
}

class DriveProfileModel final : public Model {
public:
    void set_real(ValueRef vr, double value) override {
        double* entry = table_entry(table_, vr);
        if (entry == nullptr) throw std::logic_error("set_real: no settable Real with value reference " + std::to_string(vr));
        *entry = value;
    }
    void set_integer(ValueRef vr, int value) override {
        if (vr != vr::n_points)
            throw std::logic_error("set_integer: no settable Integer with value reference " + std::to_string(vr));
        table_.n_points = value;  // within [1, kMaxPoints]: the wrapper checked the XML's range
    }
    void set_boolean(ValueRef vr, bool) override {
        throw std::logic_error("set_boolean: no Boolean with value reference " + std::to_string(vr));
    }
    double get_real(ValueRef vr) const override {
        if (vr == vr::v_P) return tb_drive::speed_at(table_, table_.v_P, time_);
        if (vr == vr::v_B) return tb_drive::speed_at(table_, table_.v_B, time_);
        const double* entry = table_entry(const_cast<DriveTable&>(table_), vr);
        if (entry == nullptr) throw std::logic_error("get_real: no Real with value reference " + std::to_string(vr));
        return *entry;
    }
    int get_integer(ValueRef vr) const override {
        if (vr != vr::n_points) throw std::logic_error("get_integer: no Integer with value reference " + std::to_string(vr));
        return table_.n_points;
    }
    bool get_boolean(ValueRef vr) const override {
        throw std::logic_error("get_boolean: no Boolean with value reference " + std::to_string(vr));
    }
    bool set_input_derivative(ValueRef, double) override { return false; }  // no inputs

    std::vector<std::string> prepare(double start_time) override {
        if (stepping_) return {};
        std::vector<std::string> errors = table_errors(table_);
        if (errors.empty()) time_ = start_time;
        return errors;
    }
    void start_stepping() override { stepping_ = true; }
    bool stepping() const override { return stepping_; }
    double time() const override { return time_; }
    // The master's point plus the step, never a running sum (the wrapper's clock rule).
    StepResult step(double t, double h, const Logger&, IntermediateHook*) override {
        time_ = t + h;
        return {};
    }

    void save(ByteWriter& w) const override {
        w.i32(table_.n_points);
        for (int i = 0; i < kMaxPoints; ++i) {
            w.f64(table_.time[i]);
            w.f64(table_.v_P[i]);
            w.f64(table_.v_B[i]);
        }
        w.boolean(stepping_);
        w.f64(time_);
    }
    std::string check(ByteReader& r, SteppingRequirement need) const override {
        DriveTable t;
        bool stepping = false;
        double time = 0.0;
        return parse(r, need, t, stepping, time);
    }
    std::string restore(ByteReader& r, SteppingRequirement need) override {
        DriveTable t;
        bool stepping = false;
        double time = 0.0;
        std::string error = parse(r, need, t, stepping, time);
        if (!error.empty()) return error;
        table_ = t;
        stepping_ = stepping;
        time_ = time;
        return "";
    }

private:
    static std::string parse(ByteReader& r, SteppingRequirement need, DriveTable& t, bool& stepping, double& time) {
        t.n_points = r.i32();
        for (int i = 0; i < kMaxPoints; ++i)
            for (double* x : {&t.time[i], &t.v_P[i], &t.v_B[i]}) {
                *x = r.f64();
                if (r.ok() && !std::isfinite(*x)) r.fail("a table entry is not finite");
            }
        const std::string machine = read_machine_part(r, need, stepping, time, "the time");
        if (!machine.empty()) return machine;
        if (t.n_points < 1 || t.n_points > kMaxPoints)
            return "n_points = " + std::to_string(t.n_points) + " is out of range [1, " + std::to_string(kMaxPoints) + "]";
        if (stepping && !table_errors(t).empty()) return "the state's table is not admissible: " + table_errors(t).front();
        if (r.remaining() != 0) return std::to_string(r.remaining()) + " unexpected bytes after the model state";
        return "";
    }

    DriveTable table_;
    bool stepping_ = false;
    double time_ = 0.0;
};

}  // namespace

std::unique_ptr<Model> make_model() { return std::make_unique<DriveProfileModel>(); }

}  // namespace tb_fmi
