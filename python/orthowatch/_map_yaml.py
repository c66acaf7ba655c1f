"""The YAML file of a ROS map_server map: a strict reader of its flat format (no PyYAML)."""

from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Dict, List, Literal, Optional, Tuple, Union, cast

import numpy as np

from ._errors import InvalidArgumentError
from ._read_limited import read_limited


MapMode = Literal["trinary", "scale", "raw"]
PathLike = Union[str, "os.PathLike[str]"]

# ---------------------------------------------------------------------------------------------
# The YAML file: a strict reader of the flat map_server format.
# ---------------------------------------------------------------------------------------------

_REQUIRED_KEYS = ("image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh")
_KEYS = _REQUIRED_KEYS + ("mode",)
_MODES = ("trinary", "scale", "raw")

# YAML 1.2 core-schema decimal numbers; .inf and .nan are refused (no map has them).
_NUMBER = re.compile(r"[-+]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][-+]?[0-9]+)?\Z")
_KEY_LINE = re.compile(r"([A-Za-z_][A-Za-z0-9_]*)[ \t]*:(?:[ \t]+(.*)|)\Z")
_ITEM_LINE = re.compile(r"[ ]*-[ \t]+(.*)\Z")
_TRUE, _FALSE = ("true", "True", "TRUE"), ("false", "False", "FALSE")
# A plain (unquoted) scalar may not start with these YAML indicators.
_INDICATORS = "{}&*!|>%@`?,]"


@dataclass(frozen=True)
class _Scalar:
    value: Union[float, bool, str]
    text: str  # the scalar as written (an image named "123" stays "123")
    is_int: bool = False


_Value = Union[_Scalar, List[_Scalar]]


def _yaml_error(where: str, line: int, message: str) -> InvalidArgumentError:
    return InvalidArgumentError(f"{where}, line {line}: {message}")


def _strip_comment(text: str) -> str:
    """The text before a comment: '#' starts one at the line's start or after a blank (YAML)."""
    match = re.search(r"(?:^|[ \t])#", text)
    return (text[:match.start()] if match else text).rstrip(" \t")


def _after_closing(rest: str, where: str, line: int) -> None:
    if _strip_comment(rest):
        raise _yaml_error(where, line, f"unexpected text {rest.strip()!r} after the value")


def _quoted(text: str, where: str, line: int) -> _Scalar:
    quote = text[0]
    if quote == "'":  # single quotes: '' is a quote, nothing else is special
        match = re.match(r"'((?:[^']|'')*)'", text)
        if not match:
            raise _yaml_error(where, line, "unterminated single-quoted string")
        _after_closing(text[match.end():], where, line)
        value = match.group(1).replace("''", "'")
        return _Scalar(value, value)
    end = text.find('"', 1)
    if end < 0:
        raise _yaml_error(where, line, "unterminated double-quoted string")
    value = text[1:end]
    if "\\" in value:
        raise _yaml_error(where, line, "escape sequences in double-quoted strings are not "
                                       "supported")
    _after_closing(text[end + 1:], where, line)
    return _Scalar(value, value)


def _plain(text: str, where: str, line: int) -> _Scalar:
    """An unquoted scalar: a number, a boolean or a string (YAML 1.2 core schema)."""
    if not text:
        raise _yaml_error(where, line, "empty value")
    if text[0] in _INDICATORS or text.startswith(("- ", "-\t")) or text == "-":
        raise _yaml_error(where, line, f"unsupported YAML value {text!r} (the map_server format "
                                       "is flat: numbers, strings and [a, b, c] lists)")
    if re.search(r":(?:[ \t]|$)", text):
        raise _yaml_error(where, line, f"nested mappings are not supported: {text!r}")
    if text in ("~", "null", "Null", "NULL"):
        raise _yaml_error(where, line, "null value")
    if _NUMBER.match(text):
        return _Scalar(float(text), text, is_int=re.fullmatch(r"[-+]?[0-9]+", text) is not None)
    if text in _TRUE or text in _FALSE:
        return _Scalar(text in _TRUE, text)
    if text.lower().lstrip("+-") in (".inf", ".nan"):
        raise _yaml_error(where, line, f"{text!r} is not a finite number")
    return _Scalar(text, text)


def _scalar(text: str, where: str, line: int) -> _Scalar:
    if text[:1] in ("'", '"'):
        return _quoted(text, where, line)
    return _plain(_strip_comment(text), where, line)


