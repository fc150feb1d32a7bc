// Parameters of the telescopic boom (docs/model.md#geometry, more stages:
// docs/model.md#more-stages-parameters) and the numerical options (sections
// 4-5). Defaults are the paper's XCMG QJS20A values, two stages.
#pragma once

#include <array>
#include <string>
#include <vector>
#include "hidden_symbols.h"
#include "kinematics.h"
#include "stepped_modes.h"
#include "xml_ranges.h"

namespace tb TB_HIDDEN {

enum class Formulation { consistent = 1, printed = 2 };  // docs/model.md#galerkin
enum class InitialState { static_equilibrium = 1, undeformed = 2 };
static_assert(int(Formulation::consistent) == xml_range::formulation_min &&
                  int(Formulation::printed) == xml_range::formulation_max,
              "formulation's values are the model description's");
static_assert(int(InitialState::static_equilibrium) == xml_range::initial_state_min &&
                  int(InitialState::undeformed) == xml_range::initial_state_max,
              "initial_state's values are the model description's");

// n_modes' range is the model description's (xml_ranges.h is generated from
// it); the modal arrays are sized by its maximum.
constexpr int kMinModes = xml_range::n_modes_min;
constexpr int kMaxModes = xml_range::n_modes_max;

static_assert(kMinStages == xml_range::n_stages_min && kMaxStages == xml_range::n_stages_max,
              "n_stages' range is the model description's");

// Stage 3 or 4: its length, section, start and least exposed length.
struct UpperStage {
    double L = 0.0, rhoA = 0.0, EI = 0.0;  // [m], [kg/m], [N m^2]
    double Le0 = 0.0, Le_min = 0.0;        // exposed length at the start, retraction stop [m]
};

struct Parameters {
    double L1 = 10.7;       // constant beam length [m]
    double L2 = 10.7;       // telescopic beam length [m]
    double rhoA1 = 85.0;    // [kg/m]
    double rhoA2 = 46.0;    // [kg/m]
    double EI1 = 3.5e7;     // [N m^2] (paper prints "35 MPa", see docs/model.md#geometry)
    double EI2 = 3.5e7;     // [N m^2]
    double m_P = 400.0;     // moving mass [kg]
    double g = 9.81;        // [m/s^2]
    double L_max = 20.0;    // limit of the total length L1 + L2e [m]
    double L2e_min = 0.5;   // retraction stop [m]
    double L2e0 = 8.3;      // initial exposed length [m] (tip at 19 m)
    double xP0 = 2.0;       // initial ground position of the mass [m]
    int n_modes = 9;        // with dt, chosen for the loads F_root, M_root (docs/model.md#defaults)
    double dt = 5e-4;       // internal Newmark step [s]
    double zeta = 0.0;      // modal damping ratio
    Formulation formulation = Formulation::consistent;
    InitialState initial_state = InitialState::static_equilibrium;
    bool tabulate = true;   // interpolate L2e-only quantities from a table built at start
    // docs/model.md#more-stages: 2 to 4 stages; those of stages that do not
    // exist are accepted and ignored. Defaults: the illustrative boom's stage 3
    // and a lighter stage 4, each at 0.5 m out.
    int n_stages = 2;
    std::array<UpperStage, kMaxStages - 2> upper{{{6.9, 35.0, 1.3e7, 0.5, 0.5}, {6.0, 25.0, 0.8e7, 0.5, 0.5}}};

    // Upper end of the extension: min(L2, L_max - L1) for two stages
    // (docs/model.md#kinematics); for more, the first limit of any stage
    // (docs/model.md#more-stages-kinematics).
    double L2e_max() const;
    // Lower end: L2e_min for two stages, for more the first limit of any stage.
    double L2e_lower() const;
};

// The exposed segments of the boom these parameters describe (stepped_modes.h):
// stage k's exposed length is L2e + (L_ke0 - L2e0). Stages that do not exist
// are left zero, so booms that differ only there share their tables.
BeamSegments beam_segments(const Parameters& p);
// The drives' geometry and L2e's range [L2e_lower, L2e_max].
DriveLimits drive_limits(const Parameters& p);

// One message per offending parameter, each naming the variable, its value and
// the allowed range. Empty when the set is physically admissible.
std::vector<std::string> parameter_errors(const Parameters& p);

}  // namespace tb
