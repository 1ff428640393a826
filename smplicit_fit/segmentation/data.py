"""The segmentation's training examples: coloured wardrobe scans with a scanner's faults, their bodies fitted
by the fit's own body stages, as the segment stages see them.

Each example is one wardrobe scan (`wardrobe.scans.make_scan` with colours, noise, holes, gaps under the
arms and between the legs, missing soles, a floor patch or pedestal, now and then a bare torso or bare legs),
read back from its PLY as a user's scan is, and fitted unlabelled by the recipe's body stages up to its first
segment stage: the features there are the first segmentation's input. The body is then fitted again under
the true labels (the recipe's next body stage), as the second segmentation sees it after a good first one.
The example keeps both feature sets, the shared neighbour graph and the true labels of the fitted points.

    <folder>/scan_000/              the wardrobe scan (`write_scan_folder`: scan.ply with labels and colours)
    <folder>/example_000.npz        first, second (N, F) float16; neighbours (N, K) int32; labels (N,) uint8
    <folder>/made-with.json         the data settings it was made with
"""
import dataclasses
import os
from dataclasses import dataclass

import numpy as np
import torch
from scipy.spatial import cKDTree

from ..body import load_body_model
from ..fitting.fit import start_run
from ..fitting.recipe import load_recipe
from ..fitting.stages import RUNNERS
from ..scans import read_scan
from ..wardrobe import scans as wardrobe_scans
from ..wardrobe.dataset import parallel_map
from ..wardrobe.scan_folder import write_scan_folder
from ..wardrobe.storage import read_npz, write_npz
from .features import scan_features


@dataclass
class SegmentData:
    """How the training scans are made (every option drawn per scan from the seed)."""

    scans: int = 400
    seed: int = 301  # benchmarks hold out other seeds
    vertices: int = 30000
    poisson_depth: int = 8
    noise: float = 0.002  # metres: each scan's noise is drawn up to this
    holes: int = 3  # each scan has up to this many random holes
    support_probability: float = 0.35
    armpit_hole_probability: float = 0.3
    crotch_hole_probability: float = 0.3
    missing_soles_probability: float = 0.3
    bare_upper_probability: float = 0.1
    bare_lower_probability: float = 0.12
    two_layers_probability: float = 0.2
    skirt_probability: float = 0.3
    recipe: str = "scan"  # the fit recipe whose body stages fit the bodies


def scan_options(data: SegmentData, rng: np.random.Generator) -> wardrobe_scans.ScanOptions:
    """One scan's options: the fixed ones from `data`, noise and hole count drawn."""
    return wardrobe_scans.ScanOptions(
        target_vertices=data.vertices, poisson_depth=data.poisson_depth, noise=float(rng.uniform(0, data.noise)),
        holes=int(rng.integers(0, data.holes + 1)), colour=True, support_probability=data.support_probability,
        armpit_hole_probability=data.armpit_hole_probability, crotch_hole_probability=data.crotch_hole_probability,
        missing_soles_probability=data.missing_soles_probability,
        bare_upper_probability=data.bare_upper_probability, bare_lower_probability=data.bare_lower_probability,
        two_layers_probability=data.two_layers_probability, skirt_probability=data.skirt_probability)


def body_stages(recipe):
    """(stages before the recipe's first segment stage, the body stage after it)."""
    stages = recipe.stages
    first = next(k for k, stage in enumerate(stages) if stage.kind == "segment")
    after = next(stage for stage in stages[first:] if stage.kind == "body")
    return stages[:first], after


def fitted_example(body, scan, recipe_name: str, seed: int):
    """(first features, second features, true labels (N,)) of a read scan with labels: its body fitted
    unlabelled by the recipe's first body stages, then under its true labels by the next body stage."""
    recipe = load_recipe(recipe_name)
    before, after = body_stages(recipe)
    fit = start_run(dataclasses.replace(scan, labels=None), recipe, seed, body, garments=[])
    for stage in before:
        fit = RUNNERS[stage.kind](fit, stage)
    target = fit.target
    labels = scan.labels[cKDTree(scan.points).query(target.points)[1]]
    first = scan_features(body, fit.params, target.points, target.normals, target.colors, workers=1)
    fit.relabelled(labels)
    fit = RUNNERS[after.kind](fit, after)
    second = scan_features(body, fit.params, target.points, target.normals, target.colors, workers=1)
    return first, second, labels


def _make_one(task):
    body_spec, data, folder, k = task
    torch.set_num_threads(1)
    body = load_body_model(body_spec)
    rng = np.random.default_rng([data.seed, k])
    made = wardrobe_scans.make_scan(body, rng, scan_options(data, rng))
    scan_dir = os.path.join(folder, f"scan_{k:03d}")
    write_scan_folder(scan_dir, made, body.name, seed=[data.seed, k])
    scan = read_scan(os.path.join(scan_dir, "scan.ply"))
    first, second, labels = fitted_example(body, scan, data.recipe, seed=k)
    write_npz(os.path.join(folder, f"example_{k:03d}.npz"), {
        "first": first.values.astype(np.float16), "second": second.values.astype(np.float16),
        "neighbours": first.neighbours.astype(np.int32), "labels": labels.astype(np.uint8)})
    return k


def make_examples(data: SegmentData, folder: str, body_spec: str = "anny", jobs: int = 2, on_progress=None):
    """Every example the data settings give, in `jobs` processes; those already made are kept (resumable)."""
    os.makedirs(folder, exist_ok=True)
    tasks = [(body_spec, data, folder, k) for k in range(data.scans)
             if not os.path.isfile(os.path.join(folder, f"example_{k:03d}.npz"))]
    if on_progress and data.scans - len(tasks):
        on_progress(data.scans - len(tasks))
    for _ in parallel_map(_make_one, tasks, jobs):
        if on_progress:
            on_progress(1)


def read_example(folder: str, k: int) -> dict:
    return read_npz(os.path.join(folder, f"example_{k:03d}.npz"))
