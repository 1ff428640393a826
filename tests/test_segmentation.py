"""The learnt segmentation of unlabelled scans: its features, its smoothing and label rules, the training
scans' colours and scanner faults, and (slow) the shipped network on the cases users meet: a tight
long-sleeved top, long hair over the back, shorts over bare legs, a colourless scan, a bare body."""
import os
import tempfile

import numpy as np
import pytest
import torch

from smplicit_fit.body import PART_INDEX
from smplicit_fit.errors import InputError
from smplicit_fit.fitting.recipe import load_recipe
from smplicit_fit.fitting.state import FitState
from smplicit_fit.garment_classes import IGNORE_LABEL, LABELS
from smplicit_fit.segmentation import features, predict
from smplicit_fit.wardrobe import colours, scans

# --- features ------------------------------------------------------------------------------------------------


def _posed_body(anny_body):
    state = FitState.start(anny_body)
    with torch.no_grad():
        vertices, normals, _ = features.body_geometry(anny_body, state)
    return state, vertices, normals


def test_offsets_are_signed_distances_along_the_body_normal(anny_body):
    state, vertices, normals = _posed_body(anny_body)
    pick = np.random.default_rng(0).choice(len(vertices), 3000, replace=False)
    shift = np.where(np.arange(3000) % 2 == 0, 0.02, -0.005)
    points = vertices[pick] + shift[:, None] * normals[pick]
    out = features.scan_features(anny_body, state, points, normals[pick])
    offset = out.values[:, features.FEATURE_NAMES.index("offset")]
    assert np.median(np.abs(offset - shift)) < 0.002
    assert np.mean(out.parts == anny_body.part_labels[pick]) > 0.95


def test_a_scan_without_colours_has_zeros_in_the_colour_block(anny_body):
    state, vertices, normals = _posed_body(anny_body)
    pick = np.random.default_rng(1).choice(len(vertices), 4000, replace=False)
    plain = features.scan_features(anny_body, state, vertices[pick], normals[pick])
    painted = features.scan_features(anny_body, state, vertices[pick], normals[pick],
                                     np.full((4000, 3), (200, 150, 120), np.uint8))
    assert np.all(plain.values[:, features.COLOUR_START:] == 0)
    assert np.all(painted.values[:, features.COLOUR_START] == 1)  # has_colour
    assert np.allclose(plain.values[:, :features.COLOUR_START], painted.values[:, :features.COLOUR_START])
    inputs = features.network_input(painted.values, painted.neighbours)
    inputs[:, features.colour_columns(len(features.FEATURE_NAMES))] = 0
    assert np.allclose(inputs, features.network_input(plain.values, plain.neighbours), atol=1e-6)


def test_neighbours_lie_within_reach():
    points = np.concatenate([np.random.default_rng(2).normal(0, 0.01, (200, 3)),
                             np.random.default_rng(3).normal(0, 0.01, (200, 3)) + [1.0, 0, 0]])
    graph = features.neighbour_graph(points)
    assert graph.shape == (400, features.NEIGHBOURS)
    far = np.linalg.norm(points[graph] - points[:, None], axis=2) >= features.REACH
    assert not far.any()  # the two clouds a metre apart share no edge


# --- smoothing and label rules -------------------------------------------------------------------------------


def _chain(n):
    """A chain graph's neighbour table (each point's two neighbours)."""
    index = np.arange(n)
    return np.stack([np.maximum(index - 1, 0), np.minimum(index + 1, n - 1)], 1)


def test_the_graph_cut_removes_a_speckle_but_keeps_a_real_border():
    n = 200
    probabilities = np.full((n, 6), 0.02)
    probabilities[:100, LABELS["upper"]] = 0.9
    probabilities[100:, LABELS["skin"]] = 0.9
    probabilities[40, LABELS["upper"]], probabilities[40, LABELS["skin"]] = 0.35, 0.55  # one unsure point
    edges = predict.graph_edges(_chain(n))
    labels = predict.smoothed_labels(probabilities, edges)
    assert labels[40] == LABELS["upper"]
    assert np.all(labels[:100] == LABELS["upper"]) and np.all(labels[100:] == LABELS["skin"])
    assert probabilities.argmax(1)[40] == LABELS["skin"]  # without the cut it would have stayed skin


