"""Terrains for the pybullet framewalker: seeded, reproducible, described by numbers.

A terrain is a height function ``height(x, y)`` (downhill is +Y, the direction
of travel) plus rocks. The function is what the simulator's collision surface
is sampled from *and* what the master uses as ground truth for metrics (a
foot's height above the ground, the body's pitch relative to the terrain), so
the two never disagree by more than the sampling.

The parts compose: a slope profile along Y (sections of different inclination
joined smoothly, so a slope can level onto a bench and drop again, as in the
gravel pit of §4.2); a cross-slope that may swing from side to side along the
path (the ±5° of §4.1); ruts running downhill (the 10–50 cm erosion ruts of
§4.2); seeded roughness; and rocks, fixed (boulders) or loose (the stones lying
on the snow chute of §4.3, which a leg pushes aside). A terrain with no
sections, no ruts and no roughness is a plane and is simulated as one (exact and
cheaper); anything else becomes a heightfield.
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass, field
from functools import cached_property


@dataclass(frozen=True)
class Rock:
    """A box resting on the surface: ``size`` is its edge across and along the path (m), ``height``
    how tall it stands (the edge again when not given: a cube); ``loose`` rocks can be pushed. A tall
    narrow one is a pillar between the feet, a wide cube taller than a leg can lift is a wall."""

    x: float
    y: float
    size: float
    loose: bool = False
    height: float | None = None

    @property
    def tall(self) -> float:
        return self.size if self.height is None else self.height


@dataclass(frozen=True)
class Terrain:
    name: str = "flat"
    slope_deg: float = 0.0             # inclination at the start, downhill towards +Y
    cross_slope_deg: float = 0.0       # about Y; positive: the +X side is higher
    sections: tuple[tuple[float, float], ...] = ()   # (from y, slope in degrees) further down the path
    blend_m: float = 1.5               # length over which one section's slope turns into the next's
    cross_wave: tuple[float, float] = (0.0, 20.0)    # amplitude (deg) and wavelength (m) of a swinging cross-slope
    cross_sections: tuple[tuple[float, float], ...] = ()   # (from y, cross-slope in degrees) further on
    ruts: tuple[float, float, float] = (0.0, 0.0, 0.0)  # depth, width, spacing (m); ruts run downhill
    roughness_m: float = 0.0           # amplitude of seeded bumps about 1 m across
    rocks: tuple[Rock, ...] = ()
    scatter: tuple[int, float, float] = (0, 0.0, 0.0)  # count, smallest and largest edge of seeded boulders
    loose_scatter: bool = False        # whether the seeded rocks are loose
    length_m: float = 60.0             # how far down the path the terrain reaches
    width_m: float = 8.0
    friction: float = 0.9
    seed: int = 0

    # --- geometry --------------------------------------------------------------------
    @property
    def planar(self) -> bool:
        return (not self.sections and not self.cross_sections and not self.cross_wave[0] and not self.ruts[0]
                and not self.roughness_m)

    def slope_at(self, y: float) -> float:
        """The inclination (deg) of the path at ``y``: sections joined by linear blends."""
        return self._blend(self.slope_deg, self.sections, y)

    def _blend(self, slope: float, sections: tuple[tuple[float, float], ...], y: float) -> float:
        for start, value in sections:
            if y <= start - self.blend_m / 2:
                break
            if y >= start + self.blend_m / 2:
                slope = value
            else:
                w = (y - (start - self.blend_m / 2)) / self.blend_m
                slope = slope + (value - slope) * w
                break
        return slope

    def cross_at(self, y: float) -> float:
        amplitude, wavelength = self.cross_wave
        base = self._blend(self.cross_slope_deg, self.cross_sections, y)
        return base + (amplitude * math.sin(2 * math.pi * y / wavelength) if amplitude else 0.0)

    @cached_property
    def _profile(self) -> tuple[float, list[float]]:
        """The centre line's height every 5 cm from 10 m uphill to 10 m past the end."""
        step, start = 0.05, -10.0
        z, heights = 0.0, []
        n = int((self.length_m + 20.0) / step) + 1
        at = 0.0
        # integrate from y = 0 (height 0) both ways
        up = []
        for k in range(int(-start / step)):
            at -= step
            z += step * math.tan(math.radians(self.slope_at(at + step / 2)))
            up.append(z)
        heights = list(reversed(up)) + [0.0]
        z, at = 0.0, 0.0
        while len(heights) < n:
            z -= step * math.tan(math.radians(self.slope_at(at + step / 2)))
            at += step
            heights.append(z)
        return start, heights

    def _drop(self, y: float) -> float:
        """Height of the path's centre line at ``y`` (negative downhill): the slope integrated."""
        if not self.sections:
            return -math.tan(math.radians(self.slope_deg)) * y
        start, heights = self._profile
        f = (y - start) / 0.05
        k = min(max(int(f), 0), len(heights) - 2)
        w = f - k
        return heights[k] + (heights[k + 1] - heights[k]) * w

    def _ruts(self, x: float) -> float:
        depth, width, spacing = self.ruts
        if not depth:
            return 0.0
        offset = (x % spacing) - spacing / 2
        if abs(offset) >= width / 2:
            return 0.0
        return -depth * math.cos(math.pi * offset / width) ** 2

    @cached_property
    def _waves(self) -> list[tuple[float, float, float, float]]:
        rng = random.Random(self.seed * 7919 + 17)
        return [(rng.uniform(0.6, 1.4), rng.uniform(0.6, 1.4), rng.uniform(0, 6.3), rng.uniform(0, 6.3))
                for _ in range(4)]

    def _rough(self, x: float, y: float) -> float:
        if not self.roughness_m:
            return 0.0
        return self.roughness_m / 2 * sum(math.sin(kx * 2 * math.pi * x / 1.2 + px) *
                                          math.sin(ky * 2 * math.pi * y / 1.2 + py)
                                          for kx, ky, px, py in self._waves) / 2

    @cached_property
    def _plane(self) -> tuple[float, float] | None:
        """dz/dx and dz/dy of a planar terrain (None otherwise): its height is one multiply-add."""
        if not self.planar:
            return None
        return math.tan(math.radians(self.cross_slope_deg)), -math.tan(math.radians(self.slope_deg))

    def height(self, x: float, y: float) -> float:
        plane = self._plane
        if plane is not None:
            return plane[0] * x + plane[1] * y
        return (self._drop(y) + math.tan(math.radians(self.cross_at(y))) * x + self._ruts(x) +
                self._rough(x, y))

    def normal(self, x: float, y: float) -> tuple[float, float, float]:
        """The unit normal of the underlying slope at (x, y): its inclination and cross-slope.

        Ruts and roughness are left out on purpose: the normal resolves a foot's
        force into load and lateral parts, and a load cell and strain gauges on a
        vertical leg measure along the leg and across it, not along the local facet.
        """
        plane = self._plane
        if plane is not None:
            dx, dy = plane
        else:
            dx, dy = math.tan(math.radians(self.cross_at(y))), -math.tan(math.radians(self.slope_at(y)))
        n = math.sqrt(dx * dx + dy * dy + 1)
        return (-dx / n, -dy / n, 1 / n)

    def all_rocks(self) -> tuple[Rock, ...]:
        """The explicit rocks and the seeded scatter, in a fixed order."""
        count, smallest, largest = self.scatter
        rng = random.Random(self.seed)
        seeded = []
        for _ in range(count):
            x = rng.uniform(-self.width_m / 2 + 0.5, self.width_m / 2 - 0.5)
            y = rng.uniform(3.0, self.length_m - 2.0)
            seeded.append(Rock(round(x, 3), round(y, 3), round(rng.uniform(smallest, largest), 3),
                               self.loose_scatter))
        return self.rocks + tuple(seeded)

    @cached_property
    def surface(self) -> "Surface":
        """The surface the simulator collides with, for lookups in the sensing loop (``Surface``)."""
        return Surface(self)

    def heightfield(self, resolution: float = 0.1) -> "HeightfieldSamples":
        """The surface sampled on a grid covering the path (with a margin uphill)."""
        x0, x1 = -self.width_m / 2, self.width_m / 2
        y0, y1 = -6.0, self.length_m
        columns_x = int(round((x1 - x0) / resolution)) + 1
        rows_y = int(round((y1 - y0) / resolution)) + 1
        drops = [self._drop(y0 + j * resolution) for j in range(rows_y)]
        data = []
        for j in range(rows_y):
            y = y0 + j * resolution
            tan_cross = math.tan(math.radians(self.cross_at(y)))
            for i in range(columns_x):
                x = x0 + i * resolution
                data.append(drops[j] + tan_cross * x + self._ruts(x) + self._rough(x, y))
        return HeightfieldSamples(x0, y0, resolution, columns_x, rows_y, data)


