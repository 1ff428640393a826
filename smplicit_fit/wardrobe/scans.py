"""Labelled synthetic scans: a posed, dressed body as a 3D scanner and its software would deliver it.

A near-A-pose body of varied shape wears an outfit (upper garment, optionally a second open layer,
pants or a skirt, optionally shoes and hair). Only what rays from many directions around the person
reach is kept, as a scanner sees it; a Poisson reconstruction closes it as scanning software does;
each vertex is labelled by the surface it came from (0 skin, 1 upper, 2 pants, 3 skirt, 4 shoes,
5 hair); optional noise and holes. Ground truth keeps the body, the posed garments and the outfit.
"""
import dataclasses
from dataclasses import dataclass, field

import numpy as np
import open3d as o3d
import torch
import trimesh
from scipy.spatial import cKDTree

from ..body import JOINT_INDEX
from ..garment_classes import IGNORE_LABEL, LABELS
from ..geometry.transforms import apply_affine
from . import catalog, colours
from .bodies import sample_shape
from .body_context import BodyContext
from .garment import Garment

# Standard deviation (radians) of the pose variation around the A-pose, per fitting joint.
POSE_JITTER = {
    "pelvis": 0.05,
    "spine1": 0.05,
    "spine2": 0.05,
    "spine3": 0.04,
    "neck": 0.08,
    "head": 0.1,
    "left_collar": 0.04,
    "right_collar": 0.04,
    "left_shoulder": 0.15,
    "right_shoulder": 0.15,
    "left_elbow": 0.15,
    "right_elbow": 0.15,
    "left_wrist": 0.1,
    "right_wrist": 0.1,
    "left_hip": 0.05,
    "right_hip": 0.05,
    "left_knee": 0.05,
    "right_knee": 0.05,
}


@dataclass
class ScanOptions:
    target_vertices: int = 50_000
    views: int = 40  # ray-casting directions around the person
    ray_spacing: float = 0.004  # metres between parallel rays of one view
    poisson_depth: int = 9
    noise: float = 0.0  # metres, Gaussian along the normals
    holes: int = 0  # patches removed, as where a scanner saw nothing
    shoes_probability: float = 0.6
    hair_probability: float = 0.6
    two_layers_probability: float = 0.25
    skirt_probability: float = 0.3
    # What a real scanner and its software add (the segmentation's training data; off elsewhere):
    colour: bool = False  # per-vertex colours: skin tone, garment colours and prints, shading (`colours`)
    support_probability: float = 0.0  # a floor patch or a pedestal under the feet, labelled 255, merged by Poisson
    armpit_hole_probability: float = 0.0  # per arm: a hole under it, where no camera saw
    crotch_hole_probability: float = 0.0  # a hole between the legs
    missing_soles_probability: float = 0.0  # nothing under the feet: the soles stood on the floor
    bare_upper_probability: float = 0.0  # no upper garment (a bare torso)
    bare_lower_probability: float = 0.0  # no lower garment (bare legs)


@dataclass
class SyntheticScan:
    vertices: np.ndarray  # (N, 3) canonical frame, metres
    faces: np.ndarray
    labels: np.ndarray  # (N,) uint8
    body_shape: np.ndarray
    body_pose: np.ndarray  # (J, 3) axis-angles relative to the T-pose
    body_vertices: np.ndarray  # posed
    garments: list  # posed Garment objects (canonical ones are rebuilt from params)
    outfit: list = field(default_factory=list)  # per garment: class, type, params
    colors: np.ndarray | None = None  # (N, 3) uint8 when ScanOptions.colour


def chance(rng, probability: float) -> bool:
    """True with the probability; draws nothing when it is 0, so that scans made without an option stay the
    scans they were."""
    return probability > 0 and rng.random() < probability


