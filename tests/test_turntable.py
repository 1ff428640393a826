import numpy as np
import pytest
import torch
from PIL import Image

from smplicit_fit import render
from smplicit_fit.avatar.turntable import FRAME_MS, save_turntable, turntable_frames

VIEWS, HEIGHT = 8, 96


@pytest.fixture(scope="module")
def body_drawables(anny_body):
    with torch.no_grad():
        vertices = anny_body.canonical(anny_body.default_shape())[0].numpy()
    return [render.Drawable(vertices, anny_body.faces, color=render.PALETTE["skin"])]


@pytest.fixture(scope="module")
def frames(body_drawables):
    return turntable_frames(body_drawables, VIEWS, HEIGHT)


def silhouette(frame):
    return (frame != 255).any(-1)


def overlap(a, b):
    return (a & b).sum() / (a | b).sum()


def test_the_avatar_turns_in_one_fixed_frame(frames):
    assert len(frames) == VIEWS
    assert {f.shape for f in frames} == {frames[0].shape} and frames[0].shape[0] == HEIGHT
    for a, b in zip(frames, frames[1:] + frames[:1]):
        assert np.abs(a.astype(int) - b).mean() > 5  # every step turns it
    # A quarter turn shows a side: far narrower than the T-posed front.
    width = [silhouette(f).any(0).sum() for f in frames]
    assert width[VIEWS // 4] < 0.5 * width[0]
    # Same framing throughout (one size, above): the head and the feet stay on their rows.
    rows = [np.flatnonzero(silhouette(f).any(1))[[0, -1]] for f in frames]
    assert np.ptp(rows, axis=0).max() <= 2


def test_half_a_turn_mirrors_the_front_silhouette(frames):
    front, back, side = (silhouette(frames[k]) for k in (0, VIEWS // 2, VIEWS // 4))
    assert overlap(front, back[:, ::-1]) > 0.95
    assert overlap(front, side) < 0.5


def test_the_gif_loops_with_one_frame_a_view(body_drawables, tmp_path):
    path = save_turntable(tmp_path / "turntable.gif", body_drawables, VIEWS, HEIGHT)
    with Image.open(path) as gif:
        assert gif.n_frames == VIEWS and gif.info["loop"] == 0 and gif.info["duration"] == FRAME_MS
        assert gif.size == (turntable_frames(body_drawables, 1, HEIGHT)[0].shape[1], HEIGHT)
    assert path.stat().st_size < 100_000


def test_bad_arguments_are_refused(body_drawables):
    with pytest.raises(ValueError, match="views"):
        turntable_frames(body_drawables, 0)
    with pytest.raises(ValueError, match="drawable"):
        turntable_frames([render.Drawable(np.zeros((0, 3)), None)])


def test_a_scene_turns_as_its_drawables_do(body_drawables, frames):
    """Given its render.Scene (Outfit.save draws the preview from the same one), the frames do not change."""
    again = turntable_frames(render.Scene(body_drawables), VIEWS, HEIGHT)
    assert all(np.array_equal(a, b) for a, b in zip(again, frames)) and len(again) == VIEWS
