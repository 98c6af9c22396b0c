"""A suite's report: ``summary.json``, and ``index.html`` made from the very same data.

The page has one table row per scene (``<tr class="scene" data-scene=NAME
data-verdict=V>``): POV-Ray's image and povc's (hover or click one to see
the other in its place), the difference amplified x16, the FLIP error map,
one ``<td data-metric=KEY data-value=V>`` cell per metric, both render
times and the verdict; an animation's row (its worst frame's images and metrics) is
followed by a strip of its compared frames (``<tr class="frames">``, one
``<figure class="frame" data-frame=N data-value=PCT>`` each).  A coverage table (``<table id="coverage">``) of the
features that stop povc parsing scenes ends it.
"""
from __future__ import annotations

import html
import json
import os
import threading
from pathlib import Path

# How each metric is headed and printed in the page.
METRIC_LABELS = {
    "pct_within_2_255": ("within 2/255", "{:.3f}%"),
    "max_abs": ("max diff", "{:d}/255"),
    "mean_abs": ("mean diff", "{:.3f}"),
    "rmse": ("RMSE", "{:.3f}"),
    "psnr": ("PSNR", "{:.1f} dB"),
    "flip_mean": ("FLIP", "{:.4f}"),
    "ssim_mean": ("SSIM", "{:.4f}"),
    "ssim_min_8x8": ("min SSIM 8x8", "{:.4f}"),
}

_CSS = """
body { font: 14px system-ui, sans-serif; margin: 1.5em; color: #222; }
table { border-collapse: collapse; }
th, td { border-bottom: 1px solid #ddd; padding: 4px 8px; vertical-align: top; text-align: left; }
th { background: #f4f4f4; position: sticky; top: 0; }
td.metric, td.time { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
img { width: 160px; image-rendering: pixelated; display: block; }
img.swap { cursor: pointer; }
.caption { font-size: 11px; color: #666; }
.verdict { font-weight: bold; text-transform: uppercase; font-size: 12px; }
tr.pass .verdict { color: #167a2a; } tr.warning .verdict { color: #a86b00; }
tr.fail .verdict, tr.error .verdict, tr.reference-error .verdict, tr.timeout .verdict { color: #b00020; }
tr.unsupported .verdict { color: #555; }
.message { max-width: 28em; font-size: 12px; word-break: break-word; }
details { font-size: 12px; max-width: 28em; } pre { white-space: pre-wrap; }
.counts span { margin-right: 1em; }
tr.frames td { border-bottom: 2px solid #ccc; } figure.frame { display: inline-block; margin: 0 6px 0 0; }
figure.frame img { width: 96px; }
"""

# Hovering an image shows the other renderer's; clicking keeps what is shown.
_JS = """
document.querySelectorAll('img.swap').forEach(function (img) {
  var own = img.getAttribute('src'), other = img.dataset.other;
  var label = img.parentNode.querySelector('.caption');
  var names = [img.dataset.name, img.dataset.otherName], flipped = false;
  function show(o) { img.src = o ? other : own; label.textContent = names[o ? 1 : 0]; }
  img.addEventListener('mouseenter', function () { show(!flipped); });
  img.addEventListener('mouseleave', function () { show(flipped); });
  img.addEventListener('click', function () { flipped = !flipped; show(flipped); });
});
"""


def _e(value) -> str:
    return html.escape("" if value is None else str(value), quote=True)


def format_metric(key: str, value) -> str:
    """A metric as the page prints it ("n/a" when missing, "inf" for an infinite PSNR)."""
    if value is None:
        return "inf" if key == "psnr" else "n/a"
    _, fmt = METRIC_LABELS.get(key, (key, "{}"))
    try:
        return fmt.format(value)
    except (ValueError, TypeError):
        return str(value)


def _seconds(value) -> str:
    return "" if value is None else f"{value:.2f}s"