def sample_pose(body, shape, rng) -> torch.Tensor:
    pose = body.pose_preset("a_pose", shape).clone()
    for name, sigma in POSE_JITTER.items():
        pose[0, JOINT_INDEX[name]] += torch.as_tensor(rng.normal(0, sigma, 3), dtype=pose.dtype)
    # Elbows bend one way only; knees stay nearly straight.
    for side, sign in (("left", -1.0), ("right", 1.0)):
        pose[0, JOINT_INDEX[f"{side}_elbow"], 1] = sign * abs(float(rng.normal(0.15, 0.15)))
        pose[0, JOINT_INDEX[f"{side}_knee"], 0] = abs(float(rng.normal(0.03, 0.04)))
    return pose


def sample_outfit(ctx: BodyContext, rng, options: ScanOptions) -> list:
    """Canonical garments of one outfit; every garment is valid (redrawn otherwise)."""
    from .dataset import garment_problems

    def draw(cls, type_name=None, tries=6):
        for _ in range(tries):
            garment = catalog.sample_garment(ctx, cls, rng, type_name)
            if not garment_problems(ctx, garment):
                return garment
        return None

    inner = None if chance(rng, options.bare_upper_probability) else draw("upper")
    outfit = [inner]
    if inner is not None and inner.type != "jacket" and rng.random() < options.two_layers_probability:
        # An open jacket over the first layer: looser than it, so that it lies outside.
        jacket = draw("upper", "jacket")
        if jacket is not None:
            params = dict(jacket.params, loose=min(1.0, max(jacket.params["loose"], inner.params["loose"] + 0.3)))
            outfit.append(catalog.build_from_params(ctx, "upper", "jacket", params))
    bare_legs = chance(rng, options.bare_lower_probability)
    lower = None if bare_legs else draw("skirt" if rng.random() < options.skirt_probability else "pants")
    if lower is not None and inner is not None:
        outfit[0], lower = _layer(ctx, inner, lower, tucked=rng.random() < 0.4)
        if len(outfit) > 1 and outfit[1].type == "jacket":  # the jacket stays outside the lower garment
            jacket = outfit[1]
            outfit[1] = catalog.build_from_params(
                ctx, "upper", "jacket",
                dict(jacket.params, loose=min(1.0, max(jacket.params["loose"], lower.params["loose"] + 0.25))),
            )
    outfit.append(lower)
    if rng.random() < options.shoes_probability:
        outfit.append(draw("shoes"))
    hooded = any(g is not None and g.params.get("hood", 0) > 0.5 for g in outfit)
    if rng.random() < options.hair_probability and not hooded:
        hair = draw("hair")
        if hair is not None:
            # Falling hair lies over the outermost upper garment.
            loosest = max([g.params["loose"] for g in outfit if g is not None and g.cls == "upper"], default=0.0)
            outfit.append(catalog.build_from_params(ctx, "hair", hair.type,
                                                    dict(hair.params, lift=min(1.0, loosest + 0.1))))
    return [g for g in outfit if g is not None]


def chosen_outfit(ctx: BodyContext, rng, wanted) -> list:
    """Canonical garments of a named outfit: `wanted` lists (class, type, {parameter: value}) and the other
    parameters of each are drawn; an upper and a lower garment are layered (the top over), and long hair lies
    over the top. For scans of one particular case: a tight long-sleeved top, shorts over bare legs."""
    garments = []
    for cls, type_name, overrides in wanted:
        entry = catalog.garment_type(cls, type_name)
        params = dataclasses.replace(entry.sample(type_name, rng), **overrides)
        garments.append(entry.build(ctx, params, type_name))
    upper = next((k for k, g in enumerate(garments) if g.cls == "upper"), None)
    lower = next((k for k, g in enumerate(garments) if g.cls in ("pants", "skirt")), None)
    if upper is not None and lower is not None:
        garments[upper], garments[lower] = _layer(ctx, garments[upper], garments[lower], tucked=False)
    return garments


