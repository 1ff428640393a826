"""The batch without fitting: inputs from paths, globs and manifests; the ledger, the summary and the index; the
loop's rules for lost workers, full disks and Ctrl-C, driven by an engine in this process."""
import errno
import json
import os

import pytest

from smplicit_fit.batch import BatchSettings, collect_inputs, run_batch
from smplicit_fit.batch.engines import WorkerLost
from smplicit_fit.batch.ledger import Ledger, batch_lock
from smplicit_fit.batch.run import MAX_STARTS
from smplicit_fit.errors import InputError
from smplicit_fit.staging import staged_output


def _touch(path, text="ply\n"):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as handle:
        handle.write(text)
    return str(path)


@pytest.fixture
def tree(tmp_path):
    """scans/a.ply, scans/b.obj, scans/notes.txt, more/a.ply (same stem), photos/ with two JPEGs."""
    for name in ("scans/a.ply", "scans/b.obj", "scans/notes.txt", "more/a.ply", "photos/1.jpg", "photos/2.JPG"):
        _touch(tmp_path / name)
    return tmp_path


def test_files_folders_and_globs_become_one_input_each_in_order(tree):
    inputs = collect_inputs([str(tree / "scans"), str(tree / "photos")])
    assert [(i.name, i.kind) for i in inputs] == [("a", "scan"), ("b", "scan"), ("photos", "photos")]
    assert all(os.path.isabs(i.path) for i in inputs)
    globbed = collect_inputs([str(tree / "**" / "*.ply")])
    assert sorted(i.path for i in globbed) == sorted([str(tree / "scans" / "a.ply"), str(tree / "more" / "a.ply")])
    # Two stems "a": each takes its path from the common folder, so no two outfits share a folder.
    assert sorted(i.name for i in globbed) == ["more-a", "scans-a"]
    # The same file named twice is fitted once.
    assert len(collect_inputs([str(tree / "scans" / "a.ply"), str(tree / "scans")])) == 2


@pytest.mark.parametrize("argument, message", [
    ("missing.ply", "no such file or folder"),
    ("scans/notes.txt", "not a scan"),
    ("empty", "holds no scan"),
    ("nothing*.ply", "no file or folder matches"),
])
def test_inputs_that_are_not_scans_or_photos_are_one_line_errors(tree, argument, message):
    os.makedirs(tree / "empty")
    with pytest.raises(InputError, match=message):
        collect_inputs([str(tree / argument)])


def test_a_manifest_gives_names_and_per_input_options_relative_to_itself(tree):
    _touch(tree / "labels" / "a.npy")
    manifest = _touch(tree / "list.csv", "input,name,labels,units,up,height,garments,seed\n"
                                         "scans/a.ply,alice,labels/a.npy,mm,+z,,upper,3\n"
                                         "photos,bob,,,,1.82,,\n")
    alice, bob = collect_inputs([manifest])
    assert (alice.name, alice.kind, bob.name, bob.kind) == ("alice", "scan", "bob", "photos")
    assert alice.options == {"labels": str(tree / "labels" / "a.npy"), "units": "mm", "up": "+z",
                             "garments": ["upper"], "seed": 3}
    assert bob.options == {"height": 1.82}


@pytest.mark.parametrize("rows, message", [
    ("input,colour\nscans/a.ply,red\n", "colour"),
    ("name\nx\n", "no input column"),
    ("input,units\nscans/a.ply,inch\n", "line 2: units 'inch'"),
    ("input,height\nphotos,tall\n", "line 2: height 'tall' is not a number"),
    ("input,height\nphotos,3.5\n", "out of range"),
    ("input,height\nscans/a.ply,1.7\n", "for photo folders"),
    ("input,labels\nscans/a.ply,none.npy\n", "labels 'none.npy' not found"),
    ("input\nscans\n", "a folder of 2 scans"),
    ("input,name\nscans/a.ply,x\nscans/b.obj,x\n", "same outfit folder 'x'"),
    ("input\n", "no rows"),
])
def test_manifest_mistakes_name_their_line(tree, rows, message):
    with pytest.raises(InputError, match=message):
        collect_inputs([_touch(tree / "list.csv", rows)])


# --- the loop, with an engine in this process -------------------------------------------------------------


def _fake_work(item, settings):
    """Writes an outfit folder as fit_input does, with a minimal outfit.json; an input named bad* fails."""
    if item.name.startswith("bad"):
        return {"name": item.name, "status": "failed", "error": "cannot read it", "seconds": 0.1, "worker": "here"}
    with staged_output(os.path.join(settings.out, item.name)) as staging:
        with open(os.path.join(staging, "outfit.json"), "w") as handle:
            json.dump({"garments": [{"class": "upper", "metrics": {"scan_to_garment_mm": 4.25}}],
                       "notes": ["a note"], "body": {"model": "anny"}, "seconds": 1.5}, handle)
    return {"name": item.name, "status": "done", "error": "", "seconds": 2.0, "worker": "here"}


