"""Independent parts of a fit side by side, one core each.

A body step is hundreds of small tensor ops and tree queries: a second torch thread hardly speeds it up, so
the second core is idle. Independent parts (the body-all stage's two hypotheses, the placement's
refinements of its best starts, the garments' extractions) forked onto two cores then take about the time
of one. Every task runs on one torch thread, forked or in turn, so the numbers do not depend on how many
cores the machine has.
"""
import contextlib
import multiprocessing
import os
import pickle
import sys
import warnings

import torch

PROCESSES_ENV = "SMPLICIT_FIT_PROCESSES"  # "1": never fork (in turn, one process)


@contextlib.contextmanager
def one_thread():
    """Torch on one thread inside the block; the caller's thread count after."""
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        yield
    finally:
        torch.set_num_threads(threads)


def can_fork() -> bool:
    """Whether tasks may run in forked processes: a POSIX fork that is safe for torch (Linux), more than one
    core, and not switched off through SMPLICIT_FIT_PROCESSES=1."""
    if os.environ.get(PROCESSES_ENV, "").strip() == "1":
        return False
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
    return sys.platform.startswith("linux") and cores >= 2


def _child(task, connection):
    try:
        with one_thread():
            result = task(False)
        message = (True, result)
    except BaseException as error:  # Ctrl-C included: the parent decides what to report
        message = (False, f"{type(error).__name__}: {error}")
    try:
        # Plain pickle: multiprocessing's own would hand tensors over as shared memory of an exiting process.
        connection.send_bytes(pickle.dumps(message))
    except OSError:  # the parent is gone (a batch worker killed on Ctrl-C): nobody to tell, nothing to print
        pass
    finally:
        connection.close()


def side_by_side(tasks: list) -> list:
    """Results of the callables `tasks`, in order. The first runs here; the others run in forked processes at
    the same time when `can_fork()`, else after it in turn, here. Each is called with `here`: whether it runs
    in this process (where it may show progress). A forked task's result comes back pickled, so it must be
    plain data or tensors; a task must not rely on changes the others make."""
    if len(tasks) < 2 or not can_fork():
        results = []
        for task in tasks:
            with one_thread():
                results.append(task(True))
        return results
    context = multiprocessing.get_context("fork")
    for stream in (sys.stdout, sys.stderr):  # a child flushes its copy of what is buffered when it ends
        stream.flush()
    children = []
    try:
        for task in tasks[1:]:
            receive, send = context.Pipe(duplex=False)
            with warnings.catch_warnings():  # Python >= 3.12 warns about forking a process that has threads
                warnings.simplefilter("ignore", DeprecationWarning)
                process = context.Process(target=_child, args=(task, send), daemon=True)
                process.start()
            send.close()
            children.append((process, receive))
        with one_thread():
            results = [tasks[0](True)]
        for process, receive in children:
            try:
                ok, value = pickle.loads(receive.recv_bytes())
            except EOFError:
                process.join()
                raise RuntimeError(f"a forked fit ended without a result (exit code {process.exitcode})")
            if not ok:
                raise RuntimeError(f"a forked fit failed: {value}")
            results.append(value)
        return results
    finally:
        for process, receive in children:
            if process.is_alive():
                process.kill()
            process.join()
            receive.close()
