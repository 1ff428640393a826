"""Fitting recipes: the whole schedule of a fit as a TOML list of named stages (DESIGN 8).

Each stage kind has its own record below, with its fields and their documented defaults, and one module
in `fitting.stages` with one entry point `run(fit, stage) -> fit`. A field that the stage's kind does not
have is a one-line error naming it, as are an unknown kind, term or parameter and a wrong type. The path
from a field to the code that uses it is one step: `kind` picks the module (`fitting.stages.RUNNERS`),
`free` the parameter groups of `FitState`, `weights` the terms in `fitting.losses`.
"""
import dataclasses
import json
import math
import os
from dataclasses import dataclass, field
from typing import Union

from ..config import from_dict, read_toml
from ..errors import InputError
from ..resources import recipe_path

SHIPPED_RECIPES = ("scan", "scan-fast", "photos", "photos-fast")
FREE_PARAMETERS = ("orientation", "translation", "shape", "pose", "z")
BODY_TERMS = ("skin", "inside", "garment_attract", "coverage", "joints", "pose_prior", "shape_prior", "silhouette",
              "silhouette_coverage")
GARMENT_TERMS = ("surface", "free_space", "false_cloth", "latent", "pose_prior", "skin", "inside", "silhouette")
SCHEDULES = ("constant", "linear", "cosine")
SEGMENT_METHODS = ("model", "rules")


@dataclass
class PlacementStage:
    """Facing (any yaw, either way up), position, height and arms by a derivative-free search (nlopt)."""

    name: str
    kind: str = "placement"
    starts: int = 12  # yaw starts per up-axis hypothesis
    evaluations: int = 60  # local (BOBYQA) evaluations per kept start
    flip_margin: float = 0.8  # turning the person over must bring the cost below this share of upright's
    reach_margin: float = 0.08  # metres the scan must reach beyond an arm before that arm is raised to it
    reach_miss: float = 0.15  # metres: farther than this from every hand position tried, no hand is there


@dataclass
class OptimisedStage:
    """Fields shared by the stages that run Adam over named parameter groups."""

    name: str
    kind: str
    free: list[str] = field(default_factory=list)  # parameter groups: orientation, translation, shape, pose, z
    iterations: int = 100
    lr: float = 0.02
    schedule: str = "constant"  # learning rate over the stage: constant, linear (to 10%), cosine (to 10%)
    tolerance: float = 0.0  # stop when the loss improves by less than this fraction over 20 iterations
    warmup: int = 0  # iterations over which the learning rate ramps up to the schedule's (`learning_rate`)
    points: int = 4000  # scan points per iteration (per garment in garment stages)
    weights: dict[str, float] = field(default_factory=dict)  # term -> weight (BODY_TERMS or GARMENT_TERMS)


@dataclass
class BodyStage(OptimisedStage):
    """Body shape and pose on the clothing-aware Chamfer (paper Sec. 4.2, first step)."""

    kind: str = "body"
    robust_scale: float = 0.03  # metres beyond which distances count less (Geman-McClure)
    hypotheses: int = 1  # 2 also fits the person turned round (front/back), keeping the better


@dataclass
class GarmentStage(OptimisedStage):
    """All garments' codes jointly on unposed scan points (paper Eq. 5), the body optionally free."""

    kind: str = "garments"


@dataclass
class SegmentStage:
    """Skin and garment labels for an unlabelled scan from the body fitted so far (a labelled scan keeps its
    labels). A later segment stage replaces an earlier one's labels."""

    name: str
    kind: str = "segment"
    method: str = "model"  # model: the shipped segmentation network (`segmentation`); rules: offsets and body parts
    network: str = ""  # a segmentation network file (`smplicit-fit train segment`) instead of the shipped one
    # rules: code iterations of each lower-garment model when telling pants from a skirt, and the points they use
    lower_iterations: int = 40
    lower_points: int = 3000
    colours: bool = True  # use the scan's colours where it has them


