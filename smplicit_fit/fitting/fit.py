"""fit_scan: from a scan of a dressed person to a fitted body and a separate mesh for every garment (paper
Sec. 4.2). Data flows one way: scan -> normalised points -> body fit -> garment fit -> meshes -> Outfit."""
import dataclasses
import json
import platform
import time
from dataclasses import dataclass, field

import numpy as np
import torch
from scipy.spatial import cKDTree
from scipy.spatial.transform import Rotation

from .. import __version__
from ..body import FITTING_JOINTS, load_body_model
from ..determinism import deterministic_kernels
from ..errors import InputError
from ..garment_classes import CLASSES, IGNORE_LABEL, LABELS
from ..garments.generate import canonical_displacement, garment_mesh, pose_mesh
from ..garments.model import model_for
from ..garments.precision import network_precision
from ..garments.reconstruct import best_stored_code
from ..outfit import GarmentFit, Outfit
from ..scans import read_scan
from ..wardrobe.fields import MeshDistance
from . import layering, segment
from .losses import BodyTerms
from .parallel import side_by_side
from .recipe import Recipe, load_recipe
from .stages import STAGES, GarmentSamples, StageReport, joint_targets
from .state import FitState
from .support import support_top
from .target import ScanTarget

MIN_HEIGHT, MAX_HEIGHT = 0.9, 2.6  # metres: what can be fitted as a standing person
SUPPORT_GAP = 0.01  # metres above a support's top that are left out with it (its top surface's noise)


@dataclass
class FitContext:
    recipe: Recipe
    seed: int
    body_terms: BodyTerms
    models: dict = field(default_factory=dict)
    notes: list = field(default_factory=list)
    reports: list = field(default_factory=list)
    flip_scan: bool = False  # set by the global stage when the scan's detected up axis was upside down
    check_samples: dict = field(default_factory=dict)  # class -> GarmentSamples for the start/end surface error
    support: np.ndarray | None = None  # (V,) bool: scan vertices on a pedestal or floor, left out of the fit
    start_errors: dict = field(default_factory=dict)
    segment_notes: list = field(default_factory=list)  # the latest segmentation's notes (also in `notes`)
    asked: tuple = ()  # garment classes the user named


def read_joints(path: str) -> dict:
    """Named 3D joints from a JSON file {"left_knee": [x, y, z], ...} in the scan file's frame."""
    try:
        with open(path) as handle:
            data = json.load(handle)
    except (OSError, json.JSONDecodeError) as error:
        raise InputError(f"cannot read joints file {path}: {error}")
    data = data.get("joints", data) if isinstance(data, dict) else data
    unknown = [k for k in data if k not in FITTING_JOINTS]
    if unknown:
        raise InputError(f"{path}: unknown joint name(s) {', '.join(unknown[:4])}; known: {', '.join(FITTING_JOINTS)}")
    try:
        return {k: np.asarray(v, float).reshape(3) for k, v in data.items()}
    except ValueError:
        raise InputError(f"{path}: each joint must be [x, y, z]")


def check_person(scan) -> None:
    height = float(np.ptp(scan.points[:, 1]))
    if not MIN_HEIGHT <= height <= MAX_HEIGHT:
        raise InputError(
            f"{scan.source}: {height:.2f} m tall after unit detection; a standing person is {MIN_HEIGHT}-{MAX_HEIGHT} m "
            "(a partial scan, or wrong --units/--up?)"
        )


def best_prototype(model, body, state, samples: GarmentSamples) -> np.ndarray:
    """The stored code (mean or a prototype) that explains the garment's samples best: the starting code."""
    with torch.no_grad():
        shape = state.shape()
        points, target = samples.canonical_targets(body, shape, state.pose(), state.translation, model.pose_kind)
        clusters = model.clusters(body, shape).float()
    return best_stored_code(model, body, shape, points, target, clusters)


def surface_error_mm(model, body, state, samples: GarmentSamples) -> float:
    """Mean |C(P_beta(unposed q), z)| (mm) over the garment's scan points: Eq. 5's surface term."""
    with torch.no_grad():
        shape, pose = state.shape(), state.pose()
        unposed = body.unpose_points(torch.as_tensor(samples.surface, dtype=body.dtype)[None], shape, pose, state.translation,
                                     kind=model.pose_kind).float()
        with network_precision():
            predicted = model.garment_udf(unposed, body, shape.float(), state.codes[model.cls])[0].float()
        return float(1000 * predicted.abs().mean())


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


