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

// docs/model.md#more-stages-parameters: the illustrative three-stage boom of
// docs/model.md#more-stages-figures, started at its 16 m configuration.
namespace tb {
namespace {

Parameters three_stage() {
    Parameters p;
    p.n_stages = 3;
    p.L1 = 7.5, p.L2 = 7.2, p.rhoA1 = 85.0, p.rhoA2 = 55.0, p.EI1 = 3.5e7, p.EI2 = 2.2e7;
    p.upper[0] = {6.9, 35.0, 1.3e7, 4.0, 0.5};
    p.L2e0 = 4.5;
    p.L2e_min = 0.5;
    p.xP0 = 2.0;
    return p;
}

TEST(Parameters, ThreeStagesHaveTheRangeOfTheirFirstLimits) {
    const Parameters p = three_stage();
    EXPECT_TRUE(parameter_errors(p).empty()) << first_error(p);
    // L3e = L2e - 0.5 reaches its 0.5 m stop at L2e = 1.0; the tip 7.5 + 2 L2e - 0.5 reaches 20 m at 6.5.
    EXPECT_DOUBLE_EQ(p.L2e_lower(), 1.0);
    EXPECT_DOUBLE_EQ(p.L2e_max(), 6.5);
    const BeamSegments b = beam_segments(p);
    EXPECT_EQ(b.stages, 3);
    EXPECT_DOUBLE_EQ(b.offset[0], -0.5);
    EXPECT_EQ(b.offset[1], 0.0);  // stage 4 does not exist: left zero
    EXPECT_DOUBLE_EQ(segment_start(b, 3, 4.5), 16.0);
    const DriveLimits lim = drive_limits(p);
    EXPECT_DOUBLE_EQ(joint_position(lim, 3, 4.5), 16.0);
    EXPECT_DOUBLE_EQ(lim.L2e_min, 1.0);
    // Two stages: the parameters of stages 3 and 4 are ignored.
    Parameters two;
    two.upper[0].L = -5.0;
    EXPECT_TRUE(parameter_errors(two).empty());
    EXPECT_EQ(beam_segments(two).rhoA_more[0], 0.0);
    EXPECT_DOUBLE_EQ(two.L2e_lower(), two.L2e_min);
}

TEST(Parameters, EachBadStageValueIsNamedWithItsRule) {
    struct Case { void (*set)(Parameters&); const char* says; };
    const Case cases[] = {
        {[](Parameters& p) { p.n_stages = 5; }, "n_stages = 5 is out of range [2, 4]"},
        {[](Parameters& p) { p.n_stages = 1; }, "n_stages = 1 is out of range [2, 4]"},
        {[](Parameters& p) { p.upper[0].EI = 0.0; }, "EI3 = 0 is out of range"},
        {[](Parameters& p) { p.upper[0].Le0 = 7.0; }, "L3e0 = 7 is out of range [L3e_min, L3] = [0.5, 6.9]"},
        {[](Parameters& p) { p.upper[0].Le0 = 0.4; }, "L3e0 = 0.4 is out of range [L3e_min, L3]"},
        {[](Parameters& p) { p.upper[0].Le_min = 0.0; }, "L3e_min = 0 is out of range"},
        // A 12 m stage 3 whose hidden part (12 - 4 = 8 m) does not fit in the 7.2 m stage 2.
        {[](Parameters& p) { p.upper[0].L = 12.0; }, "stage 3 would leave stage 2 (rule a_3 >= a_2)"},
        {[](Parameters& p) { p.L2e0 = 7.0, p.upper[0].Le0 = 6.5; }, "the start tip L1 + L2e0 + L3e0 = 21 is beyond L_max = 20"},
        {[](Parameters& p) { p.formulation = Formulation::printed; }, "formulation = 2 is not allowed with n_stages = 3"},
        {[](Parameters& p) { p.xP0 = 16.5; }, "xP0 = 16.5 is out of range [0, 16]"},
    };
    for (const Case& c : cases) {
        Parameters p = three_stage();
        c.set(p);
        const std::string e = first_error(p);
        EXPECT_NE(e.find(c.says), std::string::npos) << "got: " << e << "\nwanted: " << c.says;
    }
    // A fourth stage's rules, with its own names.
    Parameters p = three_stage();
    p.n_stages = 4;
    p.upper[1] = {6.0, 25.0, 0.8e7, 0.3, 0.5};
    EXPECT_NE(first_error(p).find("L4e0 = 0.3 is out of range [L4e_min, L4]"), std::string::npos) << first_error(p);
}

TEST(Parameters, TheModelRunsThreeAndFourStages) {
    // docs/model.md#more-stages-geometry: X_N = L1 + sum of the exposed lengths.
    Parameters p = three_stage();
    BeamModel three(p, DriveInputs{});
    const Outputs& o = three.outputs();
    EXPECT_DOUBLE_EQ(o.L3e, p.upper[0].Le0);
    EXPECT_EQ(o.L4e, 0.0);
    EXPECT_DOUBLE_EQ(o.L_tip, p.L1 + p.L2e0 + p.upper[0].Le0);
    p.n_stages = 4;
    p.upper[1] = {6.0, 25.0, 0.8e7, 1.0, 0.5};
    p.xP0 = p.L1 + p.L2e0 + p.upper[0].Le0 + 0.5;  // on stage 4
    BeamModel four(p, DriveInputs{});
    EXPECT_EQ(four.outputs().stage_P, 4);
    EXPECT_DOUBLE_EQ(four.outputs().L4e, 1.0);
    EXPECT_TRUE(std::isfinite(four.outputs().u_tip) && four.outputs().u_tip < 0.0);
}

}  // namespace
}  // namespace tb
