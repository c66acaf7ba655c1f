"""Reading a file against a size limit, in chunks, so that /dev/zero or a huge file is refused
at the limit instead of filling the memory (issue 23). The CLI's input files and the map files
of read_map use it."""

from __future__ import annotations

from typing import BinaryIO, List, Optional

CHUNK = 1 << 20


def read_limited(f: BinaryIO, limit: int) -> Optional[bytes]:
    """All of f's bytes, or None as soon as they pass `limit` bytes (nothing more is read)."""
    chunks: List[bytes] = []
    size = 0
    while True:
        chunk = f.read(CHUNK)
        if not chunk:
            return b"".join(chunks)
        size += len(chunk)
        if size > limit:
            return None
        chunks.append(chunk)
