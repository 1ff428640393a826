import json
import os
import subprocess
import sys

import numpy as np
import open3d as o3d
import pytest
import torch

from smplicit_fit.geometry.distance import MeshDistance
from smplicit_fit.scans import read_scan
from smplicit_fit.wardrobe import catalog, dataset, samples, scans, storage
from smplicit_fit.wardrobe.body_context import BodyContext
from smplicit_fit.wardrobe.garment import EXPECTED_LOOPS, Garment
from smplicit_fit.wardrobe.scan_folder import read_truth, write_scan_folder

from .mesh_checks import edge_stretch

ALL_TYPES = [(entry.cls, entry.name) for entries in catalog.CATALOG.values() for entry in entries]


@pytest.fixture(scope="module")
def context(anny_body):
    shape = anny_body.shape_from_dict({"gender": 0.3, "weight": 0.7, "height": 0.35})
    return BodyContext(anny_body, shape)


@pytest.fixture(scope="module")
def garments(context):
    """One garment of every type, each drawn from its own fixed seed."""
    built = {}
    for k, (cls, name) in enumerate(ALL_TYPES):
        built[(cls, name)] = catalog.sample_garment(context, cls, np.random.default_rng(100 + k), name)
    return built


@pytest.mark.parametrize("key", ALL_TYPES, ids=lambda k: f"{k[0]}-{k[1]}")
def test_topology_outside_body_no_self_intersection(context, garments, key):
    garment = garments[key]
    assert len(garment.faces) > 1000
    if key in EXPECTED_LOOPS:
        assert garment.boundary_loops == EXPECTED_LOOPS[key]
    signed = context.distance(garment.pose).signed(garment.vertices)
    assert np.mean(signed < -0.002) < 0.005  # outside the body, within a small tolerance
    assert np.median(signed) > 0.003
    mesh = o3d.geometry.TriangleMesh(o3d.utility.Vector3dVector(garment.vertices),
                                     o3d.utility.Vector3iVector(garment.faces))
    assert not mesh.is_self_intersecting()


def test_every_class_and_topology_is_covered():
    types = {(c, t) for c, t in ALL_TYPES}
    assert {("upper", t) for t in ("tank", "tshirt", "longsleeve", "hoodie", "jacket")} <= types
    assert EXPECTED_LOOPS[("upper", "jacket")] == 3 and EXPECTED_LOOPS[("skirt", "long")] == 2


def test_parameters_change_the_garment(context):
    short = catalog.build_from_params(context, "pants", "shorts",
                                      dict(length=0.1, waist=0.5, loose=0.2, flare=0.0, wrinkle=0.0, wrinkle_seed=1))
    long = catalog.build_from_params(context, "pants", "trousers",
                                     dict(length=1.0, waist=0.5, loose=0.2, flare=0.0, wrinkle=0.0, wrinkle_seed=1))
    assert long.vertices[:, 1].min() < short.vertices[:, 1].min() - 0.4
    tight = catalog.build_from_params(
        context, "upper", "tshirt",
        dict(sleeve=0.3, hem=0.5, neck_depth=0.2, neck_width=0.2, loose=0.0, armhole=0, hood=0, open_front=0, wrinkle=0,
             wrinkle_seed=1),
    )
    loose = catalog.build_from_params(context, "upper", "tshirt", dict(tight.params, loose=1.0))
    d_tight = np.median(context.distance("t_pose").signed(tight.vertices))
    d_loose = np.median(context.distance("t_pose").signed(loose.vertices))
    assert d_loose > d_tight + 0.02
    # Loose cloth bridges the hollows: the area it spans grows less than its offset would suggest.
    assert loose.vertices[:, 2].max() > tight.vertices[:, 2].max() + 0.02


def _point_triangle_distance(p, a, b, c):
    """Brute force: distance from point p to triangle abc (Ericson, Real-Time Collision Detection 5.1.5)."""
    ab, ac, ap = b - a, c - a, p - a
    d1, d2 = ab @ ap, ac @ ap
    if d1 <= 0 and d2 <= 0:
        return np.linalg.norm(p - a)
    bp = p - b
    d3, d4 = ab @ bp, ac @ bp
    if d3 >= 0 and d4 <= d3:
        return np.linalg.norm(p - b)
    vc = d1 * d4 - d3 * d2
    if vc <= 0 and d1 >= 0 and d3 <= 0:
        return np.linalg.norm(p - (a + d1 / (d1 - d3) * ab))
    cp = p - c
    d5, d6 = ab @ cp, ac @ cp
    if d6 >= 0 and d5 <= d6:
        return np.linalg.norm(p - c)
    vb = d5 * d2 - d1 * d6
    if vb <= 0 and d2 >= 0 and d6 <= 0:
        return np.linalg.norm(p - (a + d2 / (d2 - d6) * ac))
    va = d3 * d6 - d5 * d4
    if va <= 0 and (d4 - d3) >= 0 and (d5 - d6) >= 0:
        return np.linalg.norm(p - (b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b)))
    denom = 1.0 / (va + vb + vc)
    return np.linalg.norm(p - (a + ab * vb * denom + ac * vc * denom))


