"""One logger for every FMU instance of the process.

fmpy formats the FMU's variadic log messages in a native proxy
(fmpy.logging.addLoggerProxy) that keeps ONE Python logger per process: that
of the instance made last. Every instance's messages go there, and once that
logger's ctypes thunk is freed with its instance, the next message from any
other instance (an end-stop warning of a sweep worker's reused instance, say)
calls freed memory and the process dies. So every instance the harness makes
gets the same logger, `log_message`, which appends to the message list of the
run in progress (`messages_into`), and the callbacks fmpy made last are kept
alive here.
"""

import contextlib

_sinks = []        # message lists of the runs in progress, innermost last
_last_callbacks = []


def log_message(component, instance, status, category, message):
    if _sinks:
        _sinks[-1].append((status, message.decode("utf-8", "replace")))


@contextlib.contextmanager
def messages_into(messages):
    """Messages logged by any instance inside the block go to `messages`."""
    _sinks.append(messages)
    try:
        yield messages
    finally:
        _sinks.pop()


def instantiate(unzipdir, model_description):
    """A co-simulation FMU2Slave with the process's logger."""
    from fmpy import instantiate_fmu
    instance = instantiate_fmu(unzipdir, model_description, "CoSimulation", logger=log_message)
    _last_callbacks[:] = [instance.callbacks]
    return instance
