"""Tests for smplicit_fit.scans: reading scans into the canonical frame, labels, and writing PLY."""
import numpy as np
import pytest
import trimesh

from smplicit_fit.errors import InputError
from smplicit_fit.geometry.transforms import up_axis_rotation
from smplicit_fit.scans import (
    LABEL_NAMES,
    Scan,
    detect_units,
    read_labels,
    read_scan,
    subsample_indices,
    write_scan_ply,
)


def _upright_capsule(height, radius, count, centre):
    """A capsule along +y (trimesh builds them along z), its middle at `centre`."""
    capsule = trimesh.creation.capsule(height=height, radius=radius, count=count)
    capsule.apply_transform(trimesh.transformations.rotation_matrix(-np.pi / 2, [1, 0, 0]))
    capsule.apply_translation(centre)
    return capsule


def _person() -> trimesh.Trimesh:
    """A 1.69 m stick figure in the canonical frame (metres, y up): legs, torso, arms, head.

    Like a real person, its surface is heavier above mid-height, which the up-axis guess relies on.
    """
    parts = [_upright_capsule(0.7, 0.06, [12, 12], [x, 0.41, 0.0]) for x in (-0.1, 0.1)]
    parts.append(_upright_capsule(0.4, 0.17, [16, 16], [0.0, 1.15, 0.0]))
    parts += [_upright_capsule(0.5, 0.05, [10, 10], [x, 1.1, 0.0]) for x in (-0.25, 0.25)]
    head = trimesh.creation.icosphere(subdivisions=2, radius=0.11)
    head.apply_translation([0.0, 1.58, 0.0])
    parts.append(head)
    return trimesh.util.concatenate(parts)


@pytest.fixture(scope="module")
def person():
    mesh = _person()
    assert len(mesh.vertices) >= 500
    return mesh


def _labels_for(vertices):
    """Plausible labels: shoes, pants, upper, hair by height (y), a few 'ignore'."""
    y = vertices[:, 1]
    labels = np.select([y < 0.1, y < 0.85, y < 1.45], [4, 2, 1], default=5).astype(np.uint8)
    labels[::97] = 255
    return labels


def _assert_one_line(error):
    message = str(error.value)
    assert message and "\n" not in message, message


def _f32(points):
    """What a PLY written by write_scan_ply stores (float32 coordinates)."""
    return np.asarray(points, dtype=np.float32).astype(np.float64)


# --- round trips -------------------------------------------------------------------------------


def test_label_and_colour_round_trip(tmp_path, person):
    labels = _labels_for(person.vertices)
    colors = np.random.default_rng(0).integers(0, 256, (len(person.vertices), 3), dtype=np.uint8)
    path = write_scan_ply(tmp_path / "scan.ply", person.vertices, person.faces, labels=labels, colors=colors)

    scan = read_scan(path)

    assert isinstance(scan, Scan)
    assert scan.points.dtype == np.float64 and scan.points.shape == (len(person.vertices), 3)
    assert scan.faces.dtype == np.int64 and np.array_equal(scan.faces, person.faces)
    assert scan.labels.dtype == np.uint8 and np.array_equal(scan.labels, labels)
    assert scan.colors.dtype == np.uint8 and np.array_equal(scan.colors, colors)
    assert scan.normals.shape == scan.points.shape
    assert np.allclose(np.linalg.norm(scan.normals, axis=1), 1.0)
    assert scan.units == "m" and scan.up == "+y"
    assert np.allclose(scan.points, person.vertices, atol=1e-6)
    assert scan.source == path


def test_label_property_is_a_uchar_in_the_file(tmp_path, person):
    path = write_scan_ply(tmp_path / "scan.ply", person.vertices, person.faces, labels=_labels_for(person.vertices))
    header = path.read_bytes().split(b"end_header")[0]
    assert b"format binary_little_endian" in header
    assert b"property uchar label" in header


