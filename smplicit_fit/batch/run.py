"""run_batch: every input of a batch fitted once, by whichever engine, with the ledger and the summary kept up to
date as each input ends. A run stopped at any point (Ctrl-C, a kill, a full disk) leaves every outfit folder
whole or absent and the summary true; the next run skips what is done and, with retry_failed, redoes what
failed."""
import collections
import contextlib
import errno
from dataclasses import dataclass, field

from ..errors import InputError
from .engines import WorkerLost
from .ledger import Ledger, batch_lock
from .summary import counts, write_summary
from .work import fit_input

MAX_STARTS = 3  # an input whose worker died under it this many times in one run is failed, not tried again


@dataclass
class BatchResult:
    rows: list  # summary rows, one per input (summary.COLUMNS)
    counts: dict  # status -> number of inputs
    skipped: list = field(default_factory=list)  # names done by an earlier run
    redone: list = field(default_factory=list)  # names whose worker died under them and that ran again


def _disk_full(outcome: dict) -> bool:
    return outcome.get("errno") == errno.ENOSPC


def _write_summary(inputs, ledger, done_rows):
    try:
        return write_summary(inputs, ledger, done_rows)
    except OSError as error:
        raise InputError(f"cannot write the batch summary in {ledger.out} ({error.strerror or error}); the outfits "
                         "written so far are kept: free space and run the same command again")


def run_batch(inputs: list, settings, make_engine, *, retry_failed: bool = False, on_event=None,
              work=fit_input) -> BatchResult:
    """Fit `inputs` (batch.inputs.BatchInput) into settings.out.

    make_engine(settings, work): the engine (batch.engines), made only once there is work. on_event(kind, row,
    tally) as inputs end: kind 'done', 'failed' (row: the ledger's entry), 'lost' (its worker died; it runs
    again) or 'start' (row: total and todo counts) once the plan is known. work: what a worker runs for one
    input (fit_input; tests pass a faulty one).
    A full disk stops the batch with an InputError once the inputs in flight have ended."""
    ledger = Ledger(settings.out)
    notify = on_event or (lambda kind, row, tally: None)
    with batch_lock(settings.out):
        ledger.sweep_partial()
        ledger.check(inputs)
        states = {item.name: ledger.state(item) for item in inputs}
        todo = [item for item in inputs if states[item.name] == "pending"
                or (retry_failed and states[item.name] == "failed")]
        done_rows = {}  # name -> summary row of the inputs done: read once
        rows = _write_summary(inputs, ledger, done_rows)
        notify("start", {"total": len(inputs), "todo": len(todo)}, counts(rows))
        result = BatchResult(rows, counts(rows), skipped=[i.name for i in inputs if states[i.name] == "done"])
        if not todo:
            return result
        engine = make_engine(settings, work)
        queue = collections.deque(todo)
        running = {}
        starts = collections.Counter()
        earlier = {item.name: (ledger.entry(item.name) or {}).get("attempts", 0) for item in todo}
        disk_full = None
        try:
            while queue or running:
                while queue and len(running) < engine.slots and disk_full is None:
                    item = queue.popleft()
                    starts[item.name] += 1
                    running[engine.submit(item)] = item
                if not running:
                    break
                lost = False  # a worker died: the local pool is broken and must be started again
                for handle in engine.wait(running, timeout=1.0):
                    item = running.pop(handle)
                    try:
                        outcome = engine.outcome(handle)
                    except WorkerLost as error:
                        lost = lost or not engine.retries_lost
                        if not engine.retries_lost and starts[item.name] < MAX_STARTS:
                            queue.appendleft(item)
                            result.redone.append(item.name)
                            notify("lost", {"name": item.name, "error": str(error)}, counts(rows))
                            continue
                        outcome = {"name": item.name, "status": "failed", "seconds": 0.0,
                                   "error": f"not fitted: {error}, {starts[item.name]} time(s)"}
                    if _disk_full(outcome):  # not the input's fault: it stays pending for the next run
                        disk_full = outcome["error"]
                        outcome = {**outcome, "status": "pending"}
                    entry = ledger.record(item, outcome, earlier[item.name] + starts[item.name])
                    rows = _write_summary(inputs, ledger, done_rows)
                    if entry["status"] != "pending":
                        notify(entry["status"], entry, counts(rows))
                if lost:
                    # A dead worker breaks the local pool: every input still in it is lost with it.
                    for handle, item in running.items():
                        queue.appendleft(item)
                        result.redone.append(item.name)
                    running.clear()
                    engine.recover()
                    ledger.sweep_partial()
        except BaseException:
            engine.close(cancel=True)
            ledger.sweep_partial()
            with contextlib.suppress(OSError, InputError):
                _write_summary(inputs, ledger, done_rows)
            raise
        engine.close()
        ledger.sweep_partial()  # what a worker that died left (a cluster's dead worker is not recovered here)
        rows = _write_summary(inputs, ledger, done_rows)
        if disk_full:
            tally = counts(rows)
            raise InputError(f"{disk_full}: stopped with {tally['done']} done, {tally['failed']} failed and "
                             f"{tally['pending']} left; free space and run the same command again")
        result.rows, result.counts = rows, counts(rows)
        result.redone = list(dict.fromkeys(result.redone))
        return result
