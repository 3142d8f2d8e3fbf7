#!/usr/bin/python3
"""Write tests/c/tied_smooth.h and tests/spec/tied_smooth.lua: reference
values, in 45-digit arithmetic (mpmath), for smoothing measured data whose
x repeat: the motorcycle crash data and R's cars (tests/data/, sources
named there).

  /usr/bin/python3 tests/tools/tied_smoothing.py

Provenance only: the tests include the generated numbers.

The objective summed over every observation, sum_i (y_i - S(x_i))^2 +
lam integral S''^2, is that of the distinct knots x_j with weights W_j
(the observations there) and the means ybar_j, plus a constant. Its
minimiser from Reinsch's equations over the distinct knots:
    (R + lam Q^T W^-1 Q) gamma = Q^T ybar,  v = ybar - lam W^-1 Q gamma,
the smoothing matrix of the means H = I - lam W^-1 Q M^-1 Q^T (M the
pentadiagonal matrix on the left), so tr H and the leverage H_jj; an
observation's leverage is H_jj / W_j (its share of its knot's). Then
    gcv = n RSS / (n - tr H)^2,  cv = sum_i ((y_i - v_j) / (1 - H_jj/W_j))^2
over the n observations; the lambda with tr H = k (a bracketing root
finder on log lambda) and the lambda minimising cv (golden section on log
lambda to 1e-12).
"""
import csv
import os

import mpmath as mp

mp.mp.dps = 45
ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")


def read(name):
    with open(os.path.join(ROOT, "tests", "data", name)) as f:
        rows = [r for r in csv.reader(line for line in f
                                      if not line.startswith("#"))]
    return [float(r[0]) for r in rows[1:]], [float(r[1]) for r in rows[1:]]


def pool(x, y):
    xs, W, S = [], [], []
    for a, b in zip(x, y):
        if xs and a == xs[-1]:
            W[-1] += 1
            S[-1] += mp.mpf(b)
        else:
            xs.append(a)
            W.append(1)
            S.append(mp.mpf(b))
    return xs, [mp.mpf(w) for w in W], [s / w for s, w in zip(S, W)]


