"""Errors meant for the person running the tool, not for a debugger."""


class InputError(ValueError):
    """Bad input from the user: the message is one line that says what is wrong and what to do.

    The command line prints it without a traceback and exits non-zero; any other exception is a bug.
    """
