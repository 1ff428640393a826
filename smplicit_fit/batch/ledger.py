"""A batch's memory across runs. An input is done when its outfit folder holds outfit.json (folders appear whole:
staged, then renamed); its last outcome, attempts and input path are a small JSON under OUT/.batch/items/,
written by the batch's own process when the input ends. A run stopped at any point leaves both consistent, so
the next run knows what is done, what failed and what is left."""
import contextlib
import fcntl
import json
import os
import shutil
import time

from ..errors import InputError
from .inputs import BatchInput
from .work import BATCH_FOLDER, PARTIAL_MARK


def write_atomically(path: str, text: str) -> None:
    """`text` at `path`, whole or not at all: written beside it, then renamed over it."""
    partial = f"{path}.partial"
    try:
        with open(partial, "w", encoding="utf-8") as handle:
            handle.write(text)
        os.replace(partial, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.remove(partial)
        raise


class Ledger:
    """What happened to each input of the batch in OUT, across runs."""

    def __init__(self, out: str):
        self.out = out
        self.items = os.path.join(out, BATCH_FOLDER, "items")

    def outfit_folder(self, name: str) -> str:
        return os.path.join(self.out, name)

    def is_done(self, name: str) -> bool:
        return os.path.isfile(os.path.join(self.outfit_folder(name), "outfit.json"))

    def entry(self, name: str) -> dict | None:
        """The input's last recorded outcome, or None if it never ended (never run, or cut off)."""
        try:
            with open(os.path.join(self.items, f"{name}.json"), encoding="utf-8") as handle:
                return json.load(handle)
        except (OSError, json.JSONDecodeError):
            return None

    def state(self, item: BatchInput, entry: dict | None = None) -> str:
        """'done', 'failed' (its last run failed) or 'pending' (never ended). entry: the input's entry where the
        caller has read it already."""
        if self.is_done(item.name):
            return "done"
        entry = self.entry(item.name) if entry is None else entry
        return "failed" if entry and entry.get("status") == "failed" else "pending"

    def record(self, item: BatchInput, outcome: dict, attempts: int) -> dict:
        """Keep an input's outcome (fit_input's dict) once it has ended."""
        entry = {"name": item.name, "input": item.path, "kind": item.kind, "status": outcome["status"],
                 "error": outcome.get("error", ""), "seconds": round(float(outcome.get("seconds", 0.0)), 2),
                 "attempts": attempts, "worker": outcome.get("worker", ""),
                 "finished": time.strftime("%Y-%m-%dT%H:%M:%S%z")}
        os.makedirs(self.items, exist_ok=True)
        write_atomically(os.path.join(self.items, f"{item.name}.json"), json.dumps(entry, indent=1))
        return entry

    def check(self, inputs: list) -> None:
        """Refuse, before any work, an OUT whose folders do not belong to these inputs: a folder of an input's
        name that is not an outfit, or an outfit that was fitted from another input."""
        if os.path.exists(self.out) and not os.path.isdir(self.out):
            raise InputError(f"{self.out} exists and is not a folder")
        for item in inputs:
            folder = self.outfit_folder(item.name)
            if os.path.exists(folder) and not self.is_done(item.name):
                raise InputError(f"{folder} exists and is not an outfit; remove it or choose another --out")
            entry = self.entry(item.name)
            if entry and entry.get("input") != item.path:
                raise InputError(f"{folder} belongs to {entry.get('input')}, not {item.path}; give the input "
                                 "another name in a manifest, or choose another --out")

    def sweep_partial(self) -> list:
        """Remove outfit folders a stopped run left half-written (".NAME.partial-XXXX"); their names."""
        removed = []
        for name in os.listdir(self.out) if os.path.isdir(self.out) else []:
            if name.startswith(".") and PARTIAL_MARK in name:
                shutil.rmtree(os.path.join(self.out, name), ignore_errors=True)
                removed.append(name)
        return removed


@contextlib.contextmanager
def batch_lock(out: str):
    """Hold OUT for this run: a second batch writing the same folder at the same time is refused."""
    folder = os.path.join(out, BATCH_FOLDER)
    os.makedirs(folder, exist_ok=True)
    handle = open(os.path.join(folder, "lock"), "a+")
    try:
        try:
            fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise InputError(f"another batch is writing {out} right now; wait for it or choose another --out")
        yield
    finally:
        handle.close()
