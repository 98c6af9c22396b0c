"""``povc bench``'s written results: bench.json, the CSV files and bench.md's tables.

The rows are :func:`compare.bench.measure`'s.  bench.md has

* the headline table (the bench scenes at the headline resolution): wall,
  render and parse seconds of both renderers, their ratios, the rays per
  second per core of both, and povc's pixels off POV-Ray's;
* a summary line of rays per second per core (both renderers' medians over
  the headline scenes), beside the published figure for compiled tracers;
* every other setting of the bench scenes;
* the scene-size sweeps (spheres, instances): render, trace, ratio, both
  parse times and both peak memories per size;
* the parsing set: both parse times and their ratio.
"""
from __future__ import annotations

import csv
import json
import math
import os
import statistics
from pathlib import Path

RENDERERS = ("povray", "povc")
# The published figure the rays-per-second line is set beside (Embree-class CPU tracers).
COMPILED_TRACER_MRAYS_PER_CORE = (5, 16)


def clean(value):
    """JSON-safe: non-finite floats become None."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {k: clean(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [clean(v) for v in value]
    return value


def write_json(path: Path, data) -> None:
    tmp = path.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(clean(data), indent=1) + "\n")
    os.replace(tmp, path)


_PER_RENDERER = ("wall_s", "render_s", "parse_s", "rays", "threads", "rays_per_core_s",
                 "peak_rss_kb", "ok_runs", "error")
CSV_FIELDS = (["scene", "group", "size", "setting", "width", "height", "pixels", "varied",
               "declares", "ratio_wall", "ratio_render", "ratio_parse"]
              + [f"{r}_{k}" for k in _PER_RENDERER for r in RENDERERS]
              + [f"{which}_{m}" for which in ("povc_vs_povray", "povc_vs_reference",
                                              "povray_vs_reference")
                 for m in ("pct_over_2_255", "mean_abs", "flip_mean")])
RUN_FIELDS = ["scene", "setting", "width", "height", "renderer", "rep", "ok", "wall_s",
              "render_s", "parse_s", "rays", "threads", "rays_per_core_s", "peak_rss_kb",
              "load1_before", "error"]


def csv_row(row: dict) -> dict:
    out = {k: row.get(k) for k in ("scene", "group", "size", "setting", "width", "height",
                                   "pixels", "varied", "ratio_wall", "ratio_render",
                                   "ratio_parse")}
    out["declares"] = " ".join(f"{k}={v}" for k, v in row.get("declares", {}).items())
    for r in RENDERERS:
        s = row[r]
        for k in _PER_RENDERER:
            out[f"{r}_{k}"] = s.get(k)
        out[f"{r}_error"] = (s.get("error") or "").splitlines()[0][:200] if s.get("error") else ""
    for which in ("povc_vs_povray", "povc_vs_reference", "povray_vs_reference"):
        e = row["errors"].get(which) or {}
        for m in ("pct_over_2_255", "mean_abs", "flip_mean"):
            out[f"{which}_{m}"] = e.get(m)
    return out


def write_csv(path: Path, rows, fields) -> None:
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if v is None else v) for k, v in clean(r).items()})


# ---- the tables -------------------------------------------------------------

def _n(v, digits=3) -> str:
    return "–" if v is None else f"{v:.{digits}f}"


def _x(v) -> str:
    return "–" if v is None else f"{v:.1f}×"


def _m(v) -> str:
    """Rays per second as millions."""
    return "–" if v is None else f"{v / 1e6:.2f}"


def _mib(s: dict):
    return None if s.get("peak_rss_kb") is None else s["peak_rss_kb"] / 1024


def _pct(row) -> str:
    return _n((row["errors"].get("povc_vs_povray") or {}).get("pct_over_2_255"), 2)


def geomean(values):
    values = [v for v in values if v is not None and v > 0]
    return math.exp(sum(map(math.log, values)) / len(values)) if values else None


def _median(values):
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


TABLE_HEADER = ("| scene | povc wall s | POV-Ray wall s | ratio | povc render s "
                "| POV-Ray trace s | ratio | povc parse s | POV-Ray parse s | ratio "
                "| povc Mrays/s/core | POV-Ray Mrays/s/core | % px > 2/255 |")
_TABLE_RULE = "|---|" + "---:|" * 12


def headline_resolution(rows, preferred) -> tuple[int, int] | None:
    sizes = {(r["width"], r["height"]) for r in rows
             if r["group"] == "scenes" and r["varied"] == "resolution"}
    if not sizes:
        return None
    return preferred if preferred in sizes else max(sizes, key=lambda s: s[0] * s[1])


def _line(r) -> str:
    pc, pr = r["povc"], r["povray"]
    failed = " (povc failed)" if pc.get("error") else (" (POV-Ray failed)"
                                                        if pr.get("error") else "")
    return (f"| {r['scene']}{failed} | {_n(pc.get('wall_s'), 2)} | {_n(pr.get('wall_s'), 2)} | "
            f"{_x(r['ratio_wall'])} | {_n(pc.get('render_s'), 2)} | {_n(pr.get('render_s'), 3)} | "
            f"{_x(r['ratio_render'])} | {_n(pc.get('parse_s'), 3)} | {_n(pr.get('parse_s'), 3)} | "
            f"{_x(r.get('ratio_parse'))} | {_m(pc.get('rays_per_core_s'))} | "
            f"{_m(pr.get('rays_per_core_s'))} | {_pct(r)} |")


def table(rows) -> list[str]:
    lines = [TABLE_HEADER, _TABLE_RULE] + [_line(r) for r in rows]
    keys = ("ratio_wall", "ratio_render", "ratio_parse")
    g = [_x(geomean([r.get(k) for r in rows])) for k in keys]
    lines.append(f"| **geometric mean** | | | **{g[0]}** | | | **{g[1]}** | | | **{g[2]}** "
                 "| | | |")
    ratios = [[r[k] for r in rows if r.get(k)] for k in keys]
    if ratios[0] and ratios[1]:
        med = [f"**{statistics.median(v):.2f}×**" if v else "" for v in ratios]
        at1 = [f"**{sum(x <= 1.0 for x in v)} of {len(v)}**" if v else "" for v in ratios]
        lines.append(f"| **median** | | | {med[0]} | | | {med[1]} | | | {med[2]} | | | |")
        lines.append(f"| **scenes at ≤ 1.0×** | | | {at1[0]} | | | {at1[1]} | | | {at1[2]} "
                     "| | | |")
    return lines


def rays_summary(rows) -> str | None:
    """One line: both renderers' median rays per second per core over ``rows``."""
    povc = _median([r["povc"].get("rays_per_core_s") for r in rows])
    povray = _median([r["povray"].get("rays_per_core_s") for r in rows])
    if povc is None and povray is None:
        return None
    lo, hi = COMPILED_TRACER_MRAYS_PER_CORE
    return (f"Rays per second per core (every ray traced, shadow rays included, over the "
            f"render seconds times the threads used), median over {len(rows)} scene(s): "
            f"**povc {_m(povc)} M**, POV-Ray {_m(povray)} M; Embree-class compiled tracers "
            f"reach roughly {lo}–{hi} M on simple scenes.")


