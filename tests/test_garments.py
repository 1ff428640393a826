import numpy as np
import pytest
import torch
import trimesh
from scipy.spatial import cKDTree
from skimage import measure

from smplicit_fit.garment_classes import CLASSES
from smplicit_fit.garments import extract
from smplicit_fit.garments.generate import extraction_settings, garment_mesh, mirror_x, pose_mesh
from smplicit_fit.garments.model import GarmentModel, LatentSpace, load_garment_model, shipped_model_path
from smplicit_fit.garments.network import CutEncoder, GarmentDecoder
from smplicit_fit.geometry.mesh_ops import euler_characteristic, shell_genus

from .mesh_checks import edge_stretch

# Genus of the thin closed shell marching cubes makes around each type: its boundary loops - 1.
SHELL_GENUS = {
    "upper": {"tank": 3, "tshirt": 3, "longsleeve": 3, "hoodie": 3, "jacket": 2},
    "pants": {"shorts": 2, "capri": 2, "trousers": 2},
    "skirt": {"mini": 1, "midi": 1, "long": 1, "flared": 1},
}


def test_point_encoding_shortcut_equals_concatenated_offsets():
    torch.manual_seed(0)
    net = GarmentDecoder(n_clusters=7, cut_dim=6, style_dim=12)
    clusters = torch.randn(2, 7, 3) * 0.3
    points = torch.randn(2, 50, 3) * 0.3
    offsets = (points[:, :, None, :] - clusters[:, None, :, :]).reshape(2, 50, 21)
    explicit = net.point_in(offsets)
    shortcut = points @ net.point_matrix().T + net.body_bias(clusters)[:, None, :]
    assert torch.allclose(explicit, shortcut, atol=1e-5)


def test_decoder_shapes_and_gradients(anny_body):
    model = GarmentModel("upper", np.arange(0, 5000, 10), [0.1] * 3, [0.1] * 3)
    shape = anny_body.default_shape().requires_grad_(True)
    z = torch.zeros(2, model.z_dim, requires_grad=True)
    points = torch.randn(2, 64, 3) * 0.2
    distance = model.garment_udf(points, anny_body, shape.expand(2, -1), z)
    assert distance.shape == (2, 64)
    distance.sum().backward()
    assert z.grad is not None and float(z.grad.abs().sum()) > 0
    assert shape.grad is not None and float(shape.grad.abs().sum()) > 0


def _autograd_nodes(output):
    seen, stack = set(), [output.grad_fn]
    while stack:
        node = stack.pop()
        if node is None or node in seen:
            continue
        seen.add(node)
        stack.extend(next_node for next_node, _ in node.next_functions)
    return {type(node).__name__ for node in seen}


def test_backward_does_not_copy_the_point_activations_back():
    """An in-place ReLU on a view of a layer's output makes autograd copy the whole activation in the
    backward pass (CopySlices); on (B, N, W) batches that was a fifth of a training step."""
    torch.manual_seed(0)
    decoder = GarmentDecoder(5, 6, 12)
    points = torch.randn(2, 40, 3) * 0.2
    bias = decoder.body_bias(torch.randn(2, 5, 3) * 0.3)
    z_cut, z_style = torch.zeros(2, 6, requires_grad=True), torch.zeros(2, 12, requires_grad=True)
    distances = decoder(points, bias, z_cut, z_style)
    assert distances.shape == (2, 40)
    nodes = _autograd_nodes(distances)
    assert "AddmmBackward0" in nodes and not nodes & {"CopySlices", "AsStridedBackward0"}
    # Flattening the batch mixes no bodies: a few of one body's points, alone, get the same distances.
    first = decoder(points[:1, :7], bias[:1], z_cut[:1], z_style[:1])
    assert torch.allclose(first, distances[:1, :7], atol=1e-6)


