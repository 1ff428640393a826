"""The outfit folder, the product of a fit (DESIGN 7): write, read back, validate.

    outfit.json   body model and parameters; per garment its class, z_cut, z_style, metrics; the recipe,
                  per-stage losses, notes, versions, seed
    body.ply      the posed body in the scan's frame
    <class>.ply   each garment posed in the scan's frame
    canonical/    body and garments in their canonical poses (T-pose; A*-pose for pants and skirts)
    avatar.glb    the rigged avatar (glTF 2.0: skeleton, skinned body and garments, a clip; metres, +Y up)
    viewer.html   the avatar in a self-contained three.js page (opens offline with a double-click)
    turntable.gif the dressed avatar turning once
    preview.png   front, side and back: the scan beside the fit
    labels.npy    the per-vertex labels the fit used (given or found), in the scan's vertex order
    (from photos, also scan.ply, the coloured person surface fitted; sfm/, the cameras; masks/: fit_photos)

outfit.json alone is enough to rebuild every mesh with the garment models.
"""
import json
import os
from dataclasses import dataclass, field

import numpy as np
import trimesh

from . import __version__, render
from .errors import InputError
from .garment_classes import CLASSES
from .geometry.transforms import apply_transform

FORMAT = 1


@dataclass
class GarmentFit:
    cls: str
    z: list
    cut_dim: int
    vertices: np.ndarray  # posed, scan frame
    faces: np.ndarray
    canonical_vertices: np.ndarray
    canonical_faces: np.ndarray
    canonical_pose: str = "t_pose"
    metrics: dict = field(default_factory=dict)
    colours: np.ndarray | None = None  # (V, 3) uint8 per posed vertex, from a coloured scan or the photos

    def record(self) -> dict:
        return {
            "class": self.cls,
            "z": list(map(float, self.z)),
            "z_cut": list(map(float, self.z[: self.cut_dim])),
            "z_style": list(map(float, self.z[self.cut_dim :])),
            "canonical_pose": self.canonical_pose,
            "metrics": self.metrics,
            "files": {"posed": f"{self.cls}.ply", "canonical": f"canonical/{self.cls}.ply"},
        }


