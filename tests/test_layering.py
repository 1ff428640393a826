"""Garments worn under others are kept under them (fitting.layering), and the canonical meshes follow."""
import numpy as np
import trimesh

from smplicit_fit.fitting import layering
from smplicit_fit.garment_classes import LABELS
from smplicit_fit.garments.generate import GarmentMesh, canonical_displacement, pose_mesh
from smplicit_fit.garments.model import load_garment_model


def _cap(radius, subdivisions=4):
    """The upper half (y > 0) of a sphere of `radius`: a garment shell over a round body."""
    sphere = trimesh.creation.icosphere(subdivisions, radius)
    keep = sphere.vertices[sphere.faces].mean(1)[:, 1] > 0
    mesh = trimesh.Trimesh(sphere.vertices, sphere.faces[keep], process=False)
    mesh.remove_unreferenced_vertices()
    return np.asarray(mesh.vertices), np.asarray(mesh.faces)


def _scene(scan_label):
    body = trimesh.creation.icosphere(4, 0.2)
    outer = _cap(0.23)
    inner = _cap(0.235)  # comes out through the outer garment everywhere
    points = trimesh.creation.icosphere(4, 0.232).vertices
    labels = np.where(points[:, 1] > 0.1, LABELS[scan_label], LABELS["skin"]).astype(np.uint8)
    return body, {"upper": outer, "pants": inner}, points, labels


def test_a_garment_coming_out_through_the_one_worn_over_it_is_lowered_under_it():
    body, garments, points, labels = _scene("upper")
    moves = layering.tuck_under(garments, body.vertices, body.faces, points, labels)
    assert not np.any(moves["upper"])
    inner = garments["pants"][0] + moves["pants"]
    radius = np.linalg.norm(inner, axis=1)
    shown = garments["pants"][0][:, 1] > 0.13  # well inside where the scan shows the outer garment
    # The outer garment's inner side is at 0.23: lowered GAP under it, not into the body (0.2).
    assert np.all(radius[shown] < 0.23 - 0.9 * layering.GAP)
    assert np.all(radius[shown] > 0.2)
    # Where the scan shows skin, the pants are left alone (beyond the spread of a few rings).
    far = garments["pants"][0][:, 1] < 0.02
    assert np.allclose(radius[far], 0.235, atol=1e-4)


def test_the_garment_the_scan_shows_is_not_tucked_in():
    body, garments, points, labels = _scene("pants")
    moves = layering.tuck_under(garments, body.vertices, body.faces, points, labels)
    assert not np.any(moves["pants"])
    assert not np.any(moves["upper"])  # already under the pants: nothing to lower


def test_a_lowered_posed_garment_poses_the_same_from_its_lowered_canonical_mesh(anny_body):
    model = load_garment_model("pants")
    shape = anny_body.default_shape()
    pose = anny_body.pose_preset("a_pose", shape)
    canonical = anny_body.canonical(shape, model.pose_kind)[0].numpy().astype(np.float64)
    rng = np.random.default_rng(0)
    hips = canonical[rng.choice(len(canonical), 300, replace=False)]
    mesh = GarmentMesh("pants", hips + 0.01 * rng.normal(size=hips.shape), np.zeros((0, 3), np.int64))
    posed = pose_mesh(model, anny_body, mesh, shape, pose)
    move = 0.004 * rng.normal(size=posed.vertices.shape)
    moved = GarmentMesh("pants", mesh.vertices + canonical_displacement(model, anny_body, mesh, move, shape, pose),
                        mesh.faces)
    again = pose_mesh(model, anny_body, moved, shape, pose).vertices
    error = np.linalg.norm(again - (posed.vertices + move), axis=1)
    assert np.median(error) < 1e-4 and np.mean(error < 1e-3) > 0.95