def test_folded_decoder_has_no_subnormal_weights_and_computes_the_same():
    decoder = GarmentDecoder(20, 6, 12)
    tiny = torch.finfo(torch.float32).tiny
    with torch.no_grad():  # subnormal weights, as training leaves some
        decoder.trunk[2].parametrizations.weight.original1[0, :5] = 1e-39
        assert int((decoder.trunk[2].weight.abs() < tiny).sum()) >= 5
    points, bias = torch.randn(1, 300, 3) * 0.2, torch.randn(1, 128)
    z_cut, z_style = torch.randn(1, 6), torch.randn(1, 12)
    with torch.no_grad():
        before = decoder(points, bias, z_cut, z_style)
        decoder.fold_for_evaluation()
        after = decoder(points, bias, z_cut, z_style)
    assert all(int(((p != 0) & (p.abs() < tiny)).sum()) == 0 for p in decoder.parameters())
    assert torch.allclose(before, after, rtol=0, atol=1e-7)


@pytest.mark.parametrize("folded", [False, True])
def test_fixed_code_chain_gives_the_decoders_distances(folded):
    """Extraction's layer chain for one body and code: the decoder's distances, weight-normalised or folded;
    another code gives other distances (the code is folded in, not ignored)."""
    torch.manual_seed(1)
    decoder = GarmentDecoder(20, 6, 12)
    if folded:
        decoder.fold_for_evaluation()
    points, bias = torch.randn(1, 500, 3) * 0.2, decoder.body_bias(torch.randn(1, 20, 3) * 0.3).detach()
    z_cut, z_style = torch.randn(1, 6), torch.randn(1, 12)
    with torch.no_grad():
        expected = decoder(points, bias, z_cut, z_style)[0]
    chain = decoder.fixed_code_layers(bias, z_cut, z_style)
    assert torch.allclose(chain(points[0]), expected, rtol=0, atol=1e-6)
    # and the same gradients with respect to the points (a shell's tightening follows them)
    grad_points = points.clone().requires_grad_(True)
    (expected_gradient,) = torch.autograd.grad(decoder(grad_points, bias, z_cut, z_style).sum(), grad_points)
    chain_points = points[0].clone().requires_grad_(True)
    (gradient,) = torch.autograd.grad(chain(chain_points).sum(), chain_points)
    assert torch.allclose(gradient, expected_gradient[0], rtol=0, atol=1e-6)
    assert expected_gradient.abs().max() > 1e-3
    other = decoder.fixed_code_layers(bias, z_cut + 1.0, z_style)
    assert (other(points[0]) - expected).abs().max() > 1e-4


def test_fixed_code_chain_in_float32_without_gradients_runs_on_onednn_and_agrees():
    """The float32 evaluation without gradients (a CPU without bfloat16) takes oneDNN's products, the one
    with gradients torch's own: the same distances to float32 rounding."""
    torch.manual_seed(2)
    decoder = GarmentDecoder(20, 6, 12).fold_for_evaluation()
    bias = decoder.body_bias(torch.randn(1, 20, 3) * 0.3).detach()
    chain = decoder.fixed_code_layers(bias, torch.randn(1, 6), torch.randn(1, 12))
    points = torch.randn(700, 3) * 0.2
    with torch.no_grad():
        fast = chain(points)
    assert chain._by_onednn(points) == torch.backends.mkldnn.is_available()
    dense = chain(points.clone().requires_grad_(True)).detach()
    assert torch.allclose(fast, dense, rtol=0, atol=1e-6)
    with torch.no_grad(), torch.autocast("cpu", dtype=torch.bfloat16):
        assert not chain._by_onednn(points)  # bfloat16 stays on torch's products


def test_loaded_models_are_folded_and_round_trip_through_save(tmp_path):
    model = load_garment_model("pants")
    assert "point_in.weight" in model.decoder.state_dict()
    model.save(str(tmp_path / "pants.pt"))
    again = load_garment_model("pants", str(tmp_path / "pants.pt"))
    points, z = torch.randn(1, 200, 3) * 0.2, torch.as_tensor(model.latent.mean, dtype=torch.float32)[None]
    bias = torch.randn(1, 128)
    with torch.no_grad():
        assert torch.equal(model.decoder(points, bias, z[:, :6], z[:, 6:]),
                           again.decoder(points, bias, z[:, :6], z[:, 6:]))