def test_normals_point_outwards(tmp_path, person):
    scan = read_scan(write_scan_ply(tmp_path / "scan.ply", person.vertices, person.faces))
    head = scan.points[:, 1] > 1.6
    centre = np.array([0.0, 1.58, 0.0])
    outward = np.einsum("ij,ij->i", scan.normals[head], scan.points[head] - centre)
    assert (outward > 0).all()


def test_ascii_point_cloud_with_int_label_and_normals(tmp_path):
    """Hand-written ASCII PLY: trimesh hands such properties over as (N, 1) arrays in a dict."""
    rng = np.random.default_rng(1)
    n = 600
    points = rng.uniform([-0.3, 0.0, -0.2], [0.3, 1.7, 0.2], (n, 3))
    normals = rng.normal(size=(n, 3))
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    labels = rng.choice([0, 1, 2, 255], n)
    rows = [f"{p[0]:.6f} {p[1]:.6f} {p[2]:.6f} {q[0]:.6f} {q[1]:.6f} {q[2]:.6f} {lab}"
            for p, q, lab in zip(points, normals, labels)]
    header = [
        "ply", "format ascii 1.0", f"element vertex {n}",
        *[f"property float {k}" for k in ("x", "y", "z", "nx", "ny", "nz")],
        "property int label", "end_header",
    ]
    path = tmp_path / "cloud.ply"
    path.write_text("\n".join(header + rows) + "\n")

    scan = read_scan(path, up="+y")

    assert scan.faces is None
    assert np.array_equal(scan.labels, labels.astype(np.uint8))
    assert np.allclose(scan.normals, normals, atol=1e-5)
    assert scan.colors is None
    assert scan.notes == []  # metres and a given up axis: nothing to report


def test_point_cloud_ply_reads_without_faces(tmp_path, person):
    labels = _labels_for(person.vertices)
    path = write_scan_ply(tmp_path / "cloud.ply", person.vertices, labels=labels)

    scan = read_scan(path)

    assert scan.faces is None
    assert scan.normals is None
    assert np.array_equal(scan.labels, labels)
    assert scan.up == "+y"
    assert np.allclose(scan.points, person.vertices, atol=1e-6)


def test_obj_keeps_vertex_order_for_a_labels_file(tmp_path, person):
    path = tmp_path / "scan.obj"
    # An unused vertex and per-corner texture coordinates are what make loaders reorder or drop vertices.
    mesh = person.copy()
    mesh.visual = trimesh.visual.TextureVisuals(uv=np.random.default_rng(2).uniform(size=(len(mesh.vertices), 2)))
    path.write_text(mesh.export(file_type="obj") + "v 0.0 0.5 0.0\n")
    vertices = np.vstack([person.vertices, [[0.0, 0.5, 0.0]]])
    labels = _labels_for(vertices)
    labels_path = tmp_path / "labels.txt"
    np.savetxt(labels_path, labels, fmt="%d")

    scan = read_scan(path, labels=labels_path)

    assert np.allclose(scan.points, vertices, atol=1e-6)
    assert np.array_equal(scan.labels, labels)
    assert len(scan.faces) == len(person.faces)


def test_scene_of_several_meshes_is_concatenated(tmp_path, person):
    upper = person.vertices[:, 1] > 0.85
    face_upper = upper[person.faces].all(axis=1)
    pieces = [person.submesh([face_upper], append=True), person.submesh([~face_upper], append=True)]
    text = ""
    offset = 0
    for name, piece in zip(("top", "bottom"), pieces):
        text += f"o {name}\n" + "".join(f"v {x:.6f} {y:.6f} {z:.6f}\n" for x, y, z in piece.vertices)
        text += "".join(f"f {a + 1 + offset} {b + 1 + offset} {c + 1 + offset}\n" for a, b, c in piece.faces)
        offset += len(piece.vertices)
    text = text.replace("o bottom\n", "o bottom\nusemtl other\n").replace("o top\n", "o top\nusemtl cloth\n")
    path = tmp_path / "scene.obj"
    path.write_text(text)

    scan = read_scan(path)

    assert len(scan.points) == sum(len(p.vertices) for p in pieces)
    assert len(scan.faces) == len(person.faces)
    assert scan.up == "+y"


