"""POV-Ray's polynomial solver: real roots of a polynomial in one variable (kernel code).

A ray crossing a polynomial surface of order n is a polynomial of order n
in the ray's parameter t.  POV-Ray solves it in one of two ways, and an
image matches POV-Ray's only if its roots do, errors included:

* **in closed form** up to order four: the quadratic formula, the cubic by
  Cardano's formula or the trigonometric form of its three real roots, the
  quartic by Ferrari's method through one root of its resolvent cubic, with
  POV-Ray's tolerances deciding when a discriminant counts as zero;
* **by a Sturm sequence** (``sturm``, any order above four, and a quartic
  whose coefficients differ by more than 10^12): the number of sign changes
  along the sequence, at two values of t, counts the distinct roots between
  them.  The interval [0, 10^7] is halved until each piece holds one root,
  which regula falsi then finds (bisection where that fails).  Only roots
  in front of the ray's origin are found this way.

Coefficients are in POV-Ray's order, the highest power first:
``c[0] t^n + c[1] t^(n-1) + ... + c[n]``.  The constants are POV-Ray's
(polysolv.cpp); the three fudge factors were tuned there for IEEE doubles.
"""
import math

import numpy as np

from .compiled.jit import kernel

MAX_ORDER = 35              # the highest order POV-Ray accepts
SMALL_ENOUGH = 1e-10        # a coefficient (or discriminant) this small is zero
RELERROR = 1e-12            # the relative error a root is found to
MAX_ITERATIONS = 50         # of regula falsi and of each bisection
MAX_DISTANCE = 1e7          # the Sturm search looks for roots in [0, MAX_DISTANCE]
DIFFICULT = 1e12            # a quartic whose coefficients' ratio exceeds this goes to Sturm
NEARLY_SQUARE = 1e-5        # how far below zero the quartic's d1 may be and still count as zero
TWO_PI_3 = 2.0943951023931954923084
FOUR_PI_3 = 4.1887902047863909846168


# -- closed forms -------------------------------------------------------------------------

@kernel
def solve_quadratic(c, at, roots):
    """Real roots of c[at] t^2 + c[at+1] t + c[at+2] into ``roots``; their count.

    A discriminant within SMALL_ENOUGH of zero gives one (double) root."""
    a, b, k = c[at], -c[at + 1], c[at + 2]
    if a == 0.0:
        if b == 0.0:
            return 0
        roots[0] = k / b
        return 1
    b /= a
    k /= a
    d = b * b - 4.0 * k
    if d > -SMALL_ENOUGH and d < SMALL_ENOUGH:
        roots[0] = 0.5 * b
        return 1
    if d < 0.0:
        return 0
    d = math.sqrt(d)
    roots[0] = (b + d) / 2.0
    roots[1] = (b - d) / 2.0
    return 2


@kernel
def solve_cubic(c, at, roots):
    """Real roots of the cubic c[at..at+3]: three by the trigonometric form, else one by Cardano's."""
    a0 = c[at]
    if a0 == 0.0:
        return solve_quadratic(c, at + 1, roots)
    if a0 != 1.0:
        a1, a2, a3 = c[at + 1] / a0, c[at + 2] / a0, c[at + 3] / a0
    else:
        a1, a2, a3 = c[at + 1], c[at + 2], c[at + 3]
    a1_squared = a1 * a1
    q = (a1_squared - 3.0 * a2) / 9.0
    r = (a1 * (a1_squared - 4.5 * a2) + 13.5 * a3) / 27.0
    q_cubed = q * q * q
    r_squared = r * r
    d = q_cubed - r_squared
    shift = a1 / 3.0
    if d >= 0.0:
        theta = math.acos(r / math.sqrt(q_cubed)) / 3.0
        s = -2.0 * math.sqrt(q)
        roots[0] = s * math.cos(theta) - shift
        roots[1] = s * math.cos(theta + TWO_PI_3) - shift
        roots[2] = s * math.cos(theta + FOUR_PI_3) - shift
        return 3
    s = math.pow(math.sqrt(r_squared - q_cubed) + abs(r), 1.0 / 3.0)
    if r < 0:
        roots[0] = (s + q / s) - shift
    else:
        roots[0] = -(s + q / s) - shift
    return 1