@pytest.mark.slow
def test_tiny_model_overfits_one_garment():
    """A small decoder learns one garment's distance field in a few hundred steps."""
    torch.manual_seed(0)
    rng = np.random.default_rng(0)
    cap = trimesh.creation.icosphere(subdivisions=3, radius=0.15)
    faces = cap.faces[cap.vertices[cap.faces].mean(1)[:, 1] < 0.05]
    from smplicit_fit.geometry.distance import MeshDistance

    surface = trimesh.sample.sample_surface(trimesh.Trimesh(cap.vertices, faces), 3000, seed=0)[0]
    points = np.concatenate([rng.uniform(-0.25, 0.25, (3000, 3)), surface + rng.normal(0, 0.01, (3000, 3))])
    target = torch.as_tensor(np.minimum(MeshDistance(cap.vertices, faces).unsigned(points), 0.1),
                             dtype=torch.float32)[None]
    points = torch.as_tensor(points, dtype=torch.float32)[None]
    net = GarmentDecoder(n_clusters=4, cut_dim=2, style_dim=2, widths=(128, 128))
    clusters = torch.zeros(1, 4, 3)
    z = torch.zeros(1, 2)
    optimizer = torch.optim.Adam(net.parameters(), lr=2e-3)
    errors = []
    for step in range(400):
        predicted = net(points, net.body_bias(clusters), z, z)
        loss = (predicted - target).abs().mean()
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
        errors.append(float(loss.detach()))
    assert errors[0] > 0.01
    assert np.mean(errors[-20:]) < 0.004  # mean error below 4 mm


def test_extraction_of_a_sphere_shell_matches_within_half_a_voxel():
    radius, threshold = 0.25, 0.006

    def field(p):
        return np.abs(np.linalg.norm(p, axis=1) - radius)

    mesh = extract.extract_mesh(field, [-0.3] * 3, [0.3] * 3, threshold, resolution=128, smooth_iterations=0)
    r = np.linalg.norm(mesh.vertices, axis=1)
    assert mesh.voxel == pytest.approx(0.6 / 128)
    # The shell's two sides sit at radius -+ t_d.
    assert np.all(np.abs(np.abs(r - radius) - threshold) < 0.5 * mesh.voxel)
    assert mesh.evaluations < 0.3 * 129**3  # coarse-to-fine: far fewer evaluations than the dense grid
    dense = extract.dense_extract(field, [-0.3] * 3, [0.3] * 3, threshold, resolution=128)
    assert abs(len(dense.faces) - len(mesh.faces)) < 0.02 * len(dense.faces)
    # Two concentric closed spheres: Euler characteristic 2 each.
    assert euler_characteristic(mesh.vertices, mesh.faces) == 4


@pytest.mark.parametrize("resolution", [128, 192])
def test_a_clipped_field_is_searched_coarse_to_fine(resolution):
    """Clipped at 1 cm (as the shoes' field is), no cell wider than 7 mm can be dropped by the distance bound
    alone; the clip rule drops most of them and the shell comes out the same."""
    radius, threshold, clip = 0.1, 0.003, 0.01

    def field(p):
        return np.minimum(np.abs(np.linalg.norm(p, axis=1) - radius), clip)

    box = ([-0.3] * 3, [0.3] * 3)
    plain = extract.extract_mesh(field, *box, threshold, resolution=resolution, smooth_iterations=0)
    clipped = extract.extract_mesh(field, *box, threshold, resolution=resolution, smooth_iterations=0, clip=clip)
    assert np.array_equal(plain.faces, clipped.faces) and np.array_equal(plain.vertices, clipped.vertices)
    assert clipped.evaluations < 0.7 * plain.evaluations  # measured: 0.61 at 128, 0.48 at 192
    assert euler_characteristic(clipped.vertices, clipped.faces) == 4