# --- units and up axis -------------------------------------------------------------------------


@pytest.mark.parametrize("factor, units", [(1000.0, "mm"), (100.0, "cm")])
def test_unit_detection(tmp_path, person, factor, units):
    metres = read_scan(write_scan_ply(tmp_path / "m.ply", person.vertices, person.faces))
    scaled = read_scan(write_scan_ply(tmp_path / f"{units}.ply", person.vertices * factor, person.faces))

    assert metres.units == "m"
    assert scaled.units == units
    np.testing.assert_allclose(scaled.points, metres.points, atol=1e-6)
    assert any("units look like" in note and "--units" in note for note in scaled.notes)
    assert not any("units look like" in note for note in metres.notes)


def test_units_argument_overrides_detection(tmp_path, person):
    path = write_scan_ply(tmp_path / "cm.ply", person.vertices * 100, person.faces)
    scan = read_scan(path, units="cm")
    assert scan.units == "cm"
    assert not any("units" in note for note in scan.notes)
    with pytest.raises(InputError) as error:
        read_scan(path, units="m")  # 169 m tall
    _assert_one_line(error)
    assert "169 m" in str(error.value)


def test_detect_units_thresholds():
    assert detect_units(1.7)[0] == "m" and detect_units(1.7)[1] is None
    assert detect_units(10.0)[0] == "m"
    assert detect_units(10.5)[0] == "cm"
    assert detect_units(169.0)[0] == "cm"  # an adult in centimetres, not 0.17 m in millimetres
    assert detect_units(300.0)[0] == "cm"
    assert detect_units(300.5)[0] == "mm"
    assert detect_units(900.0)[0] == "mm"  # a child in millimetres


@pytest.mark.parametrize("up", ["+z", "-z", "+x", "-y"])
def test_up_axis_detection(tmp_path, person, up):
    rotation = up_axis_rotation(up)  # file frame -> canonical
    file_points = person.vertices @ rotation  # canonical -> file frame (row vectors)
    original = read_scan(write_scan_ply(tmp_path / "y.ply", person.vertices, person.faces))

    scan = read_scan(write_scan_ply(tmp_path / "turned.ply", file_points, person.faces))

    assert original.up == "+y"
    assert scan.up == up
    assert any(f"detected as {up}" in note and "--up" in note for note in scan.notes)
    np.testing.assert_allclose(scan.points, original.points, atol=1e-6)
    np.testing.assert_allclose(scan.normals, original.normals, atol=1e-5)


def test_up_argument_overrides_detection(tmp_path, person):
    path = write_scan_ply(tmp_path / "y.ply", person.vertices, person.faces)
    scan = read_scan(path, up="-y")
    assert scan.up == "-y"
    assert not any("up axis" in note for note in scan.notes)
    np.testing.assert_allclose(scan.points, _f32(person.vertices) @ up_axis_rotation("-y").T, atol=1e-6)


def test_t_pose_picks_height_over_equal_arm_span(tmp_path, person):
    arms = _upright_capsule(1.7, 0.05, [10, 10], [0.0, 0.0, 0.0])
    arms.apply_transform(trimesh.transformations.rotation_matrix(np.pi / 2, [0, 0, 1]))
    arms.apply_translation([0.0, 1.35, 0.0])
    figure = trimesh.util.concatenate([person, arms])
    extent = np.ptp(figure.vertices, axis=0)
    assert extent[0] > extent[1]  # arm span a bit more than height
    file_points = figure.vertices @ up_axis_rotation("+z")
    scan = read_scan(write_scan_ply(tmp_path / "t.ply", file_points, figure.faces))
    assert scan.up == "+z"


def test_to_source_maps_back_to_file_coordinates(tmp_path, person):
    file_points = person.vertices @ up_axis_rotation("+z") * 1000.0
    path = write_scan_ply(tmp_path / "mm_z.ply", file_points, person.faces)

    scan = read_scan(path)

    assert scan.to_source.shape == (4, 4) and scan.to_source.dtype == np.float64
    homogeneous = np.column_stack([scan.points, np.ones(len(scan.points))])
    back = (homogeneous @ scan.to_source.T)[:, :3]
    np.testing.assert_allclose(back, _f32(file_points), rtol=1e-6, atol=1e-6 * 1700)
    np.testing.assert_allclose(scan.in_source_frame(scan.points), back)


