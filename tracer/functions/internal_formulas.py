"""The formulas of POV-Ray 3.7's internal functions, as data: (number, name, parameters, formula).

Each formula follows POV-Ray's own computation step by step (source/backend/
vm/fnintern.cpp), in the same order of operations, so that values match to
the last bits: its integer divisions that are 0 (f_enneper's 2/3) stay 0, its
quirks stay (f_kampyle_of_eudoxus_2d's P1*P2).  ``tracer.functions.internal``
registers them; the names and the parameters after x, y, z are functions.inc's.
A formula's lines name parts (``r = ...``); ``clip(v)`` below is POV-Ray's
``min(10, max(v, -10))``.
"""
from __future__ import annotations


def _clip(v: str) -> str:
    return f"min(10, max({v}, -10))"


SQUARES = "x2 = x*x; y2 = y*y; z2 = z*z"

# ROT2D: the 2-D curves turned into surfaces of revolution (when p > 0) about y, at distance d,
# the cross-section rotated by ang degrees.  x2 there is x*x of the unrotated point.
HELPERS = [
    ("rot2d_x", "x y z p d ang",
     "u = sqrt(x*x + z*z) - d; th = ang*deg\n"
     "(u*cos(th) - y*sin(th)) if p > 0 else x"),
    ("rot2d_y", "x y z p d ang",
     "u = sqrt(x*x + z*z) - d; th = ang*deg\n"
     "(u*sin(th) + y*cos(th)) if p > 0 else y"),
    # the x of a point on the y axis moved off it (POV-Ray does so before its atan2)
    ("off_axis_x", "x z e", "e if x == 0 and z == 0 else x"),
    # f_helix1/f_helix2/f_spiral's cross-sections by p: 1 a circle, 0 a square, else a superellipse
    ("cross_section", "u v p",
     "t = 2 / p\n"
     "sqrt(u*u + v*v) if p == 1 else (pow(pow(abs(u), t) + pow(abs(v), t), p*0.5) if p != 0 "
     "else max(abs(u), abs(v)))"),
    ("hex_fold_x", "x y",
     "a = abs(mod(abs(x), sqrt(3)) - sqrt(3)/2); b = abs(mod(abs(y), 3) - 1.5)\n"
     "c = sqrt(3)/2 - a; d = 1.5 - b\n"
     "c if a*a + b*b > c*c + d*d else a"),
    ("hex_fold_y", "x y",
     "a = abs(mod(abs(x), sqrt(3)) - sqrt(3)/2); b = abs(mod(abs(y), 3) - 1.5)\n"
     "c = sqrt(3)/2 - a; d = 1.5 - b\n"
     "d if a*a + b*b > c*c + d*d else b"),
    # f_quantum of the distance r from the y axis (a call, so that the stack machine computes r once)
    ("quantum_of", "r y",
     "th = cos(atan2(r, y)); q = sqrt(r*r + y*y)*2\n"
     "t = q*q*exp(-q*0.33333333)*(3*th*th - 1)\n"
     "(t*t - 12)*(-0.1)"),
    ("mesh1_strand", "u p w v",
     "a = mod(u, p*2); a = a + p*2 if a < 0 else a; a = abs(a - p)*w\n"
     "-sqrt(v*v + a*a)"),
]


def _turned(name: str, params: str, body: str, p: str, d: str, ang: str):
    """(helper, entry formula) for a function computed on the ROT2D-turned point X, Y
    (x2 = X*X, y2 = Y*Y there)."""
    core = (f"_{name}", f"X Y {params}", f"x2 = X*X; y2 = Y*Y\n{body}")
    call = f"_{name}(rot2d_x(x, y, z, {p}, {d}, {ang}), rot2d_y(x, y, z, {p}, {d}, {ang}), {', '.join(params.split())})"
    return core, call


