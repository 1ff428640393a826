"""Segmentation of unlabelled scans: pants or skirt, decided by the garment models; bare feet or shoes;
bare forearms; garments the scan does not show."""
import numpy as np
import pytest
import trimesh
from scipy.spatial import cKDTree

from smplicit_fit.body import PART_INDEX
from smplicit_fit.fitting.segment import (
    SHOE_MIN_OFFSET,
    SKIN_OFFSET,
    bare_feet,
    bare_forearms,
    body_offsets,
    clothed_share,
    fill_enclosed_skin,
    long_hair_by_models,
    lower_garment_by_models,
)
from smplicit_fit.fitting.stages.extract import drop_unseen
from smplicit_fit.fitting.state import FitState
from smplicit_fit.fitting.target import ScanTarget
from smplicit_fit.garment_classes import LABELS
from smplicit_fit.garments.generate import GarmentMesh
from smplicit_fit.wardrobe import scans

OPTIONS = dict(views=16, ray_spacing=0.008, poisson_depth=7, target_vertices=12000, shoes_probability=0.0,
               hair_probability=0.0, two_layers_probability=0.0)


def _scan(anny_body, seed, skirt, **options):
    made = scans.make_scan(anny_body, np.random.default_rng(seed),
                           scans.ScanOptions(skirt_probability=float(skirt), **{**OPTIONS, **options}))
    normals = trimesh.Trimesh(made.vertices, made.faces, process=False).vertex_normals
    return made, ScanTarget(made.vertices, np.asarray(normals), made.labels, cKDTree(made.vertices))


@pytest.mark.slow  # makes a scan and runs the garment models over it
@pytest.mark.parametrize("seed,skirt", [(5, True), (6, False)])
def test_the_lower_garment_is_the_class_whose_model_explains_it(anny_body, seed, skirt):
    made, target = _scan(anny_body, seed, skirt)
    truth = "skirt" if skirt else "pants"
    wrong = "pants" if skirt else "skirt"
    assert (target.labels == LABELS[truth]).sum() > 500
    state = FitState.start(anny_body, made.body_shape, made.body_pose)
    labels = target.labels.copy()
    labels[labels == LABELS[truth]] = LABELS[wrong]  # a segmentation that guessed the other class
    decided, errors = lower_garment_by_models(anny_body, state, target, labels, np.random.default_rng(0))
    assert set(errors) == {"pants", "skirt"}
    assert errors[truth] < errors[wrong]
    assert np.all(decided[target.labels == LABELS[truth]] == LABELS[truth])
    assert np.all(decided[target.labels == LABELS["upper"]] == LABELS["upper"])


@pytest.mark.slow  # makes a scan and runs the garment models over it
def test_long_hair_over_the_back_taken_for_the_top_is_given_back_to_the_hair(anny_body):
    made, target = _scan(anny_body, 4, False, hair_probability=1.0)  # a jacket, trousers and long hair
    state = FitState.start(anny_body, made.body_shape, made.body_pose)
    _, parts = body_offsets(anny_body, state, target.points)
    over = (target.labels == LABELS["hair"]) & np.isin(parts, [PART_INDEX["torso"], PART_INDEX["neck"]])
    assert over.sum() > 200
    labels = target.labels.copy()
    labels[over] = LABELS["upper"]  # what segmenting by body part makes of it
    out, count = long_hair_by_models(anny_body, state, target, labels, np.random.default_rng(0))
    assert count == np.sum(out != labels)
    assert np.mean(out[over] == LABELS["hair"]) > 0.7
    assert (np.sum(out[target.labels == LABELS["upper"]] == LABELS["hair"])
            < 0.01 * np.sum(target.labels == LABELS["upper"]))
    # No hair on the head: nothing to hang down the back.
    bald = np.where(labels == LABELS["hair"], LABELS["skin"], labels).astype(np.uint8)
    unchanged, none = long_hair_by_models(anny_body, state, target, bald, np.random.default_rng(0))
    assert none == 0 and np.array_equal(unchanged, bald)


def _feet_labels(offset):
    return np.where(offset < SKIN_OFFSET, LABELS["skin"], LABELS["shoes"]).astype(np.uint8)


def test_bare_feet_fitted_loosely_get_no_shoes():
    """A third of the points of a loosely fitted bare foot lie beyond SKIN_OFFSET: the median decides."""
    rng = np.random.default_rng(0)
    offset = np.concatenate([rng.normal(0.002, 0.008, 900), rng.normal(0.010, 0.004, 100)])  # feet, then shins
    feet = np.arange(len(offset)) < 900
    labels = _feet_labels(offset)
    assert 0.2 < np.mean(labels[feet] == LABELS["shoes"]) < 0.5
    bare, notes = bare_feet(labels, feet, offset)
    assert np.all(bare[feet] == LABELS["skin"]) and len(notes) == 1 and "bare" in notes[0]
    assert np.array_equal(bare[~feet], labels[~feet])  # only the feet change


def test_shoes_stay_shoes():
    rng = np.random.default_rng(1)
    offset = rng.normal(SHOE_MIN_OFFSET + 0.008, 0.006, 800)
    labels = _feet_labels(offset)
    kept, notes = bare_feet(labels, np.ones(len(offset), bool), offset)
    assert np.array_equal(kept, labels) and notes == []