def test_one_lower_garment_and_hair_that_starts_on_the_scalp():
    n = 300
    parts = np.full(n, PART_INDEX["upperleg_l"])
    parts[:100] = PART_INDEX["head"]
    parts[100:200] = PART_INDEX["torso"]
    labels = np.full(n, LABELS["pants"], np.uint8)
    labels[200:230] = LABELS["skirt"]  # a few points the network gave the other lower class
    labels[:100] = LABELS["hair"]
    labels[150:200] = LABELS["hair"]  # a hair-like patch on the back, not joined to the head's hair
    labels[100:150] = LABELS["upper"]
    probabilities = np.full((n, 6), 0.01)
    probabilities[np.arange(n), labels] = 0.8
    probabilities[150:200, LABELS["upper"]] = 0.15  # the patch's next class
    neighbours = _chain(n)
    neighbours[149, 1] = 149  # the patch is cut off from the top's points: its own piece
    neighbours[150, 0] = 150
    out, notes = predict.agreeing_labels(labels, probabilities, predict.graph_edges(neighbours), parts)
    assert np.all(out[200:] == LABELS["pants"])
    assert np.all(out[:100] == LABELS["hair"])
    assert np.all(out[150:200] == LABELS["upper"]) and notes


def test_no_lower_garment_on_the_feet_or_the_hands():
    """A skirt (points 0-199), a shoe whose top the network gave the skirt (200-259 of 200-299) and a hand it
    gave the skirt too (300-379): the pieces on the foot and the hand take their next class; the skirt's own
    hem on the foot (198, 199) stays."""
    n = 380
    parts = np.full(n, PART_INDEX["upperleg_l"])
    parts[198:300] = PART_INDEX["foot_l"]
    parts[300:340], parts[340:] = PART_INDEX["lowerarm_r"], PART_INDEX["hand_r"]
    labels = np.full(n, LABELS["skirt"], np.uint8)
    labels[260:300] = LABELS["shoes"]
    probabilities = np.full((n, 6), 0.01)
    probabilities[np.arange(n), labels] = 0.8
    probabilities[200:260, LABELS["shoes"]] = 0.15  # the stray pieces' next classes
    probabilities[300:, LABELS["skin"]] = 0.15
    neighbours = _chain(n)
    for end in (199, 299):  # neither the shoe top nor the hand is joined to the skirt
        neighbours[end, 1], neighbours[end + 1, 0] = end, end + 1
    out, notes = predict.agreeing_labels(labels, probabilities, predict.graph_edges(neighbours), parts)
    assert np.all(out[:200] == LABELS["skirt"])
    assert np.all(out[200:300] == LABELS["shoes"]) and notes
    assert np.all(out[300:] == LABELS["skin"])


class _FixedScores:
    """A segmenter whose network gives these probabilities, whatever the features."""

    def __init__(self, probabilities):
        self.fixed = probabilities

    def probabilities(self, features, colour=True):
        return self.fixed