class InProcessEngine:
    """Runs each input when it is waited for; `lose` names inputs whose worker dies (each time, or `times`)."""

    retries_lost = False

    def __init__(self, settings, work, lose=(), times=1, interrupt_after=None):
        self.settings, self.work, self.slots = settings, work, 2
        self.lose, self.times, self.interrupt_after = set(lose), times, interrupt_after
        self.lost, self.finished, self.recovered, self.closed = {}, 0, 0, None

    def submit(self, item):
        return item

    def wait(self, handles, timeout):
        if self.interrupt_after is not None and self.finished >= self.interrupt_after:
            os.makedirs(os.path.join(self.settings.out, ".x.partial-123"))  # a worker's half-written folder
            raise KeyboardInterrupt
        return {next(iter(handles))}

    def outcome(self, item):
        if item.name in self.lose and self.lost.get(item.name, 0) < self.times:
            self.lost[item.name] = self.lost.get(item.name, 0) + 1
            raise WorkerLost("its worker process died")
        self.finished += 1
        return self.work(item, self.settings)

    def recover(self):
        self.recovered += 1

    def close(self, cancel=False):
        self.closed = "cancelled" if cancel else "closed"


def _inputs(tmp_path, names):
    for name in names:
        _touch(tmp_path / "in" / f"{name}.ply")
    return collect_inputs([str(tmp_path / "in" / f"{name}.ply") for name in names])


def _run(tmp_path, inputs, engines, **options):
    settings = BatchSettings(out=str(tmp_path / "out"))
    engine_options = options.pop("engine", {})

    def make(settings, work):
        engines.append(InProcessEngine(settings, work, **engine_options))
        return engines[-1]

    return run_batch(inputs, settings, make, work=options.pop("work", _fake_work), **options)


def test_summary_index_and_a_restart_that_skips_what_is_done(tmp_path):
    inputs = _inputs(tmp_path, ["a", "bad", "c"])
    engines = []
    result = _run(tmp_path, inputs, engines)
    assert result.counts == {"done": 2, "failed": 1, "pending": 0}
    out = tmp_path / "out"
    summary = json.loads((out / "summary.json").read_text())
    rows = {r["name"]: r for r in summary["inputs"]}
    assert rows["a"]["status"] == "done" and rows["a"]["upper_mm"] == 4.25 and rows["a"]["notes"] == "a note"
    assert rows["bad"]["status"] == "failed" and rows["bad"]["error"] == "cannot read it"
    csv_lines = (out / "summary.csv").read_text().splitlines()
    assert csv_lines[0].startswith("name,input,kind,status,error,seconds") and len(csv_lines) == 4
    index = (out / "index.html").read_text()
    assert 'src="a/preview.png"' in index and 'src="c/preview.png"' in index and "cannot read it" in index
    assert "2 done, 1 failed, 0 pending, of 3" in index
    # Again: nothing is done twice and no engine starts; --retry-failed runs the failed input alone.
    again = _run(tmp_path, inputs, engines)
    assert len(engines) == 1 and sorted(again.skipped) == ["a", "c"] and again.counts["failed"] == 1
    retried = _run(tmp_path, inputs, engines, retry_failed=True)
    assert len(engines) == 2 and engines[1].finished == 1 and retried.counts["failed"] == 1
    assert Ledger(str(out)).entry("bad")["attempts"] == 2


def test_an_input_whose_worker_dies_is_fitted_again_with_the_others_in_flight(tmp_path):
    inputs = _inputs(tmp_path, ["a", "b", "c"])
    engines = []
    result = _run(tmp_path, inputs, engines, engine={"lose": ["a"]})
    assert result.counts == {"done": 3, "failed": 0, "pending": 0}
    assert "a" in result.redone and engines[0].recovered == 1
    assert Ledger(str(tmp_path / "out")).entry("a")["attempts"] == 2


def test_an_input_that_kills_its_worker_every_time_fails_with_a_reason(tmp_path):
    inputs = _inputs(tmp_path, ["a", "b"])
    engines = []
    result = _run(tmp_path, inputs, engines, engine={"lose": ["a"], "times": 99})
    rows = {r["name"]: r for r in result.rows}
    assert rows["a"]["status"] == "failed" and rows["b"]["status"] == "done"
    assert rows["a"]["error"] == f"not fitted: its worker process died, {MAX_STARTS} time(s)"
    # Every death broke the pool, the last one too: a fresh pool each time, so what is left can still run.
    assert engines[0].recovered == MAX_STARTS