@pytest.mark.parametrize("resolution", [128, 192])
def test_testing_children_before_their_corners_saves_evaluations_and_keeps_the_shell(resolution):
    """On a true distance the children's test drops only cells the shell cannot reach, even with the field's
    own slope (1) as the bound, where a child's reach that is too short would cut holes."""
    radius, threshold = 0.25, 0.006

    def field(p):
        return np.abs(np.linalg.norm(p, axis=1) - radius)

    box = ([-0.3] * 3, [0.3] * 3)
    plain = extract.extract_mesh(field, *box, threshold, resolution=resolution, smooth_iterations=0)
    # The test prunes the coarse levels only (the finest is traced along the surface): measured 0.955 and 0.98.
    for slope, share in ((1.0, 0.97), (extract.CHILD_LIPSCHITZ, 0.99)):
        tested = extract.extract_mesh(field, *box, threshold, resolution=resolution, smooth_iterations=0,
                                      child_lipschitz=slope)
        assert np.array_equal(plain.faces, tested.faces)
        assert np.allclose(plain.vertices, tested.vertices, atol=1e-9)
        assert tested.evaluations < share * plain.evaluations


def _shells_field(p):
    """Unsigned distance to a large sphere, a small one away from it and a thin torus: three shells."""
    big = np.abs(np.linalg.norm(p - [0.05, 0, 0], axis=1) - 0.15)
    small = np.abs(np.linalg.norm(p - [-0.2, 0.15, 0.1], axis=1) - 0.03)
    ring = np.hypot(np.hypot(p[:, 0] + 0.05, p[:, 1]) - 0.1, p[:, 2] + 0.22) - 0.012
    return np.minimum(np.minimum(big, small), np.abs(ring))


def _dense_corners_read(field, box, threshold, resolution):
    """The dense grid's values and which of its points marching cubes reads: corners of cells that have
    corners on both sides of the threshold."""
    lo, hi = np.asarray(box[0], float), np.asarray(box[1], float)
    voxel = (hi - lo).max() / resolution
    axes = [lo[k] + voxel * np.arange(int(np.ceil((hi[k] - lo[k]) / voxel)) + 1) for k in range(3)]
    grid = np.stack(np.meshgrid(*axes, indexing="ij"), -1)
    values = field(grid.reshape(-1, 3).astype(np.float32)).reshape(grid.shape[:3]).astype(np.float32)
    inside = (values < threshold).astype(np.int8)
    count = sum(inside[i : inside.shape[0] - 1 + i, j : inside.shape[1] - 1 + j, k : inside.shape[2] - 1 + k]
                for i in (0, 1) for j in (0, 1) for k in (0, 1))
    cut = (count > 0) & (count < 8)
    read = np.zeros(values.shape, bool)
    for i, j, k in np.ndindex(2, 2, 2):  # a cut cell's eight corners
        read[i : read.shape[0] - 1 + i, j : read.shape[1] - 1 + j, k : read.shape[2] - 1 + k] |= cut
    return values, read, voxel


@pytest.mark.parametrize("resolution, threshold, pieces", [(96, 0.006, 6), (128, 0.006, 6), (128, 0.02, 5)])
def test_the_traced_finest_level_gives_the_dense_grids_mesh(resolution, threshold, pieces):
    """Traced from the coarse grid's crossings two levels up, the finest level finds every side of the three
    shells, the small sphere's and the torus's included, face for face as marching cubes over the whole dense
    grid, and evaluates little beyond the corners of the cells marching cubes cuts. At t_d = 2 cm, four voxels,
    the torus's tube (1.2 cm) has no inner side left, and the points inside the shells that no cut cell holds
    make the neighbourhood of the inside points 2.0x those corners: growing through it would fail the bound."""
    box = ([-0.3] * 3, [0.3] * 3)
    mesh = extract.extract_mesh(_shells_field, *box, threshold, resolution=resolution, smooth_iterations=0,
                                keep_fraction=0.0)
    values, read, voxel = _dense_corners_read(_shells_field, box, threshold, resolution)
    verts, faces, _, _ = measure.marching_cubes(values, level=threshold, spacing=(voxel,) * 3, allow_degenerate=False)
    traced, dense = mesh.vertices[mesh.faces].mean(1), (verts + np.asarray(box[0]))[faces].mean(1)  # face centres
    assert mesh.components == pieces == len(np.unique(extract.face_components(faces, len(verts))))
    assert len(mesh.faces) == len(faces)
    assert cKDTree(traced).query(dense)[0].max() < 1e-6 and cKDTree(dense).query(traced)[0].max() < 1e-6
    assert mesh.evaluations < 1.2 * read.sum()  # measured 1.17 and 1.15 at 6 mm, 1.15 at 2 cm


