"""orthowatch.read_map: ROS map_server maps (YAML + PGM/PNG) to polygons (issue 22, deliverable 2).

The YAML reader and every image form; negate, thresholds, modes and alpha value by value
against a hand-written transliteration of both map servers' C++; the row flip; every hostile
map; align="auto" on rotated buildings (angle, and the aligned polygon inside the free space,
sampled in the map frame); simplify (a subset on the grid, exactly, by an independent even-odd
test at every cell centre; fewer vertices; within s of the boundary); a route on a read map.
"""

from __future__ import annotations

import math
import sys

import numpy as np
import pytest
from PIL import Image  # the maps extra: installed for the tests, never skipped

import orthowatch
from orthowatch import _map_align, _map_image, _map_yaml
from tests.support import maps

RES = 0.1
ORIGIN = (-2.0, -3.0, 0.0)
MAP_YAML = "image: map.pgm\nresolution: 0.1\norigin: [-2.0, -3.0, 0.0]\nnegate: 0\n" \
           "occupied_thresh: 0.65\nfree_thresh: 0.196\n"


def _room_grid(rows=6, cols=8):
    """Walls all round a free room, with one pillar cell (OccupancyGrid rows, bottom first)."""
    grid = np.full((rows, cols), maps.OCCUPIED, dtype=np.int8)
    grid[1:-1, 1:-1] = maps.FREE
    grid[2, 3] = maps.OCCUPIED
    return grid


def _write(folder, yaml_text, image_bytes=None, image_name="map.pgm"):
    if image_bytes is not None:
        (folder / image_name).write_bytes(image_bytes)
    path = folder / "map.yaml"
    path.write_text(yaml_text)
    return path


def _room_pgm():
    return maps.pgm_bytes(maps.image_of(_room_grid()))


def _vertex_count(plan):
    return len(plan.vertices) + sum(len(h) for h in plan.holes)


def _cells_inside(plan, shape):
    """Which cells of the polygon's grid lie inside it: the even-odd test at the cell centres."""
    centres = maps.cell_centres(shape, plan.resolution, plan.origin)
    return maps.inside(centres, [plan.vertices, *plan.holes]).reshape(shape)


def _grid_shape(plan, *others):
    top = max(float(np.max(p.vertices, axis=0)[1]) for p in (plan, *others))
    right = max(float(np.max(p.vertices, axis=0)[0]) for p in (plan, *others))
    return (int(round((top - plan.origin[1]) / plan.resolution)) + 1,
            int(round((right - plan.origin[0]) / plan.resolution)) + 1)


# --- the YAML file --------------------------------------------------------------------------

YAML_FORMS = {
    "map_saver": MAP_YAML,
    "block list and comments": "# written by hand\nimage: map.pgm  # the picture\n"
                               "resolution: 1e-1\norigin:\n  - -2\n  - -3.0\n  - 0\n"
                               "negate: false\noccupied_thresh: 0.65\nfree_thresh: .196\n"
                               "mode: trinary\n",
    "quoted, CRLF, BOM": "\ufeffimage: \"map.pgm\"\r\nresolution: 0.1\r\norigin: [ -2.0 ,"
                         " -3.0, 0.0 ]\r\nnegate: 0\r\noccupied_thresh: '0.65'\r\n"
                         "free_thresh: 0.196\r\n",
}


@pytest.mark.parametrize("form", sorted(YAML_FORMS))
def test_yaml_forms(tmp_path, form):
    text = YAML_FORMS[form]
    path = tmp_path / "map.yaml"
    if form == "quoted, CRLF, BOM":  # a quoted number is a string, and refused
        path.write_bytes(text.encode("utf-8"))
        with pytest.raises(orthowatch.InvalidArgumentError,
                           match=r"line 5: occupied_thresh must be a number, got the string"):
            _map_yaml.read_map_yaml(path)
        text = text.replace("'0.65'", "0.65")
    path.write_bytes(text.encode("utf-8"))
    meta = _map_yaml.read_map_yaml(path)
    assert meta == _map_yaml.MapYaml(image=tmp_path / "map.pgm", resolution=0.1,
                                      origin=(-2.0, -3.0, 0.0), negate=False,
                                      occupied_thresh=0.65, free_thresh=0.196, mode="trinary")


def test_yaml_values(tmp_path):
    (tmp_path / "sub").mkdir()
    text = ("image: 'sub/my map.pgm'\nresolution: 2\norigin: [1, 2, 0.5]\nnegate: 1\n"
            "occupied_thresh: 1\nfree_thresh: 0\nmode: scale\n")
    meta = _map_yaml.read_map_yaml(_write(tmp_path, text))
    assert meta.image == tmp_path / "sub" / "my map.pgm" and meta.resolution == 2.0
    assert meta.origin == (1.0, 2.0, 0.5) and meta.negate is True and meta.mode == "scale"
    assert (meta.occupied_thresh, meta.free_thresh) == (1.0, 0.0)
    absolute = tmp_path / "elsewhere.pgm"
    meta = _map_yaml.read_map_yaml(_write(tmp_path, MAP_YAML.replace("map.pgm", str(absolute))))
    assert meta.image == absolute


