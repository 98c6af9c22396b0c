"""Numerical-stability stress scenes (``scenes/stress/``), measured for povc and POV-Ray.

    python -m compare.stress [--width 160 --height 120] [--out out/stress] [--no-povray]

writes ``out/stress/stress.md``: one row per check, with what a stable
renderer must show, povc's number and POV-Ray's number.

Twins.  A scene is turned into variants by *prepending declarations* to its
text (``twin_text``): the invariance scenes apply ``transform StressT`` to
the camera, the light and every object, so prepending ``#declare StressT =
transform { translate <1e6, 1e6, -1e6> }`` moves the whole scene; the
coincident-face scenes switch to a non-coincident equivalent with
``#declare Reference = 1;``.  Twins are written as ordinary ``.pov`` files
(under ``out/stress/twins/``), so POV-Ray renders exactly the same twins.

The measures (all on 8-bit sRGB images, so both renderers are judged alike):

* ``match_pct``      % of pixels whose channels are all within 2/255 of a twin's.
* ``speckles``       pixels that differ (by more than 24/255 in some channel) from at
                     least 7 of their 8 neighbours: isolated dots, not edges (for the
                     scenes with a Reference twin, only those that are not in it).
* ``acne``           pixels of ``acne_sphere`` that face the light (analytically,
                     N.L > 0.02, away from the outline) but are darker than half
                     their analytic diffuse shade.
* ``mixed_pixels``   pixels of the *other* colour in ``identical_union``.
* ``band_defects``   ``thin_torus``: pixels that disagree with their column's
                     majority (hit / miss), plus the error of the band's width.
* ``nonfinite``      NaN or infinite values in povc's float image (POV-Ray writes
                     integers only, so "-").
"""
from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

import sdl
import tracer
from tracer.image import to_uint8 as encode

from .options import RenderOptions
from .povray import render_reference

ROOT = Path(__file__).resolve().parent.parent
STRESS_DIR = ROOT / "scenes" / "stress"
DEFAULT_OUT = ROOT / "out" / "stress"

# The twins of the invariance scenes: label -> the transform StressT.
INVARIANCE_TWINS = {
    "translate 1e5": "translate <1e5, -1e5, 1e5>",
    "translate 1e6": "translate <1e6, 1e6, -1e6>",
    "scale 1e-4": "scale 1e-4",
    "scale 1e4": "scale 1e4",
}
# Shown in the table for information only: beyond POV-Ray's 1e7 limit.
INFORMATION_TWINS = {"translate 1e7": "translate <1e7, 0, 0>"}
# The decades between, for the scene the tolerances were not tuned on (``invariance_cut``).
DECADE_TWINS = {
    "scale 1e-3": "scale 1e-3",
    "scale 1e-2": "scale 1e-2",
    "scale 1e2": "scale 1e2",
    "scale 1e3": "scale 1e3",
    "translate 1e7 (every axis)": "translate <1e7, -1e7, 1e7>",
}
# The scenes rendered as twins, and which twins beyond INVARIANCE_TWINS each has.
INVARIANCE_SCENES = {"invariance": INFORMATION_TWINS, "acne_sphere": {},
                     "invariance_cut": {**INFORMATION_TWINS, **DECADE_TWINS}}

# The twins of ``literal_scale``: every number of the scene written times StressS (declarations), and
# the same scene made small by a transform instead, for comparison.
LITERAL_SCENE = "literal_scale"
LITERAL_TWINS = {
    "literal 1e-3": "#declare StressS = 1e-3;\n",
    "literal 1e3": "#declare StressS = 1e3;\n",
    "scale 1e-3 (transform)": "#declare StressT = transform { scale 1e-3 }\n",
}

# Scenes whose stress needs an odd image size (a pixel ray exactly on an axis).
ODD_SIZE = {"box_edges", "torus_edge_axis", "grazing_plane"}

# Thresholds a stable renderer must meet.
MATCH_TOLERANCE = 2          # /255, per channel
INVARIANCE_PCT = 99.95       # % of pixels within MATCH_TOLERANCE of the origin twin
SPECKLE_TOLERANCE = 24       # /255