def test_garments_extract_with_the_childrens_test_and_shoes_without_it():
    """The shoe field is steeper than a distance near its surface: the test would cut holes in it."""
    upper, shoes = load_garment_model("upper"), load_garment_model("shoes")
    assert extraction_settings(upper, [0, 0, 0], [1, 1, 1], 256)["child_lipschitz"] == extract.CHILD_LIPSCHITZ
    assert extraction_settings(shoes, [0, 0, 0], [1, 1, 1], 256)["child_lipschitz"] is None


@pytest.mark.parametrize("resolution", [96, 160, 192])
def test_extraction_honours_resolutions_between_powers_of_two(resolution):
    radius, threshold = 0.25, 0.008

    def field(p):
        return np.abs(np.linalg.norm(p, axis=1) - radius)

    mesh = extract.extract_mesh(field, [-0.3] * 3, [0.3] * 3, threshold, resolution=resolution, smooth_iterations=0)
    assert mesh.voxel == pytest.approx(0.6 / resolution)
    r = np.linalg.norm(mesh.vertices, axis=1)
    assert np.all(np.abs(np.abs(r - radius) - threshold) < 0.5 * mesh.voxel)
    assert euler_characteristic(mesh.vertices, mesh.faces) == 4


def test_normalised_cut_encoder_spreads_codes_that_differ_in_a_few_pixels():
    """Occlusion maps differing in a few hundred pixels (as shoes' do) give codes 1e-4 apart from a plain
    encoder, below the training noise on z; the normalised encoder spreads them as far as the other classes'
    codes spread by themselves."""
    torch.manual_seed(0)
    maps = torch.zeros(16, 1, 128, 128)
    for g in range(16):
        maps[g, 0, 100 : 100 + g, 40:60] = 1.0  # an ankle band of growing height
    plain = CutEncoder(2)(maps)
    normalised = CutEncoder(2, normalise=True)(maps)
    assert plain.std(0).max() < 0.01
    assert torch.allclose(normalised.std(0, unbiased=False), torch.full((2,), 0.2), atol=0.01)


def test_latent_space_statistics():
    rng = np.random.default_rng(0)
    codes = rng.normal(size=(200, 4)) * np.array([3.0, 1.0, 0.5, 0.1])
    space = LatentSpace.fit(codes, cut_dim=2, types=["a"] * 100 + ["b"] * 100)
    assert np.allclose(np.abs(space.components[0]), [1, 0, 0, 0], atol=0.1)
    assert space.variances[0] == pytest.approx(9.0, rel=0.25)
    assert set(space.prototypes) == {"a", "b"}
    again = LatentSpace.from_dict(space.to_dict())
    assert np.allclose(again.covariance, space.covariance)
    assert np.allclose(space.sample(np.random.default_rng(1), 3), again.sample(np.random.default_rng(1), 3))


def test_mirror_keeps_orientation():
    vertices = np.array([[0.1, 0, 0], [0.2, 0, 0], [0.1, 0.1, 0]])
    faces = np.array([[0, 1, 2]])
    mirrored, mirrored_faces = mirror_x(vertices, faces)
    n0 = np.cross(vertices[1] - vertices[0], vertices[2] - vertices[0])
    m = mirrored[mirrored_faces[0]]
    n1 = np.cross(m[1] - m[0], m[2] - m[0])
    assert n0[2] * n1[2] > 0 and np.all(mirrored[:, 0] < 0)


