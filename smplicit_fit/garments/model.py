"""A trained garment model of one class: decoder, body encoding, latent space; loading and saving.

The file (`<class>.pt`, a torch archive of tensors and plain values) holds the decoder weights, the
cluster vertex indices and canonical pose of the body encoding, the extraction box margins, the latent
statistics (mean, covariance, PCA of z and of z_cut), named prototypes, and the training config and
seed that made it.
"""
import functools
import os
from dataclasses import dataclass, field

import numpy as np
import torch

from ..errors import InputError
from ..garment_classes import CANONICAL_POSE, CLASSES, D_MAX
from .network import GarmentDecoder

WEIGHTS_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "weights")
LATENT_DIMS = {"upper": (6, 12), "pants": (6, 12), "skirt": (6, 12), "shoes": (2, 2), "hair": (6, 12)}
CLUSTERS = {"upper": 500, "pants": 500, "skirt": 500, "shoes": 100, "hair": 500}
# Random codes keep each PCA coordinate within this many standard deviations (`LatentSpace.sample`). The
# record keeps no training code, only the types' mean codes (prototypes): these lie within 1.9 sd on every
# component of every class. Of the unbounded draws of seeds 1-100 (`sample --random` before), 5 of 500 gave
# no garment at 256^3 (upper 3, 13, 55; pants 26; skirt 84) and one a torn shoe (26), each with a coordinate
# at 2.4-3.3 sd. Truncated at 2.5 sd, the first draws of pants 26 and skirt 84 still gave none; at 2 sd every
# first draw gave a garment, and all 500 are valid (bench/bench_garment_model.py --part random --baseline).
TRUNCATION_SDS = 2.0


@dataclass
class LatentSpace:
    """Statistics of the training codes z = [z_cut, z_style]: what random samples and edits are drawn from."""

    mean: np.ndarray  # (Z,)
    covariance: np.ndarray  # (Z, Z)
    components: np.ndarray  # (Z, Z) PCA directions of z, rows, by decreasing variance
    variances: np.ndarray  # (Z,)
    cut_components: np.ndarray  # (C, C) PCA directions of z_cut alone
    cut_variances: np.ndarray
    prototypes: dict = field(default_factory=dict)  # name -> (Z,) mean code of that training type

    def to_dict(self):
        return {k: (v.tolist() if isinstance(v, np.ndarray) else {n: list(map(float, z)) for n, z in v.items()})
                for k, v in vars(self).items()}

    @classmethod
    def from_dict(cls, data):
        arrays = {k: np.asarray(v, dtype=np.float64) for k, v in data.items() if k != "prototypes"}
        prototypes = {n: np.asarray(z, dtype=np.float64) for n, z in data.get("prototypes", {}).items()}
        return cls(**arrays, prototypes=prototypes)

    @classmethod
    def fit(cls, codes: np.ndarray, cut_dim: int, types=None):
        mean = codes.mean(0)
        covariance = np.cov(codes.T) + 1e-8 * np.eye(codes.shape[1])
        variances, vectors = np.linalg.eigh(covariance)
        order = np.argsort(variances)[::-1]
        cut_cov = np.atleast_2d(np.cov(codes[:, :cut_dim].T))
        cut_var, cut_vec = np.linalg.eigh(cut_cov)
        cut_order = np.argsort(cut_var)[::-1]
        prototypes = {}
        if types is not None:
            for name in sorted(set(types)):
                prototypes[name] = codes[np.asarray(types) == name].mean(0)
        return cls(mean, covariance, vectors[:, order].T, variances[order], cut_vec[:, cut_order].T, cut_var[cut_order],
                   prototypes)

    @functools.cached_property
    def precision(self) -> np.ndarray:
        """Inverse covariance, for Mahalanobis priors on codes."""
        return np.linalg.inv(self.covariance)

    def moved_along(self, z: np.ndarray, component: int, sds: float) -> np.ndarray:
        """Code z (Z,) moved along PCA direction `component` by `sds` of its standard deviations."""
        return z + sds * np.sqrt(self.variances[component]) * self.components[component]

    def standardised(self, codes: np.ndarray) -> np.ndarray:
        """Codes (N, Z) in the PCA basis, each coordinate in standard deviations of its component (N, Z)."""
        return (np.asarray(codes) - self.mean) @ self.components.T / np.sqrt(np.maximum(self.variances, 1e-12))

    def sample(self, rng: np.random.Generator, count: int = 1, scale: float = 1.0,
               truncation: float | None = TRUNCATION_SDS) -> np.ndarray:
        """Codes (count, Z) from the fitted Gaussian, each PCA coordinate within `truncation` standard
        deviations (times `scale`); coordinates beyond are drawn again, from the same rng.

        The training codes cluster by type (the prototypes), and the Gaussian's far tails lie beyond every
        cluster: there the decoder gives no garment, or a torn one. truncation=None draws the whole,
        unbounded Gaussian (`multivariate_normal`, as codes were drawn before the truncation)."""
        if truncation is None:
            return rng.multivariate_normal(self.mean, self.covariance * scale**2, size=count)
        if not truncation > 0:
            raise ValueError(f"truncation must be a positive number of standard deviations, got {truncation}")
        coordinates = rng.standard_normal((count, len(self.mean)))
        beyond = np.abs(coordinates) > truncation
        while beyond.any():  # rejection per coordinate: the truncated normal, exactly
            coordinates[beyond] = rng.standard_normal(int(beyond.sum()))
            beyond = np.abs(coordinates) > truncation
        spread = scale * np.sqrt(np.maximum(self.variances, 0.0))
        return self.mean + (coordinates * spread) @ self.components