# ---------------------------------------------------------------- twins

def scene_path(name: str) -> Path:
    return STRESS_DIR / f"{name}.pov"


def transform_declare(transform: str) -> str:
    return f"#declare StressT = transform {{ {transform} }}\n"


REFERENCE_DECLARE = "#declare Reference = 1;\n"
# Scenes with a Reference twin a stable renderer draws identically (coincident -> not).
REFERENCE_SCENES = ("coincident_difference", "coincident_boxes", "touching_merge")


def twin_text(path, declares: str) -> str:
    """The scene's text with ``declares`` in front (the scene's ``#ifndef`` then keeps them)."""
    return declares + Path(path).read_text()


def write_twin(path, label: str, declares: str, folder=None) -> Path:
    """Write the twin of ``path`` as ``FOLDER/<stem>--<label>.pov``; returns its path."""
    folder = Path(folder) if folder is not None else DEFAULT_OUT / "twins"
    folder.mkdir(parents=True, exist_ok=True)
    safe = "".join(c if c.isalnum() or c in "-." else "_" for c in label)
    out = folder / f"{Path(path).stem}--{safe}.pov"
    text = twin_text(path, declares)
    if not out.is_file() or out.read_text() != text:
        out.write_text(text)
    return out


def size_for(name: str, width: int, height: int) -> tuple[int, int]:
    """``(width, height)``, made odd for the scenes that need a centre pixel."""
    if name in ODD_SIZE:
        return width | 1, height | 1
    return width, height


# ---------------------------------------------------------------- rendering

def render_povc_float(path, width: int, height: int) -> np.ndarray:
    """povc's linear float image (H, W, 3) of a scene file; raises sdl.SceneError."""
    render = tracer.render
    if not callable(render):        # see compare.povc.trace
        render = render.render_image
    model = sdl.load_scene(path, width=width, height=height)
    image, _ = render(model, width, height, workers=1)
    return image


def to_uint8(linear: np.ndarray) -> np.ndarray:
    """The 8-bit sRGB codes povc writes to a PNG (non-finite values as 0)."""
    return encode(np.nan_to_num(linear, nan=0.0, posinf=1.0, neginf=0.0))


def render_povc(path, width: int, height: int) -> np.ndarray:
    return to_uint8(render_povc_float(path, width, height))


def render_povray(path, width: int, height: int) -> np.ndarray:
    """POV-Ray's 8-bit image (cached like every reference); raises PovrayError."""
    return render_reference(path, RenderOptions(width=width, height=height)).image


def srgb_decode(codes: np.ndarray) -> np.ndarray:
    c = np.asarray(codes, np.float64) / 255.0
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


# ---------------------------------------------------------------- measures

def match_pct(a: np.ndarray, b: np.ndarray, tolerance: int = MATCH_TOLERANCE) -> float:
    """% of pixels whose channels all differ by at most ``tolerance`` codes."""
    if a.shape != b.shape:
        return 0.0
    diff = np.abs(a.astype(np.int32) - b.astype(np.int32)).max(axis=2)
    return float((diff <= tolerance).mean() * 100.0)


def nonfinite(image: np.ndarray) -> int:
    """Pixels with a NaN or infinite channel."""
    return int((~np.isfinite(image)).any(axis=2).sum())


def speckle_mask(image: np.ndarray, tolerance: int = SPECKLE_TOLERANCE, neighbours: int = 7) -> np.ndarray:
    """Pixels (not on the border) that differ from at least ``neighbours`` of their 8 neighbours."""
    img = image.astype(np.int32)
    h, w = img.shape[:2]
    centre = img[1:-1, 1:-1]
    count = np.zeros((h - 2, w - 2), np.int32)
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            if dy == 0 and dx == 0:
                continue
            other = img[1 + dy:h - 1 + dy, 1 + dx:w - 1 + dx]
            count += (np.abs(other - centre).max(axis=2) > tolerance)
    mask = np.zeros((h, w), bool)
    mask[1:-1, 1:-1] = count >= neighbours
    return mask