def test_a_waistband_under_a_hem_goes_with_its_garment_s_colour():
    """A grey top (points 0-299) over green shorts (300-599), where the network leans to the top down to point
    379: the shorts' colour model, made from the points it is sure of, takes the green band back."""
    n = 600
    probabilities = np.full((n, 6), 0.01)
    probabilities[:380, LABELS["upper"]], probabilities[:380, LABELS["pants"]] = 0.7, 0.25
    probabilities[380:, LABELS["pants"]] = 0.95
    values = np.zeros((n, len(features.FEATURE_NAMES)), np.float32)
    values[:, features.COLOUR_START] = 1.0
    rgb = features.COLOUR_START + 1
    values[:300, rgb:rgb + 3] = [0.6, 0.6, 0.62]
    values[300:, rgb:rgb + 3] = [0.1, 0.35, 0.12]
    values[:, rgb:rgb + 3] += np.random.default_rng(4).normal(0, 0.02, (n, 3))  # shading
    scan = features.ScanFeatures(values, _chain(n), np.full(n, PART_INDEX["torso"]))
    labels, _, _ = predict.segment_points(scan, _FixedScores(probabilities))
    assert np.all(labels[:300] == LABELS["upper"]) and np.all(labels[300:] == LABELS["pants"])
    values[:, features.COLOUR_START:] = 0.0  # the same scan without colours: the network's border stays
    plain, _, _ = predict.segment_points(scan, _FixedScores(probabilities))
    assert np.all(plain[:380] == LABELS["upper"]) and np.all(plain[380:] == LABELS["pants"])


class _ColourFooledNet(torch.nn.Module):
    """Scores skin where a point has a colour (its has_colour input is 1), else the upper garment, a little
    less surely: a network that reads a top of the skin's colour as skin."""

    def forward(self, inputs):
        logits = torch.zeros(len(inputs), 6)
        logits[:, LABELS["skin"]] = 3.0 * inputs[:, features.COLOUR_START]
        logits[:, LABELS["upper"]] = 2.0
        return logits


def test_the_colourless_scores_outweigh_the_coloured_ones():
    n = 50
    values = np.zeros((n, len(features.FEATURE_NAMES)), np.float32)
    values[:, features.COLOUR_START:features.COLOUR_START + 4] = [1.0, 0.6, 0.45, 0.35]
    scan = features.ScanFeatures(values, _chain(n), np.full(n, PART_INDEX["torso"]))
    segmenter = predict.Segmenter(_ColourFooledNet(), {})
    blended = segmenter.probabilities(scan)
    assert np.all(blended.argmax(1) == LABELS["upper"])
    assert np.allclose(blended.sum(1), 1.0)
    assert blended[0, LABELS["skin"]] > segmenter.probabilities(scan, colour=False)[0, LABELS["skin"]]  # blended


def test_shoes_only_on_the_feet():
    parts = np.array([PART_INDEX["foot_l"]] * 100 + [PART_INDEX["hand_l"]] * 100)
    labels = np.full(200, LABELS["shoes"], np.uint8)
    probabilities = np.full((200, 6), 0.01)
    probabilities[:, LABELS["shoes"]] = 0.8
    probabilities[:, LABELS["skin"]] = 0.15
    out, _ = predict.agreeing_labels(labels, probabilities, predict.graph_edges(_chain(200)), parts)
    assert np.all(out[:100] == LABELS["shoes"]) and np.all(out[100:] == LABELS["skin"])


def test_a_recipe_names_a_known_segmentation_method(tmp_path):
    path = tmp_path / "r.toml"
    path.write_text('name = "r"\n[[stages]]\nname = "placement"\nkind = "placement"\n'
                    '[[stages]]\nname = "segment"\nkind = "segment"\nmethod = "guess"\n')
    with pytest.raises(InputError, match="method"):
        load_recipe(str(path))


def test_a_missing_network_file_is_a_clear_error(tmp_path):
    with pytest.raises(InputError, match="train segment"):
        predict.load_segmenter(str(tmp_path / "none.pt"))


# --- the training scans' colours and scanner faults ----------------------------------------------------------


def test_skin_tones_span_pale_to_deep():
    rng = np.random.default_rng(0)
    brightness = [colours.skin_tone(rng).mean() for _ in range(400)]
    assert min(brightness) < 0.25 and max(brightness) > 0.8


