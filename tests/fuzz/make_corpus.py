# SPDX-License-Identifier: MIT
"""Writes the seed corpus of the fuzz target (tests/fuzz/corpus/seed-*) in the byte layout of
tests/fuzz/README.md: small orthogonal polygons, with and without holes, under every model,
algorithm, frame and start kind, some with a clearance; a few with raw doubles or free vertices;
and occupancy grids. libFuzzer's finds are added beside them (tests/fuzz/corpus/found-*).

    python tests/fuzz/make_corpus.py        # rewrites the seeds; the finds stay
"""

from __future__ import annotations

import hashlib
import struct
from pathlib import Path

import orthowatch

CORPUS = Path(__file__).with_name("corpus")

U = [(0, 0), (3, 0), (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)]
COMB = [(0, 0), (7, 0), (7, 3), (6, 3), (6, 1), (5, 1), (5, 3), (4, 3), (4, 1), (3, 1),
        (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)]
Z = [(0, 0), (4, 0), (4, 2), (6, 2), (6, 4), (2, 4), (2, 2), (0, 2)]
SQUARE = [(0, 0), (6, 0), (6, 6), (0, 6)]
PILLAR = [(2, 2), (4, 2), (4, 4), (2, 4)]


def alternating(ring: list[tuple[float, float]]) -> tuple[list[float], list[float]]:
    """The ring as m x values and m y values: vertex 2k = (x_k, y_k), 2k+1 = (x_{k+1}, y_k)."""
    if ring[0][1] != ring[1][1]:  # make the first edge horizontal
        ring = ring[1:] + ring[:1]
    m = len(ring) // 2
    xs = [ring[2 * k][0] for k in range(m)]
    ys = [ring[2 * k][1] for k in range(m)]
    assert all(ring[2 * k + 1] == (xs[(k + 1) % m], ys[k]) for k in range(m)), ring
    return xs, ys


def small(v: float, scale: int) -> bytes:
    q = v * scale
    assert q == int(q) and -128 <= q <= 127, v
    return struct.pack("b", int(q))


def encode(rings, *, options: int, scale_bits: int = 0, start=None, clearance: int = 0,
           route=(), raw: bool = False) -> bytes:
    a = options | (0x08 if start is not None else 0) | (0x80 if raw else 0)
    a |= 0x40 if clearance else 0
    b = (len(rings) - 1) | (scale_bits << 2)
    scale = 1 << scale_bits
    coord = (lambda v: struct.pack("<d", v)) if raw else (lambda v: small(v, scale))
    out = bytearray([a, b])
    for ring in rings:
        xs, ys = alternating(ring)
        out.append(len(xs) - 1)
        out += b"".join(coord(v) for v in xs + ys)
    if start is not None:
        out += coord(start[0]) + coord(start[1])
    if clearance:
        out.append(clearance)
    out.append(len(route))
    if route:
        out += coord(route[0][0]) + coord(route[0][1])
        for i, p in enumerate(route[1:], start=1):
            out += coord(p[0] if i % 2 else p[1])
    return bytes(out)


def grid(height: int, width: int, cells: list[int]) -> bytes:
    out = bytearray([0, 0x20, height - 1, width - 1])
    for i in range(0, len(cells), 8):
        out.append(sum(bit << j for j, bit in enumerate(cells[i:i + 8])))
    return bytes(out)


def polygons():
    yield [U], (1, 1), [(1, 1), (2, 1)]
    yield [COMB], (1, 1), [(1, 1), (0, 1), (7, 1)]
    yield [Z], (1, 1), [(1, 1), (5, 1), (5, 3)]
    yield [SQUARE, PILLAR], (1, 1), [(1, 1), (5, 1), (5, 5), (1, 5), (1, 1)]
    for seed in range(6):
        ring = [tuple(map(int, v)) for v in orthowatch.generate(slabs=4 + seed, seed=seed)]
        yield [ring], ring[0], []


def seeds():
    for rings, start, route in polygons():
        # Every model, algorithm and start kind in the automatic frame, then frames x and y.
        for options in list(range(16)) + [0x12, 0x22, 0x16, 0x2E]:
            if options & 0x08:  # the start bit
                yield encode(rings, options=options & ~0x08, start=start, route=route)
            else:
                yield encode(rings, options=options, route=route)
        for clearance in (4, 8):  # r = 1/4 and 1/2, at scale 2
            doubled = [[(2 * x, 2 * y) for x, y in ring] for ring in rings]
            yield encode(doubled, options=0, scale_bits=1, clearance=clearance)
        yield encode(rings, options=1, raw=True, route=route)
    yield encode([[(0, 0), (1e300, 0), (1e300, 1e300), (0, 1e300)]], options=0, raw=True)
    yield encode([[(0.5, 0), (3.25, 0), (3.25, 2.75), (0.5, 2.75)]], options=2, scale_bits=2)
    yield bytes([0, 0x10, 1, 0, 0, 4, 0, 4, 4, 0, 4, 0, 4, 1, 1])  # a free-vertex ring
    yield grid(4, 4, [1] * 16)
    yield grid(3, 3, [1, 0, 1, 0, 1, 0, 1, 0, 1])  # corner contacts
    yield grid(5, 6, [1] * 6 + [1, 0, 0, 1, 1, 1] + [1, 0, 0, 1, 0, 1] + [1] * 12)


def main() -> None:
    CORPUS.mkdir(exist_ok=True)
    for old in CORPUS.glob("seed-*"):
        old.unlink()
    written = 0
    for data in seeds():
        name = "seed-" + hashlib.sha1(data).hexdigest()[:16]
        (CORPUS / name).write_bytes(data)
        written += 1
    print(f"{written} seeds in {CORPUS}")


if __name__ == "__main__":
    main()