def _images_cell(row: dict) -> str:
    images = row["images"]
    cells = []
    pair = (("povray", "POV-Ray", "povc", "povc"), ("povc", "povc", "povray", "POV-Ray"))
    for key, name, other_key, other_name in pair:
        if key in images and other_key in images:
            cells.append(f'<td><img class="swap" src="{_e(images[key])}" '
                         f'data-other="{_e(images[other_key])}" data-name="{_e(name)}" '
                         f'data-other-name="{_e(other_name)}" alt="{_e(name)}" '
                         f'title="hover or click: {_e(name)} / {_e(other_name)}">'
                         f'<div class="caption">{_e(name)}</div></td>')
        elif key in images:
            cells.append(f'<td><img src="{_e(images[key])}" alt="{_e(name)}">'
                         f'<div class="caption">{_e(name)}</div></td>')
        else:
            cells.append("<td></td>")
    for key, name in (("diff", "difference x16"), ("flip", "FLIP")):
        cells.append(f'<td><img src="{_e(images[key])}" alt="{name}">'
                     f'<div class="caption">{name}</div></td>' if key in images else "<td></td>")
    return "".join(cells)


def _row_html(row: dict, metrics: list[str]) -> str:
    v = row["verdict"]
    name = f'<td><a id="{_e(row["slug"])}" href="#{_e(row["slug"])}">{_e(row["scene"])}</a>'
    if row.get("width"):
        name += f'<div class="caption">{row["width"]}x{row["height"]}</div>'
    name += "</td>"
    extra = []
    if row.get("reason"):
        extra.append(f'<div class="caption">expected: {_e(row["reason"])}</div>')
    for title, key in (("POV-Ray warnings", "povray_warnings"), ("povc output", "povc_log"),
                       ("traceback", "traceback")):
        value = row.get(key)
        if value:
            text = "\n".join(value) if isinstance(value, list) else value
            count = f" ({len(value)})" if isinstance(value, list) else ""
            extra.append(f"<details><summary>{title}{count}</summary><pre>{_e(text)}</pre>"
                         "</details>")
    verdict = (f'<td><div class="verdict">{_e(v)}</div>'
               f'<div class="message">{_e(row["message"])}</div>{"".join(extra)}</td>')
    cells = "".join(
        f'<td class="metric" data-metric="{_e(k)}" data-value="{_e(row["metrics"].get(k))}">'
        f'{_e(format_metric(k, row["metrics"].get(k))) if row["metrics"] else ""}</td>'
        for k in metrics)
    t = row["times"]
    cached = " (cached)" if t.get("povray_cached") else ""
    times = (f'<td class="time" data-time="povray" data-value="{_e(t.get("povray_trace_s"))}">'
             f'{_seconds(t.get("povray_trace_s"))}{cached}</td>'
             f'<td class="time" data-time="povc" data-value="{_e(t.get("povc_render_s"))}">'
             f'{_seconds(t.get("povc_render_s"))}</td>')
    return (f'<tr class="scene {_e(v)}" data-scene="{_e(row["scene"])}" data-verdict="{_e(v)}">'
            f"{name}{_images_cell(row)}{cells}{times}{verdict}</tr>"
            + _frames_html(row, 4 + len(metrics) + 3))


def _frames_html(row: dict, span: int) -> str:
    """An animation's compared frames as a strip: POV-Ray's image of each (hover or click:
    povc's), its number, match and verdict."""
    if not row.get("frames"):
        return ""
    figures = []
    for f in row["frames"]:
        images, pct = f["images"], f["metrics"].get("pct_within_2_255")
        if "povray" in images and "povc" in images:
            picture = (f'<img class="swap" src="{_e(images["povray"])}" '
                       f'data-other="{_e(images["povc"])}" data-name="frame {f["frame"]} POV-Ray" '
                       f'data-other-name="frame {f["frame"]} povc" alt="frame {f["frame"]}">')
        elif "povray" in images:
            picture = f'<img src="{_e(images["povray"])}" alt="frame {f["frame"]}">'
        else:
            picture = ""
        label = f"frame {f['frame']} POV-Ray" if picture else f"frame {f['frame']}"
        figures.append(
            f'<figure class="frame" data-frame="{_e(f["frame"])}" data-value="{_e(pct)}" '
            f'data-verdict="{_e(f["verdict"])}">{picture}<div class="caption">{_e(label)}</div>'
            f'<div class="caption">{_e(format_metric("pct_within_2_255", pct))} '
            f'{_e(f["verdict"])}</div></figure>')
    return (f'<tr class="frames" data-scene="{_e(row["scene"])}"><td class="caption">'
            f'{len(row["frames"])} frames</td><td colspan="{span - 1}">{"".join(figures)}</td></tr>')


