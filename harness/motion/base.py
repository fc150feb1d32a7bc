"""The motion of the boom's base (the turret) as the three inputs of docs/model.md#base-coupling.

a_base [m/s2] is the root's acceleration along +u; omega_base [rad/s] and
alpha_base [rad/s2] are the pitch rate of the base and its derivative, positive
when the tip rises. Both solvers get the same samples at the same
communication points, like the drive velocities.

A signal here is the base's pitch angle theta(t) or heave acceleration given in
closed form, so that omega = theta' and alpha = theta'' are exactly consistent.
Every signal starts from rest (all three inputs 0 at t = 0): the initial state
of both solvers is then the static equilibrium under gravity alone, whatever
either of them does with a base already moving at t0.
"""

from dataclasses import dataclass
import math

import numpy as np

BASE_INPUTS = ("a_base", "omega_base", "alpha_base")
# The base's axial motion and pitch angle (docs/model.md#axial-load): no signal
# here moves them, so a run holds them at 0 when the FMU has them.
AXIAL_INPUTS = ("ax_base", "theta_base")


@dataclass(frozen=True)
class BaseState:
    """The base inputs at one time level."""
    a: float = 0.0       # a_base [m/s2]
    omega: float = 0.0   # omega_base [rad/s]
    alpha: float = 0.0   # alpha_base [rad/s2]
    ax: float = 0.0      # ax_base [m/s2] (docs/model.md#axial-load)
    theta: float = 0.0   # theta_base [rad], for gravity's axial component only


AT_REST = BaseState()


def _smoothstep(s):
    """10 s^3 - 15 s^4 + 6 s^5 on [0, 1] (0 and 1 outside) and its first two derivatives in s.

    Its first and second derivatives vanish at both ends, so an amplitude or a
    heave acceleration rising with it keeps alpha_base and a_base continuous:
    a jump in either would ring every mode, and the loads' first instants after
    it would depend on how many modes a solver carries and on dt, not on the
    boom (the root's shear force itself cannot jump)."""
    s = np.clip(s, 0.0, 1.0)
    return (10 * s ** 3 - 15 * s ** 4 + 6 * s ** 5, 30 * s ** 2 - 60 * s ** 3 + 30 * s ** 4,
            60 * s - 180 * s ** 2 + 120 * s ** 3)


@dataclass(frozen=True)
class PitchOscillation:
    """theta(t) = amplitude * E(t) * sin(2 pi f t), E rising from 0 to 1 over `rise` seconds
    (so theta, omega and alpha all start at 0, and alpha stays continuous)."""
    amplitude: float    # rad
    frequency: float    # Hz
    rise: float = 1.0   # s

    def sample(self, t):
        t = np.asarray(t, float)
        w = 2 * math.pi * self.frequency
        E, dE, ddE = _smoothstep(t / self.rise)
        dE, ddE = dE / self.rise, ddE / self.rise ** 2
        s, c = np.sin(w * t), np.cos(w * t)
        A = self.amplitude
        omega = A * (dE * s + E * w * c)
        alpha = A * (ddE * s + 2 * dE * w * c - E * w * w * s)
        return np.zeros_like(t), omega, alpha

    def describe(self):
        return (f"base pitch {math.degrees(self.amplitude):g} deg at {self.frequency:g} Hz "
                f"(amplitude rising over {self.rise:g} s)")


@dataclass(frozen=True)
class HeaveStep:
    """a_base steps from 0 to `acceleration` at t = `at`, rising over `rise` seconds (short
    against the boom's first period, long against the period of the highest mode a
    solver is asked to resolve: a step as a suspension delivers it) and then stays."""
    acceleration: float  # m/s2
    at: float            # s
    rise: float = 0.05   # s

    def sample(self, t):
        t = np.asarray(t, float)
        return self.acceleration * _smoothstep((t - self.at) / self.rise)[0], np.zeros_like(t), np.zeros_like(t)

    def describe(self):
        return (f"base heave acceleration step to {self.acceleration:g} m/s2 at t = {self.at:g} s "
                f"(rising over {self.rise * 1e3:g} ms)")


@dataclass(frozen=True)
class HeaveOscillation:
    """a_base(t) = amplitude * E(t) * sin(2 pi f t), E rising from 0 to 1 over `rise` seconds (so
    a_base starts at 0 and stays smooth): a vehicle's heave, as a chassis on its suspension
    delivers it. rise = 0: the full amplitude from t = 0 (E = 1); a_base still starts at 0 and
    is continuous, but its rate jumps there from 0 to 2 pi f * amplitude, which rings the
    higher modes."""
    amplitude: float    # m/s2
    frequency: float    # Hz
    rise: float = 0.3   # s

    def sample(self, t):
        t = np.asarray(t, float)
        E = _smoothstep(t / self.rise)[0] if self.rise > 0 else np.ones_like(t)
        return self.amplitude * E * np.sin(2 * math.pi * self.frequency * t), np.zeros_like(t), np.zeros_like(t)

    def describe(self):
        onset = f"amplitude rising over {self.rise:g} s" if self.rise > 0 else "full amplitude from t = 0"
        return f"base heave {self.amplitude:g} m/s2 at {self.frequency:g} Hz ({onset})"


def sample_base(signal, times):
    """(a_base, omega_base, alpha_base) arrays at `times`; zeros without a signal."""
    times = np.asarray(times, float)
    if signal is None:
        zero = np.zeros_like(times)
        return zero, zero.copy(), zero.copy()
    return tuple(np.asarray(v, float) * np.ones_like(times) for v in signal.sample(times))