# --- labels files ------------------------------------------------------------------------------


@pytest.mark.parametrize("suffix", [".txt", ".npy"])
def test_labels_file(tmp_path, person, suffix):
    labels = _labels_for(person.vertices)
    labels_path = tmp_path / f"labels{suffix}"
    if suffix == ".txt":
        np.savetxt(labels_path, labels, fmt="%d")
    else:
        np.save(labels_path, labels.astype(np.int32))
    path = write_scan_ply(tmp_path / "scan.ply", person.vertices, person.faces)

    assert np.array_equal(read_labels(labels_path, len(labels)), labels)
    scan = read_scan(path, labels=labels_path)
    assert scan.labels.dtype == np.uint8 and np.array_equal(scan.labels, labels)


def test_labels_file_overrides_ply_property(tmp_path, person):
    in_file = np.zeros(len(person.vertices), np.uint8)
    given = _labels_for(person.vertices)
    path = write_scan_ply(tmp_path / "scan.ply", person.vertices, person.faces, labels=in_file)
    np.save(tmp_path / "labels.npy", given)
    scan = read_scan(path, labels=tmp_path / "labels.npy")
    assert np.array_equal(scan.labels, given)
    assert any("override" in note for note in scan.notes)


def test_label_names():
    assert LABEL_NAMES[0] == "skin" and LABEL_NAMES[5] == "hair" and LABEL_NAMES[255] == "ignore"


# --- subsampling -------------------------------------------------------------------------------


def test_subsampling_keeps_attributes_aligned(tmp_path, person):
    labels = _labels_for(person.vertices)
    colors = np.random.default_rng(3).integers(0, 256, (len(labels), 3), dtype=np.uint8)
    path = write_scan_ply(tmp_path / "scan.ply", person.vertices, person.faces, labels=labels, colors=colors)
    full = read_scan(path)

    scan = read_scan(path, max_points=600, seed=5)
    again = read_scan(path, max_points=600, seed=5)

    keep = subsample_indices(len(labels), 600, seed=5)
    assert len(scan.points) == 600 and scan.faces is None
    assert np.array_equal(scan.points, again.points)
    assert np.array_equal(scan.points, full.points[keep])
    assert np.array_equal(scan.labels, labels[keep])
    assert np.array_equal(scan.colors, colors[keep])
    assert np.array_equal(scan.normals, full.normals[keep])
    assert any("subsampled" in note and "faces dropped" in note for note in scan.notes)
    assert np.array_equal(read_scan(path, max_points=10_000).faces, person.faces)


# --- bad input ---------------------------------------------------------------------------------