def speckles(image: np.ndarray, region: np.ndarray | None = None, **kw) -> int:
    mask = speckle_mask(image, **kw)
    return int((mask if region is None else mask & region).sum())


def differs(a: np.ndarray, b: np.ndarray, tolerance: int = MATCH_TOLERANCE) -> np.ndarray:
    return np.abs(a.astype(np.int32) - b.astype(np.int32)).max(axis=2) > tolerance


# -- acne_sphere: analytic lit region --------------------------------------

ACNE_SPHERE = dict(center=(0.0, 0.0, 0.0), radius=1.2, light=(10.0, 2.0, 0.0),
                   pigment=0.9, ambient=0.05, diffuse=0.9)


def acne_expectation(width: int, height: int):
    """(lit mask, expected linear value) of ``acne_sphere`` at the origin, from geometry alone."""
    model = sdl.load_scene(scene_path("acne_sphere"), width=width, height=height)
    o, d, _ = model.camera.primary_rays(width, height)
    c, r = np.asarray(ACNE_SPHERE["center"]), ACNE_SPHERE["radius"]
    oc = o - c
    a = np.einsum("ij,ij->i", d, d)
    b = np.einsum("ij,ij->i", oc, d)
    cc = np.einsum("ij,ij->i", oc, oc) - r * r
    disc = b * b - a * cc
    t = (-b - np.sqrt(np.maximum(disc, 0.0))) / a
    p = o + t[:, None] * d
    n = (p - c) / r
    to_light = np.asarray(ACNE_SPHERE["light"]) - p
    l = to_light / np.linalg.norm(to_light, axis=1)[:, None]
    ndotl = np.einsum("ij,ij->i", n, l)
    # well inside the outline: the ray is not close to tangent (|cos| > 0.2)
    view = -d / np.sqrt(a)[:, None]
    inner = (disc > 0) & (np.einsum("ij,ij->i", n, view) > 0.2)
    lit = inner & (ndotl > 0.02)
    expected = ACNE_SPHERE["pigment"] * (ACNE_SPHERE["ambient"] + ACNE_SPHERE["diffuse"] * np.clip(ndotl, 0, 1))
    return lit.reshape(height, width), expected.reshape(height, width)


def acne(image_uint8: np.ndarray, lit: np.ndarray, expected: np.ndarray) -> int:
    """Lit-region pixels darker than half their analytic diffuse shade."""
    grey = srgb_decode(image_uint8).mean(axis=2)
    shade_floor = ACNE_SPHERE["pigment"] * ACNE_SPHERE["ambient"]
    dark = grey < shade_floor + 0.5 * (expected - shade_floor)
    return int((dark & lit).sum())


# -- identical_union: one colour per union ----------------------------------

def mixed_pixels(image: np.ndarray) -> int:
    """In each half of the image, the pixels of the less common of red / green."""
    img = image.astype(np.int32)
    red = (img[..., 0] > img[..., 1] + 30)
    green = (img[..., 1] > img[..., 0] + 30)
    half = img.shape[1] // 2
    total = 0
    for cols in (slice(0, half), slice(half, None)):
        total += min(int(red[:, cols].sum()), int(green[:, cols].sum()))
    return total


# -- thin_torus: a straight band of known width -------------------------------

THIN_TORUS_BAND = 0.002 / 0.02      # the tube's width over the view's width


def band_defects(image: np.ndarray, background) -> int:
    """Pixels disagreeing with their column's majority, plus |band width - expected| in columns."""
    hit = differs(image, np.broadcast_to(np.asarray(background, np.uint8), image.shape), 8)
    h, w = hit.shape
    column = hit.sum(axis=0) * 2 > h
    defects = int((hit != column[None, :]).sum())
    expected = THIN_TORUS_BAND * w
    return defects + int(round(max(0.0, abs(int(column.sum()) - expected) - 1.0)))


# -- box_edges / torus_edge_axis: the centre row and column ------------------