_TURNED = [
    # (number, name, parameters, body on X, Y, x2, y2; ROT2D's p, d, angle)
    (0, "f_algbr_cyl1", "P0 P1 P2 P3 P4",
     "r = -(x2*abs(X) - x2 + y2)\n-min(P1, max(P0*r, -P1))", "P2", "P3", "P4"),
    (1, "f_algbr_cyl2", "P0 P1 P2 P3 P4",
     "r = -(2*x2*x2 - 3*x2*Y + y2 - 2*y2*Y + y2*y2)\nmin(P1, max(P0*r, -P1))", "P2", "P3", "P4"),
    (2, "f_algbr_cyl3", "P0 P1 P2 P3 P4",
     "r = -(x2*x2 + x2*y2 - 2*x2*Y - X*y2 + y2)\nmin(P1, max(P0*r, -P1))", "P2", "P3", "P4"),
    (3, "f_algbr_cyl4", "P0 P1 P2 P3 P4",
     "r = -(x2*x2 + y2*y2 + 2*x2*y2 + 3*x2*Y - y2*Y)\nmin(P1, max(P0*r, -P1))", "P2", "P3", "P4"),
    (15, "f_devils_curve_2d", "P0 P1 P2 P3 P4 P5",
     "r = -(x2*(x2 - P1*P1) - y2*(y2 - P2*P2))\n" + _clip("P0*r"), "P3", "P4", "P5"),
    (21, "f_folium_surface_2d", "P0 P1 P2 P3 P4 P5",
     "r = -(y2*(1 + (P2 - 4*P1)*X) + x2*(1 + P2))\n" + _clip("P0*r"), "P3", "P4", "P5"),
    (34, "f_kampyle_of_eudoxus_2d", "P0 P1 P2 P3 P4 P5",
     "r = -(y2 - P2*P2*x2*x2 + P2*P2*P1*P2*x2)\n" + _clip("P0*r"), "P3", "P4", "P5"),
    (39, "f_lemniscate_of_gerono_2d", "P0 P1 P2 P3 P4 P5",
     "r = -(y2 - P2*P2*P1*P1*x2 + P2*P2*x2*x2)\n" + _clip("P0*r"), "P3", "P4", "P5"),
    (50, "f_piriform_2d", "P0 P1 P2 P3 P4 P5 P6",
     "r = -(Y*Y - P1*P3*P3*x2*X - P2*P3*P3*x2*x2)\n" + _clip("P0*r"), "P4", "P5", "P6"),
    (67, "f_strophoid_2d", "P0 P1 P2 P3 P4 P5 P6",
     "r2 = P3*P3; r = -((P2 - X)*y2 - r2*P1*x2 - r2*x2*X)\n" + _clip("P0*r"), "P4", "P5", "P6"),
    (75, "f_witch_of_agnesi_2d", "P0 P1 P2 P3 P4 P5",
     "r = -(P1*P1*Y + x2*Y - P2)\n" + _clip("P0*r"), "P3", "P4", "P5"),
]

