"""orthowatch.read_map: a ROS map_server map (a YAML file and its image) as an orthogonal
polygon with holes, optionally aligned with its dominant wall direction and simplified.

Reading follows ROS 1's map_server (``map_server/src/image_loader.cpp``, ``main.cpp``) and ROS 2's
nav2_map_server (``nav2_map_server/src/map_io.cpp``) value by value (see :func:`_free_pixels`);
where the two differ, a cell is free only if both call it free. The polygon is built by
:func:`orthowatch.from_occupancy_grid` (``_grid.py``) from the free cells, so its coordinates are
the grid's own. Everything that is not a map orthowatch can read raises InvalidArgumentError
naming the file and the defect (MissingDependencyError when only Pillow is missing); nothing
is guessed or skipped.

Frames. The map frame is the frame of the YAML's ``origin``: the lower-left corner of the image
is at (x, y) and the image is turned by ``yaw`` about it. orthowatch plans in the *planning
frame*, which is the grid's own axes turned by ``GridPolygon.angle`` degrees about
``GridPolygon.pivot`` = (x, y): ``to_map_frame`` maps planning-frame points (the polygon's
vertices, a route's points) into the map frame and ``from_map_frame`` back. With ``align=None``
the planning frame is the grid (angle = the YAML's yaw); ``align="auto"`` adds the dominant wall
direction to the angle and resamples the grid into it.
"""

from __future__ import annotations

import dataclasses
import math
import os
import re
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path
from typing import Any, Dict, List, Literal, Optional, Sequence, Tuple, Union, cast

import numpy as np

from ._errors import InvalidArgumentError
from ._grid import GridPolygon, from_occupancy_grid
from ._errors import MissingDependencyError

__all__ = ["read_map"]

Align = Optional[Literal["auto"]]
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


def _read_bytes(path: Path, what: str) -> bytes:
    try:
        return path.read_bytes()
    except FileNotFoundError:
        raise InvalidArgumentError(f"{what} {str(path)!r} does not exist") from None
    except IsADirectoryError:
        raise InvalidArgumentError(f"{what} {str(path)!r} is a directory, not a file") from None
    except OSError as error:
        raise InvalidArgumentError(f"{what} {str(path)!r} cannot be read: "
                                   f"{error.strerror or error}") from None


def read_map_yaml(path: PathLike) -> MapYaml:
    """Reads and checks a map_server YAML file (the keys ``image``, ``resolution``,
    ``origin``, ``negate``, ``occupied_thresh``, ``free_thresh`` and optionally ``mode``; every
    one of them checked, an unknown or missing key named). The image's path is resolved
    against the YAML file's folder, as both map servers do; it is not opened here."""
    yaml_path = Path(path)
    where = str(yaml_path)
    data = _read_bytes(yaml_path, "map file")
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


# ---------------------------------------------------------------------------------------------
# The image: PGM natively, everything else through Pillow.
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class _Image:
    """Pixels as an (h, w, channels) integer array, first row the image's top row; channels
    are gray, or R, G, B, with alpha last when ``alpha``; values 0..maxval."""

    pixels: np.ndarray
    maxval: int
    alpha: bool


_PGM_MAGIC = (b"P5", b"P2")
_WHITESPACE = b" \t\n\r\x0b\x0c"


def _pgm_header(data: bytes, where: str) -> Tuple[int, int, int, int]:
    """width, height, maxval and the offset just past maxval of a PGM file."""
    values: List[int] = []
    pos = 2
    while len(values) < 3:
        while pos < len(data) and (data[pos] in _WHITESPACE or data[pos] == ord("#")):
            if data[pos] == ord("#"):  # a comment runs to the end of its line
                while pos < len(data) and data[pos] not in b"\r\n":
                    pos += 1
            else:
                pos += 1
        start = pos
        while pos < len(data) and 48 <= data[pos] <= 57:
            pos += 1
        if start == pos:
            found = "the end of the file" if pos >= len(data) else repr(data[pos:pos + 1])
            raise InvalidArgumentError(f"{where}: truncated or malformed PGM header (expected "
                                       f"width, height and maxval, found {found})")
        values.append(int(data[start:pos]))
    width, height, maxval = values
    if width < 1 or height < 1:
        raise InvalidArgumentError(f"{where}: PGM image of {width} x {height} pixels has no "
                                   "pixel")
    if not 1 <= maxval <= 65535:
        raise InvalidArgumentError(f"{where}: PGM maxval {maxval} is not in 1..65535")
    return width, height, maxval, pos


def _pgm_raster(data: bytes, pos: int, shape: Tuple[int, int], maxval: int,
                where: str) -> np.ndarray:
    """P5: after one whitespace byte, height x width samples, 1 byte (maxval < 256) or 2
    big-endian bytes each."""
    if pos >= len(data) or data[pos] not in _WHITESPACE:
        raise InvalidArgumentError(f"{where}: truncated PGM (no pixel data after the header)")
    pos += 1
    dtype = np.dtype(">u2") if maxval > 255 else np.dtype(np.uint8)
    count = shape[0] * shape[1]
    expected = count * dtype.itemsize
    if len(data) - pos < expected:
        raise InvalidArgumentError(f"{where}: truncated PGM: {shape[1]} x {shape[0]} pixels "
                                   f"need {expected} bytes of pixel data, the file has "
                                   f"{len(data) - pos}")
    if data[pos + expected:].strip(_WHITESPACE):
        raise InvalidArgumentError(f"{where}: {len(data) - pos - expected} unexpected bytes "
                                   "after the PGM pixel data")
    return np.frombuffer(data, dtype=dtype, count=count, offset=pos).reshape(shape)


def _pgm_ascii(data: bytes, pos: int, shape: Tuple[int, int], where: str) -> np.ndarray:
    """P2: height x width decimal samples separated by whitespace (comments allowed)."""
    body = re.sub(rb"#[^\r\n]*", b" ", data[pos:])
    tokens = body.split()
    count = shape[0] * shape[1]
    if len(tokens) < count:
        raise InvalidArgumentError(f"{where}: truncated PGM: {shape[1]} x {shape[0]} pixels, "
                                   f"the file has {len(tokens)} samples")
    if len(tokens) > count:
        raise InvalidArgumentError(f"{where}: {len(tokens) - count} unexpected samples after "
                                   "the PGM pixel data")
    bad = next((token for token in tokens if not token.isdigit() or len(token) > 6), None)
    if bad is not None:
        if bad.isdigit():  # more digits than any maxval (65535) has
            raise InvalidArgumentError(f"{where}: PGM sample {int(bad)} exceeds 65535")
        raise InvalidArgumentError(f"{where}: PGM sample {bad.decode(errors='replace')!r} is "
                                   "not a non-negative integer")
    return np.array(tokens, dtype=np.int64).reshape(shape)


