"""fmpy's native logger proxy keeps one logger per process, that of the
callbacks it was given last (harness.master.fmi2_log). An instance that
outlives a later one must still log safely, into its own run; two live
sessions each get their own messages; and an instance on fmpy's default
callbacks logs safely after harness sessions are freed."""

import gc

from harness.master.profile_master import instantiate, release
from harness.master.simulate import load_fmu, run_parameters, simulate_motion
from harness.motion.profiles import plan_motion


def test_an_older_instance_logs_into_its_own_run_after_a_newer_one_is_freed(fmu_path):
    fmu = load_fmu(fmu_path)
    parameters = run_parameters(fmu, {})
    # -0.6 + 0.5 m/s: the extension reaches its end stop after 3 s, which the FMU logs as an event
    motion = plan_motion("stop", -0.6, 0.5, 18.5, 17.5, 18.5, parameters, settle=0.1)
    messages = []
    older = instantiate(fmu.unzipdir, fmu.model_description, messages)
    older.fmu.setDebugLogging(True, ["logEvents"])
    simulate_motion(fmu, plan_motion("fresh", -2.0, 0.0, 18.5, 17.5, 18.5, parameters, settle=0.1))
    gc.collect()  # the fresh run's instance and its callbacks are gone
    series = simulate_motion(fmu, motion, instance=older, messages=messages)
    release(older)
    assert series["at_end_stop"].any()
    assert any(status == 0 and "L2e" in text for status, text in messages), messages


# In a process of its own: on the fault this guards against, the process dies with SIGSEGV.
FREED_SESSION_THEN_DEFAULT_CALLBACKS = """
import gc, sys
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from harness.master.session import FmuSession
path = sys.argv[1]
unzipdir, md = extract(path), read_model_description(path)
for name in ("first", "second"):
    FmuSession(unzipdir, md, name=name).free()
gc.collect()
plain = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName="plain")
plain.instantiate()  # fmpy's default callbacks, as its simulate_ssp uses
n_modes = next(v.valueReference for v in md.modelVariables if v.name == "n_modes")
try:
    plain.setInteger([n_modes], [99])
except Exception as exc:
    print("refused:", exc)
"""


def test_an_instance_on_fmpys_default_callbacks_logs_safely_after_harness_sessions_are_freed(fmu_path):
    """harness.master.fmi2_log: the sessions' logger outlives them, and a message of an instance
    that has no key of the harness's is printed as fmpy prints it."""
    import os
    import subprocess
    import sys
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    done = subprocess.run([sys.executable, "-c", FREED_SESSION_THEN_DEFAULT_CALLBACKS, str(fmu_path)], cwd=root,
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr[-2000:]
    assert "[ERROR] fmi2SetInteger: n_modes = 99 is out of range [1, 16]" in done.stdout
    assert "refused: fmi2SetInteger failed with status 3 (error)" in done.stdout


def test_each_live_session_gets_its_own_messages(fmu_dir, model_description):
    """The proxy's one logger files a message under the instance that logged it, not under the
    session made last."""
    from harness.master.session import FmuSession
    first = FmuSession(fmu_dir, model_description, name="first")
    second = FmuSession(fmu_dir, model_description, name="second")
    try:
        n_modes = first.vr["n_modes"]
        for session, value in ((first, 97), (second, 98)):
            try:
                session.fmu.setInteger([n_modes], [value])
            except Exception:
                pass
        assert [t for s, c, t in first.messages] == ["fmi2SetInteger: n_modes = 97 is out of range [1, 16]"]
        assert [t for s, c, t in second.messages] == ["fmi2SetInteger: n_modes = 98 is out of range [1, 16]"]
    finally:
        first.free()
        second.free()