FORMULAS = [
    (61, "f_sphere", "P0", "-P0 + sqrt(x*x + y*y + z*z)"),
    (70, "f_torus", "P0 P1", "u = sqrt(x*x + z*z) - P0\n-P1 + sqrt(u*u + y*y)"),
    # POV-Ray's (x < a ? 0 : x - a) and (x > -a ? 0 : -a - x) are max(x - a, 0) and max(-a - x, 0)
    (60, "f_rounded_box", "P0 P1 P2 P3",
     "a = P1 - P0; b = P2 - P0; c = P3 - P0; d = P0 - P1; e = P0 - P2; f = P0 - P3\n"
     "u = max(d - x, x - a, 0); v = max(e - y, y - b, 0); w = max(f - z, z - c, 0)\n"
     "-P0 + sqrt(u*u + v*v + w*w) - 1e-6"),
    # positive inside (1 at the centre): scenes negate it or use a threshold
    (68, "f_superellipsoid", "P0 P1",
     "p = 2 / P0; n = 1 / P1\n"
     "1 - pow(pow(pow(abs(x), p) + pow(abs(y), p), P0*n) + pow(abs(z), 2*n), P1*0.5)"),
    (17, "f_ellipsoid", "P0 P1 P2", "sqrt(x*x*P0*P0 + y*y*P1*P1 + z*z*P2*P2)"),
    (57, "f_r", "", "sqrt(x*x + y*y + z*z)"),
    (69, "f_th", "", "atan2(x, z)"),
    (47, "f_ph", "", "atan2(sqrt(x*x + z*z), y)"),
    (45, "f_paraboloid", "P0", "r = -(x*x - y + z*z)\n" + _clip("P0*r")),
    (23, "f_heart", "P0",
     f"{SQUARES}; q = 2*x2 + y2 + z2 - 1\nr = -(q*q*q - 0.1*x2*z2*z - y2*z2*z)\n" + _clip("P0*r")),
    (10, "f_cross_ellipsoids", "P0 P1 P2 P3",
     f"{SQUARES}\n"
     "r = max(max(exp(-(x2*P0 + y2*P0 + z2)*P1), exp(-(x2*P0 + y2 + z2*P0)*P1)), exp(-(x2 + y2*P0 + z2*P0)*P1))\n"
     "P3 - r*P2"),
    (7, "f_blob2", "P0 P1 P2 P3",
     f"{SQUARES}\nr = exp(-(x2 + y2 + z2)*P1) + exp(-((x - P0)*(x - P0) + y2 + z2)*P1)\nP3 - r*P2"),
    (63, "f_spikes_2d", "P0 P1 P2 P3", "-(P0*cos(P1*x)*cos(P2*z)*exp(-P3*(x*x + z*z)) - y)"),
    (4, "f_bicorn", "P0 P1",
     f"{SQUARES}; q = P1*P1; r2 = x2 + z2 + 2*P1*y - q\nr = y2*(q - (x2 + z2)) - r2*r2\n" + _clip("P0*r")),
    (5, "f_bifolia", "P0 P1",
     "x2 = x*x; z2 = z*z; q = x2 + y*y + z2\nr = -(q*q - P1*(x2 + z2)*y)\n" + _clip("P0*r")),
    (6, "f_blob", "P0 P1 P2 P3 P4",
     "y2 = y*y; z2 = z*z; h = P0*0.5\n"
     "r = min(((x + h)*(x + h) + y2 + z2)*P2*P2, 1)\n"
     "t = min(((x - h)*(x - h) + y2 + z2)*P4*P4, 1)\n"
     "-(P1*(1 - r)*(1 - r) + P3*(1 - t)*(1 - t))"),
    (8, "f_boy_surface", "P0 P1",
     f"{SQUARES}; q = 1 - z; ph = x2 + y2\n"
     "r = P1*(64*q*q*q*z2*z - 48*q*q*z2*(3*x2 + 3*y2 + 2*z2)"
     " + 12*q*z*(27*ph*ph - 24*z2*ph + 36*sqrt(2)*y*z*(y2 - 3*x2) + 4*z2*z2)"
     " + (9*x2 + 9*y2 - 2*z2)*(-81*ph*ph - 72*z2*ph + 108*sqrt(2)*x*z*(x2 - 3*y2) + 4*z2*z2))\n" + _clip("P0*r")),
    (9, "f_comma", "P0",
     "u = off_axis_x(x, z, 0.0001); th = atan2(z, u)\n"
     "r = sqrt((u + P0*0.25)*(u + P0*0.25) + z*z)\n"
     "t = min(z, cos(th*0.5)*P0*0.5 - sqrt((r - P0*0.75)*(r - P0*0.75) + y*y))\n"
     "s = P0*0.5 - sqrt((u - P0*0.5)*(u - P0*0.5) + z*z + y*y)\n"
     "-max(t, s)"),
    (11, "f_crossed_trough", "P0", "r = x*x*z*z - y\n" + _clip("P0*r")),
    (12, "f_cubic_saddle", "P0", "r = -(x*x*x - y*y*y - z)\n" + _clip("P0*r")),
    (13, "f_cushion", "P0",
     f"{SQUARES}\nr = z2*x2 - z2*z2 - 2*z*x2 + 2*z2*z + x2 - z2 - (x2 - z)*(x2 - z) - y2*y2 - 2*x2*y2"
     " - y2*z2 + 2*y2*z + y2\n" + _clip("P0*r")),
    (14, "f_devils_curve", "P0",
     f"{SQUARES}\nr = -(x2*x2 + 2*x2*z2 - 0.36*x2 - y2*y2 + 0.25*y2 + z2*z2)\n" + _clip("P0*r")),
    (16, "f_dupin_cyclid", "P0 P1 P2 P3 P4 P5",
     f"{SQUARES}; r2 = P5*P5; ph = P2*P2; th = P4*P4\n"
     "p1 = ph - th - (P3 + P1)*(P3 + P1); p2 = ph - th - (P3 - P1)*(P3 - P1); p3 = P3*P3; p4 = P1*P1\n"
     "r = -(p1*p2*(x2*x2 + y2*y2 + z2*z2) + 2*(p1*p2*(x2*y2 + x2*z2 + y2*z2))"
     " + 2*r2*((-th - p3 + ph + p4)*(2*x*P3 + 2*y*P4 - r2) - 4*P4*ph*y)*(x2 + y2 + z2)"
     " + 4*r2*r2*(P3*x + P4*y)*(-r2 + P4*y + P3*x) + 4*r2*r2*p4*y2 + r2*r2*r2*r2)\n" + _clip("P0*r")),
    # POV-Ray's 2/3, 1/4, 8/9 and 2/9 here are integer divisions: 0
    (18, "f_enneper", "P0",
     f"{SQUARES}; w = 0.2 if abs(z) < 0.2 else z\n"
     "r = (y2 - x2)/(2*w) + 2*z2/9 + 0\n"
     "r2 = (y2 - x2)/(4*w) - 0*(x2 + y2 + 0*z2) + 0\n"
     "r3 = -(r*r*r - 6*r2*r2)\n" + _clip("P0*r3")),
    (19, "f_flange_cover", "P0 P1 P2 P3",
     f"{SQUARES}\n"
     "r = exp(-(x2*P0 + y2*P0 + z2)*P1) + exp(-(x2*P0 + y2 + z2*P0)*P1) + exp(-(x2 + y2*P0 + z2*P0)*P1)\n"
     "P3 - r*P2"),
    (20, "f_folium_surface", "P0 P1 P2",
     f"{SQUARES}\nr = (y2 + z2)*(1 + (P2 - 4*P1)*x) + x2*(1 + P2)\n" + _clip("P0*r")),
    (22, "f_glob", "P0", "x2 = x*x\nr = 0.5*x2*x2*x + 0.5*x2*x2 - (y*y + z*z)\n" + _clip("P0*r")),
    (24, "f_helical_torus", "P0 P1 P2 P3 P4 P5 P6 P7 P8 P9",
     "q = sqrt(x*x + z*z); u = off_axis_x(x, z, 0.000001)\n"
     "ph = atan2(u, z); a = atan2(q - P0, y); r = sqrt((q - P0)*(q - P0) + y*y)\n"
     "t0 = mod(ph*P1 + a*P2, two_pi); th = t0 + two_pi if t0 < 0 else t0\n"
     "b = cos(atan2((th - pi)*P8, r - P5)*P7 + ph*P9)*P3 + P4\n"
     "c = th - pi\n"
     "-max(P4 + P5 - P0 - q, b - min(sqrt((r - P5)*(r - P5) + c*c*P6), r + P5))"),
    (25, "f_helix1", "P0 P1 P2 P3 P4 P5 P6",
     "r = sqrt(x*x + z*z); u = off_axis_x(x, z, 0.000001)\n"
     "t0 = mod(atan2(z, u)*P0 + y*P1*P0, two_pi); th = t0 + two_pi if t0 < 0 else t0\n"
     "w = (th - pi)/P4/(P1*P0); v = r - P3\n"
     "c = cos(P6*deg); s = sin(P6*deg)\n"
     "e = sqrt(v*v + w*w) if P5 == 1 else cross_section(v*c - w*s, v*s + w*c, P5)\n"
     "-P2 + min(P3 + r, e)"),
    (26, "f_helix2", "P0 P1 P2 P3 P4 P5 P6",
     "c = cos(y*P1); s = sin(y*P1); a = x - P3*c; b = z - P3*s\n"
     "cross_section(a*c + b*s, -a*s + b*c, P5) - P2"),
    (27, "f_hex_x", "P0",
     "a = hex_fold_x(x, y); b = hex_fold_y(x, y)\n"
     "a if atan2(b, a) < pi/6 else cos(pi/3)*a + sin(pi/3)*b"),
    (28, "f_hex_y", "P0",
     "a = hex_fold_x(x, y); b = hex_fold_y(x, y)\n"
     "b if atan2(b, a) < pi/6 else abs(-sin(pi/3)*a + cos(pi/3)*b)"),
    (30, "f_hunt_surface", "P0",
     f"{SQUARES}\nr = -(4*(x2 + y2 + z2 - 13)*(x2 + y2 + z2 - 13)*(x2 + y2 + z2 - 13)"
     " + 27*(3*x2 + y2 - 4*z2 - 12)*(3*x2 + y2 - 4*z2 - 12))\n" + _clip("P0*r")),
    (31, "f_hyperbolic_torus", "P0 P1 P2",
     f"{SQUARES}; ph = P1*P1; th = P2*P2\n"
     "r = -(x2*x2 + 2*x2*y2 - 2*x2*z2 - 2*(ph + th)*x2 + y2*y2 - 2*y2*z2 + 2*(ph - th)*y2 + z2*z2"
     " + 2*(ph + th)*z2 + (ph - th)*(ph - th))\n" + _clip("P0*r")),
    (32, "f_isect_ellipsoids", "P0 P1 P2 P3",
     f"{SQUARES}\n"
     "r = min(min(exp(-(x2*P0 + y2*P0 + z2)*P1), exp(-(x2*P0 + y2 + z2*P0)*P1)), exp(-(x2 + y2*P0 + z2*P0)*P1))\n"
     "P3 - r*P2"),
    (33, "f_kampyle_of_eudoxus", "P0 P1 P2",
     "x2 = x*x\nr = -((y*y + z*z) - P2*P2*x2*x2 + P2*P2*P1*P1*x2)\n" + _clip("P0*r")),
    (35, "f_klein_bottle", "P0",
     f"{SQUARES}; s = x2 + y2 + z2\n"
     "r = -((s + 2*y - 1)*((s - 2*y - 1)*(s - 2*y - 1) - 8*z2) + 16*x*z*(s - 2*y - 1))\n" + _clip("P0*r")),
    (36, "f_kummer_surface_v1", "P0",
     f"{SQUARES}\nr = -(x2*x2 + y2*y2 + z2*z2 - x2 - y2 - z2 - x2*y2 - x2*z2 - y2*z2 + 1)\n" + _clip("P0*r")),
    (37, "f_kummer_surface_v2", "P0 P1 P2 P3",
     f"{SQUARES}\nr = -(x2*x2 + y2*y2 + z2*z2 + P1*(x2 + y2 + z2) + P2*(x2*y2 + x2*z2 + y2*z2)"
     " + P3*x*y*z - 1)\n" + _clip("P0*r")),
    (38, "f_lemniscate_of_gerono", "P0",
     f"{SQUARES}\nr = -(x2*x2 - x2 + y2 + z2)\n" + _clip("P0*r")),
    (40, "f_mesh1", "P0 P1 P2 P3 P4",
     "th = pi/P0; ph = pi/P1\n"
     "t = max(mesh1_strand(x - P0, P0, P2, (y + cos(z*ph)*P3)*P4), mesh1_strand(x, P0, P2, (y - cos(z*ph)*P3)*P4))\n"
     "t = max(mesh1_strand(z, P1, P2, (y + cos(x*th)*P3)*P4), t)\n"
     "-max(mesh1_strand(z - P1, P1, P2, (y - cos(x*th)*P3)*P4), t)"),
    (41, "f_mitre", "P0", f"{SQUARES}\nr = -(4*x2*(x2 + y2 + z2) - y2*(1 - y2 - z2))\n" + _clip("P0*r")),
    (42, "f_nodal_cubic", "P0", "r = -(y*y*y + z*z*z - 6*y*z)\n" + _clip("P0*r")),
    (43, "f_odd", "P0",
     f"{SQUARES}\nr = z2*x2 - z2*z2 - 2*z*x2 + 2*z2*z + x2 - z2 - (x2 - z)*(x2 - z) - y2*y2 - 2*y2*x2"
     " - y2*z2 + 2*y2*z + y2\n" + _clip("P0*r")),
    (44, "f_ovals_of_cassini", "P0 P1 P2 P3",
     f"{SQUARES}; q = x2 + y2 + z2 + P1*P1\nr = -(q*q - P3*P1*P1*(x2 + z2) - P2*P2)\n" + _clip("P0*r")),
    (46, "f_parabolic_torus", "P0 P1 P2",
     f"{SQUARES}; ph = P1*P1; th = P2*P2\n"
     "r = -(x2*x2 + 2*x2*y2 - 2*x2*z - (ph + th)*x2 + y2*y2 - 2*y2*z + (ph - th)*y2 + z2 + (ph + th)*z"
     " + (ph - th)*(ph - th))\n" + _clip("P0*r")),
    (48, "f_pillow", "P0", f"{SQUARES}\nr = x2*x2 + y2*y2 + z2*z2 - (x2 + y2 + z2)\n" + _clip("P0*r")),
    (49, "f_piriform", "P0", "x2 = x*x\nr = -((x2*x2 - x2*x) + y*y + z*z)\n-" + _clip("P0*r")),
    (51, "f_poly4", "P0 P1 P2 P3 P4",
     "y2 = y*y; t = P0 + P1*y + P2*y2 + P3*y2*y + P4*y2*y2\n"
     "-(-5 if t < -5 else t) + sqrt(x*x + z*z)"),
    (53, "f_quantum", "P0",
     "u = off_axis_x(x, z, 1e-6)\nquantum_of(sqrt(u*u + z*z), y)"),
    (54, "f_quartic_paraboloid", "P0", "x2 = x*x; z2 = z*z\nr = -(x2*x2 + z2*z2 - y)\n" + _clip("P0*r")),
    (55, "f_quartic_saddle", "P0", "x2 = x*x; z2 = z*z\nr = -(x2*x2 - z2*z2 - y)\n" + _clip("P0*r")),
    (56, "f_quartic_cylinder", "P0 P1 P2",
     "x2 = x*x; z2 = z*z\nr = -((x2 + z2)*y*y + P2*P2*(x2 + z2) - P2*P2*P1*P1)\n" + _clip("P0*r")),
    (62, "f_spikes", "P0 P1 P2 P3 P4",
     f"{SQUARES}\n"
     "r = exp(-(x2 + y2 + z2)*P3)*P4 - exp(-(x2*P0 + y2*P0 + z2)*P1) - exp(-(x2*P0 + y2 + z2*P0)*P1)"
     " - exp(-(x2 + y2*P0 + z2*P0)*P1)\n"
     "-r*P2"),
    (64, "f_spiral", "P0 P1 P2 P3 P4 P5",
     "u = off_axis_x(x, z, 0.000001); r = sqrt(x*x + z*z) + P0*atan2(z, u)/two_pi\n"
     "v = mod(r, P0) - P0*0.5; t = 2 / P5\n"
     "e = sqrt(v*v + y*y) if P5 == 1 else (pow(pow(abs(v), t) + pow(abs(y), t), 1/t) if P5 != 0"
     " else max(abs(v), abs(y)))\n"
     "q = sqrt(u*u + y*y + z*z)\n"
     "-min(P2 - q, P1 - min(e, q))"),
    (65, "f_steiners_roman", "P0",
     f"{SQUARES}\nr = -(x2*y2 + x2*z2 + y2*z2 + x*y*z)\n" + _clip("P0*r")),
    (66, "f_strophoid", "P0 P1 P2 P3",
     "x2 = x*x; q = P3*P3\nr = -((P2 - x)*(y*y + z*z) - q*P1*x2 - q*x2*x)\n" + _clip("P0*r")),
    (71, "f_torus2", "P0 P1 P2",
     f"{SQUARES}; ph = P1*P1; th = P2*P2\n"
     "r = -(x2*x2 + y2*y2 + z2*z2 + 2*x2*y2 + 2*x2*z2 + 2*y2*z2 - 2*(ph + th)*x2 + 2*(ph - th)*y2"
     " - 2*(ph + th)*z2 + (ph - th)*(ph - th))\n" + _clip("P0*r")),
    (72, "f_torus_gumdrop", "P0",
     f"{SQUARES}\nr = -(4*(x2*x2 + (y2 + z2)*(y2 + z2)) + 17*x2*(y2 + z2) - 20*(x2 + y2 + z2) + 17)\n"
     + _clip("P0*r")),
    (73, "f_umbrella", "P0", "r = -(x*x - y*z*z)\n" + _clip("P0*r")),
    (74, "f_witch_of_agnesi", "P0 P1", "r = -(P1*(y - 1) + (x*x + z*z)*y)\n" + _clip("P0*r")),
    # f_pattern: POV-Ray's pattern functions (function { pattern { } }) run it with their pattern attached;
    # written as internal(77) it has none, and POV-Ray returns 0 (functions.inc does not declare it)
    (77, "f_pattern", "", "0"),
]

for _number, _name, _params, _body, _p, _d, _ang in _TURNED:
    _core, _call = _turned(_name, _params, _body, _p, _d, _ang)
    HELPERS.append(_core)
    FORMULAS.append((_number, _name, _params, _call))
