"""The ``povc explain`` page's shape views as HTML: an isosurface's root search, a julia fractal's
iteration counts, a height field's walk (matplotlib plots, embedded as PNG data URIs).

The data are ``tracer/explain_shapes.py``'s records; matplotlib is imported only when a page
has such a view.
"""
from __future__ import annotations

import io

import numpy as np

from tracer.explain_search import BOUND, FATES, RANGE, ROOT, SHORT, SPLIT, UNSEARCHED

from .explain_page import _e, _num, _r, figure_data_uri, label

PIECE_COLOURS = {SPLIT: "#9aa9c0", ROOT: "#d62728", BOUND: "#f28e2b", SHORT: "#cccccc", UNSEARCHED: "#ffffff",
                 RANGE: "#f28e2b"}
PIECE_ROW, PIECE_WIDTH = 9, 760
CLOSE_UP = 5                   # the close-up shows the pieces of the last search's deepest halvings


def _pyplot():
    """matplotlib's pyplot, imported when a page draws (about 0.5 s kept off povc explain's other work)."""
    import matplotlib   # deferred: see the docstring
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt   # deferred, as above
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
            + (f"<p>The search halves the span inside the container, left half first, and drops a piece "
               f"[a, b] by interval arithmetic (robust): only where the function's range over the piece "
               f"excludes the threshold, so max_gradient is not used. " if view.robust else
               f"<p>The search halves the span inside the container, left half first, and drops a piece "
               f"[a, b] when h(a) + h(b) &ge; max_gradient &middot; |D| &middot; (b - a): with max_gradient "
               f"{view.max_gradient:.4g} and |D| = {view.direction_length:.4g} the bound is {bound:.4g} per unit t. "
               f"The largest slope it measured on this ray: {view.gradient_found:.4g} ({verdict}). ")
            + f"Roots found: {', '.join(_num(t) for t in view.roots) or 'none'}.</p>"
            + search_pieces_html(view) +
            f"<details><summary>the evaluations, in order</summary><table><tr><th>#</th><th>t</th>"
            f"<th>f - threshold</th></tr>{steps}</table></details>"
            + (f"<p>The normal at the first root by each method (object space), and the angles between them:</p>"
               f"<table><tr><th>method</th><th>unit normal</th></tr>{normals}</table>"
               f"<table><tr><th>methods</th><th>angle</th></tr>{angles}</table>" if view.normals else "")
            + "</div>")


def _piece_rows(view):
    """Each piece's row in the bars: its search's block, then its halving depth in that search."""
    first = {}                                  # search -> its first piece's length
    for search, piece in zip(view.searches, view.pieces):
        first.setdefault(int(search), piece[4])
    depth = np.array([int(round(np.log2(first[int(s)] / p[4]))) if p[4] > 0 else 0
                      for s, p in zip(view.searches, view.pieces)])
    offset, top = {}, 0
    for search in sorted(first):
        offset[search] = top
        top += 1 + int(depth[view.searches == search].max())
    return depth + np.array([offset[int(s)] for s in view.searches]), depth, top


def _pieces_svg(view, rows, top, keep, lo, hi, kind) -> str:
    """Bars of the pieces ``keep`` (a mask) on [lo, hi] along t, rows from the first kept one down."""
    scale = PIECE_WIDTH / (hi - lo) if hi > lo else 1.0
    first_row = int(rows[keep].min())
    height = (int(rows[keep].max()) - first_row + 1) * PIECE_ROW + 14
    bound = view.max_gradient * view.direction_length
    bars = []
    for k in np.nonzero(keep)[0]:
        ta, ha, tb, hb, length = view.pieces[k]
        fate = int(view.fates[k])
        test = "" if view.robust else f" h(a)+h(b) = {ha + hb:.4g}, bound {bound * length:.4g}"
        x0, x1 = max((ta - lo) * scale, 0.0), min((tb - lo) * scale, PIECE_WIDTH)
        dash = ' stroke-dasharray="2,1"' if fate == UNSEARCHED else ""
        bars.append(f'<rect class="{kind}" x="{x0:.2f}" y="{(rows[k] - first_row) * PIECE_ROW}" '
                    f'width="{max(x1 - x0, 0.6):.2f}" height="{PIECE_ROW - 2}" fill="{PIECE_COLOURS[fate]}" '
                    f'stroke="#555" stroke-width="0.4"{dash} data-t-a="{_r(ta)}" data-t-b="{_r(tb)}" '
                    f'data-fate="{fate}" data-search="{int(view.searches[k])}">'
                    f'<title>piece {k + 1}: [{ta:.6g}, {tb:.6g}]{test}: {_e(FATES[fate])}</title></rect>')
    for t in view.roots:
        if lo <= t <= hi:
            x = (t - lo) * scale
            bars.append(f'<line x1="{x:.2f}" y1="0" x2="{x:.2f}" y2="{height - 12}" stroke="#000" '
                        f'stroke-dasharray="3,2"/>')
    bars.append(f'<text x="0" y="{height - 2}" font-size="9">t = {lo:.8g}</text>'
                f'<text x="{PIECE_WIDTH}" y="{height - 2}" font-size="9" text-anchor="end">t = {hi:.8g}</text>')
    return f'<svg width="{PIECE_WIDTH + 4}" height="{height}" class="pieces">{"".join(bars)}</svg>'


