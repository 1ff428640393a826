"""FitRun: what a fit's stages hand each other, from the prepared scan to the extracted meshes."""
import time
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from ..garment_classes import LABELS
from .losses import BodyTerms
from .recipe import Recipe
from .state import FitState
from .target import ScanTarget

# The stage kinds whose reports key the random streams of later stages (`FitRun.stream_index`).
STREAM_KINDS = ("placement", "body", "segment", "garments")


class StageReport(dict):
    """What a stage did: name, kind, iterations run, first and final loss, per-term final values, seconds."""


@dataclass
class FitRun:
    """Everything a fit's stages read and write. Each stage kind's `run(fit, stage) -> fit` takes it and
    returns it, changed; `fitting.assemble` turns the last one into an Outfit.

    Points are in the canonical frame (metres, y up, facing +z) throughout; `scan.to_source` (4, 4) is the
    one map back to the scan file's frame and units, set when the scan is read and composed with a half turn
    once if the placement finds the person upside down.
    """

    body: object  # BodyModel
    recipe: Recipe
    seed: int
    scan: object  # scans.Scan: every vertex (V, 3), its labels or None, to_source, units, up, source
    target: ScanTarget  # the fitting points: subsampled, any support removed, labelled once segmented
    params: FitState  # body shape, pose, translation and garment codes being fitted
    body_terms: BodyTerms  # the body stages' losses over the target as labelled now
    candidates: dict  # class -> GarmentModel: every model the fit may use, loaded and checked up front
    asked: tuple = ()  # garment classes the user named (empty: from the labels or the segmentation)
    support: np.ndarray | None = None  # (V,) bool: scan vertices on a pedestal or floor, left out
    progress: Callable | None = None  # (stage name, iteration, iterations, loss or None) for display
    models: dict = field(default_factory=dict)  # class -> GarmentModel being fitted (set by `choose`)
    check_samples: dict = field(default_factory=dict)  # class -> GarmentSamples for the start/end surface error
    start_errors: dict = field(default_factory=dict)  # class -> mm, Eq. 5's surface term at the starting code
    meshes: dict = field(default_factory=dict)  # class -> (canonical, posed) GarmentMesh (set by `extract`)
    notes: list = field(default_factory=list)
    segment_notes: list = field(default_factory=list)  # the latest segmentation's notes (also in `notes`)
    segmented_by: str = ""  # the latest segment stage's method: "model" or "rules" ("" before one, or labelled)
    segment_graph: object = None  # segmentation.predict.ScanGraph of the target: made once, for every segment stage
    reports: list = field(default_factory=list)
    started: float = field(default_factory=time.perf_counter)

    @property
    def labelled(self) -> bool:
        """Whether the scan came with labels: they are kept, and the stages that label a scan do nothing."""
        return self.scan.labels is not None

    def stream_index(self) -> int:
        """How many placement, body, segment and garment stages have run: the key of a stage's random
        streams, so that a stage draws the same samples whatever other stages a recipe adds."""
        return sum(report["kind"] in STREAM_KINDS for report in self.reports)

    def report(self, stage, started: float, **values) -> None:
        """Record a stage that runs no optimiser, and show it as done."""
        self.reports.append(StageReport(name=stage.name, kind=stage.kind, iterations=values.pop("iterations", 0),
                                        first_loss=None, final_loss=None, terms=values.pop("terms", {}),
                                        seconds=time.perf_counter() - started, **values))
        if self.progress:
            self.progress(stage.name, 0, 0, None)  # no steps to count

    def relabelled(self, labels: np.ndarray) -> None:
        """New labels for the target, and the body terms that follow them."""
        self.target = self.target.with_labels(labels)
        terms = self.body_terms
        self.body_terms = BodyTerms(self.body, self.target, terms.joints, terms.shape_mean, terms.silhouettes)


def label_shares(labels: np.ndarray) -> dict:
    """Share of the fitted points per label, for a labelling stage's report."""
    return {name: float(np.mean(labels == value)) for name, value in LABELS.items() if np.any(labels == value)}