@dataclass
class HairStage:
    """Long hair over the back, which the body parts give to the top, taken as hair where it lies outside the
    top's surface fitted without it (unlabelled scans whose head has hair)."""

    name: str
    kind: str = "hair"
    iterations: int = 60  # code iterations of the top fitted without the back
    points: int = 3000  # scan points that fit uses
    drop: float = 0.30  # metres under the neck joint down to which the back is left out of it
    margin: float = 0.006  # metres outside that surface beyond which a back point is hair
    after_model: bool = False  # also on labels the segmentation network gave (it finds long hair itself)


@dataclass
class ChooseStage:
    """Which garments to fit (those named, else every labelled class with enough points) and the stored code
    (mean or prototype) each starts from."""

    name: str
    kind: str = "choose"
    min_points: int = 200  # fewer labelled points than this: the garment is not fitted (noted)
    start_points: int = 4000  # scan points per garment that choose the starting code


@dataclass
class RelabelStage:
    """The fitted garment models refine self-found labels (a labelled scan keeps its labels)."""

    name: str
    kind: str = "relabel"
    margin: float = 0.006  # metres beyond the threshold within which a point is a garment's
    after_model: bool = False  # also on labels the segmentation network gave


@dataclass
class ExtractStage:
    """Garment meshes by coarse-to-fine marching cubes, posed; a self-found garment the scan shows as cloth
    under too little of its surface is not written."""

    name: str
    kind: str = "extract"
    resolution: int = 256  # effective marching-cubes resolution of the written garments
    min_clothed_share: float = 0.5  # self-found garments under a smaller share of scanned cloth are dropped


@dataclass
class LayeringStage:
    """A garment coming out through one worn over it is lowered under it (scans with their own labels)."""

    name: str
    kind: str = "layering"
    gap: float = 0.0015  # metres between the inner garment and the outer one's inner side


Stage = Union[PlacementStage, BodyStage, GarmentStage, SegmentStage, HairStage, ChooseStage, RelabelStage,
              ExtractStage, LayeringStage]
STAGE_TYPES = {t.__dataclass_fields__["kind"].default: t for t in Stage.__args__}
# Kinds that need an earlier one: a stage of the key's kind can only follow a stage of the value's kind.
NEEDS = {"hair": "segment", "garments": "choose", "relabel": "choose", "extract": "choose", "layering": "extract"}


@dataclass
class Recipe:
    """A named schedule: scan-level settings, then the stages in the order they run."""

    name: str = "scan"
    max_points: int = 60000  # scans larger than this are subsampled (fixed seed) for fitting
    free_space_ratio: float = 0.5  # free-space samples per surface sample in garment stages
    stages: list = field(default_factory=list)  # of the *Stage records above

    def record(self) -> dict:
        """The whole resolved recipe as plain data (outfit.json keeps it; `load_recipe` reads it back)."""
        return dataclasses.asdict(self)


def recipe_from_dict(data: dict, source: str) -> Recipe:
    """A checked Recipe from parsed TOML or JSON; errors name `source` and the key."""
    if not isinstance(data, dict):
        raise InputError(f"{source}: a recipe is a table of settings and [[stages]]")
    data = dict(data)
    tables = data.pop("stages", [])
    try:
        recipe = from_dict(Recipe, data)
        if not isinstance(tables, list):
            raise InputError("stages: expected a list of tables")
        recipe.stages = [_stage_from_dict(table, f"stages[{k}]") for k, table in enumerate(tables)]
    except InputError as error:
        raise InputError(f"{source}: {error}")
    return validate(recipe, source)


def _stage_from_dict(table, where: str):
    if not isinstance(table, dict):
        raise InputError(f"{where}: expected a table")
    kind = table.get("kind")
    if kind not in STAGE_TYPES:
        raise InputError(f"{where}.kind: {kind!r} is not one of {', '.join(STAGE_TYPES)}")
    return from_dict(STAGE_TYPES[kind], table, where)