def _coverage_html(summary: dict) -> str:
    if not summary["coverage"]:
        return ""
    body = "".join(
        f'<tr class="feature" data-feature="{_e(c["feature"])}" data-count="{c["scenes"]}">'
        f'<td><code>{_e(c["feature"])}</code></td><td>{_e(c["kind"])}</td>'
        f'<td class="metric">{c["scenes"]}</td><td>{_e(", ".join(c["examples"]))}</td></tr>'
        for c in summary["coverage"])
    return ('<h2>What povc cannot parse yet</h2><table id="coverage"><thead><tr>'
            "<th>first unsupported feature</th><th>kind</th><th>scenes</th><th>for example</th>"
            f"</tr></thead><tbody>{body}</tbody></table>")


def render_html(summary: dict) -> str:
    """The report page for a suite summary."""
    metrics = summary["metrics"]
    heads = "".join(f'<th data-metric="{_e(k)}">{_e(METRIC_LABELS.get(k, (k,))[0])}</th>'
                    for k in metrics)
    rows = "\n".join(_row_html(r, metrics) for r in summary["scenes"])
    counts = "".join(f'<span class="count" data-verdict="{_e(v)}">{_e(v)}: {n}</span>'
                     for v, n in summary["counts"].items() if n)
    skipped = ""
    if summary["skipped"]:
        items = "".join(f"<li>{_e(s['scene'])}: {_e(s['why'])}</li>" for s in summary["skipped"])
        skipped = (f"<details><summary>{len(summary['skipped'])} scenes skipped</summary>"
                   f"<ul>{items}</ul></details>")
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>povc suite: {summary['total']} scenes</title>
<style>{_CSS}</style></head><body>
<h1>povc against POV-Ray {_e(summary.get('povray_version') or '')}</h1>
<p>{_e(summary['created'])} &middot; {summary['total']} scenes in {summary['seconds']:.1f}s
&middot; options: <code>{_e(' '.join(summary['settings']['pov_args']) or '(defaults)')}</code></p>
<p class="counts">{counts}</p>{skipped}
<table id="scenes"><thead><tr><th>scene</th><th>POV-Ray</th><th>povc</th><th>difference</th>
<th>FLIP</th>{heads}<th>POV-Ray time</th><th>povc time</th><th>verdict</th></tr></thead>
<tbody>
{rows}
</tbody></table>
{_coverage_html(summary)}
<script>{_JS}</script>
</body></html>
"""


def coverage_markdown(summary: dict) -> str:
    """The coverage table as Markdown, for the README."""
    lines = ["| First unsupported feature | Kind | Scenes blocked | For example |",
             "|---|---|---:|---|"]
    for c in summary["coverage"]:
        feature = c["feature"].replace("|", "\\|")
        examples = ", ".join(c["examples"][:3]).replace("|", "\\|")
        lines.append(f"| `{feature}` | {c['kind']} | {c['scenes']} | {examples} |")
    counts = summary["counts"]
    lines.append("")
    animations = sum(1 for r in summary["scenes"] if r.get("animation"))
    frames = f" ({animations} of them animations, compared at a few frames each)" \
        if animations else ""
    lines.append(f"{summary['total']} scenes{frames}: {counts.get('pass', 0)} match, "
                 f"{counts.get('warning', 0) + counts.get('fail', 0)} render but differ, "
                 f"{counts.get('unsupported', 0)} cannot be parsed yet.")
    return "\n".join(lines) + "\n"


def write_report(summary: dict, folder) -> Path:
    """Write ``summary.json`` and ``index.html`` into ``folder``; returns the page's path."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    _replace(folder / "summary.json", json.dumps(summary, indent=1) + "\n")
    page = folder / "index.html"
    _replace(page, render_html(summary))
    return page


def _replace(path: Path, text: str) -> None:
    """``path`` holds ``text``, whole or not at all: a run interrupted while the report is
    rewritten (as it is while a suite runs) leaves the previous one readable."""
    part = path.with_name(f".{path.name}.{os.getpid()}.{threading.get_ident()}")
    part.write_text(text)
    os.replace(part, path)
