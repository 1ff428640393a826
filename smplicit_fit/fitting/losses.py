"""Loss terms of the fitting stages (paper Sec. 4.2). Every term is a mean, so recipe weights are comparable.

Body terms are in cm^2 (squared distances), garment terms in mm (absolute distances), priors unitless.
Body (clothing-aware Chamfer): skin points attract the body closely; the body must stay inside the scan
where clothes cover it; garment points pull the body only weakly (clothes sit near, not on, the body);
joints when given; the pose prior; a weak shape prior; for a photo set, the body inside every view's person
mask and the masks covered (`photogrammetry.silhouette`).
Garments (Eq. 5): C(P_beta(unposed q), z) = d(q) for scan points of the garment (d = 0) and free-space
samples around them; no garment shell in the space in front of bare skin (`false_cloth`); a Mahalanobis
prior on z from the stored latent statistics.
"""
import numpy as np
import torch
from scipy.spatial import cKDTree

from ..body.skinning import QUERY_WORKERS
from ..garment_classes import LABELS
from ..garments.precision import network_precision
from ..geometry.normals import vertex_normals

ROBUST_SCALE = 0.03  # metres: residuals beyond this count less (Geman-McClure)
CM2 = 1e4  # m^2 -> cm^2
# false_cloth, in units of the class's threshold t_d: samples farther than ABSENT from the scanned garment
# count, and the field must stay above SHELL there. Past 3 t_d (10 mm for tops) the hems, cuffs and
# necklines near the bare skin are not counted.
FALSE_CLOTH_ABSENT = 3.0
FALSE_CLOTH_SHELL = 2.0


def geman_mcclure(residual: torch.Tensor, scale: float = ROBUST_SCALE) -> torch.Tensor:
    squared = residual.square()
    return squared * scale**2 / (squared + scale**2)


class BodyTerms:
    """Evaluates the body terms for a state; holds the per-fit constants (labels, faces, joint targets)."""

    def __init__(self, body, target, joints=None, shape_mean=None, silhouettes=None):
        self.body = body
        self.target = target
        self.faces = torch.as_tensor(body.faces, dtype=torch.long)
        labels = target.labels
        self.skin = np.nonzero(labels == LABELS["skin"])[0] if labels is not None else np.arange(len(target.points))
        self.clothed = (np.nonzero((labels != LABELS["skin"]) & (labels != 255))[0] if labels is not None
                        else np.zeros(0, int))
        self.joints = joints  # (mask (J,), positions (J, 3)) or None
        self.shape_mean = shape_mean
        self.silhouettes = silhouettes  # photogrammetry.silhouette.Silhouettes of a photo set, or None
        self.robust_scale = ROBUST_SCALE

    def __call__(self, state, weights: dict, rng: np.random.Generator, n_points: int,
                 robust_scale: float = ROBUST_SCALE, out=None) -> dict:
        """Terms of the given weights (zero-weight terms are skipped). robust_scale: residuals beyond it count
        less; early stages use a larger one so that far-away parts (a raised arm) still pull. out: the state's
        body output, where the caller has it already."""
        self.robust_scale = robust_scale
        out = state.body_output() if out is None else out
        vertices = out.vertices[0]
        terms = {}
        need_normals = weights.get("skin", 0) > 0 or weights.get("garment_attract", 0) > 0
        # Normals held fixed within a step, as point-to-plane ICP linearises: their gradient moves the fit
        # little and costs a tenth of a body step (area-weighted cross products back through every face).
        normals = vertex_normals(vertices.detach(), self.faces) if need_normals else None
        tree = cKDTree(vertices.detach().cpu().numpy()) if need_normals else None
        if weights.get("skin", 0) > 0 and len(self.skin):
            pick = self.skin[rng.integers(0, len(self.skin), min(n_points, len(self.skin)))]
            terms["skin"] = CM2 * self._to_body(pick, vertices, normals, tree, plane=0.8)
        if weights.get("garment_attract", 0) > 0 and len(self.clothed):
            pick = self.clothed[rng.integers(0, len(self.clothed), min(n_points, len(self.clothed)))]
            terms["garment_attract"] = CM2 * self._to_body(pick, vertices, normals, tree, plane=0.0)
        if weights.get("inside", 0) > 0 or weights.get("coverage", 0) > 0:
            # One sample of body vertices and one scan query serve both terms.
            sample = torch.as_tensor(rng.integers(0, len(vertices), min(n_points, len(vertices))))
            sampled = vertices[sample]
            index = self.target.nearest(sampled)
            if weights.get("inside", 0) > 0:
                outside = self.target.signed_offsets(sampled, index)
                terms["inside"] = CM2 * geman_mcclure(torch.relu(outside), self.robust_scale).mean()
            if weights.get("coverage", 0) > 0:
                anchor = torch.as_tensor(self.target.points[index], dtype=vertices.dtype)
                terms["coverage"] = CM2 * geman_mcclure((sampled - anchor).norm(dim=-1), self.robust_scale).mean()
        if self.silhouettes is not None and (weights.get("silhouette", 0) > 0
                                             or weights.get("silhouette_coverage", 0) > 0):
            sampled = vertices[torch.as_tensor(rng.integers(0, len(vertices), min(n_points, len(vertices))))]
            if weights.get("silhouette", 0) > 0:
                terms["silhouette"] = self.silhouettes.outside(sampled)
            if weights.get("silhouette_coverage", 0) > 0:
                terms["silhouette_coverage"] = self.silhouettes.coverage(sampled, rng)
        if weights.get("joints", 0) > 0 and self.joints is not None:
            mask, positions = self.joints
            terms["joints"] = CM2 * (out.joints[0][mask] - positions[mask]).square().sum(-1).mean()
        if weights.get("pose_prior", 0) > 0:
            terms["pose_prior"] = self.body.prior(state.pose())[0] / state.pose().shape[1]
        if weights.get("shape_prior", 0) > 0 and self.shape_mean is not None:
            terms["shape_prior"] = (state.shape()[0] - self.shape_mean).square().mean()
        return terms

    def _to_body(self, pick, vertices, normals, tree, plane):
        """Robust distance of scan points to the body: a blend of point-to-plane and point-to-point."""
        points = torch.as_tensor(self.target.points[pick], dtype=vertices.dtype)
        _, nearest = tree.query(points.numpy(), workers=QUERY_WORKERS)
        nearest = torch.as_tensor(nearest)
        offset = points - vertices[nearest]
        along = (offset * normals[nearest]).sum(-1)
        residual = torch.sqrt(plane * along.square() + (1 - plane) * offset.square().sum(-1) + 1e-12)
        return geman_mcclure(residual, self.robust_scale).mean()


