"""The `relabel` stage: the fitted garment models refine self-found labels (`segment.relabel_by_models`);
a scan with its own labels keeps them."""
import time

from .. import segment
from ..fit_run import FitRun
from ..recipe import RelabelStage


def run(fit: FitRun, stage: RelabelStage) -> FitRun:
    if fit.labelled or not fit.models \
            or (fit.segmented_by == "model" and not stage.after_model):
        return fit
    started = time.perf_counter()
    fit.relabelled(segment.relabel_by_models(fit.body, fit.params, fit.target, fit.target.labels, fit.models,
                                             margin=stage.margin))
    fit.report(stage, started)
    return fit
