/*
** spl_minimize.c -- Brent's minimiser and root finder (spl_minimize.h),
** for functions of one variable whose every value costs a solve.
*/
#include "spl_fp.h"  /* no contracted multiply-adds, whatever the build */

#include <float.h>
#include <math.h>

#include "spl_minimize.h"


spl_code spl__brent_min (spl__fn f, void *ctx, double x, double h, double fx,
                         double fa, double fb, double *xmin, double *fmin,
                         spl_status *st) {
  const double c = 0.3819660112501051, tol = 1e-5;
  double a = x - h, b = x + h, v = x, w = x, fv = fx, fw = fx, d = 0.0;
  double e = 0.0;
  int it;
  spl_code rc;
  if (fa < HUGE_VAL && fb < HUGE_VAL) {
    w = fa <= fb ? a : b;
    fw = fa <= fb ? fa : fb;
    v = fa <= fb ? b : a;
    fv = fa <= fb ? fb : fa;
    d = e = h;
  }
  for (it = 0; it < 100; it++) {
    const double xm = 0.5 * (a + b);
    const double tol1 = 1e-10 * fabs(x) + tol / 3.0, tol2 = 2.0 * tol1;
    double u, fu;
    if (fabs(x - xm) <= tol2 - 0.5 * (b - a)) break;
    if (fabs(e) > tol1) {  /* a parabola through x, v, w */
      double r = (x - w) * (fx - fv), q = (x - v) * (fx - fw), p;
      p = (x - v) * q - (x - w) * r;
      q = 2.0 * (q - r);
      if (q > 0.0) p = -p;
      else q = -q;
      r = e;
      e = d;
      if (fabs(p) < fabs(0.5 * q * r) && p > q * (a - x) && p < q * (b - x)) {
        d = p / q;
        u = x + d;
        if (u - a < tol2 || b - u < tol2) d = x < xm ? tol1 : -tol1;
      }
      else {
        e = (x < xm ? b : a) - x;
        d = c * e;
      }
    }
    else {
      e = (x < xm ? b : a) - x;
      d = c * e;
    }
    u = x + (fabs(d) >= tol1 ? d : (d > 0.0 ? tol1 : -tol1));
    if ((rc = f(ctx, u, &fu, st)) != SPL_OK) return rc;
    if (fu <= fx) {
      if (u < x) b = x; else a = x;
      v = w; fv = fw;
      w = x; fw = fx;
      x = u; fx = fu;
    }
    else {
      if (u < x) a = u; else b = u;
      if (fu <= fw || w == x) {
        v = w; fv = fw;
        w = u; fw = fu;
      }
      else if (fu <= fv || v == x || v == w) {
        v = u; fv = fu;
      }
    }
  }
  *xmin = x;
  *fmin = fx;
  return SPL_OK;
}


spl_code spl__grid_min (spl__fn f, void *ctx, double lo, double hi,
                        double step, double xmin, double xmax, double *x,
                        double *fx, spl_status *st) {
  double v, best = HUGE_VAL, fprev = HUGE_VAL, fl = HUGE_VAL, fr = HUGE_VAL;
  long i, ibest = 0, last;
  spl_code rc;
  last = (long)ceil((hi - lo) / step);
  for (i = 0; i <= last; i++) {
    if ((rc = f(ctx, lo + (double)i * step, &v, st)) != SPL_OK) return rc;
    if (v < best) { best = v; ibest = i; fl = fprev; fr = HUGE_VAL; }
    else if (i == ibest + 1) fr = v;
    fprev = v;
  }
  if (ibest == 0 || ibest == last) {  /* still falling at an end: go on */
    const long di = ibest == 0 ? -1 : 1;
    for (i = ibest + di;; i += di) {
      const double xi = lo + (double)i * step;
      if (xi < xmin || xi > xmax) break;
      if ((rc = f(ctx, xi, &v, st)) != SPL_OK) return rc;
      if (!(v < best)) {
        if (di < 0) fl = v; else fr = v;
        break;
      }
      if (di < 0) { fr = best; fl = HUGE_VAL; }
      else { fl = best; fr = HUGE_VAL; }
      best = v;
      ibest = i;
    }
  }
  return spl__brent_min(f, ctx, lo + (double)ibest * step, step, best, fl, fr,
                        x, fx, st);
}


spl_code spl__root_up (spl__fn f, void *ctx, double x0, double step,
                       double xmin, double xmax, double *x, int *beyond,
                       spl_status *st) {
  double a, b = x0, c, fa, fb, fc, d, e;
  int it;
  spl_code rc;
  *beyond = 0;
  if ((rc = f(ctx, b, &fb, st)) != SPL_OK) return rc;
  a = b;
  fa = fb;
  while (fb < 0.0 && b < xmax) {  /* below the root: go up */
    a = b;
    fa = fb;
    b = fmin(b + step, xmax);
    if ((rc = f(ctx, b, &fb, st)) != SPL_OK) return rc;
  }
  while (fb > 0.0 && b > xmin) {  /* above it: down */
    a = b;
    fa = fb;
    b = fmax(b - step, xmin);
    if ((rc = f(ctx, b, &fb, st)) != SPL_OK) return rc;
  }
  if (fb == 0.0 || a == b) {  /* met, or out of range at an end */
    *beyond = fb < 0.0 && b >= xmax;
    *x = b;
    return SPL_OK;
  }
  if ((fa > 0.0) == (fb > 0.0)) {  /* the range ran out before the root */
    *beyond = fb < 0.0 ? 1 : -1;
    *x = xmin;
    return SPL_OK;
  }
  c = a; fc = fa;
  d = e = b - a;
  for (it = 0; it < 200; it++) {
    double tol1, xm;
    if ((fb > 0.0) == (fc > 0.0)) { c = a; fc = fa; d = e = b - a; }
    if (fabs(fc) < fabs(fb)) {
      a = b; b = c; c = a;
      fa = fb; fb = fc; fc = fa;
    }
    tol1 = 4.0 * DBL_EPSILON * fabs(b) + 1e-15;
    xm = 0.5 * (c - b);
    if (fabs(xm) <= tol1 || fabs(fb) <= 1e-14) break;
    if (fabs(e) >= tol1 && fabs(fa) > fabs(fb)) {  /* interpolate */
      double s = fb / fa, p, q, r;
      if (a == c) { p = 2.0 * xm * s; q = 1.0 - s; }
      else {
        q = fa / fc;
        r = fb / fc;
        p = s * (2.0 * xm * q * (q - r) - (b - a) * (r - 1.0));
        q = (q - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0.0) q = -q;
      else p = -p;
      if (2.0 * p < fmin(3.0 * xm * q - fabs(tol1 * q), fabs(e * q))) {
        e = d;
        d = p / q;
      }
      else { d = xm; e = d; }
    }
    else { d = xm; e = d; }
    a = b;
    fa = fb;
    b += fabs(d) > tol1 ? d : (xm > 0.0 ? tol1 : -tol1);
    if ((rc = f(ctx, b, &fb, st)) != SPL_OK) return rc;
  }
  *x = b;
  return SPL_OK;
}