@pytest.mark.slow
@pytest.mark.parametrize("cls", CLASSES)
def test_shipped_weights_load_and_prototypes_have_their_topology(anny_body, cls):
    if not __import__("os").path.exists(shipped_model_path(cls)):
        pytest.fail(f"no shipped {cls} weights")
    model = load_garment_model(cls)
    assert model.latent is not None and model.config.get("recipe")
    assert sum(p.numel() for p in model.decoder.parameters()) > 300_000
    shape = anny_body.default_shape()
    expected = SHELL_GENUS.get(cls, {})
    assert set(expected) <= set(model.latent.prototypes), sorted(model.latent.prototypes)
    for name, z in model.latent.prototypes.items():
        mesh = garment_mesh(model, anny_body, shape, torch.as_tensor(z), resolution=128)
        assert len(mesh.faces) > 500, name
        if name in expected:
            genus = shell_genus(mesh.vertices, mesh.faces)
            assert genus == expected[name], f"{cls}/{name}: genus {genus}"
    posed = pose_mesh(model, anny_body, mesh, shape, anny_body.pose_preset("a_pose", shape))
    assert posed.vertices.shape == mesh.vertices.shape


@pytest.mark.parametrize("cls", CLASSES)
def test_shipped_weights_were_made_by_the_shipped_recipe(cls):
    """`make weights` re-makes the shipped models only if each carries the recipe file as it stands."""
    from dataclasses import asdict

    from smplicit_fit.config import from_dict, load_toml
    from smplicit_fit.garments.training import TrainingRecipe
    from smplicit_fit.resources import recipe_path

    recipe = asdict(load_toml(recipe_path(f"train-{cls}.toml"), TrainingRecipe))
    config = load_garment_model(cls).config
    # Read as a recipe, so that a key added since (at its default, which keeps the old behaviour) counts.
    assert asdict(from_dict(TrainingRecipe, config["recipe"])) == recipe and config["seed"] == 0
    assert config["iterations"] == recipe["train"]["iterations"]
    assert config["training_garments"] == recipe["data"]["garments"]


@pytest.mark.parametrize("cls", CLASSES)
def test_shipped_cut_codes_vary_across_training_garments(cls):
    """z_cut must carry the garments' cut: a collapsed encoder leaves every code the same."""
    model = load_garment_model(cls)
    spread = np.sqrt(np.diag(model.latent.covariance))[: model.cut_dim]
    assert spread.min() > 0.02, f"{cls}: z_cut spread {np.round(spread, 4)}"


def test_a_posed_skirt_keeps_its_midline_closed(anny_body):
    """With its nearest body vertex's skinning alone, each half of a skirt's midline follows its own leg and
    the skirt tears from hip to hem when the legs move from A* to A (the long prototype at 128^3: 284 edges
    stretched past twice their length, up to 19x). The maps averaged across that seam keep every edge
    within 2x, and every vertex away from it goes where its nearest body vertex's map puts it."""
    model = load_garment_model("skirt")
    shape = anny_body.default_shape()
    pose = anny_body.pose_preset("a_pose", shape)
    mesh = garment_mesh(model, anny_body, shape, torch.as_tensor(model.latent.prototypes["long"]), resolution=128)
    with torch.no_grad():
        nearest = anny_body.pose_points(torch.as_tensor(mesh.vertices, dtype=anny_body.dtype)[None], shape, pose,
                                        kind=model.pose_kind)[0].numpy()
    posed = pose_mesh(model, anny_body, mesh, shape, pose).vertices
    assert np.sum(edge_stretch(mesh.vertices, nearest, mesh.faces) > 2) > 100  # the tear
    assert edge_stretch(mesh.vertices, posed, mesh.faces).max() < 2
    moved = np.linalg.norm(posed - nearest, axis=1)
    assert np.median(moved) < 1e-6 and np.mean(moved > 1e-3) < 0.1  # measured 0.063