def centre_line_defects(image: np.ndarray) -> int:
    """Centre-column and centre-row pixels that differ from both neighbours across the line.

    On an odd-sized image the centre column's rays have d.x == 0 exactly; a
    stable renderer treats them like their neighbours on one side or the other.
    """
    img = image.astype(np.int32)
    h, w = img.shape[:2]
    cx, cy = w // 2, h // 2
    def bad(line, a, b):
        return (np.abs(line - a).max(axis=-1) > SPECKLE_TOLERANCE) & (np.abs(line - b).max(axis=-1) > SPECKLE_TOLERANCE)
    col = bad(img[:, cx], img[:, cx - 1], img[:, cx + 1])
    row = bad(img[cy, :], img[cy - 1, :], img[cy + 1, :])
    return int(col.sum() + row.sum())


# ---------------------------------------------------------------- the table

@dataclass
class Row:
    scene: str
    check: str
    stable: str              # what a stable renderer shows
    povc: str = "-"
    povray: str = "-"
    values: dict = field(default_factory=dict)   # raw numbers, by renderer


def _pct(x):
    return "-" if x is None else f"{x:.2f}%"


def _num(x):
    return "-" if x is None else str(x)


class Renderers:
    """Both renderers at one size, remembering images (a twin is rendered once)."""

    def __init__(self, width, height, povray=True, folder=None):
        self.width, self.height, self.use_povray = width, height, povray
        self.folder = Path(folder) if folder is not None else DEFAULT_OUT
        self._cache = {}
        self.floats = {}

    def image(self, who, path, name):
        w, h = size_for(name, self.width, self.height)
        key = (who, str(path), w, h)
        if key not in self._cache:
            try:
                if who == "povc":
                    f = render_povc_float(path, w, h)
                    self.floats[str(path)] = f
                    self._cache[key] = to_uint8(f)
                else:
                    self._cache[key] = render_povray(path, w, h) if self.use_povray else None
            except Exception as e:    # a refused scene is a result, not a crash
                self._cache[key] = e
        return self._cache[key]

    def twin(self, name, label, declares):
        return write_twin(scene_path(name), label, declares, self.folder / "twins")


def _both(rr: Renderers, measure, *paths_and_name):
    """``measure(images...)`` for each renderer; None where an image is missing or refused."""
    *paths, name = paths_and_name
    out = {}
    for who in ("povc", "povray"):
        images = [rr.image(who, p, name) for p in paths]
        if any(i is None or isinstance(i, Exception) for i in images):
            out[who] = None
        else:
            out[who] = measure(*images)
    return out


