"""The `layering` stage: a garment coming out through one worn over it is lowered under it (`layering`), in
the posed and the canonical meshes alike. Only with labels that came with the scan: where the fit segmented
it, patches of wrong labels would tuck a top into trousers patch by patch."""
import time

import numpy as np
import torch

from ...garments.generate import canonical_displacement
from .. import layering
from ..fit_run import FitRun
from ..recipe import LayeringStage


def run(fit: FitRun, stage: LayeringStage) -> FitRun:
    if not fit.labelled or len(fit.meshes) < 2:
        return fit
    started = time.perf_counter()
    params, body = fit.params, fit.body
    with torch.no_grad():
        shape, pose = params.shape(), params.pose()
        body_posed = body.forward(shape, pose, params.translation).vertices[0].numpy().astype(np.float64)
    moves = layering.tuck_under({cls: (posed.vertices, posed.faces) for cls, (_, posed) in fit.meshes.items()},
                                body_posed, body.faces, fit.target.points, fit.target.labels, gap=stage.gap)
    moved = 0
    for cls, move in moves.items():
        distance = np.linalg.norm(move, axis=1)
        if not distance.any():
            continue
        canonical, posed = fit.meshes[cls]
        canonical.vertices = canonical.vertices + canonical_displacement(fit.models[cls], body, canonical, move, shape,
                                                                         pose, params.translation, posed.pose_maps)
        posed.vertices = posed.vertices + move
        moved += int(np.sum(distance > 0))
        fit.notes.append(f"{cls}: {np.mean(distance > 0):.1%} of its vertices lowered under the garment worn over "
                         f"them (up to {1000 * distance.max():.0f} mm)")
    fit.report(stage, started, terms={"vertices_lowered": moved})
    return fit