def _without(key):
    return "".join(line + "\n" for line in MAP_YAML.splitlines() if not line.startswith(key))


HOSTILE_YAML = [
    (_without("resolution"), r"missing key 'resolution'"),
    (_without("image"), r"missing key 'image'"),
    (_without("origin"), r"missing key 'origin'"),
    (_without("negate"), r"missing key 'negate'"),
    (_without("occupied_thresh"), r"missing key 'occupied_thresh'"),
    (_without("free_thresh"), r"missing key 'free_thresh'"),
    (MAP_YAML + "occupied_threshold: 0.6\n", r"line 7: unknown key 'occupied_threshold'"),
    (MAP_YAML + "negate: 0\n", r"line 7: duplicate key 'negate'"),
    (MAP_YAML.replace("0.1\n", "0\n"), r"line 2: resolution must be positive, got 0"),
    (MAP_YAML.replace("0.1\n", "-0.05\n"), r"resolution must be positive, got -0.05"),
    (MAP_YAML.replace("0.1\n", "fine\n"), r"resolution must be a number, got the string 'fine'"),
    (MAP_YAML.replace("0.1\n", ".inf\n"), r"'.inf' is not a finite number"),
    (MAP_YAML.replace("0.1\n", "\n"), r"resolution must be a number, got \[\]"),
    (MAP_YAML.replace("0.65", "1.5"), r"occupied_thresh must be in \[0, 1\], got 1.5"),
    (MAP_YAML.replace("0.196", "-0.1"), r"free_thresh must be in \[0, 1\], got -0.1"),
    (MAP_YAML.replace("0.196", "0.7"), r"free_thresh 0.7 is greater than occupied_thresh 0.65"),
    (MAP_YAML.replace("[-2.0, -3.0, 0.0]", "[-2.0, -3.0]"), r"origin must be a list of 3"),
    (MAP_YAML.replace("[-2.0, -3.0, 0.0]", "[-2.0, x, 0]"), r"origin must be a list of 3"),
    (MAP_YAML.replace("[-2.0, -3.0, 0.0]", "-2.0"), r"origin must be a list of 3"),
    (MAP_YAML.replace("[-2.0, -3.0, 0.0]", "[-2.0, -3.0, 0.0"), r"unterminated \[ list"),
    (MAP_YAML.replace("[-2.0, -3.0, 0.0]", "[[-2.0], -3.0, 0.0]"), r"nested lists"),
    (MAP_YAML.replace("negate: 0", "negate: 2"), r"negate must be 0 or 1, got 2"),
    (MAP_YAML + "mode: ternary\n", r"mode must be one of trinary, scale, raw, got the string"),
    (MAP_YAML.replace("map.pgm", '""'), r"line 1: image is empty"),
    (MAP_YAML.replace("map.pgm", '"map.pgm'), r"unterminated double-quoted string"),
    (MAP_YAML.replace("map.pgm", '"m\\ap.pgm"'), r"escape sequences"),
    (MAP_YAML.replace("map.pgm", "&anchor map.pgm"), r"unsupported YAML value"),
    (MAP_YAML.replace("map.pgm", "{file: map.pgm}"), r"unsupported YAML value"),
    (MAP_YAML.replace("map.pgm", "|"), r"unsupported YAML value"),
    (MAP_YAML.replace("map.pgm", "a: b"), r"nested mappings are not supported"),
    (MAP_YAML.replace("negate: 0", "negate: ~"), r"null value"),
    (MAP_YAML + "  indented: 1\n", r"line 7: indented or nested YAML is not supported"),
    ("---\n" + MAP_YAML, r"line 1: YAML document markers"),
    (MAP_YAML + "just words\n", r"line 7: expected 'key: value', got 'just words'"),
    (MAP_YAML.replace("0.65", "0.65 0.7"), r"occupied_thresh must be a number"),
    (MAP_YAML.replace("resolution: 0.1", "resolution:0.1"), r"line 2: expected 'key: value'"),
    (MAP_YAML.replace("resolution", "\tresolution"), r"line 2: indented or nested YAML"),
]


@pytest.mark.parametrize("text, message", HOSTILE_YAML)
def test_hostile_yaml(tmp_path, text, message):
    path = _write(tmp_path, text, _room_pgm())
    with pytest.raises(orthowatch.InvalidArgumentError, match=message) as info:
        orthowatch.read_map(path)
    assert str(path) in str(info.value)