def weighted_sum(terms: dict, weights: dict) -> torch.Tensor:
    total = None
    for name, value in terms.items():
        part = weights.get(name, 0.0) * value
        total = part if total is None else total + part
    return total if total is not None else torch.zeros(())


def surface_term(predicted: torch.Tensor) -> torch.Tensor:
    """Eq. 5 on the garment's scan points (d = 0): mean |C| in millimetres."""
    return 1000 * predicted.abs().mean()


def free_space_term(predicted: torch.Tensor, distance: torch.Tensor) -> torch.Tensor:
    """Eq. 5 on free-space samples: mean |C - d| in millimetres, d their clipped distance to the scan."""
    return 1000 * (predicted - distance).abs().mean()


def surface_error_mm(model, body, params, samples) -> float:
    """Mean |C(P_beta(unposed q), z)| (mm) over a garment's scan points `samples.surface`, with the codes and
    body as `params` hold them: Eq. 5's surface term, reported at a garment's start and end."""
    with torch.no_grad():
        shape, pose = params.shape(), params.pose()
        points = torch.as_tensor(samples.surface, dtype=body.dtype)[None]
        unposed = body.unpose_points(points, shape, pose, params.translation, kind=model.pose_kind).float()
        with network_precision():
            predicted = model.garment_udf(unposed, body, shape.float(), params.codes[model.cls])[0].float()
        return float(surface_term(predicted))


def false_cloth(predicted: torch.Tensor, distance: torch.Tensor, threshold: float) -> torch.Tensor:
    """Mean depth (mm) by which the garment's shell (field below 2 t_d) reaches samples that lie well away
    from the scanned garment (scan distance above 3 t_d), over those samples.

    The L1 free-space term cannot open a jacket over a bare chest: a closing film across the gap costs it
    only the few samples within millimetres of the film, no more than a field a little too low anywhere
    else. This hinge counts only what the extraction would turn into cloth."""
    absent = distance > FALSE_CLOTH_ABSENT * threshold
    if not bool(absent.any()):
        return predicted.sum() * 0.0
    return 1000 * torch.relu(FALSE_CLOTH_SHELL * threshold - predicted[absent]).mean()


def latent_prior(model, z: torch.Tensor) -> torch.Tensor:
    """Squared Mahalanobis distance of z (1, Z) to the training codes, per dimension."""
    latent = model.latent
    offset = z[0] - torch.as_tensor(latent.mean, dtype=z.dtype)
    return offset @ torch.as_tensor(latent.precision, dtype=z.dtype) @ offset / len(offset)