def _layer(ctx: BodyContext, upper_garment: Garment, lower_garment: Garment, tucked: bool):
    """Make an upper and a lower garment lie one over the other where they overlap: either the top is tucked
    in (its hem a little below the waistband, the lower garment looser) or it hangs over (the top looser)."""
    from .lower import waist_height
    from .upper import hem_height

    lm_upper = ctx.landmarks("t_pose")
    waist_y = waist_height(ctx.landmarks("a_star"), lower_garment.params["waist"])
    if hem_height(lm_upper, upper_garment.params["hem"]) > waist_y + 0.01:
        return upper_garment, lower_garment  # no overlap: a crop top
    if tucked:
        grid = np.linspace(0, 1, 101)
        heights = np.array([hem_height(lm_upper, h) for h in grid])
        hem = float(grid[np.argmin(np.abs(heights - (waist_y - 0.05)))])
        upper_garment = catalog.build_from_params(ctx, "upper", upper_garment.type, dict(upper_garment.params, hem=hem))
        loose = min(1.0, max(lower_garment.params["loose"], upper_garment.params["loose"] + 0.2))
        lower_garment = catalog.build_from_params(ctx, lower_garment.cls, lower_garment.type,
                                                  dict(lower_garment.params, loose=loose))
    else:
        loose = min(1.0, max(upper_garment.params["loose"], lower_garment.params["loose"] + 0.2))
        upper_garment = catalog.build_from_params(ctx, "upper", upper_garment.type,
                                                  dict(upper_garment.params, loose=loose))
    return upper_garment, lower_garment


def mirrored_shoe(shoe: Garment) -> Garment:
    """The right shoe: the left one mirrored across the body's mid-plane."""
    vertices = shoe.vertices * np.array([-1.0, 1.0, 1.0])
    return Garment(shoe.cls, shoe.type, shoe.params, vertices, shoe.faces[:, ::-1].copy(), shoe.pose)


def pose_garment(body, shape, pose, garment: Garment) -> Garment:
    """The garment posed as the garment models pose theirs: its seams between limbs blended, not torn."""
    maps = body.surface_pose_maps(garment.vertices, garment.faces, shape, pose, kind=garment.pose)
    posed = apply_affine(maps, garment.vertices)
    return Garment(garment.cls, garment.type, garment.params, posed, garment.faces, "posed")


def visible_points(meshes, options: ScanOptions, rng):
    """Surface points seen by parallel rays from `views` directions spread over the sphere.

    meshes: list of (vertices, faces, label). Returns points (M, 3), normals facing the rays (M, 3), labels (M,).
    """
    vertices = np.concatenate([m[0] for m in meshes])
    offsets = np.cumsum([0] + [len(m[0]) for m in meshes])[:-1]
    faces = np.concatenate([m[1] + o for m, o in zip(meshes, offsets)])
    face_labels = np.concatenate([np.full(len(m[1]), m[2]) for m in meshes])
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(o3d.core.Tensor(vertices.astype(np.float32)), o3d.core.Tensor(faces.astype(np.uint32)))
    centre = 0.5 * (vertices.min(0) + vertices.max(0))
    radius = 0.5 * np.linalg.norm(vertices.max(0) - vertices.min(0)) + 0.05
    # Directions on a Fibonacci sphere, flattened towards the horizon like a scanning booth's cameras.
    k = np.arange(options.views) + 0.5
    elevation = np.arcsin(np.clip(1 - 2 * k / options.views, -1, 1)) * 0.8
    azimuth = np.pi * (1 + 5**0.5) * k + rng.uniform(0, 2 * np.pi)
    directions = np.stack([np.cos(elevation) * np.sin(azimuth), np.sin(elevation),
                           np.cos(elevation) * np.cos(azimuth)], 1)
    grid = np.arange(-radius, radius, options.ray_spacing)
    gu, gv = np.meshgrid(grid, grid)
    gu, gv = gu.ravel(), gv.ravel()
    points, normals, labels = [], [], []
    face_normals = trimesh.triangles.normals(vertices[faces])[0]
    for d in directions:
        look = -d
        up = np.array([0.0, 1.0, 0.0]) if abs(look[1]) < 0.95 else np.array([1.0, 0.0, 0.0])
        right = np.cross(look, up)
        right /= np.linalg.norm(right)
        up = np.cross(right, look)
        origins = centre + d * (radius + 0.1) + gu[:, None] * right + gv[:, None] * up
        rays = np.concatenate([origins, np.tile(look, (len(origins), 1))], 1).astype(np.float32)
        hits = scene.cast_rays(o3d.core.Tensor(rays))
        t = hits["t_hit"].numpy()
        ok = np.isfinite(t)
        prim = hits["primitive_ids"].numpy()[ok]
        points.append(origins[ok] + t[ok, None] * look)
        n = face_normals[prim]
        n = np.where((n @ look)[:, None] > 0, -n, n)  # face the ray
        normals.append(n)
        labels.append(face_labels[prim])
    return np.concatenate(points), np.concatenate(normals), np.concatenate(labels)