def _read_pgm(data: bytes, where: str) -> _Image:
    width, height, maxval, pos = _pgm_header(data, where)
    if data[:2] == b"P5":
        samples = _pgm_raster(data, pos, (height, width), maxval, where)
    else:
        samples = _pgm_ascii(data, pos, (height, width), where)
    if int(samples.max()) > maxval:
        raise InvalidArgumentError(f"{where}: PGM sample {int(samples.max())} exceeds maxval "
                                   f"{maxval}")
    # uint16 holds every sample; the arithmetic is done on a table of the levels (_free_pixels)
    return _Image(samples.astype(np.uint16)[:, :, None], maxval, alpha=False)


def _pillow_missing(where: str, what: str) -> MissingDependencyError:
    return MissingDependencyError(f"{where}: {what}; reading it needs Pillow, which is not "
                                  "installed: pip install orthowatch[maps]")


def _read_with_pillow(path: Path, data: bytes, where: str) -> _Image:
    try:
        from PIL import Image  # the optional extra orthowatch[maps]
    except ImportError:
        kind = ("a PNG image" if data.startswith(b"\x89PNG\r\n\x1a\n")
                else "not a PGM image (P2 or P5)")
        raise _pillow_missing(where, f"the image is {kind}") from None
    try:
        with Image.open(path) as opened:
            opened.load()
            return _pillow_pixels(opened, where)
    except InvalidArgumentError:
        raise
    except Exception as error:  # Pillow raises many types (OSError, SyntaxError, bombs, ...)
        raise InvalidArgumentError(f"{where}: not an image orthowatch can read (neither PGM nor "
                                   f"a format Pillow reads: {error})") from None


def _pillow_pixels(image: Any, where: str) -> _Image:
    """Pillow's modes as channels: gray or RGB, alpha last, the colours of palette images (as
    nav2_map_server, which reads colours; ROS 1's SDL reads palette indices)."""
    mode = image.mode
    if mode == "P":
        image = image.convert("RGBA" if "transparency" in image.info else "RGB")
    elif mode in ("1", "La", "PA", "RGBa", "RGBX", "CMYK", "YCbCr", "LAB", "HSV"):
        target = {"1": "L", "La": "LA", "PA": "RGBA", "RGBa": "RGBA"}.get(mode, "RGB")
        image = image.convert(target)
    mode = image.mode
    pixels = np.asarray(image)
    if mode in ("L", "RGB", "RGBA", "LA"):
        pixels = pixels.astype(np.int64).reshape(pixels.shape[0], pixels.shape[1], -1)
        if mode == "LA":  # gray + alpha is R = G = B = gray + alpha to both servers
            pixels = pixels[:, :, [0, 0, 0, 1]]
        return _Image(pixels, 255, alpha=mode in ("RGBA", "LA"))
    if mode.startswith("I"):  # 16-bit gray ("I;16", or "I" holding 16-bit values)
        pixels = pixels.astype(np.int64)
        if pixels.min() < 0 or pixels.max() > 65535:
            raise InvalidArgumentError(f"{where}: {mode} image values outside 0..65535")
        return _Image(pixels[:, :, None], 65535, alpha=False)
    raise InvalidArgumentError(f"{where}: image mode {mode!r} is not a map image (gray, RGB or "
                               "RGBA expected)")


def _read_image(path: Path) -> _Image:
    where = str(path)
    data = _read_bytes(path, "image file")
    if not data:
        raise InvalidArgumentError(f"image file {where!r} is empty")
    if data[:2] in _PGM_MAGIC:
        return _read_pgm(data, where)
    if path.suffix.lower() == ".pgm":
        raise InvalidArgumentError(f"{where}: not a PGM image (P2 or P5 expected, the file "
                                   f"starts with {data[:8]!r})")
    return _read_with_pillow(path, data, where)


# ---------------------------------------------------------------------------------------------
# Pixels to free cells, as the map servers do it.
# ---------------------------------------------------------------------------------------------

# ROS 1 map_server, image_loader.cpp (loadMapFromFile), the lines that decide:
#   if (mode==TRINARY || !img->format->Amask) avg_channels = n_channels;
#   else avg_channels = n_channels - 1;
#   ...  color_avg = color_sum / (double)avg_channels;
#   if (n_channels == 1) alpha = 1; else alpha = *(p+n_channels-1);
#   if(negate) color_avg = 255 - color_avg;
#   if(mode==RAW){ value = color_avg; ... continue; }
#   occ = (255 - color_avg) / 255.0;
#   if(occ > occ_th) value = +100;
#   else if(occ < free_th) value = 0;
#   else if(mode==TRINARY || alpha < 1.0) value = -1;
#   else { double ratio = (occ - free_th) / (occ_th - free_th); value = 1 + 98 * ratio; }
#   resp->map.data[MAP_IDX(resp->map.info.width,i,resp->map.info.height - j - 1)] = value;
# SDL_image scales a PGM with maxval < 255 by row[i] * 255 / maxval (integers) and refuses
# maxval > 255, so ROS 1 reads 8-bit images only.
#
# nav2_map_server, map_io.cpp (loadMapFromFile), with ImageMagick's 16-bit quanta:
#   channels = {red, green, blue}; if (mode == Trinary && img.matte())
#     channels.push_back(MaxRGB - pixel.alphaQuantum());   // alpha averaged in, trinary only
#   double shade = Magick::ColorGray::scaleQuantumToDouble(sum / channels.size());
#   double occ = (load_parameters.negate ? shade : 1.0 - shade);
#   Trinary: if (occupied_thresh < occ) OCCUPIED; else if (occ < free_thresh) FREE; else UNKNOWN
#   Scale: if (pixel.alphaQuantum() != OpaqueOpacity) UNKNOWN; then as Trinary, in between
#          rint((occ - free_thresh) / (occupied_thresh - free_thresh) * 100.0)
#   Raw: occ_percent = std::round(shade * 255); kept if 0 <= it <= 100, else UNKNOWN
#   msg.data[msg.info.width * (msg.info.height - y - 1) + x] = map_cell;
# Both flip the rows: the image's first row is the map's top row.

_QUANTUM = 65535.0  # ImageMagick Q16 (the build ROS 2 distributions ship)


