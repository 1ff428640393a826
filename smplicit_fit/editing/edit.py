"""Editing a fitted outfit through its garment models: change a garment's code (one value, a PCA direction,
a prototype, a blend towards one), remove or add a garment, or change the body's shape, after which the
garments follow the new body as the models make them (paper Sec. 4). Each changed garment is extracted again
from its model as the fit extracted it, and posed with the body's skinning.
"""
import dataclasses
import re
from dataclasses import dataclass, field

import numpy as np
import torch
from scipy.optimize import brentq
from scipy.spatial import cKDTree

from ..body import load_body_model
from ..errors import InputError
from ..garment_classes import CLASSES
from ..garments.generate import GarmentMesh, canonical_displacement, garment_mesh, pose_mesh
from ..garments.model import model_for
from ..garments.sampling import random_code
from ..geometry.distance import MeshDistance
from ..geometry.transforms import apply_transform
from ..outfit import GarmentFit
from . import layering
from .history import with_step
from .repose import push_outside

DEFAULT_RESOLUTION = 256  # the extraction grid where the outfit's recipe does not say
# `height` above this (metres) is a stature to reach; at or below it, the body model's own 0-1 parameter.
STATURE_ABOVE = 1.0


@dataclass
class Edits:
    """What to change. Keys are garment classes; values as the command line spells them (see `parse_edits`).

    z: {"upper.cut[0]": 0.8, "upper.style[2]": -1.0, "upper[5]": 0.1}: set one code value.
    pca: {"upper": {0: 2.0}}: move along PCA direction 0 by 2 standard deviations.
    prototype: {"upper": "hoodie"}: replace the code by a prototype's.
    interpolate: {"upper": ("jacket", 0.5)}: move the code that far towards a prototype's.
    remove: ["skirt"]; add: {"skirt": "midi"} (a prototype, "mean" or "random").
    body: {"height": 1.80, "weight": 0.6}: shape values; height above 1 is a stature in metres.
    """

    z: dict = field(default_factory=dict)
    pca: dict = field(default_factory=dict)
    prototype: dict = field(default_factory=dict)
    interpolate: dict = field(default_factory=dict)
    remove: list = field(default_factory=list)
    add: dict = field(default_factory=dict)
    body: dict = field(default_factory=dict)

    def record(self) -> dict:
        """The edits as outfit.json's history keeps them (only those asked for)."""
        out = {k: v for k, v in dataclasses.asdict(self).items() if v}
        if "pca" in out:
            out["pca"] = {cls: {str(k): v for k, v in moves.items()} for cls, moves in out["pca"].items()}
        return out


