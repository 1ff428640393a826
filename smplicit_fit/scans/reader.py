"""Reading a scan file into the canonical frame (metres, +y up), with its labels and colours.

The file's units and up axis are guessed when not given (see units.py); the guess is reported in
`Scan.notes` and undone by `Scan.to_source`, so results can be written back in the scan's own frame.
"""
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import trimesh

from ..errors import InputError
from ..geometry.normals import unit_vectors
from ..geometry.transforms import AXES, apply_transform, up_axis_rotation
from .labels import read_labels, validate_labels
from .subsample import subsample_indices
from .units import UNIT_SCALE, check_height, detect_units, detect_up, validate_units

SCAN_EXTENSIONS = (".ply", ".obj", ".off", ".stl")
MIN_POINTS = 500


@dataclass
class Scan:
    """One scan in the canonical frame (metres, +y up; the facing direction is left to the fitter).

    points (N, 3) float64; faces (F, 3) int64 or None for a point cloud; labels (N,) uint8 or None;
    colors (N, 3) uint8 or None; normals (N, 3) float64 unit vectors or None (computed for meshes,
    zero for vertices no face uses; kept from the file for point clouds that have them);
    to_source (4, 4) float64 maps canonical points back to the file's frame and units;
    units / up: the file's units ('m'|'cm'|'mm') and up axis ('+x' ... '-z'), detected or given;
    notes: one-line messages for the user; source: the file read.
    """

    points: np.ndarray
    faces: np.ndarray | None
    labels: np.ndarray | None
    colors: np.ndarray | None
    normals: np.ndarray | None
    to_source: np.ndarray
    units: str
    up: str
    notes: list[str] = field(default_factory=list)
    source: Path | None = None

    def in_source_frame(self, points: np.ndarray) -> np.ndarray:
        """Canonical points (M, 3) expressed in the file's frame and units (M, 3)."""
        return apply_transform(self.to_source, np.asarray(points, dtype=np.float64))


@dataclass
class _Raw:
    """What a file holds, in its own frame and units, before any checks."""

    vertices: np.ndarray
    faces: np.ndarray | None
    colors: np.ndarray | None
    normals: np.ndarray | None
    labels: np.ndarray | None  # raw values of a PLY `label` property, unvalidated
    notes: list[str]


def read_scan(path, labels=None, up=None, units=None, seed: int = 0, max_points: int | None = None) -> Scan:
    """Read a .ply/.obj/.off/.stl mesh or point cloud into a Scan in the canonical frame.

    labels: optional .npy/.txt file with one label per vertex (overrides a PLY `label` property);
    up: the file's up axis ('+x' ... '-z'), detected when None; units: 'm'|'cm'|'mm', detected when None;
    max_points: when the scan has more vertices, keep a uniform random subset (fixed by `seed`) and drop faces.
    Any problem with the inputs raises a one-line InputError.
    """
    path = Path(path)
    name = path.name
    if units is not None:
        validate_units(units)
    if up is not None and up not in AXES:
        raise InputError(f"unknown up axis {up!r}: use one of {', '.join(AXES)}")
    if max_points is not None and max_points < MIN_POINTS:
        raise InputError(f"max points {max_points} is too few for a body scan: use at least {MIN_POINTS}")
    raw = _load(path)
    vertices, faces = raw.vertices, raw.faces
    notes = list(raw.notes)
    n = len(vertices)
    if n == 0:
        raise InputError(f"{name} has no vertices: is it a mesh or point cloud?")
    bad = ~np.isfinite(vertices).all(axis=1)
    if bad.any():
        raise InputError(
            f"{name} has {int(bad.sum())} of {n} vertices with NaN/inf coordinates: remove them and re-export"
        )
    if n < MIN_POINTS:
        raise InputError(f"{name}: too few points ({n}) for a body scan; need at least {MIN_POINTS}")
    if faces is not None and len(faces) and (faces.min() < 0 or faces.max() >= n):
        raise InputError(f"{name} has faces that refer to missing vertices: the file is corrupt, re-export it")

    scan_labels = None
    if labels is not None:
        scan_labels = read_labels(labels, n)
        if raw.labels is not None:
            notes.append(f"labels from {Path(labels).name} override the label property of {name}")
    elif raw.labels is not None:
        scan_labels = validate_labels(raw.labels, n, f"the label property of {name}")

    height = float(np.ptp(vertices, axis=0).max())
    if units is None:
        units, note = detect_units(height)
        if note:
            notes.append(note)
    check_height(height, units, name)
    scale = UNIT_SCALE[units]

    centroid, normals = vertices.mean(axis=0), raw.normals
    if faces is not None:
        centroid, normals = _mesh_centroid_and_normals(vertices, faces)
    elif normals is not None:
        normals = unit_vectors(normals)
    if up is None:
        up, note = detect_up(vertices, centroid)
        notes.append(note)
    rotation = up_axis_rotation(up)

    points = (vertices * scale) @ rotation.T
    if normals is not None:
        normals = normals @ rotation.T
    to_source = np.eye(4)
    to_source[:3, :3] = rotation.T / scale

    colors = raw.colors
    if max_points is not None and n > max_points:
        keep = subsample_indices(n, max_points, seed)
        points = points[keep]
        scan_labels = None if scan_labels is None else scan_labels[keep]
        colors = None if colors is None else colors[keep]
        normals = None if normals is None else normals[keep]
        if faces is not None:
            faces = None
            notes.append(f"subsampled {n} vertices to {max_points} (seed {seed}); faces dropped")
        else:
            notes.append(f"subsampled {n} points to {max_points} (seed {seed})")

    return Scan(
        points=np.ascontiguousarray(points, dtype=np.float64),
        faces=faces,
        labels=scan_labels,
        colors=colors,
        normals=normals,
        to_source=to_source,
        units=units,
        up=up,
        notes=notes,
        source=path,
    )


