"""The ``povc explain`` page's shape views as HTML: an isosurface's root search, a julia fractal's
iteration counts, a height field's walk (matplotlib plots, embedded as PNG data URIs).

The data are ``tracer/explain_shapes.py``'s records; matplotlib is imported only when a page
has such a view.
"""
from __future__ import annotations

import numpy as np

from .explain_page import _e, _num, _r, figure_data_uri, label


def _pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def isosurface_html(node, view) -> str:
    """The function along the ray, the search's evaluations in order, the bound, the three normals."""
    if not len(view.t):
        return (f"<div class='isosurface' data-node='{_e(label(node))}' data-steps='{len(view.steps_t)}'>"
                f"<h3>{_e(label(node))}</h3><p>The ray misses its container: no search.</p></div>")
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(8, 3.4))
    ax.plot(view.t, view.value, color="#4e79a7", lw=1.2, label="f(o + t d) - threshold (400 samples)")
    ax.axhline(0.0, color="#888", lw=0.8)
    if len(view.steps_t):
        ax.scatter(view.steps_t, view.steps_value, s=14, color="#e15759", zorder=3,
                   label=f"the search's {len(view.steps_t)} evaluations")
        for k, (t, v) in enumerate(zip(view.steps_t, view.steps_value)):
            ax.annotate(str(k + 1), (t, v), fontsize=6, xytext=(2, 3), textcoords="offset points")
    for t in view.roots:
        ax.axvline(t, color="#000", lw=1.0, ls="--")
    ax.set_xlabel("t along the ray")
    ax.legend(fontsize=7, loc="best")
    ax.set_title("the isosurface's function along the ray", fontsize=9)
    uri = figure_data_uri(fig)
    plt.close(fig)
    bound = view.max_gradient * view.direction_length
    verdict = ("the search met a steeper slope than max_gradient: it may have missed roots (holes)"
               if view.gradient_found > view.max_gradient else "max_gradient held on this ray")
    steps = "".join(f"<tr><td>{k + 1}</td><td>{_num(t)}</td><td>{v:.6g}</td></tr>"
                    for k, (t, v) in enumerate(zip(view.steps_t, view.steps_value)))
    normals = "".join(f"<tr><td>{m}</td><td>{' '.join(f'{c:.6f}' for c in n)}</td></tr>"
                      for m, n in view.normals.items())
    angles = "".join(f"<tr><td>{a} / {b}</td><td data-angle='{_r(deg)}'>{deg:.4g}&deg;</td></tr>"
                     for (a, b), deg in view.angles.items())
    return (f"<div class='isosurface' data-node='{_e(label(node))}' data-steps='{len(view.steps_t)}' "
            f"data-roots='{' '.join(_r(t) for t in view.roots)}' data-max-gradient='{_r(view.max_gradient)}' data-gradient-found='{_r(view.gradient_found)}'>"
            f"<h3>{_e(label(node))}</h3><img alt='function along the ray' src='{uri}'>"
            f"<p>The search halves the span inside the container, left half first, and drops a piece "
            f"[a, b] when h(a) + h(b) &ge; max_gradient &middot; |D| &middot; (b - a): with max_gradient "
            f"{view.max_gradient:.4g} and |D| = {view.direction_length:.4g} the bound is {bound:.4g} per unit t. "
            f"The largest slope it measured on this ray: {view.gradient_found:.4g} ({verdict}). "
            f"Roots found: {', '.join(_num(t) for t in view.roots) or 'none'}.</p>"
            f"<details><summary>the evaluations, in order</summary><table><tr><th>#</th><th>t</th>"
            f"<th>f - threshold</th></tr>{steps}</table></details>"
            + (f"<p>The normal at the first root by each method (object space), and the angles between them:</p>"
               f"<table><tr><th>method</th><th>unit normal</th></tr>{normals}</table>"
               f"<table><tr><th>methods</th><th>angle</th></tr>{angles}</table>" if view.normals else "")
            + "</div>")


