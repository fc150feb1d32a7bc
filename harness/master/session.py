"""One FMU instance through fmpy, for FMI 2.0 and FMI 3.0 alike: instantiate
(with every log message kept), set values by name whatever their type, enter
and leave initialization, step, free. The harness's masters, the vehicle's
co-simulation and the tests' slave factories all make their instances here.

    session = FmuSession(unzipdir, model_description, name="boom")
    session.initialize(start=0.0, m_P=300.0, v_P=1.5)     # or enter_initialization() ... exit_initialization()
    session.step(0.0, 0.01)
    session.real("u_tip")
    session.free()

`session.fmu` is fmpy's FMU2Slave or FMU3Slave, for the calls this type does
not wrap (states, input derivatives, raw value-reference access).
"""

from harness.errors import HarnessError
from harness.master import fmi2_log

# The setter of each type, FMI 2.0 and FMI 3.0 (fmpy's model description gives Enumerations as such).
_SETTERS = {"Real": "setReal", "Integer": "setInteger", "Enumeration": "setInteger", "Boolean": "setBoolean",
            "Float64": "setFloat64", "Int32": "setInt32", "UInt64": "setUInt64"}
_CONVERT = {"Real": float, "Float64": float, "Integer": int, "Enumeration": int, "Int32": int, "UInt64": int,
            "Boolean": bool}


class FmuSession:
    """An instance of the FMU unzipped in `unzipdir` (state Instantiated).

    messages: where the FMU's log messages go, as (status, category, text);
    a new list when not given. on_message(status, category, text), when
    given, takes each message instead. logging_on: the FMU's debug logging.
    FMI 3.0 only: intermediate_update (fmpy's callback) and required, the
    names of the requiredIntermediateVariables. callbacks: FMI 2.0 only, the
    fmi2CallbackFunctions to instantiate with in place of this session's own
    logger (whose messages then go wherever those callbacks send them)."""

    def __init__(self, unzipdir, model_description, name=None, messages=None, on_message=None, logging_on=False,
                 intermediate_update=None, required=(), callbacks=None):
        self.md = model_description
        self.fmi_version = 3 if str(model_description.fmiVersion).startswith("3") else 2
        self.variables = {v.name: v for v in model_description.modelVariables}
        self.vr = {n: v.valueReference for n, v in self.variables.items()}
        self.messages = [] if messages is None else messages
        self._on_message = on_message or (lambda status, category, text: self.messages.append((status, category, text)))
        self.freed = False
        self._log_key = None
        identifier = model_description.coSimulation.modelIdentifier
        name = identifier if name is None else name
        if self.fmi_version == 3:
            from fmpy.fmi3 import FMU3Slave
            self.fmu = FMU3Slave(guid=model_description.guid, unzipDirectory=unzipdir, modelIdentifier=identifier,
                                 instanceName=name)
            self.fmu.instantiate(loggingOn=logging_on, logMessage=self._log3,
                                 intermediateUpdate=intermediate_update,
                                 requiredIntermediateVariables=[self.vr[n] for n in required])
        else:
            from fmpy.fmi2 import FMU2Slave
            self.fmu = FMU2Slave(guid=model_description.guid, unzipDirectory=unzipdir, modelIdentifier=identifier,
                                 instanceName=name)
            if callbacks is None:
                callbacks = self._own_callbacks()
            self._callbacks = callbacks  # the instance keeps them: they must live as long as it does
            self.fmu.instantiate(callbacks=callbacks, loggingOn=logging_on)

    # ------------------------------------------------------------------ logging
    def _own_callbacks(self):
        """Callbacks whose messages come to this session, through the process's one
        logger (harness.master.fmi2_log: fmpy's proxy keeps a single logger)."""
        self._log_key, callbacks = fmi2_log.callbacks(self._on_message)
        return callbacks

    def _log3(self, environment, status, category, message):
        self._on_message(status, category.decode(), message.decode("utf-8", "replace"))

    def text(self):
        """Every message logged so far, one a line."""
        return "\n".join(m[-1] for m in self.messages)

    # ------------------------------------------------------------------ values
    @property
    def model(self):
        return self.md.coSimulation.modelIdentifier

    def variable(self, name):
        v = self.variables.get(name)
        if v is None:
            raise HarnessError(f"the FMU has no variable '{name}'")
        return v

    def set(self, **values):
        """Sets each variable by name with the setter of its type."""
        for name, value in values.items():
            v = self.variable(name)
            setter = _SETTERS.get(v.type)
            if setter is None:
                raise HarnessError(f"cannot set {name} of type {v.type}")
            getattr(self.fmu, setter)([v.valueReference], [_CONVERT[v.type](value)])

    def real(self, *names):
        """The Real (Float64) values of the named variables: one value for one name."""
        refs = [self.vr[n] for n in names]
        values = self.fmu.getFloat64(refs) if self.fmi_version == 3 else self.fmu.getReal(refs)
        return values[0] if len(names) == 1 else values

    def boolean(self, name):
        return self.fmu.getBoolean([self.vr[name]])[0]

    # ------------------------------------------------------------------ the run
    def enter_initialization(self, start=0.0, stop=None):
        if self.fmi_version == 3:
            self.fmu.enterInitializationMode(startTime=start, stopTime=stop)
        else:
            self.fmu.setupExperiment(startTime=start, stopTime=stop)
            self.fmu.enterInitializationMode()

    def exit_initialization(self):
        self.fmu.exitInitializationMode()

    def initialize(self, start=0.0, stop=None, **values):
        """Initialization from `start` with these start values set in it."""
        self.enter_initialization(start, stop)
        self.set(**values)
        self.exit_initialization()

    def step(self, t, h):
        return self.fmu.doStep(t, h)

    def terminate(self):
        self.fmu.terminate()

    def reset(self):
        """Back to the state after instantiation, with the start values."""
        self.fmu.reset()

    def free(self):
        """Frees the instance (also from the Error state); once only."""
        if not self.freed:
            self.freed = True
            try:
                self.fmu.freeInstance()
            finally:
                fmi2_log.release(self._log_key)

    def close(self):
        """Terminates and frees the instance."""
        try:
            self.terminate()
        finally:
            self.free()