@dataclass
class Outfit:
    """A fitted body and its garments: posed meshes in the scan file's frame and units, canonical meshes in the
    canonical frame (metres, y up, facing +z), parameters, labels (V,) in the scan's vertex order, and `info`
    (the whole recipe, per-stage reports, notes, seed, timings). `save(folder)` / `Outfit.load(folder)`."""

    body_model: str
    shape: list
    pose: list  # (J, 3) axis-angles relative to the T-pose, canonical frame
    translation: list
    to_scan: np.ndarray  # (4, 4) canonical frame -> the scan file's frame
    body_vertices: np.ndarray  # posed, scan frame
    body_faces: np.ndarray
    body_canonical: np.ndarray
    garments: list = field(default_factory=list)
    labels: np.ndarray | None = None
    info: dict = field(default_factory=dict)  # recipe, stages, notes, seed, timings, source
    body_colours: np.ndarray | None = None  # (V, 3) uint8 per body vertex, from a coloured scan or the photos

    def garment(self, cls: str) -> GarmentFit:
        for g in self.garments:
            if g.cls == cls:
                return g
        raise KeyError(cls)

    def repose(self, pose, body_model=None, push: bool = True) -> "Outfit":
        """This outfit in another pose: a name ('t-pose', 'walk', ...), a pose file, or a (1, J, 3) tensor
        (`editing.repose`). body_model: the loaded BodyModel, where the caller has it."""
        from .editing.repose import repose

        return repose(self, pose, body_model, push)

    def edit(self, edits=None, body_model=None, models=None, seed: int = 0, **changes) -> "Outfit":
        """This outfit with its garments or body changed (`editing.edit.Edits`; or its fields as keywords,
        e.g. prototype={"upper": "hoodie"}, body={"height": 1.80}). models: {class: GarmentModel} where the
        outfit was fitted with its own; seed: for `add={"skirt": "random"}`."""
        from .editing.edit import Edits, edit

        if edits is not None and changes:
            raise TypeError("give the edits either as an Edits or as keywords, not both")
        return edit(self, edits if edits is not None else Edits(**changes), body_model, models, seed)

    def record(self) -> dict:
        return {
            "format": FORMAT,
            "smplicit_fit_version": __version__,
            "body": {
                "model": self.body_model,
                "shape": list(map(float, self.shape)),
                "pose": [list(map(float, j)) for j in self.pose],
                "translation": list(map(float, self.translation)),
                "frame": "canonical (metres, y up, facing +z); to_scan maps it to the scan's frame",
                "to_scan": np.asarray(self.to_scan).tolist(),
            },
            "garments": [g.record() for g in self.garments],
            **self.info,
        }

    def save(self, folder: str, preview_scan=None, preview=None) -> None:
        """Write the folder's files (into an existing, empty folder; the CLI stages and renames it). preview:
        the picture for preview.png (RGB array) where it is not the default (`preview(preview_scan)`)."""
        from .avatar.files import write_avatar_files

        os.makedirs(os.path.join(folder, "canonical"), exist_ok=True)
        _mesh(self.body_vertices, self.body_faces, self.body_colours).export(os.path.join(folder, "body.ply"))
        _mesh(self.body_canonical, self.body_faces, self.body_colours).export(
            os.path.join(folder, "canonical", "body.ply"))
        for g in self.garments:
            _mesh(g.vertices, g.faces, g.colours).export(os.path.join(folder, f"{g.cls}.ply"))
            trimesh.Trimesh(g.canonical_vertices, g.canonical_faces, process=False).export(
                os.path.join(folder, "canonical", f"{g.cls}.ply")
            )
        # The turntable and the preview draw the same meshes: their ray casting and normals are built once.
        fit = render.Scene(self.fit_drawables())
        write_avatar_files(self, folder, title=self.title(), fit=fit)
        if self.labels is not None:
            np.save(os.path.join(folder, "labels.npy"), np.asarray(self.labels, np.uint8))
        with open(os.path.join(folder, "outfit.json"), "w") as handle:
            json.dump(self.record(), handle, indent=2)
        render.save_png(os.path.join(folder, "preview.png"),
                        self.preview(preview_scan, fit=fit) if preview is None else preview)

    def title(self) -> str:
        """A name for the outfit's pages: its source's file or folder name."""
        source = str(self.info.get("source", "")).rstrip("/\\")
        return os.path.basename(source) or "outfit"

    def fit_drawables(self) -> list:
        """The body and garments as `render.Drawable`s in the canonical frame, each in its own colours or its
        class's."""
        # Views are taken in the canonical frame, so the scan's frame is undone for rendering.
        to_canonical = np.linalg.inv(self.to_scan)
        fit = [render.Drawable(apply_transform(to_canonical, self.body_vertices), self.body_faces,
                               color=render.PALETTE["skin"], vertex_colors=self.body_colours)]
        fit += [render.Drawable(apply_transform(to_canonical, g.vertices), g.faces, color=render.PALETTE[g.cls],
                                vertex_colors=g.colours) for g in self.garments]
        return fit

    def preview(self, scan=None, height=420, bounds=None, fit=None) -> np.ndarray:
        """Front, side and back of the scan (labels as colours) beside the same views of the fit. bounds: the
        (lo, hi) canonical-frame box to frame (default: what is drawn), e.g. two outfits' for the same scale.
        fit: `fit_drawables()` as a `render.Scene`, where the caller has one to draw again."""
        groups = [render.Scene(self.fit_drawables()) if fit is None else fit]
        if scan is not None:
            vertices, faces, labels = scan
            colours = render.label_colors(labels) if labels is not None else None
            drawable = render.Drawable(vertices, faces, color=render.PALETTE["scan"], vertex_colors=colours,
                                       point_radius_px=1.2)
            groups.insert(0, render.Scene([_in_frame(drawable, np.linalg.inv(self.to_scan))]))
        if bounds is None:
            boxes = [group.bounds() for group in groups]
            bounds = np.min([lo for lo, _ in boxes], axis=0), np.max([hi for _, hi in boxes], axis=0)
        rows = []
        for group in groups:
            rows.append(render.hstack(render.render_views(group, ("front", "side", "back"), height, bounds=bounds)))
        return render.hstack(rows, gap=24)

    def canonical_bounds(self):
        """(lo (3,), hi (3,)) of the posed body and garments in the canonical frame."""
        to_canonical = np.linalg.inv(self.to_scan)
        corners = np.concatenate([apply_transform(to_canonical, v) for v in
                                  [self.body_vertices, *(g.vertices for g in self.garments)]])
        return corners.min(0), corners.max(0)

    @classmethod
    def load(cls, folder: str) -> "Outfit":
        """The outfit a `save` wrote; a folder that is not one is a one-line InputError."""
        problems = validate_folder(folder)
        if problems:
            raise InputError(f"{folder} is not a valid outfit folder: {problems[0]}")
        with open(os.path.join(folder, "outfit.json")) as handle:
            record = json.load(handle)
        body = trimesh.load(os.path.join(folder, "body.ply"), process=False)
        body_canonical = trimesh.load(os.path.join(folder, "canonical", "body.ply"), process=False)
        garments = []
        for g in record["garments"]:
            posed = trimesh.load(os.path.join(folder, g["files"]["posed"]), process=False)
            canonical = trimesh.load(os.path.join(folder, g["files"]["canonical"]), process=False)
            garments.append(GarmentFit(g["class"], g["z"], len(g["z_cut"]), np.asarray(posed.vertices),
                                       np.asarray(posed.faces), np.asarray(canonical.vertices),
                                       np.asarray(canonical.faces), g["canonical_pose"], g["metrics"],
                                       _vertex_colours(posed)))
        labels_path = os.path.join(folder, "labels.npy")
        info = {k: v for k, v in record.items() if k not in ("format", "smplicit_fit_version", "body", "garments")}
        return cls(
            record["body"]["model"], record["body"]["shape"], record["body"]["pose"], record["body"]["translation"],
            np.asarray(record["body"]["to_scan"]), np.asarray(body.vertices), np.asarray(body.faces),
            np.asarray(body_canonical.vertices),
            garments, np.load(labels_path) if os.path.exists(labels_path) else None, info, _vertex_colours(body),
        )


