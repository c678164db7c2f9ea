#!/usr/bin/python3
"""How close can HDE's sizing come to a Hessian metric's? A 1D continuous-mesh model.

Issues 4 and 5 ask for HDE meshes whose error is within 1.5x (interpolation, L2) or 2x (e_tot, an
L2 norm squared) of Aniso's Hessian-metric meshes at the same element count. This script measures
what the two *sizing rules* give when everything else is ideal, so that the gap of the real meshes
can be told apart from the implementation:

  * a mesh of [a, b] is an element size h(x); its count is N = integral of dx / h;
  * the P1 interpolant of f on an element of size h errs by f''(x - x0)(x1 - x)/2, so the squared L2
    error is the integral of (f'' h^2)^2 / 120;
  * metric sizing: the L2-optimal h proportional to |f''|^(-2/5), capped at the domain length and
    graded with the gradation of `aniso adapt --function`, 1.5 (dh/dx <= ln 1.5), scaled to N;
  * HDE sizing: unit edges on the lifted curve (x, s_f f, s_g f') in R^3, i.e.
    h = L / sqrt(1 + s_f^2 f'^2 + s_g^2 f''^2), scaled to N -- with s_f and s_g chosen by an
    oracle: the pair with the smallest error over a 40 x 40 logarithmic grid, refined around the
    best (the papers and Aniso tie the two together; freeing them can only help HDE).

The ratio printed is HDE's L2 error over the metric's at equal N. HDE's shape does not depend on
N (L only scales it), the graded metric's does, so the ratio grows with N. It is a model of the
sizing rules, not a bound on 2D meshes: those add a tangential penalty for HDE (G >= I caps an
element's length along a straight layer at L, where the metric stretches it across the domain:
f2's measured ratio is 10^3) and depart from the ideal metric sizing in their own ways (the
circle front's measured ratios, 1.95 at N = 4000 and 2.6 at 16000, are below this model's).

Usage: bench/hde_sizing_model.py [--section]   (--section: write the "hde-sizing-model" section
of bench/RESULTS.md through bench/update_section.py; needs python3-numpy)
"""
import os
import subprocess
import sys

import numpy as np


def graded(h, x, rate):
    """The largest size field <= h whose slope is at most `rate` (both sweeps in closed form)."""
    fwd = rate * x + np.minimum.accumulate(h - rate * x)
    bwd = -rate * x + np.minimum.accumulate((h + rate * x)[::-1])[::-1]
    return np.minimum(h, np.minimum(fwd, bwd))


def l2_error(h, f2, w, n):
    """L2 interpolation error of the size field h scaled to n elements."""
    h = h * np.sum(w / h) / n
    return np.sqrt(np.sum(w * (f2 * h * h) ** 2) / 120.0)


def metric_error(x, f2, w, n, hgrad=1.5):
    length = x[-1] - x[0]
    shape = np.maximum(np.abs(f2), 1e-300) ** -0.4

    def sizes(c):
        return graded(np.minimum(c * shape, length), x, np.log(hgrad))

    lo, hi = 1e-12, 1e6  # bisection on the scale: the cap and the gradation are not linear in it
    for _ in range(200):
        c = np.sqrt(lo * hi)
        if np.sum(w / sizes(c)) > n:
            lo = c
        else:
            hi = c
    h = sizes(c)
    return np.sqrt(np.sum(w * (f2 * h * h) ** 2) / 120.0)


def hde_error(f1, f2, w, n):
    def search(sfs, sgs, best):
        for sf in sfs:
            for sg in sgs:
                if sf == 0.0 and sg == 0.0:
                    continue
                e = l2_error(1.0 / np.sqrt(1.0 + (sf * f1) ** 2 + (sg * f2) ** 2), f2, w, n)
                if e < best[0]:
                    best = (e, sf, sg)
        return best

    best = search(np.concatenate([[0.0], np.logspace(-5, 3, 39)]),
                  np.concatenate([[0.0], np.logspace(-8, 1, 39)]), (np.inf, 0.0, 0.0))
    # One grid step is a factor 1.6; refine to 1.05 around the best pair (a zero stays zero).
    near = lambda s: [s] if s == 0.0 else s * np.logspace(-0.21, 0.21, 9)
    return search(near(best[1]), near(best[2]), best)


def tanh_layer(k):
    # Resolve the layer core (width ~1/k) and the flanks with enough points for any k.
    core = np.linspace(-20.0 / k, 20.0 / k, 200001)
    x = np.unique(np.concatenate([np.linspace(-0.5, 0.5, 100001), core[np.abs(core) < 0.5]]))
    u = np.clip(k * x, -300, 300)
    sech2 = 1.0 / np.cosh(u) ** 2
    return x, k * sech2, -2.0 * k * k * np.tanh(u) * sech2


def main():
    cases = [("tanh(10 x), [-1/2, 1/2]", tanh_layer(10.0)),
             ("tanh(50 x) (the circle front's profile)", tanh_layer(50.0)),
             ("tanh(60 x) (f2's layers)", tanh_layer(60.0)),
             ("tanh(1000 x) (a layer as thin as issue 5's)", tanh_layer(1000.0))]
    rows = ["Written by `bench/hde_sizing_model.py` (a model, not a timing): 1D continuous meshes, "
            "L2 interpolation error of the best HDE sizing (oracle scales s_f, s_g) over that of the "
            "L2-optimal Hessian sizing (hmax = domain, hgrad 1.5), at equal element counts N.", "",
            "| profile | N = 40 | N = 80 | N = 160 |", "|---|---|---|---|"]
    for name, (x, f1, f2) in cases:
        w = np.gradient(x)
        cells = []
        for n in (40.0, 80.0, 160.0):
            e_hde, sf, sg = hde_error(f1, f2, w, n)
            cells.append(f"{e_hde / metric_error(x, f2, w, n):.2f}")
            print(f"{name}: N={n:g} ratio {cells[-1]} (s_f {sf:.3g}, s_g {sg:.3g})", file=sys.stderr)
        rows.append(f"| {name} | " + " | ".join(cells) + " |")
    table = "\n".join(rows) + "\n"
    print(table)
    if "--section" in sys.argv:
        here = os.path.dirname(os.path.abspath(__file__))
        subprocess.run([sys.executable, os.path.join(here, "update_section.py"), "hde-sizing-model"],
                       input=table, text=True, check=True)


if __name__ == "__main__":
    main()