@kernel
def solve_quartic(c, at, roots):
    """Real roots of the quartic c[at..at+4] by Ferrari's method (POV-Ray's form of it)."""
    c0 = c[at]
    if c0 != 1.0:
        c1, c2, c3, c4 = c[at + 1] / c0, c[at + 2] / c0, c[at + 3] / c0, c[at + 4] / c0
    else:
        c1, c2, c3, c4 = c[at + 1], c[at + 2], c[at + 3], c[at + 4]
    # the depressed quartic y^4 + p y^2 + q y + r (t = y - c1/4) and its resolvent cubic
    c1_squared = c1 * c1
    p = -0.375 * c1_squared + c2
    q = 0.125 * c1_squared * c1 - 0.5 * c1 * c2 + c3
    r = -0.01171875 * c1_squared * c1_squared + 0.0625 * c1_squared * c2 - 0.25 * c1 * c3 + c4
    cubic = np.empty(4)
    cubic[0], cubic[1], cubic[2], cubic[3] = 1.0, -0.5 * p, -r, 0.5 * r * p - 0.125 * q * q
    resolvent = np.empty(3)
    if solve_cubic(cubic, 0, resolvent) == 0:
        return 0
    z = resolvent[0]
    d1 = 2.0 * z - p
    if d1 < 0.0:
        if d1 > -SMALL_ENOUGH:
            d1 = 0.0
        else:
            return 0
    if d1 < SMALL_ENOUGH:
        d2 = z * z - r
        if d2 < 0.0:
            return 0
        d2 = math.sqrt(d2)
    else:
        d1 = math.sqrt(d1)
        d2 = 0.5 * q / d1
    # the quartic is the product of two quadratics
    q1 = d1 * d1
    q2 = -0.25 * c1
    n = 0
    p = q1 - 4.0 * (z - d2)
    if p == 0:
        roots[n] = -0.5 * d1 - q2
        n += 1
    elif p > 0:
        p = math.sqrt(p)
        roots[n] = -0.5 * (d1 + p) + q2
        roots[n + 1] = -0.5 * (d1 - p) + q2
        n += 2
    p = q1 - 4.0 * (z + d2)
    if p == 0:
        roots[n] = 0.5 * d1 - q2
        n += 1
    elif p > 0:
        p = math.sqrt(p)
        roots[n] = 0.5 * (d1 + p) + q2
        roots[n + 1] = 0.5 * (d1 - p) + q2
        n += 2
    return n


@kernel
def difficult(c, at, n):
    """Whether the closed-form quartic would lose roots: a coefficient 10^12 times smaller than
    the one POV-Ray takes for the biggest.  (POV-Ray keeps the biggest's sign, so after a
    negative one every later coefficient replaces it; the same choice is made here.)"""
    biggest = 0.0
    for i in range(n + 1):
        if abs(c[at + i]) > biggest:
            biggest = c[at + i]
    if biggest == 0.0:
        return False
    for i in range(n + 1):
        if c[at + i] != 0.0 and abs(biggest / c[at + i]) > DIFFICULT:
            return True
    return False


# -- Sturm sequences ----------------------------------------------------------------------
# A sequence is a 2-d array: row k holds polynomial k's coefficients, lowest power first,
# and ``order[k]`` its order.

@kernel(inline=True)
def evaluate(x, n, coefficients):
    """The polynomial of order n (coefficients lowest power first) at x, by Horner's rule."""
    v = coefficients[n]
    for i in range(n - 1, -1, -1):
        v = v * x + coefficients[i]
    return v