def measure_all(width=160, height=120, *, povray=True, folder=None) -> list[Row]:
    """Every stress check for both renderers (POV-Ray skipped when ``povray`` is False)."""
    rr = Renderers(width, height, povray, folder)
    rows: list[Row] = []

    def add(scene, check, stable, vals, fmt):
        rows.append(Row(scene, check, stable, fmt(vals["povc"]),
                        fmt(vals["povray"]) if povray else "not run", vals))

    # invariance twins, for the invariance scenes
    for name, more in INVARIANCE_SCENES.items():
        origin = scene_path(name)
        for label, transform in {**INVARIANCE_TWINS, **more}.items():
            twin = rr.twin(name, label, transform_declare(transform))
            stable = "(beyond POV-Ray's 1e7)" if label in INFORMATION_TWINS else f">= {INVARIANCE_PCT}%"
            add(name, f"{label}: pixels equal to the origin twin", stable,
                _both(rr, match_pct, twin, origin, name), _pct)
    origin = scene_path(LITERAL_SCENE)
    for label, declares in LITERAL_TWINS.items():
        add(LITERAL_SCENE, f"{label}: pixels equal to the unit twin", f">= {INVARIANCE_PCT}%",
            _both(rr, match_pct, rr.twin(LITERAL_SCENE, label, declares), origin, LITERAL_SCENE), _pct)
    w, h = size_for("acne_sphere", width, height)
    lit, expected = acne_expectation(w, h)
    for label, transform in {"origin": None, **INVARIANCE_TWINS}.items():
        path = scene_path("acne_sphere") if transform is None else rr.twin("acne_sphere", label, transform_declare(transform))
        add("acne_sphere", f"{label}: acne pixels (of {int(lit.sum())} lit)", "0",
            _both(rr, lambda im: acne(im, lit, expected), path, "acne_sphere"), _num)

    # coincident faces: equal to the non-coincident reference, no speckles
    for name in REFERENCE_SCENES:
        path, ref = scene_path(name), rr.twin(name, "reference", REFERENCE_DECLARE)
        add(name, "pixels equal to the Reference twin", "100%",
            _both(rr, match_pct, path, ref, name), _pct)
        add(name, "speckles not in the Reference twin", "0",
            _both(rr, lambda im, rf: speckles(im, differs(im, rf)), path, ref, name), _num)
    add("identical_union", "pixels of the other colour", "0",
        _both(rr, mixed_pixels, scene_path("identical_union"), "identical_union"), _num)
    add("thin_torus", "band defects (pixels off the column majority + width error)", "0",
        _both(rr, lambda im: band_defects(im, im[0, 0]), scene_path("thin_torus"), "thin_torus"), _num)
    for name in ("box_edges", "torus_edge_axis", "grazing_plane"):
        add(name, "centre row/column defects (rays with a zero component)", "0",
            _both(rr, centre_line_defects, scene_path(name), name), _num)

    # every scene against POV-Ray; every povc image finite
    for path in sorted(STRESS_DIR.glob("*.pov")):
        name = path.stem
        if name == "singular_matrix":
            continue
        img, ref = rr.image("povc", path, name), rr.image("povray", path, name)
        ok = all(x is not None and not isinstance(x, Exception) for x in (img, ref))
        rows.append(Row(name, "pixels equal to the other renderer's", "(agreement)",
                        _pct(match_pct(img, ref)) if ok else "-", "(reference)" if povray else "not run"))
    bad = sum(nonfinite(f) for f in rr.floats.values())
    rows.append(Row("all", f"non-finite pixels in povc's float images ({len(rr.floats)} renders)", "0",
                    str(bad), "- (8-bit output)"))

    # a singular matrix must be refused, with a location
    path = scene_path("singular_matrix")
    verdict = {}
    for who in ("povc", "povray"):
        got = rr.image(who, path, "singular_matrix")
        if got is None:
            verdict[who] = "not run"
        elif isinstance(got, Exception):
            text = str(got)
            located = f"{path}:" in text or "line" in text.lower()
            verdict[who] = "refused" + (" at FILE:LINE:COL" if text.startswith(str(path) + ":") else
                                        (" (located)" if located else ""))
        else:
            verdict[who] = "rendered"
    rows.append(Row("singular_matrix", "refused with a located error", "refused at FILE:LINE:COL",
                    verdict["povc"], verdict["povray"]))
    return rows


def markdown(rows: list[Row], width: int, height: int) -> str:
    lines = [f"Stress scenes (`scenes/stress/`) at {width}x{height} (odd sizes where a scene needs a centre "
             "pixel), no antialiasing; `python -m compare.stress`.", "",
             "| scene | check | stable renderer | povc | POV-Ray 3.7 |", "|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| `{r.scene}` | {r.check} | {r.stable} | {r.povc} | {r.povray} |")
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m compare.stress", description=__doc__.split("\n")[0])
    parser.add_argument("--width", type=int, default=160)
    parser.add_argument("--height", type=int, default=120)
    parser.add_argument("--out", default=str(DEFAULT_OUT))
    parser.add_argument("--no-povray", action="store_true", help="measure povc only")
    args = parser.parse_args(argv)
    out = Path(args.out)
    rows = measure_all(args.width, args.height, povray=not args.no_povray, folder=out)
    text = markdown(rows, args.width, args.height)
    out.mkdir(parents=True, exist_ok=True)
    (out / "stress.md").write_text(text)
    sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
