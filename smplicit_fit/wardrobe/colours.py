"""The colours of a wardrobe person, as a colour scanner records them: for coloured scans (`scans.make_scan`
with `ScanOptions.colour`) and the segmentation's training data.

A `Look` is drawn once per person: a skin tone from the whole range (pale to deep), a hair colour, and per
garment a base colour, a second colour and a pattern (plain, stripes, checks or a blotchy print). Some
garments are drawn close to the skin tone (a beige top on light skin, a brown one on deep skin), so that
colour alone never tells cloth from skin. `vertex_colours` paints a labelled surface: the pattern at each
point (world frame, metres), shading baked in from one light and an ambient term, the scanner's exposure,
white balance and per-vertex noise.
"""
import colorsys
from dataclasses import dataclass

import numpy as np

from ..garment_classes import IGNORE_LABEL, LABELS
from .noise import ValueNoise

# sRGB skin tones from pale to deep; a person's tone is drawn between two neighbours.
SKIN_TONES = np.array([(247, 222, 205), (236, 196, 170), (214, 165, 128), (180, 126, 90), (132, 86, 58),
                       (92, 60, 42), (62, 42, 32)], np.float32) / 255
HAIR_COLOURS = np.array([(28, 24, 22), (58, 40, 30), (96, 66, 44), (168, 132, 86), (206, 178, 128),
                         (136, 66, 38), (150, 148, 146)], np.float32) / 255
PATTERNS = ("plain", "stripes", "checks", "print")
PATTERN_ODDS = (0.45, 0.25, 0.1, 0.2)
SKIN_LIKE_ODDS = 0.15  # share of garments whose base colour is drawn close to the skin tone
SUPPORT_COLOUR = np.array((0.55, 0.55, 0.52), np.float32)  # a pedestal or floor patch


@dataclass
class Paint:
    """One surface's colours: base and second (3,) sRGB in [0, 1], pattern name, period (metres) and the unit
    direction (3,) across which stripes alternate."""

    base: np.ndarray
    second: np.ndarray
    pattern: str
    period: float
    direction: np.ndarray


@dataclass
class Look:
    """A person's colours: a Paint per label (LABELS), the light, the scanner's exposure and noise."""

    paints: dict
    light: np.ndarray  # (3,) unit, towards the light, world frame
    ambient: float  # share of the light that does not depend on the normal (a booth's lights are diffuse)
    gain: np.ndarray  # (3,) exposure times white balance
    noise: float  # per-vertex colour noise, standard deviation in [0, 1] units
    texture: ValueNoise


def skin_tone(rng: np.random.Generator) -> np.ndarray:
    """A skin tone (3,) from the whole range, pale to deep, evenly over SKIN_TONES."""
    t = rng.uniform(0, len(SKIN_TONES) - 1)
    k = min(int(t), len(SKIN_TONES) - 2)
    tone = SKIN_TONES[k] + (t - k) * (SKIN_TONES[k + 1] - SKIN_TONES[k])
    return _jitter(tone, rng, 0.015, 0.1, 0.06)


def _jitter(rgb, rng, hue, saturation, value) -> np.ndarray:
    h, s, v = colorsys.rgb_to_hsv(*np.clip(rgb, 0, 1))
    h = (h + rng.uniform(-hue, hue)) % 1.0
    s = float(np.clip(s * (1 + rng.uniform(-saturation, saturation)), 0, 1))
    v = float(np.clip(v * (1 + rng.uniform(-value, value)), 0.03, 1))
    return np.array(colorsys.hsv_to_rgb(h, s, v), np.float32)


def _garment_colour(rng, skin) -> np.ndarray:
    if rng.random() < SKIN_LIKE_ODDS:
        return _jitter(skin, rng, 0.03, 0.25, 0.15)
    if rng.random() < 0.25:  # black, white and greys
        return np.full(3, rng.uniform(0.06, 0.92), np.float32)
    return np.array(colorsys.hsv_to_rgb(rng.random(), rng.uniform(0.15, 0.9), rng.uniform(0.15, 0.95)), np.float32)