def test_a_forearm_without_sleeve_before_the_garment_fit_stays_bare():
    parts = np.repeat([PART_INDEX["lowerarm_l"], PART_INDEX["lowerarm_r"], PART_INDEX["torso"]], 100)
    before = np.full(300, LABELS["skin"], np.uint8)
    before[100:170] = LABELS["upper"]  # the right forearm is mostly sleeve, the left had 10 stray points
    before[:10] = LABELS["upper"]
    before[200:] = LABELS["upper"]
    after = np.full(300, LABELS["upper"], np.uint8)  # the fitted upper model claimed both forearms
    out = bare_forearms(after, before, parts)
    assert np.all(out[:100] == LABELS["skin"])
    assert np.all(out[100:] == LABELS["upper"])


def _cylinder(height=1.0, radius=0.15, spacing=0.01):
    """Points on an upright cylinder (a stand-in trunk), and their heights and angles."""
    y, angle = np.meshgrid(np.arange(0, height, spacing), np.arange(0, 2 * np.pi, spacing / radius), indexing="ij")
    points = np.stack([radius * np.cos(angle), y, radius * np.sin(angle)], -1).reshape(-1, 3)
    return points, points[:, 1], angle.ravel()


def test_skin_enclosed_by_one_garment_is_that_garment():
    points, y, angle = _cylinder()
    parts = np.full(len(points), PART_INDEX["torso"])
    labels = np.full(len(points), LABELS["upper"], np.uint8)
    hole = (np.abs(y - 0.5) < 0.06) & (np.abs(angle - 1.0) < 0.5)  # a tight patch taken for skin
    labels[hole] = LABELS["skin"]
    out = fill_enclosed_skin(labels, points, parts)
    assert np.all(out == LABELS["upper"])

    # The same patch reaching a hand is bare skin (an arm out of a sleeve).
    parts_with_hand = parts.copy()
    parts_with_hand[hole & (y > 0.53)] = PART_INDEX["hand_l"]
    assert np.array_equal(fill_enclosed_skin(labels, points, parts_with_hand), labels)


def test_skin_under_a_hem_goes_to_the_garment_of_its_body_part():
    points, y, angle = _cylinder()
    parts = np.where(y < 0.5, PART_INDEX["upperleg_l"], PART_INDEX["torso"])
    labels = np.where(y < 0.5, LABELS["pants"], LABELS["upper"]).astype(np.uint8)
    # Tight trousers taken for skin, under the top's hem.
    thigh = (np.abs(y - 0.46) < 0.06) & (np.abs(angle - 1.0) < 0.5)
    labels[thigh] = LABELS["skin"]
    out = fill_enclosed_skin(labels, points, parts)
    assert np.all(out[thigh] == LABELS["pants"]) and np.array_equal(out[~thigh], labels[~thigh])

    # Where the body part's garment is under half of the edge, the patch stays skin.
    high = (np.abs(y - 0.53) < 0.06) & (np.abs(angle - 1.0) < 0.5)
    mostly_top = np.where(y < 0.5, LABELS["pants"], LABELS["upper"]).astype(np.uint8)
    mostly_top[high] = LABELS["skin"]
    leg = np.where(y < 0.56, PART_INDEX["upperleg_l"], PART_INDEX["torso"])
    assert np.array_equal(fill_enclosed_skin(mostly_top, points, leg), mostly_top)


def test_skin_between_two_garment_edges_stays_skin():
    points, y, angle = _cylinder()
    parts = np.full(len(points), PART_INDEX["torso"])
    midriff = np.where(y > 0.5, LABELS["upper"], LABELS["pants"]).astype(np.uint8)
    midriff[np.abs(y - 0.5) < 0.045] = LABELS["skin"]  # a band round the trunk between top and trousers
    assert np.array_equal(fill_enclosed_skin(midriff, points, parts), midriff)

    # A band between two pieces of one label (trousers' waist taken for the top) has two edges: no hole.
    band = np.where(np.abs(y - 0.5) < 0.045, LABELS["skin"], LABELS["upper"]).astype(np.uint8)
    assert np.array_equal(fill_enclosed_skin(band, points, parts), band)


def test_a_garment_the_scan_shows_under_too_little_of_it_is_not_written():
    points, y, angle = _cylinder()
    target = ScanTarget(points, points * 0, np.full(len(points), LABELS["skin"], np.uint8), cKDTree(points))
    # Trousers fitted round the whole "leg", 1 cm out; the scan shows cloth in bands over 30 % of it.
    mesh = GarmentMesh("pants", points * np.array([1.07, 1.0, 1.07]), np.zeros((0, 3), np.int64))
    patches = target.labels.copy()
    patches[(y * 10) % 1.0 < 0.3] = LABELS["pants"]
    seen = target.with_labels(patches)
    shown = np.mean(patches == LABELS["pants"])
    assert 0.25 < shown < 0.4 and clothed_share(mesh.vertices, seen) == pytest.approx(shown, abs=0.01)

    extracted, notes = {"pants": (mesh, mesh)}, []
    out = drop_unseen(extracted, seen, notes, asked=())
    assert extracted == {} and np.all(out.labels == LABELS["skin"])
    assert len(notes) == 1 and "pants: not written" in notes[0] and f"{shown:.0%}" in notes[0]

    # Named by the user: kept. Shown over 80 % of it: kept, labels unchanged.
    kept = {"pants": (mesh, mesh)}
    drop_unseen(kept, seen, [], asked=("pants",))
    assert "pants" in kept
    covered = patches.copy()
    covered[(y * 10) % 1.0 < 0.8] = LABELS["pants"]
    kept = {"pants": (mesh, mesh)}
    assert np.array_equal(drop_unseen(kept, target.with_labels(covered), [], asked=()).labels, covered)
    assert "pants" in kept
