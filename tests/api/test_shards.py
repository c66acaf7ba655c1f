"""scripts/test.sh splits the suite between processes (tests/support/shards.py): every test runs
in exactly one shard, and a module with a module-scoped fixture (a CMake build) in one only."""

from __future__ import annotations

import os
import subprocess
import sys

FILES = ["tests/api/test_cmake_consumer.py", "tests/api/test_svg.py", "tests/api/test_bench.py"]


def _collected(shard: str | None) -> list[str]:
    env = dict(os.environ)
    env.pop("ORTHOWATCH_SHARD", None)
    if shard is not None:
        env["ORTHOWATCH_SHARD"] = shard
    out = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider",
                          "--collect-only", *FILES], env=env, check=True,
                         capture_output=True, text=True).stdout
    return [line for line in out.splitlines() if "::" in line]


def test_every_test_runs_in_exactly_one_shard_and_a_built_fixture_in_one_only():
    everything = _collected(None)
    shards = [_collected(f"{k}/3") for k in range(3)]
    assert sorted(sum(shards, [])) == sorted(everything)  # each once, none lost
    assert all(shards)  # the cards were dealt round
    holding_cmake = [k for k, s in enumerate(shards) if any("test_cmake_consumer" in t for t in s)]
    assert len(holding_cmake) == 1


def test_a_bad_shard_is_a_usage_error():
    proc = subprocess.run([sys.executable, "-m", "pytest", "-q", "--collect-only", FILES[1]],
                          env={**os.environ, "ORTHOWATCH_SHARD": "2/2"}, capture_output=True,
                          text=True)
    assert proc.returncode != 0 and "expected k/n with 0 <= k < n" in proc.stderr
