"""Scoring one scan with every method in the same run: body only, body + offsets, smplicit-fit (default and
fast recipes), and smplicit-fit on the scan without its labels (default recipe: the segmentation finds them;
its garments are scored against the true labels, so the cost of having no labels shows per class). Each
method's per-class surface is what it offers as that garment: smplicit-fit its garment mesh; the baselines the
part of their surface whose nearest scan point carries the class's label."""
import dataclasses
import time

import numpy as np
from scipy.spatial import cKDTree

from ..garment_classes import CLASSES, IGNORE_LABEL, LABELS
from ..geometry.transforms import apply_transform
from . import metrics
from .baselines import fit_offsets

METHODS = ("body only", "body + offsets", "smplicit-fit", "smplicit-fit unlabelled", "smplicit-fit fast")


def class_region_faces(vertices, faces, scan_points, scan_labels, cls):
    """Faces of a whole-body surface that stand for garment `cls`: their centre's nearest scan point has its label."""
    centres = vertices[faces].mean(1)
    _, nearest = cKDTree(scan_points).query(centres, workers=-1)
    return faces[scan_labels[nearest] == LABELS[cls]]


def score_surface_per_class(vertices, faces, scan_points, scan_labels, classes, per_class_meshes=None):
    """Per class: mean distance (mm) scan points -> surface, and surface -> scan points."""
    scores = {}
    for cls in classes:
        points = scan_points[scan_labels == LABELS[cls]]
        if per_class_meshes is not None:
            if cls not in per_class_meshes:
                scores[cls] = {"to_surface_mm": None, "to_scan_mm": None, "missing": True}
                continue
            v, f = per_class_meshes[cls]
        else:
            v, f = vertices, class_region_faces(vertices, faces, scan_points, scan_labels, cls)
        scores[cls] = {
            "to_surface_mm": metrics.mean_mm(metrics.points_to_surface(points, v, f)) if len(f) else None,
            "to_scan_mm": metrics.mean_mm(metrics.surface_to_points(v, f, points)) if len(f) else None,
        }
    return scores


def evaluate_scan(scan, truth_body_vertices, truth_classes, fit, recipes=("scan", "scan-fast"), seed=0):
    """All methods on one scan (a Scan read by the project's reader, labels set). Returns a dict per method.

    fit: a callable (scan, recipe name) -> Outfit, the same for both smplicit-fit recipes."""
    labels = scan.labels
    classes = [c for c in CLASSES if np.sum(labels == LABELS[c]) >= 200]
    results = {}
    outfits = {}
    unlabelled = dataclasses.replace(scan, labels=None)
    runs = (("smplicit-fit", recipes[0], scan), ("smplicit-fit unlabelled", recipes[0], unlabelled),
            ("smplicit-fit fast", recipes[1], scan))
    for method, recipe, given in runs:
        started = time.perf_counter()
        outfit = fit(given, recipe)
        seconds = time.perf_counter() - started
        outfits[method] = outfit
        to_canonical = np.linalg.inv(outfit.to_scan)
        meshes = {g.cls: (apply_transform(to_canonical, g.vertices), g.faces) for g in outfit.garments}
        body = apply_transform(to_canonical, outfit.body_vertices)
        results[method] = {
            "seconds": seconds,
            "classes": score_surface_per_class(None, None, scan.points, labels, classes, meshes),
            "body_error_mm": (
                metrics.vertex_error_mm(body, truth_body_vertices) if truth_body_vertices is not None else None
            ),
            "fitted": sorted(meshes),
            "missed": sorted(set(truth_classes) - set(meshes)),
            "hallucinated": sorted(set(meshes) - set(truth_classes)),
        }
        if given is unlabelled:
            known = labels != IGNORE_LABEL
            results[method]["label_accuracy"] = float(np.mean(outfit.labels[known] == labels[known]))
    default = outfits["smplicit-fit"]
    to_canonical = np.linalg.inv(default.to_scan)
    body = apply_transform(to_canonical, default.body_vertices)
    body_seconds = sum(s["seconds"] for s in default.info["stages"] if s["kind"] in ("placement", "body"))
    results["body only"] = {
        "seconds": body_seconds,
        "classes": score_surface_per_class(body, default.body_faces, scan.points, labels, classes),
        "body_error_mm": results["smplicit-fit"]["body_error_mm"],
    }
    started = time.perf_counter()
    displaced = fit_offsets(body, default.body_faces, scan.points, seed=seed)
    results["body + offsets"] = {
        "seconds": body_seconds + time.perf_counter() - started,
        "classes": score_surface_per_class(displaced, default.body_faces, scan.points, labels, classes),
        "body_error_mm": results["smplicit-fit"]["body_error_mm"],
    }
    return results, outfits