def _ros1_colour(image: _Image, meta: MapYaml) -> Tuple[np.ndarray, np.ndarray]:
    """ROS 1's color_avg (negated when asked) and alpha of every pixel."""
    pixels = image.pixels.astype(np.int64)
    if image.maxval < 255:  # SDL_image's integer scaling to 8 bits
        pixels = pixels * 255 // image.maxval
    n = pixels.shape[2]
    averaged = n if meta.mode == "trinary" or not image.alpha else n - 1
    color_avg = pixels[:, :, :averaged].sum(axis=2) / float(averaged)
    alpha = np.ones(color_avg.shape) if n == 1 else pixels[:, :, n - 1].astype(np.float64)
    if meta.negate:
        color_avg = 255 - color_avg
    return color_avg, alpha


def _ros1_values(image: _Image, meta: MapYaml) -> np.ndarray:
    """The int8 OccupancyGrid values ROS 1's map_server publishes, in image row order."""
    color_avg, alpha = _ros1_colour(image, meta)
    if meta.mode == "raw":  # unsigned char, then int8: 0..127 kept, 128..255 wrap negative
        raw: np.ndarray = color_avg.astype(np.uint8).astype(np.int8)
        return raw
    occ = (255 - color_avg) / 255.0
    values = np.full(occ.shape, -1, dtype=np.int8)
    if meta.mode == "scale":
        between = (alpha >= 1.0) & ~(occ > meta.occupied_thresh) & ~(occ < meta.free_thresh)
        with np.errstate(divide="ignore", invalid="ignore"):
            ratio = (occ - meta.free_thresh) / (meta.occupied_thresh - meta.free_thresh)
        between &= np.isfinite(ratio)  # 0 / 0 when the thresholds are equal: C++ is undefined
        values[between] = (1 + 98 * ratio[between]).astype(np.int8)
    values[occ < meta.free_thresh] = 0
    values[occ > meta.occupied_thresh] = 100
    return values


def _nav2_shade(image: _Image, meta: MapYaml) -> Tuple[np.ndarray, np.ndarray]:
    """nav2's shade (0 black .. 1 white) and opacity of every pixel."""
    quanta = np.rint(image.pixels * (_QUANTUM / image.maxval))  # 8-bit v -> 257 v exactly
    color = quanta[:, :, :-1] if image.alpha else quanta
    if color.shape[2] == 1:
        color = np.repeat(color, 3, axis=2)  # a gray pixel is R = G = B
    opaque = quanta[:, :, -1] == _QUANTUM if image.alpha else np.ones(color.shape[:2], bool)
    if meta.mode == "trinary" and image.alpha:
        color = np.concatenate([color, quanta[:, :, -1:]], axis=2)
    return (color.sum(axis=2) / color.shape[2]) / _QUANTUM, opaque


def _nav2_values(image: _Image, meta: MapYaml) -> np.ndarray:
    """The int8 OccupancyGrid values nav2_map_server publishes, in image row order."""
    shade, opaque = _nav2_shade(image, meta)
    if meta.mode == "raw":
        percent = np.round(shade * 255)
        raw: np.ndarray = np.where((percent >= 0) & (percent <= 100), percent, -1).astype(np.int8)
        return raw
    occ = shade if meta.negate else 1.0 - shade
    values = np.full(occ.shape, -1, dtype=np.int8)
    if meta.mode == "scale":
        with np.errstate(divide="ignore", invalid="ignore"):
            scaled = np.rint((occ - meta.free_thresh)
                             / (meta.occupied_thresh - meta.free_thresh) * 100.0)
        values = np.where(np.isfinite(scaled), scaled, -1).astype(np.int8)
    values[occ < meta.free_thresh] = 0
    values[meta.occupied_thresh < occ] = 100
    if meta.mode == "scale":
        values[~opaque] = -1
    return values


def _raw_free(values: np.ndarray, meta: MapYaml) -> np.ndarray:
    """mode raw: the pixel is the OccupancyGrid value v; free iff 0 <= v, v / 100 < free."""
    free: np.ndarray = (values >= 0) & (values.astype(np.float64) / 100.0 < meta.free_thresh)
    return free


def _classified(image: _Image, meta: MapYaml) -> np.ndarray:
    """Free pixels, in image row order (see _free_pixels)."""
    if meta.mode == "raw" and meta.negate:
        raise InvalidArgumentError(f"{meta.image}: mode raw with negate 1 is read differently "
                                   "by ROS 1 (negated) and nav2 (not negated); refused")
    if meta.mode == "raw":
        free = _raw_free(_nav2_values(image, meta), meta)
        if image.maxval <= 255:
            free &= _raw_free(_ros1_values(image, meta), meta)
        return free
    # The branch that publishes FREE in both servers: occ < free_thresh (nav2's scale mode
    # also publishes 0 for occ just above it, rounded, and calls a translucent pixel unknown).
    shade, opaque = _nav2_shade(image, meta)
    free = (shade if meta.negate else 1.0 - shade) < meta.free_thresh
    if meta.mode == "scale":
        free &= opaque
    if image.maxval <= 255:
        color_avg, _ = _ros1_colour(image, meta)
        free &= (255 - color_avg) / 255.0 < meta.free_thresh
    return free


def _free_pixels(image: _Image, meta: MapYaml) -> np.ndarray:
    """Free cells in the grid convention (row 0 at the origin, the bottom of the image).

    Trinary and scale: free iff the server takes its FREE branch, occ < free_thresh (and, in
    nav2's scale mode, the pixel is opaque). Raw: the pixel is the OccupancyGrid value v
    itself, free iff 0 <= v and v / 100 < free_thresh. A
    cell is free only if every server that reads the image calls it free (ROS 1 reads 8-bit
    images only; nav2 every depth), so unknown and disputed cells are never free. A gray image
    is classified level by level (maxval + 1 values), then looked up.
    """
    if image.pixels.shape[2] == 1:
        levels = np.arange(image.maxval + 1, dtype=np.int64).reshape(1, -1, 1)
        table = _classified(_Image(levels, image.maxval, alpha=False), meta)[0]
        looked_up: np.ndarray = table[image.pixels[::-1, :, 0]]
        return looked_up
    return _classified(image, meta)[::-1]


def read_free_cells(path: PathLike) -> Tuple[np.ndarray, MapYaml]:
    """The map's free cells as a bool array in the grid convention of
    :func:`orthowatch.from_occupancy_grid` (row i at y = origin_y + i * resolution), and the
    checked YAML contents."""
    meta = read_map_yaml(path)
    return _free_pixels(_read_image(meta.image), meta), meta


