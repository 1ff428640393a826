import dataclasses

import numpy as np
import trimesh
from scipy.spatial.transform import Rotation

from smplicit_fit import render


def _scene():
    sphere = trimesh.creation.icosphere(subdivisions=3, radius=0.3)
    box = trimesh.creation.box(extents=(0.2, 0.6, 0.2))
    box.apply_translation([0.5, 0.0, 0.0])
    cloud = np.random.default_rng(0).normal(size=(500, 3)) * 0.05 + [-0.5, 0.2, 0.0]
    return [render.Drawable(sphere.vertices, sphere.faces, color=render.PALETTE["upper"]),
            render.Drawable(box.vertices, box.faces, color=render.PALETTE["pants"]),
            render.Drawable(cloud, None, color=render.PALETTE["scan"])]


def test_views_rendered_together_equal_views_rendered_alone():
    """The joined mesh and its ray casting are built once for several views; the pictures do not change."""
    drawables, views = _scene(), ("front", "side", "back")
    together = render.render_views(drawables, views, 120)
    for view, image in zip(views, together):
        assert np.array_equal(image, render.render(drawables, view, 120))
    bounds = (np.array([-1.0, -1.0, -1.0]), np.array([1.0, 1.0, 1.0]))
    assert np.array_equal(render.render_views(drawables, ("side",), 80, bounds=bounds)[0],
                          render.render(drawables, "side", 80, bounds=bounds))
    assert not np.array_equal(together[0], together[1])


def test_a_rendered_sphere_is_shaded_in_its_colour_on_the_background():
    sphere = trimesh.creation.icosphere(subdivisions=3, radius=0.3)
    image = render.render([render.Drawable(sphere.vertices, sphere.faces, color=(200, 40, 40))], "front", 100)
    assert image.shape[0] == 100 and abs(image.shape[1] - 100) <= 1
    assert tuple(image[0, 0]) == (255, 255, 255)
    centre = image[50, image.shape[1] // 2].astype(int)
    assert centre[0] > 2 * centre[1] and centre[1] == centre[2] and centre[0] > 60  # red, lit


def test_a_scene_draws_as_its_drawables_do():
    drawables = _scene()
    scene = render.Scene(drawables)
    assert np.array_equal(render.render(scene, "side", 90), render.render(drawables, "side", 90))
    assert np.array_equal(render.render_views(scene, ("front",), 90)[0], render.render(drawables, "front", 90))


def test_turning_the_camera_draws_the_turned_drawables():
    """render_turns turns the camera and light the other way round the drawables: the pictures are those of the
    drawables turned, but for a pixel here and there where a ray grazes an edge."""
    drawables, pivot = _scene(), np.array([0.1, 0.0, -0.05])
    bounds = (np.array([-1.0, -0.7, -1.0]), np.array([1.0, 0.7, 1.0]))
    angles = (0.0, 0.7, np.pi / 2, 2.5)
    rotations = [Rotation.from_euler("y", a).as_matrix() for a in angles[:3]] + [
        Rotation.from_euler("xyz", (0.3, angles[3], -0.2)).as_matrix()]
    turned = render.render_turns(drawables, rotations, pivot, "front", 120, bounds=bounds)
    for rotation, image in zip(rotations, turned):
        moved = [dataclasses.replace(d, vertices=(d.vertices - pivot) @ rotation.T + pivot) for d in drawables]
        expected = render.render(moved, "front", 120, bounds=bounds)
        assert image.shape == expected.shape
        assert (image != expected).any(-1).mean() < 0.002
    assert np.array_equal(turned[0], render.render(drawables, "front", 120, bounds=bounds))
    assert not np.array_equal(turned[1], turned[0])