def test_hostile_files(tmp_path):
    missing = tmp_path / "nowhere.yaml"
    with pytest.raises(orthowatch.InvalidArgumentError, match=r"map file .*nowhere.yaml.* does "
                                                              r"not exist"):
        orthowatch.read_map(missing)
    (tmp_path / "empty.yaml").write_text("  \n")
    with pytest.raises(orthowatch.InvalidArgumentError, match=r"empty.yaml' is empty"):
        orthowatch.read_map(tmp_path / "empty.yaml")
    with pytest.raises(orthowatch.InvalidArgumentError, match=r"is a directory"):
        orthowatch.read_map(tmp_path)
    (tmp_path / "binary.yaml").write_bytes(_room_pgm())
    with pytest.raises(orthowatch.InvalidArgumentError, match=r"not UTF-8 text"):
        orthowatch.read_map(tmp_path / "binary.yaml")
    path = _write(tmp_path, MAP_YAML.replace("map.pgm", "gone.pgm"))
    with pytest.raises(orthowatch.InvalidArgumentError, match=r"image file .*gone.pgm.* does not "
                                                              r"exist"):
        orthowatch.read_map(path)


# --- the image ------------------------------------------------------------------------------

def _noisy_grid():
    return maps.laser_noise(maps.rasterise(maps.office(rooms_x=2, rooms_y=2), 0.1), seed=5)


@pytest.mark.parametrize("image", ["pgm", "pgm-ascii", "pgm16", "png"])
def test_every_image_form_reads_the_same_cells(tmp_path, image):
    grid = _noisy_grid()
    path = maps.write_map(tmp_path, grid, RES, ORIGIN, image=image)
    free, meta = _map_image.read_free_cells(path)
    np.testing.assert_array_equal(free, grid == maps.FREE)
    assert meta.image.suffix == (".png" if image == "png" else ".pgm")


def test_pgm_header_comments_and_small_maxval(tmp_path):
    pixels = maps.image_of(_room_grid())
    data = b"P5\n# CREATOR: GIMP\n8 # width\n6\n# maxval next\n255\n" + pixels.tobytes()
    free, _ = _map_image.read_free_cells(_write(tmp_path, MAP_YAML, data))
    np.testing.assert_array_equal(free, _room_grid() == maps.FREE)
    # maxval 100: SDL_image (ROS 1) scales v to v * 255 // 100, ImageMagick (nav2) to v / 100.
    small = np.where(pixels == 254, 100, 0).astype(np.uint8)
    free, _ = _map_image.read_free_cells(_write(tmp_path, MAP_YAML,
                                                maps.pgm_bytes(small, maxval=100)))
    np.testing.assert_array_equal(free, _room_grid() == maps.FREE)


HOSTILE_IMAGES = [
    (b"", "map.pgm", r"image file .*map.pgm' is empty"),
    (b"GIF89a not a map at all", "map.pgm", r"not a PGM image \(P2 or P5 expected"),
    (b"P6\n2 2\n255\n" + bytes(12), "map.pgm", r"not a PGM image"),  # a PPM named .pgm
    (b"\x00\x01garbage bytes", "map.png", r"not an image orthowatch can read"),
    (b"\x89PNG\r\n\x1a\n" + bytes(20), "map.png", r"not an image orthowatch can read"),
    (b"P5\n8 6\n255\n" + bytes(47), "map.pgm", r"truncated PGM: 8 x 6 pixels need 48 bytes of "
                                               r"pixel data, the file has 47"),
    (b"P5\n8 6\n255", "map.pgm", r"truncated PGM \(no pixel data after the header\)"),
    (b"P5\n8 6\n", "map.pgm", r"truncated or malformed PGM header .*the end of the file"),
    (b"P5 8 x 255\n", "map.pgm", r"malformed PGM header .*found b'x'"),
    (b"P5\n0 6\n255\n", "map.pgm", r"PGM image of 0 x 6 pixels has no pixel"),
    (b"P5\n1 1\n0\n\x00", "map.pgm", r"PGM maxval 0 is not in 1..65535"),
    (b"P5\n1 1\n70000\n\x00\x00", "map.pgm", r"PGM maxval 70000 is not in 1..65535"),
    (b"P5\n2 1\n255\n\x00\x00junk", "map.pgm", r"4 unexpected bytes after the PGM pixel data"),
    (b"P2\n2 2\n255\n0 0 0\n", "map.pgm", r"truncated PGM: 2 x 2 pixels, the file has 3 "
                                          r"samples"),
    (b"P2\n2 1\n255\n0 0 7\n", "map.pgm", r"1 unexpected samples"),
    (b"P2\n2 1\n255\n0 -4\n", "map.pgm", r"PGM sample '-4' is not a non-negative integer"),
    (b"P2\n2 1\n255\n0 300\n", "map.pgm", r"PGM sample 300 exceeds maxval 255"),
    (b"P2\n2 1\n255\n0 99999999999999999999999\n", "map.pgm", r"sample 9+ exceeds 65535"),
    (b"P5\n1 1\n1000\n\x03\xe9", "map.pgm", r"PGM sample 1001 exceeds maxval 1000"),
]