class GarmentModel(torch.nn.Module):
    """C(P_beta(p), z) for one class, with everything needed to use it on any body of its body model."""

    def __init__(self, cls: str, cluster_indices, box_margin_lo, box_margin_hi, body_model: str = "anny", config=None):
        super().__init__()
        cut_dim, style_dim = LATENT_DIMS[cls]
        self.cls = cls
        self.pose_kind = CANONICAL_POSE[cls]
        self.d_max = D_MAX[cls]
        self.cut_dim, self.style_dim = cut_dim, style_dim
        self.body_model = body_model
        self.register_buffer("cluster_indices", torch.as_tensor(np.asarray(cluster_indices), dtype=torch.long))
        self.decoder = GarmentDecoder(len(cluster_indices), cut_dim, style_dim)
        self.box_margin_lo = np.asarray(box_margin_lo, dtype=np.float64)
        self.box_margin_hi = np.asarray(box_margin_hi, dtype=np.float64)
        self.latent: LatentSpace | None = None
        self.config = dict(config or {})
        self.threshold = 0.002 if cls != "shoes" else 0.001  # t_d, metres

    @property
    def z_dim(self) -> int:
        return self.cut_dim + self.style_dim

    # --- the body-relative encoding ----------------------------------------------------------------------------
    def clusters(self, body, shape: torch.Tensor, canonical=None) -> torch.Tensor:
        """Cluster vertices (B, K, 3) of the shaped body in this class's canonical pose; differentiable in shape.
        canonical: the body's canonical_output(shape, pose_kind), where the caller has it already."""
        vertices = body.canonical(shape, self.pose_kind) if canonical is None else canonical.vertices
        return vertices[:, self.cluster_indices]

    def check_body(self, body) -> None:
        if body.name != self.body_model:
            raise InputError(
                f"the {self.cls} garment model was trained on the {self.body_model!r} body, not {body.name!r}; "
                f"train one for it (`smplicit-fit train {self.cls} --body SPEC --out DIR`) "
                "and pass it with --models DIR"
            )

    def box(self, body, shape: torch.Tensor):
        """Extraction box (lo, hi) of this class on the given body (canonical frame, metres)."""
        with torch.no_grad():
            clusters = self.clusters(body, shape)[0].cpu().numpy()
        return clusters.min(0) - self.box_margin_lo, clusters.max(0) + self.box_margin_hi

    def garment_udf(self, points, body, shape, z, clusters=None):
        """Unsigned distance (B, N) in metres at canonical points (B, N, 3) for codes z (B, Z).

        Differentiable in points, z and the body shape (through the cluster vertices); pass precomputed
        `clusters` to skip re-posing the body."""
        return self.udf_from_features(self.point_features(points, body, shape, clusters), z)

    def point_features(self, points, body, shape, clusters=None):
        """The code-independent part of the network at canonical points (B, N, 3); see `udf_from_features`."""
        with torch.autocast(points.device.type, enabled=False):  # the body and its bias stay float32
            if clusters is None:
                clusters = self.clusters(body, shape)
            bias = self.decoder.body_bias(clusters.float())
        return self.decoder.point_features(points, bias)

    def udf_from_features(self, features, z):
        """Unsigned distance (B, N) in metres from `point_features` for codes z (B, Z)."""
        return self.decoder.from_point_features(features, z[:, : self.cut_dim], z[:, self.cut_dim :])

    # --- files ---------------------------------------------------------------------------------------------------
    def save(self, path: str) -> None:
        record = {
            "format": 1,
            "class": self.cls,
            "body_model": self.body_model,
            "cluster_indices": self.cluster_indices.cpu(),
            "box_margin_lo": self.box_margin_lo.tolist(),
            "box_margin_hi": self.box_margin_hi.tolist(),
            "threshold": self.threshold,
            "decoder": {k: v.detach().cpu().float() for k, v in self.decoder.state_dict().items()},
            "latent": self.latent.to_dict() if self.latent is not None else None,
            "config": self.config,
        }
        tmp = path + ".partial"
        torch.save(record, tmp)
        os.replace(tmp, path)

    @classmethod
    def load(cls, path: str) -> "GarmentModel":
        if not os.path.isfile(path):
            raise InputError(f"garment model file not found: {path}")
        try:
            record = torch.load(path, map_location="cpu", weights_only=True)
        except Exception as error:  # a torch archive that does not load is a user file problem
            raise InputError(f"cannot read garment model {path}: {error}")
        if not isinstance(record, dict) or not {"class", "cluster_indices", "decoder"} <= set(record):
            raise InputError(f"{path} is not a garment model file (written by `smplicit-fit train`)")
        model = cls(
            record["class"], record["cluster_indices"].numpy(), record["box_margin_lo"], record["box_margin_hi"],
            record.get("body_model", "anny"), record.get("config"),
        )
        if "point_in.weight" in record["decoder"]:  # saved from a folded (evaluation) decoder
            model.decoder.fold_for_evaluation()
        model.decoder.load_state_dict(record["decoder"])
        model.decoder.fold_for_evaluation()
        model.threshold = float(record.get("threshold", model.threshold))
        if record.get("latent"):
            model.latent = LatentSpace.from_dict(record["latent"])
        model.eval()
        model.requires_grad_(False)  # loaded models are evaluated: fitting optimises codes, never the weights
        return model