def prepared_ratio(r):
    """povc's render over POV-Ray's trace plus bounding (povc's render seconds include
    building its hierarchy; POV-Ray times that apart, as Bounding Time)."""
    pr = r["povray"]
    if pr.get("render_s") is None or pr.get("bounding_s") is None:
        return None
    total = pr["render_s"] + pr["bounding_s"]
    pc = r["povc"].get("render_s")
    return pc / total if pc is not None and total > 0 else None


def scaling_table(rows) -> list[str]:
    lines = ["| scene | spheres | povc render s | POV-Ray trace s | ratio | POV-Ray bounding s "
             "| ratio to trace + bounding | povc parse s | POV-Ray parse s | povc wall s "
             "| POV-Ray wall s | povc peak MiB | POV-Ray peak MiB | % px > 2/255 |",
             "|---|" + "---:|" * 13]
    for r in rows:
        pc, pr = r["povc"], r["povray"]
        lines.append(f"| {r['scene']} | {r['objects']} | {_n(pc.get('render_s'), 2)} | "
                     f"{_n(pr.get('render_s'), 3)} | {_x(r['ratio_render'])} | "
                     f"{_n(pr.get('bounding_s'), 3)} | {_x(prepared_ratio(r))} | "
                     f"{_n(pc.get('parse_s'), 2)} | {_n(pr.get('parse_s'), 3)} | "
                     f"{_n(pc.get('wall_s'), 2)} | {_n(pr.get('wall_s'), 2)} | "
                     f"{_n(_mib(pc), 0)} | {_n(_mib(pr), 0)} | {_pct(r)} |")
    return lines