def test_a_full_disk_stops_the_batch_and_leaves_the_input_to_the_next_run(tmp_path):
    inputs = _inputs(tmp_path, ["a", "b", "c", "d"])

    def work(item, settings):
        if item.name == "b":
            return {"name": "b", "status": "failed", "errno": errno.ENOSPC, "seconds": 1.0,
                    "error": "could not write its outfit: No space left on device"}
        return _fake_work(item, settings)

    with pytest.raises(InputError, match="No space left on device: stopped with 2 done, 0 failed and 2 left"):
        _run(tmp_path, inputs, [], work=work)
    ledger = Ledger(str(tmp_path / "out"))
    assert [ledger.state(i) for i in inputs] == ["done", "pending", "done", "pending"]
    assert _run(tmp_path, inputs, []).counts == {"done": 4, "failed": 0, "pending": 0}


def test_ctrl_c_stops_the_workers_sweeps_half_written_folders_and_keeps_the_summary_true(tmp_path):
    inputs = _inputs(tmp_path, ["a", "b", "c"])
    engines = []
    with pytest.raises(KeyboardInterrupt):
        _run(tmp_path, inputs, engines, engine={"interrupt_after": 1})
    out = tmp_path / "out"
    assert engines[0].closed == "cancelled"
    assert not [n for n in os.listdir(out) if ".partial-" in n]
    rows = json.loads((out / "summary.json").read_text())["inputs"]
    assert [r["status"] for r in rows] == ["done", "pending", "pending"]


def test_a_batch_folder_in_use_or_holding_other_things_is_refused(tmp_path):
    inputs = _inputs(tmp_path, ["a"])
    os.makedirs(tmp_path / "out" / "a")  # not an outfit
    with pytest.raises(InputError, match="exists and is not an outfit"):
        _run(tmp_path, inputs, [])
    os.rmdir(tmp_path / "out" / "a")
    with batch_lock(str(tmp_path / "out")):
        with pytest.raises(InputError, match="another batch is writing"):
            _run(tmp_path, inputs, [])
    _run(tmp_path, inputs, [])
    other = _inputs(tmp_path / "elsewhere", ["a"])
    with pytest.raises(InputError, match="belongs to"):
        _run(tmp_path, other, [])


def test_a_body_model_the_local_workers_cannot_load_fails_each_input_with_its_reason(tmp_path):
    """A worker whose start-up raised would break the pool and read as a dead worker: it starts anyway, and
    each fit says what is wrong."""
    from smplicit_fit.batch.engines import LocalEngine

    inputs = collect_inputs([os.path.join(os.path.dirname(__file__), "..", "examples", "scan.ply")])
    settings = BatchSettings(out=str(tmp_path / "out"), body="smpl:/no/such/model.pkl", threads=1)
    result = run_batch(inputs, settings, lambda s, work: LocalEngine(1, s, work))
    assert result.rows[0]["status"] == "failed"
    assert "not found: /no/such/model.pkl" in result.rows[0]["error"]


class _RayRefusingFirst:
    """Stands in for the `ray` module: its client refuses the first `refusals` connections as a busy head's
    client server does ("Initialization failure from server")."""

    def __init__(self, refusals):
        self.refusals, self.tries, self.shutdowns = refusals, 0, 0

    def init(self, address=None, **options):
        self.tries += 1
        if self.tries <= self.refusals:
            raise ConnectionAbortedError("Initialization failure from server:\nspecific server did not start")

    def shutdown(self):
        self.shutdowns += 1

    def remote(self, **options):
        return lambda work: work

    def cluster_resources(self):
        return {"CPU": 2}


def test_a_ray_head_that_refuses_the_first_connections_is_tried_again(tmp_path, monkeypatch):
    from smplicit_fit.batch.engines import RayEngine

    monkeypatch.setattr(RayEngine, "CONNECT_WAIT", 0.0)
    settings = BatchSettings(out=str(tmp_path / "out"))
    ray = _RayRefusingFirst(2)
    monkeypatch.setitem(__import__("sys").modules, "ray", ray)
    engine = RayEngine("ray://127.0.0.1:10001", settings, work=None)  # two refusals, then connected
    assert ray.tries == 3 and "2 CPUs" in engine.describe
    ray = _RayRefusingFirst(100)  # a head that never takes the client: one line, after a few tries
    monkeypatch.setitem(__import__("sys").modules, "ray", ray)
    with pytest.raises(InputError, match="cannot start or reach Ray .Initialization failure from server:.$"):
        RayEngine("ray://127.0.0.1:10001", settings, work=None)
    assert ray.tries == RayEngine.CONNECT_TRIES < 10 and ray.shutdowns == ray.tries