def _garment_paint(rng, skin, cls: str) -> Paint:
    base = _garment_colour(rng, skin)
    if cls == "shoes" and rng.random() < 0.6:  # most shoes are dark, white or grey
        base = np.full(3, rng.choice([rng.uniform(0.05, 0.25), rng.uniform(0.75, 0.95)]), np.float32)
    pattern = "plain" if cls == "shoes" else str(rng.choice(PATTERNS, p=PATTERN_ODDS))
    second = _garment_colour(rng, skin) if rng.random() < 0.6 else np.clip(base * rng.uniform(0.5, 1.5), 0, 1)
    direction = np.array([0.0, 1.0, 0.0]) if rng.random() < 0.7 else np.array([1.0, 0.0, 0.0])
    return Paint(base, second.astype(np.float32), pattern, float(rng.uniform(0.01, 0.08)), direction)


def draw_look(rng: np.random.Generator) -> Look:
    """A person's colours, lighting and scanner, all drawn from `rng`."""
    skin = skin_tone(rng)
    hair = _jitter(HAIR_COLOURS[rng.integers(len(HAIR_COLOURS))], rng, 0.02, 0.2, 0.15)
    paints = {"skin": Paint(skin, skin * np.float32(0.9), "print", 0.04, np.array([0.0, 1.0, 0.0])),
              "hair": Paint(hair, hair * np.float32(0.75), "print", 0.01, np.array([0.0, 1.0, 0.0]))}
    for cls in ("upper", "pants", "skirt", "shoes"):
        paints[cls] = _garment_paint(rng, skin, cls)
    light = np.array([rng.normal(0, 0.5), 1.0, rng.normal(0.6, 0.5)])
    gain = rng.uniform(0.85, 1.15) * (1 + rng.uniform(-0.05, 0.05, 3))
    return Look(paints, light / np.linalg.norm(light), float(rng.uniform(0.45, 0.8)), gain.astype(np.float32),
                float(rng.uniform(0.005, 0.03)), ValueNoise(rng, octaves=8))


def _pattern_share(look: Look, paint: Paint, points: np.ndarray, index: int) -> np.ndarray:
    """How much of the second colour (N,) in [0, 1] each point (N, 3) shows."""
    if paint.pattern == "plain":
        return np.zeros(len(points), np.float32)
    phase = points @ paint.direction / paint.period
    if paint.pattern == "stripes":
        return (np.sin(2 * np.pi * phase) > 0).astype(np.float32)
    if paint.pattern == "checks":
        across = points[:, [2, 0, 1]] @ paint.direction / paint.period
        return ((np.floor(phase) + np.floor(across)) % 2).astype(np.float32)
    blotches = look.texture.octave3(points.astype(np.float32), paint.period, index)
    return np.clip((blotches - 0.5) * 4 + 0.5, 0, 1).astype(np.float32)


def vertex_colours(look: Look, vertices: np.ndarray, normals: np.ndarray, labels: np.ndarray,
                   rng: np.random.Generator) -> np.ndarray:
    """Colours (N, 3) uint8 of a labelled surface: vertices (N, 3) and unit normals (N, 3) in the world frame
    (metres, y up), labels (N,) as LABELS (IGNORE_LABEL: a support, grey)."""
    albedo = np.tile(SUPPORT_COLOUR, (len(vertices), 1))
    for name, label in LABELS.items():
        chosen = labels == label
        if not chosen.any():
            continue
        paint = look.paints[name]
        share = _pattern_share(look, paint, vertices[chosen], label)[:, None]
        albedo[chosen] = paint.base + share * (paint.second - paint.base)
    shade = look.ambient + (1 - look.ambient) * np.clip(normals @ look.light, 0, 1)
    colour = albedo * shade[:, None] * look.gain + rng.normal(0, look.noise, albedo.shape)
    colour[labels == IGNORE_LABEL] = SUPPORT_COLOUR
    return np.clip(np.round(255 * colour), 0, 255).astype(np.uint8)