def test_jacket_prototype_has_its_front_opening(anny_body):
    """The upper recipe's edge samples on jackets open its front (closed without them: genus 3)."""
    model = load_garment_model("upper")
    mesh = garment_mesh(model, anny_body, anny_body.default_shape(), torch.as_tensor(model.latent.prototypes["jacket"]),
                        resolution=128)
    assert shell_genus(mesh.vertices, mesh.faces) == SHELL_GENUS["upper"]["jacket"]


def test_training_resumes_to_the_same_model_and_standardises_the_cut_codes(tmp_path):
    """Stopped at a checkpoint and run again, training ends where an unbroken run ends, to the bit; with
    cut_norm the training codes' z_cut keeps the spread the encoder is made to give."""
    from smplicit_fit.garments.training import DataConfig, TrainConfig, TrainingRecipe, train
    from smplicit_fit.wardrobe import dataset

    data, garments = str(tmp_path / "data"), 6
    dataset.generate_garments(data, garments, ["shoes"], seed=3, jobs=1, garments_per_body=3, n_points=3000)

    def recipe(iterations):
        return TrainingRecipe(cls="shoes", data=DataConfig(garments=garments, seed=3, per_body=3, points=3000),
                              train=TrainConfig(iterations=iterations, batch_garments=3, points_per_garment=512,
                                                bf16=False, cut_norm=True, checkpoint_every=2, threads=1))

    whole = train(recipe(4), data, str(tmp_path / "whole"), seed=0)
    train(recipe(2), data, str(tmp_path / "broken"), seed=0)
    resumed = train(recipe(4), data, str(tmp_path / "broken"), seed=0)
    for name, tensor in whole.decoder.state_dict().items():
        assert torch.equal(tensor, resumed.decoder.state_dict()[name]), name
    assert resumed.config["iterations"] == 4 and resumed.config["recipe"]["train"]["cut_norm"]
    spread = np.sqrt(np.diag(whole.latent.covariance) * (garments - 1) / garments)[: whole.cut_dim]  # population spread
    assert np.allclose(spread, 0.2, atol=0.01), spread


@pytest.mark.parametrize("hardware", [False, True])
def test_train_says_when_its_bfloat16_is_emulated(tmp_path, monkeypatch, capsys, hardware):
    """A recipe asking for bfloat16 autocast is followed as written, and on a CPU without bfloat16 hardware
    the command says first that its steps will be slow there."""
    import smplicit_fit.cli.train_cmd
    from smplicit_fit.cli.main import main
    from smplicit_fit.wardrobe import dataset

    data = str(tmp_path / "data")
    dataset.generate_garments(data, 2, ["shoes"], seed=3, jobs=1, garments_per_body=2, n_points=2000)
    recipe = tmp_path / "bf16.toml"
    recipe.write_text('cls = "shoes"\n[data]\ngarments = 2\nseed = 3\nper_body = 2\npoints = 2000\n'
                      "[train]\niterations = 2\nbatch_garments = 2\npoints_per_garment = 128\n"
                      "bf16 = true\nthreads = 1\n")
    monkeypatch.setattr(smplicit_fit.cli.train_cmd, "bf16_helps", lambda: hardware)
    assert main(["train", "shoes", "--data", data, "--config", str(recipe), "--out", str(tmp_path / "run")]) == 0
    said = capsys.readouterr().err
    assert ("emulates" in said) == (not hardware)
    assert GarmentModel.load(str(tmp_path / "run" / "shoes.pt")).config["recipe"]["train"]["bf16"]


def test_train_refuses_boundary_samples_for_a_type_the_class_has_not(tmp_path, capsys):
    from smplicit_fit.cli.main import main

    recipe = tmp_path / "edges.toml"
    recipe.write_text('cls = "shoes"\n[data]\ngarments = 2\nboundary_share = 0.3\nboundary_types = ["jacket"]\n')
    assert main(["train", "shoes", "--config", str(recipe), "--out", str(tmp_path / "run"), "--quiet"]) == 1
    error = capsys.readouterr().err.strip()
    assert len(error.splitlines()) == 1 and "jacket" in error and "sneaker" in error
    assert not (tmp_path / "run").exists()
