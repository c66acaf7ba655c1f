"""The benchmark runs and prints a full row per size (a smoke test, not a timing test)."""

from __future__ import annotations

import subprocess
import sys


def test_bench_prints_a_row_per_size():
    out = subprocess.run(
        [sys.executable, "-m", "orthowatch.bench", "--sizes", "1000", "4000", "--repeat", "1"],
        check=True, capture_output=True, text=True,
    ).stdout.splitlines()
    assert out[1].split()[:3] == ["n", "cpp", "ms"]
    rows = [line.split() for line in out[2:]]
    assert [int(r[0]) for r in rows] == [1000, 4000]
    for row in rows:
        assert len(row) == 11
        cpp, python, ref, numpy_sum = (float(v) for v in row[1:5])
        # (cpp and python come from separate runs: on a loaded machine either may be larger)
        assert cpp > 0 and python > 0 and ref > 0 and numpy_sum > 0
        copy, copy_share = float(row[9]), float(row[10])
        assert copy > 0 and 0 <= copy_share <= 100


def test_bench_path_prints_a_row_per_kind_size_and_model():
    out = subprocess.run(
        [sys.executable, "-m", "orthowatch.bench", "--path", "--sizes", "1000", "--repeat", "1"],
        check=True, capture_output=True, text=True,
    ).stdout.splitlines()
    rows = [line.split() for line in out[2:]]
    assert [(r[0], r[1], r[2]) for r in rows] == [
        ("snake", "1000", "rect"), ("snake", "1000", "axis"),
        ("spiral", "1000", "rect"), ("spiral", "1000", "axis")]
    for row in rows:
        assert len(row) == 8 and float(row[4]) > 0 and float(row[6]) > 0 and row[7] in ("x", "y")


def test_bench_optimal_counts_add_up():
    out = subprocess.run(
        [sys.executable, "-m", "orthowatch.bench", "--optimal", "--sizes", "100", "1000",
         "--count", "6"],
        check=True, capture_output=True, text=True,
    ).stdout.splitlines()
    # Five tables of the same columns, each two title lines and a row per size: "rect" without
    # a start, "axis" from the leftmost wall, "axis" without a start (Theorem 7), and both
    # models from a start in neither box (Theorems 9 and 8; only the polygons that have such a
    # start count).
    rect_rows = [line.split() for line in out[2:4]]
    axis_rows = [line.split() for line in out[6:8]]
    float_rows = [line.split() for line in out[10:12]]
    search_rows = [line.split() for line in out[14:16] + out[18:20]]
    assert "visibility=axis" in out[4] and "Theorem 7" in out[8] and len(out) == 20
    assert "Theorem 9" in out[12] and "Theorem 8" in out[16]
    for rows in (rect_rows, axis_rows, float_rows, search_rows):
        assert [int(r[0]) for r in rows] in ([100, 1000], [100, 1000, 100, 1000])
        for row in rows:
            more, of = int(row[1]), int(row[3])
            by = [int(v) for v in row[4].split("/")]
            longer = int(row[5])
            assert (of == 6 or rows is search_rows and 0 < of <= 6)
            assert sum(by) == more and more + longer <= of
            assert float(row[10]) > 0 and float(row[11]) > 0  # optimal ms, ns/vertex
            assert float(row[-1]) > 0  # the optimum's time over one np.sum pass
    assert all(float(row[13]) > 0 for row in rect_rows)  # optimal from the wall, ms


def test_bench_clearance_verifies_every_route():
    out = subprocess.run(
        [sys.executable, "-m", "orthowatch.bench", "--clearance", "--count", "1"],
        check=True, capture_output=True, text=True,
    ).stdout.splitlines()
    rows = [line.split() for line in out[2:]]
    assert len(rows) == 2 * 2 * 2  # holes 0/50, r 0.25/0.45, rect/axis
    for row in rows:
        assert row[-1] == "True"  # the footprint stays inside
        assert (row[-2] == "True") == (row[5] == "0")  # covers iff nothing was reported unseen


def test_bench_verify_prints_the_paper_route_and_a_one_point_route_per_model():
    out = subprocess.run(
        [sys.executable, "-m", "orthowatch.bench", "--verify", "--sizes", "200"],
        check=True, capture_output=True, text=True,
    ).stdout.splitlines()
    rows = [line.split() for line in out[2:]]
    assert [(r[1], r[2] == "1", r[5]) for r in rows] == [
        ("rect", False, "True"), ("rect", True, "False"),
        ("axis", False, "True"), ("axis", True, "False")]
    assert all(float(r[3]) > 0 and float(r[6]) > 0 for r in rows)
