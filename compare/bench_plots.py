"""The plots of ``povc bench`` (matplotlib, Agg backend), from bench.json's rows.

* ``pareto.png``: per scene, time (wall, log) against error vs the +A0.1
  reference, every setting of both renderers, each renderer's Pareto front;
* ``ratio.png``: povc / POV-Ray time per scene and resolution, wall and render;
* ``resolution.png``: render and wall time against pixel count, per scene;
* ``scaling.png``: time, peak memory and the povc / POV-Ray ratio against the
  number of objects.
"""
from __future__ import annotations

import math
import sys
from pathlib import Path

from .bench_report import prepared_ratio

COLORS = {"povray": "tab:blue", "povc": "tab:orange"}
LABELS = {"povray": "POV-Ray", "povc": "povc"}


def _plt():
    """matplotlib's pyplot, imported when a plot is drawn (about 0.5 s: bench runs without plots skip it)."""
    import matplotlib   # deferred: see the docstring
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt   # deferred, as above
    return plt


def _error_value(err: dict | None):
    """FLIP when measured, else the mean absolute difference (in 1/255); and its name."""
    if not err:
        return None, None
    if err.get("flip_mean") is not None:
        return err["flip_mean"], "mean FLIP"
    if err.get("mean_abs") is not None:
        return err["mean_abs"], "mean |diff| (1/255)"
    return None, None


def pareto_front(points):
    """The points (time, error) no other point beats on both, sorted by time."""
    front, best = [], math.inf
    for t, e in sorted(points):
        if e < best:
            front.append((t, e))
            best = e
    return front


