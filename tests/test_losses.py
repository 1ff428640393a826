import numpy as np
import torch
from scipy.spatial import cKDTree

from smplicit_fit.fitting.losses import CM2, BodyTerms, geman_mcclure
from smplicit_fit.fitting.state import FitState
from smplicit_fit.fitting.target import ScanTarget
from smplicit_fit.geometry.normals import vertex_normals

# Metres between the body and the scan made from it: small, as the body's fingers are thinner than two of it.
OFFSET = 0.005


def _scan_around(body, state, offset):
    """A skin-labelled scan of the body's own vertices moved `offset` along their normals (out if > 0)."""
    with torch.no_grad():
        vertices = state.body_output().vertices[0]
        normals = vertex_normals(vertices, torch.as_tensor(body.faces)).numpy()
    points = vertices.numpy() + offset * normals
    return ScanTarget(points, normals, np.zeros(len(points), np.uint8), cKDTree(points))


def test_inside_and_coverage_terms_measure_the_gap_to_the_scan(anny_body):
    """A body OFFSET outside its scan costs the inside and the coverage term each about the robust value of
    OFFSET (a little less: in creases and on the fingers a neighbour's moved vertex lies nearer); a body
    OFFSET inside it costs no inside term and the same coverage. Both terms share one draw of body vertices
    and one scan query, which must not mix their meanings up."""
    state = FitState.start(anny_body)
    weights = {"inside": 1.0, "coverage": 1.0}
    expected = float(CM2 * geman_mcclure(torch.tensor(OFFSET), 0.03))
    rng = np.random.default_rng(0)
    outside = BodyTerms(anny_body, _scan_around(anny_body, state, -OFFSET))(state, weights, rng, 3000, 0.03)
    inside = BodyTerms(anny_body, _scan_around(anny_body, state, OFFSET))(state, weights, rng, 3000, 0.03)
    assert abs(float(outside["inside"]) - expected) < 0.25 * expected
    assert abs(float(outside["coverage"]) - expected) < 0.15 * expected
    assert float(inside["inside"]) < 0.05 * expected
    assert abs(float(inside["coverage"]) - expected) < 0.15 * expected


def test_skin_term_pulls_the_body_onto_the_scan(anny_body):
    """One gradient step on the translation of a body 2 cm beside its own scan lowers the skin term: the
    point-to-plane gradient survives the normals being held fixed within a step."""
    state = FitState.start(anny_body)
    target = _scan_around(anny_body, state, 0.0)
    with torch.no_grad():
        state.translation += torch.tensor([[0.02, 0.0, 0.0]], dtype=state.translation.dtype)
    terms = BodyTerms(anny_body, target)
    state.free(["translation"])
    before = terms(state, {"skin": 1.0}, np.random.default_rng(0), 3000, 0.03)["skin"]
    before.backward()
    assert state.translation.grad[0, 0] > 0  # downhill is back towards the scan (-x)
    with torch.no_grad():
        state.translation -= 0.01 * state.translation.grad / state.translation.grad.norm()
    after = terms(state, {"skin": 1.0}, np.random.default_rng(0), 3000, 0.03)["skin"]
    assert float(after.detach()) < 0.8 * float(before.detach())


def _labelled_target(points, labels):
    """A labelled scan target whose normals do not matter to the test (all +z)."""
    return ScanTarget(points, np.tile([0.0, 0.0, 1.0], (len(points), 1)), labels, cKDTree(points))


def test_free_space_below_shorts_reaches_down_to_the_soles():
    """Two bare legs under a pair of shorts: the pants' free-space samples must reach the shins and the
    feet (distance d_max there), or nothing tells the fit that the garment's legs stop at the thighs. An
    upper garment's samples stay near its own bounds."""
    from smplicit_fit.garment_classes import D_MAX, LABELS

    rng = np.random.default_rng(0)
    legs = np.concatenate([np.column_stack([np.full(900, x), np.linspace(-0.9, 0.0, 900), np.zeros(900)])
                           for x in (-0.1, 0.1)])
    torso = np.column_stack([rng.uniform(-0.15, 0.15, 1500), rng.uniform(0.0, 0.6, 1500), rng.uniform(-0.1, 0.1, 1500)])
    points = np.concatenate([legs, torso])
    labels = np.zeros(len(points), np.uint8)
    labels[: len(legs)][legs[:, 1] > -0.25] = LABELS["pants"]
    labels[len(legs) :][torso[:, 1] > 0.1] = LABELS["upper"]
    target = _labelled_target(points, labels)

    samples, distance = target.free_space_samples("pants", 3000, rng)
    shins = samples[:, 1] < -0.5
    assert shins.sum() > 200 and (samples[:, 1] < -0.8).sum() > 50
    assert np.all(distance[shins] == D_MAX["pants"])
    upper, _ = target.free_space_samples("upper", 3000, rng)
    assert upper[:, 1].min() > 0.1 - 0.15 - 0.12  # its bounds, the reach and four of the wider sigma


