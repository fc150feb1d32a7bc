"""fmpy's native logger proxy keeps one logger per process, that of the
instance made last. An instance that outlives a later one (the sweep worker's
reused instance after a fresh run) must still log safely, into its own run."""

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