@deterministic_kernels()
def fit_scan(scan_path=None, *, scan=None, recipe=None, garments=None, labels=None, joints=None, up=None, units=None,
             seed: int = 0, body_spec: str = "anny", progress=None, models=None) -> Outfit:
    """Fit body and garments to a scan file (or an already read `scan`); returns the Outfit.

    garments: classes to fit (default: from the labels, or found by segmenting the scan). progress: a callable
    (stage name, iteration, iterations, loss) for display. models: class -> GarmentModel to use instead of the
    shipped ones (trained on `body_spec`'s body; `read_garment_models` reads them from files).
    """
    started = time.perf_counter()
    torch.manual_seed(seed)
    recipe = recipe if isinstance(recipe, Recipe) else load_recipe(recipe)
    if scan is None:
        scan = read_scan(scan_path, labels=labels, up=up, units=units, seed=seed)
    check_person(scan)
    notes = list(scan.notes)
    body = load_body_model(body_spec)
    unknown = [c for c in garments or () if c not in CLASSES]
    if unknown:
        raise InputError(f"unknown garment class(es) {', '.join(unknown)}; choose from {', '.join(CLASSES)}")
    # Every model the fit may use, loaded once and checked before any fitting: a body the garment models
    # were not trained on is refused here rather than after the body stages.
    if garments:
        usable = garments
    elif scan.labels is not None:
        usable = [c for c in CLASSES if np.any(scan.labels == LABELS[c])]
    else:
        usable = CLASSES
    models = {cls: model_for(cls, body, models) for cls in usable}
    target = ScanTarget.from_scan(scan, recipe.max_points, seed)
    if len(scan.points) > recipe.max_points:
        notes.append(f"{len(scan.points)} points: fitted on {recipe.max_points} of them (seed {seed})")
    target, support = without_support(scan, target, notes)
    joint_info = None
    if joints:
        named = read_joints(joints) if isinstance(joints, str) else joints
        to_canonical = np.linalg.inv(scan.to_source)
        canonical = {k: to_canonical[:3, :3] @ v + to_canonical[:3, 3] for k, v in named.items()}
        joint_info = joint_targets(body, canonical)
    state = FitState.start(body)
    context = FitContext(recipe, seed, BodyTerms(body, target, joint_info, shape_mean=body.default_shape()[0]), notes=notes,
                         support=support, asked=tuple(garments or ()))

    labelled = target.labels is not None
    if not labelled:
        # Until the scan is segmented every point may be skin: the robust skin term pulls the body towards the
        # scan, the inside term keeps it under the clothes. (Counting every point as cloth instead leaves the
        # body free to shrink inside the scan: 50-80 mm vertex error on wardrobe scans against 10-25 mm.)
        context.body_terms = BodyTerms(body, target.with_labels(np.full(len(target.points), LABELS["skin"], np.uint8)),
                                       joint_info, shape_mean=body.default_shape()[0])
    segmented = False
    for stage in recipe.stages:
        if stage.kind == "segment":
            if not labelled:  # a labelled scan keeps its labels
                started_stage = time.perf_counter()
                target = _segment(body, state, target, context, models, garments)
                segmented = True
                context.reports.append(StageReport(name=stage.name, kind=stage.kind, iterations=0, first_loss=None,
                                                   final_loss=None, terms=_label_shares(target.labels),
                                                   seconds=time.perf_counter() - started_stage))
            continue
        if stage.kind == "garments" and not context.models:
            if not labelled and not segmented:
                target = _segment(body, state, target, context, models, garments)
                segmented = True
            if not labelled and (not garments or "hair" in garments):
                target = _long_hair(body, state, target, context, models)
            _choose_garments(body, state, target, context, garments, models)
            if not context.models:
                context.notes.append("no garment found to fit: body only")
                break
        report = STAGES[stage.kind](stage, state, target, context, progress)
        context.reports.append(report)
        if context.flip_scan:
            scan, target = _turn_over(scan, target, state, context)

    if context.models and not labelled:
        refined = segment.relabel_by_models(body, state, target, target.labels, context.models)
        target = target.with_labels(refined)
    return _assemble(body, state, target, scan, context, recipe, seed, started)


def without_support(scan, target, notes):
    """The target without a pedestal or floor patch under the person, and which scan vertices were on it."""
    top = support_top(target.points)
    if top is None:
        return target, None
    keep = target.points[:, 1] >= top + SUPPORT_GAP
    support = scan.points[:, 1] < top + SUPPORT_GAP
    height = top - float(target.points[:, 1].min())
    notes.append(f"a support under the person (pedestal or floor, {height:.2f} m tall, {int(support.sum())} vertices) was left "
                 "out of the fit; its vertices are labelled 255 in labels.npy")
    return target.subset(keep), support


