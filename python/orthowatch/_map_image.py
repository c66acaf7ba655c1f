"""The image of a ROS map_server map (PGM natively, the other formats through Pillow) and its
pixels as free cells, classified as ROS 1's map_server and nav2_map_server classify them."""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any, List, Tuple

import numpy as np

from ._errors import InvalidArgumentError, MissingDependencyError
from ._map_yaml import DEFAULT_MAX_BYTES, MapYaml, PathLike, read_map_yaml, _read_bytes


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


def _read_image(path: Path, max_bytes: int = DEFAULT_MAX_BYTES) -> _Image:
    where = str(path)
    data = _read_bytes(path, "image file", max_bytes)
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


def read_free_cells(path: PathLike,
                    max_bytes: int = DEFAULT_MAX_BYTES) -> Tuple[np.ndarray, MapYaml]:
    """The map's free cells as a bool array in the grid convention of
    :func:`orthowatch.from_occupancy_grid` (row i at y = origin_y + i * resolution), and the
    checked YAML contents. Each file is refused past max_bytes."""
    meta = read_map_yaml(path, max_bytes)
    return _free_pixels(_read_image(meta.image, max_bytes), meta), meta