def _bad_inputs(tmp_path, person):
    """(name, path, read_scan kwargs) for each kind of bad input."""
    n = len(person.vertices)
    cases = []
    empty = tmp_path / "empty.ply"
    empty.write_bytes(b"")
    cases.append(("empty file", empty, {}))
    garbage = tmp_path / "garbage.ply"
    garbage.write_bytes(np.random.default_rng(4).integers(0, 256, 4096, dtype=np.uint8).tobytes())
    cases.append(("garbage bytes", garbage, {}))
    garbage_obj = tmp_path / "garbage.obj"
    garbage_obj.write_bytes(b"\x00\xff\x13 not an obj \x00" * 50)
    cases.append(("garbage obj", garbage_obj, {}))
    truncated = tmp_path / "truncated.ply"
    truncated.write_bytes(write_scan_ply(tmp_path / "whole.ply", person.vertices, person.faces).read_bytes()[:5000])
    cases.append(("truncated file", truncated, {}))
    no_vertices = tmp_path / "no_vertices.ply"
    no_vertices.write_text("ply\nformat ascii 1.0\nelement vertex 0\n"
                           "property float x\nproperty float y\nproperty float z\nend_header\n")
    cases.append(("no vertices", no_vertices, {}))
    with_nan = person.vertices.copy()
    with_nan[[3, 7], 1] = np.nan
    cases.append(("NaN vertex", write_scan_ply(tmp_path / "nan.ply", with_nan, person.faces), {}))
    cases.append(("10 points", write_scan_ply(tmp_path / "ten.ply", person.vertices[:10]), {}))
    short = tmp_path / "short.txt"
    np.savetxt(short, np.zeros(n - 1), fmt="%d")
    scan_path = write_scan_ply(tmp_path / "scan.ply", person.vertices, person.faces)
    cases.append(("wrong-length labels file", scan_path, {"labels": short}))
    seven = np.zeros(n, np.int64)
    seven[5] = 7
    np.save(tmp_path / "seven.npy", seven)
    cases.append(("label 7 in a labels file", scan_path, {"labels": tmp_path / "seven.npy"}))
    cases.append(("label 7 in the PLY",
                  write_scan_ply(tmp_path / "l7.ply", person.vertices, person.faces, labels=seven), {}))
    two_columns = tmp_path / "two.txt"
    np.savetxt(two_columns, np.zeros((n, 2)), fmt="%d")
    cases.append(("labels file with two columns", scan_path, {"labels": two_columns}))
    bad_text = tmp_path / "bad.txt"
    bad_text.write_text("1\nskin\n" * (n // 2))
    cases.append(("labels file with words", scan_path, {"labels": bad_text}))
    cases.append(("missing labels file", scan_path, {"labels": tmp_path / "nope.npy"}))
    cases.append(("missing scan", tmp_path / "missing.ply", {}))
    cases.append(("unsupported extension", tmp_path / "scan.xyz", {}))
    (tmp_path / "scan.xyz").write_text("0 0 0\n")
    cases.append(("too small in metres",
                  write_scan_ply(tmp_path / "small.ply", person.vertices * 0.1, person.faces), {}))
    cases.append(("too tall in metres", write_scan_ply(tmp_path / "tall.ply", person.vertices * 3, person.faces), {}))
    cases.append(("unknown up", scan_path, {"up": "up"}))
    cases.append(("unknown units", scan_path, {"units": "inch"}))
    cases.append(("too few max points", scan_path, {"max_points": 10}))
    return cases


def test_bad_inputs_raise_one_line_input_errors(tmp_path, person):
    for name, path, kwargs in _bad_inputs(tmp_path, person):
        with pytest.raises(InputError) as error:
            read_scan(path, **kwargs)
        _assert_one_line(error)
        assert path.name in str(error.value) or kwargs, name


@pytest.mark.parametrize(
    "kind, expected",
    [
        ("empty file", "empty"),
        ("no vertices", "no vertices"),
        ("NaN vertex", "2 of"),
        ("10 points", "too few points (10)"),
        ("wrong-length labels file", "labels but the scan has"),
        ("label 7 in a labels file", "e.g. 7"),
        ("label 7 in the PLY", "e.g. 7"),
        ("too tall in metres", "5.07 m"),
    ],
)
def test_bad_input_messages_say_what_is_wrong(tmp_path, person, kind, expected):
    name, path, kwargs = next(case for case in _bad_inputs(tmp_path, person) if case[0] == kind)
    with pytest.raises(InputError, match=None) as error:
        read_scan(path, **kwargs)
    assert expected in str(error.value)


def test_read_labels_checks_count_and_values(tmp_path):
    np.save(tmp_path / "ok.npy", np.array([0, 1, 2, 3, 4, 5, 255], np.uint8))
    assert read_labels(tmp_path / "ok.npy", 7).tolist() == [0, 1, 2, 3, 4, 5, 255]
    np.save(tmp_path / "float.npy", np.array([0.0, 1.5]))
    (tmp_path / "labels.csv").write_text("0\n1\n")
    for path, n in [(tmp_path / "ok.npy", 8), (tmp_path / "float.npy", 2), (tmp_path / "labels.csv", 2)]:
        with pytest.raises(InputError) as error:
            read_labels(path, n)
        _assert_one_line(error)