def _flow_list(text: str, where: str, line: int) -> List[_Scalar]:
    """[a, b, c] on one line, its items plain or quoted scalars (no nesting)."""
    end = text.find("]")
    if end < 0:
        raise _yaml_error(where, line, "unterminated [ list (lists must fit on one line)")
    inner = text[1:end]
    if "[" in inner or "{" in inner:
        raise _yaml_error(where, line, "nested lists are not supported")
    _after_closing(text[end + 1:], where, line)
    if not inner.strip():
        return []
    items = [item.strip() for item in inner.split(",")]
    if any(not item for item in items):
        raise _yaml_error(where, line, "empty item in a [ list")
    return [_scalar(item, where, line) for item in items]


def _parse_flat_yaml(text: str, where: str) -> Dict[str, Tuple[_Value, int]]:
    """The map_server YAML format: ``key: value`` lines, values numbers, booleans, quoted or
    plain strings, or lists (``[a, b, c]``, or ``- item`` lines after an empty ``key:``);
    comments and blank lines. Anything else (nesting, anchors, multi-line strings, several
    documents, tabs for indentation) is refused, never half-read. Returns key -> (value, line).
    """
    entries: Dict[str, Tuple[_Value, int]] = {}
    open_list: Optional[str] = None  # the key whose "- item" lines are being read
    for number, raw in enumerate(text.splitlines(), start=1):
        content = _strip_comment(raw)
        if not content.strip():
            continue
        item = _ITEM_LINE.match(content)
        if item and open_list is not None:
            values = entries[open_list][0]
            assert isinstance(values, list)
            values.append(_scalar(item.group(1), where, number))
            continue
        if content[0] in " \t":
            raise _yaml_error(where, number, "indented or nested YAML is not supported")
        if content in ("---", "...") or content.startswith(("--- ", "%")):
            raise _yaml_error(where, number, "YAML document markers and directives are not "
                                             "supported")
        match = _KEY_LINE.match(raw.rstrip(" \t\r\n"))
        if not match:
            raise _yaml_error(where, number, f"expected 'key: value', got {raw.strip()!r}")
        key, value_text = match.group(1), (match.group(2) or "").strip()
        if key in entries:
            raise _yaml_error(where, number, f"duplicate key {key!r}")
        open_list = None
        if value_text.startswith("["):
            entries[key] = (_flow_list(value_text, where, number), number)
        elif not _strip_comment(value_text):
            entries[key] = ([], number)  # a block list may follow; empty otherwise
            open_list = key
        else:
            entries[key] = (_scalar(value_text, where, number), number)
    return entries


@dataclass(frozen=True)
class MapYaml:
    """The map_server YAML file's contents, checked (``read_map_yaml``)."""

    image: Path
    resolution: float
    origin: Tuple[float, float, float]
    negate: bool
    occupied_thresh: float
    free_thresh: float
    mode: MapMode = "trinary"


def _number(entries: Dict[str, Tuple[_Value, int]], key: str, where: str) -> float:
    value, line = entries[key]
    if not isinstance(value, _Scalar) or isinstance(value.value, (bool, str)):
        raise _yaml_error(where, line, f"{key} must be a number, got {_shown(value)}")
    assert isinstance(value.value, float)
    if not math.isfinite(value.value):
        raise _yaml_error(where, line, f"{key} must be a finite number, got {value.text}")
    return value.value


def _shown(value: _Value) -> str:
    if isinstance(value, list):
        return "[" + ", ".join(item.text for item in value) + "]"
    if isinstance(value.value, str):
        return f"the string {value.value!r}"
    return value.text


def _image_path(entries: Dict[str, Tuple[_Value, int]], yaml_path: Path, where: str) -> Path:
    value, line = entries["image"]
    if not isinstance(value, _Scalar) or isinstance(value.value, bool):
        raise _yaml_error(where, line, f"image must be a file name, got {_shown(value)}")
    name = value.text
    if not name:
        raise _yaml_error(where, line, "image is empty")
    # As both map servers do: a relative name is relative to the YAML file's folder.
    image = Path(name)
    return image if image.is_absolute() else yaml_path.parent / image


def _negate(entries: Dict[str, Tuple[_Value, int]], where: str) -> bool:
    value, line = entries["negate"]
    if isinstance(value, _Scalar):
        if isinstance(value.value, bool):  # nav2 reads an int, else a bool
            return value.value
        if value.is_int and value.value in (0.0, 1.0):
            return value.value == 1.0
    raise _yaml_error(where, line, f"negate must be 0 or 1, got {_shown(value)}")


