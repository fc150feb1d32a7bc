// The telescopic boom under a moving mass, advanced in communication steps.
// Knows nothing of FMI: the wrapper maps value references onto this class.
#pragma once

#include <memory>
#include <string>

#include "axial_load.h"
#include "hidden_symbols.h"
#include "kinematics.h"
#include "modal_matrices.h"
#include "newmark.h"
#include "parameters.h"

namespace tb TB_HIDDEN {

// The inputs supplied by the master at a communication point: the drive
// velocities and the base's motion, with their optional time derivatives (FMI
// input derivatives of order 1). When has_derivatives is false a change of
// velocity is ramped linearly over the first internal step (docs/model.md#kinematics);
// the base's motion enters the load at the end of each internal step
// (implicit Newmark), so a change of it ramps over the first one as well.
struct DriveInputs {
    double v_P = 0.0;   // mass velocity relative to the beam it is on [m/s]
    double v_B = 0.0;   // extension velocity of the telescopic beam [m/s]
    double dv_P = 0.0;  // d v_P / dt [m/s^2]
    double dv_B = 0.0;  // d v_B / dt [m/s^2]
    BaseMotion base;    // a_base, omega_base, alpha_base (docs/model.md#base-coupling), ax_base, theta_base (#axial-load)
    BaseMotion dbase;   // their time derivatives
    bool has_derivatives = false;
};

// docs/model.md#outputs, #base-coupling and #axial-load.
struct Outputs {
    double u_tip = 0.0, v_tip = 0.0, a_tip = 0.0;
    double u_static = 0.0, u_dyn = 0.0, u_P = 0.0;
    double x_P = 0.0, L2e = 0.0, L_tip = 0.0, f1 = 0.0;
    // docs/model.md#more-stages: the exposed lengths of stages 3 and 4 (0 where
    // the stage does not exist) and the stage the mass is on (1: the constant beam).
    double L3e = 0.0, L4e = 0.0;
    int stage_P = 1;
    // Loads on the base by force summation: F_root along -u [N], M_root about
    // the root, tip-down positive [N m]; the rigid inertia about the root.
    double F_root = 0.0, M_root = 0.0;
    double m_boom = 0.0, S_root = 0.0, J_root = 0.0;
    // Rigid-body axial balances: the boom's axial force on the base along -x,
    // the drives' forces on the mass and on the telescopic beam along +x [N];
    // means over the interval since the outputs were last evaluated (the last
    // communication point or intermediate update), so that a master holding
    // them over its step passes on the right impulse (docs/model.md#axial-load).
    // Before the first step: the values at the start.
    double N_root = 0.0, F_drive_P = 0.0, F_drive_B = 0.0;
    bool on_telescopic = false;
    bool at_end_stop = false;
};

// Everything needed to continue a run bit for bit, made of the structs the
// core steps with: BeamModel's working state is one IntegratorState, so that
// state() is a copy of it and restore() an assignment (plain data, fixed
// layout apart from the three modal vectors of length n_modes).
struct IntegratorState {
    double time = 0.0;
    DriveState drive;         // L2e, x_P, the drive velocities applied at `time`, the end stops
    double a_B = 0.0;         // extension acceleration of the last internal step (for a_tip)
    double a = 0.0;           // ground acceleration of the mass of the last internal step (for the loads)
    double a_P = 0.0;         // slope of v_P over the last internal step (for the drive forces)
    BaseMotion base;          // the base's motion applied at `time`
    NewmarkState nm;          // the modal coordinates q, qd, qdd
    DriveInputs last_inputs;  // inputs the previous step was driven with
    AxialImpulse axial;       // since the outputs were last evaluated: N_root, F_drive_P, F_drive_B are its means
};

// The fields of DriveInputs, once, in the order of the FMU state's bytes:
// f(x, what) for each number and flag, `what` naming its group for a message.
template <class Inputs, class F>
void visit_input_fields(Inputs& in, F&& f) {
    const char* what = "an input or input derivative";
    for (auto* x : {&in.v_P, &in.v_B, &in.dv_P, &in.dv_B, &in.base.a, &in.base.omega, &in.base.alpha, &in.base.ax,
                    &in.base.theta, &in.dbase.a, &in.dbase.omega, &in.dbase.alpha, &in.dbase.ax, &in.dbase.theta})
        f(*x, what);
    f(in.has_derivatives, what);
}

// The fields of IntegratorState, once, in the order of the FMU state's bytes:
// f(x, what) for each number and flag, f(q, qd, qdd) for the modal
// coordinates. What is saved, loaded and checked for finiteness follows
// from this list.
template <class State, class F>
void visit_state_fields(State& s, F&& f) {
    const char* motion = "the time, a position, a velocity or an acceleration";
    for (auto* x : {&s.time, &s.drive.L2e, &s.drive.x_P, &s.drive.v_B, &s.drive.v_P, &s.drive.v, &s.a_B, &s.a,
                    &s.a_P, &s.base.a, &s.base.omega, &s.base.alpha, &s.base.ax, &s.base.theta})
        f(*x, motion);
    f(s.nm.q, s.nm.qd, s.nm.qdd);
    visit_input_fields(s.last_inputs, f);
    f(s.drive.extension_stopped, "an end stop's flag");
    f(s.drive.mass_stopped, "an end stop's flag");
    for (auto* x : {&s.axial.sum.N_root, &s.axial.sum.F_drive_P, &s.axial.sum.F_drive_B, &s.axial.span})
        f(*x, "an axial impulse or its interval");
}

struct StepReport {
    bool ok = true;               // false: the state became non-finite; outputs keep their last finite values
    bool end_stop_hit = false;    // a drive reached an end stop during this step (newly)
    // The mass crossed a joint X_j (1: x = L1) with the stages moving: the
    // step of its ground speed, m_P v_B along +x, is an impulse that
    // F_drive_P, F_drive_B and N_root leave out (docs/model.md#axial-load,
    // #more-stages-kinematics).
    bool joint_impulse_crossed = false;
    double joint_impulse = 0.0;   // [N s], of the last such crossing within the step
    int impulse_joint = 1;        // its joint j
    double impulse_time = 0.0;    // [s], the end of its internal step
    std::string message;          // what happened, for the log
};

// Around each internal step of BeamModel::advance (a co-simulation master's
// intermediate update). Before the internal step that ends at t, inputs_at may
// replace the inputs: the step ramps the drives to the velocities given, as it
// ramps to v + dv (t - t_c) with input derivatives, so a master that gives the
// profile's values at t feeds it as exactly as input derivatives do
// (docs/model.md#kinematics). After each internal step but the last, when
// wants_outputs(), outputs() are brought up to that time and step_finished
// is called.
class InputUpdate {
public:
    virtual ~InputUpdate() = default;
    virtual void inputs_at(double t, DriveInputs& inputs) = 0;
    virtual bool wants_outputs() const = 0;
    virtual void step_finished(double t) = 0;
};

class BeamModel {
public:
    // Throws std::invalid_argument with the messages of parameter_errors()
    // when the parameters are not admissible. Builds the basis (and the table
    // when p.tabulate) and sets the initial state of docs/model.md#time-integration.
    // initial_inputs are the drive velocities at start_time (the inputs set
    // before leaving initialization mode): the drives start at that speed, no
    // ramp from zero (docs/model.md#table-1: "drives already at speed").
    explicit BeamModel(const Parameters& p, const DriveInputs& initial_inputs = {},
                       double start_time = 0.0);
    ~BeamModel();
    BeamModel(const BeamModel&) = delete;
    BeamModel& operator=(const BeamModel&) = delete;