def _load(path: Path) -> _Raw:
    """The file's vertices, faces, colours, normals and raw labels, via trimesh; InputError if unreadable."""
    name = path.name
    if not path.is_file():
        raise InputError(f"scan file {path} not found: check the path")
    suffix = path.suffix.lower()
    if suffix not in SCAN_EXTENSIONS:
        raise InputError(
            f"{name}: unsupported scan format {path.suffix or '(no extension)'!r}; use .ply, .obj, .off or .stl"
        )
    if path.stat().st_size == 0:
        raise InputError(f"{name} is empty (0 bytes): re-export the scan")
    # process=False keeps every vertex, in file order, so labels stay aligned. fix_texture=False stops
    # the PLY loader splitting vertices along UV seams; maintain_order=True does the same for OBJ.
    options = {"ply": {"fix_texture": False}, "obj": {"maintain_order": True, "skip_materials": True}}
    try:
        loaded = trimesh.load(str(path), file_type=suffix[1:], process=False, **options.get(suffix[1:], {}))
        raw = _from_trimesh(loaded)
        if suffix == ".obj":
            raw = _restore_obj_tail(path, raw)
    except InputError:
        raise
    except Exception as error:  # trimesh and numpy raise many kinds on corrupt files
        reason = (str(error).strip().splitlines() or [type(error).__name__])[0][:120]
        raise InputError(f"cannot read {name} ({reason}): is it a valid {suffix[1:].upper()} file?") from None
    if suffix == ".stl" and raw.faces is not None and len(raw.vertices):
        # STL stores three separate corners per triangle; weld them so normals and areas make sense.
        mesh = trimesh.Trimesh(raw.vertices, raw.faces, process=False, validate=False)
        if np.isfinite(mesh.vertices).all():
            mesh.merge_vertices()
        raw = _Raw(np.asarray(mesh.vertices, np.float64), np.asarray(mesh.faces, np.int64), None, None, None, raw.notes)
    return raw


def _restore_obj_tail(path: Path, raw: _Raw) -> _Raw:
    """Put back trailing vertices that no face uses, which trimesh drops from textured OBJ files.

    Without them a labels file written for the OBJ's `v` lines would not line up. Faces keep their
    indices (maintain_order), so only the missing tail is parsed here; its colours are not recovered.
    """
    data = path.read_bytes()
    n = len(raw.vertices)
    count = data.count(b"\nv ") + data.count(b"\nv\t") + (data[:2] in (b"v ", b"v\t"))
    if count <= n or n == 0:
        return raw
    lines = re.findall(rb"(?m)^v[ \t]+([^\r\n]*)", data)
    last_kept = np.array(lines[n - 1].split()[:3], dtype=np.float64)
    if not np.allclose(last_kept, raw.vertices[-1], rtol=1e-6, atol=1e-9):
        return raw  # vertices were not kept in file order: nothing to restore safely
    tail = np.array([line.split()[:3] for line in lines[n:]], dtype=np.float64).reshape(-1, 3)
    notes = raw.notes + [f"{len(tail)} trailing vertices of {path.name} are used by no face: kept as isolated points"]
    return _Raw(np.concatenate([raw.vertices, tail]), raw.faces, None, None, None, notes)


def _from_trimesh(loaded) -> _Raw:
    """Flatten what trimesh.load returned (mesh, point cloud or scene) into one _Raw."""
    if isinstance(loaded, trimesh.Scene):
        parts = [g for g in loaded.dump() if isinstance(g, (trimesh.Trimesh, trimesh.PointCloud))]
        if not parts:
            return _Raw(np.zeros((0, 3)), None, None, None, None, [])
        if len(parts) == 1:
            return _from_geometry(parts[0])
        return _concatenate([_from_geometry(p) for p in parts])
    if isinstance(loaded, (trimesh.Trimesh, trimesh.PointCloud)):
        return _from_geometry(loaded)
    raise ValueError(f"holds a {type(loaded).__name__}, not a mesh or point cloud")


