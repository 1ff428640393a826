import numpy as np
import torch
from scipy.spatial import cKDTree

from smplicit_fit.fitting.losses import CM2, BodyTerms, geman_mcclure, vertex_normals
from smplicit_fit.fitting.state import FitState
from smplicit_fit.fitting.target import ScanTarget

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
    legs = np.concatenate([np.column_stack([np.full(900, x), np.linspace(-0.9, 0.0, 900), np.zeros(900)]) for x in (-0.1, 0.1)])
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