def shipped_model_path(cls: str) -> str:
    return os.path.join(WEIGHTS_DIR, f"{cls}.pt")


def load_garment_model(cls: str, path: str | None = None) -> GarmentModel:
    """The shipped model of a class (or one from `path`)."""
    if cls not in CLASSES:
        raise InputError(f"unknown garment class {cls!r}; expected one of {', '.join(CLASSES)}")
    path = path or shipped_model_path(cls)
    if not os.path.isfile(path):
        raise InputError(f"no trained {cls} model at {path}; train one with `smplicit-fit train {cls} --out DIR`")
    model = GarmentModel.load(path)
    if model.cls != cls:
        raise InputError(f"{path} holds a {model.cls} model, not {cls}")
    return model


def model_for(cls: str, body, models: dict | None = None) -> GarmentModel:
    """The model of `cls` from `models` (class -> GarmentModel) or the shipped one, checked to fit `body`."""
    model = (models or {}).get(cls) or load_garment_model(cls)
    model.check_body(body)
    return model


def read_garment_models(paths) -> dict:
    """class -> GarmentModel from model files and folders (a folder gives each CLASS.pt directly in it, as
    `smplicit-fit train CLASS --out DIR` leaves it); a class given twice is refused."""
    models, origin = {}, {}
    for path in paths:
        if os.path.isdir(path):
            files = [os.path.join(path, f"{cls}.pt") for cls in CLASSES
                     if os.path.isfile(os.path.join(path, f"{cls}.pt"))]
            if not files:
                raise InputError(f"{path} holds no garment model ({', '.join(c + '.pt' for c in CLASSES)})")
        elif os.path.isfile(path):
            files = [path]
        else:
            raise InputError(f"garment model file or folder not found: {path}")
        for file in files:
            model = GarmentModel.load(file)
            if model.cls in models:
                raise InputError(f"two {model.cls} models given: {origin[model.cls]} and {file}")
            models[model.cls], origin[model.cls] = model, file
    return models