@dataclass
class HeightfieldSamples:
    x0: float
    y0: float
    resolution: float
    columns: int      # samples along X
    rows: int         # samples along Y
    data: list[float] = field(repr=False)

    @property
    def centre(self) -> tuple[float, float, float]:
        """Where to place the shape: pybullet centres a heightfield between its lowest and highest sample."""
        return (self.x0 + (self.columns - 1) * self.resolution / 2, self.y0 + (self.rows - 1) * self.resolution / 2,
                (min(self.data) + max(self.data)) / 2)


NORMAL_STEP = 0.05   # m along the path between the normals ``Surface`` tabulates


class Surface:
    """Height and normal lookups at the speed the sensing loop needs, from the surface the
    simulator actually collides with.

    A planar terrain is simulated as a plane, so its lookup is the plane's
    equation. Any other terrain is simulated as the heightfield ``Terrain.heightfield``
    samples, so its height here is interpolated in the same samples, on the same
    two triangles per cell that Bullet collides with (a ray cast agrees to a
    micrometre; off the grid, the analytic height). That is where a foot really
    stands, closer than the smooth function it was sampled from (1 cm off on
    the gravel pit), and costs a few multiplications instead of the roughness'
    sum of sines. The normal
    depends only on the distance along the path (inclination and cross-slope,
    see ``Terrain.normal``) and is tabulated every ``NORMAL_STEP``.
    """

    def __init__(self, terrain: Terrain) -> None:
        self.terrain = terrain
        self.plane = terrain._plane
        if self.plane is not None:
            self.flat_normal = terrain.normal(0.0, 0.0)
            return
        field_ = terrain.heightfield()
        self.x0, self.y0, self.resolution = field_.x0, field_.y0, field_.resolution
        self.columns, self.rows, self.data = field_.columns, field_.rows, field_.data
        self.samples = field_
        count = int(round((terrain.length_m - field_.y0) / NORMAL_STEP)) + 1
        self.normals = [terrain.normal(0.0, field_.y0 + k * NORMAL_STEP) for k in range(count)]

    def height(self, x: float, y: float) -> float:
        plane = self.plane
        if plane is not None:
            return plane[0] * x + plane[1] * y
        fx, fy = (x - self.x0) / self.resolution, (y - self.y0) / self.resolution
        i, j = int(fx), int(fy)
        if fx < 0 or fy < 0 or i >= self.columns - 1 or j >= self.rows - 1:
            return self.terrain.height(x, y)
        u, v = fx - i, fy - j
        data, k = self.data, j * self.columns + i
        a, b = data[k], data[k + 1]
        c, d = data[k + self.columns], data[k + self.columns + 1]
        # the two triangles Bullet splits a cell into, across the diagonal from (1, 0) to (0, 1)
        if u + v <= 1.0:
            return a + (b - a) * u + (c - a) * v
        return d + (c - d) * (1.0 - u) + (b - d) * (1.0 - v)

    def normal(self, y: float) -> tuple[float, float, float]:
        if self.plane is not None:
            return self.flat_normal
        k = int(round((y - self.y0) / NORMAL_STEP))
        if 0 <= k < len(self.normals):
            return self.normals[k]
        return self.terrain.normal(0.0, y)
