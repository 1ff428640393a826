"""The `segment` stage: labels for an unlabelled scan from the body fitted so far. By default the shipped
segmentation network labels the points (`segmentation`); `method = "rules"` uses the offset and body-part
rules (`fitting.segment`). A later segment stage replaces an earlier one's labels and notes: each body stage
in between fits the body under the clothes better. A scan with its own labels keeps them."""
import time

import numpy as np

from ...garment_classes import LABELS
from ...segmentation.predict import WEIGHTS, ScanGraph, load_segmenter, segment_scan_points
from .. import segment
from ..fit_run import FitRun, label_shares
from ..recipe import SegmentStage


def run(fit: FitRun, stage: SegmentStage) -> FitRun:
    if fit.labelled:
        return fit
    started = time.perf_counter()
    colours = fit.target.colors if stage.colours else None
    if stage.method == "model":
        labels, notes = _by_model(fit, stage, colours)
    else:
        labels, notes = segment.segment_scan(fit.body, fit.params, fit.target, colors=colours)
        notes = ["the scan has no labels: segmented it by rules on the fitted body (labels.npy)"] + notes
    labels, lower_notes = _lower_garment(fit, stage, labels)
    notes += lower_notes
    fit.notes[:] = [note for note in fit.notes if note not in fit.segment_notes] + notes
    fit.segment_notes = notes
    fit.segmented_by = stage.method
    fit.relabelled(labels)
    fit.report(stage, started, terms=label_shares(labels))
    return fit


def _by_model(fit: FitRun, stage: SegmentStage, colours):
    """The network's labels for the target's points, and notes."""
    segmenter = load_segmenter(stage.network or WEIGHTS)
    fit.segment_graph = ScanGraph.reused(fit.segment_graph, fit.target.points, fit.seed)
    labels, notes = segment_scan_points(fit.body, fit.params, fit.target.points, fit.target.normals, colours,
                                        segmenter, seed=fit.seed, graph=fit.segment_graph)
    colour_note = "with" if colours is not None else "without"
    return labels, [f"the scan has no labels: segmented it with the segmentation network, {colour_note} colour "
                    "(labels.npy)"] + notes


def _lower_garment(fit: FitRun, stage: SegmentStage, labels: np.ndarray):
    """Every lower-garment point given one class: the one the user named; with the rules, else the one whose
    model explains those points best (`segment.lower_garment_by_models`; the network decides that itself).
    The labels and a note."""
    asked = [c for c in ("pants", "skirt") if c in fit.asked]
    if len(asked) == 1:
        labels[np.isin(labels, [LABELS["pants"], LABELS["skirt"]])] = LABELS[asked[0]]
        return labels, []
    if stage.method == "model":
        return labels, []
    labels, errors = segment.lower_garment_by_models(fit.body, fit.params, fit.target, labels,
                                                     np.random.default_rng([fit.seed, 11]),
                                                     iterations=stage.lower_iterations, limit=stage.lower_points,
                                                     models=fit.candidates)
    if not errors:
        return labels, []
    chosen = min(errors, key=errors.get)
    scores = ", ".join(f"{c} model {e:.1f} mm" for c, e in errors.items())
    return labels, [f"lower garment taken as {chosen} (median error: {scores})"]
