"""`smplicit-fit batch` with real fits (tests/data/tiny.toml) in real worker processes: the same outfits whatever
the number of workers or the engine, and nothing lost or half-written when a worker is killed, a scan is
corrupt, the disk fills up or the whole batch is stopped with Ctrl-C and started again."""
import json
import os
import signal
import subprocess
import sys
import time

import numpy as np
import psutil
import pytest

from smplicit_fit.batch import BatchSettings, collect_inputs, run_batch
from smplicit_fit.batch.engines import LocalEngine
from smplicit_fit.errors import InputError
from smplicit_fit.wardrobe import scans
from smplicit_fit.wardrobe.scan_folder import write_scan_folder

from . import batch_faults
from .test_fitting import OPTIONS, TINY

pytestmark = pytest.mark.slow  # every test fits scans in worker processes
COMPARED = ("body.ply", "upper.ply", "pants.ply", "avatar.glb")  # an outfit's fitted numbers, byte for byte


@pytest.fixture(scope="module")
def scan_files(anny_body, tmp_path_factory):
    """Three small labelled scans (upper and pants) and a corrupt one between them, in one folder."""
    folder = tmp_path_factory.mktemp("batch-scans")
    paths = []
    for k in range(3):
        scan = scans.make_scan(anny_body, np.random.default_rng(40 + k), OPTIONS)
        write_scan_folder(folder / f"s{k}", scan, anny_body.name, seed=[40 + k])
        os.rename(folder / f"s{k}" / "scan.ply", folder / f"person{k}.ply")
        paths.append(str(folder / f"person{k}.ply"))
    (folder / "person1b.ply").write_text("ply\nformat ascii 1.0\nelement vertex 3\n")  # sorted between 1 and 2
    return paths, str(folder / "person1b.ply")


def _batch(args, **kwargs):
    return subprocess.run([sys.executable, "-m", "smplicit_fit.cli.main", "batch", *args, "--recipe", TINY],
                          capture_output=True, text=True, timeout=600, **kwargs)


def _as_at_a_terminal():
    # Ctrl-C's default action, as a terminal's foreground job has it: a test run started in the background
    # (`make test &`, CI) hands its children SIGINT ignored, and Python keeps an ignored SIGINT ignored.
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def _start_batch(args):
    return subprocess.Popen([sys.executable, "-m", "smplicit_fit.cli.main", "batch", *args, "--recipe", TINY],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True,
                            preexec_fn=_as_at_a_terminal)


def _rows(out):
    with open(os.path.join(out, "summary.json")) as handle:
        return {row["name"]: row for row in json.load(handle)["inputs"]}


def _same_outfits(out, reference, names):
    for name in names:
        for file in COMPARED:
            with open(os.path.join(out, name, file), "rb") as a, open(os.path.join(reference, name, file), "rb") as b:
                assert a.read() == b.read(), f"{name}/{file} differs from the reference run"


def _writing(out):
    """Whether a worker is writing an outfit in `out` (its staged folder exists)."""
    return os.path.isdir(out) and any(".partial-" in n for n in os.listdir(out))


def _no_partial_folders(out):
    assert not [n for n in os.listdir(out) if ".partial-" in n]


@pytest.fixture(scope="module")
def reference(scan_files, tmp_path_factory):
    """The batch on two local workers, with the corrupt scan among the good ones."""
    paths, corrupt = scan_files
    out = str(tmp_path_factory.mktemp("batch") / "out")
    run = _batch([os.path.dirname(corrupt), "--out", out, "--jobs", "2"])
    return out, run


def test_a_batch_writes_each_outfit_and_a_summary_and_a_corrupt_scan_fails_alone(reference):
    out, run = reference
    assert run.returncode == 1, run.stderr
    assert "1 input(s) failed (person1b)" in run.stderr and "Traceback" not in run.stderr
    rows = _rows(out)
    assert [rows[n]["status"] for n in ("person0", "person1", "person1b", "person2")] == \
        ["done", "done", "failed", "done"]
    assert rows["person1b"]["error"].startswith("cannot read person1b.ply")
    for name in ("person0", "person1", "person2"):
        assert rows[name]["garments"] == "upper pants" and 0 < rows[name]["upper_mm"] < 30
        assert os.path.isfile(os.path.join(out, name, "preview.png"))
    assert not os.path.exists(os.path.join(out, "person1b"))
    _no_partial_folders(out)
    index = open(os.path.join(out, "index.html")).read()
    assert index.count('preview.png"') == 3 and "cannot read person1b.ply" in index
    assert "person0: done in" in run.stderr  # a line per input as it ends


def test_the_same_outfits_on_one_worker_as_on_two(scan_files, reference, tmp_path):
    paths, _ = scan_files
    out = str(tmp_path / "out")
    run = _batch([*paths[:2], "--out", out, "--jobs", "1"])
    assert run.returncode == 0, run.stderr
    _same_outfits(out, reference[0], ["person0", "person1"])


def _workers_of(process):
    """The batch's worker processes (spawned children that are not multiprocessing's resource tracker)."""
    return [child for child in psutil.Process(process.pid).children()
            if "resource_tracker" not in " ".join(child.cmdline())]


def _wait_for(condition, process, seconds=300):
    deadline = time.time() + seconds
    while not condition():
        assert process.poll() is None, process.communicate()
        assert time.time() < deadline, "timed out"
        time.sleep(0.2)