@pytest.mark.parametrize("data, name, message", HOSTILE_IMAGES)
def test_hostile_images(tmp_path, data, name, message):
    path = _write(tmp_path, MAP_YAML.replace("map.pgm", name), data, name)
    with pytest.raises(orthowatch.InvalidArgumentError, match=message) as info:
        orthowatch.read_map(path)
    assert name in str(info.value)


@pytest.mark.parametrize("grid", [np.full((5, 5), maps.OCCUPIED, np.int8),
                                  np.full((5, 5), maps.UNKNOWN, np.int8)],
                         ids=["all occupied", "all unknown"])
def test_a_map_without_free_cells(tmp_path, grid):
    path = maps.write_map(tmp_path, grid, RES, ORIGIN)
    with pytest.raises(orthowatch.InvalidArgumentError, match=r"map.pgm: the map has no free "
                                                              r"cell"):
        orthowatch.read_map(path)


def test_without_pillow_a_png_names_the_extra(tmp_path, monkeypatch):
    path = maps.write_map(tmp_path, _room_grid(), RES, ORIGIN, image="png")
    monkeypatch.setitem(sys.modules, "PIL", None)  # import PIL now raises ImportError
    with pytest.raises(orthowatch.MissingDependencyError,
                       match=r"map.png: the image is a PNG image; reading it needs Pillow, which "
                             r"is not installed: pip install orthowatch\[maps\]") as info:
        orthowatch.read_map(path)
    assert isinstance(info.value, orthowatch.OrthowatchError)
    (tmp_path / "map.png").write_bytes(b"BM not really a bitmap")
    with pytest.raises(orthowatch.MissingDependencyError, match=r"not a PGM image"):
        orthowatch.read_map(path)
    free, _ = _map_image.read_free_cells(maps.write_map(tmp_path, _room_grid(), RES, ORIGIN))
    assert free.sum() == (_room_grid() == maps.FREE).sum()  # PGM needs no Pillow


# --- negate, thresholds, modes and alpha, against the servers' C++ ----------------------------

FREE_BRANCH = "free"  # the references return (value, which branch published it)


def ros1_reference(channels, alpha_channel, negate, occ_th, free_th, mode):
    """ROS 1 map_server, image_loader.cpp, one pixel at a time, as written in C++."""
    n_channels = len(channels)
    avg_channels = n_channels if mode == "trinary" or not alpha_channel else n_channels - 1
    color_sum = sum(channels[:avg_channels])
    color_avg = color_sum / float(avg_channels)
    alpha = 1 if n_channels == 1 else channels[n_channels - 1]
    if negate:
        color_avg = 255 - color_avg
    if mode == "raw":
        value = int(color_avg)  # unsigned char value = color_avg; data is int8
        return (value - 256 if value > 127 else value), "raw"
    occ = (255 - color_avg) / 255.0
    if occ > occ_th:
        return 100, "occupied"
    if occ < free_th:
        return 0, FREE_BRANCH
    if mode == "trinary" or alpha < 1.0:
        return -1, "unknown"
    ratio = (occ - free_th) / (occ_th - free_th)
    return int(1 + 98 * ratio), "scaled"


def nav2_reference(channels, alpha_channel, maxval, negate, occ_th, free_th, mode):
    """nav2_map_server, map_io.cpp, one pixel at a time, ImageMagick Q16 quanta."""
    quanta = [round(v * 65535 / maxval) for v in channels]
    color = quanta[:-1] if alpha_channel else quanta
    if len(color) == 1:
        color = color * 3
    alpha_quantum = quanta[-1] if alpha_channel else 65535
    used = list(color)
    if mode == "trinary" and alpha_channel:
        used.append(alpha_quantum)  # MaxRGB - pixel.alphaQuantum(): ImageMagick 6 stores opacity
    shade = (sum(used) / len(used)) / 65535.0
    if mode == "raw":
        percent = round(shade * 255)
        return (percent if 0 <= percent <= 100 else -1), "raw"
    occ = shade if negate else 1.0 - shade
    if mode == "scale" and alpha_quantum != 65535:
        return -1, "unknown"
    if occ_th < occ:
        return 100, "occupied"
    if occ < free_th:
        return 0, FREE_BRANCH
    if mode == "trinary":
        return -1, "unknown"
    return int(np.rint((occ - free_th) / (occ_th - free_th) * 100.0)), "scaled"


def _raw_free(value, free_th):
    return value >= 0 and value / 100 < free_th


