"""The `placement` stage: facing, position, height and arms before any gradient stage (`global_init`); a
person found upside down is turned over here, once, for every later stage and output."""
import dataclasses
import time

import numpy as np
import torch
from scipy.spatial.transform import Rotation

from ...geometry.transforms import HALF_TURN_X, homogeneous
from ..fit_run import FitRun, StageReport
from ..global_init import global_fit
from ..losses import BodyTerms
from ..recipe import PlacementStage


def run(fit: FitRun, stage: PlacementStage) -> FitRun:
    started = time.perf_counter()
    found = global_fit(fit.body, fit.target.points, starts=stage.starts, evaluations=stage.evaluations, seed=fit.seed,
                       flip_margin=stage.flip_margin, reach_margin=stage.reach_margin, reach_miss=stage.reach_miss)
    fit.params.place(found.shape, found.pose, found.orientation, found.translation)
    if fit.progress:
        fit.progress(stage.name, 1, 1, found.cost)
    fit.reports.append(StageReport(name=stage.name, kind=stage.kind, iterations=found.evaluations, first_loss=None,
                                   final_loss=found.cost, terms={"chamfer": found.cost},
                                   seconds=time.perf_counter() - started))
    if found.flipped:
        fit.notes.append("the scan's up axis was upside down; the fit turned it over")
        turn_over(fit)
    return fit


def turn_over(fit: FitRun) -> None:
    """Rotate the scan, the target and the placed body half a turn about x, so that every later stage and
    every output sees the person upright; the scan's map back to its file composes the turn once."""
    scan = fit.scan
    fit.scan = dataclasses.replace(scan, points=scan.points @ HALF_TURN_X.T,
                                   normals=None if scan.normals is None else scan.normals @ HALF_TURN_X.T,
                                   to_source=scan.to_source @ np.linalg.inv(homogeneous(HALF_TURN_X)))
    params = fit.params
    turn = torch.as_tensor(HALF_TURN_X, dtype=fit.body.dtype)
    with torch.no_grad():
        rotation = Rotation.from_matrix(HALF_TURN_X) * Rotation.from_rotvec(params.orientation[0].numpy())
        params.orientation.copy_(torch.as_tensor(rotation.as_rotvec(), dtype=fit.body.dtype)[None])
        params.translation.copy_(params.translation @ turn.T)
    terms = fit.body_terms
    joints = None if terms.joints is None else (terms.joints[0], terms.joints[1] @ turn.T)
    fit.body_terms = BodyTerms(fit.body, terms.target.rotated(HALF_TURN_X), joints, terms.shape_mean)
    fit.target = fit.target.rotated(HALF_TURN_X)
