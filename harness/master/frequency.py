"""The boom's first natural frequency at a configuration, read from the FMU.

The FMU reports f1 (docs/model.md#outputs: lowest natural frequency of the current
configuration with m_e and m_P) as an output; after initialization it is that
of the initial configuration L2e0, xP0. A FrequencyLookup keeps one instance,
resets it between look-ups and remembers every configuration it was asked
for (to 0.1 mm), since a profile asks for the same ends several times.
"""

import contextlib

from harness.errors import HarnessError
from harness.master.profile_master import instantiate, release
from harness.motion.geometry import configuration_parameters, tip_position

# Configurations closer than this share a look-up: f1 changes by less than
# 1e-5 Hz per 0.1 mm of the mass or the beam.
POSITION_GRID = 1e-4  # m


class FrequencyLookup:
    """frequency_at(L2e, x_P) -> f1 [Hz] for one set of FMU parameters."""

    def __init__(self, fmu, overrides=None):
        self.fmu = fmu
        self.overrides = dict(overrides or {})
        self.parameters = {**fmu.defaults, **self.overrides}   # the boom: its stages' offsets L_ke0 - L2e0
        self.cache = {}
        self.instance = None
        self.messages = []

    def __call__(self, L2e, x_P):
        key = (round(L2e / POSITION_GRID), round(x_P / POSITION_GRID))
        if key not in self.cache:
            self.cache[key] = self._read(key[0] * POSITION_GRID, key[1] * POSITION_GRID)
        return self.cache[key]

    def _read(self, L2e, x_P):
        self.messages.clear()
        try:
            return self._initialize_and_read(L2e, x_P)
        except Exception as exc:
            self.close()
            errors = [m for s, m in self.messages if s >= 3]
            detail = errors[-1] if errors else str(exc)
            raise HarnessError(f"FMU cannot give f1 at L2e = {L2e:g} m, x_P = {x_P:g} m: {detail}") from None

    def _initialize_and_read(self, L2e, x_P):
        md = self.fmu.model_description
        if self.instance is None:
            self.instance = instantiate(self.fmu.unzipdir, md, self.messages)
        else:
            self.instance.reset()
        session = self.instance
        values = dict(self.overrides)
        # the configuration L2e of the synchronous path: with more stages every L_ke0 follows
        values.update(configuration_parameters(self.parameters, L2e))
        # a mass at the tip stays on it: the 0.1 mm grid's rounding (and the sum of the exposed
        # lengths, with more stages) can put it a last bit beyond, which the FMU refuses
        values["xP0"] = min(x_P, tip_position(self.parameters, L2e))
        session.set(**values)  # parameters: before initialization
        session.enter_initialization(start=0.0)
        session.exit_initialization()
        f1 = session.real("f1")
        session.terminate()
        return float(f1)

    def close(self):
        if self.instance is not None:
            with contextlib.suppress(Exception):
                release(self.instance)
            self.instance = None


class FrequencyMap:
    """f1 over the configurations a rest-to-rest motion passes through,
    interpolated from a grid of FMU look-ups. The coordinates are L2e and the
    mass's place on its own beam: x_P on the constant beam, x_P - L2e on the
    telescopic beam (`telescopic`), x_P - (k - 1) L2e on stage k (`carried` = k - 1),
    so that each is moved by one drive alone;
    each drive moves one way, so the motion stays inside the box of its start
    and end. A cubic spline through `points` values per moving coordinate;
    f1 is smooth there (the mode changes with the mass's place and the exposed
    length), and a test holds the spline against direct look-ups."""

    def __init__(self, lookup, L2e_range, xP_range, telescopic=False, points=5, carried=None):
        from scipy.interpolate import CubicSpline, RectBivariateSpline
        self.lookup = lookup
        self.carried = int(telescopic) if carried is None else int(carried)
        L2e = _axis(L2e_range, points)
        xP = _axis(xP_range, points)  # x_P, or x_P - (k - 1) L2e on stage k
        values = [[lookup(a, b + self.carried * a if self.carried else b) for b in xP] for a in L2e]
        self.L2e, self.xP = L2e, xP
        if len(L2e) > 1 and len(xP) > 1:
            spline = RectBivariateSpline(L2e, xP, values, kx=3, ky=3)
            self._f = lambda a, b: float(spline(a, b)[0, 0])
        elif len(L2e) > 1:
            spline = CubicSpline(L2e, [row[0] for row in values])
            self._f = lambda a, b: float(spline(a))
        elif len(xP) > 1:
            spline = CubicSpline(xP, values[0])
            self._f = lambda a, b: float(spline(b))
        else:
            f = values[0][0]
            self._f = lambda a, b: f

    def __call__(self, L2e, x_P):
        r = x_P - self.carried * L2e if self.carried else x_P
        return self._f(min(max(L2e, self.L2e[0]), self.L2e[-1]), min(max(r, self.xP[0]), self.xP[-1]))

    def corners(self):
        """f1 at the corners of the box."""
        return [self._f(a, b) for a in (self.L2e[0], self.L2e[-1]) for b in (self.xP[0], self.xP[-1])]


def travel_map(lookup, travel):
    """The FrequencyMap of a rest-to-rest Travel (harness.motion.rest_to_rest): the box of its
    start and end configurations, the mass's place on its own stage."""
    L2e0, L2e1 = travel.L2e0, travel.L2e0 + travel.D_B
    c = travel.carried
    x1 = travel.start + travel.D_P + c * travel.D_B
    own = (travel.start - c * L2e0, x1 - c * L2e1) if c else (travel.start, x1)
    return FrequencyMap(lookup, (L2e0, L2e1), own, carried=c)


def _axis(bounds, points):
    lo, hi = min(bounds), max(bounds)
    if hi - lo < POSITION_GRID:
        return [lo]
    return [lo + (hi - lo) * k / (points - 1) for k in range(points)]