def _from_geometry(geometry) -> _Raw:
    """Vertices, faces, colours, normals and a raw `label` property of one trimesh geometry."""
    vertices = np.asarray(geometry.vertices, dtype=np.float64).reshape(-1, 3)
    n = len(vertices)
    faces = None
    colors = None
    if isinstance(geometry, trimesh.Trimesh):
        if len(geometry.faces):
            faces = np.asarray(geometry.faces, dtype=np.int64)
        if geometry.visual.kind == "vertex":
            colors = np.asarray(geometry.visual.vertex_colors)[:, :3]
    else:
        pc_colors = np.asarray(geometry.colors)
        if pc_colors.ndim == 2 and len(pc_colors) == n:
            colors = pc_colors[:, :3]
    if colors is not None:
        colors = np.ascontiguousarray(colors, dtype=np.uint8) if len(colors) == n else None
    ply = _ply_vertex_fields(geometry, n)
    normals = None
    if faces is None and all(k in ply for k in ("nx", "ny", "nz")):
        normals = np.column_stack([ply[k] for k in ("nx", "ny", "nz")]).astype(np.float64)
    return _Raw(vertices, faces, colors, normals, ply.get("label"), [])


def _ply_vertex_fields(geometry, n: int) -> dict:
    """Per-vertex PLY properties as flat (n,) arrays, from trimesh's raw PLY data.

    trimesh 5 does not put custom PLY properties in `vertex_attributes`; it keeps the parsed file in
    metadata['_ply_raw']['vertex']['data']: a structured array (binary, no list properties) or a
    dict of (n, 1) arrays (ASCII, or any list property).
    """
    try:
        data = geometry.metadata["_ply_raw"]["vertex"]["data"]
    except (KeyError, TypeError, AttributeError):
        return {}
    names = data.dtype.names if isinstance(data, np.ndarray) else list(data)
    fields = {}
    for key in names or ():
        value = np.asarray(data[key])
        if value.ndim == 2 and value.shape[1] == 1:
            value = value[:, 0]
        if value.ndim == 1 and len(value) == n:
            fields[key] = value
    return fields


def _concatenate(parts: list[_Raw]) -> _Raw:
    """Several geometries of one scene as one; sub-meshes that share one vertex list are not duplicated.

    trimesh's OBJ loader with maintain_order gives every material group the file's whole vertex list.
    """
    first = parts[0]
    shared = all(p.vertices.shape == first.vertices.shape and np.array_equal(p.vertices, first.vertices) for p in parts)
    if shared:
        faces = [p.faces for p in parts if p.faces is not None]
        return _Raw(first.vertices, np.concatenate(faces) if faces else None, first.colors, first.normals,
                    first.labels, [])
    vertices = np.concatenate([p.vertices for p in parts])
    notes = [f"the file holds {len(parts)} separate meshes/point clouds: read as one scan"]
    faces = None
    if all(p.faces is not None for p in parts):
        offsets = np.cumsum([0] + [len(p.vertices) for p in parts[:-1]])
        faces = np.concatenate([p.faces + o for p, o in zip(parts, offsets)])
    elif any(p.faces is not None for p in parts):
        notes.append("it mixes meshes and point clouds: faces dropped, read as a point cloud")
    colors = np.concatenate([p.colors for p in parts]) if all(p.colors is not None for p in parts) else None
    labels = np.concatenate([p.labels for p in parts]) if all(p.labels is not None for p in parts) else None
    return _Raw(vertices, faces, colors, None, labels, notes)


def _mesh_centroid_and_normals(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Area-weighted surface centroid (3,) and area-weighted unit vertex normals (N, 3) of a triangle mesh.

    Normals are zero for vertices no face uses; the centroid falls back to the vertex mean when every
    face is degenerate. Works per coordinate on flat arrays: a 5M-face mesh takes well under a second.
    """
    n = len(vertices)
    coords = [np.ascontiguousarray(vertices[:, k]) for k in range(3)]
    corners = [np.ascontiguousarray(faces[:, j]) for j in range(3)]
    a, b, c = ([axis[index] for axis in coords] for index in corners)
    u = [b[k] - a[k] for k in range(3)]
    v = [c[k] - a[k] for k in range(3)]
    cross = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
    double_area = np.sqrt(cross[0] ** 2 + cross[1] ** 2 + cross[2] ** 2)
    total = double_area.sum()
    if total > 0:
        centroid = np.array([(double_area * (a[k] + b[k] + c[k])).sum() for k in range(3)]) / (3.0 * total)
    else:
        centroid = vertices.mean(axis=0)
    summed = np.column_stack(
        [sum(np.bincount(index, weights=cross[k], minlength=n) for index in corners) for k in range(3)]
    )
    return centroid, unit_vectors(summed)