def edit(outfit, edits: Edits, body=None, models: dict | None = None, seed: int = 0):
    """A new outfit with `edits` applied (the outfit itself is left as it is); InputError for an edit that
    names a garment the outfit lacks, a code index out of range, an unknown prototype, or a code that gives
    no surface."""
    body = load_body_model(outfit.body_model) if body is None else body
    _check_names(outfit, edits)
    shape = _edited_shape(body, outfit.shape, edits.body)
    shape_changed = not np.allclose(shape[0].numpy(), np.asarray(outfit.shape))
    pose = torch.as_tensor([outfit.pose], dtype=body.dtype)
    translation = torch.as_tensor([outfit.translation], dtype=body.dtype)
    if shape_changed:
        translation = _standing_where_it_stood(outfit, body, shape, pose, translation)
    resolution = _extraction_resolution(outfit)
    rng = np.random.default_rng(seed)
    garments = []
    for garment in outfit.garments:
        if garment.cls in edits.remove:
            continue
        model = _model_of(garment, body, models)
        z = _edited_code(model, np.asarray(garment.z, np.float64), garment.cls, edits)
        if not shape_changed and np.array_equal(z, np.asarray(garment.z, np.float64)):
            garments.append(garment)  # as fitted, layering included (extracting it again would undo that)
            continue
        garments.append(_extracted(model, body, shape, pose, translation, z, resolution, outfit, garment))
    for cls, spec in edits.add.items():
        model = model_for(cls, body, models)
        z = _added_code(model, body, shape, cls, spec, rng, resolution)
        garments.append(_extracted(model, body, shape, pose, translation, z, resolution, outfit, None))
    garments.sort(key=lambda g: CLASSES.index(g.cls))
    if shape_changed:
        with torch.no_grad():
            body_posed = body.forward(shape, pose, translation).vertices[0].double().numpy()
            body_canonical = body.canonical(shape, "t_pose")[0].double().numpy()
        body_vertices = apply_transform(outfit.to_scan, body_posed)
    else:  # the body as fitted
        body_posed = apply_transform(np.linalg.inv(outfit.to_scan), outfit.body_vertices)
        body_vertices, body_canonical = outfit.body_vertices, outfit.body_canonical
    step = {"edit": edits.record(), "seed": seed}
    made = [g.cls for g in garments if not any(g is kept for kept in outfit.garments)]
    if made:  # a garment made again comes out whole: kept under those worn over it, as the fit left them
        garments, lowered = _layered(outfit, garments, body, models, shape, pose, translation, body_posed)
        step["lowered_share"] = lowered
        garments, pushed = _outside_the_body(outfit, garments, made, body, shape, body_posed)
        step["pushed_out_share"] = pushed
    info = with_step(outfit, step)
    return dataclasses.replace(outfit, shape=shape[0].tolist() if shape_changed else outfit.shape,
                               translation=translation[0].tolist() if shape_changed else outfit.translation,
                               body_vertices=body_vertices,
                               body_canonical=body_canonical, garments=garments, info=info)


def parse_edits(z=(), pca=(), prototype=(), interpolate=(), remove=(), add=(), body=()) -> Edits:
    """Edits from the command line's spellings: z 'upper.cut[0]=0.8', pca 'upper:0=+2', prototype
    'upper=hoodie', interpolate 'upper=jacket:0.5', remove 'skirt', add 'skirt=midi', body 'height=1.80'."""
    edits = Edits(remove=list(remove))
    for item in z:
        key, value = _pair(item, "--z", "upper.cut[0]=0.8")
        edits.z[key] = _number(value, "--z", item)
    for item in pca:
        key, value = _pair(item, "--pca", "upper:0=+2")
        cls, _, component = key.partition(":")
        if not component.strip().isdigit():
            raise InputError(f"--pca {item!r}: expected CLASS:COMPONENT=STDDEVS, e.g. upper:0=+2")
        edits.pca.setdefault(cls, {})[int(component)] = _number(value, "--pca", item)
    for item in prototype:
        cls, name = _pair(item, "--prototype", "upper=hoodie")
        edits.prototype[cls] = name
    for item in interpolate:
        cls, target = _pair(item, "--interpolate", "upper=jacket:0.5")
        name, _, amount = target.rpartition(":")
        if not name:
            raise InputError(f"--interpolate {item!r}: expected CLASS=PROTOTYPE:AMOUNT, e.g. upper=jacket:0.5")
        edits.interpolate[cls] = (name, _number(amount, "--interpolate", item))
    for item in add:
        cls, spec = _pair(item, "--add", "skirt=midi") if "=" in item else (item, "mean")
        edits.add[cls] = spec
    for item in body:
        key, value = _pair(item, "--body", "height=1.80")
        edits.body[key] = _number(value, "--body", item)
    return edits


# --- internals ----------------------------------------------------------------------------------------------
Z_KEY = re.compile(r"^(?P<cls>[a-z]+)(?:\.(?P<part>cut|style))?\[(?P<index>-?\d+)\]$")


def _pair(item: str, option: str, example: str):
    key, sep, value = item.partition("=")
    if not sep or not key.strip() or not value.strip():
        raise InputError(f"{option} {item!r}: expected {example.split('=')[0].upper()}=VALUE, e.g. {example}")
    return key.strip(), value.strip()


