/*
** spl_eval.c -- evaluation: the segment lookup (spl_index.h), the u-form
** cubic of that segment (spl_segment.h), and the behaviour outside the
** domain. Reads the spline only; the cursor is the caller's.
**
** A scalar call is mostly overhead around a dozen flops per coordinate,
** so its common case -- a solved spline, an order in range, an output, t
** strictly inside the domain and not a knot -- runs straight through:
** one test of the arguments, the cursor or the inline bucket lookup, one
** division for 1/h, and each coordinate's coefficients and Horner. Every
** other call (every bad argument among them) takes the checked path,
** which gives the same values and reports what is wrong.
*/
#include <float.h>
#include <math.h>
#include <string.h>

#include "spl_eval_random.h"
#include "spl_eval_simd.h"
#include "spl_index.h"
#include "spl_segment.h"



/* The point of segment k at tau = t - T_k, coordinates j0..j1-1 into
** out[0..j1-j0-1]: each coordinate's four coefficients, then Horner, so no
** buffer is needed whatever d. Inline, and straight-line code for the
** whole point of d = 2 and 3 (which the compiler vectorises): it is most
** of a scalar call. */
static ON_PATH void point_at (const spl_spline *s, size_t k, double tau,
                              size_t j0, size_t j1, double *out) {
  const size_t d = s->d;
  const double *P = SPL__POINTS(s) + k * d;
  const double *v0 = P + s->n * d, *v1 = P + 2 * s->n * d + d;
  const double h = SPL__KNOTS(s)[k + 1] - SPL__KNOTS(s)[k], ih = 1.0 / h;
  const double u = ih <= DBL_MAX ? tau * ih : tau / h;  /* as spl__u_of */
  size_t j;
  if (j0 == 0 && j1 == d && (d == 2 || d == 3)) {
    /* every coefficient, then the Horner chains, unrolled: the shape that
    ** runs fastest here (the compiler vectorises it) */
    double C0[4], C1[4], C2[4];
    spl__ucoeffs1(P[0], P[d], v0[0], v1[0], h, C0, 1);
    spl__ucoeffs1(P[1], P[d + 1], v0[1], v1[1], h, C1, 1);
    if (d == 3) spl__ucoeffs1(P[2], P[d + 2], v0[2], v1[2], h, C2, 1);
    out[0] = C0[0] + u * (C0[1] + u * (C0[2] + u * C0[3]));
    out[1] = C1[0] + u * (C1[1] + u * (C1[2] + u * C1[3]));
    if (d == 3) out[2] = C2[0] + u * (C2[1] + u * (C2[2] + u * C2[3]));
    return;
  }
  for (j = j0; j < j1; j++) {
    double C[4];
    spl__ucoeffs1(P[j], P[d + j], v0[j], v1[j], h, C, 1);
    out[j - j0] = C[0] + u * (C[1] + u * (C[2] + u * C[3]));
  }
}


/* Derivative of the given order of segment k at tau, coordinates j0..j1-1
** into out[0..j1-j0-1], as point_at. */
static void segment_at (const spl_spline *s, size_t k, double tau,
                        int order, size_t j0, size_t j1, double *out) {
  if (order == 0) point_at(s, k, tau, j0, j1, out);
  else spl__segment_deriv(s, k, tau, order, j0, j1, out);
}