@kernel
def remainder(sequence, order, u, v, r):
    """Row r := the remainder of row u divided by row v (v's leading coefficient taken as +-1);
    its order, small coefficients dropped."""
    sequence[r, :] = sequence[u, :]
    ou, ov = order[u], order[v]
    if sequence[v, ov] < 0.0:
        for k in range(ou - ov - 1, -1, -2):
            sequence[r, k] = -sequence[r, k]
        for k in range(ou - ov, -1, -1):
            for j in range(ov + k - 1, k - 1, -1):
                sequence[r, j] = -sequence[r, j] - sequence[r, ov + k] * sequence[v, j - k]
    else:
        for k in range(ou - ov, -1, -1):
            for j in range(ov + k - 1, k - 1, -1):
                sequence[r, j] -= sequence[r, ov + k] * sequence[v, j - k]
    k = ov - 1
    while k >= 0 and abs(sequence[r, k]) < SMALL_ENOUGH:
        sequence[r, k] = 0.0
        k -= 1
    order[r] = k if k > 0 else 0
    return order[r]


@kernel
def build_sturm(sequence, order, n):
    """Rows 1.. := the Sturm sequence of row 0 (order n); the index of its last row."""
    order[0] = n
    order[1] = n - 1
    f = abs(sequence[0, n] * n)
    for i in range(1, n + 1):
        sequence[1, i - 1] = sequence[0, i] * i / f
    last = 2
    while remainder(sequence, order, last - 2, last - 1, last) != 0:
        f = -abs(sequence[last, order[last]])
        for k in range(order[last], -1, -1):
            sequence[last, k] /= f
        last += 1
    sequence[last, 0] = -sequence[last, 0]
    return last


@kernel
def sign_changes(sequence, order, last, x):
    """The sign changes along the sequence at x (a zero counts as one)."""
    changes = 0
    previous = evaluate(x, order[0], sequence[0])
    for k in range(1, last + 1):
        f = evaluate(x, order[k], sequence[k])
        if previous == 0.0 or previous * f < 0:
            changes += 1
        previous = f
    return changes


@kernel
def positive_roots_seen(sequence, order, last):
    """Sign changes at t = 0 minus those at +infinity, read from the coefficients."""
    at_infinity = 0
    at_zero = 0
    previous = sequence[0, order[0]]
    for k in range(1, last + 1):
        f = sequence[k, order[k]]
        if previous == 0.0 or previous * f < 0:
            at_infinity += 1
        previous = f
    previous = sequence[0, 0]
    for k in range(1, last + 1):
        f = sequence[k, 0]
        if previous == 0.0 or previous * f < 0:
            at_zero += 1
        previous = f
    return at_zero - at_infinity


@kernel
def regula_falsi(n, coefficients, a, b, roots, at):
    """A root of the polynomial (order n, lowest power first) in [a, b] into roots[at], by the
    Illinois variant of regula falsi; False when the ends have one sign or it does not settle."""
    fa = evaluate(a, n, coefficients)
    fb = evaluate(b, n, coefficients)
    if fa * fb > 0.0:
        return False
    if abs(fa) < SMALL_ENOUGH:
        roots[at] = a
        return True
    if abs(fb) < SMALL_ENOUGH:
        roots[at] = b
        return True
    previous = fa
    for _ in range(MAX_ITERATIONS):
        x = (fb * a - fa * b) / (fb - fa)
        fx = evaluate(x, n, coefficients)
        if abs(x) > RELERROR:
            if abs(fx / x) < RELERROR:
                roots[at] = x
                return True
        elif abs(fx) < RELERROR:
            roots[at] = x
            return True
        if (fa < 0) == (fx < 0):
            a, fa = x, fx
            if previous * fx > 0:
                fb /= 2
        else:
            b, fb = x, fx
            if previous * fx > 0:
                fa /= 2
        if abs(b - a) < RELERROR:
            roots[at] = x
            return True
        previous = fx
    return False


@kernel(inline=True)
def settled(lo, hi, mid):
    """Whether [lo, hi] is narrow enough around mid to call mid a root."""
    if abs(mid) > RELERROR:
        return abs((hi - lo) / mid) < RELERROR
    return abs(hi - lo) < RELERROR


