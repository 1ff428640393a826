"""The `hair` stage: long hair over the back of an unlabelled scan, which the body parts give to the top,
taken as hair where it lies outside the top's surface (`segment.long_hair_by_models`). Run once, just before
the garments are chosen: earlier, the changed labels would move the body fitted under the clothes."""
import time

import numpy as np

from .. import segment
from ..fit_run import FitRun
from ..recipe import HairStage


def run(fit: FitRun, stage: HairStage) -> FitRun:
    if fit.labelled or (fit.asked and "hair" not in fit.asked) \
            or (fit.segmented_by == "model" and not stage.after_model):
        return fit
    started = time.perf_counter()
    labels, count = segment.long_hair_by_models(fit.body, fit.params, fit.target, fit.target.labels,
                                                np.random.default_rng([fit.seed, 12]), iterations=stage.iterations,
                                                limit=stage.points, models=fit.candidates, drop=stage.drop,
                                                margin=stage.margin)
    if count:
        fit.notes.append(f"long hair: {count} points over the back lie outside the top's surface and are taken as hair")
        fit.relabelled(labels)
    fit.report(stage, started, terms={"hair_points": count})
    return fit
