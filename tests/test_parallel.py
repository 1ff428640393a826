"""Independent fits side by side (fitting.parallel): forked or in turn, the same numbers."""
import os

import numpy as np
import pytest
import torch

from smplicit_fit.fitting import parallel
from smplicit_fit.fitting.fit_run import FitRun
from smplicit_fit.fitting.global_init import global_fit
from smplicit_fit.fitting.losses import BodyTerms
from smplicit_fit.fitting.recipe import BodyStage, Recipe
from smplicit_fit.fitting.stages import body as body_stage
from smplicit_fit.fitting.state import FitState
from smplicit_fit.fitting.target import ScanTarget
from smplicit_fit.scans import read_scan

EXAMPLE = os.path.join(os.path.dirname(__file__), "..", "examples", "scan.ply")
needs_fork = pytest.mark.skipif(not parallel.can_fork(), reason="forking needs Linux and two cores")


@pytest.fixture(scope="module")
def scan():
    return read_scan(EXAMPLE)


@pytest.fixture(scope="module")
def target(scan):
    return ScanTarget.from_scan(scan, 6000, 0)


def _where(here):
    return here, os.getpid(), torch.get_num_threads()


@needs_fork
def test_tasks_run_forked_in_order_on_one_thread_each():
    threads = torch.get_num_threads()
    results = parallel.side_by_side([_where, _where, _where])
    assert [r[0] for r in results] == [True, False, False]
    assert results[0][1] == os.getpid() and len({r[1] for r in results}) == 3
    assert [r[2] for r in results] == [1, 1, 1]
    assert torch.get_num_threads() == threads


def test_without_forking_tasks_run_here_in_turn(monkeypatch):
    monkeypatch.setenv(parallel.PROCESSES_ENV, "1")
    assert not parallel.can_fork()
    results = parallel.side_by_side([_where, _where])
    assert results == [(True, os.getpid(), 1)] * 2


@needs_fork
def test_a_forked_failure_is_reported():
    def fails(here):
        raise ValueError("no such joint")

    with pytest.raises(RuntimeError, match="ValueError: no such joint"):
        parallel.side_by_side([_where, fails])


def _in_both_modes(monkeypatch, run):
    forked = run()
    monkeypatch.setenv(parallel.PROCESSES_ENV, "1")
    in_turn = run()
    monkeypatch.delenv(parallel.PROCESSES_ENV)
    return forked, in_turn


@needs_fork
def test_body_hypotheses_forked_equal_in_turn(anny_body, scan, target, monkeypatch):
    """Both hypotheses fitted in two processes give the state that fitting them one after the other gives,
    to the last bit, and the report names the kept one."""
    stage = BodyStage(name="body-all", free=["orientation", "translation", "shape", "pose"], iterations=6,
                  points=500, hypotheses=2, weights={"skin": 1.0, "inside": 2.0, "coverage": 0.3, "shape_prior": 1.0})

    def run():
        state = FitState.start(anny_body)
        with torch.no_grad():
            centre = np.median(target.points, axis=0) - np.median(state.body_output().vertices[0].numpy(), axis=0)
            state.translation.copy_(torch.as_tensor(centre, dtype=state.translation.dtype)[None])
        terms = BodyTerms(anny_body, target, shape_mean=anny_body.default_shape()[0])
        fit = FitRun(anny_body, Recipe(), 0, scan, target, state, terms, {})
        report = body_stage.run(fit, stage).reports[-1]
        return report, [t.clone() for t in (state.shape_raw, state.orientation, state.body_pose, state.translation)]

    (forked, forked_state), (in_turn, in_turn_state) = _in_both_modes(monkeypatch, run)
    assert all(torch.equal(a, b) for a, b in zip(forked_state, in_turn_state))
    assert forked["final_loss"] == in_turn["final_loss"] and forked["other_final_loss"] == in_turn["other_final_loss"]
    assert forked["iterations"] == 6 and forked["turned_round"] == in_turn["turned_round"]
    assert forked["final_loss"] <= forked["other_final_loss"]


@needs_fork
def test_placement_forked_equals_in_turn(anny_body, target, monkeypatch):
    forked, in_turn = _in_both_modes(monkeypatch,
                                     lambda: global_fit(anny_body, target.points, starts=6, evaluations=15))
    assert np.array_equal(forked.orientation, in_turn.orientation)
    assert np.array_equal(forked.translation, in_turn.translation) and np.array_equal(forked.shape, in_turn.shape)
    assert np.array_equal(forked.pose, in_turn.pose) and forked.flipped == in_turn.flipped
    assert forked.evaluations == in_turn.evaluations > 3 * 15
