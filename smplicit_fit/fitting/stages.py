"""The stage functions a recipe runs, one per `Stage.kind`, and the loop that drives them."""
import dataclasses
import time

import numpy as np
import torch
from torch.nn.utils import parametrize

from ..body import JOINT_INDEX
from ..garments.precision import network_precision
from . import losses
from .global_init import global_fit
from .parallel import side_by_side
from .recipe import Stage, learning_rate


class StageReport(dict):
    """What a stage did: name, iterations run, first and final loss, per-term final values, seconds."""


def optimise(stage: Stage, groups, evaluate, on_iteration=None) -> StageReport:
    """Adam over parameter `groups` for the stage's iterations; evaluate() -> (loss, terms dict). Stops early
    when the loss improves by less than `stage.tolerance` (relative) over 20 iterations."""
    started = time.perf_counter()
    optimizer = torch.optim.Adam(groups, lr=stage.lr)
    history = []
    terms = {}
    for iteration in range(stage.iterations):
        for group in optimizer.param_groups:
            group["lr"] = learning_rate(stage, iteration) * group.get("factor", 1.0)
        loss, terms = evaluate()
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
        history.append(loss.item())
        if on_iteration:
            on_iteration(iteration + 1, history[-1])
        if stage.tolerance > 0 and iteration >= 40:
            before = np.mean(history[-40:-20])
            after = np.mean(history[-20:])
            if before - after < stage.tolerance * abs(before):
                break
    return StageReport(
        name=stage.name,
        kind=stage.kind,
        iterations=len(history),
        first_loss=history[0] if history else None,
        final_loss=float(np.mean(history[-5:])) if history else None,
        terms={k: float(v.detach()) if torch.is_tensor(v) else float(v) for k, v in terms.items()},
        seconds=time.perf_counter() - started,
    )


def run_global(stage: Stage, state, target, context, progress=None) -> StageReport:
    started = time.perf_counter()
    fit = global_fit(state.body, target.points, starts=stage.starts, evaluations=stage.evaluations, seed=context.seed)
    with torch.no_grad():
        shape = torch.as_tensor(fit.shape, dtype=state.body.dtype)[None]
        state.shape_raw.copy_(torch.logit(shape.clamp(0.02, 0.98)) if state.bounded else shape)
        state.body_pose.copy_(torch.as_tensor(fit.pose, dtype=state.body.dtype)[None, 1:])
        state.orientation.copy_(torch.as_tensor(fit.orientation, dtype=state.body.dtype)[None])
        state.translation.copy_(torch.as_tensor(fit.translation, dtype=state.body.dtype)[None])
    if fit.flipped:
        context.notes.append("the scan's up axis was upside down; the fit turned it over")
        context.flip_scan = True
    if progress:
        progress(stage.name, 1, 1, fit.cost)
    return StageReport(name=stage.name, kind="global", iterations=fit.evaluations, first_loss=None,
                       final_loss=fit.cost, terms={"chamfer": fit.cost}, seconds=time.perf_counter() - started)


def run_body(stage: Stage, state, target, context, progress=None) -> StageReport:
    state.free(stage.free)
    groups = state.param_groups(stage.free, stage.lr)
    terms_of = context.body_terms
    rng = np.random.default_rng([context.seed, 7, len(context.reports)])

    def evaluate():
        terms = terms_of(state, stage.weights, rng, stage.points, stage.robust_scale)
        return losses.weighted_sum(terms, stage.weights), terms

    report = optimise(stage, groups, evaluate, lambda i, l: progress and progress(stage.name, i, stage.iterations, l))
    state.free(())
    return report


def mirror_pose(pose: torch.Tensor) -> torch.Tensor:
    """The pose (B, J, 3) of the mirror image across the body's mid-plane: left and right joints swap and each
    axis-angle (rx, ry, rz) becomes (rx, -ry, -rz)."""
    from ..body import FITTING_JOINTS

    partner = [FITTING_JOINTS.index(n.replace("left_", "right_") if n.startswith("left_") else n.replace("right_", "left_"))
               for n in FITTING_JOINTS]
    sign = torch.tensor([1.0, -1.0, -1.0], dtype=pose.dtype)
    return pose[:, partner] * sign


def run_body_hypotheses(stage: Stage, state, target, context, progress=None) -> StageReport:
    """The body stage from the placement found and from it turned round about the vertical (front and back of
    a person are easy to confuse from a placement alone), side by side on two cores where there are two; the
    state keeps the better of the two."""
    if stage.hypotheses < 2:
        return run_body(stage, state, target, context, progress)
    started = time.perf_counter()
    placed, turned = state.copy(), state.copy()
    turn_round(turned)

    def fit_from(start):
        def task(here):
            state.restore(start)
            report = run_body(stage, state, target, context, progress if here else None)
            return report, dataclasses.replace(state.copy(), body=None)  # the body model stays behind
        return task

    (first, first_state), (second, second_state) = side_by_side([fit_from(placed), fit_from(turned)])
    first["seconds"] = second["seconds"] = time.perf_counter() - started  # the stage's time is both fits'
    if first["final_loss"] <= second["final_loss"]:
        state.restore(first_state)
        first["turned_round"] = False
        first["other_final_loss"] = second["final_loss"]
        return first
    state.restore(second_state)
    second["turned_round"] = True
    second["other_final_loss"] = first["final_loss"]
    context.notes.append("the person faces the other way than the placement first guessed; kept the turned fit")
    return second


