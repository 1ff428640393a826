"""The `choose` stage: which garments to fit and the stored code (mean or prototype) each starts from."""
import time

import numpy as np
import torch

from ...garment_classes import CLASSES
from ...garments.model import model_for
from ...garments.reconstruct import best_stored_code
from ..fit_run import FitRun
from ..losses import surface_error_mm
from ..recipe import ChooseStage
from ..target import GarmentSamples


def run(fit: FitRun, stage: ChooseStage) -> FitRun:
    started = time.perf_counter()
    for cls in _chosen(fit, stage):
        fit.models[cls] = model_for(cls, fit.body, fit.candidates)
    rng = np.random.default_rng([fit.seed, 9])
    codes = {}
    fit.check_samples = {}
    for cls, model in fit.models.items():
        samples = GarmentSamples(fit.target, cls, rng, fit.recipe.free_space_ratio, limit=stage.start_points)
        codes[cls] = best_prototype(model, fit, samples)
        fit.check_samples[cls] = samples
    fit.params.set_codes(codes)
    fit.start_errors = {cls: surface_error_mm(model, fit.body, fit.params, fit.check_samples[cls])
                        for cls, model in fit.models.items()}
    if not fit.models:
        fit.notes.append("no garment found to fit: body only")
    fit.report(stage, started, terms={"garments": len(fit.models)})
    return fit


def _chosen(fit: FitRun, stage: ChooseStage) -> list:
    """The classes named (or every labelled one) that have enough labelled points; the others noted."""
    wanted = list(fit.asked) if fit.asked else [c for c in CLASSES if len(fit.target.class_points(c)) > 0]
    chosen = []
    for cls in wanted:
        count = len(fit.target.class_points(cls))
        if count >= stage.min_points:
            chosen.append(cls)
        elif count:
            fit.notes.append(f"{cls}: only {count} labelled points (< {stage.min_points}); not fitted")
        elif fit.asked:
            fit.notes.append(f"{cls}: asked for, but no scan point is labelled {cls}; not fitted")
    return chosen


def best_prototype(model, fit: FitRun, samples: GarmentSamples) -> np.ndarray:
    """The stored code (mean or a prototype) that explains the garment's samples best: the starting code."""
    params, body = fit.params, fit.body
    with torch.no_grad():
        shape = params.shape()
        points, target = samples.canonical_targets(body, shape, params.pose(), params.translation, model.pose_kind)
        clusters = model.clusters(body, shape).float()
    return best_stored_code(model, body, shape, points, target, clusters)