def _turn_over(scan, target, state, context):
    """Rotate the scan half a turn about x so that the rest of the fit, and every output, sees it upright."""
    half_turn = np.diag([1.0, -1.0, -1.0])
    matrix = np.eye(4)
    matrix[:3, :3] = half_turn
    scan = dataclasses.replace(scan, points=scan.points @ half_turn.T,
                               normals=None if scan.normals is None else scan.normals @ half_turn.T,
                               to_source=scan.to_source @ np.linalg.inv(matrix))
    turn = torch.as_tensor(half_turn, dtype=state.body.dtype)
    with torch.no_grad():
        rotation = Rotation.from_matrix(half_turn) * Rotation.from_rotvec(state.orientation[0].numpy())
        state.orientation.copy_(torch.as_tensor(rotation.as_rotvec(), dtype=state.body.dtype)[None])
        state.translation.copy_(state.translation @ turn.T)
    terms = context.body_terms
    joints = None if terms.joints is None else (terms.joints[0], terms.joints[1] @ turn.T)
    context.body_terms = BodyTerms(state.body, terms.target.rotated(half_turn), joints, terms.shape_mean)
    context.flip_scan = False
    return scan, target.rotated(half_turn)


def _label_shares(labels) -> dict:
    """Share of the fitted points per label, for the segment stage's report."""
    return {name: float(np.mean(labels == value)) for name, value in LABELS.items() if np.any(labels == value)}


def _segment(body, state, target, context, models=None, garments=None):
    """Labels for an unlabelled target from the body fitted so far. A later segment stage replaces an earlier
    one's labels and notes: each body stage in between fits the body under the clothes better."""
    labels, notes = segment.segment_scan(body, state, target, colors=target.colors)
    notes = ["the scan has no labels: segmented it from the fitted body (labels.npy)"] + notes
    asked = [c for c in ("pants", "skirt") if c in (garments or ())]
    if len(asked) == 1:  # the user said which lower garment it is
        labels[np.isin(labels, [LABELS["pants"], LABELS["skirt"]])] = LABELS[asked[0]]
        errors = {}
    else:
        labels, errors = segment.lower_garment_by_models(body, state, target, labels, np.random.default_rng([context.seed, 11]),
                                                         models=models)
    if errors:
        chosen = min(errors, key=errors.get)
        scores = ", ".join(f"{c} model {e:.1f} mm" for c, e in errors.items())
        notes.append(f"lower garment taken as {chosen} (median error: {scores})")
    context.notes[:] = [note for note in context.notes if note not in context.segment_notes] + notes
    context.segment_notes = notes
    target = target.with_labels(labels)
    context.body_terms = BodyTerms(body, target, context.body_terms.joints, context.body_terms.shape_mean)
    return target


def _long_hair(body, state, target, context, models):
    """The segmented target with long hair over the back given to the hair, once, just before the garment fit
    (earlier, the changed labels would move the body fitted under the clothes and everything after it)."""
    labels, count = segment.long_hair_by_models(body, state, target, target.labels, np.random.default_rng([context.seed, 12]),
                                                models=models)
    if not count:
        return target
    context.notes.append(f"long hair: {count} points over the back lie outside the top's surface and are taken as hair")
    return target.with_labels(labels)


def _choose_garments(body, state, target, context, garments, models):
    recipe = context.recipe
    if garments:
        wanted = list(garments)
    else:
        wanted = [c for c in CLASSES if len(target.class_points(c)) > 0]
    chosen = []
    for cls in wanted:
        count = len(target.class_points(cls))
        if count < recipe.min_garment_points:
            if count:
                context.notes.append(f"{cls}: only {count} labelled points (< {recipe.min_garment_points}); not fitted")
            elif garments:
                context.notes.append(f"{cls}: asked for, but no scan point is labelled {cls}; not fitted")
            continue
        chosen.append(cls)
    for cls in chosen:
        context.models[cls] = model_for(cls, body, models)
    rng = np.random.default_rng([context.seed, 9])
    codes = {}
    context.check_samples = {}
    for cls, model in context.models.items():
        samples = GarmentSamples(target, cls, rng, recipe.free_space_ratio, limit=4000)
        codes[cls] = best_prototype(model, body, state, samples)
        context.check_samples[cls] = samples
    state.set_codes(codes)
    context.start_errors = {cls: surface_error_mm(m, body, state, context.check_samples[cls]) for cls, m in context.models.items()}