def test_distance_samples_match_brute_force():
    import trimesh

    sphere = trimesh.creation.icosphere(subdivisions=2, radius=0.1)
    keep = sphere.faces[sphere.vertices[sphere.faces].mean(1)[:, 1] < 0.03]  # an open cap
    garment = Garment("upper", "test", {}, np.asarray(sphere.vertices), keep)
    points, distance = samples.distance_samples(garment, 300, np.random.default_rng(0))
    brute = np.array([min(_point_triangle_distance(p, *garment.vertices[f]) for f in keep) for p in points])
    assert np.allclose(distance, np.minimum(brute, 0.1), atol=2e-6)
    assert (distance < 0.005).mean() > 0.2  # many samples near the surface


def test_boundary_samples_gather_at_the_open_edge():
    import trimesh

    from smplicit_fit.geometry.mesh_ops import boundary_loops

    sphere = trimesh.creation.icosphere(subdivisions=3, radius=0.1)
    keep = sphere.faces[sphere.vertices[sphere.faces].mean(1)[:, 1] < 0.03]  # a cap open at y = 0.03
    garment = Garment("upper", "test", {}, np.asarray(sphere.vertices), keep)
    plain = samples.distance_samples(garment, 2000, np.random.default_rng(0))
    unchanged = samples.distance_samples(garment, 2000, np.random.default_rng(0), boundary_share=0.0)
    assert np.array_equal(plain[0], unchanged[0])  # share 0 is the default
    points, distance = samples.distance_samples(garment, 2000, np.random.default_rng(0), boundary_share=0.3)
    assert len(points) == 2000 and len(distance) == 2000
    rim = garment.vertices[np.concatenate(boundary_loops(keep))]
    to_rim = np.linalg.norm(points[:, None] - rim[None], axis=2).min(1)
    edge, others = to_rim[-600:], to_rim[:-600]
    assert np.median(edge) < 0.035 and np.median(edge) < 0.5 * np.median(others)
    assert np.allclose(distance, MeshDistance(garment.vertices, keep).unsigned(points).clip(max=0.1))


def test_boundary_edges_and_euler_characteristic_agree_with_trimesh():
    import trimesh

    from smplicit_fit.geometry.mesh_ops import boundary_edges, boundary_loops, euler_characteristic

    sphere = trimesh.creation.icosphere(subdivisions=3, radius=0.1)
    centres = sphere.vertices[sphere.faces].mean(1)
    band = sphere.faces[np.abs(centres[:, 1]) < 0.05]  # a sphere's belt: open at the top and bottom
    edges = np.sort(trimesh.geometry.faces_to_edges(band), axis=1)
    expected = edges[trimesh.grouping.group_rows(edges, require_count=1)]
    expected = expected[np.lexsort((expected[:, 1], expected[:, 0]))]
    assert np.array_equal(boundary_edges(band), expected) and len(expected) > 20
    assert len(boundary_loops(band)) == 2
    belt = trimesh.Trimesh(sphere.vertices, band, process=False)
    belt.remove_unreferenced_vertices()
    assert euler_characteristic(sphere.vertices, band) == belt.euler_number == 0  # an annulus
    assert euler_characteristic(sphere.vertices, sphere.faces) == 2


@pytest.mark.slow
def test_generation_is_deterministic(tmp_path):
    runs = []
    for k, jobs in enumerate((1, 2)):
        out = tmp_path / f"run{k}"
        dataset.generate_garments(str(out), 3, ["shoes", "hair"], seed=7, jobs=jobs, garments_per_body=2, n_points=2000)
        runs.append(out)
    files = sorted(p.relative_to(runs[0]) for p in runs[0].rglob("*.npz"))
    assert len(files) == 3
    for rel in files:
        assert (runs[0] / rel).read_bytes() == (runs[1] / rel).read_bytes()
    arrays = storage.read_npz(runs[0] / files[0])
    assert arrays["occlusion"].shape == (128, 128) and arrays["occlusion"].max() == 255
    assert arrays["distance"].dtype == np.float16 and arrays["points"].dtype == np.uint16
    index = json.loads((runs[0] / "index.json").read_text())
    assert [s["class"] for s in index["samples"]] == ["shoes", "hair", "shoes"]