def _number(text: str, option: str, item: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise InputError(f"{option} {item!r}: {text!r} is not a number")
    if not np.isfinite(value):
        raise InputError(f"{option} {item!r}: the value must be a finite number")
    return value


def _check_names(outfit, edits: Edits) -> None:
    have = [g.cls for g in outfit.garments]
    named = [Z_KEY.match(k).group("cls") if Z_KEY.match(k) else k for k in edits.z]
    bad_keys = [k for k in edits.z if not Z_KEY.match(k)]
    if bad_keys:
        raise InputError(f"--z {bad_keys[0]!r}: expected CLASS.cut[I], CLASS.style[I] or CLASS[I], e.g. upper.cut[0]")
    for cls in [*named, *edits.pca, *edits.prototype, *edits.interpolate, *edits.remove]:
        if cls not in CLASSES:
            raise InputError(f"unknown garment {cls!r}; the classes are {', '.join(CLASSES)}")
        if cls not in have:
            raise InputError(f"this outfit has no {cls} (it has {', '.join(have) or 'no garments'}); "
                             f"--add {cls}=PROTOTYPE adds one")
    changed = {*named, *edits.pca, *edits.prototype, *edits.interpolate}
    for cls in sorted(changed & set(edits.remove)):
        raise InputError(f"--remove {cls} and a change to the {cls}: choose one (--remove {cls} --add {cls}=NAME "
                         "replaces it)")
    for cls in edits.add:
        if cls not in CLASSES:
            raise InputError(f"unknown garment {cls!r}; the classes are {', '.join(CLASSES)}")
        if cls in have and cls not in edits.remove:
            raise InputError(f"this outfit has {_article(cls)} {cls} already; change it with --prototype {cls}=NAME")


def _model_of(garment, body, models):
    """The garment's model, checked to take its code: an outfit fitted with other models needs them again."""
    model = model_for(garment.cls, body, models)
    if len(garment.z) != model.z_dim:
        raise InputError(f"the outfit's {garment.cls} code has {len(garment.z)} values and this {garment.cls} "
                         f"model takes {model.z_dim}: was it fitted with other garment models? pass them with "
                         "--models")
    return model


def _article(word: str) -> str:
    return "an" if word[0] in "aeiou" else "a"


def _prototype(model, name: str, option: str) -> np.ndarray:
    if name not in model.latent.prototypes:
        raise InputError(f"{option}: no {model.cls} prototype {name!r}; there are "
                         f"{', '.join(sorted(model.latent.prototypes))}")
    return np.asarray(model.latent.prototypes[name], np.float64).copy()


def _edited_code(model, z: np.ndarray, cls: str, edits: Edits) -> np.ndarray:
    """The garment's code after the edits that name it: prototype, then interpolation, PCA moves, values."""
    if cls in edits.prototype:
        z = _prototype(model, edits.prototype[cls], "--prototype")
    if cls in edits.interpolate:
        name, amount = edits.interpolate[cls]
        z = z + amount * (_prototype(model, name, "--interpolate") - z)
    for component, amount in edits.pca.get(cls, {}).items():
        if not 0 <= component < model.z_dim:
            raise InputError(f"--pca {cls}:{component}: component out of range 0..{model.z_dim - 1}")
        z = model.latent.moved_along(z, component, amount)
    for key, value in edits.z.items():
        match = Z_KEY.match(key)
        if match.group("cls") != cls:
            continue
        part, index = match.group("part"), int(match.group("index"))
        offset, size = {"cut": (0, model.cut_dim), "style": (model.cut_dim, model.z_dim - model.cut_dim),
                        None: (0, model.z_dim)}[part]
        if not 0 <= index < size:
            raise InputError(f"--z {key}: index out of range; {cls}.{part or 'z'} has {size} values "
                             f"(0..{size - 1})")
        z = z.copy()
        z[offset + index] = value
    return z


def _added_code(model, body, shape, cls: str, spec: str, rng, resolution: int) -> np.ndarray:
    if spec == "mean":
        return np.asarray(model.latent.mean, np.float64).copy()
    if spec == "random":
        return random_code(model, body, shape, rng, resolution)
    return _prototype(model, spec, f"--add {cls}")


def _edited_shape(body, shape: list, values: dict) -> torch.Tensor:
    """The body's shape (1, S) with `values` set; `height` above STATURE_ABOVE is a stature in metres, reached
    by the body model's own height parameter."""
    current = torch.as_tensor([shape], dtype=body.dtype)
    values = dict(values)
    stature = values.pop("height", None) if values.get("height", 0.0) > STATURE_ABOVE else None
    unknown = set(values) - set(body.shape_names)
    if unknown:
        raise InputError(f"unknown body shape value {sorted(unknown)[0]!r}; this body has "
                         f"{', '.join(body.shape_names)}")
    for key, value in values.items():
        low, high = (0.0, 1.0) if body.bounded_shape else (-np.inf, np.inf)
        if not low <= value <= high:
            raise InputError(f"--body {key}={value}: out of range {low:g}..{high:g}")
        current[0, body.shape_names.index(key)] = value
    if stature is not None:
        current = _with_stature(body, current, stature)
    return current


def stature(body, shape: torch.Tensor) -> float:
    """Standing height (metres) of a shaped body (1, S): the T-posed body's vertical extent."""
    with torch.no_grad():
        vertices = body.canonical(shape, "t_pose")[0]
    return float(vertices[:, 1].max() - vertices[:, 1].min())


def _with_stature(body, shape: torch.Tensor, metres: float) -> torch.Tensor:
    if "height" not in body.shape_names or not body.bounded_shape:
        raise InputError(f"--body height={metres}: this body has no height parameter to reach a stature with; "
                         f"its shape values are {', '.join(body.shape_names)}")
    index = body.shape_names.index("height")

    def gap(value: float) -> float:
        trial = shape.clone()
        trial[0, index] = value
        return stature(body, trial) - metres

    low, high = gap(0.0), gap(1.0)
    if not low <= 0.0 <= high:
        raise InputError(f"--body height={metres}: this body's stature, with its other shape values, lies "
                         f"between {metres + low:.2f} m and {metres + high:.2f} m")
    out = shape.clone()
    out[0, index] = brentq(gap, 0.0, 1.0, xtol=1e-6)
    return out


def extract_again(outfit, garment, body=None, models: dict | None = None):
    """The garment extracted again from its model and code on the outfit's body, as the fit extracted it: what
    an edit does to a garment it changes. (A garment the fit's layering lowered under another comes out
    without that move.)"""
    body = load_body_model(outfit.body_model) if body is None else body
    model = _model_of(garment, body, models)
    return _extracted(model, body, torch.as_tensor([outfit.shape], dtype=body.dtype),
                      torch.as_tensor([outfit.pose], dtype=body.dtype),
                      torch.as_tensor([outfit.translation], dtype=body.dtype), np.asarray(garment.z, np.float64),
                      _extraction_resolution(outfit), outfit, garment)


def _layered(outfit, garments, body, models, shape, pose, translation, body_posed):
    """The garments with each kept under those worn over it (`editing.layering`), posed and canonical meshes
    alike, and {class: share of its vertices lowered}."""
    to_canonical = np.linalg.inv(outfit.to_scan)

    def canonical_frame(items):
        return {g.cls: (apply_transform(to_canonical, g.vertices), g.faces) for g in items}

    before = layering.worn_over(canonical_frame(outfit.garments), apply_transform(to_canonical, outfit.body_vertices),
                                outfit.body_faces)
    meshes = canonical_frame(garments)
    moves = layering.keep_under(meshes, body_posed, outfit.body_faces, before)
    out, lowered = [], {}
    for garment in garments:
        move = moves[garment.cls]
        moved = np.any(move != 0, axis=1)
        lowered[garment.cls] = round(float(moved.mean()), 4)
        if not moved.any():
            out.append(garment)
            continue
        model = model_for(garment.cls, body, models)
        canonical = GarmentMesh(garment.cls, garment.canonical_vertices, garment.canonical_faces)
        shift = canonical_displacement(model, body, canonical, move, shape, pose, translation)
        out.append(dataclasses.replace(
            garment, vertices=apply_transform(outfit.to_scan, meshes[garment.cls][0] + move),
            canonical_vertices=garment.canonical_vertices + shift))
    return out, lowered


def _outside_the_body(outfit, garments, made, body, shape, body_posed):
    """The garments made again with the vertices their posing put inside the body brought out onto it (as
    `repose` does: an outfit re-posed to sit has its hips bent, and skinning a garment made again into that
    pose passes cloth into the body), those inside the body in the garment's canonical pose, as its model
    made it, left be; and {class: share of its vertices moved}."""
    to_canonical = np.linalg.inv(outfit.to_scan)
    fresh = [g for g in garments if g.cls in made]
    already = {}
    with torch.no_grad():
        for garment in fresh:
            canonical_body = body.canonical(shape, garment.canonical_pose)[0].double().numpy()
            already[garment.cls] = MeshDistance(canonical_body, outfit.body_faces).inside(garment.canonical_vertices)
    posed = {g.cls: apply_transform(to_canonical, g.vertices) for g in fresh}
    moves = push_outside(posed, body_posed, outfit.body_faces, already)
    out = [dataclasses.replace(g, vertices=apply_transform(outfit.to_scan, posed[g.cls] + moves[g.cls]))
           if g.cls in moves and np.any(moves[g.cls]) else g for g in garments]
    return out, {cls: round(float(np.mean(np.any(m != 0, axis=1))), 4) for cls, m in moves.items()}


def _standing_where_it_stood(outfit, body, shape, pose, translation) -> torch.Tensor:
    """The translation (1, 3) that keeps the reshaped body's lowest point (its soles, standing) as high as the
    fitted body's: a taller body stands on the same floor rather than reaching through it."""
    with torch.no_grad():
        lowest = body.forward(shape, pose, translation).vertices[0, :, 1].min()
    fitted_lowest = apply_transform(np.linalg.inv(outfit.to_scan), outfit.body_vertices)[:, 1].min()
    out = translation.clone()
    out[0, 1] += float(fitted_lowest) - float(lowest)
    return out


def _extraction_resolution(outfit) -> int:
    for stage in outfit.info.get("recipe", {}).get("stages", []):
        if stage.get("kind") == "extract":
            return int(stage.get("resolution", DEFAULT_RESOLUTION))
    return DEFAULT_RESOLUTION


def _extracted(model, body, shape, pose, translation, z, resolution, outfit, before) -> GarmentFit:
    """A garment extracted from its model for code z on the (edited) body, posed, in the outfit's scan frame;
    colours carried over from `before` (the garment as it was) by nearest vertex, where it had any."""
    canonical = garment_mesh(model, body, shape, torch.as_tensor(z), resolution=resolution)
    if len(canonical.faces) == 0:
        raise InputError(f"the edited {model.cls} code gives an empty garment; try a smaller change")
    posed = pose_mesh(model, body, GarmentMesh(model.cls, canonical.vertices, canonical.faces), shape, pose,
                      translation)
    colours = None
    if before is not None and before.colours is not None:
        nearest = cKDTree(before.canonical_vertices).query(canonical.vertices, workers=-1)[1]
        colours = np.asarray(before.colours)[nearest]
    return GarmentFit(model.cls, z.tolist(), model.cut_dim, apply_transform(outfit.to_scan, posed.vertices),
                      posed.faces, canonical.vertices, canonical.faces, model.pose_kind,
                      {"edited": True}, colours)