def _pixel_images():
    rng = np.random.default_rng(7)
    gray = np.arange(256, dtype=np.uint8).reshape(16, 16)
    rgb = rng.integers(0, 256, (9, 11, 3), dtype=np.uint8)
    rgba = rng.integers(0, 256, (9, 11, 4), dtype=np.uint8)
    rgba[0, :, 3], rgba[1, :, 3] = 0, 255  # transparent and opaque rows
    la = rng.integers(0, 256, (9, 11, 2), dtype=np.uint8)
    la[0, :, 1] = 255
    return {"gray": gray, "rgb": rgb, "rgba": rgba, "la": la}


THRESHOLDS = [(0.65, 0.196), (0.5, 0.5), (0.9, 0.1), (1.0, 0.0), (0.65, 0.2)]


@pytest.mark.parametrize("kind", ["gray", "rgb", "rgba", "la"])
@pytest.mark.parametrize("mode", ["trinary", "scale", "raw"])
def test_values_match_both_servers_pixel_by_pixel(tmp_path, kind, mode):
    pixels = _pixel_images()[kind]
    Image.fromarray(pixels).save(tmp_path / "map.png")
    image = _map_image._read_image(tmp_path / "map.png")
    channels = pixels.reshape(pixels.shape[0], pixels.shape[1], -1)
    if kind == "la":  # gray + alpha reaches both servers as R = G = B = gray, alpha
        channels = channels[:, :, [0, 0, 0, 1]]
    np.testing.assert_array_equal(image.pixels, channels)
    alpha = kind in ("rgba", "la")
    assert image.alpha == alpha and image.maxval == 255
    checked = rounded_to_free = 0
    for negate in (False, True):
        for occ_th, free_th in THRESHOLDS:
            if mode == "raw" and negate:
                continue
            meta = _map_yaml.MapYaml(tmp_path / "map.png", 0.1, (0.0, 0.0, 0.0), negate,
                                      occ_th, free_th, mode)
            ros1 = _map_image._ros1_values(image, meta)
            nav2 = _map_image._nav2_values(image, meta)
            expected_free = np.zeros(ros1.shape, dtype=bool)
            for (r, c), _ in np.ndenumerate(ros1):
                px = [int(v) for v in channels[r, c]]
                value, branch = ros1_reference(px, alpha, negate, occ_th, free_th, mode)
                assert ros1[r, c] == value, (px, negate, occ_th, free_th)
                value2, branch2 = nav2_reference(px, alpha, 255, negate, occ_th, free_th, mode)
                assert nav2[r, c] == value2, (px, negate, occ_th, free_th)
                if mode == "raw":
                    expected_free[r, c] = _raw_free(value, free_th) and _raw_free(value2, free_th)
                else:
                    expected_free[r, c] = branch == branch2 == FREE_BRANCH
                rounded_to_free += value2 == 0 and branch2 == "scaled"  # 0, but not free
                checked += 1
            free = _map_image._free_pixels(image, meta)[::-1]
            np.testing.assert_array_equal(free, expected_free)
    assert checked >= 9 * 11 * len(THRESHOLDS)
    assert rounded_to_free > 0 or mode != "scale" or kind != "gray"


def test_gray_thresholds_and_negate_exactly(tmp_path):
    """Every gray value of a P5 map under the usual thresholds: 254 and 205 (map_saver's free
    and unknown), and p = (255 - v) / 255 against 0.65 and 0.196, negated with negate: 1."""
    gray = np.arange(256, dtype=np.uint8).reshape(16, 16)
    path = _write(tmp_path, MAP_YAML, maps.pgm_bytes(gray))
    free, _ = _map_image.read_free_cells(path)
    expected = (255 - gray.astype(float)) / 255.0 < 0.196
    np.testing.assert_array_equal(free[::-1], expected)
    assert free[::-1].ravel().tolist().index(True) == 206  # p(205) = 0.196..., not free
    negated = _write(tmp_path, MAP_YAML.replace("negate: 0", "negate: 1"), maps.pgm_bytes(gray))
    free, _ = _map_image.read_free_cells(negated)
    np.testing.assert_array_equal(free[::-1], gray.astype(float) / 255.0 < 0.196)
    # 16-bit PGM: ROS 1 cannot read it, nav2 reads v / 65535 (ImageMagick quanta)
    wide = (np.arange(256, dtype=np.uint32) * 257).reshape(16, 16)
    free, _ = _map_image.read_free_cells(_write(tmp_path, MAP_YAML,
                                                maps.pgm_bytes(wide, maxval=65535)))
    np.testing.assert_array_equal(free[::-1], expected)


def test_raw_with_negate_is_refused(tmp_path):
    text = MAP_YAML.replace("negate: 0", "negate: 1") + "mode: raw\n"
    with pytest.raises(orthowatch.InvalidArgumentError, match=r"mode raw with negate 1"):
        orthowatch.read_map(_write(tmp_path, text, _room_pgm()))