    // Advance from the current time by h > 0 with the given inputs. Covers h
    // with whole internal steps, the last one shortened; update, when given,
    // is asked for the inputs before each internal step and told of each
    // finished one but the last.
    StepReport advance(double h, const DriveInputs& inputs, InputUpdate* update = nullptr);
    // The same from t_from instead of time() (a co-simulation master's
    // communication point, equal to time() up to rounding): time() is
    // t_from + h afterwards. The internal steps and the inputs' ramps are
    // measured from t_from, so a run does not depend on its start time, even
    // where the time itself resolves a step only to 1e-3 (0.1 ms at 1.7e9 s).
    StepReport advance_from(double t_from, double h, const DriveInputs& inputs, InputUpdate* update = nullptr);

    // The deflection u(x) = U(x)^T q of the current modal state at n ground
    // positions 0 <= x <= L1 + L2e (docs/model.md#galerkin); the tip x = L1 + L2e
    // is evaluated as u_tip is, so it equals outputs().u_tip exactly.
    void deflection(std::size_t n, const double x[], double u[]);

    const Outputs& outputs() const;
    const Parameters& parameters() const;
    double time() const;

    IntegratorState state() const;
    // Restores a state taken from a model with the same parameters. Returns an
    // error message (empty on success); on error the model is unchanged.
    std::string restore(const IntegratorState& s);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace tb
