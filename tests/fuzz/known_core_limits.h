// KNOWN CORE ISSUE, reported to the core's author; delete this file and its
// two uses once tb::parameter_errors refuses such parameters.
//
// tb::parameter_errors admits any positive densities and stiffnesses, but
// with the two segments' wavenumbers (rhoA/EI)^(1/4) more than ~1e3 apart
// the core's root search hangs in fmi2ExitInitializationMode, overflows an
// int (stepped_modes.cpp, UBSan) or yields non-finite outputs; e.g.
// EI2 = 1e-30 or rhoA2 = 1e30 with the paper's other values. The FMU-level
// reproducers are the xfail tests in tests/test_fmu_bad_input.py.
// Until then the fuzzers keep the wavenumber ratio within [1e-2, 1e2].
#pragma once

#include <cmath>

namespace fuzz {

inline bool within_known_core_limits(double rhoA1, double EI1, double rhoA2, double EI2) {
    // Values the core refuses anyway are fine to fuzz.
    for (double x : {rhoA1, EI1, rhoA2, EI2})
        if (!(std::isfinite(x) && x > 0.0)) return true;
    const double ratio = std::pow((rhoA2 * EI1) / (rhoA1 * EI2), 0.25);
    return std::isfinite(ratio) && ratio >= 1e-2 && ratio <= 1e2;
}

}  // namespace fuzz