def _plain_log_ticks(axis):
    """Log-scale ticks without the crowded minor labels."""
    from matplotlib.ticker import LogLocator, NullFormatter, ScalarFormatter   # deferred, as in _plt
    axis.set_major_locator(LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
    fmt = ScalarFormatter()
    fmt.set_scientific(False)
    axis.set_major_formatter(fmt)
    axis.set_minor_formatter(NullFormatter())


def _grid(n):
    cols = min(4, max(1, n))
    return (n + cols - 1) // cols, cols


def plot_pareto(rows, path: Path) -> bool:
    plt = _plt()
    scenes = [s for s in dict.fromkeys(r["scene"] for r in rows if r["group"] == "scenes")]
    if not scenes:
        return False
    nr, nc = _grid(len(scenes))
    fig, axes = plt.subplots(nr, nc, figsize=(4 * nc, 3.2 * nr), squeeze=False)
    metric_name = None
    for ax, scene in zip(axes.flat, scenes):
        mine = [r for r in rows if r["scene"] == scene]
        for renderer in ("povray", "povc"):
            pts, labels = [], []
            for r in mine:
                t = r[renderer].get("wall_s")
                e, name = _error_value(r["errors"].get(f"{renderer}_vs_reference"))
                if t is None or e is None:
                    continue
                metric_name = metric_name or name
                pts.append((t, e))
                labels.append(r["setting"])
            if not pts:
                continue
            ax.scatter(*zip(*pts), color=COLORS[renderer], s=16, label=LABELS[renderer])
            for (t, e), lab in zip(pts, labels):
                ax.annotate(lab.replace(" ", "\n"), (t, e), fontsize=5, alpha=0.7,
                            xytext=(2, 2), textcoords="offset points")
            front = pareto_front(pts)
            ax.step(*zip(*front), where="post", color=COLORS[renderer], alpha=0.6, lw=1)
        ax.set_title(scene, fontsize=8)
        ax.set_xscale("log")
        _plain_log_ticks(ax.xaxis)
        ax.tick_params(labelsize=6)
        ax.grid(alpha=0.3)
    for ax in list(axes.flat)[len(scenes):]:
        ax.axis("off")
    axes.flat[0].legend(fontsize=6)
    fig.supxlabel("wall time per render, s (log)")
    fig.supylabel(f"{metric_name or 'error'} vs POV-Ray +A0.1 reference")
    fig.suptitle("Time against error over settings (lines: Pareto fronts)")
    fig.tight_layout(rect=(0.02, 0.02, 1, 0.97))
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


def plot_ratio(rows, path: Path) -> bool:
    plt = _plt()
    mine = [r for r in rows if r["group"] == "scenes" and r["varied"] == "resolution"]
    if not mine:
        return False
    scenes = list(dict.fromkeys(r["scene"] for r in mine))
    sizes = sorted({(r["width"], r["height"]) for r in mine}, key=lambda s: s[0] * s[1])
    fig, axes = plt.subplots(2, 1, figsize=(min(16, max(6, 0.3 * len(scenes) * len(sizes) + 2)),
                                            7), sharex=True)
    width = 0.8 / len(sizes)
    for ax, key, title in ((axes[0], "ratio_wall", "whole process (wall)"),
                           (axes[1], "ratio_render", "render only (povc render s / "
                                                     "POV-Ray Trace Time)")):
        for j, size in enumerate(sizes):
            xs, ys = [], []
            for i, s in enumerate(scenes):
                r = next((r for r in mine if r["scene"] == s
                          and (r["width"], r["height"]) == size), None)
                if r is not None and r.get(key):
                    xs.append(i + (j - (len(sizes) - 1) / 2) * width)
                    ys.append(r[key])
            ax.bar(xs, ys, width=width, label=f"{size[0]}x{size[1]}")
        ax.axhline(1.0, color="k", lw=0.8)
        ax.set_yscale("log")
        ax.set_ylabel("povc / POV-Ray")
        ax.set_title(title, fontsize=9)
        ax.grid(axis="y", alpha=0.3, which="both")
        ax.legend(fontsize=7)
    axes[1].set_xticks(range(len(scenes)))
    axes[1].set_xticklabels(scenes, rotation=60, ha="right", fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


def plot_resolution(rows, path: Path) -> bool:
    plt = _plt()
    mine = [r for r in rows if r["group"] == "scenes" and r["varied"] == "resolution"]
    if not mine:
        return False
    fig, axes = plt.subplots(1, 2, figsize=(12, 5), sharey=True)
    scenes = list(dict.fromkeys(r["scene"] for r in mine))
    for ax, key, title in ((axes[0], "render_s", "render time"),
                           (axes[1], "wall_s", "wall time (whole process)")):
        for s in scenes:
            for ren, style in (("povray", "--"), ("povc", "-")):
                xy = sorted((r["pixels"], r[ren][key]) for r in mine
                            if r["scene"] == s and r[ren].get(key))
                if xy:
                    ax.plot(*zip(*xy), style, color=COLORS[ren], alpha=0.5, lw=1, marker=".")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("pixels")
        ax.set_title(title, fontsize=9)
        ax.grid(alpha=0.3, which="both")
    axes[0].set_ylabel("seconds")
    from matplotlib.lines import Line2D   # deferred, as in _plt
    axes[0].legend([Line2D([], [], color=COLORS["povray"], ls="--"),
                    Line2D([], [], color=COLORS["povc"])], ["POV-Ray", "povc"], fontsize=8)
    fig.suptitle("Time against resolution (one line per scene)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


def _objects(r) -> int:
    return r.get("objects") or r["size"] * (250 if r["group"] == "instances" else 1)


def plot_scaling(rows, path: Path) -> bool:
    """Per sweep: both renderers' times (wall, render, parse), their peak memory, and the
    povc / POV-Ray ratio at each size."""
    plt = _plt()
    groups = [g for g in ("spheres", "instances") if any(r["group"] == g for r in rows)]
    if not groups:
        return False
    fig, axes = plt.subplots(len(groups), 3, figsize=(16, 4 * len(groups)), squeeze=False)
    for row_axes, g in zip(axes, groups):
        mine = sorted((r for r in rows if r["group"] == g), key=lambda r: r["size"])
        count = [_objects(r) for r in mine]
        ax = row_axes[0]
        for ren, style in (("povray", "--"), ("povc", "-")):
            for key, marker, alpha, what in (("wall_s", "o", 1.0, "wall"),
                                             ("render_s", "s", 0.7, "render"),
                                             ("parse_s", "^", 0.5, "parse")):
                xy = [(c, r[ren].get(key)) for c, r in zip(count, mine) if r[ren].get(key)]
                if xy:
                    ax.plot(*zip(*xy), style if key != "parse_s" else ":", marker=marker,
                            color=COLORS[ren], alpha=alpha, label=f"{LABELS[ren]} {what}")
        what = ("N random spheres" if g == "spheres"
                else "K uses of a 250-sphere union (spheres = 250 K)")
        ax.set_title(f"time: {what}", fontsize=9)
        ax.set_ylabel("seconds")
        ax2 = row_axes[1]
        for ren, style in (("povray", "--"), ("povc", "-")):
            xy = [(c, r[ren]["peak_rss_kb"] / 1024) for c, r in zip(count, mine)
                  if r[ren].get("peak_rss_kb")]
            if xy:
                ax2.plot(*zip(*xy), style, marker="o", color=COLORS[ren], label=LABELS[ren])
        ax2.set_title(f"peak memory: {what}", fontsize=9)
        ax2.set_ylabel("MiB (largest process)")
        ax3 = row_axes[2]
        for key, marker, label in (("ratio_render", "s", "render / trace"),
                                   ("prepared", "D", "render / (trace + bounding)"),
                                   ("ratio_wall", "o", "wall"),
                                   ("ratio_parse", "^", "parse")):
            value = prepared_ratio if key == "prepared" else (lambda r, k=key: r.get(k))
            xy = [(c, value(r)) for c, r in zip(count, mine) if value(r)]
            if xy:
                ax3.plot(*zip(*xy), "-", marker=marker, label=label)
                for c, v in xy:
                    if key == "ratio_render":
                        ax3.annotate(f"{v:.1f}×", (c, v), fontsize=6, xytext=(3, 3),
                                     textcoords="offset points")
        ax3.axhline(1.0, color="k", lw=0.8)
        ax3.set_title(f"povc / POV-Ray: {what}", fontsize=9)
        ax3.set_ylabel("ratio (below 1: povc faster)")
        for a in row_axes:
            a.set_xscale("log")
            a.set_yscale("log")
            a.set_xlabel("spheres in the scene")
            a.grid(alpha=0.3, which="both")
            if a.get_legend_handles_labels()[0]:
                a.legend(fontsize=7)
        _plain_log_ticks(ax3.yaxis)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


PLOTS = {"pareto.png": plot_pareto, "ratio.png": plot_ratio,
         "resolution.png": plot_resolution, "scaling.png": plot_scaling}


def write_plots(result: dict, out: Path) -> list[str]:
    """Draw every plot there is data for; the file names written."""
    written = []
    for name, plot in PLOTS.items():
        try:
            if plot(result["rows"], out / name):
                written.append(name)
        except Exception as e:  # a plot must never cost the measurements
            print(f"povc bench: could not draw {name}: {type(e).__name__}: {e}",
                  file=sys.stderr)
    return written
