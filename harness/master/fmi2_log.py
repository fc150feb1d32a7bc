"""One logger for every FMI 2.0 instance of the process.

An FMI 2.0 FMU logs through a variadic C function. fmpy formats the message in
a native proxy (fmpy.logging.addLoggerProxy) that keeps ONE Python logger for
the whole process: the one of the callbacks it was given last. A logger made
per instance therefore takes the messages of every instance made before it
and, once that instance is gone and its ctypes thunk collected, leaves the
proxy calling freed memory: the next message of any instance, fmpy's own
simulate_ssp included, is a SIGSEGV.

So the proxy is only ever given the logger of this module, which lives as long
as the process. It files each message under the instance's
componentEnvironment (the key `callbacks()` hands out); a message of an
instance without a key (fmpy's default callbacks: its simulate_fmu and
simulate_ssp, the vehicle's co-simulation) goes to the innermost `capture()`
sink, or is printed as fmpy prints it.

    key, callbacks = fmi2_log.callbacks(lambda status, category, text: ...)
    ... instantiate with callbacks, keep them as long as the instance ...
    fmi2_log.release(key)
"""

import contextlib
import ctypes
import itertools

_SINKS = {}           # componentEnvironment -> sink(status, category, text)
_DEFAULT_SINKS = []   # capture()'s sinks, innermost last
_KEYS = itertools.count(1)
_LOGGER = None        # the one fmi2CallbackLoggerTYPE the proxy calls
_TEMPLATE = None      # callbacks whose logger is the proxy, and calloc/free


def _message(environment, instance_name, status, category, message):
    text = message.decode("utf-8", "replace") if message is not None else ""
    category = category.decode("utf-8", "replace") if category is not None else ""
    sink = _SINKS.get(environment) if environment else None
    if sink is None and _DEFAULT_SINKS:
        sink = _DEFAULT_SINKS[-1]
    if sink is not None:
        sink(status, category, text)
    else:
        from fmpy.fmi1 import printLogMessage
        printLogMessage(environment, instance_name, status, category.encode(), message or b"")


def install():
    """Makes this module's logger the proxy's again (other code may have given
    the proxy its own since: fmpy's simulate_fmu does when passed a logger)."""
    global _LOGGER, _TEMPLATE
    from fmpy import calloc, free
    from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE, fmi2CallbackFunctions,
                           fmi2CallbackLoggerTYPE)
    from fmpy.logging import addLoggerProxy
    if _LOGGER is None:
        _LOGGER = fmi2CallbackLoggerTYPE(_message)
    callbacks = fmi2CallbackFunctions()
    callbacks.logger = _LOGGER
    addLoggerProxy(ctypes.byref(callbacks))  # now callbacks.logger is the proxy, which calls _LOGGER
    if _TEMPLATE is None:
        # kept for good: its allocate and free thunks must outlive every copy
        callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        _TEMPLATE = callbacks


def callbacks(sink):
    """(key, fmi2CallbackFunctions) for one new instance whose messages go to
    sink(status, category, text). The caller keeps the callbacks as long as the
    instance lives and gives the key to release() when it is freed."""
    from fmpy.fmi2 import fmi2CallbackFunctions
    install()
    key = next(_KEYS)
    _SINKS[key] = sink
    own = fmi2CallbackFunctions.from_buffer_copy(_TEMPLATE)
    own.componentEnvironment = key
    return key, own


def release(key):
    """The instance of `key` is freed: its messages are no longer filed."""
    _SINKS.pop(key, None)


@contextlib.contextmanager
def capture(sink):
    """Within the block, the messages of instances without a key (fmpy's
    default callbacks) go to sink(status, category, text)."""
    install()
    _DEFAULT_SINKS.append(sink)
    try:
        yield
    finally:
        _DEFAULT_SINKS.remove(sink)