class Problem:
    def __init__(self, x, y):
        self.x, self.y = x, y
        self.xs, self.W, self.ybar = pool(x, y)
        X = [mp.mpf(v) for v in self.xs]
        m = len(X)
        self.m = m
        self.h = [X[i + 1] - X[i] for i in range(m - 1)]
        # Q^T, (m-2) x m: row i has entries at columns i, i+1, i+2
        self.qt = [(1 / self.h[i], -1 / self.h[i] - 1 / self.h[i + 1],
                    1 / self.h[i + 1]) for i in range(m - 2)]

    def matrix(self, lam):
        """M = R + lam Q^T W^-1 Q as its three diagonals (symmetric)."""
        m, h, q, W = self.m, self.h, self.qt, self.W
        d0, d1, d2 = [], [], []
        for i in range(m - 2):
            d0.append((h[i] + h[i + 1]) / 3
                      + lam * sum(q[i][k] ** 2 / W[i + k] for k in range(3)))
            if i + 1 < m - 2:
                d1.append(h[i + 1] / 6 + lam * (q[i][1] * q[i + 1][0] / W[i + 1]
                                                + q[i][2] * q[i + 1][1]
                                                / W[i + 2]))
            if i + 2 < m - 2:
                d2.append(lam * q[i][2] * q[i + 2][0] / W[i + 2])
        return d0, d1, d2

    @staticmethod
    def factor(d0, d1, d2):
        """M = L D L^T, L unit lower with two subdiagonals."""
        n = len(d0)
        D, l1, l2 = [mp.mpf(0)] * n, [mp.mpf(0)] * n, [mp.mpf(0)] * n
        for i in range(n):
            D[i] = d0[i] - (l1[i] ** 2 * D[i - 1] if i >= 1 else 0) \
                - (l2[i] ** 2 * D[i - 2] if i >= 2 else 0)
            if i + 1 < n:
                l1[i + 1] = (d1[i] - (l2[i + 1] * l1[i] * D[i - 1]
                                      if i >= 1 else 0)) / D[i]
            if i + 2 < n:
                l2[i + 2] = d2[i] / D[i]
        return D, l1, l2

    @staticmethod
    def solve(f, b):
        D, l1, l2 = f
        n = len(D)
        z = list(b)
        for i in range(n):
            z[i] -= (l1[i] * z[i - 1] if i >= 1 else 0) \
                + (l2[i] * z[i - 2] if i >= 2 else 0)
        z = [z[i] / D[i] for i in range(n)]
        for i in range(n - 1, -1, -1):
            z[i] -= (l1[i + 1] * z[i + 1] if i + 1 < n else 0) \
                + (l2[i + 2] * z[i + 2] if i + 2 < n else 0)
        return z

    def q_times(self, g):
        """Q g (m entries) for g of m-2."""
        out = [mp.mpf(0)] * self.m
        for i, gi in enumerate(g):
            for k in range(3):
                out[i + k] += self.qt[i][k] * gi
        return out

    def at(self, lam):
        lam = mp.mpf(lam)
        m, W = self.m, self.W
        f = self.factor(*self.matrix(lam))
        qty = [sum(self.qt[i][k] * self.ybar[i + k] for k in range(3))
               for i in range(m - 2)]
        qg = self.q_times(self.solve(f, qty))
        v = [self.ybar[j] - lam * qg[j] / W[j] for j in range(m)]
        lev = []
        for j in range(m):  # H_jj = 1 - lam / W_j c_j^T M^-1 c_j
            c = [mp.mpf(0)] * (m - 2)
            for i in range(max(0, j - 2), min(m - 2, j + 1)):
                c[i] = self.qt[i][j - i]
            z = self.solve(f, c)
            lev.append(1 - lam / W[j] * sum(a * b for a, b in zip(c, z)))
        j, rss, cv = -1, mp.mpf(0), mp.mpf(0)
        prev = None
        for a, b in zip(self.x, self.y):
            if a != prev:
                j += 1
                prev = a
            e = mp.mpf(b) - v[j]
            rss += e * e
            cv += (e / (1 - lev[j] / W[j])) ** 2
        n = len(self.x)
        dof = mp.fsum(lev)
        return {"value": v, "dof": dof, "rss": rss, "cv": cv,
                "gcv": n * rss / (n - dof) ** 2}

    def dof_lambda(self, k):
        def f(t):
            return self.at(mp.exp(t))["dof"] - k
        lo, hi = mp.mpf(-30), mp.mpf(30)
        return mp.exp(mp.findroot(f, (lo, hi), solver="anderson",
                                  tol=mp.mpf(10) ** -40))

    def cv_min(self, lo, hi):
        """Golden section on log lambda over [lo, hi] (a bracket)."""
        g = (mp.sqrt(5) - 1) / 2
        a, b = mp.mpf(lo), mp.mpf(hi)
        c, d = b - g * (b - a), a + g * (b - a)
        fc, fd = self.at(mp.exp(c))["cv"], self.at(mp.exp(d))["cv"]
        while b - a > mp.mpf(10) ** -12:
            if fc < fd:
                b, d, fd = d, c, fc
                c = b - g * (b - a)
                fc = self.at(mp.exp(c))["cv"]
            else:
                a, c, fc = c, d, fd
                d = a + g * (b - a)
                fd = self.at(mp.exp(d))["cv"]
        t = (a + b) / 2
        return mp.exp(t), self.at(mp.exp(t))["cv"]


def bracket(p, lo, hi, steps):
    """The grid point of least cv over [lo, hi] and its neighbours."""
    ts = [lo + (hi - lo) * i / steps for i in range(steps + 1)]
    fs = [p.at(mp.exp(t))["cv"] for t in ts]
    i = min(range(len(fs)), key=lambda k: fs[k])
    assert 0 < i < steps, "cv's minimum is not inside the scan"
    return ts[i - 1], ts[i + 1]


