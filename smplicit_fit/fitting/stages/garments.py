"""The `garments` stage: every garment's code fitted jointly on unposed scan points (paper Eq. 5), the body
optionally free too.

With the body still, the code-independent part of each network is computed once for all of the stage's
samples (`point_features`) and each step computes only what the codes touch; with the body free, every step
poses the body once and unposes all samples of each canonical pose in one batch."""
import numpy as np
import torch
from torch.nn.utils import parametrize

from ...garments.precision import network_precision
from ...geometry.transforms import invert_affine
from .. import losses
from ..fit_run import FitRun
from ..optimise import optimise, show_iterations
from ..recipe import GarmentStage
from ..target import GarmentSamples

BODY_GROUPS = ("orientation", "translation", "shape", "pose")
SKIN_POINTS = 2000  # scan points per step for the skin and inside terms when the body is free


def run(fit: FitRun, stage: GarmentStage) -> FitRun:
    if not fit.models:
        return fit
    params = fit.params
    params.free(stage.free)
    groups = params.param_groups(stage.free, stage.lr)
    body_free = any(name in stage.free for name in BODY_GROUPS)
    index = fit.stream_index()
    rng = np.random.default_rng([fit.seed, 8, index])
    seen_rng = np.random.default_rng([fit.seed, 9, index]) if stage.weights.get("false_cloth") else None
    samples = {cls: GarmentSamples(fit.target, cls, rng, fit.recipe.free_space_ratio, seen_rng=seen_rng)
               for cls in fit.models}
    draws = SampleDraws(samples, rng, np.random.default_rng([fit.seed, 10, index]), max(100, stage.points))
    features = None if body_free else fixed_body_features(fit, samples)
    evaluate = _evaluator(fit, stage, samples, draws, features, rng)
    # The networks' weight-normalised weights are fixed during a fit: computed once, not every iteration.
    with parametrize.cached():
        report = optimise(stage, groups, evaluate, show_iterations(fit, stage))
    params.free(())
    fit.reports.append(report)
    return fit


class SampleDraws:
    """Each step's picks of every garment's surface, free-space and seen samples (indices, with replacement)."""

    def __init__(self, samples: dict, rng, seen_rng, per_garment: int):
        self.samples, self.rng, self.seen_rng, self.per_garment = samples, rng, seen_rng, per_garment

    def draw(self) -> dict:
        """class -> (surface, free, seen) index arrays for this step."""
        picks = {}
        n = self.per_garment
        for cls, s in self.samples.items():
            seen = self.seen_rng.integers(0, len(s.seen), min(n, len(s.seen))) if len(s.seen) else np.zeros(0, np.int64)
            picks[cls] = (self.rng.integers(0, len(s.surface), min(n, len(s.surface))),
                          self.rng.integers(0, max(1, len(s.free)), min(n, max(1, len(s.free)))), seen)
        return picks


def fixed_body_features(fit: FitRun, samples: dict) -> dict:
    """class -> the code-independent network features (N, C) of all its samples, unposed by the body as it
    stands. The body stays out of the autocast: its vertices would come out in bfloat16, millimetres off and
    not convertible for the nearest-vertex search."""
    params, body = fit.params, fit.body
    features = {}
    with torch.no_grad(), parametrize.cached():
        shape, pose = params.shape(), params.pose()
        for cls, model in fit.models.items():
            points = torch.cat(samples[cls].unpose(body, shape, pose, params.translation, model.pose_kind))
            with network_precision():
                features[cls] = model.point_features(points.float()[None], body, shape)[0]
    return features


def _evaluator(fit: FitRun, stage: GarmentStage, samples: dict, draws: SampleDraws, features, rng):
    """evaluate() -> (weighted loss, terms) for one step of the stage."""
    params, body = fit.params, fit.body
    by_kind = {}
    for cls, model in fit.models.items():
        by_kind.setdefault(model.pose_kind, []).append(cls)
    skin_terms = {k: v for k, v in stage.weights.items() if k in ("skin", "inside", "silhouette")}
    count = len(fit.models)  # each garment's terms count 1 / count

    def evaluate():
        terms = {"surface": 0.0, "free_space": 0.0, "latent": 0.0}
        if stage.weights.get("false_cloth"):
            terms["false_cloth"] = 0.0
        shape, pose = params.shape(), params.pose()
        picks = draws.draw()
        if features is None:  # each body pose once per step, in one batch: the unposing and encodings share it
            posed, canonical = body.posed_and_canonical(shape, pose, params.translation, list(by_kind))
            points_of = _unposed_picks(fit, samples, picks, by_kind, shape, pose, posed, canonical)
        for cls, model in fit.models.items():
            z = params.codes[cls]
            with network_precision():
                if features is None:
                    clusters = model.clusters(body, shape, canonical=canonical[model.pose_kind])
                    points = torch.cat(points_of[cls])[None]
                    predicted = model.garment_udf(points, body, shape.float(), z, clusters=clusters)[0].float()
                else:
                    rows = samples[cls].rows(*picks[cls])
                    predicted = model.udf_from_features(features[cls][rows][None], z)[0].float()
            _add_garment_terms(terms, model, z, samples[cls], picks[cls], predicted, count)
        if features is None:
            terms["pose_prior"] = body.prior(pose)[0] / pose.shape[1]
            if skin_terms:
                terms.update(fit.body_terms(params, skin_terms, rng, SKIN_POINTS, out=posed))
        return losses.weighted_sum(terms, stage.weights), terms

    return evaluate


def _add_garment_terms(terms: dict, model, z, samples: GarmentSamples, picks, predicted, count: int) -> None:
    """Add one garment's Eq. 5 terms (mm), divided by the number of garments, to `terms`."""
    surface, free, seen = picks
    on_surface, at_free, at_seen = torch.split(predicted, [len(surface), len(free), len(seen)])
    free_distance = torch.as_tensor(samples.free_distance[free], dtype=torch.float32)
    terms["surface"] = terms["surface"] + losses.surface_term(on_surface) / count
    terms["free_space"] = terms["free_space"] + losses.free_space_term(at_free, free_distance) / count
    if len(seen):
        seen_distance = torch.as_tensor(samples.seen_distance[seen], dtype=torch.float32)
        terms["false_cloth"] = (terms["false_cloth"]
                                + losses.false_cloth(at_seen, seen_distance, model.threshold) / count)
    terms["latent"] = terms["latent"] + losses.latent_prior(model, z) / count


def _unposed_picks(fit: FitRun, samples: dict, picks: dict, by_kind: dict, shape, pose, posed, canonical) -> dict:
    """class -> (surface, free, seen) picked points in the garment's canonical pose: one unposing per canonical
    pose for all its garments, all from the one posed body and its canonical bodies."""
    body = fit.body
    posed_inverse = invert_affine(posed.transforms)  # shared by every canonical pose's unposing
    out = {}
    for kind, classes in by_kind.items():
        chunks = []
        for cls in classes:
            surface, free, seen = picks[cls]
            chunks += [samples[cls].surface[surface], samples[cls].free[free], samples[cls].seen[seen]]
        points = torch.as_tensor(np.concatenate(chunks), dtype=body.dtype)[None]
        unposed = body.unpose_points(points, shape, pose, fit.params.translation, kind=kind, posed=posed,
                                     canonical=canonical[kind], posed_inverse=posed_inverse)[0].float()
        start = 0
        for cls in classes:
            ends = start + np.cumsum([len(p) for p in picks[cls]])
            out[cls] = (unposed[start : ends[0]], unposed[ends[0] : ends[1]], unposed[ends[1] : ends[2]])
            start = ends[2]
    return out
