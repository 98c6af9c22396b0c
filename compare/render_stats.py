"""POV-Ray's end-of-render statistics, in its layout, with the counters povc really keeps.

POV-Ray prints a "Parser Time" block after parsing and a "Render Statistics"
block after the trace (``source/frontend/renderfrontend.cpp``).  povc prints
the same lines where it counts the same thing: the resolution, the pixels,
antialiasing's extra samples, and the parse, photon, radiosity and trace
times.  Where its count differs it says so instead: its ray count includes
shadow rays (POV-Ray's "Rays" does not), and it keeps no count of rays saved,
trace levels reached, or intersection tests by shape, so those lines are left
out.
"""
from __future__ import annotations

RULE = "-" * 76


def duration(label: str, seconds: float) -> str:
    """``  Trace Time:       0 hours  0 minutes  2 seconds (2.345 seconds)`` (label padded as POV-Ray pads it)."""
    millis = int(round(seconds * 1000))
    whole, part = divmod(millis, 1000)
    return (f"  {label + ':':<16}{whole // 3600:3d} hours {whole // 60 % 60:2d} minutes "
            f"{whole % 60:2d} seconds ({whole}.{part:03d} seconds)")


def parser_block(parse_seconds: float) -> str:
    """POV-Ray's "Parser Time" block (povc has no separate bounding phase to time)."""
    return "\n".join([RULE, "Parser Time", duration("Parse Time", parse_seconds),
                      "              using 1 thread(s)", RULE])


def render_block(stats: dict, width: int, height: int) -> str:
    """POV-Ray's "Render Statistics" block from a render's ``stats`` (``tracer.render``)."""
    pixels = width * height
    samples = int(stats.get("samples", 0))
    per_pixel = f"{samples / pixels:.2f}" if pixels else "-"
    trace = stats["seconds"] - stats.get("photon_seconds", 0.0) - stats.get("radiosity_seconds", 0.0)
    threads = f"              using {int(stats.get('workers', 1))} thread(s)"
    lines = [RULE, "Render Statistics", f"Image Resolution {width} x {height}", RULE,
             f"Pixels:  {pixels:15d}   Samples: {samples:15d}   Smpls/Pxl: {per_pixel}",
             f"Rays (shadow rays included, as povc counts them): {stats.get('rays', 'n/a')}",
             RULE, "Render Time:"]
    for key, label, none in (("photon_seconds", "Photon Time", "No photons"),
                             ("radiosity_seconds", "Radiosity Time", "No radiosity")):
        if key in stats:
            lines += [duration(label, stats[key]), threads]
        else:
            lines.append(f"  {label + ':':<18}{none}")
    lines += [duration("Trace Time", max(0.0, trace)), threads]
    return "\n".join(lines)
