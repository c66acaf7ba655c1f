"""Compare the paper's route with the exact optimum (float variant, both visibility models).

Usage, from the repository root: ``python -m tests.solvers.paper_vs_optimum [N] [--seed0 S]``

Polygon i (i = 0..N-1) is ``orthowatch.generate(slabs=1 + i % 8, seed=S + i)``.  For each model
the paper's route ``orthowatch.solve(P, visibility=m, algorithm="paper")`` (bends, exact length
of its points) is compared with ``brute_optimal.optimum(P, m)``.  Printed per model: the histogram of the bend
excess (paper - optimum), how often the paper has equal bends but is longer, and the mean / max
length excess (absolute and relative) in the equal-bend cases, plus a per-slab-count
breakdown.  Every paper route is also checked with brute_coverage.covers; any paper route that
does not cover or has fewer bends than the optimum is listed (that would be a bug somewhere).
"""

from __future__ import annotations

import argparse
import sys
import time
from collections import Counter, defaultdict
from fractions import Fraction

import orthowatch

from tests.oracles.brute_coverage import covers
from tests.oracles.brute_optimal import optimum


def exact_length(points) -> Fraction:
    pts = [(Fraction(float(x)), Fraction(float(y))) for x, y in points]
    return sum((abs(a[0] - b[0]) + abs(a[1] - b[1]) for a, b in zip(pts, pts[1:])), Fraction(0))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("n", nargs="?", type=int, default=500)
    ap.add_argument("--seed0", type=int, default=0)
    args = ap.parse_args(argv)

    problems = []
    for model in ("rect", "axis"):
        bend_hist = Counter()
        by_slabs = defaultdict(lambda: [0, 0, 0, 0])  # n, more bends, equal+longer, equal+same
        longer, same, n_eq = 0, 0, 0
        excess, rel = [], []
        t_opt = 0.0
        for i in range(args.n):
            slabs, seed = 1 + i % 8, args.seed0 + i
            P = orthowatch.generate(slabs=slabs, seed=seed)
            poly = P.tolist()
            paper = orthowatch.solve(P, visibility=model, algorithm="paper")
            plen = exact_length(paper.points)
            if not covers(poly, paper.points.tolist(), model):
                problems.append(f"{model} slabs={slabs} seed={seed}: paper route does not cover")
            t = time.perf_counter()
            ob, olen, _ = optimum(poly, model)
            t_opt += time.perf_counter() - t
            d = paper.bends - ob
            bend_hist[d] += 1
            row = by_slabs[slabs]
            row[0] += 1
            if d < 0:
                problems.append(f"{model} slabs={slabs} seed={seed}: paper {paper.bends} bends "
                                f"< optimum {ob}")
            elif d > 0:
                row[1] += 1
            else:
                n_eq += 1
                e = plen - olen
                if e < 0:
                    problems.append(f"{model} slabs={slabs} seed={seed}: paper length {plen} "
                                    f"< optimum {olen} at equal bends")
                elif e > 0:
                    longer += 1
                    row[2] += 1
                    excess.append(e)
                    rel.append(e / olen if olen else None)
                else:
                    same += 1
                    row[3] += 1
        n = args.n
        print(f"== visibility={model!r}, float variant, {n} polygons "
              f"(slabs 1..8, seeds {args.seed0}..{args.seed0 + n - 1}); "
              f"optimum {1000 * t_opt / n:.1f} ms/polygon")
        print("  paper bends - optimal bends:")
        for d in sorted(bend_hist):
            print(f"    {d:+d}: {bend_hist[d]:5d}  ({100 * bend_hist[d] / n:5.1f}%)")
        print(f"  equal bends: {n_eq}; of these longer: {longer} "
              f"({100 * longer / max(n_eq, 1):.1f}%), equal length: {same}")
        if excess:
            finite = [r for r in rel if r is not None]
            mean = float(sum(excess)) / len(excess)
            print(f"  length excess when equal bends and longer: mean {mean:.3f}, "
                  f"max {float(max(excess)):.3f} (exact {max(excess)})")
            if finite:
                print(f"  relative excess: mean {100 * float(sum(finite)) / len(finite):.1f}%, "
                      f"max {100 * float(max(finite)):.1f}%"
                      + (f"; {len(rel) - len(finite)} cases with optimum length 0"
                         if len(finite) < len(rel) else ""))
            else:
                print("  relative excess: all optima have length 0")
        mean_all = sum(excess, Fraction(0)) / max(n_eq, 1)
        print(f"  mean length excess over all equal-bend cases: {float(mean_all):.3f}")
        print("  by slabs: slabs  n  more-bends  equal-longer  equal-same")
        for k in sorted(by_slabs):
            r = by_slabs[k]
            print(f"            {k:5d} {r[0]:3d} {r[1]:11d} {r[2]:13d} {r[3]:11d}")
    if problems:
        print("PROBLEMS:")
        for p in problems:
            print("  " + p)
        return 1
    print("no problems: every paper route covers, none beats the optimum")
    return 0


if __name__ == "__main__":
    sys.exit(main())
