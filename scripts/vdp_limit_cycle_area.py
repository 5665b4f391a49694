#!/usr/bin/env python3
"""Reference for tests/analysis/roa_sampling_test.cc: the area enclosed by the Van der Pol limit
cycle (the basin of the origin of the reversed-time oscillator is the cycle's interior).

Van der Pol: x' = y, y' = mu (1 - x^2) y - x. The cycle is found by integrating forward from
(2, 0) for 50 periods (it attracts at rate ~exp(-mu T) per period), then one period is integrated
with the area integral A' = x y' (Green: A = closed integral of x dy, counter-clockwise; the flow
runs clockwise, so the sign is flipped). The period ends at the next crossing of the
section y = 0, x > 0 (y going from + to -), landed on exactly with Henon's trick (one RK4 step in y as the independent
variable). Fixed-step classical RK4; the script prints the area for two step sizes h and h/2 and
their Richardson extrapolation, whose difference from the finer value bounds the error.

Usage: /usr/bin/python3 scripts/vdp_limit_cycle_area.py > tests/data/roa/vdp_area.txt
Pure Python (no numpy needed); runs in a few seconds.
"""
import math
import sys


def field(mu, s):
    x, y, a, t = s
    dy = mu * (1.0 - x * x) * y - x
    return (y, dy, x * dy, 1.0)


def rk4(f, s, h):
    k1 = f(s)
    k2 = f(tuple(si + 0.5 * h * ki for si, ki in zip(s, k1)))
    k3 = f(tuple(si + 0.5 * h * ki for si, ki in zip(s, k2)))
    k4 = f(tuple(si + h * ki for si, ki in zip(s, k3)))
    return tuple(si + h / 6.0 * (a + 2 * b + 2 * c + d) for si, a, b, c, d in zip(s, k1, k2, k3, k4))


def henon(mu, s, target_y):
    """One RK4 step in y (Henon 1982): d(x, y, a, t)/dy = f / y'. Lands on y = target_y."""
    def g(z):
        f = field(mu, z)
        return tuple(fi / f[1] for fi in f)
    return rk4(g, s, target_y - s[1])


def crossings(mu, s, h, count):
    """Integrates until `count` crossings of y = 0 from above (y: + -> -) with x > 0; returns the
    state on each crossing (clockwise flow: on the right half, y goes from + to -)."""
    f = lambda z: field(mu, z)
    out = []
    while len(out) < count:
        n = rk4(f, s, h)
        if s[1] > 0.0 and n[1] <= 0.0 and s[0] > 0.0:
            c = henon(mu, s, 0.0)
            out.append(c)
        s = n
    return out, s


def area(mu, h):
    s = (2.0, 0.0, 0.0, 0.0)
    # converge onto the cycle
    cs, _ = crossings(mu, s, h, 50)
    start = (cs[-1][0], 0.0, 0.0, 0.0)
    # one period from the section, area integral from zero
    f = lambda z: field(mu, z)
    s = start
    # leave the section first
    s = rk4(f, s, h)
    while True:
        n = rk4(f, s, h)
        if s[1] > 0.0 and n[1] <= 0.0 and s[0] > 0.0:
            c = henon(mu, s, 0.0)
            return -c[2], c[3], c[0], start[0]
        s = n


def main():
    mu = float(sys.argv[1]) if len(sys.argv) > 1 else 1.0
    h = 2e-3
    a1, T1, x1, x0 = area(mu, h)
    a2, T2, x2, _ = area(mu, h / 2)
    rich = a2 + (a2 - a1) / 15.0  # RK4: error ~ h^4
    print(f"# Van der Pol mu = {mu}: area inside the limit cycle (scripts/vdp_limit_cycle_area.py)")
    print(f"# h = {h}: area {a1:.12f} period {T1:.12f}; h/2: area {a2:.12f} period {T2:.12f}")
    print(f"# section return x: {x2:.12f} (start {x0:.12f}); |area(h) - area(h/2)| = {abs(a1 - a2):.3e}")
    print(f"mu {mu}")
    print(f"area {rich:.10f}")
    print(f"period {T2:.10f}")
    print(f"error_bound {max(abs(a1 - a2), 1e-12):.3e}")


if __name__ == "__main__":
    main()
