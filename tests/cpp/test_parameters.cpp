// Bad parameters get a message naming the variable, its value and the range.
#include <gtest/gtest.h>

#include <stdexcept>

#include "beam_model.h"

namespace tb {
namespace {

std::string first_error(const Parameters& p) {
    const std::vector<std::string> e = parameter_errors(p);
    return e.empty() ? "" : e.front();
}

TEST(Parameters, DefaultsAreAdmissible) {
    EXPECT_TRUE(parameter_errors(Parameters{}).empty());
    EXPECT_DOUBLE_EQ(Parameters{}.L2e_max(), 9.3);
}

TEST(Parameters, EachBadValueIsNamed) {
    struct Case { void (*set)(Parameters&); const char* name; };
    const Case cases[] = {
        {[](Parameters& p) { p.L1 = -1.0; }, "L1 = -1"},
        {[](Parameters& p) { p.L2 = 0.0; }, "L2 = 0"},
        {[](Parameters& p) { p.rhoA1 = 0.0; }, "rhoA1 = 0"},
        {[](Parameters& p) { p.rhoA2 = -3.0; }, "rhoA2 = -3"},
        {[](Parameters& p) { p.EI1 = 0.0; }, "EI1 = 0"},
        {[](Parameters& p) { p.EI2 = -1.0; }, "EI2 = -1"},
        {[](Parameters& p) { p.dt = 0.0; }, "dt = 0"},
        {[](Parameters& p) { p.n_modes = 0; }, "n_modes = 0"},
        {[](Parameters& p) { p.n_modes = 17; }, "n_modes = 17"},
        {[](Parameters& p) { p.L2e0 = 9.5; }, "L2e0 = 9.5"},
        {[](Parameters& p) { p.xP0 = 19.5; }, "xP0 = 19.5"},
        {[](Parameters& p) { p.xP0 = -0.1; }, "xP0 = -0.1"},
        {[](Parameters& p) { p.L2 = 12.0; }, "L2e_min = 0.5"},  // a = L1 - L2 + L2e < 0 at L2e_min
        {[](Parameters& p) { p.formulation = static_cast<Formulation>(3); }, "formulation = 3"},
        {[](Parameters& p) { p.rhoA2 = 2e-314; }, "rhoA2 = "},  // subnormal: found by fuzzing
        {[](Parameters& p) { p.EI1 = 1e20; }, "EI1 = 1e+20"},
        // Wavenumbers 1e8 apart made the root search hang (found by fuzzing).
        {[](Parameters& p) { p.EI2 = 1e-2; }, "wavenumber ratio"},
    };
    for (const Case& c : cases) {
        Parameters p;
        c.set(p);
        const std::string e = first_error(p);
        EXPECT_NE(e.find(c.name), std::string::npos) << "got: " << e;
        EXPECT_NE(e.find("range"), std::string::npos) << "got: " << e;
        EXPECT_THROW(BeamModel{p}, std::invalid_argument);
    }
}

}  // namespace
}  // namespace tb
