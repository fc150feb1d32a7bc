// The truck of docs/vehicle.md: a rigid chassis in heave and roll on a spring
// and a damper each side, the boom's root at (turret_offset, turret_height)
// from its centre of mass.
#pragma once

#include <string>
#include <vector>

#include "hidden_symbols.h"

namespace truck TB_HIDDEN {

struct ChassisParameters {
    double mass = 0.0;           // everything but the boom [kg]
    double roll_inertia = 0.0;   // about the centre of mass [kg m2]
    double half_track = 0.0;     // b: the suspension at y = -b (far side) and +b (boom side) [m]
    double spring = 0.0;         // k, each side [N/m]
    double damper = 0.0;         // c, each side [N s/m]
    double turret_height = 0.0;  // h: the root above the centre of mass [m]
    double turret_offset = 0.0;  // e: the root from the centre of mass towards the boom side [m]
    double g = 0.0;              // [m/s2]
    // The harness's rigid-on-chassis coupling: the chassis's mass matrix holds
    // the boom's rigid inertia and the boom's loads are taken less it.
    bool boom_inertia_on_chassis = false;
    // Where the loads of the start equilibrium come from (docs/vehicle.md#the-start):
    // kStartFromInputs, the inputs at the end of initialization (a master that
    // sets the boom's loads there); kStartFromParameters, the three start_*
    // values (a master that leaves the connections at 0 until the first step).
    int start_loads = 0;
    double start_F_root = 0.0;  // [N]
    double start_M_root = 0.0;  // [N m]
    double start_m_boom = 0.0;  // [kg]
};

constexpr int kStartFromInputs = 0;
constexpr int kStartFromParameters = 1;

// What the chassis takes from the boom FMU at a communication point.
struct BoomLoads {
    double F_root = 0.0;  // along the boom's -u [N]
    double M_root = 0.0;  // tip-down, towards -phi [N m]
    double m_boom = 0.0;  // [kg]
    double S_root = 0.0;  // [kg m], only with boom_inertia_on_chassis
    double J_root = 0.0;  // [kg m2], only with boom_inertia_on_chassis
    double N_root = 0.0;  // the boom's axial force on the turret, along the boom's -x (the chassis's -y) [N]
};

// One message per parameter the model cannot take (not finite, or a mass,
// inertia, track or stiffness not positive), naming it, its value and the range.
std::vector<std::string> parameter_errors(const ChassisParameters& p);

// Why the chassis has no static equilibrium under this boom, or "": the boom's
// axial weight on the turret height softens the roll, 2 k b^2 - h m_boom g > 0.
std::string load_problem(const ChassisParameters& p, const BoomLoads& loads);

}  // namespace truck