def _origin(entries: Dict[str, Tuple[_Value, int]], where: str) -> Tuple[float, float, float]:
    value, line = entries["origin"]
    if (not isinstance(value, list) or len(value) != 3
            or any(isinstance(v.value, (bool, str)) for v in value)):
        raise _yaml_error(where, line, "origin must be a list of 3 numbers [x, y, yaw], got "
                                       f"{_shown(value)}")
    x, y, yaw = (float(v.value) for v in value)
    if not all(map(math.isfinite, (x, y, yaw))):
        raise _yaml_error(where, line, f"origin must be finite, got {_shown(value)}")
    return x, y, yaw


def _thresholds(entries: Dict[str, Tuple[_Value, int]], where: str) -> Tuple[float, float]:
    occupied = _number(entries, "occupied_thresh", where)
    free = _number(entries, "free_thresh", where)
    for key, t in (("occupied_thresh", occupied), ("free_thresh", free)):
        if not 0.0 <= t <= 1.0:
            raise _yaml_error(where, entries[key][1], f"{key} must be in [0, 1], got {t!r}")
    if free > occupied:
        raise _yaml_error(where, entries["free_thresh"][1],
                          f"free_thresh {free!r} is greater than occupied_thresh {occupied!r}")
    return occupied, free


def _mode(entries: Dict[str, Tuple[_Value, int]], where: str) -> MapMode:
    if "mode" not in entries:
        return "trinary"
    value, line = entries["mode"]
    if not isinstance(value, _Scalar) or value.value not in _MODES:
        raise _yaml_error(where, line, f"mode must be one of trinary, scale, raw, got "
                                       f"{_shown(value)}")
    return cast(MapMode, value.value)


# The default size limit of a map's files (read_map's max_bytes): far above any real map (a
# 16-bit 10,000 x 10,000 PGM is 200 MB), and below what /dev/zero would fill.
DEFAULT_MAX_BYTES = 2**30


def _read_limited(path: Path, what: str, limit: int) -> bytes:
    with open(path, "rb") as f:
        data = read_limited(f, limit)
    if data is None:
        raise InvalidArgumentError(
            f"{what} {str(path)!r} is larger than the input limit of {limit:,} bytes "
            "(max_bytes; --max-input-mb on the command line)")
    return data


def _read_bytes(path: Path, what: str, limit: int = DEFAULT_MAX_BYTES) -> bytes:
    if "\0" in str(path):
        raise InvalidArgumentError(f"{what} {str(path)!r} is not a path: it holds a NUL byte")
    try:
        return _read_limited(path, what, limit)
    except MemoryError:
        raise InvalidArgumentError(f"{what} {str(path)!r} cannot be read: out of memory") from None
    except FileNotFoundError:
        raise InvalidArgumentError(f"{what} {str(path)!r} does not exist") from None
    except IsADirectoryError:
        raise InvalidArgumentError(f"{what} {str(path)!r} is a directory, not a file") from None
    except OSError as error:
        raise InvalidArgumentError(f"{what} {str(path)!r} cannot be read: "
                                   f"{error.strerror or error}") from None


def read_map_yaml(path: PathLike, max_bytes: int = DEFAULT_MAX_BYTES) -> MapYaml:
    """Reads and checks a map_server YAML file (the keys ``image``, ``resolution``,
    ``origin``, ``negate``, ``occupied_thresh``, ``free_thresh`` and optionally ``mode``; every
    one of them checked, an unknown or missing key named). The image's path is resolved
    against the YAML file's folder, as both map servers do; it is not opened here."""
    yaml_path = Path(path)
    where = str(yaml_path)
    data = _read_bytes(yaml_path, "map file", max_bytes)
    if not data.strip():
        raise InvalidArgumentError(f"map file {where!r} is empty")
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError:
        raise InvalidArgumentError(f"map file {where!r} is not UTF-8 text (a map_server YAML "
                                   "file was expected)") from None
    entries = _parse_flat_yaml(text, where)
    for key, (_, line) in entries.items():
        if key not in _KEYS:
            raise _yaml_error(where, line, f"unknown key {key!r} (a map_server YAML file has "
                                           f"{', '.join(_KEYS)})")
    for key in _REQUIRED_KEYS:
        if key not in entries:
            raise InvalidArgumentError(f"{where}: missing key {key!r}")
    resolution = _number(entries, "resolution", where)
    if not resolution > 0.0:
        raise _yaml_error(where, entries["resolution"][1],
                          f"resolution must be positive, got {resolution!r}")
    occupied, free = _thresholds(entries, where)
    return MapYaml(image=_image_path(entries, yaml_path, where), resolution=resolution,
                   origin=_origin(entries, where), negate=_negate(entries, where),
                   occupied_thresh=occupied, free_thresh=free, mode=_mode(entries, where))