# ---------------------------------------------------------------------------------------------
# align="auto": the dominant wall direction, and a conservative resampling into its frame.
# ---------------------------------------------------------------------------------------------

# The wall direction is the angle at which the cell edges between free and not-free cells,
# projected onto the two normals of the direction, pile up most sharply (the projection-profile
# method): a straight wall at that angle projects onto a narrow peak, a curved wall or speckles
# onto a spread that hardly changes with the angle. The profile is binned at half a cell with
# linear weights and smoothed by a Gaussian of one bin, so that its sharpness (the sum of squared
# bins) varies smoothly with the angle and does not depend on where a peak falls in its bin.
_COARSE_STEP, _FINE_STEP = 0.5, 0.05  # degrees
_COARSE_POINTS, _FINE_POINTS = 20_000, 100_000  # edges sampled (every k-th) per search
_BIN = 0.5  # cells
# A direction stands out when its score rises above the median score of all directions by this
# many times the median's own rise above the lowest: straight-walled maps measure 19 to 180,
# a round hall with a small annex 1 to 9 (and is off by up to 28 degrees below 4).
_CONFIDENCE = 4.0
_SMOOTH = np.exp(-0.5 * np.arange(-3, 4, dtype=np.float64) ** 2)
_SMOOTH /= _SMOOTH.sum()
_SAT_SLACK = 1e-9  # cell units: a near-touch counts as an overlap (the safe side)


def _boundary_edges(free: np.ndarray) -> np.ndarray:
    """The midpoints (x, y), in cells, of the cell edges between free and not-free cells."""
    p = np.pad(free, 1)
    rows, cols = np.nonzero(p[1:, 1:-1] != p[:-1, 1:-1])  # below row r, in column c
    horizontal = np.column_stack([cols + 0.5, rows.astype(np.float64)])
    rows, cols = np.nonzero(p[1:-1, 1:] != p[1:-1, :-1])  # left of column c, in row r
    vertical = np.column_stack([cols.astype(np.float64), rows + 0.5])
    points = np.vstack([horizontal, vertical])
    centred: np.ndarray = points - points.mean(axis=0)
    return centred


def _sharpness(offsets: np.ndarray) -> float:
    t = offsets / _BIN
    low = np.floor(t)
    weight = t - low
    index = (low - low.min()).astype(np.int64)
    size = int(index.max()) + 2
    profile = (np.bincount(index, weights=1.0 - weight, minlength=size)
               + np.bincount(index + 1, weights=weight, minlength=size))
    profile = np.convolve(profile, _SMOOTH)
    return float(np.dot(profile, profile))


def _score(points: np.ndarray, degrees: float) -> float:
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    return (_sharpness(-s * points[:, 0] + c * points[:, 1])
            + _sharpness(c * points[:, 0] + s * points[:, 1]))


