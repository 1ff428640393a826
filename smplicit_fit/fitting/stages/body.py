"""The `body` stage: body shape and pose on the clothing-aware Chamfer (`losses.BodyTerms`), optionally from
the placement and from the person turned round, keeping the better."""
import dataclasses
import time

import numpy as np
import torch
from scipy.spatial.transform import Rotation

from ...body import FITTING_JOINTS
from ...geometry.transforms import rotate_about
from .. import losses
from ..fit_run import FitRun
from ..optimise import optimise, show_iterations
from ..parallel import one_thread, side_by_side
from ..recipe import BodyStage


def run(fit: FitRun, stage: BodyStage) -> FitRun:
    fit.reports.append(fit_body_hypotheses(fit, stage) if stage.hypotheses >= 2 else fit_body(fit, stage))
    return fit


def fit_body(fit: FitRun, stage: BodyStage, show: bool = True):
    """Adam over the stage's free groups from the parameters as they are, on one torch thread; the report.

    A body step is hundreds of small ops and tree queries (`fitting.parallel`): on an idle machine a second
    thread leaves it as fast (30 ms a step either way on the example scan), and where the other core is busy
    (another worker, a forked task, the host) every op waits for the thread that is not running, which made
    steps two to four times slower. The numbers do not depend on the thread count (`determinism`)."""
    params = fit.params
    params.free(stage.free)
    groups = params.param_groups(stage.free, stage.lr)
    rng = np.random.default_rng([fit.seed, 7, fit.stream_index()])

    def evaluate():
        terms = fit.body_terms(params, stage.weights, rng, stage.points, stage.robust_scale)
        return losses.weighted_sum(terms, stage.weights), terms

    with one_thread():
        report = optimise(stage, groups, evaluate, show_iterations(fit, stage) if show else None)
    params.free(())
    return report


def fit_body_hypotheses(fit: FitRun, stage: BodyStage):
    """The body stage from the placement found and from it turned round about the vertical (front and back of
    a person are easy to confuse from a placement alone), side by side on two cores where there are two; the
    parameters keep the better of the two."""
    started = time.perf_counter()
    params = fit.params
    placed, turned = params.copy(), params.copy()
    turn_round(turned)

    def fit_from(start):
        def task(here):
            params.restore(start)
            report = fit_body(fit, stage, show=here)
            return report, dataclasses.replace(params.copy(), body=None)  # the body model stays behind
        return task

    (first, first_params), (second, second_params) = side_by_side([fit_from(placed), fit_from(turned)])
    first["seconds"] = second["seconds"] = time.perf_counter() - started  # the stage's time is both fits'
    kept, other, turned_round = (first, second, False) if first["final_loss"] <= second["final_loss"] else \
        (second, first, True)
    params.restore(second_params if turned_round else first_params)
    kept["turned_round"] = turned_round
    kept["other_final_loss"] = other["final_loss"]
    if turned_round:
        fit.notes.append("the person faces the other way than the placement first guessed; kept the turned fit")
    return kept


def mirror_pose(pose: torch.Tensor) -> torch.Tensor:
    """The pose (B, J, 3) of the mirror image across the body's mid-plane: left and right joints swap and each
    axis-angle (rx, ry, rz) becomes (rx, -ry, -rz)."""
    partner = [FITTING_JOINTS.index(_other_side(name)) for name in FITTING_JOINTS]
    sign = torch.tensor([1.0, -1.0, -1.0], dtype=pose.dtype)
    return pose[:, partner] * sign


def _other_side(name: str) -> str:
    if name.startswith("left_"):
        return name.replace("left_", "right_")
    return name.replace("right_", "left_")


def turn_round(params) -> None:
    """Turn the body half a turn about the vertical through its pelvis, its pose mirrored: seen from behind,
    the arm raised on one side is the other arm. R' = R_y(pi) R, t' = R_y(pi)(t - c) + c."""
    with torch.no_grad():
        pelvis = params.body_output().joints[0, 0]
        turn = Rotation.from_rotvec([0.0, np.pi, 0.0])
        rotation = turn * Rotation.from_rotvec(params.orientation[0].numpy())
        params.orientation.copy_(torch.as_tensor(rotation.as_rotvec(), dtype=params.orientation.dtype)[None])
        half = torch.as_tensor(turn.as_matrix(), dtype=params.translation.dtype)
        params.translation.copy_(rotate_about(params.translation[0], half, pelvis)[None])
        params.body_pose.copy_(mirror_pose(params.pose())[:, 1:])