def julia_html(node, view) -> str:
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(8, 3))
    if len(view.t):
        ax.step(view.t, view.steps, where="mid", color="#4e79a7", lw=1.0)
    ax.axhline(view.max_iteration + 1, color="#888", lw=0.8, ls=":")
    if np.isfinite(view.hit_t):
        ax.axvline(view.hit_t, color="#000", lw=1.0, ls="--")
    ax.set_xlabel("t along the ray")
    ax.set_ylabel("escape step")
    ax.set_title(f"iterations before escape (max_iteration {view.max_iteration}; above it: inside the set)",
                 fontsize=9)
    uri = figure_data_uri(fig)
    plt.close(fig)
    return (f"<div class='julia' data-node='{_e(label(node))}' data-hit='{_r(view.hit_t)}'>"
            f"<h3>{_e(label(node))}</h3><img alt='iterations along the ray' src='{uri}'>"
            f"<p>The fractal's own iteration at {len(view.t)} points along the ray inside its bounding "
            f"sphere; the search's crossing at t = {_num(view.hit_t)}.</p></div>")


def height_field_html(node, view) -> str:
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(5, 5))
    ax.imshow(view.heights, cmap="gray", origin="lower", interpolation="nearest")
    if view.cells:
        cells = np.array(view.cells, float)
        ax.plot(cells[:, 0] + 0.5, cells[:, 1] + 0.5, "s-", color="#e15759", ms=3, lw=0.8)
    ax.set_xlabel("column (x)")
    ax.set_ylabel("row (z)")
    ax.set_title(f"the {len(view.cells)} cells the walk tested", fontsize=9)
    uri = figure_data_uri(fig)
    plt.close(fig)
    agree = "the same" if view.hit_t == view.compiled_t or (np.isinf(view.hit_t) and np.isinf(view.compiled_t)) \
        else f"NOT the same (compiled: {_num(view.compiled_t)})"
    return (f"<div class='height_field' data-node='{_e(label(node))}' data-cells='{len(view.cells)}' "
            f"data-hit='{_r(view.hit_t)}'><h3>{_e(label(node))}</h3><img alt='cells the walk tested' src='{uri}'>"
            f"<p>The walk descends the grid's pyramid of height ranges and tests the triangles of the "
            f"cells whose range the ray's height range meets. Its first crossing: t = {_num(view.hit_t)} "
            f"({agree} as the compiled walk's).</p></div>")


def map_png(frame_map, title: str) -> bytes:
    """A false-colour picture of a ``tracer.explain_maps.FrameMap`` with its colour bar, as PNG bytes;
    for the gradient map each isosurface's max_gradient is marked on the bar."""
    import io

    plt = _pyplot()
    h, w = frame_map.values.shape
    fig, ax = plt.subplots(figsize=(max(4.0, w / 60), max(3.0, h / 60)))
    cmap = plt.get_cmap("magma" if frame_map.kind != "depth" else "viridis").with_extremes(bad="#777777")
    shown = np.ma.masked_invalid(frame_map.values)
    # evaluations per pixel span orders of magnitude (the silhouette's searches are the long ones)
    norm = None
    if frame_map.kind == "steps" and shown.count():
        from matplotlib.colors import LogNorm
        norm = LogNorm(vmin=max(1.0, float(shown.min())), vmax=max(2.0, float(shown.max())))
    image = ax.imshow(shown, cmap=cmap, interpolation="nearest", norm=norm)
    bar = fig.colorbar(image, ax=ax, fraction=0.046, pad=0.04)
    text = frame_map.label
    if frame_map.kind == "gradient" and frame_map.limits:
        for origin, limit in frame_map.limits:
            bar.ax.axhline(limit, color="#00ffff", lw=1.5)
        text += "\ncyan: max_gradient " + ", ".join(f"{limit:g}" for _, limit in frame_map.limits)
    bar.set_label(text, fontsize=8)
    ax.set_title(f"{title}: {frame_map.kind} (grey: does not apply)", fontsize=9)
    ax.set_xticks([])
    ax.set_yticks([])
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110, bbox_inches="tight")
    plt.close(fig)
    return buf.getvalue()