def reconstruct(points, normals, options: ScanOptions, rng):
    """Closed surface through the seen points (screened Poisson), trimmed where no point supports it."""
    valid = np.isfinite(normals).all(1) & (np.linalg.norm(normals, axis=1) > 0.5)  # degenerate faces have none
    points, normals = points[valid], normals[valid]
    cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(points))
    cloud.normals = o3d.utility.Vector3dVector(normals)
    cloud = cloud.voxel_down_sample(0.003)
    with o3d.utility.VerbosityContextManager(o3d.utility.VerbosityLevel.Error):
        mesh, density = o3d.geometry.TriangleMesh.create_from_point_cloud_poisson(
            cloud, depth=options.poisson_depth, n_threads=1
        )
    density = np.asarray(density)
    mesh.remove_vertices_by_mask(density < np.quantile(density, 0.02))
    if len(mesh.triangles) > 2 * options.target_vertices:
        mesh = mesh.simplify_quadric_decimation(2 * options.target_vertices)
    mesh.remove_degenerate_triangles()
    mesh.remove_unreferenced_vertices()
    return np.asarray(mesh.vertices), np.asarray(mesh.triangles)


def punch_holes(vertices, faces, count, rng, radius=(0.03, 0.07), centres=None, drop=None):
    """Remove `count` round patches at random vertices (or at `centres` (M, 3)), and the vertices in `drop`
    (a mask); returns the remaining vertices, faces and the kept vertex indices."""
    if centres is None:
        centres = vertices[rng.choice(len(vertices), count, replace=False)]
    tree = cKDTree(vertices)
    drop = np.zeros(len(vertices), bool) if drop is None else drop.copy()
    for c in centres:
        drop[tree.query_ball_point(c, rng.uniform(*radius))] = True
    keep_faces = faces[~drop[faces].any(1)]
    used = np.unique(keep_faces)
    remap = np.full(len(vertices), -1)
    remap[used] = np.arange(len(used))
    return vertices[used], remap[keep_faces], used


def support_mesh(floor_y: float, centre: np.ndarray, rng) -> tuple:
    """A floor patch (a thin square slab) or a pedestal (a low cylinder) whose top is at floor_y, under the
    person's centre (3,): (vertices, faces)."""
    if rng.random() < 0.5:
        side = rng.uniform(0.8, 1.4)
        mesh = trimesh.creation.box((side, 0.02, side))
        top = 0.01
    else:
        height = rng.uniform(0.05, 0.3)
        mesh = trimesh.creation.cylinder(radius=rng.uniform(0.3, 0.45), height=height, sections=48)
        mesh.apply_transform(trimesh.transformations.rotation_matrix(np.pi / 2, [1, 0, 0]))
        top = height / 2
    return np.asarray(mesh.vertices) + [centre[0], floor_y - top, centre[2]], np.asarray(mesh.faces)


