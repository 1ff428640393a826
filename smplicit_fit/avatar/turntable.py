"""A turntable of the dressed avatar: frames of it turning once about the vertical axis, and an animated GIF.

The avatar turns (about +Y, canonical frame: metres, y up, facing +z) in front of a fixed camera and light, so
it is lit as on a turntable in a studio. `render.render_turns` draws it so by turning the camera and light the
other way round the unturned meshes, whose ray casting is then built once for all frames. Every frame is framed
by the same bounds: the upright cylinder about the turning axis that holds the avatar at every angle, so it
neither jumps nor changes scale as it turns.
"""
import numpy as np
from PIL import Image

from .. import render

FRAME_MS = 120  # about 8 frames a second; GIF counts time in hundredths of a second, so not 125
GIF_COLOURS = 64  # one palette for all frames: shading needs few colours, and a shared one does not flicker


def _turning_bounds(drawables):
    """(pivot (3,), lo (3,), hi (3,)): the turning axis through the middle of the avatar's footprint, and the
    box around the cylinder about it that holds the avatar at any angle."""
    points = np.concatenate([np.asarray(d.vertices, float).reshape(-1, 3) for d in drawables])
    lo, hi = points.min(0), points.max(0)
    pivot = (lo + hi) / 2.0
    radius = np.hypot(points[:, 0] - pivot[0], points[:, 2] - pivot[2]).max()
    reach = np.array([radius, 0.0, radius])
    return pivot, np.array([pivot[0], lo[1], pivot[2]]) - reach, np.array([pivot[0], hi[1], pivot[2]]) + reach


def _yaw(angle: float) -> np.ndarray:
    """Rotation (3, 3) by `angle` radians about +Y (right-handed: +z turns towards +x)."""
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def turntable_frames(drawables, views: int = 12, height: int = 360) -> list[np.ndarray]:
    """RGB frames (height, W, 3) uint8 of the drawables (`render.Drawable`s, or their `render.Scene`; canonical
    frame) turning once.

    Frame k shows the avatar turned by 2 pi k / views radians about the vertical axis through the middle of
    its footprint, seen from the front (looking along -z); frame 0 is `render.render(..., "front")` up to
    framing. All frames have the same size and bounds."""
    if int(views) != views or views < 1:
        raise ValueError(f"views must be a whole number >= 1, got {views!r}")
    if int(height) != height or height < 16:
        raise ValueError(f"height must be a whole number of pixels >= 16, got {height!r}")
    scene = render.Scene.of(drawables)
    if not scene.drawables:
        raise ValueError("turntable_frames needs at least one drawable with vertices")
    pivot, lo, hi = _turning_bounds(scene.drawables)
    rotations = [_yaw(2.0 * np.pi * k / views) for k in range(int(views))]
    return render.render_turns(scene, rotations, pivot, "front", int(height), bounds=(lo, hi))


def save_turntable(path, drawables, views: int = 12, height: int = 360) -> str:
    """Write `turntable_frames` as an animated GIF at `path`, looping forever, FRAME_MS a frame (about 8 a
    second); returns path.

    The frames share one palette of 64 colours, without dithering, which keeps 12 frames of 360 pixels at
    some tens of KB. (A frame identical to the one before it, as of a figure that looks the same from every
    side, is merged into it by the GIF writer.)"""
    frames = turntable_frames(drawables, views, height)
    palette = Image.fromarray(np.concatenate(frames, axis=0)).quantize(GIF_COLOURS, Image.Quantize.MEDIANCUT)
    images = [Image.fromarray(frame).quantize(palette=palette, dither=Image.Dither.NONE) for frame in frames]
    images[0].save(path, save_all=True, append_images=images[1:], loop=0,
                   duration=FRAME_MS, optimize=True)
    return path
