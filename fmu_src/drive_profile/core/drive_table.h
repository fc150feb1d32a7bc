// A drive table: the boom's two drive speeds at up to kMaxPoints times, linear
// between them and held before the first and after the last, as the harness
// samples its drive tables.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "hidden_symbols.h"

namespace tb_drive TB_HIDDEN {

constexpr int kMaxPoints = 8;  // the XML's n_points max

struct DriveTable {
    int n_points = 1;
    std::array<double, kMaxPoints> time{}, v_P{}, v_B{};
};

// One message per time of the points in use that does not follow its predecessor.
std::vector<std::string> table_errors(const DriveTable& t);

// One column (t.v_P or t.v_B) at `time`.
double speed_at(const DriveTable& t, const std::array<double, kMaxPoints>& column, double time);

}  // namespace tb_drive