def c_array(name, vals):
    return "static const double %s[] = {%s};" % (
        name, ", ".join(repr(float(v)) for v in vals))


CASES = [  # name, file, lambda, dof target, log-lambda scan for cv
    ("mcycle", "mcycle.csv", 1.5, 12.0, (-4, 6)),
    ("cars", "cars.csv", 40.0, 5.0, (-2, 10)),
]


def main():
    out, lua, rows = [], [], []
    for name, file, lam, k, (lo, hi) in CASES:
        x, y = read(file)
        p = Problem(x, y)
        r = p.at(lam)
        dl = p.dof_lambda(k)
        assert abs(p.at(dl)["dof"] - k) < mp.mpf(10) ** -30
        a, b = bracket(p, lo, hi, 40)
        cl, cmin = p.cv_min(a, b)
        scale = max(abs(v) for v in y)
        out += [c_array(name + "_x", x), c_array(name + "_y", y),
                c_array(name + "_v", r["value"])]
        rows.append('  {"%s", %d, %d, %s_x, %s_y, %r, %r, %s_v, %s, %s, %s, '
                    '%s, %r, %s, %s, %s},' % (
                        name, len(x), p.m, name, name, lam, scale, name,
                        repr(float(r["dof"])), repr(float(r["gcv"])),
                        repr(float(r["cv"])), repr(float(r["rss"])), k,
                        repr(float(dl)), repr(float(cl)), repr(float(cmin))))
        lua.append('  %s = { file = "%s", n = %d, m = %d, lambda = %r, '
                   'dof = %s, gcv = %s, cv = %s, residual = %s, dof_target = '
                   '%r, dof_lambda = %s, cv_lambda = %s, cv_min = %s },' % (
                       name, file, len(x), p.m, lam, repr(float(r["dof"])),
                       repr(float(r["gcv"])), repr(float(r["cv"])),
                       repr(float(r["rss"])), k, repr(float(dl)),
                       repr(float(cl)), repr(float(cmin))))
        print(name, "m", p.m, "dof", mp.nstr(r["dof"], 20), "cv lambda",
              mp.nstr(cl, 15), "dof lambda", mp.nstr(dl, 15))
    with open(os.path.join(ROOT, "tests", "c", "tied_smooth.h"), "w") as f:
        f.write("/* Generated by tests/tools/tied_smoothing.py (mpmath, 45 "
                "digits). Do not edit. */\n#ifndef TIED_SMOOTH_H\n"
                "#define TIED_SMOOTH_H\n\n#include <stddef.h>\n\n"
                "/* Measured data with repeated x (tests/data/), all weights "
                "1: at lambda, the\n** values at the n distinct knots, tr A, "
                "GCV, CV and the residual over the\n** observations; the "
                "lambda with tr A = dof_target; the lambda minimising\n** CV "
                "and CV there. */\ntypedef struct tied_case {\n"
                "  const char *name;\n  size_t n, m;\n"
                "  const double *x, *y;\n  double lambda, scale;\n"
                "  const double *value;\n"
                "  double dof, gcv, cv, residual;\n"
                "  double dof_target, dof_lambda, cv_lambda, cv_min;\n"
                "} tied_case;\n\n")
        f.write("\n".join(out) + "\n\nstatic const tied_case tied_cases[] "
                "= {\n" + "\n".join(rows) + "\n};\n#define TIED_CASES "
                "(sizeof tied_cases / sizeof tied_cases[0])\n\n#endif\n")
    with open(os.path.join(ROOT, "tests", "spec", "tied_smooth.lua"),
              "w") as f:
        f.write("-- Generated by tests/tools/tied_smoothing.py (mpmath, 45 "
                "digits). Do not edit.\n-- Measured data with repeated x "
                "(tests/data/): see tests/c/tied_smooth.h.\nreturn {\n"
                + "\n".join(lua) + "\n}\n")


main()