def _tuck_under(body, extracted, models, body_posed, target, shape, pose, translation, notes):
    """Lower (in place) the vertices of garments that come out through one worn over them (`layering`)."""
    moves = layering.tuck_under({cls: (posed.vertices, posed.faces) for cls, (_, posed) in extracted.items()}, body_posed, body.faces,
                                target.points, target.labels)
    for cls, move in moves.items():
        distance = np.linalg.norm(move, axis=1)
        if not distance.any():
            continue
        canonical, posed = extracted[cls]
        canonical.vertices = canonical.vertices + canonical_displacement(models[cls], body, canonical, move, shape, pose,
                                                                         translation)
        posed.vertices = posed.vertices + move
        notes.append(f"{cls}: {np.mean(distance > 0):.1%} of its vertices lowered under the garment worn over them "
                     f"(up to {1000 * distance.max():.0f} mm)")


def _drop_unseen(extracted, target, notes, asked):
    """The target with the points of every self-found garment that the scan does not show under most of its
    fitted surface (`segment.clothed_share`) labelled skin; those garments removed from `extracted`. A class
    the user asked for is kept."""
    labels = target.labels
    for cls in [c for c in extracted if c not in asked]:
        share = segment.clothed_share(extracted[cls][1].vertices, target)
        if share >= segment.MIN_CLOTHED_SHARE:
            continue
        del extracted[cls]
        points = labels == LABELS[cls]
        labels = np.where(points, LABELS["skin"], labels).astype(np.uint8)
        notes.append(f"{cls}: not written: the scan shows clothing under only {share:.0%} of the fitted {cls} "
                     f"(at least {segment.MIN_CLOTHED_SHARE:.0%} needed); its {int(points.sum())} points labelled skin")
    return target.with_labels(labels)


def _assemble(body, state, target, scan, context, recipe, seed, started) -> Outfit:
    to_scan = np.asarray(scan.to_source, np.float64)

    def to_scan_frame(points):
        return points @ to_scan[:3, :3].T + to_scan[:3, 3]

    with torch.no_grad():
        shape, pose = state.shape(), state.pose()
        body_out = body.forward(shape, pose, state.translation)
        body_posed = body_out.vertices[0].numpy().astype(np.float64)
        body_canonical = body.canonical(shape, "t_pose")[0].numpy().astype(np.float64)

    def extraction(model):
        return lambda here: garment_mesh(model, body, shape, state.codes[model.cls].detach()[0], resolution=recipe.resolution)

    # The garments extracted side by side, one thread each: one thread takes 1.47x the time of two (10.3
    # against 7.0 s for three garments at 192^3), so two at once on two cores finish 1.36x sooner.
    meshes = side_by_side([extraction(model) for model in context.models.values()])
    extracted = {}
    for (cls, model), canonical in zip(context.models.items(), meshes):
        if len(canonical.faces) == 0:
            context.notes.append(f"{cls}: the fitted code gives no surface; not written")
            continue
        extracted[cls] = (canonical, pose_mesh(model, body, canonical, shape, pose, state.translation))
    if scan.labels is None:
        target = _drop_unseen(extracted, target, context.notes, context.asked)
    # Only with labels that came with the scan: where the fit segmented it, patches of wrong labels would
    # tuck a top into trousers patch by patch (a segmented statue came out with a ragged waist).
    if scan.labels is not None and len(extracted) > 1:
        _tuck_under(body, extracted, context.models, body_posed, target, shape, pose, state.translation, context.notes)
    fits = []
    for cls, (canonical, posed) in extracted.items():
        model = context.models[cls]
        z = state.codes[cls].detach()[0]
        class_points = target.points[target.class_points(cls)]
        metrics = garment_metrics(posed.vertices, posed.faces, class_points)
        metrics["surface_mm_start"] = context.start_errors[cls]
        metrics["surface_mm_end"] = surface_error_mm(model, body, state, context.check_samples[cls])
        fits.append(GarmentFit(cls, z.numpy().astype(np.float64).tolist(), model.cut_dim, to_scan_frame(posed.vertices), posed.faces,
                               canonical.vertices, canonical.faces, model.pose_kind, metrics))
    # Labels in the scan's own vertex order: the nearest fitting point's label.
    labels = target.labels[cKDTree(target.points).query(scan.points, workers=-1)[1]] if target.labels is not None else None
    if labels is not None and context.support is not None:
        labels[context.support] = IGNORE_LABEL
    info = {
        "recipe": recipe.name,
        "stages": [dict(r) for r in context.reports],
        "notes": context.notes,
        "seed": seed,
        "source": str(scan.source),
        "scan_units": scan.units,
        "scan_up": scan.up,
        "seconds": time.perf_counter() - started,
        "versions": {"smplicit_fit": __version__, "torch": torch.__version__, "python": platform.python_version()},
    }
    return Outfit(body.name, shape[0].tolist(), pose[0].tolist(), state.translation[0].tolist(), to_scan,
                  to_scan_frame(body_posed), body.faces, body_canonical, fits, labels, info)