def test_vertex_colours_follow_the_seed_and_grey_the_support():
    rng = np.random.default_rng(5)
    points = rng.uniform(-0.5, 0.5, (500, 3))
    normals = np.tile([0.0, 0.0, 1.0], (500, 1))
    labels = np.repeat(np.array([0, 1, 2, 4, 5, IGNORE_LABEL], np.uint8), [100, 100, 100, 50, 50, 100])
    first = colours.vertex_colours(colours.draw_look(np.random.default_rng(1)), points, normals, labels,
                                   np.random.default_rng(2))
    again = colours.vertex_colours(colours.draw_look(np.random.default_rng(1)), points, normals, labels,
                                   np.random.default_rng(2))
    assert first.dtype == np.uint8 and np.array_equal(first, again)
    assert np.all(first[labels == IGNORE_LABEL] == np.round(255 * colours.SUPPORT_COLOUR))


def test_scanner_gaps_under_the_arms_between_the_legs_and_the_soles(anny_body):
    shape = anny_body.default_shape()
    with torch.no_grad():
        output = anny_body.forward(shape, anny_body.pose_preset("a_pose", shape))
    vertices, joints = output.vertices[0].numpy(), output.joints[0].numpy()
    labels = np.zeros(len(vertices), np.uint8)
    every = scans.ScanOptions(armpit_hole_probability=1, crotch_hole_probability=1, missing_soles_probability=1)
    centres, soles = scans._scanner_gaps(vertices, labels, joints, every, np.random.default_rng(0))
    assert len(centres) == 3
    assert np.all(vertices[soles, 1] < vertices[:, 1].min() + 0.013) and soles.sum() > 20
    none, no_soles = scans._scanner_gaps(vertices, labels, joints, scans.ScanOptions(), np.random.default_rng(0))
    assert len(none) == 0 and not no_soles.any()


def test_options_left_off_draw_nothing():
    rng = np.random.default_rng(3)
    assert not scans.chance(rng, 0.0)
    assert rng.random() == np.random.default_rng(3).random()  # the stream was not touched


# --- the shipped network on the cases users meet (slow: makes scans and fits bodies) ------------------------

SMALL = dict(target_vertices=30000, poisson_depth=8, shoes_probability=0.0, hair_probability=0.0)
TIGHT_LONGSLEEVE = ("upper", "longsleeve", {"loose": 0.0, "sleeve": 1.0, "hem": 0.55, "open_front": 0.0, "hood": 0.0})
SHORTS = ("pants", "shorts", {"length": 0.1, "loose": 0.3})
LONG_HAIR = ("hair", "long", {"length": 1.0, "lift": 0.3})


def _segmented(anny_body, outfit, seed, colour=True, recipe="scan-fast"):
    """(truth labels, the fit's labels, the fit's outfit) for a scan in the named outfit, segmented after
    the recipe's body stages (no garments fitted). The fast recipe by default: on these five scans each
    case's measure came out within 0.008 of the default recipe's, 5 s sooner a case."""
    from smplicit_fit.fitting.fit import fit_scan
    from smplicit_fit.scans import read_scan, write_scan_ply

    made = scans.make_scan(anny_body, np.random.default_rng(seed), scans.ScanOptions(colour=True, **SMALL), outfit)
    with tempfile.TemporaryDirectory() as folder:  # read back as a user's unlabelled scan is
        path = write_scan_ply(os.path.join(folder, "scan.ply"), made.vertices, made.faces,
                              colors=made.colors if colour else None)
        scan = read_scan(path)
    stages = load_recipe(recipe)
    last = max(k for k, stage in enumerate(stages.stages) if stage.kind == "segment")
    stages.stages = stages.stages[:last + 1]
    outfit = fit_scan(scan=scan, recipe=stages, garments=[], seed=0)
    return made.labels, outfit.labels, outfit


@pytest.fixture(scope="module")
def tight_top(anny_body):
    return _segmented(anny_body, [TIGHT_LONGSLEEVE, ("pants", "trousers", {}), LONG_HAIR], seed=21)


@pytest.mark.slow
def test_a_tight_long_sleeved_top_is_the_top_not_skin(tight_top):
    truth, labels, _ = tight_top
    top = truth == LABELS["upper"]
    assert np.mean(labels[top] == LABELS["upper"]) > 0.93
    assert np.mean(labels[top] == LABELS["skin"]) < 0.04


