"""The project's layout of a labelled synthetic scan with its ground truth (what `bench --data` reads).

    <name>/scan.ply       the scan, per-vertex `label` (0 skin, 1 upper, 2 pants, 3 skirt, 4 shoes, 5 hair, 255
                          a support), and colours when made with them
    <name>/truth.npz      body shape, pose (relative to the T-pose), posed body vertices; posed garments
    <name>/outfit.json    body model, and per garment its class, type and parameter vector
"""
import json
import os

import numpy as np

from ..scans import write_scan_ply
from . import storage
from .garment import Garment


def write_scan_folder(path, scan, body_name: str, seed=None) -> None:
    os.makedirs(path, exist_ok=True)
    write_scan_ply(os.path.join(path, "scan.ply"), scan.vertices, scan.faces, labels=scan.labels,
                   colors=getattr(scan, "colors", None))
    arrays = {
        "body_shape": scan.body_shape,
        "body_pose": scan.body_pose,
        "body_vertices": scan.body_vertices.astype(np.float32),
        "garment_count": np.array(len(scan.garments)),
    }
    for k, garment in enumerate(scan.garments):
        arrays[f"garment{k}_class"] = storage.text_array(garment.cls)
        arrays[f"garment{k}_vertices"] = garment.vertices.astype(np.float32)
        arrays[f"garment{k}_faces"] = garment.faces.astype(np.int32)
    storage.write_npz(os.path.join(path, "truth.npz"), arrays)
    with open(os.path.join(path, "outfit.json"), "w") as handle:
        json.dump({"body_model": body_name, "seed": seed, "garments": scan.outfit}, handle, indent=2, sort_keys=True)


def read_truth(path):
    """(arrays, posed garments, outfit record) of a scan folder."""
    arrays = storage.read_npz(os.path.join(path, "truth.npz"))
    garments = [
        Garment(
            str(arrays[f"garment{k}_class"]),
            "",
            {},
            arrays[f"garment{k}_vertices"].astype(np.float64),
            arrays[f"garment{k}_faces"].astype(np.int64),
            "posed",
        )
        for k in range(int(arrays["garment_count"]))
    ]
    with open(os.path.join(path, "outfit.json")) as handle:
        outfit = json.load(handle)
    return arrays, garments, outfit
