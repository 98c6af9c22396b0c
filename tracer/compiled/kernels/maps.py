"""Colour, pigment, normal and texture maps: the entries around a pattern's value, and the blend.

POV-Ray's lookup: ``cur`` is the first entry at or above the value and ``prev``
the one before it (the same entry when the value sits on it exactly, or below
the first); at or above the last entry both are the last.  The value's place
between them is the blend; two entries at one value make a sharp step.
"""

from ..jit import kernel


@kernel(inline=True)
def map_entry(x, v):
    """(prev, cur, frac) of value ``x`` in the map with entries at ``v`` (sorted; NaN: the last two, frac NaN)."""
    m = v.shape[0]
    last = m - 1
    cur = 0
    while cur < m and not v[cur] >= x:      # the first entry at or above x (NaN: none)
        cur += 1
    cur = min(cur, last)
    prev = cur if (v[cur] == x or cur == 0) else cur - 1
    if x >= v[last]:
        cur = prev = last
    span = v[cur] - v[prev]
    frac = (x - v[prev]) / span if span > 0 else 0.0
    return prev, cur, frac


def map_entries(value, v, prev, cur, frac):
    """:func:`map_entry` of each pattern value, into ``prev``, ``cur`` and ``frac`` (the pigment,
    normal and texture maps blend what they find there)."""
    for i in range(value.shape[0]):
        prev[i], cur[i], frac[i] = map_entry(value[i], v)


def color_map(value, v, c, out):
    """The colours (N, 5) of pattern values through the map with entries at ``v`` (sorted) of
    colours ``c``, value by value."""
    for i in range(value.shape[0]):
        prev, cur, frac = map_entry(value[i], v)
        for a in range(5):
            out[i, a] = c[prev, a] + frac * (c[cur, a] - c[prev, a])
