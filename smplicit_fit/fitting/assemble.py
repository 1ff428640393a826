"""The fit's last run turned into an Outfit: everything back in the scan's own frame and units once, the
garments' metrics, the labels in the scan's vertex order, and the record of the run."""
import platform
import time

import numpy as np
import torch
from scipy.spatial import cKDTree

from .. import __version__
from ..garment_classes import IGNORE_LABEL, LABELS
from ..geometry.distance import MeshDistance
from ..geometry.transforms import apply_transform
from ..outfit import GarmentFit, Outfit
from .fit_run import FitRun
from .losses import surface_error_mm


def garment_metrics(mesh_vertices, mesh_faces, scan_points) -> dict:
    """Mean distances (mm) scan -> garment surface and garment -> scan points of its class."""
    to_garment = MeshDistance(mesh_vertices, mesh_faces).unsigned(scan_points)
    to_scan = cKDTree(scan_points).query(mesh_vertices, workers=-1)[0]
    return {
        "scan_to_garment_mm": float(1000 * to_garment.mean()),
        "scan_to_garment_median_mm": float(1000 * np.median(to_garment)),
        "garment_to_scan_mm": float(1000 * to_scan.mean()),
        "scan_points": int(len(scan_points)),
    }


def assemble(fit: FitRun) -> Outfit:
    """The Outfit of a finished run: body and garments posed in the scan's frame, canonical meshes as fitted."""
    to_scan = np.asarray(fit.scan.to_source, np.float64)
    params, body = fit.params, fit.body
    with torch.no_grad():
        shape, pose = params.shape(), params.pose()
        body_posed = body.forward(shape, pose, params.translation).vertices[0].numpy().astype(np.float64)
        body_canonical = body.canonical(shape, "t_pose")[0].numpy().astype(np.float64)
    labels = _scan_labels(fit)
    fits = [_garment_fit(fit, cls, canonical, posed, to_scan) for cls, (canonical, posed) in fit.meshes.items()]
    body_colours = None
    if fit.scan.colors is not None:
        own = fit.scan.labels if fit.labelled else labels  # a scan's own labels, where it has them
        body_colours = colours_by_label(body_posed, fit.scan.points, fit.scan.colors, own, LABELS["skin"])
        for garment, (_, posed) in zip(fits, fit.meshes.values()):
            garment.colours = colours_by_label(posed.vertices, fit.scan.points, fit.scan.colors, own,
                                               LABELS[garment.cls])
    return Outfit(body.name, shape[0].tolist(), pose[0].tolist(), params.translation[0].tolist(), to_scan,
                  apply_transform(to_scan, body_posed), body.faces, body_canonical, fits, labels,
                  _record(fit), body_colours)


def colours_by_label(vertices, scan_points, scan_colours, scan_labels, label: int) -> np.ndarray:
    """Colours (V, 3) uint8 for a fitted mesh (canonical frame) from the nearest coloured scan point of its own
    label (the body: skin; a garment: its class), or of any label where the scan has none of it: the parts
    the scan did not show (the body under clothes) take the colour of the nearest place it did."""
    pool = np.ones(len(scan_points), bool)
    if scan_labels is not None and np.any(scan_labels == label):
        pool = scan_labels == label
    _, nearest = cKDTree(scan_points[pool]).query(vertices, workers=-1)
    return np.asarray(scan_colours, np.uint8)[pool][nearest]


def _garment_fit(fit: FitRun, cls: str, canonical, posed, to_scan) -> GarmentFit:
    model = fit.models[cls]
    z = fit.params.codes[cls].detach()[0]
    metrics = garment_metrics(posed.vertices, posed.faces, fit.target.points[fit.target.class_points(cls)])
    metrics["surface_mm_start"] = fit.start_errors[cls]
    metrics["surface_mm_end"] = surface_error_mm(model, fit.body, fit.params, fit.check_samples[cls])
    return GarmentFit(cls, z.numpy().astype(np.float64).tolist(), model.cut_dim,
                      apply_transform(to_scan, posed.vertices), posed.faces, canonical.vertices, canonical.faces,
                      model.pose_kind, metrics)


def _scan_labels(fit: FitRun):
    """Labels in the scan's own vertex order (the nearest fitting point's), 255 on a support; None without."""
    target = fit.target
    if target.labels is None:
        return None
    labels = target.labels[cKDTree(target.points).query(fit.scan.points, workers=-1)[1]]
    if fit.support is not None:
        labels[fit.support] = IGNORE_LABEL
    return labels


def _record(fit: FitRun) -> dict:
    scan = fit.scan
    return {
        "recipe": fit.recipe.record(),
        "stages": [dict(r) for r in fit.reports],
        "notes": fit.notes,
        "seed": fit.seed,
        "source": str(scan.source),
        "scan_units": scan.units,
        "scan_up": scan.up,
        "seconds": time.perf_counter() - fit.started,
        "versions": {"smplicit_fit": __version__, "torch": torch.__version__, "python": platform.python_version()},
    }
