"""Training samples of one class, read from a wardrobe folder into memory as tensors.

Each sample file (`<class>/<index>.npz`, listed in `index.json`) holds the garment mesh, its type and
the body shape, the body's UV occlusion map (uint8), and distance samples: points quantised to uint16
within the box [box_lo, box_hi] and distances as float16.
"""
import json
import os
from dataclasses import dataclass

import numpy as np
import torch

from ..errors import InputError


@dataclass
class TrainingSet:
    points: torch.Tensor  # (G, N, 3) canonical frame, metres
    distances: torch.Tensor  # (G, N) clipped unsigned distances
    occlusion: torch.Tensor  # (G, 1, 128, 128) in [0, 1]
    body_shapes: torch.Tensor  # (G, S)
    types: list
    params: list
    garment_vertices: list  # (M, 3) arrays, for cluster selection and box margins
    garment_faces: list
    body_model: str  # the body the garments were made on (a body spec, as BodyModel.name gives it)


def read_sample(path: str) -> dict:
    with np.load(path, allow_pickle=False) as archive:
        data = {key: archive[key] for key in archive.files}
    lo, hi = data["box_lo"], data["box_hi"]
    data["points_m"] = (lo + (hi - lo) * (data["points"].astype(np.float64) / 65535.0)).astype(np.float32)
    return data


def load_training_set(folder: str, cls: str, limit: int | None = None) -> TrainingSet:
    index_path = os.path.join(folder, "index.json")
    if not os.path.isfile(index_path):
        raise InputError(f"{folder} has no index.json: make it with `smplicit-fit wardrobe --n N --out DIR`")
    with open(index_path) as handle:
        entries = [e for e in json.load(handle)["samples"] if e["class"] == cls]
    if limit:
        entries = entries[:limit]
    if not entries:
        raise InputError(f"{folder} holds no {cls} samples")
    points, distances, occlusion, shapes, vertices, faces, bodies = [], [], [], [], [], [], set()
    for entry in entries:
        data = read_sample(os.path.join(folder, entry["file"]))
        bodies.add(str(data["body_model"]))
        points.append(data["points_m"])
        distances.append(data["distance"].astype(np.float32))
        occlusion.append(data["occlusion"].astype(np.float32) / 255.0)
        shapes.append(data["body_shape"])
        vertices.append(data["garment_vertices"].astype(np.float64))
        faces.append(data["garment_faces"].astype(np.int64))
    if len(bodies) > 1:
        raise InputError(f"{folder} mixes {cls} garments made on different bodies ({', '.join(sorted(bodies))})")
    n = min(len(p) for p in points)
    return TrainingSet(
        points=torch.as_tensor(np.stack([p[:n] for p in points])),
        distances=torch.as_tensor(np.stack([d[:n] for d in distances])),
        occlusion=torch.as_tensor(np.stack(occlusion))[:, None],
        body_shapes=torch.as_tensor(np.stack(shapes)),
        types=[e["type"] for e in entries],
        params=[e["params"] for e in entries],
        garment_vertices=vertices,
        garment_faces=faces,
        body_model=bodies.pop(),
    )
