#include "hidden_symbols.h"
#include "drive_table.h"

namespace tb_drive TB_HIDDEN {

std::vector<std::string> table_errors(const DriveTable& t) {
    std::vector<std::string> errors;
    for (int i = 1; i < t.n_points; ++i)
        if (!(t.time[i] > t.time[i - 1]))
            errors.push_back("time_" + std::to_string(i + 1) + " = " + std::to_string(t.time[i]) +
                             " s is not after time_" + std::to_string(i) + " = " + std::to_string(t.time[i - 1]) +
                             " s: the times of the n_points = " + std::to_string(t.n_points) +
                             " points in use must increase");
    return errors;
}

double speed_at(const DriveTable& t, const std::array<double, kMaxPoints>& column, double time) {
    if (time <= t.time[0]) return column[0];
    for (int i = 1; i < t.n_points; ++i) {
        if (time <= t.time[i]) {
            const double s = (time - t.time[i - 1]) / (t.time[i] - t.time[i - 1]);
            return column[i - 1] + s * (column[i] - column[i - 1]);
        }
    }
    return column[t.n_points - 1];
}

}  // namespace tb_drive