def validate_folder(folder: str) -> list:
    """Problems (empty if none) with an outfit folder: missing files, malformed json, unknown classes."""
    problems = []
    path = os.path.join(folder, "outfit.json")
    if not os.path.isfile(path):
        return ["outfit.json is missing"]
    try:
        with open(path) as handle:
            record = json.load(handle)
    except json.JSONDecodeError as error:
        return [f"outfit.json is not valid JSON ({error})"]
    if record.get("format") != FORMAT:
        problems.append(f"outfit.json format {record.get('format')!r}, expected {FORMAT}")
    for name in ("body.ply", "canonical/body.ply", "avatar.glb", "preview.png"):
        if not os.path.isfile(os.path.join(folder, name)):
            problems.append(f"{name} is missing")
    body = record.get("body", {})
    for key in ("model", "shape", "pose", "translation", "to_scan"):
        if key not in body:
            problems.append(f"outfit.json body.{key} is missing")
    for g in record.get("garments", []):
        if g.get("class") not in CLASSES:
            problems.append(f"unknown garment class {g.get('class')!r}")
            continue
        for key in ("z", "z_cut", "z_style", "metrics", "files"):
            if key not in g:
                problems.append(f"garment {g['class']}: {key} is missing")
        for rel in g.get("files", {}).values():
            if not os.path.isfile(os.path.join(folder, rel)):
                problems.append(f"{rel} is missing")
    return problems


def _mesh(vertices, faces, colours=None):
    """A mesh for a PLY file: with per-vertex colours where there are any."""
    if colours is None:
        return trimesh.Trimesh(vertices, faces, process=False)
    return trimesh.Trimesh(vertices, faces, vertex_colors=np.asarray(colours, np.uint8), process=False)


def _vertex_colours(mesh):
    """(V, 3) uint8 colours a PLY file holds per vertex, or None (a mesh written without)."""
    if getattr(mesh.visual, "kind", None) != "vertex":
        return None
    return np.asarray(mesh.visual.vertex_colors)[:, :3].copy()


def _in_frame(drawable, matrix):
    vertices = apply_transform(matrix, drawable.vertices)
    return render.Drawable(vertices, drawable.faces, drawable.color, drawable.vertex_colors, drawable.point_radius_px)