/* The end point and its tangent line beyond the domain, coordinates
** j0..j1-1. */
static void line_at (const spl_spline *s, int last, double dt, int order,
                     int linear, size_t j0, size_t j1, double *out) {
  const size_t d = s->d, i = last ? s->n - 1 : 0;
  const double *P = SPL__POINTS(s) + i * d;
  const double *v = (last ? SPL__TIN(s) : SPL__TOUT(s)) + i * d;
  size_t j;
  for (j = j0; j < j1; j++) {
    if (order == 0) out[j - j0] = P[j] + (linear ? v[j] * dt : 0.0);
    else if (order == 1 && linear) out[j - j0] = v[j];
    else out[j - j0] = 0.0;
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


/* One evaluation, the arguments already checked: coordinates j0..j1-1
** into out[0..j1-j0-1]. */
static spl_code eval_part (const spl_spline *s, double t, int order,
                           size_t j0, size_t j1, double *out,
                           spl_cursor *cur, spl_status *st) {
  const double *T = SPL__KNOTS(s);
  const size_t n = s->n;
  size_t k;
  if (s->wrap > 0) t = wrap(s, t);
  else if (t < T[0] || t > T[n - 1]) {
    const int last = t > T[n - 1];
    const double dt = t - T[last ? n - 1 : 0];
    switch (s->extrap) {
      case SPL_EXTRAP_LINEAR: line_at(s, last, dt, order, 1, j0, j1, out);
                              return SPL_OK;
      case SPL_EXTRAP_CLAMP: line_at(s, last, dt, order, 0, j0, j1, out);
                             return SPL_OK;
      case SPL_EXTRAP_NAN: {
        size_t j;
        for (j = j0; j < j1; j++) out[j - j0] = NAN;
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
        segment_at(s, k, t - T[k], order, j0, j1, out);
        return SPL_OK;
    }
  }
  if (t == T[n - 1]) k = n - 1;  /* the last knot: the last segment's end */
  else {
    k = spl__find_segment(s, t, cur);
    if (t != T[k]) {
      segment_at(s, k, t - T[k], order, j0, j1, out);
      return SPL_OK;
    }
  }
  /* t is knot k: the stored point and tangent (the arriving one at T_n, the
  ** leaving one elsewhere), bit for bit, where the cubic would give them up
  ** to rounding (C_2 / h is not always P'_k) */
  if (order <= 1)
    memcpy(out, (order == 0 ? SPL__POINTS(s)
                 : k == n - 1 ? SPL__TIN(s) : SPL__TOUT(s)) + k * s->d + j0,
           (j1 - j0) * sizeof(double));
  else if (k == n - 1) segment_at(s, n - 2, t - T[n - 2], order, j0, j1, out);
  else segment_at(s, k, 0.0, order, j0, j1, out);
  return SPL_OK;
}


static spl_code eval1 (const spl_spline *s, double t, int order, double *out,
                       spl_cursor *cur, spl_status *st) {
  return eval_part(s, t, order, 0, s->d, out, cur, st);
}


/* 1 when a call can take the straight path: s solved, order 0..3, out
** given, t strictly inside the domain (so finite, and no wrap or
** extrapolation applies). */
static inline int plain_call (const spl_spline *s, double t, int order,
                              const double *out) {
  return s != NULL && out != NULL && s->solved && (unsigned)order <= 3u
         && t > SPL__KNOTS(s)[0] && t < SPL__KNOTS(s)[s->n - 1];
}


/* spl_eval the checked way: every argument, then wrap, extrapolation,
** knots (a call of its own, so that the straight path saves no
** registers). */
OFF_PATH static spl_code eval_checked (const spl_spline *s, double t,
                                       int order, double *out,
                                       spl_cursor *cur, spl_status *st) {
  spl_code rc = check_call(s, t, order, st);
  if (rc == SPL_OK) rc = spl__need(out, SPL_FIELD_OUTPUT, "out", st);
  if (rc == SPL_OK) rc = eval1(s, t, order, out, cur, st);
  return rc;
}


static spl_code upto_checked (const spl_spline *s, double t, int maxorder,
                              double *out, spl_cursor *cur, spl_status *st) {
  spl_code rc = check_call(s, t, maxorder, st);
  int r;
  if (rc == SPL_OK) rc = spl__need(out, SPL_FIELD_OUTPUT, "out", st);
  for (r = 0; rc == SPL_OK && r <= maxorder; r++)
    rc = eval1(s, t, r, out + (size_t)r * s->d, cur, st);
  return rc;
}


/* A plain call's derivative at tau of segment k (not a knot). */
OFF_PATH static spl_code deriv_plain (const spl_spline *s, size_t k,
                                      double tau, int order, double *out) {
  segment_at(s, k, tau, order, 0, s->d, out);
  return SPL_OK;
}


/* A plain call at tau != 0 of segment k. */
static ON_PATH spl_code eval_plain (const spl_spline *s, size_t k,
                                    double tau, int order, double *out) {
  if (order != 0) return deriv_plain(s, k, tau, order, out);
  point_at(s, k, tau, 0, s->d, out);
  return SPL_OK;
}


/* A plain call without a cursor: the inline index; a knot the checked
** way. */
OFF_PATH static spl_code eval_indexed (const spl_spline *s, double t,
                                       int order, double *out,
                                       spl_status *st) {
  const size_t k = spl__lookup(s, t);
  const double tau = t - SPL__KNOTS(s)[k];
  if (tau == 0.0) return eval_checked(s, t, order, out, NULL, st);
  return eval_plain(s, k, tau, order, out);
}


/* A plain call whose cursor missed: the search, then as spl_eval. */
OFF_PATH static spl_code eval_sought (const spl_spline *s, double t,
                                      int order, double *out,
                                      spl_cursor *cur, spl_status *st) {
  const size_t k = spl__find_segment(s, t, cur);
  const double tau = t - SPL__KNOTS(s)[k];
  if (tau == 0.0) return eval_checked(s, t, order, out, cur, st);
  return eval_plain(s, k, tau, order, out);
}


/* The straight path is inline code that calls nothing but in tail
** position, so it saves no registers. A cursor that holds t strictly
** inside its segment (T_k < t < T_k+1: then t is finite, in the domain
** and not a knot) needs no other test. */
spl_code spl_eval (const spl_spline *s, double t, int order, double *out,
                   spl_cursor *cur, spl_status *st) {
  if (s != NULL && out != NULL && s->solved && (unsigned)order <= 3u) {
    const double *T = SPL__KNOTS(s);
    if (cur != NULL) {
      const size_t k = cur->seg;
      if (k < s->n - 1 && T[k] < t && t < T[k + 1])
        return eval_plain(s, k, t - T[k], order, out);
      if (t > T[0] && t < T[s->n - 1])
        return eval_sought(s, t, order, out, cur, st);
    }
    else if (t > T[0] && t < T[s->n - 1])
      return eval_indexed(s, t, order, out, st);
  }
  return eval_checked(s, t, order, out, cur, st);
}


spl_code spl_eval_upto (const spl_spline *s, double t, int maxorder,
                        double *out, spl_cursor *cur, spl_status *st) {
  if (plain_call(s, t, maxorder, out)) {
    const size_t k = spl__find_segment(s, t, cur);
    const double tau = t - SPL__KNOTS(s)[k];
    if (tau != 0.0) {
      int r;
      point_at(s, k, tau, 0, s->d, out);
      for (r = 1; r <= maxorder; r++)
        segment_at(s, k, tau, r, 0, s->d, out + (size_t)r * s->d);
      return SPL_OK;
    }
  }
  return upto_checked(s, t, maxorder, out, cur, st);
}


/*
** {======================================================
** Batches
** =======================================================
*/

/* Where a batch's values go: doubles, or floats with a stride. */
typedef struct sink {
  double *d;      /* out[i * stride + j], or NULL */
  float *f;       /* the same in floats, or NULL */
  size_t stride;  /* in elements, >= d */
} sink;


/* Coordinates j0.. of point i, computed in v[0..count-1], into floats. */
static void put (const sink *o, size_t i, size_t j0, const double *v,
                 size_t count) {
  float *dst = o->f + i * o->stride + j0;
  size_t j;
  for (j = 0; j < count; j++) dst[j] = (float)v[j];
}


/* One t of a batch the slow way (outside the domain, at a knot, d > 8),
** 8 coordinates at a time through v[8] when the sink takes floats. */
static spl_code many_slow (const spl_spline *s, const double *ts, size_t i,
                           int order, const sink *o, spl_cursor *cur,
                           spl_status *st) {
  const size_t d = s->d;
  spl_code rc = SPL_OK;
  size_t j0;
  if (!isfinite(ts[i]))
    return spl__fail(st, SPL_EDOMAIN,
                     spl__at_value(SPL_FIELD_T, SPL_ITEM_ELEMENT, i,
                                   SPL_NO_COORD, ts[i]), NULL,
                     "t[%zu] is not finite (%g)", i + 1, ts[i]);
  if (o->d != NULL)
    rc = eval_part(s, ts[i], order, 0, d, o->d + i * o->stride, cur, st);
  else
    for (j0 = 0; rc == SPL_OK && j0 < d; j0 += 8) {
      const size_t j1 = d - j0 < 8 ? d : j0 + 8;
      double v[8];
      rc = eval_part(s, ts[i], order, j0, j1, v, cur, st);
      if (rc == SPL_OK) put(o, i, j0, v, j1 - j0);
    }
  if (rc != SPL_OK && st != NULL) st->item = SPL_ITEM_ELEMENT, st->index = i;
  return rc;
}


/* The batch driver: arguments checked, every t into the sink. A t strictly
** inside a segment (the previous one's, the next, or one sought) starts a
** run of the t after it in the same segment, which the vector kernel of
** this CPU evaluates (spl_eval_simd.h; a sorted sweep is mostly runs);
** the coefficients are computed once per segment. A second search in a
** row hands the t from there to the random-t kernel (spl_eval_random.h)
** until they settle in a segment again. Anything else (outside the
** domain, not finite, a knot, d > 8) goes the slow way. */
static spl_code many (const spl_spline *s, const double *ts, size_t m,
                      int order, const sink *o, spl_cursor *cur,
                      spl_status *st) {
  const double *T = SPL__KNOTS(s);
  const size_t d = s->d;
  const double t0 = T[0], t1 = T[s->n - 1];
  const spl__path path = spl__path_best();
  double C[32];  /* the current segment's coefficients, d <= 8 */
  size_t i = 0, k = cur->seg <= s->n - 2 ? cur->seg : 0, have = (size_t)-1;
  size_t c;
  int jumped = 0;  /* the t before needed a search */
  spl__run r;
  spl_code rc;
  r.C = C, r.d = d, r.stride = o->stride, r.order = order;
  while (i < m) {
    const double t = ts[i];
    if (d <= 8 && t > t0 && t < t1) {
      r.od = o->d ? o->d + i * o->stride : NULL;
      r.of = o->f ? o->f + i * o->stride : NULL;
      if (T[k] <= t && t < T[k + 1]) jumped = 0;
      else if (t >= T[k + 1] && t < T[k + 2]) k++, jumped = 0;  /* the next */
      else if (!jumped) {  /* a jump: sought, and the t 8 ahead asked for */
        if (i + 8 < m && s->nbuckets)
          spl__prefetch_segment(s, SPL__INDEX(s)[spl__bucket(s, ts[i + 8])]);
        k = spl__lookup(s, t);
        jumped = 1;
      }
      else {  /* the second jump in a row: likely random t, which the
              ** random kernel takes while they stay random */
        c = spl__eval_random(s, ts + i, m - i, order, r.od, r.of, o->stride,
                             &k);
        i += c;
        if (c > 0) continue;
      }
      if (t != T[k]) {  /* (at a knot, the stored values) */
        if (k != have) {
          spl__ucoeffs(s, k, C, &r.g);
          r.hi = T[k + 1];
          have = k;
        }
        c = spl__run_eval(path, &r, ts + i, m - i);  /* at least t */
        if (c > 1) jumped = 0;  /* a run: the t before it was no jump */
        i += c;
        continue;
      }
    }
    cur->seg = k;
    if ((rc = many_slow(s, ts, i, order, o, cur, st)) != SPL_OK) {
      cur->seg = k;
      return rc;
    }
    k = cur->seg <= s->n - 2 ? cur->seg : 0;
    i++;
  }
  cur->seg = k;
  return SPL_OK;
}


/* The checks of a batch call; SPL_OK to go on. */
static spl_code check_many (const spl_spline *s, const double *ts, size_t m,
                            int order, const void *out, spl_status *st) {
  spl_code rc = check_call(s, 0.0, order, st);
  if (rc == SPL_OK && m > 0) rc = spl__need(ts, SPL_FIELD_T, "ts", st);
  if (rc == SPL_OK && m > 0)
    rc = spl__need(out, SPL_FIELD_OUTPUT, "out", st);
  return rc;
}


spl_code spl_eval_many_cur (const spl_spline *s, const double *ts, size_t m,
                            int order, double *out, spl_cursor *cur,
                            spl_status *st) {
  spl_cursor own = SPL_CURSOR_INIT;
  sink o;
  spl_code rc = check_many(s, ts, m, order, out, st);
  if (rc != SPL_OK) return rc;
  o.d = out;
  o.f = NULL;
  o.stride = s->d;
  return many(s, ts, m, order, &o, cur ? cur : &own, st);
}


/* The short form, without a cursor. */
spl_code spl_eval_many (const spl_spline *s, const double *ts, size_t m,
                        int order, double *out, spl_status *st) {
  return spl_eval_many_cur(s, ts, m, order, out, NULL, st);
}


spl_code spl_eval_many_float (const spl_spline *s, const double *ts,
                              size_t m, int order, float *out, size_t stride,
                              spl_cursor *cur, spl_status *st) {
  spl_cursor own = SPL_CURSOR_INIT;
  sink o;
  spl_code rc = check_many(s, ts, m, order, out, st);
  if (rc != SPL_OK) return rc;
  if (stride < s->d)
    return spl__fail(st, SPL_EARG,
                     spl__at_value(SPL_FIELD_OUTPUT, SPL_ITEM_NONE, 0,
                                   SPL_NO_COORD, (double)stride), NULL,
                     "stride %zu is less than the dimension %zu", stride,
                     s->d);
  if (m > 0 && (m - 1) > ((size_t)-1 - s->d) / stride)
    return spl__fail(st, SPL_ESIZE, spl__at(SPL_FIELD_OUTPUT, SPL_ITEM_NONE,
                                            0), NULL,
                     "%zu points of stride %zu overflow size_t", m, stride);
  o.d = NULL;
  o.f = out;
  o.stride = stride;
  return many(s, ts, m, order, &o, cur ? cur : &own, st);
}

/* }====================================================== */