def test_a_killed_worker_loses_no_input(scan_files, reference, tmp_path):
    paths, _ = scan_files
    out = str(tmp_path / "out")
    batch = _start_batch([*paths, "--out", out, "--jobs", "2"])
    # Once a worker is writing an outfit (its staged folder exists), kill one worker outright.
    _wait_for(lambda: _writing(out), batch)
    victim = _workers_of(batch)[0]
    victim.send_signal(signal.SIGKILL)
    stdout, stderr = batch.communicate(timeout=600)
    assert batch.returncode == 0, stderr
    assert "its worker process died; fitting it again" in stderr
    assert {row["status"] for row in _rows(out).values()} == {"done"}
    _no_partial_folders(out)
    _same_outfits(out, reference[0], ["person0", "person1", "person2"])


def test_ctrl_c_then_the_same_command_finishes_the_batch(scan_files, reference, tmp_path):
    paths, _ = scan_files
    out = str(tmp_path / "out")
    args = [*paths, "--out", out, "--jobs", "1"]
    batch = _start_batch(args)
    _wait_for(lambda: os.path.isfile(os.path.join(out, "person0", "outfit.json")), batch)
    os.killpg(batch.pid, signal.SIGINT)  # Ctrl-C reaches the batch and its workers alike
    stdout, stderr = batch.communicate(timeout=120)
    assert batch.returncode == 130, stderr
    assert "interrupted; the outfits finished so far are kept" in stderr and "Traceback" not in stderr
    _no_partial_folders(out)
    rows = _rows(out)
    assert rows["person0"]["status"] == "done" and "pending" in {r["status"] for r in rows.values()}
    first = os.stat(os.path.join(out, "person0", "outfit.json")).st_mtime_ns
    again = _batch(args)
    assert again.returncode == 0, again.stderr
    assert {row["status"] for row in _rows(out).values()} == {"done"}
    assert os.stat(os.path.join(out, "person0", "outfit.json")).st_mtime_ns == first  # kept, not fitted again
    _same_outfits(out, reference[0], ["person0", "person1", "person2"])


def test_a_full_disk_stops_the_batch_and_the_next_run_finishes_it(scan_files, tmp_path, monkeypatch):
    paths, _ = scan_files
    inputs = collect_inputs(paths[:2])
    settings = BatchSettings(out=str(tmp_path / "out"), recipe=TINY, threads=1)
    monkeypatch.setenv(batch_faults.FULL_DISK_FOR, "person1")  # read by the worker processes, spawned after
    with pytest.raises(InputError, match="No space left on device.*stopped with"):
        run_batch(inputs, settings, lambda s, w: LocalEngine(1, s, w), work=batch_faults.fit_input_on_a_full_disk)
    rows = _rows(settings.out)
    assert rows["person0"]["status"] == "done" and rows["person1"]["status"] == "pending"
    assert not os.path.exists(os.path.join(settings.out, "person1"))
    _no_partial_folders(settings.out)
    monkeypatch.delenv(batch_faults.FULL_DISK_FOR)
    result = run_batch(inputs, settings, lambda s, w: LocalEngine(1, s, w))
    assert result.counts == {"done": 2, "failed": 0, "pending": 0} and result.skipped == ["person0"]


def test_a_dask_cluster_gives_the_same_outfits_and_survives_a_killed_worker(scan_files, reference, tmp_path):
    distributed = pytest.importorskip("distributed")
    paths, _ = scan_files
    out = str(tmp_path / "out")
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    with cluster, distributed.Client(cluster) as client:
        address = cluster.scheduler_address.replace("tcp://", "dask://")
        batch = _start_batch([*paths, "--out", out, "--cluster", address])
        _wait_for(lambda: _writing(out), batch)
        os.kill(next(iter(client.run(os.getpid).values())), signal.SIGKILL)  # the nanny starts a new worker
        stdout, stderr = batch.communicate(timeout=600)
    assert batch.returncode == 0, stderr
    assert "on Dask cluster" in stderr and {row["status"] for row in _rows(out).values()} == {"done"}
    _no_partial_folders(out)
    _same_outfits(out, reference[0], ["person0", "person1", "person2"])


@pytest.fixture
def ray_head():
    """A Ray head node on this machine with its client server: what `ray://HOST:PORT` reaches."""
    pytest.importorskip("ray")
    ray_cli = os.path.join(os.path.dirname(sys.executable), "ray")
    port = 21000 + 2 * (os.getpid() % 4000)  # above the ports Ray gives its workers (10002-19999)
    subprocess.run([ray_cli, "start", "--head", "--port", str(port + 1), "--ray-client-server-port", str(port),
                    "--num-cpus", "2", "--include-dashboard", "false", "--disable-usage-stats"],
                   check=True, capture_output=True, timeout=120)
    try:
        yield f"ray://127.0.0.1:{port}"
    finally:
        subprocess.run([ray_cli, "stop", "--force"], capture_output=True, timeout=120)


def test_a_ray_cluster_gives_the_same_outfits(scan_files, reference, ray_head, tmp_path):
    paths, _ = scan_files
    out = str(tmp_path / "out")
    run = _batch([*paths[:2], "--out", out, "--cluster", ray_head])
    assert run.returncode == 0, run.stderr
    assert {row["status"] for row in _rows(out).values()} == {"done"}
    _same_outfits(out, reference[0], ["person0", "person1"])