def test_the_first_image_row_is_the_top_of_the_map(tmp_path):
    """One free pixel in the image's top-left corner is the cell at the top of the map."""
    pixels = np.zeros((4, 5), dtype=np.uint8)
    pixels[0, 0] = 254
    pixels[3, 2:5] = 254  # the bottom row: three free cells, the larger piece
    path = _write(tmp_path, MAP_YAML.replace("[-2.0, -3.0, 0.0]", "[1.0, 2.0, 0.0]")
                  .replace("0.1\n", "0.5\n"), maps.pgm_bytes(pixels))
    top = orthowatch.read_map(path, start=(1.25, 3.75))
    assert top.vertices.tolist() == [[1.0, 3.5], [1.5, 3.5], [1.5, 4.0], [1.0, 4.0]]
    bottom = orthowatch.read_map(path)
    assert np.min(bottom.vertices, axis=0).tolist() == [2.0, 2.0]
    assert np.max(bottom.vertices, axis=0).tolist() == [3.5, 2.5]


def test_yaw_is_reported_as_the_angle_about_the_origin(tmp_path):
    path = maps.write_map(tmp_path, _room_grid(), 0.5, origin=(1.0, 2.0, 0.3))
    plan = orthowatch.read_map(path)
    assert plan.angle == math.degrees(0.3) and plan.pivot == (1.0, 2.0)
    assert np.min(plan.vertices, axis=0).tolist() == [1.5, 2.5]  # the grid's own axes
    # The cell corner (j, i) is at origin + R(yaw) (j, i) * resolution in the map frame (ROS).
    corner = plan.to_map_frame(np.array([1.5, 2.5]))
    c, s = math.cos(0.3), math.sin(0.3)
    assert corner == pytest.approx([1.0 + 0.5 * (c - s), 2.0 + 0.5 * (s + c)], abs=1e-12)
    # A start is given in the map frame.
    start = plan.to_map_frame(np.array([1.75, 2.75]))  # in cell (row 1, column 1)
    assert orthowatch.read_map(path, start=start).cells == plan.cells


# --- align="auto" ---------------------------------------------------------------------------

ANGLE_TOLERANCE = 0.25  # degrees; measured at most 0.11 on these maps


def _free_in_map(points, grid, resolution, origin):
    """Are the map-frame points in free cells of the (unrotated, yaw 0) grid?"""
    col = np.floor((points[:, 0] - origin[0]) / resolution).astype(np.int64)
    row = np.floor((points[:, 1] - origin[1]) / resolution).astype(np.int64)
    on = (row >= 0) & (row < grid.shape[0]) & (col >= 0) & (col < grid.shape[1])
    free = np.zeros(len(points), dtype=bool)
    free[on] = grid[row[on], col[on]] == maps.FREE
    return free


def _turn(points, degrees, pivot):
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    d = points - np.array(pivot)
    return np.column_stack([pivot[0] + c * d[:, 0] - s * d[:, 1],
                            pivot[1] + s * d[:, 0] + c * d[:, 1]])


def _sample_inside(plan, count, seed):
    rng = np.random.default_rng(seed)
    low, high = np.min(plan.vertices, axis=0), np.max(plan.vertices, axis=0)
    points = low + rng.random((count, 2)) * (high - low)
    return points[maps.inside(points, [plan.vertices, *plan.holes])]


@pytest.mark.parametrize("angle", [7, 23, 33, 45, -12, 80])
def test_align_finds_the_wall_direction_and_stays_in_the_free_space(tmp_path, angle):
    # 80 degrees: an office with a round hall (a few curved walls among straight ones)
    building = maps.office() if angle != 80 else maps.office_with_round_hall()
    grid = maps.laser_noise(maps.rasterise(building, RES, angle=angle), seed=angle % 7)
    path = maps.write_map(tmp_path, grid, RES, ORIGIN)
    plain = orthowatch.read_map(path)
    aligned = orthowatch.read_map(path, align="auto")
    expected = (angle + 45) % 90 - 45
    assert abs((aligned.angle - expected + 45) % 90 - 45) < ANGLE_TOLERANCE
    assert aligned.pivot == ORIGIN[:2] and plain.angle == 0.0
    inside = _sample_inside(aligned, 40_000, seed=abs(angle))
    assert len(inside) > 10_000
    in_map = aligned.to_map_frame(inside)
    assert _free_in_map(in_map, grid, RES, ORIGIN).all()
    np.testing.assert_allclose(aligned.from_map_frame(in_map), inside, atol=1e-9)
    assert aligned.cells > 0.8 * plain.cells  # the conservative resampling loses a thin band
    route = orthowatch.solve(aligned, start=aligned.from_map_frame(in_map[0]))
    assert _free_in_map(aligned.to_map_frame(route.points), grid, RES, ORIGIN).all()


