"""Fitting recipes: a TOML list of named stages, each naming its free parameters, losses with weights, the
optimiser's learning rate and schedule, its iterations and an optional stopping tolerance (DESIGN 8).

There is one path from a recipe field to the code that uses it: `Stage.kind` selects the stage function in
`fitting.stages`, `Stage.free` the parameter groups of `FitState`, `Stage.weights` the terms in
`fitting.losses` of that kind. Unknown keys and wrong types are one-line errors naming the key.
"""
from dataclasses import dataclass, field

from ..config import load_toml
from ..errors import InputError
from ..resources import recipe_path

STAGE_KINDS = ("global", "body", "segment", "garments")
FREE_PARAMETERS = ("orientation", "translation", "shape", "pose", "z")
BODY_TERMS = ("skin", "inside", "garment_attract", "coverage", "joints", "pose_prior", "shape_prior")
GARMENT_TERMS = ("surface", "free_space", "false_cloth", "latent", "pose_prior", "skin", "inside")
SCHEDULES = ("constant", "linear", "cosine")


@dataclass
class Stage:
    name: str
    kind: str  # global | body | segment (unlabelled scans: label them from the body fitted so far) | garments
    free: list[str] = field(default_factory=list)
    iterations: int = 100
    lr: float = 0.02
    schedule: str = "constant"  # learning rate over the stage: constant, linear (to 10%), cosine (to 10%)
    tolerance: float = 0.0  # stop when the loss improves by less than this fraction over 20 iterations
    points: int = 4000  # scan points per iteration (per garment for garment stages)
    weights: dict[str, float] = field(default_factory=dict)
    robust_scale: float = 0.03  # body stages: metres beyond which distances count less (Geman-McClure)
    hypotheses: int = 1  # body stages: 2 also tries the person turned round (front/back), keeping the better
    starts: int = 12  # global stage: yaw starts per up-axis hypothesis
    evaluations: int = 60  # global stage: local (BOBYQA) evaluations per kept start


@dataclass
class Recipe:
    name: str = "scan"
    max_points: int = 60000  # scans larger than this are subsampled (fixed seed) for fitting
    free_space_ratio: float = 0.5  # free-space samples per surface sample in garment stages
    resolution: int = 256  # effective marching-cubes resolution of the final garment meshes
    min_garment_points: int = 200  # fewer labelled points than this: the garment is not fitted (noted)
    stages: list[Stage] = field(default_factory=list)


def validate(recipe: Recipe, source: str) -> Recipe:
    if not recipe.stages:
        raise InputError(f"{source}: the recipe has no stages")
    for k, stage in enumerate(recipe.stages):
        where = f"{source}: stages[{k}] ({stage.name})"
        if stage.kind not in STAGE_KINDS:
            raise InputError(f"{where}.kind: {stage.kind!r} is not one of {', '.join(STAGE_KINDS)}")
        for name in stage.free:
            if name not in FREE_PARAMETERS:
                raise InputError(f"{where}.free: unknown parameter {name!r} (known: {', '.join(FREE_PARAMETERS)})")
        terms = BODY_TERMS if stage.kind == "body" else GARMENT_TERMS if stage.kind == "garments" else ()
        for term in stage.weights:
            if term not in terms:
                raise InputError(f"{where}.weights: unknown term {term!r} for a {stage.kind} stage (known: {', '.join(terms)})")
        if stage.schedule not in SCHEDULES:
            raise InputError(f"{where}.schedule: {stage.schedule!r} is not one of {', '.join(SCHEDULES)}")
        if stage.iterations < 0 or stage.lr <= 0 or stage.points < 100:
            raise InputError(f"{where}: iterations must be >= 0, lr > 0 and points >= 100")
    return recipe


def load_recipe(path_or_name: str | None) -> Recipe:
    """A recipe from a file path, or by name ('scan', 'scan-fast') from the shipped recipes."""
    name = path_or_name or "scan"
    path = recipe_path(f"{name}.toml") if name in ("scan", "scan-fast") else name
    return validate(load_toml(path, Recipe), path)


def learning_rate(stage: Stage, iteration: int) -> float:
    import math

    t = iteration / max(1, stage.iterations)
    if stage.schedule == "linear":
        return stage.lr * (1 - 0.9 * t)
    if stage.schedule == "cosine":
        return stage.lr * (0.1 + 0.45 * (1 + math.cos(math.pi * t)))
    return stage.lr