def parsing_table(rows) -> list[str]:
    lines = ["| scene | povc parse s | POV-Ray parse s | ratio | povc wall s | POV-Ray wall s "
             "| povc render s | POV-Ray trace s | povc peak MiB | POV-Ray peak MiB "
             "| % px > 2/255 |", "|---|" + "---:|" * 10]
    for r in rows:
        pc, pr = r["povc"], r["povray"]
        lines.append(f"| {r['scene']} | {_n(pc.get('parse_s'), 2)} | {_n(pr.get('parse_s'), 3)} | "
                     f"{_x(r.get('ratio_parse'))} | {_n(pc.get('wall_s'), 2)} | "
                     f"{_n(pr.get('wall_s'), 2)} | {_n(pc.get('render_s'), 2)} | "
                     f"{_n(pr.get('render_s'), 3)} | {_n(_mib(pc), 0)} | {_n(_mib(pr), 0)} | "
                     f"{_pct(r)} |")
    g = geomean([r.get("ratio_parse") for r in rows])
    lines.append(f"| **geometric mean** | | | **{_x(g)}** | | | | | | | |")
    return lines


_TIMES = ("Wall: the whole process (start-up and parsing included).  Render: POV-Ray's own "
          "Trace Time, povc's own render seconds (preparing the model for tracing included).  "
          "Parse: POV-Ray's Parse Time (its Bounding Time, building its hierarchy, apart: povc "
          "builds its hierarchy inside its render seconds), povc's Parse Time "
          "(`povc render +GS`: reading and compiling the scene into its model).  Ratio: "
          "povc / POV-Ray.  Mrays/s/core: rays (shadow rays included, for both) per render "
          "second per thread used.  Last column: povc's pixels off by more than 2/255 from "
          "POV-Ray's -A render.")


def markdown(result: dict, preferred_resolution) -> tuple[str, str]:
    """(the headline table, the whole bench.md)."""
    rows = result["rows"]
    m = result["machine"]
    cfg = result["config"]
    res = headline_resolution(rows, preferred_resolution)
    head = [r for r in rows if r["group"] == "scenes" and r["varied"] == "resolution"
            and (r["width"], r["height"]) == res]
    scal = [r for r in rows if r["group"] in ("spheres", "instances")]
    parsing = [r for r in rows if r["group"] == "parsing"]
    if head:
        headline = "\n".join(table(head))
        rays = rays_summary(head)
        if rays:
            headline += "\n\n" + rays
    else:           # --scaling, --parsing: their tables are the headline
        headline = "\n\n".join("\n".join(t) for t in (
            scaling_table(scal) if scal else None, parsing_table(parsing) if parsing else None)
            if t) or "(no scenes)"
    machine = (f"{m.get('cpu')}, {m.get('cores')} cores ({m.get('usable_cores')} usable), "
               f"{m.get('ram_gib')} GiB RAM; {m.get('platform')}; Python {m.get('python')}, "
               f"numpy {m.get('numpy')}; POV-Ray {m.get('povray_version')}; 1-minute load "
               f"average {m.get('load1_start')} at the start, {m.get('load1_end')} at the end")
    parts = ["# povc vs POV-Ray benchmark", "",
             f"Machine: {machine}.  Run {result.get('started')}, "
             f"{cfg['reps']} repetition(s), alternating POV-Ray and povc, medians; "
             f"every run a fresh process.", "", _TIMES, ""]
    if res:
        parts += [f"## {res[0]}x{res[1]}, no antialiasing", "", headline, ""]
    others = [r for r in rows if r["group"] == "scenes" and r not in head]
    if others:
        parts += ["## Every setting", "", TABLE_HEADER.replace("| scene |", "| scene | setting |"),
                  "|---" + _TABLE_RULE]
        for r in others:
            parts.append(_line(r).replace(f"| {r['scene']}", f"| {r['scene']} | {r['setting']}", 1))
        parts.append("")
    if scal:
        parts += ["## Scene size (%s)" % cfg["scaling_resolution"], ""] + scaling_table(scal)
        parts.append("")
    if parsing:
        parts += [f"## Parsing ({parsing[0]['setting']})", ""] + parsing_table(parsing)
        parts.append("")
    return headline, "\n".join(parts)