def test_free_space_beside_short_sleeves_reaches_out_to_the_hands():
    """Bare arms held out from a T-shirt's short sleeves: the upper garment's free-space samples must reach
    the forearms (distance d_max there), or nothing tells the fit that its sleeves stop at the elbows."""
    from smplicit_fit.garment_classes import D_MAX, LABELS

    rng = np.random.default_rng(0)
    arms = np.column_stack([np.linspace(-0.8, 0.8, 1600), np.full(1600, 0.5), np.zeros(1600)])
    torso = np.column_stack([rng.uniform(-0.15, 0.15, 1500), rng.uniform(0.0, 0.6, 1500), rng.uniform(-0.1, 0.1, 1500)])
    points = np.concatenate([arms, torso])
    labels = np.zeros(len(points), np.uint8)
    labels[: len(arms)][np.abs(arms[:, 0]) < 0.3] = LABELS["upper"]
    labels[len(arms) :] = LABELS["upper"]
    target = _labelled_target(points, labels)

    samples, distance = target.free_space_samples("upper", 3000, rng)
    forearms = np.abs(samples[:, 0]) > 0.55
    assert forearms.sum() > 100 and (np.abs(samples[:, 0]) > 0.7).sum() > 30
    assert np.all(distance[forearms] == D_MAX["upper"])


def test_seen_through_samples_lie_in_front_of_bare_skin_only():
    """Bare skin (the plane z = 0, normals +z) between the two fronts of an open jacket (|x| > 5 cm) and
    trousers below it: the samples start from the skin only, at least 1 cm in front of it (3 cm at the median:
    where a closing film of cloth would be), with their distance to the jacket's points."""
    from smplicit_fit.garment_classes import LABELS

    rng = np.random.default_rng(0)
    points = np.column_stack([rng.uniform(-0.2, 0.2, 4000), rng.uniform(-0.3, 0.5, 4000),
                              rng.uniform(-1e-3, 1e-3, 4000)])
    labels = np.where(np.abs(points[:, 0]) > 0.05, LABELS["upper"], LABELS["skin"]).astype(np.uint8)
    labels[points[:, 1] < 0.0] = LABELS["pants"]
    target = _labelled_target(points, labels)
    samples, distance = target.seen_through_samples("upper", 2000, rng)
    assert len(samples) == 2000
    nearest = target.tree.query(samples * [1, 1, 0])[1]  # the scan point each lies in front of
    assert np.all(labels[nearest] == LABELS["skin"])
    assert samples[:, 2].min() >= 0.01 - 1e-3 and 0.02 < np.median(samples[:, 2]) < 0.04
    gap = np.abs(samples[:, 0]) < 0.02
    assert gap.sum() > 300 and np.all(distance[gap] > 0.03)  # at least the 3 cm to the nearer front
    assert len(target.seen_through_samples("hair", 100, rng)[0]) == 0  # no hair scanned: nothing to say


def test_false_cloth_counts_only_a_shell_where_the_garment_is_known_absent():
    """The hinge counts samples far from the garment (scan distance above 3 t_d) that the field puts inside
    the shell (below 2 t_d), by how deep, averaged over the far samples; raising the field there lowers it."""
    from smplicit_fit.fitting.losses import false_cloth

    threshold = 0.003
    predicted = torch.tensor([0.001, 0.001, 0.010, 0.001], requires_grad=True)
    distance = torch.tensor([0.002, 0.050, 0.050, 0.008])  # near the garment, far (shell), far (no shell), near
    value = false_cloth(predicted, distance, threshold)
    assert abs(float(value) - 1000 * (2 * threshold - 0.001) / 2) < 1e-4
    value.backward()
    assert predicted.grad[1] < 0 and predicted.grad[0] == 0 and predicted.grad[2] == 0 and predicted.grad[3] == 0
    none_far = false_cloth(predicted, torch.full((4,), 0.005), threshold)
    assert float(none_far) == 0.0 and none_far.requires_grad


def test_garment_samples_without_the_seen_ones_are_drawn_alike():
    """A stage without the false-cloth term draws exactly the surface and free-space samples that one with it
    draws: the seen samples come from their own generator."""
    from smplicit_fit.fitting.target import GarmentSamples
    from smplicit_fit.garment_classes import LABELS

    rng = np.random.default_rng(1)
    points = np.column_stack([rng.uniform(-0.2, 0.2, 3000), rng.uniform(0.0, 0.5, 3000),
                              rng.uniform(-1e-3, 1e-3, 3000)])
    labels = np.where(np.abs(points[:, 0]) > 0.05, LABELS["upper"], LABELS["skin"]).astype(np.uint8)
    target = _labelled_target(points, labels)
    first, second = np.random.default_rng(5), np.random.default_rng(5)
    plain = GarmentSamples(target, "upper", first, 1.0)
    with_seen = GarmentSamples(target, "upper", second, 1.0, seen_rng=np.random.default_rng(6))
    assert np.array_equal(plain.surface, with_seen.surface) and np.array_equal(plain.free, with_seen.free)
    # The stage's draws go on alike.
    assert np.array_equal(first.integers(0, 1 << 30, 8), second.integers(0, 1 << 30, 8))
    assert len(plain.seen) == 0 and len(with_seen.seen) == len(with_seen.free)
