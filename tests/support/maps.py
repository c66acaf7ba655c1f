"""Realistic robot maps for the map-file tests: buildings drawn in metres (rooms behind doors,
corridors, pillars, a round room), rasterised at any resolution and rotation, with laser noise
(speckles, ragged walls), and written as ROS map_server files (map.yaml and map.pgm, .png).

A map is an int8 occupancy array in the nav_msgs/OccupancyGrid convention: 0 free, 100
occupied, -1 unknown; row i at y = origin_y + i * resolution (row 0 at the origin), column j at
x = origin_x + j * resolution. ``write_map`` writes it as map_saver does: free 254, occupied 0,
unknown 205, the image's first row the map's top row.

Also an even-odd point-in-polygon test (numpy, independent of orthowatch) for many points at
once, used to check polygons cell by cell.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, List, Optional, Sequence, Tuple

import numpy as np

Rect = Tuple[float, float, float, float]  # x0, y0, x1, y1 in metres
Disc = Tuple[float, float, float]  # centre x, y and radius

FREE, OCCUPIED, UNKNOWN = 0, 100, -1
PIXEL = {FREE: 254, OCCUPIED: 0, UNKNOWN: 205}  # map_saver's trinary image values


@dataclass
class Building:
    """Free space (rectangles and discs) minus pillars (rectangles and discs), inside an outer
    rectangle whose other cells are walls; everything outside it is unknown."""

    outer: Rect
    rooms: List[Rect] = field(default_factory=list)
    discs: List[Disc] = field(default_factory=list)
    pillars: List[Rect] = field(default_factory=list)
    round_pillars: List[Disc] = field(default_factory=list)


def office(rooms_x: int = 3, rooms_y: int = 2, room: float = 4.0, wall: float = 0.2,
           door: float = 0.9, corridor: float = 1.8, pillars: bool = True) -> Building:
    """Rooms on both sides of a corridor, each room with a door to the corridor, and square
    pillars in the corridor."""
    b = Building(outer=(0.0, 0.0, 0.0, 0.0))
    width = rooms_x * (room + wall) + wall
    y_corridor = wall + room + wall
    b.rooms.append((wall, y_corridor, width - wall, y_corridor + corridor))  # the corridor
    for side in range(rooms_y):
        y0 = wall if side == 0 else y_corridor + corridor + wall
        for k in range(rooms_x):
            x0 = wall + k * (room + wall)
            b.rooms.append((x0, y0, x0 + room, y0 + room))
            door_x = x0 + room / 2 - door / 2
            if side == 0:  # the door goes through the wall between room and corridor
                b.rooms.append((door_x, y0 + room, door_x + door, y_corridor))
            else:
                b.rooms.append((door_x, y_corridor + corridor, door_x + door, y0))
            if pillars and k < rooms_x - 1:
                px = x0 + room + wall / 2
                b.pillars.append((px - 0.2, y_corridor + 0.7, px + 0.2, y_corridor + 1.1))
    height = y_corridor + corridor + (wall + room if rooms_y > 1 else 0.0) + wall
    b.outer = (0.0, 0.0, width, height)
    return b


def round_room(radius: float = 4.0, wall: float = 0.2, pillar: float = 0.5) -> Building:
    """A round hall with a round pillar in its middle and a square annex through a door."""
    size = 2 * radius + 2 * wall
    c = wall + radius
    b = Building(outer=(0.0, 0.0, size + 3.0, size))
    b.discs.append((c, c, radius))
    b.rooms.append((size, c - 1.2, size + 3.0 - wall, c + 1.2))  # the annex
    b.rooms.append((c + radius - 0.5, c - 0.45, size + 0.01, c + 0.45))  # its door
    b.round_pillars.append((c, c, pillar))
    return b


def office_with_round_hall(radius: float = 3.0, **office_options: Any) -> Building:
    """``office`` with a round hall at the far end of its corridor, through a door: a few
    curved walls among straight ones."""
    b = office(**office_options)
    x0, y0, x1, y1 = b.outer
    corridor = b.rooms[0]
    cy = (corridor[1] + corridor[3]) / 2
    cx = x1 + radius
    b.discs.append((cx, cy, radius))
    b.rooms.append((corridor[2] - 0.01, cy - 0.45, cx, cy + 0.45))  # the door into the hall
    b.outer = (x0, min(y0, cy - radius - 0.2), cx + radius + 0.2, max(y1, cy + radius + 0.2))
    return b


def _in_rects(x: np.ndarray, y: np.ndarray, rects: Sequence[Rect]) -> np.ndarray:
    out = np.zeros(x.shape, dtype=bool)
    for x0, y0, x1, y1 in rects:
        out |= (x >= x0) & (x < x1) & (y >= y0) & (y < y1)
    return out


def _in_discs(x: np.ndarray, y: np.ndarray, discs: Sequence[Disc]) -> np.ndarray:
    out = np.zeros(x.shape, dtype=bool)
    for cx, cy, r in discs:
        out |= (x - cx) ** 2 + (y - cy) ** 2 < r * r
    return out


def rasterise(building: Building, resolution: float, angle: float = 0.0,
              margin: float = 1.0) -> np.ndarray:
    """The building turned by ``angle`` degrees about its outer rectangle's centre, sampled at
    the cell centres of a grid that holds it with ``margin`` metres to spare; row 0 at the
    bottom."""
    x0, y0, x1, y1 = building.outer
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    half = math.hypot(x1 - x0, y1 - y0) / 2 + margin if angle else None
    if half is None:
        gx0, gy0, gx1, gy1 = x0 - margin, y0 - margin, x1 + margin, y1 + margin
    else:
        gx0, gy0, gx1, gy1 = cx - half, cy - half, cx + half, cy + half
    cols = int(math.ceil((gx1 - gx0) / resolution))
    rows = int(math.ceil((gy1 - gy0) / resolution))
    xs = gx0 + (np.arange(cols) + 0.5) * resolution
    ys = gy0 + (np.arange(rows) + 0.5) * resolution
    x, y = np.meshgrid(xs, ys)
    c, s = math.cos(math.radians(-angle)), math.sin(math.radians(-angle))
    bx = cx + c * (x - cx) - s * (y - cy)  # the sample turned back into the building's frame
    by = cy + s * (x - cx) + c * (y - cy)
    grid = np.full(x.shape, UNKNOWN, dtype=np.int8)
    grid[_in_rects(bx, by, [building.outer])] = OCCUPIED
    free = _in_rects(bx, by, building.rooms) | _in_discs(bx, by, building.discs)
    free &= ~_in_rects(bx, by, building.pillars) & ~_in_discs(bx, by, building.round_pillars)
    grid[free] = FREE
    return grid


def laser_noise(grid: np.ndarray, seed: int = 0, speckles: float = 0.002,
                ragged: float = 0.3, unknown: float = 0.001) -> np.ndarray:
    """A scan's noise: occupied speckles in free space (``speckles`` of the free cells),
    ragged walls (each free cell next to a wall becomes occupied with probability ``ragged``
    / 2, each wall cell next to free space free with ``ragged`` / 2), and unknown specks."""
    rng = np.random.default_rng(seed)
    out = grid.copy()
    free = grid == FREE
    wall = grid == OCCUPIED
    near_wall = free & _touches(wall)
    near_free = wall & _touches(free)
    out[near_wall & (rng.random(grid.shape) < ragged / 2)] = OCCUPIED
    out[near_free & (rng.random(grid.shape) < ragged / 2)] = FREE
    out[free & ~near_wall & (rng.random(grid.shape) < speckles)] = OCCUPIED
    out[free & ~near_wall & (rng.random(grid.shape) < unknown)] = UNKNOWN
    return out


def _touches(mask: np.ndarray) -> np.ndarray:
    """Cells with a 4-neighbour in mask."""
    p = np.pad(mask, 1)
    return p[:-2, 1:-1] | p[2:, 1:-1] | p[1:-1, :-2] | p[1:-1, 2:]


def image_of(grid: np.ndarray, negate: bool = False) -> np.ndarray:
    """The uint8 image map_saver writes for a trinary grid (first row = the map's top row)."""
    pixels = np.full(grid.shape, PIXEL[UNKNOWN], dtype=np.uint8)
    pixels[grid == FREE] = PIXEL[FREE]
    pixels[grid == OCCUPIED] = PIXEL[OCCUPIED]
    if negate:
        pixels = 255 - pixels
    return pixels[::-1]


def pgm_bytes(pixels: np.ndarray, maxval: int = 255, ascii: bool = False,
              comment: Optional[str] = None) -> bytes:
    """A PGM file (P5, 16-bit samples when maxval > 255, or P2) of the given samples."""
    h, w = pixels.shape
    header = ("P2" if ascii else "P5") + "\n"
    if comment is not None:
        header += f"# {comment}\n"
    header += f"{w} {h}\n{maxval}\n"
    if ascii:
        body = "\n".join(" ".join(str(int(v)) for v in row) for row in pixels) + "\n"
        return header.encode() + body.encode()
    dtype = ">u2" if maxval > 255 else np.uint8
    return header.encode() + np.ascontiguousarray(pixels, dtype=dtype).tobytes()


def yaml_text(image: str, resolution: float, origin: Sequence[float], negate: int = 0,
              occupied_thresh: float = 0.65, free_thresh: float = 0.196,
              mode: Optional[str] = None) -> str:
    """A map_server YAML file as map_saver writes it."""
    lines = [f"image: {image}", f"resolution: {resolution:.6f}",
             "origin: [" + ", ".join(f"{v:.6f}" for v in origin) + "]",
             f"negate: {negate}", f"occupied_thresh: {occupied_thresh}",
             f"free_thresh: {free_thresh}"]
    if mode is not None:
        lines.append(f"mode: {mode}")
    return "\n".join(lines) + "\n"


def write_map(folder: Path, grid: np.ndarray, resolution: float,
              origin: Sequence[float] = (0.0, 0.0, 0.0), image: str = "pgm",
              negate: bool = False, name: str = "map") -> Path:
    """Writes ``name.yaml`` and its image (``image``: "pgm", "pgm-ascii", "pgm16" or "png")
    into folder; returns the YAML file's path."""
    pixels = image_of(grid, negate)
    if image == "png":
        from PIL import Image

        file = f"{name}.png"
        Image.fromarray(pixels).save(folder / file)  # uint8 (h, w): mode L
    else:
        file = f"{name}.pgm"
        if image == "pgm16":
            data = pgm_bytes(pixels.astype(np.uint32) * 257, maxval=65535)
        else:
            data = pgm_bytes(pixels, ascii=image == "pgm-ascii")
        (folder / file).write_bytes(data)
    yaml = folder / f"{name}.yaml"
    yaml.write_text(yaml_text(file, resolution, origin, negate=int(negate)))
    return yaml


def inside(points: np.ndarray, rings: Sequence[np.ndarray]) -> np.ndarray:
    """Even-odd test of many points against rings (outer ring and holes): a point is inside iff
    a ray to +x crosses the rings' edges an odd number of times. For points on no edge."""
    px, py = points[:, 0][:, None], points[:, 1][:, None]
    count = np.zeros(len(points), dtype=np.int64)
    for ring in rings:
        ring = np.asarray(ring, dtype=np.float64)
        a, b = ring, np.roll(ring, -1, axis=0)
        vertical = a[:, 0] == b[:, 0]
        ax, ay, by = a[vertical, 0][None, :], a[vertical, 1][None, :], b[vertical, 1][None, :]
        lo, hi = np.minimum(ay, by), np.maximum(ay, by)
        count += ((ax > px) & (lo <= py) & (py < hi)).sum(axis=1)
    return count % 2 == 1


def cell_centres(shape: Tuple[int, int], resolution: float,
                 origin: Tuple[float, float]) -> np.ndarray:
    """The centres of a grid's cells, row-major, as an (h * w, 2) array."""
    rows, cols = np.indices(shape)
    return np.column_stack([origin[0] + (cols.ravel() + 0.5) * resolution,
                            origin[1] + (rows.ravel() + 0.5) * resolution])
