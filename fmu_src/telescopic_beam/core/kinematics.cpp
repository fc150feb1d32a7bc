#include "hidden_symbols.h"
#include "kinematics.h"

namespace tb TB_HIDDEN {

namespace {

// docs/model.md#end-stops: a length within rounding of a stop has reached it. The
// trapezoid sums of many internal steps land a few ulps either side of the stop
// where the exact motion reaches it at a step's end; 1e-10 relative (1 nm on the
// paper's boom, far less than any internal step moves the beam) makes that
// step's verdict independent of rounding.
double stop_tolerance(const DriveLimits& lim) { return 1e-10 * lim.L2e_max; }

}  // namespace

double joint_position(const DriveLimits& lim, int j, double L2e) {
    double x = lim.L1;
    for (int s = 1; s < j; ++s) x += exposed_length(lim.offset, s, L2e);
    return x;
}

int mass_segment(const DriveLimits& lim, double x, double L2e) {
    double X = lim.L1;  // X_(s+1), the outer end of segment s
    for (int s = 0; s + 1 < lim.stages; ++s) {
        if (x <= X) return s;
        X += exposed_length(lim.offset, s + 1, L2e);
    }
    return lim.stages - 1;
}

DriveState initial_drive_state(double L2e0, double xP0, double vP_cmd, double vB_cmd, const DriveLimits& lim) {
    DriveState s;
    s.L2e = L2e0;
    s.x_P = xP0;
    s.v_B = vB_cmd;
    if ((L2e0 >= lim.L2e_max && vB_cmd > 0.0) || (L2e0 <= lim.L2e_min && vB_cmd < 0.0)) {
        s.v_B = 0.0;
        s.extension_stopped = true;
    }
    s.v_P = vP_cmd;
    if ((xP0 <= 0.0 && vP_cmd < 0.0) || (xP0 >= joint_position(lim, lim.stages, L2e0) && vP_cmd > 0.0)) {
        s.v_P = 0.0;
        s.mass_stopped = true;
    }
    s.v = ground_speed(mass_segment(lim, s.x_P, L2e0), s.v_P, s.v_B);
    return s;
}

DriveStep drive_step(const DriveState& now, double vP_cmd, double vB_cmd, double h, const DriveLimits& lim) {
    DriveStep st;
    DriveState& n = st.next;
    // Extension, trapezoid rule, clamped at the stops (a command away from a stop releases it).
    n.v_B = vB_cmd;
    n.L2e = now.L2e + 0.5 * h * (now.v_B + n.v_B);
    n.extension_stopped = false;
    const double tol = stop_tolerance(lim);
    if (n.L2e > lim.L2e_max + tol || (n.L2e >= lim.L2e_max - tol && n.v_B > 0.0)) {
        n.L2e = lim.L2e_max;
        n.v_B = 0.0;
        n.extension_stopped = true;
    } else if (n.L2e < lim.L2e_min - tol || (n.L2e <= lim.L2e_min + tol && n.v_B < 0.0)) {
        n.L2e = lim.L2e_min;
        n.v_B = 0.0;
        n.extension_stopped = true;
    }
    // The mass: predict with its current segment's speed; if the prediction
    // crosses a joint, with the next segment's. Steps are far shorter than a
    // segment, so one joint at most is crossed per step.
    n.v_P = vP_cmd;
    const int seg = mass_segment(lim, now.x_P, now.L2e);
    double v_new = ground_speed(seg, n.v_P, n.v_B);
    double x_new = now.x_P + 0.5 * h * (now.v + v_new);
    const int seg_new = mass_segment(lim, x_new, n.L2e);
    bool held = false;
    if (seg_new != seg) {
        const int other = seg_new > seg ? seg + 1 : seg - 1;
        const int joint = seg_new > seg ? seg + 1 : seg;  // X_joint lies between seg and other
        v_new = ground_speed(other, n.v_P, n.v_B);
        x_new = now.x_P + 0.5 * h * (now.v + v_new);
        if (mass_segment(lim, x_new, n.L2e) != other) {
            // Pushed against the joint from both sides: it rides with the
            // joint (at rest at L1), on the inner segment.
            x_new = joint_position(lim, joint, n.L2e);
            v_new = joint == 1 ? 0.0 : (joint - 1) * n.v_B;
            held = true;
        }
    }
    // Ends of the boom. A stop is hit only when the mass's own drive pushes
    // outwards; a mass riding at the tip (v_P = 0) is just kept on it.
    n.mass_stopped = false;
    const double tip = joint_position(lim, lim.stages, n.L2e);
    if (x_new <= 0.0 && n.v_P < 0.0) {
        n.v_P = 0.0;
        v_new = 0.0;
        n.mass_stopped = true;
    } else if (x_new >= tip && n.v_P > 0.0) {
        n.v_P = 0.0;
        v_new = (lim.stages - 1) * n.v_B;  // rides with the tip
        n.mass_stopped = true;
    }
    n.x_P = x_new < 0.0 ? 0.0 : (x_new > tip ? tip : x_new);
    n.v = v_new;
    st.a_B = (n.v_B - now.v_B) / h;
    st.a = (n.v - now.v) / h;
    st.a_P = (n.v_P - now.v_P) / h;
    const int seg_end = mass_segment(lim, n.x_P, n.L2e);
    st.crossed_joint = seg_end != seg;
    if (st.crossed_joint) {
        st.joint = seg_end > seg ? seg_end : seg;
        st.joint_step = seg_end > seg ? n.v_B : -n.v_B;
    }
    st.held_at_joint = held;
    st.extension_stop_hit = n.extension_stopped && !now.extension_stopped;
    st.mass_stop_hit = n.mass_stopped && !now.mass_stopped;
    return st;
}

}  // namespace tb
