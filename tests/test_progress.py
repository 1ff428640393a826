"""Progress output: redrawn bars on a terminal, one line per bar in a log, nothing with --quiet."""
import io
import os
import re
import subprocess
import sys
import time
import tomllib
from types import SimpleNamespace

import pytest

from smplicit_fit.cli import progress as progress_module
from smplicit_fit.cli.progress import Progress

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TINY = os.path.join(ROOT, "tests", "data", "tiny.toml")
LINE = re.compile(r"^(?P<desc>[^:]+): ((?P<count>\d+(/\d+)?) (?P<unit>\S+), )?(?P<seconds>\d+\.\d) s"
                  r"( \((?P<postfix>.*)\))?$")


class Terminal(io.StringIO):
    def isatty(self):
        return True


def test_a_log_gets_one_line_per_bar_and_no_redraws():
    log = io.StringIO()
    progress = Progress(stream=log)
    with progress.bar(3, "making scans", unit="scan") as bar:
        for _ in range(3):
            bar.update(1)
    stage = progress.bar(70, "body-pose", unit="it")
    for iteration in range(1, 71):  # as fit_cmd drives it
        stage.n = iteration
        stage.set_postfix_str(f"loss {1 / iteration:.4g}", refresh=False)
        stage.refresh()
    stage.close()
    stage.close()  # closing twice (the with block and an explicit close) still writes one line
    progress.say("done")
    text = log.getvalue()
    assert "\r" not in text
    lines = text.splitlines()
    assert len(lines) == 3 and lines[2] == "done"
    first, second = LINE.match(lines[0]), LINE.match(lines[1])
    assert first and (first["desc"], first["count"], first["unit"]) == ("making scans", "3", "scan")
    assert first["postfix"] is None
    assert second and (second["desc"], second["count"], second["postfix"]) == ("body-pose", "70", "loss 0.01429")


def test_a_bar_cut_short_says_how_far_it_got_and_its_time_counts_from_started():
    log = io.StringIO()
    with Progress(stream=log).bar(10, "training upper", started=time.time() - 5) as bar:
        bar.n = 4
    match = LINE.match(log.getvalue().strip())
    assert match and match["count"] == "4/10" and 5.0 <= float(match["seconds"]) < 60


def test_a_stage_time_runs_to_its_last_report_not_to_when_the_next_stage_closes_it(monkeypatch):
    clock = iter([100.0, 106.5, 130.0])  # made, last reported, closed when the next stage first reports
    monkeypatch.setattr(progress_module, "time", SimpleNamespace(time=lambda: next(clock)))
    log = io.StringIO()
    bar = Progress(stream=log).bar(70, "body-pose")
    bar.n = 70
    bar.refresh()
    bar.close()
    assert log.getvalue() == "body-pose: 70 it, 6.5 s\n"


def test_work_not_counted_in_steps_gets_its_time_alone():
    log = io.StringIO()
    with Progress(stream=log).bar(0, "extract", started=time.time() - 2):
        pass
    assert re.fullmatch(r"extract: \d+\.\d s\n", log.getvalue()), log.getvalue()


def test_a_terminal_keeps_the_redrawn_bars():
    terminal = Terminal()
    with Progress(stream=terminal).bar(3, "making scans", unit="scan") as bar:
        for _ in range(3):
            bar.update(1)
    assert "\r" in terminal.getvalue() and "3/3" in terminal.getvalue()


def test_quiet_writes_nothing_anywhere():
    for stream in (io.StringIO(), Terminal()):
        progress = Progress(quiet=True, stream=stream)
        with progress.bar(3, "scans") as bar:
            bar.update(3)
        progress.say("done")
        assert stream.getvalue() == ""


@pytest.mark.slow
def test_a_fit_logged_to_a_pipe_has_one_line_per_stage(tmp_path):
    """The fit command's stages, as a log file sees them: one line each, and not one bar redraw."""
    out = tmp_path / "outfit"
    result = subprocess.run([sys.executable, "-m", "smplicit_fit.cli.main", os.path.join(ROOT, "examples", "scan.ply"),
                             "--out", str(out), "--recipe", TINY], capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stderr
    assert "\r" not in result.stderr
    with open(TINY, "rb") as handle:
        names = [stage["name"] for stage in tomllib.load(handle)["stages"]]
    lines = [LINE.match(line) for line in result.stderr.splitlines()]
    stages = [match["desc"] for match in lines if match and match["desc"] in names]
    assert len(set(stages)) == len(stages), result.stderr
    assert stages == [name for name in names if name in stages]  # in the recipe's order, as each ends
    # A labelled scan: the stages that label a scan do nothing and say nothing; the others each say their time.
    assert stages == ["placement", "body", "choose", "garments", "refine", "extract", "layering"], result.stderr
    counted = {match["desc"]: match["unit"] for match in lines if match and match["desc"] in names}
    assert counted["body"] == "it" and counted["extract"] is None