def turn_round(state) -> None:
    """Turn the state's body half a turn about the vertical through its pelvis, its pose mirrored: seen from
    behind, the arm raised on one side is the other arm."""
    from scipy.spatial.transform import Rotation

    with torch.no_grad():
        # R' = R_y(pi) R, t' = R_y(pi)(t - c) + c.
        pelvis = state.body_output().joints[0, 0]
        turn = Rotation.from_rotvec([0.0, np.pi, 0.0])
        rotation = turn * Rotation.from_rotvec(state.orientation[0].numpy())
        state.orientation.copy_(torch.as_tensor(rotation.as_rotvec(), dtype=state.orientation.dtype)[None])
        half = torch.as_tensor(turn.as_matrix(), dtype=state.translation.dtype)
        state.translation.copy_(((state.translation[0] - pelvis) @ half.T + pelvis)[None])
        state.body_pose.copy_(mirror_pose(state.pose())[:, 1:])


class GarmentSamples:
    """Per garment: scan points of its class (d = 0), free-space samples (d from the scan) and, given
    `seen_rng`, as many samples in front of bare skin (`seen`, for the false-cloth term), drawn once.

    The seen samples come from their own generator, so that a stage without that term draws exactly what
    it drew before the term existed."""

    def __init__(self, target, cls, rng, ratio, limit=30000, seen_rng=None):
        surface = target.class_points(cls)
        if len(surface) > limit:
            surface = surface[rng.choice(len(surface), limit, replace=False)]
        self.surface = target.points[surface]
        self.free, self.free_distance = target.free_space_samples(cls, int(len(self.surface) * ratio) + 1, rng)
        self.seen, self.seen_distance = np.zeros((0, 3)), np.zeros(0)
        if seen_rng is not None:
            self.seen, self.seen_distance = target.seen_through_samples(cls, len(self.free), seen_rng)

    def unpose(self, body, shape, pose, translation, kind):
        """The surface, free-space and seen samples unposed."""
        points = np.concatenate([self.surface, self.free, self.seen])
        unposed = body.unpose_points(torch.as_tensor(points, dtype=body.dtype)[None], shape, pose, translation, kind=kind)[0]
        ends = np.cumsum([len(self.surface), len(self.free)])
        return unposed[: ends[0]], unposed[ends[0] : ends[1]], unposed[ends[1] :]

    def canonical_targets(self, body, shape, pose, translation, kind):
        """All samples unposed (N, 3) float32 with the distances (N,) the garment should have there."""
        with torch.no_grad():
            surface, free, _ = self.unpose(body, shape, pose, translation, kind)
        distances = torch.cat([torch.zeros(len(surface)), torch.as_tensor(self.free_distance, dtype=torch.float32)])
        return torch.cat([surface, free]).float(), distances


