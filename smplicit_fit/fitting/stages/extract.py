"""The `extract` stage: each fitted garment's mesh by coarse-to-fine marching cubes in its canonical pose,
then posed with the body's skinning; a garment the fit found itself that the scan shows as cloth under too
little of its surface is not written (the models complete whatever they are given: a few patches of bare
leg taken for cloth would become whole trousers)."""
import time

import numpy as np
import torch

from ...garment_classes import LABELS
from ...garments.generate import garment_mesh, pose_mesh
from .. import segment
from ..fit_run import FitRun
from ..parallel import side_by_side
from ..recipe import ExtractStage


def run(fit: FitRun, stage: ExtractStage) -> FitRun:
    if not fit.models:
        return fit
    started = time.perf_counter()
    params, body = fit.params, fit.body
    with torch.no_grad():
        shape, pose = params.shape(), params.pose()

    def extraction(model):
        code = params.codes[model.cls].detach()[0]

        def task(here):
            canonical = garment_mesh(model, body, shape, code, resolution=stage.resolution)
            posed = pose_mesh(model, body, canonical, shape, pose, params.translation) if len(canonical.faces) else None
            return canonical, posed
        return task

    # Side by side, one thread each: two extractions (and their posing, a second a garment) on two cores finish
    # sooner than one on two threads.
    meshes = side_by_side([extraction(model) for model in fit.models.values()])
    fit.meshes = {}
    for cls, (canonical, posed) in zip(fit.models, meshes):
        if len(canonical.faces) == 0:
            fit.notes.append(f"{cls}: the fitted code gives no surface; not written")
            continue
        fit.meshes[cls] = (canonical, posed)
    if not fit.labelled:
        fit.target = drop_unseen(fit.meshes, fit.target, fit.notes, fit.asked, stage.min_clothed_share)
    fit.report(stage, started, terms={"garments": len(fit.meshes)})
    return fit


def drop_unseen(meshes: dict, target, notes: list, asked=(), min_share: float = 0.5):
    """The target with the points of every self-found garment (not in `asked`) that the scan shows as cloth
    under less than `min_share` of its fitted surface (`segment.clothed_share`) labelled skin; those garments
    removed from `meshes` (class -> (canonical, posed) GarmentMesh), in place, with a note each."""
    labels = target.labels
    for cls in [c for c in meshes if c not in asked]:
        share = segment.clothed_share(meshes[cls][1].vertices, target)
        if share >= min_share:
            continue
        del meshes[cls]
        points = labels == LABELS[cls]
        labels = np.where(points, LABELS["skin"], labels).astype(np.uint8)
        notes.append(f"{cls}: not written: the scan shows clothing under only {share:.0%} of the fitted {cls} "
                     f"(at least {min_share:.0%} needed); its {int(points.sum())} points labelled skin")
    return target.with_labels(labels)