def _best_angle(points: np.ndarray, angles: np.ndarray, limit: int) -> Tuple[float, np.ndarray]:
    sample = points[::max(1, len(points) // limit)]
    scores = np.array([_score(sample, float(a)) for a in angles])
    return float(angles[int(np.argmax(scores))]), scores


def dominant_angle(free: np.ndarray) -> float:
    """The dominant direction of the walls modulo 90 degrees, in [-45, 45), counter-clockwise
    in the grid convention (rows upwards): the free cells' boundary edges projected onto the
    direction's normals pile up most sharply (see above). A coarse search every 0.5 degrees,
    then a fine one every 0.05 degrees around the best, refined by a parabola through the best
    three scores. 0 when no direction stands out (``_CONFIDENCE``)."""
    points = _boundary_edges(free)
    if len(points) == 0:
        return 0.0
    coarse, scores = _best_angle(points, np.arange(-45.0, 45.0, _COARSE_STEP), _COARSE_POINTS)
    median = float(np.median(scores))
    if scores.max() - median < _CONFIDENCE * (median - scores.min()):
        return 0.0  # no direction stands out: curved walls only, or too few walls
    fine = coarse + np.arange(-1.5 * _COARSE_STEP, 1.5 * _COARSE_STEP + 1e-9, _FINE_STEP)
    best, scores = _best_angle(points, fine, _FINE_POINTS)
    k = int(np.argmax(scores))
    if 0 < k < len(scores) - 1:
        before, top, after = scores[k - 1], scores[k], scores[k + 1]
        curvature = before - 2 * top + after
        if curvature < 0:
            best += 0.5 * (before - after) / curvature * _FINE_STEP
    return (best + 45.0) % 90.0 - 45.0


def _snapped(angle: float, free: np.ndarray) -> float:
    """0 when the walls, turned by the angle, move by less than one cell across the whole free
    space: they are then axis-parallel at the grid's own precision (at most one step per
    wall), and turning would cost the band of a cell that the conservative resampling loses
    along every wall."""
    rows = np.flatnonzero(free.any(axis=1))
    cols = np.flatnonzero(free.any(axis=0))
    extent = math.hypot(rows[-1] - rows[0] + 1, cols[-1] - cols[0] + 1) if rows.size else 0.0
    return 0.0 if extent * math.sin(math.radians(abs(angle))) < 1.0 else angle


def _aligned_cells(free: np.ndarray, angle: float) -> Tuple[np.ndarray, int, int]:
    """The grid turned by ``angle`` degrees about its origin, resampled conservatively.

    Cell (I, J) of the turned grid is the unit square [J, J + 1] x [I, I + 1] of the turned
    frame; in the grid's frame it is that square turned by ``angle``. It is free iff every cell
    of ``free`` whose square meets it (separating-axis test on both squares' axes, touching
    counted as meeting) is free, and cells off the grid are not free: the free region of the
    turned grid lies inside the free region of the map. Returns the cells and the turned
    grid's (row, column) offsets (I0, J0) of its row and column 0.
    """
    c, s = math.cos(math.radians(angle)), math.sin(math.radians(angle))
    rows, cols = np.flatnonzero(free.any(axis=1)), np.flatnonzero(free.any(axis=0))
    corners = np.array([(cols[0], rows[0]), (cols[-1] + 1, rows[0]),
                        (cols[0], rows[-1] + 1), (cols[-1] + 1, rows[-1] + 1)], float)
    turned = corners @ np.array([[c, -s], [s, c]])  # R(-angle) applied to each (u, v)
    j0, j1 = int(math.floor(turned[:, 0].min())), int(math.ceil(turned[:, 0].max()))
    i0, i1 = int(math.floor(turned[:, 1].min())), int(math.ceil(turned[:, 1].max()))
    padded = np.pad(free, 1)  # off the grid = not free
    blocked = np.pad(np.cumsum(np.cumsum(~padded, axis=0, dtype=np.int64), axis=1),
                     ((1, 0), (1, 0)))  # prefix sums of the cells that are not free
    out = np.zeros((i1 - i0) * (j1 - j0), dtype=bool)
    chunk = 1_000_000
    for start in range(0, len(out), chunk):
        flat = np.arange(start, min(start + chunk, len(out)))
        I = (i0 + flat // (j1 - j0)).astype(np.float64)
        J = (j0 + flat % (j1 - j0)).astype(np.float64)
        out[flat] = _turned_cells_free(padded, blocked, I, J, c, s)
    return out.reshape(i1 - i0, j1 - j0), i0, j0


def _interval(base: np.ndarray, offsets: Sequence[float]) -> Tuple[np.ndarray, np.ndarray]:
    return base + min(offsets), base + max(offsets)


def _box_blocked(blocked: np.ndarray, a0: np.ndarray, a1: np.ndarray, b0: np.ndarray,
                 b1: np.ndarray) -> np.ndarray:
    """How many cells in columns a0..a1 and rows b0..b1 (inclusive, grid indices; off the grid
    clipped to the padding) are not free."""
    h, w = blocked.shape[0] - 1, blocked.shape[1] - 1  # the padded grid's size
    lo_a, hi_a = np.clip(a0 + 1, 0, w), np.clip(a1 + 2, 0, w)
    lo_b, hi_b = np.clip(b0 + 1, 0, h), np.clip(b1 + 2, 0, h)
    count: np.ndarray = (blocked[hi_b, hi_a] - blocked[lo_b, hi_a] - blocked[hi_b, lo_a]
                         + blocked[lo_b, lo_a])
    return count


def _turned_cells_free(padded: np.ndarray, blocked: np.ndarray, I: np.ndarray, J: np.ndarray,
                       c: float, s: float) -> np.ndarray:
    """_aligned_cells for the turned cells (I, J) (flat arrays)."""
    # The turned cell's image in pixel units: corner (u, v) = R(angle) (J, I); its bounding
    # box, widened by the slack, spans at most 3 pixels each way (it is at most sqrt 2 wide).
    u_lo, u_hi = _interval(c * J - s * I, (0.0, c, -s, c - s))
    v_lo, v_hi = _interval(s * J + c * I, (0.0, s, c, s + c))
    a0 = np.floor(u_lo - _SAT_SLACK).astype(np.int64)
    b0 = np.floor(v_lo - _SAT_SLACK).astype(np.int64)
    a1 = np.floor(u_hi + _SAT_SLACK).astype(np.int64)
    b1 = np.floor(v_hi + _SAT_SLACK).astype(np.int64)
    # Most cells are decided by their box alone: free if every pixel in it is free, not free
    # if none is; only cells near a wall need the exact test.
    count = _box_blocked(blocked, a0, a1, b0, b1)
    ok: np.ndarray = count == 0
    near = np.flatnonzero(~ok & (count < (a1 - a0 + 1) * (b1 - b0 + 1)))
    if len(near):
        ok[near] = _meets_only_free(padded, I[near], J[near], c, s, u_lo[near], u_hi[near],
                                    v_lo[near], v_hi[near], a0[near], b0[near])
    return ok


def _meets_only_free(padded: np.ndarray, I: np.ndarray, J: np.ndarray, c: float, s: float,
                     u_lo: np.ndarray, u_hi: np.ndarray, v_lo: np.ndarray, v_hi: np.ndarray,
                     a0: np.ndarray, b0: np.ndarray) -> np.ndarray:
    """Does every pixel the turned cell meets hold a free cell? (Separating axes: the
    pixel's and the cell's; touching counts as meeting.)"""
    ok = np.ones(len(I), dtype=bool)
    height, width = padded.shape[0] - 2, padded.shape[1] - 2
    for da in range(3):
        for db in range(3):
            a, b = a0 + da, b0 + db
            meets = (a < u_hi + _SAT_SLACK) & (a + 1 > u_lo - _SAT_SLACK)
            meets &= (b < v_hi + _SAT_SLACK) & (b + 1 > v_lo - _SAT_SLACK)
            # The pixel's square in the turned frame: corner (J', I') = R(-angle) (a, b).
            j_lo, j_hi = _interval(c * a + s * b, (0.0, c, s, c + s))
            i_lo, i_hi = _interval(-s * a + c * b, (0.0, -s, c, c - s))
            meets &= (j_lo < J + 1 + _SAT_SLACK) & (j_hi > J - _SAT_SLACK)
            meets &= (i_lo < I + 1 + _SAT_SLACK) & (i_hi > I - _SAT_SLACK)
            pixel_free = padded[np.clip(b, -1, height) + 1, np.clip(a, -1, width) + 1]
            ok &= ~meets | pixel_free
    return ok


# ---------------------------------------------------------------------------------------------
# simplify=s: remove staircase steps shorter than s, inside the free space.
# ---------------------------------------------------------------------------------------------

# Edges shorter than the step length are cut off with a rectangle of free cells:
#   a step (a turn to the interior, then one away from it, or the reverse): the outer of the
#     two parallel neighbouring edges moves inwards onto the line of the inner one;
#   a tab (two turns to the interior) narrower than s and less than s deep: cut off.
# A cut is made only if its rectangle is free cells that the start does not lie in, none of
# them s or more (Chebyshev, in cells) from every cell outside the unsimplified polygon, and
# removing them keeps the topology of the free cells and of their complement (the simple-set
# test on the rectangle's frame): no piece splits off, no hole opens or closes, no ring comes
# to touch another or itself. Every cut removes cells, so the result is a subset of the
# unsimplified polygon, on the same grid, within s of its boundary, and from_occupancy_grid
# turns it into a valid polygon with the same holes. Rounds of cuts run until none can be made
# (cuts that would change an edge another cut of the round changed wait for the next round,
# when the rings are rebuilt).


@dataclass(frozen=True)
class _Rings:
    """All rings of a polygon at once, in integer grid-line units, interior of P on the left
    (outer ring counter-clockwise, holes clockwise): vertex g, the vertex after it and the one
    before it in its ring; edge g runs from vertex g to vertex ``after[g]``."""

    xy: np.ndarray  # (n, 2) int64
    after: np.ndarray
    before: np.ndarray


def _rings(polygon: GridPolygon, origin: Tuple[float, float], resolution: float) -> _Rings:
    raw = [np.asarray(ring, dtype=np.float64) for ring in [polygon.vertices, *polygon.holes]]
    sizes = np.array([len(ring) for ring in raw])
    first = np.cumsum(sizes) - sizes
    starts = np.repeat(first, sizes)
    local = np.arange(int(sizes.sum())) - starts
    size = np.repeat(sizes, sizes)
    after, before = starts + (local + 1) % size, starts + (local - 1) % size
    xy = np.rint((np.concatenate(raw) - np.asarray(origin)) / resolution).astype(np.int64)
    cross = xy[:, 0] * xy[after, 1] - xy[after, 0] * xy[:, 1]
    twice_area = np.add.reduceat(cross, first)
    wrong = np.flatnonzero((twice_area < 0) == (np.arange(len(raw)) == 0))
    if len(wrong):  # from_occupancy_grid gives these orientations; turn any other round
        order = np.arange(len(xy))
        for k in wrong:
            order[first[k]:first[k] + sizes[k]] = order[first[k]:first[k] + sizes[k]][::-1]
        xy = xy[order]
    return _Rings(xy, after, before)


@dataclass(frozen=True)
class _Cut:
    area: int
    rows: Tuple[int, int]  # cells [r0, r1)
    cols: Tuple[int, int]  # cells [c0, c1)
    edges: Tuple[int, ...]  # the edges it changes (global indices)


def _cuts(rings: _Rings, limit: int) -> List[_Cut]:
    """Every cut that removes one edge shorter than ``limit`` cells (see above), smallest
    first."""
    xy, after, before = rings.xy, rings.after, rings.before
    edge = xy[after] - xy
    length = np.abs(edge).sum(axis=1)
    incoming = edge[before]
    turn = np.sign(incoming[:, 0] * edge[:, 1] - incoming[:, 1] * edge[:, 0])  # + left
    short = length < limit
    turn_end = turn[after]
    # A step whose previous edge is the outer one moves it by the edge: the rectangle spanned
    # by the vertices before and after. The reverse step moves the next edge back by the edge:
    # spanned by the edge's start and the vertex two on. A tab is cut to its shorter side's
    # depth, if that is short too.
    step_back = np.flatnonzero(short & (turn > 0) & (turn_end < 0))
    step_on = np.flatnonzero(short & (turn < 0) & (turn_end > 0))
    depth = np.minimum(length[before], length[after])
    tab = np.flatnonzero(short & (turn > 0) & (turn_end > 0) & (depth < limit))
    inward = -np.sign(incoming[tab])
    groups = [
        (step_back, xy[before[step_back]], xy[after[step_back]],
         [before[before[step_back]], before[step_back], step_back, after[step_back]]),
        (step_on, xy[step_on], xy[after[after[step_on]]],
         [before[step_on], step_on, after[step_on], after[after[step_on]]]),
        (tab, xy[tab], xy[after[tab]] + depth[tab, None] * inward,
         [before[before[tab]], before[tab], tab, after[tab], after[after[tab]]]),
    ]
    cuts = []
    for _, p, q, changed in groups:
        low, high = np.minimum(p, q), np.maximum(p, q)
        area = np.prod(high - low, axis=1)
        for m in range(len(p)):
            cuts.append(_Cut(int(area[m]), (int(low[m, 1]), int(high[m, 1])),
                             (int(low[m, 0]), int(high[m, 0])),
                             tuple(int(e[m]) for e in changed)))
    cuts.sort(key=lambda cut: cut.area)
    return cuts


def _frame(mask: np.ndarray, rows: Tuple[int, int],
           cols: Tuple[int, int]) -> Tuple[np.ndarray, np.ndarray]:
    """The cells around a rectangle of cells (``mask`` is padded by one cell, so the
    rectangle's cell (r, c) is mask[r + 1, c + 1]) in cyclic order: free, and is a corner."""
    (r0, r1), (c0, c1) = rows, cols
    bottom, top, left, right = r0, r1 + 1, c0, c1 + 1  # the frame's rows and columns
    free = np.concatenate([mask[bottom, left:right + 1], mask[bottom + 1:top + 1, right],
                           mask[top, left:right][::-1], mask[top - 1:bottom:-1, left]])
    corner = np.zeros(len(free), dtype=bool)
    width, height = right - left, top - bottom
    corner[[0, width, width + height, 2 * width + height]] = True
    return free, corner


def _keeps_topology(free: np.ndarray, corner: np.ndarray) -> bool:
    """The simple-set test of digital topology (free cells 4-connected, the others
    8-connected), on the rectangle's frame: removing the rectangle keeps every piece of free
    cells and every hole iff some frame cell is not free and the free frame cells that touch the
    rectangle by a side form exactly one run around the frame. (A free corner cell alone touches
    the rectangle only diagonally, and the cells either side of it touch each other diagonally,
    so it neither joins nor splits anything.) A removal that would join two holes, or a hole and
    the outside, diagonally fails the test too: so no ring comes to touch another or itself, and
    no two free cells come to meet only at a corner."""
    blocked = np.flatnonzero(~free)
    if len(blocked) == 0:
        return False  # the rectangle would become a hole
    shift = -int(blocked[0])  # start the walk at a blocked cell: no run wraps around
    free, corner = np.roll(free, shift), np.roll(corner, shift)
    run = np.cumsum(free & ~np.concatenate([[False], free[:-1]]))  # run number of each cell
    return len(np.unique(run[free & ~corner])) == 1


def _protected(start_cell: Optional[Tuple[float, float]], shape: Tuple[int, int]) -> np.ndarray:
    keep = np.zeros(shape, dtype=bool)
    if start_cell is not None:
        u, v = start_cell  # in cell units: every cell whose closed square holds the start
        for r in {math.floor(v), math.ceil(v) - 1}:
            for c in {math.floor(u), math.ceil(u) - 1}:
                if 0 <= r < shape[0] and 0 <= c < shape[1]:
                    keep[r, c] = True
    return keep


def _eroded(cells: np.ndarray, radius: int) -> np.ndarray:
    """The cells whose (2 radius + 1)-square of cells is all in ``cells`` (off the grid is
    not): an erosion by a square, one axis at a time."""
    out = cells
    for axis in (0, 1):
        n = out.shape[axis]
        padded = np.pad(out, [(radius, radius) if a == axis else (0, 0) for a in (0, 1)])
        acc = out.copy()
        for k in range(2 * radius + 1):
            acc &= padded[k:k + n] if axis == 0 else padded[:, k:k + n]
        out = acc
    return out


def _deep_cells(cells: np.ndarray, limit: int) -> np.ndarray:
    """Prefix sums (with a zero row and column first) of the cells at least ``limit`` cells
    from every cell outside (Chebyshev distance): no cut may take one of them."""
    deep = _eroded(cells, limit - 1)
    return np.pad(np.cumsum(np.cumsum(deep, axis=0, dtype=np.int64), axis=1), ((1, 0), (1, 0)))


def _has_deep(prefix: np.ndarray, rows: Tuple[int, int], cols: Tuple[int, int]) -> bool:
    (r0, r1), (c0, c1) = rows, cols
    return bool(prefix[r1, c1] - prefix[r0, c1] - prefix[r1, c0] + prefix[r0, c0] > 0)


def _cut_round(polygon: GridPolygon, mask: np.ndarray, keep: np.ndarray, deep: np.ndarray,
               origin: Tuple[float, float], resolution: float, limit: int) -> int:
    """One round of cuts on the rings of ``polygon`` (the cells of ``mask``, padded by one);
    returns the number of cuts made. ``keep``: cells no cut may take (the start's). Cuts that
    change an edge another cut of this round changed wait for the next round, when the rings
    are rebuilt."""
    rings = _rings(polygon, origin, resolution)
    used = np.zeros(len(rings.xy), dtype=bool)
    height, width = keep.shape
    made = 0
    for cut in _cuts(rings, limit):
        (r0, r1), (c0, c1) = cut.rows, cut.cols
        edges = list(cut.edges)
        if used[edges].any() or not (0 <= r0 < r1 <= height and 0 <= c0 < c1 <= width):
            continue
        inner = mask[r0 + 1:r1 + 1, c0 + 1:c1 + 1]
        if (not inner.all() or keep[r0:r1, c0:c1].any() or _has_deep(deep, cut.rows, cut.cols)
                or not _keeps_topology(*_frame(mask, cut.rows, cut.cols))):
            continue
        inner[...] = False
        used[edges] = True
        made += 1
    return made


def _polygon_cells(polygon: GridPolygon, shape: Tuple[int, int], origin: Tuple[float, float],
                   resolution: float) -> np.ndarray:
    """The cells inside the polygon, exactly (even-odd: a vertical edge from row y0 to y1 at
    grid line x toggles the cells right of it in those rows)."""
    rings = _rings(polygon, origin, resolution)
    a, b = rings.xy, rings.xy[rings.after]
    vertical = (a[:, 0] == b[:, 0])
    x = a[vertical, 0]
    ends = np.concatenate([a[vertical, 1], b[vertical, 1]])
    toggles = np.zeros((shape[0] + 1, shape[1] + 1), dtype=np.uint8)
    np.bitwise_xor.at(toggles, (ends, np.concatenate([x, x])), 1)
    inside = np.bitwise_xor.accumulate(np.bitwise_xor.accumulate(toggles, axis=0), axis=1)
    cells: np.ndarray = inside[:shape[0], :shape[1]] == 1
    return cells


def _simplified(polygon: GridPolygon, shape: Tuple[int, int], origin: Tuple[float, float],
                resolution: float, length: float, start: Optional[Tuple[float, float]],
                max_rounds: int = 64) -> GridPolygon:
    """Cuts rounds of short edges until none is left that can be cut (or a round does not
    lower the vertex count): the polygon with the fewest vertices seen."""
    # An edge of k cells is shorter than s iff k < s / resolution, compared exactly.
    limit = math.ceil(Fraction(length) / Fraction(resolution))
    if limit <= 1:
        return polygon
    cells = _polygon_cells(polygon, shape, origin, resolution)
    deep = _deep_cells(cells, limit)
    mask = np.pad(cells, 1)
    start_cell = None if start is None else ((start[0] - origin[0]) / resolution,
                                             (start[1] - origin[1]) / resolution)
    keep = _protected(start_cell, shape)
    best, best_count = polygon, _vertex_count(polygon)
    for _ in range(max_rounds):
        if _cut_round(best, mask, keep, deep, origin, resolution, limit) == 0:
            break
        candidate = from_occupancy_grid(mask[1:-1, 1:-1], resolution, origin, start=start)
        count = _vertex_count(candidate)
        if count >= best_count:
            break
        best, best_count = candidate, count
    return best


def _vertex_count(polygon: GridPolygon) -> int:
    return len(polygon.vertices) + sum(len(hole) for hole in polygon.holes)


# ---------------------------------------------------------------------------------------------
# read_map
# ---------------------------------------------------------------------------------------------


def _rotate(points: np.ndarray, degrees: float, pivot: Tuple[float, float]) -> np.ndarray:
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    d = np.asarray(points, dtype=np.float64) - pivot
    return np.stack([pivot[0] + c * d[..., 0] - s * d[..., 1],
                     pivot[1] + s * d[..., 0] + c * d[..., 1]], axis=-1)


def _checked_length(simplify: Optional[float]) -> Optional[float]:
    if simplify is None:
        return None
    if isinstance(simplify, bool) or not isinstance(simplify, (int, float, np.integer,
                                                                 np.floating)):
        raise InvalidArgumentError(f"simplify must be a length in metres or None, got "
                                   f"{simplify!r}")
    if not (math.isfinite(float(simplify)) and float(simplify) > 0):
        raise InvalidArgumentError(f"simplify must be a positive length, got {simplify!r}")
    return float(simplify)


def _checked_start(start: Optional[Sequence[float]]) -> Optional[Tuple[float, float]]:
    if start is None:
        return None
    try:
        x, y = (float(v) for v in start)
    except (TypeError, ValueError):
        raise InvalidArgumentError(f"start must be a point (x, y), got {start!r}") from None
    if not (math.isfinite(x) and math.isfinite(y)):
        raise InvalidArgumentError(f"start must be finite, got {start!r}")
    return x, y


def read_map(path: PathLike, *, align: Align = None, simplify: Optional[float] = None,
             start: Optional[Sequence[float]] = None, min_free_area: float = 0.0,
             min_obstacle_area: float = 0.0) -> GridPolygon:
    """A ROS map_server map (YAML file and image) as an exact orthogonal polygon with holes.

    The YAML file's ``image`` (relative to the YAML file's folder) is read: PGM (P5 with 8- or
    16-bit samples, P2) natively, PNG and the other formats through Pillow (``pip install
    orthowatch[maps]``). Each pixel is classified as ROS 1's map_server and nav2_map_server
    classify it (``negate``, ``occupied_thresh``, ``free_thresh``, ``mode``: colours and alpha
    averaged as they do, p = (255 - value) / 255 for ``negate: 0``, occupied if
    p > occupied_thresh, free if p < free_thresh, else unknown); a cell is free only if both
    call it free, and unknown is never free. The image's first row is the top of the map.
    The free cells become a polygon by :func:`orthowatch.from_occupancy_grid`: the piece that
    holds ``start``, else the largest.

    Parameters
    ----------
    path : str or os.PathLike
        The map_server YAML file.
    align : {None, "auto"}
        None (default): plan in the grid's own axes, so that this polygon and
        ``orthowatch solve map.yaml`` agree. ``"auto"``: find the dominant wall direction
        (modulo 90 degrees; within 0.11 degrees on the generated rotated offices, curved walls
        among them) and plan in a grid turned to it, resampled conservatively: a cell of the
        turned grid is free only if every map cell it overlaps is free, so the polygon stays
        inside the free space. When no direction stands out (curved walls only), or the
        walls are axis-parallel to within one cell across the map, the map's own axes are
        kept (``angle`` is then the yaw alone).
    simplify : float, optional
        A length s in metres: staircase steps (and free tabs) shorter than s are cut off the
        rings, inside: the result is a subset of the unsimplified polygon, on the same grid
        lines, every point it loses within s (max norm) of the unsimplified boundary, with the
        same holes, and a valid polygon (a cut that would split the free space or make rings
        touch is not made). ``vertices_before_simplify`` gives the count before. Steps shorter
        than s include the staircase of a slanted wall, so on a rotated map use it with
        ``align="auto"``: alone it cuts the staircase down to steps of at least s.
    start : (float, float), optional
        A point in the map frame (the robot's dock): the piece holding it is kept, and no cut
        of ``simplify`` removes it. ``result.from_map_frame([start])`` is the start to give
        :func:`orthowatch.solve`.
    min_free_area, min_obstacle_area : float
        Free specks and obstacles smaller than these areas (square metres) are dropped, as
        :func:`orthowatch.from_occupancy_grid` does.

    Returns
    -------
    GridPolygon
        The polygon in the planning frame: the grid's axes turned by ``angle`` degrees about
        ``pivot`` (the YAML's origin x, y). ``angle`` is the YAML's yaw, plus the found wall
        direction with ``align="auto"``; ``to_map_frame(points)`` maps a route's points into
        the map frame.

    Raises
    ------
    InvalidArgumentError
        Naming the file and the defect: a missing, empty or unreadable file, a YAML file that
        is not the flat map_server format, an unknown, missing or invalid key (non-positive
        resolution, thresholds outside [0, 1] or free_thresh > occupied_thresh, an unknown
        mode, raw with negate), a missing image, an image that is neither PGM nor readable by
        Pillow, a truncated or malformed PGM, a map with no free cell; a bad option.
    MissingDependencyError
        The image is not a PGM and Pillow is not installed (``pip install orthowatch[maps]``).
    InvalidStartError
        ``start`` lies in no kept free piece (occupied, unknown, off the map, or a dropped
        speck).

    Examples
    --------
    >>> import pathlib, tempfile
    >>> import orthowatch
    >>> folder = pathlib.Path(tempfile.mkdtemp())
    >>> rows = [[0, 0, 0, 0, 0],            # the top row of the image: a wall
    ...         [0, 254, 254, 254, 0],
    ...         [0, 254, 0, 254, 0],        # a pillar in the middle
    ...         [0, 254, 254, 254, 0],
    ...         [0, 0, 0, 0, 0]]
    >>> _ = (folder / "map.pgm").write_bytes(b"P5 5 5 255\\n" + bytes(sum(rows, [])))
    >>> _ = (folder / "map.yaml").write_text(
    ...     "image: map.pgm\\nresolution: 0.5\\norigin: [-1.0, 2.0, 0.0]\\n"
    ...     "negate: 0\\noccupied_thresh: 0.65\\nfree_thresh: 0.196\\n")
    >>> plan = orthowatch.read_map(folder / "map.yaml")
    >>> plan.vertices.tolist()
    [[-0.5, 2.5], [1.0, 2.5], [1.0, 4.0], [-0.5, 4.0]]
    >>> [hole.tolist() for hole in plan.holes]
    [[[0.0, 3.0], [0.0, 3.5], [0.5, 3.5], [0.5, 3.0]]]
    >>> route = orthowatch.solve(plan, start=(-0.5, 2.5))
    >>> orthowatch.verify(plan, route).covers, plan.angle
    (True, 0.0)
    """
    length = _checked_length(simplify)
    if align not in (None, "auto"):
        raise InvalidArgumentError(f"align must be None or 'auto', got {align!r}")
    map_start = _checked_start(start)
    free, meta = read_free_cells(path)
    if not free.any():
        raise InvalidArgumentError(f"{meta.image}: the map has no free cell")
    free, origin, angle = _planning_grid(free, meta, align)
    pivot = (meta.origin[0], meta.origin[1])
    grid_start = None
    if map_start is not None:
        x, y = _rotate(np.array(map_start), -angle, pivot)
        grid_start = (float(x), float(y))
    polygon = from_occupancy_grid(free, meta.resolution, origin, start=grid_start,
                                  min_free_area=min_free_area,
                                  min_obstacle_area=min_obstacle_area)
    before = None
    if length is not None:
        before = _vertex_count(polygon)
        polygon = _simplified(polygon, free.shape, origin, meta.resolution, length, grid_start)
    return dataclasses.replace(polygon, angle=float(angle), pivot=pivot,
                               vertices_before_simplify=before)


def _planning_grid(free: np.ndarray, meta: MapYaml,
                   align: Align) -> Tuple[np.ndarray, Tuple[float, float], float]:
    """The free cells in the planning frame, that grid's origin, and the frame's angle in
    degrees (about the YAML's origin): the map's grid and its yaw, or with align="auto" the
    grid turned to the dominant wall direction."""
    x0, y0, yaw = meta.origin
    angle = math.degrees(yaw)
    if align != "auto":
        return free, (x0, y0), angle
    turn = _snapped(dominant_angle(free), free)
    if turn == 0.0:
        return free, (x0, y0), angle
    turned, i0, j0 = _aligned_cells(free, turn)
    if not turned.any():
        raise InvalidArgumentError(f"{meta.image}: no cell stays free in the grid turned to the "
                                   f"map's wall direction ({turn:.2f} degrees)")
    return turned, (x0 + j0 * meta.resolution, y0 + i0 * meta.resolution), angle + turn
