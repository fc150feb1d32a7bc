// Eigen's dense module for the core. GCC 12 at -O3 reports
// -Wmaybe-uninitialized inside Eigen 3.4's product kernels (a false positive:
// the result it names is written before it is read). The project's own build
// includes Eigen as a system header, which hides it; a build from the FMU's
// sources/ (FMPy's, with sources/ a plain include path and --all-warnings
// adding -Wall -Wextra -Wpedantic) sees Eigen's headers as ours, so the
// warning is switched off around them here, and only there.
#pragma once

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <Eigen/Dense>

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