def test_boundary_share_goes_to_the_named_types_only(tmp_path):
    """A recipe's boundary samples for one type (a jacket's front) leave every other garment's data as it was."""
    plain, edged = tmp_path / "plain", tmp_path / "edged"
    first = dataset.generate_garments(str(plain), 2, ["shoes", "hair"], seed=7, jobs=1, n_points=2000)
    named = first[0]["type"]
    dataset.generate_garments(str(edged), 2, ["shoes", "hair"], seed=7, jobs=1, n_points=2000, boundary_share=0.3,
                              boundary_types=[named])
    same = [(plain / e["file"]).read_bytes() == (edged / e["file"]).read_bytes() for e in first]
    assert same == [False, True], (named, first[1]["type"])
    assert json.loads((edged / "index.json").read_text())["boundary_types"] == [named]


def test_scan_garments_are_posed_without_tearing(context, garments, anny_body):
    """The scans' garments are posed as the garment models pose theirs: a long skirt's midline between the
    legs, torn open by nearest-vertex skinning alone (measured 183 edges past 2x, up to 12.6x), stays closed
    (max 1.42x), and the skirt elsewhere moves as before."""
    skirt = garments[("skirt", "long")]
    pose = anny_body.pose_preset("a_pose", context.shape)
    posed = scans.pose_garment(anny_body, context.shape, pose, skirt).vertices
    with torch.no_grad():
        nearest = anny_body.pose_points(torch.as_tensor(skirt.vertices, dtype=anny_body.dtype)[None], context.shape,
                                        pose, kind=skirt.pose)[0].numpy()
    assert np.sum(edge_stretch(skirt.vertices, nearest, skirt.faces) > 2) > 20
    assert edge_stretch(skirt.vertices, posed, skirt.faces).max() < 2
    assert np.median(np.linalg.norm(posed - nearest, axis=1)) < 1e-6


def test_occlusion_map_follows_coverage(context, garments):
    short = garments[("pants", "shorts")]
    long = garments[("pants", "trousers")]
    covered_short = samples.coverage(context, short)
    covered_long = samples.coverage(context, long)
    assert covered_long.sum() > covered_short.sum() * 1.3
    image = samples.occlusion_image(context, covered_long)
    assert image.shape == (samples.OCCLUSION_SIZE,) * 2 and 0.05 < (image > 0.5).mean() < 0.5


@pytest.fixture(scope="module")
def small_scan(anny_body):
    options = scans.ScanOptions(views=16, ray_spacing=0.008, poisson_depth=7, target_vertices=15000, holes=1,
                                noise=0.001)
    return scans.make_scan(anny_body, np.random.default_rng(3), options)


def test_scan_labels_match_the_garments_that_made_it(anny_body, small_scan):
    scan = small_scan
    surfaces = [(scan.body_vertices, anny_body.faces, 0)] + [
        (g.vertices, g.faces, scans.LABELS[g.cls]) for g in scan.garments
    ]
    distances = np.stack([MeshDistance(v, f).unsigned(scan.vertices) for v, f, _ in surfaces])
    nearest = np.array([label for _, _, label in surfaces])[distances.argmin(0)]
    assert np.mean(nearest == scan.labels) >= 0.95
    assert len(np.unique(scan.labels)) >= 3


def test_scan_folder_round_trip(anny_body, small_scan, tmp_path):
    folder = tmp_path / "scan_000"
    write_scan_folder(folder, small_scan, anny_body.name, seed=[3])
    read = read_scan(folder / "scan.ply")
    assert np.array_equal(read.labels, small_scan.labels)
    assert np.allclose(read.points, small_scan.vertices, atol=1e-5)
    arrays, garments, outfit = read_truth(folder)
    assert len(garments) == len(small_scan.garments)
    assert np.allclose(arrays["body_pose"], small_scan.body_pose)
    assert outfit["garments"][0]["class"] == "upper"


@pytest.mark.slow  # a command-line run for each request
def test_cli_rejects_bad_requests(tmp_path):
    for args in (["--out", str(tmp_path / "a")], ["--n", "3", "--classes", "socks", "--out", str(tmp_path / "b")]):
        result = subprocess.run([sys.executable, "-m", "smplicit_fit.cli.main", "wardrobe", *args],
                                capture_output=True, text=True)
        assert result.returncode != 0
        lines = result.stderr.strip().splitlines()
        assert len(lines) == 1 and "Traceback" not in result.stderr
        assert not os.path.exists(args[-1])
