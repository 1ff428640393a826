"""One batch input fitted where a worker runs it (a local worker process, a Dask or Ray worker): its outfit folder
written as `smplicit-fit SCAN --out` or `smplicit-fit photos` would write it, staged and renamed, and a short
outcome for the batch's ledger. The body model and garment networks are loaded once per process and kept."""
import contextlib
import os
import sys
import threading
import time
import traceback
from dataclasses import dataclass

import torch

from ..errors import InputError
from ..fitting.parallel import PROCESSES_ENV
from ..garment_classes import CLASSES
from ..staging import staged_output
from .inputs import BatchInput

BATCH_FOLDER = ".batch"  # the batch's own records inside its --out: items/, logs/ (each fit's output), lock
PARTIAL_MARK = ".partial-"  # staged outfit folders are named ".NAME.partial-XXXX" (staging.staged_output)

# Torch's seed, thread count and deterministic mode are the process's, not a thread's: a worker that runs tasks
# on several threads (a Dask worker with --nthreads 2) fits one input at a time, so that seeds give the same
# outfit as a lone fit.
_ONE_FIT_AT_A_TIME = threading.Lock()
_GARMENT_MODELS = {}  # (body spec, model paths) -> class -> GarmentModel, loaded once per process


@dataclass(frozen=True)
class BatchSettings:
    """The options every input of a batch shares (a manifest row may override recipe, garments and seed).

    out: the batch folder, absolute, on a file system every worker writes to. threads: torch threads per fit
    (None: one); with one thread a fit never forks onto another core (fitting.parallel), since other workers
    use the other cores."""

    out: str
    recipe: str = "scan"
    photos_recipe: str = "photos"
    garments: tuple | None = None
    body: str = "anny"
    models: tuple | None = None
    seed: int = 0
    threads: int | None = None
    max_size: int = 1024


def use_threads(threads: int | None) -> None:
    """Torch threads for the fits that follow in this process; one thread also keeps a fit from forking."""
    threads = max(1, int(threads or 1))
    torch.set_num_threads(threads)
    if threads == 1:
        os.environ[PROCESSES_ENV] = "1"


def garment_models(settings: BatchSettings) -> dict:
    """Every class's garment model for this batch (the --models given, the shipped ones for the rest), read
    once per process: reading the five takes about 2 s, a tenth of a fast fit."""
    from ..garments.model import load_garment_model, read_garment_models

    key = (settings.body, settings.models)
    if key not in _GARMENT_MODELS:
        given = read_garment_models(settings.models) if settings.models else {}
        _GARMENT_MODELS[key] = {cls: given.get(cls) or load_garment_model(cls) for cls in CLASSES}
    return _GARMENT_MODELS[key]


def warm_up(settings: BatchSettings) -> None:
    """Load what every fit needs before the first input arrives (a local worker's initialiser)."""
    from ..body import load_body_model

    use_threads(settings.threads)
    load_body_model(settings.body)
    garment_models(settings)


def _write_outfit(item: BatchInput, settings: BatchSettings, staging: str) -> None:
    from ..fitting.fit import fit_scan
    from ..fitting.fit_photos import fit_photos
    from ..scans import read_scan

    options = item.options
    seed = options.get("seed", settings.seed)
    garments = options.get("garments") or (list(settings.garments) if settings.garments else None)
    models = garment_models(settings)
    if item.kind == "scan":
        scan = read_scan(item.path, labels=options.get("labels"), up=options.get("up"), units=options.get("units"),
                         seed=seed)
        outfit = fit_scan(scan=scan, recipe=options.get("recipe", settings.recipe), garments=garments,
                          joints=options.get("joints"), seed=seed, body_spec=settings.body, models=models)
        outfit.save(staging, preview_scan=(scan.in_source_frame(scan.points), scan.faces, outfit.labels))
    else:
        result = fit_photos(item.path, masks=options.get("masks"), height=options.get("height"),
                            recipe=options.get("recipe", settings.photos_recipe), max_size=settings.max_size,
                            jobs=max(1, settings.threads or 1), seed=seed, garments=garments, body_spec=settings.body,
                            models=models)
        result.save(staging)


def _failure_line(error: BaseException, name: str) -> str:
    """The one line a failed input gets in the summary."""
    if isinstance(error, InputError):
        return str(error)
    if isinstance(error, OSError):
        where = f" ({error.filename})" if error.filename else ""
        return f"could not write its outfit: {error.strerror or error}{where}"
    return f"internal error: {type(error).__name__}: {error} (traceback in {BATCH_FOLDER}/logs/{name}.log)"


@contextlib.contextmanager
def _output_into(path: str):
    """This process's stdout and stderr (file descriptors 1 and 2, where COLMAP, Open3D and Python's warnings
    write) go to the log at `path` inside the block, so that a batch's own output stays one line per input;
    the block's file object (None where the log cannot be opened: output then goes where it went)."""
    try:
        os.makedirs(os.path.dirname(path), exist_ok=True)
        log = open(path, "w")
    except OSError:
        yield None
        return
    sys.stdout.flush()
    sys.stderr.flush()
    saved = os.dup(1), os.dup(2)
    try:
        os.dup2(log.fileno(), 1)
        os.dup2(log.fileno(), 2)
        yield log
    finally:
        with contextlib.suppress(OSError, ValueError):
            sys.stdout.flush()
            sys.stderr.flush()
        os.dup2(saved[0], 1)
        os.dup2(saved[1], 2)
        for descriptor in saved:
            os.close(descriptor)
        with contextlib.suppress(OSError):
            log.close()


def fit_input(item: BatchInput, settings: BatchSettings) -> dict:
    """Fit one input and write settings.out/item.name, complete or not at all. Returns its outcome: name,
    status ('done' or 'failed'), error (one line or ''), seconds, worker (host:pid). Never raises for a bad
    input or a full disk: those are the input's outcome."""
    host = f"{os.uname().nodename}:{os.getpid()}"
    with _ONE_FIT_AT_A_TIME:
        use_threads(settings.threads)
        started = time.perf_counter()
        final = os.path.join(settings.out, item.name)
        if os.path.isfile(os.path.join(final, "outfit.json")):  # a lost worker had finished it after all
            return {"name": item.name, "status": "done", "error": "", "seconds": 0.0, "worker": host}
        log_path = os.path.join(settings.out, BATCH_FOLDER, "logs", f"{item.name}.log")
        try:
            with _output_into(log_path) as log, staged_output(final) as staging:
                try:
                    _write_outfit(item, settings, staging)
                except Exception:
                    if log is not None:
                        log.write(traceback.format_exc())
                    raise
        except Exception as error:  # the input's outcome; Ctrl-C and worker shutdown still end the worker
            return {"name": item.name, "status": "failed", "error": _failure_line(error, item.name),
                    "errno": getattr(error, "errno", None), "seconds": time.perf_counter() - started,
                    "worker": host}
        return {"name": item.name, "status": "done", "error": "", "seconds": time.perf_counter() - started,
                "worker": host}