def test_align_with_yaw_and_on_an_aligned_map(tmp_path):
    grid = maps.rasterise(maps.office(rooms_x=2), RES, angle=20)
    path = maps.write_map(tmp_path, grid, RES, origin=(1.0, 0.5, math.radians(10)))
    aligned = orthowatch.read_map(path, align="auto")
    assert abs(aligned.angle - 30.0) < ANGLE_TOLERANCE and aligned.pivot == (1.0, 0.5)
    inside = _sample_inside(aligned, 20_000, seed=1)
    grid_frame = _turn(aligned.to_map_frame(inside), -10.0, (1.0, 0.5))  # undo the yaw
    assert _free_in_map(grid_frame, grid, RES, (1.0, 0.5)).all()
    for name, grid in (("square", _noisy_grid()),
                       ("hall", maps.laser_noise(maps.rasterise(maps.office_with_round_hall(),
                                                                RES), 0))):
        square = maps.write_map(tmp_path, grid, RES, ORIGIN, name=name)
        same, plain = orthowatch.read_map(square, align="auto"), orthowatch.read_map(square)
        assert same.angle == 0.0 and same.vertices.tolist() == plain.vertices.tolist()


def test_align_keeps_the_axes_when_no_wall_direction_stands_out(tmp_path):
    """A round hall with a small annex at 10 cm: no direction stands out, so align="auto"
    keeps the map's own axes (and says so: angle 0)."""
    grid = maps.laser_noise(maps.rasterise(maps.round_room(), RES, angle=23), seed=23)
    path = maps.write_map(tmp_path, grid, RES, ORIGIN)
    aligned, plain = orthowatch.read_map(path, align="auto"), orthowatch.read_map(path)
    assert aligned.angle == 0.0 and aligned.vertices.tolist() == plain.vertices.tolist()
    assert _map_align.dominant_angle(grid == maps.FREE) == 0.0
    # with its annex grown into an office wing the direction stands out again
    hall = maps.rasterise(maps.office_with_round_hall(), RES, angle=23)
    assert abs(_map_align.dominant_angle(hall == maps.FREE) - 23) < ANGLE_TOLERANCE


def test_bad_options(tmp_path):
    path = maps.write_map(tmp_path, _room_grid(), RES, ORIGIN)
    with pytest.raises(orthowatch.InvalidArgumentError, match=r"align must be None or 'auto'"):
        orthowatch.read_map(path, align="yes")
    for bad in (0, -1.0, float("nan"), "0.3", True):
        with pytest.raises(orthowatch.InvalidArgumentError, match=r"simplify must be"):
            orthowatch.read_map(path, simplify=bad)
    with pytest.raises(orthowatch.InvalidArgumentError, match=r"start must be"):
        orthowatch.read_map(path, start=(1.0, "a"))
    with pytest.raises(orthowatch.InvalidStartError, match=r"in no free piece"):
        orthowatch.read_map(path, start=(-1.95, -2.95))  # a wall cell


# --- simplify -------------------------------------------------------------------------------

SIMPLIFY_MAPS = {
    "rotated 23": lambda: maps.rasterise(maps.office(), RES, angle=23),
    "noisy rotated 7": lambda: maps.laser_noise(maps.rasterise(maps.office(), RES, angle=7), 2),
    "round room": lambda: maps.laser_noise(maps.rasterise(maps.round_room(), RES), 3),
    "round hall, rotated 12": lambda: maps.laser_noise(
        maps.rasterise(maps.office_with_round_hall(), RES, angle=12), 5),
    "noisy office": lambda: maps.laser_noise(maps.rasterise(maps.office(), RES), 4),
}


def _chebyshev_depth(cells, limit):
    """For each cell of the set, its Chebyshev distance in cells to the nearest cell outside,
    up to limit + 1 (an independent, slow erosion)."""
    depth = np.where(cells, limit + 1, 0)
    current = cells.copy()
    for d in range(1, limit + 1):
        padded = np.pad(current, 1)
        eroded = np.ones_like(current)
        for dr in (-1, 0, 1):
            for dc in (-1, 0, 1):
                eroded &= padded[1 + dr:1 + dr + cells.shape[0], 1 + dc:1 + dc + cells.shape[1]]
        depth[current & ~eroded] = d
        current = eroded
    return depth