def search_pieces_html(view) -> str:
    """The root search's pieces as bars along t, one row per halving depth: halved (grey-blue), dropped
    by the bound (orange), too short (light grey), the root (red), never looked at (white); then the
    same closer up, around where it stopped; and a table of each piece's test against max_gradient."""
    if not len(view.pieces):
        return ("<p class='note'>The root search popped no piece (the span inside the container was shorter "
                "than the accuracy).</p>")
    rows, depth, top = _piece_rows(view)
    everything = np.ones(len(view.pieces), bool)
    whole = _pieces_svg(view, rows, top, everything, float(view.pieces[:, 0].min()),
                        float(view.pieces[:, 2].max()), "piece")
    # close up: the last search's pieces halved at least CLOSE_UP times fewer than its deepest
    last = view.searches == view.searches.max()
    deep = last & (depth >= depth[last].max() - CLOSE_UP)
    near = _pieces_svg(view, rows, top, deep, float(view.pieces[deep, 0].min()), float(view.pieces[deep, 2].max()),
                       "piece-near")
    bound = view.max_gradient * view.direction_length
    table = []
    for k, (search, piece, fate) in enumerate(zip(view.searches, view.pieces, view.fates)):
        ta, ha, tb, hb, length = piece
        h_sum = "" if view.robust else f"{ha + hb:.6g}"
        limit = "interval arithmetic" if view.robust else f"{bound * length:.6g}"
        table.append(f"<tr><td>{k + 1}</td><td>{int(search) + 1}</td><td>{_num(ta)}</td><td>{_num(tb)}</td>"
                     f"<td>{h_sum}</td><td>{limit}</td><td>{_e(FATES[int(fate)])}</td></tr>")
    counts = {f: int(np.sum(view.fates == f)) for f in FATES}
    stopped = (f"It stopped at the root t = {_num(view.roots[0])}, leaving {counts[UNSEARCHED]} pieces never looked at."
               if view.roots else "It found no root: every piece was dropped.")
    test = ("a piece is dropped when the function's range over it (interval arithmetic) excludes the threshold"
            if view.robust else f"a piece [a, b] is dropped when h(a) + h(b) &ge; max_gradient &middot; |D| &middot; (b - a) "
                                f"= {bound:.4g} (b - a)")
    return (f"<p>The pieces of the span the search looked at, in its own order (deeper rows: halved more often); "
            f"{test}. {len(view.pieces)} pieces: {counts[SPLIT]} halved, {counts[BOUND] + counts[RANGE]} dropped by "
            f"the test, {counts[SHORT]} too short. {stopped} Grey-blue: halved; orange: dropped by the test; "
            f"light grey: too short, above zero; red: the root; white, dashed: never looked at; the dashed "
            f"line: the root.</p>{whole}"
            f"<p>Closer up, the last {CLOSE_UP + 1} halvings, where the search stopped:</p>{near}"
            f"<details><summary>the pieces, in order</summary><table><tr><th>#</th><th>search</th><th>a</th>"
            f"<th>b</th><th>h(a) + h(b)</th><th>max_gradient &middot; |D| &middot; (b - a)</th><th>what the search did</th></tr>"
            f"{''.join(table)}</table></details>")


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
    plt = _pyplot()
    h, w = frame_map.values.shape
    fig, ax = plt.subplots(figsize=(max(4.0, w / 60), max(3.0, h / 60)))
    cmap = plt.get_cmap("magma" if frame_map.kind != "depth" else "viridis").with_extremes(bad="#777777")
    shown = np.ma.masked_invalid(frame_map.values)
    # evaluations per pixel span orders of magnitude (the silhouette's searches are the long ones)
    norm = None
    if frame_map.kind == "steps" and shown.count():
        from matplotlib.colors import LogNorm   # deferred, as in _pyplot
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
