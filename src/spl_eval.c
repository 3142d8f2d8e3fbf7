/*
** spl_eval.c -- evaluation: the segment lookup (spl_index.h), the u-form
** cubic of that segment (spl_segment.h), and the behaviour outside the
** domain. Reads the spline only; the cursor is the caller's.
*/
#include <math.h>
#include <string.h>

#include "spl_index.h"
#include "spl_segment.h"


/* Derivative of the given order with respect to t at u of the cubic with
** u-form coefficients C, every coordinate. */
static void horner (const double *C, size_t d, double u, int order,
                    const spl__span *g, double *out) {
  size_t j;
  int r;
  for (j = 0; j < d; j++) {
    double v = spl__ucubic(C + j, d, order, u);
    for (r = 0; r < order; r++) v /= g->h;
    out[j] = v;
  }
}


/* Derivative of the given order of segment k at tau: one coordinate at a
** time when d is large, so no buffer of size d is needed. */
static void cubic_at (const spl_spline *s, size_t k, double tau, int order,
                      double *out) {
  const size_t d = s->d;
  spl__span g;
  size_t j;
  if (d <= 8) {  /* the common case: all coefficients at once, on the stack */
    double C[32];
    spl__ucoeffs(s, k, C, &g);
    horner(C, d, spl__u_of(&g, tau), order, &g, out);
    return;
  }
  g.lo = SPL__KNOTS(s)[k];
  g.h = SPL__KNOTS(s)[k + 1] - g.lo;
  g.ih = 0.0;
  for (j = 0; j < d; j++) {  /* as spl__ucoeffs, coordinate j */
    const double *P = SPL__POINTS(s) + k * d + j;
    double C[4];
    spl__ucoeffs1(P[0], P[d], SPL__TOUT(s)[k * d + j],
                  SPL__TIN(s)[(k + 1) * d + j], g.h, C, 1);
    horner(C, 1, tau / g.h, order, &g, out + j);
  }
}


/* The end point and its tangent line beyond the domain. */
static void line_at (const spl_spline *s, int last, double dt, int order,
                     int linear, double *out) {
  const size_t d = s->d, i = last ? s->n - 1 : 0;
  const double *P = SPL__POINTS(s) + i * d;
  const double *v = (last ? SPL__TIN(s) : SPL__TOUT(s)) + i * d;
  size_t j;
  for (j = 0; j < d; j++) {
    if (order == 0) out[j] = P[j] + (linear ? v[j] * dt : 0.0);
    else if (order == 1 && linear) out[j] = v[j];
    else out[j] = 0.0;
  }
}


static spl_code check_call (const spl_spline *s, double t, int order,
                            spl_status *st) {
  const spl_code rc = spl__check_solved(s, st);
  if (rc != SPL_OK) return rc;
  if (order < 0 || order > 3)
    return spl__fail(st, SPL_EARG,
                     spl__at_value(SPL_FIELD_ORDER, SPL_ITEM_NONE, 0,
                                   SPL_NO_COORD, order), NULL,
                     "derivative order must be 0..3 (got %d)", order);
  if (!isfinite(t))
    return spl__fail(st, SPL_EDOMAIN,
                     spl__at_value(SPL_FIELD_T, SPL_ITEM_NONE, 0,
                                   SPL_NO_COORD, t), NULL,
                     "t is not finite (%g)", t);
  return SPL_OK;
}


/* t wrapped into [T_1, T_n) for a periodic spline. */
static double wrap (const spl_spline *s, double t) {
  const double t0 = SPL__KNOTS(s)[0], t1 = SPL__KNOTS(s)[s->n - 1];
  double u;
  if (t >= t0 && t < t1) return t;  /* T_n is T_1 again, as in SciPy */
  u = fmod(t - t0, t1 - t0);
  if (u < 0.0) u += t1 - t0;
  return t0 + u;
}


spl_code spl_locate (const spl_spline *s, double t, size_t *seg, double *tau,
                     spl_cursor *cur, spl_status *st) {
  spl_code rc;
  size_t k;
  const double *T;
  if ((rc = check_call(s, t, 0, st)) != SPL_OK) return rc;
  T = SPL__KNOTS(s);
  if (s->wrap > 0) t = wrap(s, t);
  if (t < T[0]) k = 0;
  else if (t > T[s->n - 1]) k = s->n - 2;
  else k = spl__find_segment(s, t, cur);
  if (seg) *seg = k;
  if (tau) *tau = t - T[k];
  return SPL_OK;
}