def _scanner_gaps(vertices, labels, joints, options: ScanOptions, rng):
    """Hole centres (M, 3) under the arms and between the legs, and the sole vertices (a mask) to drop."""
    centres = []
    for side in ("left", "right"):
        if chance(rng, options.armpit_hole_probability):
            shoulder = joints[JOINT_INDEX[f"{side}_shoulder"]]
            centres.append(shoulder * [0.8, 1, 1] + [0, -0.09, 0] + [0, 0, joints[0, 2] - shoulder[2]])
    if chance(rng, options.crotch_hole_probability):
        hips = 0.5 * (joints[JOINT_INDEX["left_hip"]] + joints[JOINT_INDEX["right_hip"]])
        centres.append(hips + [0, -0.1, 0])
    soles = np.zeros(len(vertices), bool)
    if chance(rng, options.missing_soles_probability):
        person = labels != IGNORE_LABEL
        soles = person & (vertices[:, 1] < vertices[person, 1].min() + 0.012)
    return np.array(centres).reshape(-1, 3), soles


def make_scan(body, rng: np.random.Generator, options: ScanOptions = ScanOptions(), outfit=None) -> SyntheticScan:
    """A scan of a drawn body in a drawn outfit, or in the named one (`chosen_outfit`'s list; [] bare)."""
    shape = torch.as_tensor(sample_shape(body, rng), dtype=body.dtype)[None]
    ctx = BodyContext(body, shape)
    pose = sample_pose(body, shape, rng)
    outfit = sample_outfit(ctx, rng, options) if outfit is None else chosen_outfit(ctx, rng, outfit)
    posed = []
    for garment in outfit:
        parts = [garment, mirrored_shoe(garment)] if garment.cls == "shoes" else [garment]
        posed.extend(pose_garment(body, shape, pose, g) for g in parts)
    with torch.no_grad():
        body_out = body.forward(shape, pose)
    body_vertices = body_out.vertices[0].numpy().astype(np.float64)
    meshes = [(body_vertices, body.faces, LABELS["skin"])] + [(g.vertices, g.faces, LABELS[g.cls]) for g in posed]
    if chance(rng, options.support_probability):
        person = np.concatenate([m[0] for m in meshes])
        meshes.append((*support_mesh(float(person[:, 1].min()), person.mean(0), rng), IGNORE_LABEL))
    points, normals, point_labels = visible_points(meshes, options, rng)
    vertices, faces = reconstruct(points, normals, options, rng)
    # Each vertex takes the label of the nearest seen point.
    labels = point_labels[cKDTree(points).query(vertices, workers=-1)[1]].astype(np.uint8)
    if options.noise > 0:
        vertex_normals = trimesh.Trimesh(vertices, faces, process=False).vertex_normals
        vertices = vertices + vertex_normals * rng.normal(0, options.noise, (len(vertices), 1))
    centres, soles = _scanner_gaps(vertices, labels, body_out.joints[0].numpy(), options, rng)
    if options.holes > 0 or len(centres) or soles.any():
        vertices, faces, kept = punch_holes(vertices, faces, options.holes, rng, centres=np.concatenate(
            [vertices[rng.choice(len(vertices), options.holes, replace=False)], centres]), drop=soles)
        labels = labels[kept]
    colors = None
    if options.colour:
        normals = trimesh.Trimesh(vertices, faces, process=False).vertex_normals
        colors = colours.vertex_colours(colours.draw_look(rng), vertices, normals, labels, rng)
    return SyntheticScan(
        vertices=vertices,
        faces=faces,
        labels=labels,
        body_shape=shape[0].numpy().astype(np.float64),
        body_pose=pose[0].numpy().astype(np.float64),
        body_vertices=body_vertices,
        garments=posed,
        outfit=[{"class": g.cls, "type": g.type, "params": g.params} for g in outfit],
        colors=colors,
    )
