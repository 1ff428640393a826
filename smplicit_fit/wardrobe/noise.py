"""Seeded value noise (2D and 3D, vectorised numpy): the textures of the wardrobe's people, floors and walls,
in the photo sets and on coloured scans."""
import numpy as np


class ValueNoise:
    """Seeded value noise in 2D and 3D (smoothstep-interpolated random values on a lattice), vectorised numpy.

    The lattice hash is Perlin's permutation chain over a 4096-entry table, so the pattern repeats only
    every 4096 cells along an axis (12 m at 3 mm cells): no repeated texture for feature matching to confuse.
    Each octave index has its own random offset (and, in 3D, rotation), so octaves do not line up and
    different indices give independent fields."""

    TABLE_BITS = 12

    def __init__(self, rng: np.random.Generator, octaves: int = 32):
        size = 1 << self.TABLE_BITS
        self.mask = size - 1
        self.perm = rng.permutation(size).astype(np.int32)
        self.values = rng.random(size, dtype=np.float32)[self.perm]  # value of a lattice point: values[perm[...]]
        q, _ = np.linalg.qr(rng.normal(size=(octaves, 3, 3)))
        self.rotations = q.astype(np.float32)
        self.offsets = rng.uniform(0, 1000, (octaves, 3)).astype(np.float32)

    def hash2(self, ix, iy):
        """Random values in [0, 1) (float32) of 2D lattice points, int32 arrays."""
        m = self.mask
        return self.values[(self.perm[ix & m] + iy) & m]

    def octave3(self, points: np.ndarray, cell: float, index: int) -> np.ndarray:
        """Noise (N,) float32 in [0, 1] at points (N, 3) metres, lattice spacing `cell` metres."""
        p = points @ (self.rotations[index] / np.float32(cell)) + self.offsets[index]
        base = np.floor(p)
        w = p - base
        w = w * w * (3 - 2 * w)
        i = base.astype(np.int32)
        P, V, m = self.perm, self.values, self.mask
        x0, y0, z0 = i[:, 0] & m, i[:, 1], i[:, 2]
        hx = (P[x0], P[(x0 + 1) & m])
        hxy = [P[(h + y0 + dy) & m] for h in hx for dy in (0, 1)]  # (x, y) = 00, 01, 10, 11
        corner = [V[(h + z0 + dz) & m] for h in hxy for dz in (0, 1)]  # xyz = 000, 001, 010, ...
        wx, wy, wz = w[:, 0], w[:, 1], w[:, 2]
        c = [a + (b - a) * wz for a, b in zip(corner[0::2], corner[1::2])]  # 00, 01, 10, 11
        c0 = c[0] + (c[1] - c[0]) * wy
        c1 = c[2] + (c[3] - c[2]) * wy
        return c0 + (c1 - c0) * wx

    def octave2(self, uv: np.ndarray, cell: float, index: int, period: float | None = None) -> np.ndarray:
        """Noise (N,) float32 in [0, 1] at points uv (N, 2) metres of a surface, lattice spacing about `cell`.

        period: metres after which the pattern repeats along u (a cylinder's circumference, for no seam); the
        cell is then adjusted so that a whole number of cells fits in it."""
        scale = np.array([1 / cell, 1 / cell], np.float32)
        cells_u = None
        if period is not None:
            cells_u = max(1, int(round(period / cell)))
            scale[0] = cells_u / period
        p = uv * scale + self.offsets[index, :2] * np.array([0 if period else 1, 1], np.float32)
        base = np.floor(p)
        w = p - base
        w = w * w * (3 - 2 * w)
        i = base.astype(np.int32)
        x0, y0 = i[:, 0], i[:, 1]
        x1 = x0 + 1
        if cells_u is not None:
            x0 = np.remainder(x0, cells_u)
            x1 = np.where(x0 == cells_u - 1, 0, x0 + 1)
        x0 = x0 + int(self.offsets[index, 2])  # a different part of the table per octave
        x1 = x1 + int(self.offsets[index, 2])
        c00, c01 = self.hash2(x0, y0), self.hash2(x0, y0 + 1)
        c10, c11 = self.hash2(x1, y0), self.hash2(x1, y0 + 1)
        wx, wy = w[:, 0], w[:, 1]
        c0 = c00 + (c01 - c00) * wy
        c1 = c10 + (c11 - c10) * wy
        return c0 + (c1 - c0) * wx

    def fbm(self, points: np.ndarray, cells, footprint: np.ndarray, first: int = 0, period=None) -> np.ndarray:
        """Sum of octaves (octave `first + k` at lattice spacing cells[k], metres), zero-mean, about unit standard
        deviation: (N,) float32. points: (N, 3) for 3D noise, (N, 2) surface coordinates for 2D (see `octave2`).

        footprint: (N,) metres a pixel covers at each point; an octave fades out where its cell is under
        three footprints (and is skipped where under one), so that a distant or grazing surface is not aliased."""
        total = np.zeros(len(points), np.float32)
        weight_sum = np.zeros(len(points), np.float32)
        for k, cell in enumerate(cells):
            fade = np.clip(np.float32(0.5 * cell) / footprint - 0.5, 0, 1)
            live = np.flatnonzero(fade > 0)
            if not len(live):
                continue
            fade = fade.astype(np.float32) * np.float32(0.8**k)
            every = len(live) == len(points)
            chosen = points if every else points[live]
            if points.shape[1] == 3:
                values = self.octave3(chosen, cell, first + k)
            else:
                values = self.octave2(chosen, cell, first + k, period)
            if every:
                total += fade * (values - 0.5)
            else:
                total[live] += fade[live] * (values - 0.5)
            weight_sum += fade * fade
        # One octave of smoothstep value noise has a standard deviation of about 0.2.
        return total / (0.2 * np.sqrt(np.maximum(weight_sum, 1e-6)))