/* One evaluation, the arguments already checked. */
static spl_code eval1 (const spl_spline *s, double t, int order, double *out,
                       spl_cursor *cur, spl_status *st) {
  const double *T = SPL__KNOTS(s);
  const size_t n = s->n;
  size_t k;
  if (s->wrap > 0) t = wrap(s, t);
  else if (t < T[0] || t > T[n - 1]) {
    const int last = t > T[n - 1];
    const double dt = t - T[last ? n - 1 : 0];
    switch (s->extrap) {
      case SPL_EXTRAP_LINEAR: line_at(s, last, dt, order, 1, out);
                              return SPL_OK;
      case SPL_EXTRAP_CLAMP: line_at(s, last, dt, order, 0, out);
                             return SPL_OK;
      case SPL_EXTRAP_NAN: {
        size_t j;
        for (j = 0; j < s->d; j++) out[j] = NAN;
        return SPL_OK;
      }
      case SPL_EXTRAP_ERROR:
        return spl__fail(st, SPL_EDOMAIN,
                         spl__at_value(SPL_FIELD_T, SPL_ITEM_NONE, 0,
                                       SPL_NO_COORD, t), NULL,
                         "t = %.17g is outside the domain [%.17g, %.17g]", t,
                         T[0], T[n - 1]);
      default:  /* the end cubic continues */
        k = last ? n - 2 : 0;
        cubic_at(s, k, t - T[k], order, out);
        return SPL_OK;
    }
  }
  if (t == T[n - 1]) k = n - 1;  /* the last knot: the last segment's end */
  else {
    k = spl__find_segment(s, t, cur);
    if (t != T[k]) {
      cubic_at(s, k, t - T[k], order, out);
      return SPL_OK;
    }
  }
  /* t is knot k: the stored point and tangent (the arriving one at T_n, the
  ** leaving one elsewhere), bit for bit, where the cubic would give them up
  ** to rounding (C_2 / h is not always P'_k) */
  if (order <= 1)
    memcpy(out, (order == 0 ? SPL__POINTS(s)
                 : k == n - 1 ? SPL__TIN(s) : SPL__TOUT(s)) + k * s->d,
           s->d * sizeof(double));
  else if (k == n - 1) cubic_at(s, n - 2, t - T[n - 2], order, out);
  else cubic_at(s, k, 0.0, order, out);
  return SPL_OK;
}


spl_code spl_eval (const spl_spline *s, double t, int order, double *out,
                   spl_cursor *cur, spl_status *st) {
  spl_code rc = check_call(s, t, order, st);
  if (rc == SPL_OK) rc = spl__need(out, SPL_FIELD_OUTPUT, "out", st);
  if (rc != SPL_OK) return rc;
  return eval1(s, t, order, out, cur, st);
}


spl_code spl_eval_upto (const spl_spline *s, double t, int maxorder,
                        double *out, spl_cursor *cur, spl_status *st) {
  spl_code rc = check_call(s, t, maxorder, st);
  int r;
  if (rc == SPL_OK) rc = spl__need(out, SPL_FIELD_OUTPUT, "out", st);
  for (r = 0; rc == SPL_OK && r <= maxorder; r++)
    rc = eval1(s, t, r, out + (size_t)r * s->d, cur, st);
  return rc;
}


/* The sorted-sweep kernel for points of a 1-D spline: the segment's ends
** and coefficients live in registers, and a t outside them either moves
** to the right segment or (outside the domain, not finite) goes the slow
** way. Returns how many t it did before one it could not (m if all). */
static size_t sweep_1d (const spl_spline *s, const double *ts, size_t m,
                        double *out, spl_cursor *cur) {
  const double *T = SPL__KNOTS(s);
  const double t0 = T[0], t1 = T[s->n - 1];
  size_t i, k = cur->seg <= s->n - 2 ? cur->seg : 0;
  double C[4], hi = T[k + 1];
  spl__span g;
  spl__ucoeffs(s, k, C, &g);
  for (i = 0; i < m; i++) {
    const double t = ts[i];
    double u;
    if (!(t >= g.lo && t < hi)) {
      if (!(t >= t0 && t < t1)) break;
      if (t >= hi && t < T[k + 2]) k++;  /* the next segment: no search */
      else k = spl__find_segment(s, t, cur);
      spl__ucoeffs(s, k, C, &g);
      hi = T[k + 1];
    }
    u = spl__u_of(&g, t - g.lo);
    out[i] = C[0] + u * (C[1] + u * (C[2] + u * C[3]));
  }
  cur->seg = k;
  return i;
}


spl_code spl_eval_many (const spl_spline *s, const double *ts, size_t m,
                        int order, double *out, spl_status *st) {
  spl_cursor cur = SPL_CURSOR_INIT;
  const double *T;
  double t0, t1, C[32];  /* the current segment's coefficients, d <= 8 */
  size_t i, d, k = 0, have = (size_t)-1;
  spl__span g;
  spl_code rc = check_call(s, 0.0, order, st);
  if (rc == SPL_OK && m > 0)
    rc = spl__need(ts, SPL_FIELD_T, "ts", st);
  if (rc == SPL_OK && m > 0)
    rc = spl__need(out, SPL_FIELD_OUTPUT, "out", st);
  if (rc != SPL_OK) return rc;
  T = SPL__KNOTS(s);
  d = s->d;
  t0 = T[0];
  t1 = T[s->n - 1];
  for (i = 0; i < m; i++) {
    const double t = ts[i];
    if (order == 0 && d == 1) {
      i += sweep_1d(s, ts + i, m - i, out + i, &cur);
      if (i == m) break;
    }
    else if (order == 0 && d <= 8 && t >= t0 && t < t1) {
      /* inside the domain, a point, the segment usually the previous one;
      ** its coefficients are computed once per segment */
      if (!(T[k] <= t && t < T[k + 1])) {
        cur.seg = k;
        k = spl__find_segment(s, t, &cur);
      }
      if (k != have) {
        spl__ucoeffs(s, k, C, &g);
        have = k;
      }
      horner(C, d, spl__u_of(&g, t - g.lo), 0, &g, out + i * d);
      continue;
    }
    if (!isfinite(ts[i]))
      return spl__fail(st, SPL_EDOMAIN,
                       spl__at_value(SPL_FIELD_T, SPL_ITEM_ELEMENT, i,
                                     SPL_NO_COORD, ts[i]), NULL,
                       "t[%zu] is not finite (%g)", i + 1, ts[i]);
    if ((rc = eval1(s, ts[i], order, out + i * d, &cur, st)) != SPL_OK) {
      if (st) st->item = SPL_ITEM_ELEMENT, st->index = i;
      return rc;
    }
    k = cur.seg <= s->n - 2 ? cur.seg : 0;
  }
  return SPL_OK;
}
