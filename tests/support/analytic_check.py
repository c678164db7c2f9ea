#!/usr/bin/python3
"""Conformity of a planar triangle mesh to an analytic metric given as `aniso metric --sizes H1 H2
--angle THETA` expressions, measured as the benchmark protocol's checker does it (not with the
metric sampled at the vertices): edge lengths integrated along each edge with 5 Gauss-Legendre
points of the analytic metric, the mean-ratio quality in the metric at each triangle's centroid,
and the element count over the metric's complexity estimate (4/sqrt(3) * integral of sqrt(det M),
by a 7-point rule on the triangles). Also the best quality a corner of the unit square allows
(its two sides fixed: the isosceles triangle with the corner's angle in the metric).

Usage: analytic_check.py MESH H1 H2 THETA   (expressions of x, y in aniso's syntax)
Prints one JSON object: elements, in_band, q_min, q_mean, over_estimate, corner_q_bound.
"""
import json
import math
import sys

import numpy as np


def read_medit(path):
    w = open(path).read().split()
    i = w.index("Vertices"); n = int(w[i + 1])
    xy = np.array(w[i + 2: i + 2 + 3 * n], float).reshape(n, 3)[:, :2]
    j = w.index("Triangles"); m = int(w[j + 1])
    tri = np.array(w[j + 2: j + 2 + 4 * m], int).reshape(m, 4)[:, :3] - 1
    return xy, tri


def compile_expr(text):
    ns = {"abs": np.abs, "min": np.minimum, "max": np.maximum, "sqrt": np.sqrt, "hypot": np.hypot,
          "atan2": np.arctan2, "atan": np.arctan, "sin": np.sin, "cos": np.cos, "exp": np.exp,
          "tanh": np.tanh, "pi": math.pi}
    code = compile(text.replace("^", "**"), "<expr>", "eval")
    return lambda p: np.broadcast_to(eval(code, dict(ns, x=p[:, 0], y=p[:, 1])), (len(p),)).astype(float)


def main():
    mesh, e1, e2, et = sys.argv[1:5]
    xy, tri = read_medit(mesh)
    h1, h2, th = compile_expr(e1), compile_expr(e2), compile_expr(et)

    def metric(p):
        a, b, t = h1(p), h2(p), th(p)
        c, s = np.cos(t), np.sin(t)
        l1, l2 = 1 / a**2, 1 / b**2
        return np.stack([l1 * c * c + l2 * s * s, (l1 - l2) * c * s, l1 * s * s + l2 * c * c], 1)

    def quad_len2(m, e):
        return m[:, 0] * e[:, 0] ** 2 + 2 * m[:, 1] * e[:, 0] * e[:, 1] + m[:, 2] * e[:, 1] ** 2

    edges = np.unique(np.sort(np.concatenate([tri[:, [0, 1]], tri[:, [1, 2]], tri[:, [2, 0]]]), 1), axis=0)
    p, q = xy[edges[:, 0]], xy[edges[:, 1]]
    gx, gw = np.polynomial.legendre.leggauss(5)
    length = np.zeros(len(edges))
    for t, w in zip(0.5 * (gx + 1), 0.5 * gw):
        length += w * np.sqrt(quad_len2(metric(p + t * (q - p)), q - p))
    a, b, c = xy[tri[:, 0]], xy[tri[:, 1]], xy[tri[:, 2]]
    m = metric((a + b + c) / 3)
    area = 0.5 * np.abs((b - a)[:, 0] * (c - a)[:, 1] - (b - a)[:, 1] * (c - a)[:, 0])
    det = np.sqrt(m[:, 0] * m[:, 2] - m[:, 1] ** 2)
    qual = 4 * math.sqrt(3) * det * area / (quad_len2(m, b - a) + quad_len2(m, c - b) + quad_len2(m, a - c))
    # complexity: the 7-point degree-5 rule on every triangle
    r = [(1 / 3, 1 / 3, 0.225)]
    for al, wt in ((0.0597158717, 0.1323941527), (0.7974269853, 0.1259391805)):
        be = (1 - al) / 2
        r += [(al, be, wt), (be, al, wt), (be, be, wt)]
    cplx = 0.0
    for l1, l2, wt in r:
        mm = metric(l1 * a + l2 * b + (1 - l1 - l2) * c)
        cplx += wt * np.sum(area * np.sqrt(mm[:, 0] * mm[:, 2] - mm[:, 1] ** 2))
    corner = 1.0
    for cx, cy in ((0, 0), (1, 0), (0, 1), (1, 1)):
        mc = metric(np.array([[cx, cy]], float))[0]
        ang = math.acos(min(1.0, abs(mc[1]) / math.sqrt(mc[0] * mc[2])))
        if ang < math.pi / 3:
            corner = min(corner, 4 * math.sqrt(3) * 0.5 * math.sin(ang) / (2 + 4 * math.sin(ang / 2) ** 2))
    print(json.dumps({"elements": len(tri), "in_band": float(np.mean((length >= 2**-0.5) & (length <= 2**0.5))),
                      "q_min": float(qual.min()), "q_mean": float(qual.mean()),
                      "over_estimate": len(tri) / (4 / math.sqrt(3) * cplx), "corner_q_bound": corner}))


main()
