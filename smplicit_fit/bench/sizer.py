"""Reading scans in the SIZER dataset's own layout, for users who hold it.

One folder per scan with: the scan OBJ (with texture coordinates), its JPG texture, a UV segmentation PNG
whose colours mean floor/noise (0, 0, 0; dropped), upper garment (255, 0, 0), lower garment (0, 255, 0)
and other (0, 0, 255: skin, hair, shoes; fitted as skin), and where present a registration
`singlemesh_*.npz` (SMPL betas, pose, trans).
"""
import glob
import os
from dataclasses import dataclass

import numpy as np
import trimesh
from PIL import Image

from ..errors import InputError
from ..garment_classes import LABELS

SEGMENT_COLOURS = np.array([[0, 0, 0], [255, 0, 0], [0, 255, 0], [0, 0, 255]], dtype=np.float64)
SEGMENT_LABELS = np.array([255, LABELS["upper"], LABELS["pants"], LABELS["skin"]], dtype=np.uint8)  # 255: dropped


@dataclass
class SizerScan:
    name: str
    folder: str
    vertices: np.ndarray  # (N, 3) in the file's frame, noise removed
    faces: np.ndarray
    labels: np.ndarray  # (N,) 0 skin (other), 1 upper, 2 lower
    registration: dict | None  # betas, pose, trans


def _find(folder, patterns):
    for pattern in patterns:
        found = sorted(glob.glob(os.path.join(folder, pattern)))
        if found:
            return found[0]
    return None


def vertex_labels(uv: np.ndarray, segmentation: np.ndarray) -> np.ndarray:
    """Label (N,) of each vertex from the segmentation image at its texture coordinate (nearest colour)."""
    height, width = segmentation.shape[:2]
    col = np.clip(np.round(uv[:, 0] * (width - 1)).astype(int), 0, width - 1)
    row = np.clip(np.round((1.0 - uv[:, 1]) * (height - 1)).astype(int), 0, height - 1)
    colours = segmentation[row, col, :3].astype(np.float64)
    nearest = np.linalg.norm(colours[:, None, :] - SEGMENT_COLOURS[None], axis=-1).argmin(1)
    return SEGMENT_LABELS[nearest]


def read_sizer_scan(folder: str) -> SizerScan:
    obj = _find(folder, ["*.obj"])
    seg = _find(folder, ["*seg*.png", "*label*.png", "*.png"])
    if obj is None or seg is None:
        raise InputError(f"{folder}: a SIZER scan folder needs a scan .obj and a UV segmentation .png")
    try:
        mesh = trimesh.load(obj, process=False, maintain_order=True, force="mesh")
    except Exception as error:
        raise InputError(f"{obj}: cannot read ({error})")
    uv = getattr(mesh.visual, "uv", None)
    if uv is None or len(uv) != len(mesh.vertices):
        raise InputError(f"{obj}: the scan has no per-vertex texture coordinates to read its segmentation with")
    segmentation = np.asarray(Image.open(seg).convert("RGB"))
    labels = vertex_labels(np.asarray(uv), segmentation)
    keep = labels != 255
    kept_faces = np.asarray(mesh.faces)[keep[mesh.faces].all(1)]
    remap = np.full(len(keep), -1)
    remap[np.nonzero(keep)[0]] = np.arange(int(keep.sum()))
    registration = None
    npz = _find(folder, ["singlemesh_*.npz"])
    if npz:
        with np.load(npz, allow_pickle=False) as data:
            registration = {k: np.asarray(data[k]) for k in ("betas", "pose", "trans") if k in data.files}
    return SizerScan(os.path.basename(os.path.normpath(folder)), folder, np.asarray(mesh.vertices)[keep],
                     remap[kept_faces], labels[keep], registration)


def list_sizer_scans(root: str) -> list:
    """Scan folders under root (folders holding an .obj), sorted."""
    if not os.path.isdir(root):
        raise InputError(f"--sizer: {root} is not a folder")
    folders = sorted({os.path.dirname(p) for p in glob.glob(os.path.join(root, "**", "*.obj"), recursive=True)})
    if not folders:
        raise InputError(f"--sizer: no scan .obj files under {root}")
    return folders
