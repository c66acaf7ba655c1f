"""Draws docs/images/floorplan-route.png, the README's picture: the bundled floor plan
(examples/floorplan.json) with the optimal route under each visibility model.

Needs matplotlib (not a dependency of orthowatch): ``pip install matplotlib``, then
``python scripts/draw_readme_picture.py``.
"""

from __future__ import annotations

import json
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import orthowatch  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parent.parent
PLAN = json.loads((ROOT / "examples" / "floorplan.json").read_text())
CASES = [("rect", None), ("axis", (15, -6))]


def draw(ax, visibility, start):
    route = orthowatch.solve(PLAN, visibility=visibility, start=start)
    xs, ys = zip(*(PLAN["vertices"] + PLAN["vertices"][:1]))
    ax.fill(xs, ys, color="#e8eef4", edgecolor="#34495e", linewidth=1.5)
    rx, ry = route.points[:, 0], route.points[:, 1]
    ax.plot(rx, ry, color="#c0392b", linewidth=3, solid_capstyle="round")
    ax.plot(rx[0], ry[0], "o", color="#c0392b", markersize=7)
    where = "no start" if start is None else f"start {start}"
    ax.set_title(f'visibility="{visibility}", {where}: {route.bends} bends, '
                 f"length {route.length:g}", fontsize=10)
    ax.set_aspect("equal")
    ax.axis("off")


def main():
    fig, axes = plt.subplots(1, 2, figsize=(11, 3.4))
    for ax, (visibility, start) in zip(axes, CASES):
        draw(ax, visibility, start)
    fig.suptitle("examples/floorplan.json and its optimal patrol routes (orthowatch.solve)",
                 fontsize=11)
    fig.tight_layout()
    out = ROOT / "docs" / "images" / "floorplan-route.png"
    fig.savefig(out, dpi=110)
    print(out)


if __name__ == "__main__":
    main()
