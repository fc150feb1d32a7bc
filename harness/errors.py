"""The one exception type of the harness for problems the user can fix.

The command line turns a HarnessError into a single `error: ...` line on stderr
and exit code 2; anything else is a bug and keeps its traceback.
"""


class HarnessError(Exception):
    """Bad input or a missing prerequisite, with a message naming the problem."""


class ParameterError(HarnessError, ValueError):
    """A parameter outside its rule: the message names the parameter, its value and the rule.
    A ValueError too, so that the reference solver's callers catch it as they always have."""