def validate(recipe: Recipe, source: str) -> Recipe:
    """The recipe if its stages make sense together; otherwise a one-line error naming the stage."""
    if not recipe.stages:
        raise InputError(f"{source}: the recipe has no stages")
    seen = set()
    for k, stage in enumerate(recipe.stages):
        where = f"{source}: stages[{k}] ({stage.name})"
        if stage.kind in NEEDS and NEEDS[stage.kind] not in seen:
            raise InputError(f"{where}: a {stage.kind} stage needs a {NEEDS[stage.kind]} stage before it")
        seen.add(stage.kind)
        if isinstance(stage, SegmentStage) and stage.method not in SEGMENT_METHODS:
            raise InputError(f"{where}.method: {stage.method!r} is not one of {', '.join(SEGMENT_METHODS)}")
        if isinstance(stage, OptimisedStage):
            _validate_optimised(stage, where)
    return recipe


def _validate_optimised(stage: OptimisedStage, where: str) -> None:
    for name in stage.free:
        if name not in FREE_PARAMETERS:
            raise InputError(f"{where}.free: unknown parameter {name!r} (known: {', '.join(FREE_PARAMETERS)})")
    terms = BODY_TERMS if stage.kind == "body" else GARMENT_TERMS
    for term in stage.weights:
        if term not in terms:
            raise InputError(f"{where}.weights: unknown term {term!r} for a {stage.kind} stage "
                             f"(known: {', '.join(terms)})")
    if stage.schedule not in SCHEDULES:
        raise InputError(f"{where}.schedule: {stage.schedule!r} is not one of {', '.join(SCHEDULES)}")
    if stage.iterations < 0 or stage.lr <= 0 or stage.points < 100:
        raise InputError(f"{where}: iterations must be >= 0, lr > 0 and points >= 100")
    if stage.warmup < 0:  # one longer than the stage is kept: a recipe shortened for a quick try still runs
        raise InputError(f"{where}.warmup: {stage.warmup} must be >= 0")


def load_recipe(path_or_name: str | None) -> Recipe:
    """A recipe by name ('scan', 'scan-fast': the shipped ones), from a TOML file, or from an outfit.json
    (or its folder), which records the whole recipe its fit ran."""
    name = path_or_name or "scan"
    if name in SHIPPED_RECIPES:
        path = recipe_path(f"{name}.toml")
        return recipe_from_dict(read_toml(path), path)
    if name.endswith(".json") or _is_outfit_folder(name):
        return _recipe_of_outfit(name)
    return recipe_from_dict(read_toml(name), name)


def _is_outfit_folder(path: str) -> bool:
    return os.path.isfile(os.path.join(path, "outfit.json"))


def _recipe_of_outfit(path: str) -> Recipe:
    if not path.endswith(".json"):
        path = os.path.join(path, "outfit.json")
    try:
        with open(path) as handle:
            recorded = json.load(handle).get("recipe")
    except (OSError, json.JSONDecodeError, AttributeError) as error:
        raise InputError(f"cannot read a recipe from {path}: {error}")
    if not isinstance(recorded, dict):
        raise InputError(f"{path} records no whole recipe (written by an older version?)")
    return recipe_from_dict(recorded, path)


def learning_rate(stage: OptimisedStage, iteration: int) -> float:
    """The stage's learning rate at `iteration` under its schedule, times (k + 1) / (warmup + 1) over its first
    `warmup` iterations k.

    Adam's first steps move every parameter by about the learning rate, whatever its gradient. From a body that
    is already nearly right (body-all after body-pose, body-clothed after body-all) that threw the whole body
    off: the loss rose 3 to 10 times in the first steps and the stage spent half its iterations coming back
    (bench/RESULTS.md, "Learning-rate warm-up")."""
    t = iteration / max(1, stage.iterations)
    if stage.schedule == "linear":
        rate = stage.lr * (1 - 0.9 * t)
    elif stage.schedule == "cosine":
        rate = stage.lr * (0.1 + 0.45 * (1 + math.cos(math.pi * t)))
    else:
        rate = stage.lr
    if iteration < stage.warmup:
        rate *= (iteration + 1) / (stage.warmup + 1)
    return rate
