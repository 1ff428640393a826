"""What was done to an outfit after its fit, kept in outfit.json under "history" (oldest first)."""
import copy
import datetime

from .. import __version__


def with_step(outfit, step: dict):
    """A copy of the outfit's `info` with one more history step: the step (what was asked), the time and the
    version that did it."""
    info = copy.deepcopy(outfit.info)
    entry = {**step, "at": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
             "smplicit_fit_version": __version__}
    info["history"] = [*info.get("history", []), entry]
    return info