@pytest.mark.slow
def test_long_hair_over_the_back_of_a_top_is_hair(tight_top):
    truth, labels, _ = tight_top
    hair = truth == LABELS["hair"]
    assert hair.sum() > 1000
    assert np.mean(labels[hair] == LABELS["hair"]) > 0.85
    assert np.mean(labels[truth == LABELS["upper"]] == LABELS["hair"]) < 0.03


@pytest.mark.slow
def test_shorts_over_bare_legs_end_at_their_hem(anny_body):
    truth, labels, _ = _segmented(anny_body, [("upper", "tshirt", {}), SHORTS], seed=22)
    shorts, legs = truth == LABELS["pants"], truth == LABELS["skin"]
    assert np.mean(labels[shorts] == LABELS["pants"]) > 0.9
    assert np.mean(labels[legs] == LABELS["skin"]) > 0.95  # bare legs, arms, face: no trouser below the hem


@pytest.mark.slow
@pytest.mark.parametrize("colour", [True, False])
def test_a_coloured_and_a_colourless_scan_both_segment(anny_body, colour):
    truth, labels, _ = _segmented(anny_body, None, seed=23, colour=colour)
    known = truth != IGNORE_LABEL
    # Measured 97 % and 90 %; the rules got 87 % of a median colourless scan.
    assert np.mean(labels[known] == truth[known]) > (0.93 if colour else 0.87)


@pytest.mark.slow
def test_a_bare_body_gets_no_garment(anny_body):
    truth, labels, outfit = _segmented(anny_body, [], seed=24)
    assert np.all(truth == LABELS["skin"])
    shares = np.bincount(labels, minlength=6)[1:6] / len(labels)
    assert shares.max() < 0.01  # fewer points than any garment needs to be fitted (`choose`)


def test_the_shipped_network_records_its_training():
    record = predict.load_segmenter().record
    assert record["features"] == list(features.FEATURE_NAMES) and record["inputs"] == features.input_width()
    assert record["recipe"]["data"]["seed"] == 301 and record["log"]


def _fake_examples(folder, count, points=400):
    """Example files with features where the label is readable from the offset (a learnable toy)."""
    from smplicit_fit.segmentation.data import SegmentData
    from smplicit_fit.wardrobe.storage import write_npz

    rng = np.random.default_rng(0)
    for k in range(count):
        labels = rng.integers(0, 3, points).astype(np.uint8)
        values = np.zeros((points, len(features.FEATURE_NAMES)), np.float32)
        values[:, 0] = labels * 0.01 + rng.normal(0, 0.001, points)
        neighbours = features.neighbour_graph(rng.uniform(0, 0.2, (points, 3)))
        write_npz(os.path.join(folder, f"example_{k:03d}.npz"), {
            "first": values.astype(np.float16), "second": values.astype(np.float16),
            "neighbours": neighbours.astype(np.int32), "labels": labels})
    return SegmentData(scans=count)


def test_training_follows_its_seed_and_learns(tmp_path):
    from smplicit_fit.segmentation.training import SegmentRecipe, SegmentTrain, train_segmenter

    data = _fake_examples(str(tmp_path), 4)
    recipe = SegmentRecipe(data=data, train=SegmentTrain(iterations=400, batch=256, points_per_scan=300, held_out=1,
                                                         evaluate_every=400, width=32, layers=2, threads=1))
    first = train_segmenter(recipe, str(tmp_path), seed=3)
    again = train_segmenter(recipe, str(tmp_path), seed=3)
    assert all(torch.equal(first["state"][k], again["state"][k]) for k in first["state"])
    assert first["log"][-1]["held_out_accuracy"] > 0.9  # the offset tells the three labels apart
    other = train_segmenter(recipe, str(tmp_path), seed=4)
    assert not torch.equal(first["state"]["head.weight"], other["state"]["head.weight"])