def run_garments(stage: Stage, state, target, context, progress=None) -> StageReport:
    """Eq. 5 for all garments jointly; the body is re-unposed every iteration only if it is free.

    With the body still, the code-independent part of each network is computed once for all of the stage's
    samples (`point_features`), and each step only what the codes touch (upper, 6000 samples, 2-core Xeon
    without bfloat16: about 80 against 100 ms a step with its gradient)."""
    body = state.body
    state.free(stage.free)
    groups = state.param_groups(stage.free, stage.lr)
    body_free = any(name in stage.free for name in ("orientation", "translation", "shape", "pose"))
    rng = np.random.default_rng([context.seed, 8, len(context.reports)])
    seen_rng = np.random.default_rng([context.seed, 9, len(context.reports)]) if stage.weights.get("false_cloth") else None
    samples = {}
    for cls, model in context.models.items():
        samples[cls] = GarmentSamples(target, cls, rng, context.recipe.free_space_ratio, seen_rng=seen_rng)
    features = {}
    if not body_free:
        with torch.no_grad(), parametrize.cached():
            shape, pose = state.shape(), state.pose()
            for cls, model in context.models.items():
                # The body stays out of the autocast: its vertices would come out in bfloat16, millimetres off
                # and not convertible for the nearest-vertex search.
                points = torch.cat(samples[cls].unpose(body, shape, pose, state.translation, model.pose_kind)).float()[None]
                with network_precision():
                    features[cls] = model.point_features(points, body, shape)[0]
    per_garment = max(100, stage.points)
    skin_terms = {k: v for k, v in stage.weights.items() if k in ("skin", "inside")}

    by_kind = {}
    for cls, model in context.models.items():
        by_kind.setdefault(model.pose_kind, []).append(cls)

    seen_picks = np.random.default_rng([context.seed, 10, len(context.reports)])

    def draw():
        """Indices of this iteration's surface, free-space and seen samples, per garment."""
        picks = {}
        for cls, s in samples.items():
            picks[cls] = (rng.integers(0, len(s.surface), min(per_garment, len(s.surface))),
                          rng.integers(0, max(1, len(s.free)), min(per_garment, max(1, len(s.free)))),
                          seen_picks.integers(0, len(s.seen), min(per_garment, len(s.seen))) if len(s.seen) else
                          np.zeros(0, np.int64))
        return picks

    def canonical_points(picks, shape, pose, posed, canonical):
        """Per garment (surface, free, seen) points in its canonical pose, unposed now: one unposing per
        canonical pose for all its garments, all from the one posed body and its canonical bodies."""
        out = {}
        for kind, classes in by_kind.items():
            chunks = []
            for cls in classes:
                ps, pf, pz = picks[cls]
                chunks += [samples[cls].surface[ps], samples[cls].free[pf], samples[cls].seen[pz]]
            points = torch.as_tensor(np.concatenate(chunks), dtype=body.dtype)[None]
            unposed = body.unpose_points(points, shape, pose, state.translation, kind=kind, posed=posed,
                                         canonical=canonical[kind])[0].float()
            start = 0
            for cls in classes:
                ends = start + np.cumsum([len(p) for p in picks[cls]])
                out[cls] = (unposed[start : ends[0]], unposed[ends[0] : ends[1]], unposed[ends[1] : ends[2]])
                start = ends[2]
        return out

    def evaluate():
        terms = {"surface": 0.0, "free_space": 0.0, "latent": 0.0}
        if seen_rng is not None:
            terms["false_cloth"] = 0.0
        shape, pose = state.shape(), state.pose()
        picks = draw()
        if body_free:  # each body pose once per step, in one batch: the unposing and the encodings share them
            posed, canonical = body.posed_and_canonical(shape, pose, state.translation, list(by_kind))
            points_of = canonical_points(picks, shape, pose, posed, canonical)
        for cls, model in context.models.items():
            z = state.codes[cls]
            s, (ps, pf, pz) = samples[cls], picks[cls]
            with network_precision():
                if body_free:
                    points = torch.cat(points_of[cls])[None]
                    clusters = model.clusters(body, shape, canonical=canonical[model.pose_kind])
                    predicted = model.garment_udf(points, body, shape.float(), z, clusters=clusters)[0].float()
                else:
                    rows = torch.as_tensor(np.concatenate([ps, len(s.surface) + pf, len(s.surface) + len(s.free) + pz]))
                    predicted = model.udf_from_features(features[cls][rows][None], z)[0].float()
            on_surface, free, seen = torch.split(predicted, [len(ps), len(pf), len(pz)])
            target_free = torch.as_tensor(s.free_distance[pf], dtype=torch.float32)
            # In millimetres, so that recipe weights read naturally.
            terms["surface"] = terms["surface"] + 1000 * on_surface.abs().mean() / len(context.models)
            terms["free_space"] = terms["free_space"] + 1000 * (free - target_free).abs().mean() / len(context.models)
            if len(pz):
                seen_distance = torch.as_tensor(s.seen_distance[pz], dtype=torch.float32)
                false_cloth = losses.false_cloth(seen, seen_distance, model.threshold)
                terms["false_cloth"] = terms["false_cloth"] + false_cloth / len(context.models)
            terms["latent"] = terms["latent"] + losses.latent_prior(model, z) / len(context.models)
        if body_free:
            terms["pose_prior"] = body.prior(pose)[0] / pose.shape[1]
            if skin_terms:
                terms.update(context.body_terms(state, skin_terms, rng, 2000, out=posed))
        return losses.weighted_sum(terms, stage.weights), terms

    # The networks' weight-normalised weights are fixed during a fit: computed once, not every iteration.
    with parametrize.cached():
        report = optimise(stage, groups, evaluate, lambda i, l: progress and progress(stage.name, i, stage.iterations, l))
    state.free(())
    return report


STAGES = {"global": run_global, "body": run_body_hypotheses, "garments": run_garments}


def joint_targets(body, joints: dict):
    """(mask (J,), positions (J, 3)) from named joints; unknown names are an error for the caller."""
    mask = torch.zeros(len(body.joint_names), dtype=torch.bool)
    positions = torch.zeros(len(body.joint_names), 3, dtype=body.dtype)
    for name, xyz in joints.items():
        mask[JOINT_INDEX[name]] = True
        positions[JOINT_INDEX[name]] = torch.as_tensor(xyz, dtype=body.dtype)
    return mask, positions