@kernel
def isolate(sequence, order, last, lo, hi, at_lo, at_hi, roots):
    """The roots in [lo, hi], where the sign changes are ``at_lo`` and ``at_hi``; their count.

    Pieces holding several roots are halved (the left piece's roots first); a piece holding
    one is handed to regula falsi, or bisected when that fails.  A piece whose count
    contradicts its ends (rounding in the sequence) is given up, as POV-Ray gives it up.
    """
    pieces = np.empty((order[0] + 2, 4))
    pieces[0, 0], pieces[0, 1], pieces[0, 2], pieces[0, 3] = lo, hi, at_lo, at_hi
    waiting = 1
    found = 0
    while waiting > 0:
        waiting -= 1
        lo, hi = pieces[waiting, 0], pieces[waiting, 1]
        at_lo, at_hi = int(pieces[waiting, 2]), int(pieces[waiting, 3])
        if at_lo - at_hi == 1 and regula_falsi(order[0], sequence[0], lo, hi, roots, found):
            found += 1
            continue
        mid = lo
        for _ in range(MAX_ITERATIONS):
            mid = (lo + hi) / 2
            at_mid = sign_changes(sequence, order, last, mid)
            if at_mid < at_hi or at_mid > at_lo:
                break
            if settled(lo, hi, mid):
                roots[found] = mid
                found += 1
                break
            left, right = at_lo - at_mid, at_mid - at_hi
            if at_lo - at_hi != 1 and left != 0 and right != 0:
                # the right piece waits below the left one, which is taken next
                pieces[waiting, 0], pieces[waiting, 1], pieces[waiting, 2], pieces[waiting, 3] = mid, hi, at_mid, at_hi
                pieces[waiting + 1, 0], pieces[waiting + 1, 1] = lo, mid
                pieces[waiting + 1, 2], pieces[waiting + 1, 3] = at_lo, at_mid
                waiting += 2
                break
            if left == 0:
                lo = mid
            else:
                hi = mid
        else:
            roots[found] = mid         # too many halvings: the last midpoint
            found += 1
    return found


@kernel
def sturm_roots(c, at, n, roots):
    """The roots in [0, MAX_DISTANCE] of the polynomial c[at..at+n] (highest power first)."""
    sequence = np.zeros((n + 1, n + 1))
    order = np.zeros(n + 1, np.int64)
    for i in range(n + 1):
        sequence[0, n - i] = c[at + i] / c[at]
    last = build_sturm(sequence, order, n)
    if positive_roots_seen(sequence, order, last) == 0:
        return 0
    at_lo = sign_changes(sequence, order, last, 0.0)
    at_hi = sign_changes(sequence, order, last, MAX_DISTANCE)
    if at_lo - at_hi == 0:
        return 0
    return isolate(sequence, order, last, 0.0, MAX_DISTANCE, at_lo, at_hi, roots)


# -- the dispatch ------------------------------------------------------------------------------

@kernel
def solve(c, n, sturm, epsilon, roots):
    """The real roots of c[0] t^n + ... + c[n] into ``roots``, as POV-Ray's Solve_Polynomial finds
    them; their count (unsorted).

    Leading coefficients below SMALL_ENOUGH are dropped first.  A cubic or quartic whose
    constant term is below ``epsilon`` times the linear one (a root at t = 0, the surface
    the ray starts on) is solved one order lower.
    """
    at = 0
    while abs(c[at]) < SMALL_ENOUGH and at < n:
        at += 1
    n -= at
    if n == 1:
        if c[at] != 0.0:
            roots[0] = -c[at + 1] / c[at]
            return 1
        return 0
    if n == 2:
        return solve_quadratic(c, at, roots)
    if n == 3:
        if epsilon > 0.0 and c[at + 2] != 0.0 and abs(c[at + 3] / c[at + 2]) < epsilon:
            return solve_quadratic(c, at, roots)
        return sturm_roots(c, at, 3, roots) if sturm else solve_cubic(c, at, roots)
    if n == 4:
        if epsilon > 0.0 and c[at + 3] != 0.0 and abs(c[at + 4] / c[at + 3]) < epsilon:
            return sturm_roots(c, at, 3, roots) if sturm else solve_cubic(c, at, roots)
        if sturm or difficult(c, at, 4):
            return sturm_roots(c, at, 4, roots)
        return solve_quartic(c, at, roots)
    if n > 4:
        return sturm_roots(c, at, n, roots)
    return 0