@pytest.mark.parametrize("name", sorted(SIMPLIFY_MAPS))
@pytest.mark.parametrize("align", [None, "auto"])
def test_simplify_is_a_subset_on_the_grid_with_fewer_vertices(tmp_path, name, align):
    grid = SIMPLIFY_MAPS[name]()
    path = maps.write_map(tmp_path, grid, RES, ORIGIN)
    plain = orthowatch.read_map(path, align=align)
    length = 0.5
    simple = orthowatch.read_map(path, align=align, simplify=length)
    assert simple.vertices_before_simplify == _vertex_count(plain)
    assert plain.vertices_before_simplify is None
    assert _vertex_count(simple) < 0.5 * _vertex_count(plain)
    assert (simple.angle, simple.origin, simple.resolution) == (plain.angle, plain.origin,
                                                                plain.resolution)
    # Every vertex on a grid line of the same grid: origin + k * resolution, exactly as the
    # unsimplified polygon's are computed.
    for ring in [simple.vertices, *simple.holes]:
        k = np.rint((ring - np.array(plain.origin)) / plain.resolution)
        np.testing.assert_array_equal(ring, np.array(plain.origin) + k * plain.resolution)
    shape = _grid_shape(plain, simple)
    before, after = _cells_inside(plain, shape), _cells_inside(simple, shape)
    assert not (after & ~before).any(), "the simplified polygon leaves the unsimplified one"
    assert after.sum() == simple.cells and before.sum() == plain.cells
    removed = before & ~after
    limit = math.ceil(length / RES)
    assert removed.any() and (_chebyshev_depth(before, limit)[removed] < limit).all()
    orthowatch.decompose(simple.as_dict())  # a valid polygon (raises otherwise)
    # The topology is kept: one piece, no corner contacts, the same holes.
    assert simple.pieces == 1 and simple.dropped_cells == 0
    assert len(simple.holes) == len(plain.holes)
    assert after.sum() > 0.75 * before.sum()


def _walled_room():
    """A 108 x 44 cell room inside a wall one cell thick, with a tooth of 4 x 4 cells on its
    bottom wall: cutting the step beside the tooth raises the wall by 4 cells (s = 5 cells)."""
    grid = np.full((50, 110), maps.OCCUPIED, dtype=np.int8)
    grid[1:45, 1:109] = maps.FREE
    grid[1:5, 31:35] = maps.OCCUPIED
    return grid


def _second_tooth(grid):
    grid[1:9, 61:65] = maps.OCCUPIED  # 8 high: after the first cut, a step of 4 again
    return grid


def _speckle_in_the_cut(grid):
    grid[3, 15] = maps.OCCUPIED
    return grid


def _pillar_beside_the_cut(grid):
    grid[5:7, 10:12] = maps.OCCUPIED  # the cut would make it touch the wall
    return grid


@pytest.mark.parametrize("change", [_second_tooth, _speckle_in_the_cut, _pillar_beside_the_cut])
def test_simplify_never_cuts_deep_across_obstacles_or_into_another_ring(tmp_path, change):
    """By hand: a second cut on top of the first would go 8 cells deep; a cut holding a speckle
    or making a pillar touch the wall would change the polygon's holes. None is made."""
    grid = change(_walled_room())
    path = maps.write_map(tmp_path, grid, RES, (0.0, 0.0, 0.0))
    plain, simple = orthowatch.read_map(path), orthowatch.read_map(path, simplify=0.5)
    before, after = _cells_inside(plain, grid.shape), _cells_inside(simple, grid.shape)
    removed = before & ~after
    assert not (after & ~before).any() and removed.any()
    assert (_chebyshev_depth(before, 5)[removed] < 5).all()
    assert len(simple.holes) == len(plain.holes) == (0 if change is _second_tooth else 1)
    assert simple.pieces == 1 and simple.dropped_cells == 0
    assert _vertex_count(simple) < _vertex_count(plain)


def test_simplify_keeps_the_start_and_narrow_doors(tmp_path):
    grid = maps.rasterise(maps.office(door=0.3), RES, angle=15)  # doors of 3 cells, s 10
    path = maps.write_map(tmp_path, grid, RES, ORIGIN)
    plain = orthowatch.read_map(path, align="auto")
    simple = orthowatch.read_map(path, align="auto", simplify=1.0)
    assert len(simple.holes) == len(plain.holes)  # no hole appears or opens
    assert simple.cells > 0.8 * plain.cells  # no room is cut off behind its door
    shape = _grid_shape(plain, simple)
    removed = np.argwhere(_cells_inside(plain, shape) & ~_cells_inside(simple, shape))
    row, col = removed[len(removed) // 2]
    start = (plain.origin[0] + (col + 0.5) * RES, plain.origin[1] + (row + 0.5) * RES)
    kept = orthowatch.read_map(path, align="auto", simplify=1.0,
                               start=plain.to_map_frame(np.array(start)))  # a cut cell
    assert maps.inside(np.array([start]), [kept.vertices, *kept.holes])[0]


def test_a_route_on_a_read_map_is_verified(tmp_path):
    grid = maps.laser_noise(maps.rasterise(maps.office(rooms_x=2, rooms_y=1), 0.25), seed=1)
    path = maps.write_map(tmp_path, grid, 0.25, ORIGIN)
    plan = orthowatch.read_map(path, simplify=0.6, min_free_area=0.5, min_obstacle_area=0.1)
    dock = _sample_inside(plan, 100, seed=3)[0]
    route = orthowatch.solve(plan, start=dock)
    coverage = orthowatch.verify(plan, route)
    assert coverage.covers and route.points[0].tolist() == dock.tolist()
    assert _free_in_map(plan.to_map_frame(route.points), grid, 0.25, ORIGIN).all()

