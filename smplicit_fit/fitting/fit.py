"""fit_scan: from a scan of a dressed person to a fitted body and a separate mesh for every garment (paper
Sec. 4.2). The recipe is the whole schedule: the scan is read and checked here, each stage runs in turn on
the FitRun (`fitting.stages`), and `assemble` writes the result back in the scan's frame."""
import numpy as np
import torch

from ..body import load_body_model
from ..determinism import deterministic_kernels
from ..errors import InputError
from ..garment_classes import CLASSES, LABELS
from ..garments.model import model_for
from ..outfit import Outfit
from ..scans import read_scan
from .assemble import assemble
from .fit_run import FitRun
from .inputs import check_person, check_recipe_labels, joint_targets, without_support
from .losses import BodyTerms
from .recipe import Recipe, load_recipe
from .stages import RUNNERS
from .state import FitState
from .target import ScanTarget


@deterministic_kernels()
def fit_scan(scan_path=None, *, scan=None, recipe=None, garments=None, labels=None, joints=None, up=None, units=None,
             seed: int = 0, body_spec: str = "anny", progress=None, models=None, silhouettes=None) -> Outfit:
    """Fit body and garments to a scan file (PLY, OBJ, OFF, STL; mesh or point cloud) or an already read `scan`.

    recipe: a Recipe, a shipped recipe's name ('scan', 'scan-fast'), a TOML file or an outfit.json to re-run.
    garments: classes to fit (default: from the labels, or found by segmenting the scan). labels: a .npy or
    text file of per-vertex labels (0 skin, 1 upper, 2 pants, 3 skirt, 4 shoes, 5 hair). joints: named 3D
    joints in the scan's frame (dict or JSON file). up, units: override the reader's detection. progress: a
    callable (stage name, iteration, iterations, loss or None) for display. models: class -> GarmentModel
    to use instead of the shipped ones (trained on `body_spec`'s body; `read_garment_models` reads them).
    silhouettes: a photo set's registered views and person masks, for the recipe's silhouette terms.
    Returns the Outfit: body and garments posed in the scan's frame and units, canonical meshes, metrics.
    """
    torch.manual_seed(seed)
    recipe = recipe if isinstance(recipe, Recipe) else load_recipe(recipe)
    if scan is None:
        scan = read_scan(scan_path, labels=labels, up=up, units=units, seed=seed)
    check_person(scan)
    check_recipe_labels(scan, recipe)
    fit = start_run(scan, recipe, seed, load_body_model(body_spec), garments, joints, models, silhouettes)
    fit.progress = progress
    for stage in recipe.stages:
        fit = RUNNERS[stage.kind](fit, stage)
    return assemble(fit)


def start_run(scan, recipe: Recipe, seed: int, body, garments=None, joints=None, models=None,
              silhouettes=None) -> FitRun:
    """The FitRun before its first stage: every garment model the fit may use loaded and checked (a body the
    models were not trained on is refused here, not after the body stages), the target subsampled and
    without any support, the body at rest."""
    unknown = [c for c in garments or () if c not in CLASSES]
    if unknown:
        raise InputError(f"unknown garment class(es) {', '.join(unknown)}; choose from {', '.join(CLASSES)}")
    notes = list(scan.notes)
    if garments:
        usable = garments
    elif scan.labels is not None:
        usable = [c for c in CLASSES if np.any(scan.labels == LABELS[c])]
    else:
        usable = CLASSES
    candidates = {cls: model_for(cls, body, models) for cls in usable}
    target = ScanTarget.from_scan(scan, recipe.max_points, seed)
    if len(scan.points) > recipe.max_points:
        notes.append(f"{len(scan.points)} points: fitted on {recipe.max_points} of them (seed {seed})")
    target, support = without_support(scan, target, notes)
    # Until the scan is segmented every point may be skin: the robust skin term pulls the body towards the
    # scan and the inside term keeps it under the clothes, where counting every point as cloth would leave
    # the body free to shrink inside the scan.
    terms_target = target if target.labels is not None else \
        target.with_labels(np.full(len(target.points), LABELS["skin"], np.uint8))
    body_terms = BodyTerms(body, terms_target, joint_targets(body, joints, scan), shape_mean=body.default_shape()[0],
                           silhouettes=silhouettes)
    return FitRun(body, recipe, seed, scan, target, FitState.start(body), body_terms, candidates,
                  asked=tuple(garments or ()), support=support, notes=notes)
