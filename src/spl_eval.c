/*
** spl_eval.c -- evaluation: segment lookup, Horner evaluation in the
** segment's local parameter, and the behaviour outside the domain.
** Reads the spline only; the cursor is the caller's.
*/
#include <math.h>
#include <string.h>

#include "spl_internal.h"


size_t spl__index_doubles (size_t n) {
  if (n - 1 > SPL__U32_MAX) return 0;
  return ((n - 1) * sizeof(spl__u32) + sizeof(double) - 1) / sizeof(double);
}


void spl__build_index (spl_spline *s) {
  const size_t n = s->n, m = spl__index_doubles(n) ? n - 1 : 0;
  const double *T = SPL__KNOTS(s);
  spl__u32 *idx = SPL__INDEX(s);
  const double w = (T[n - 1] - T[0]) / (double)(m ? m : 1);
  size_t b, k = 0;
  s->nbuckets = m;
  s->bucket_scale = m ? (double)m / (T[n - 1] - T[0]) : 0.0;
  for (b = 0; b < m; b++) {  /* one sweep: the segment where bucket b starts */
    const double tb = T[0] + w * (double)b;
    while (k + 2 < n && T[k + 1] <= tb) k++;
    idx[b] = (spl__u32)k;
  }
  if (m && spl__index_doubles(n) * sizeof(double) > m * sizeof(spl__u32))
    idx[m] = 0;  /* the padding, so that every byte of a block is defined */
}


/* Binary search for the k in [lo, hi] with T_k <= t < T_{k+1} (the last
** segment for t = T_n); T_lo <= t holds. */
static size_t bisect (const double *T, size_t lo, size_t hi, double t) {
  hi++;  /* invariant: T[lo] <= t < T[hi], or hi is past the last segment */
  while (hi - lo > 1) {
    const size_t mid = lo + (hi - lo) / 2;
    if (T[mid] <= t) lo = mid; else hi = mid;
  }
  return lo;
}


/* The segment k with T_k <= t < T_{k+1} (the last segment for t = T_n),
** for t inside the domain: the cursor and its successor, then the bucket
** index, then binary search within the bucket's segments. */
static size_t find_segment (const spl_spline *s, double t, spl_cursor *cur) {
  const double *T = SPL__KNOTS(s);
  const size_t last = s->n - 2;  /* index of the last segment */
  size_t k, lo, hi;
  if (cur != NULL) {
    k = cur->seg;
    if (k <= last && T[k] <= t && (t < T[k + 1] || k == last)) return k;
    if (k < last && T[k + 1] <= t && (t < T[k + 2] || k + 1 == last))
      return cur->seg = k + 1;
  }
  lo = 0;
  hi = last;
  if (s->nbuckets) {
    const spl__u32 *idx = SPL__INDEX(s);
    size_t b = (size_t)((t - T[0]) * s->bucket_scale);
    if (b >= s->nbuckets) b = s->nbuckets - 1;
    lo = idx[b];
    hi = b + 1 < s->nbuckets ? idx[b + 1] : last;
    /* rounding in b can miss by a bucket: then search everything */
    if (T[lo] > t || (hi < last && t >= T[hi + 1])) { lo = 0; hi = last; }
  }
  k = (hi - lo < 4) ? lo : bisect(T, lo, hi, t);
  while (k < hi && T[k + 1] <= t) k++;
  if (cur != NULL) cur->seg = k;
  return k;
}


/* B_1..B_4 of one coordinate: MATH.md, "One segment", written with D =
** dP / h and one reciprocal of h for all coordinates. */
static void coeffs1 (double p0, double p1, double v0, double v1, double ih,
                     double *B, size_t stride) {
  const double D = (p1 - p0) * ih;
  B[0] = p0;
  B[stride] = v0;
  B[2 * stride] = (3.0 * D - 2.0 * v0 - v1) * ih;
  B[3 * stride] = (v0 + v1 - 2.0 * D) * ih * ih;
}


void spl__segment_coeffs (const spl_spline *s, size_t k, double *B) {
  const size_t d = s->d;
  const double ih = 1.0 / (SPL__KNOTS(s)[k + 1] - SPL__KNOTS(s)[k]);
  const double *P = SPL__POINTS(s) + k * d;
  const double *v0 = SPL__TOUT(s) + k * d, *v1 = SPL__TIN(s) + (k + 1) * d;
  size_t j;
  for (j = 0; j < d; j++) coeffs1(P[j], P[d + j], v0[j], v1[j], ih, B + j, d);
}


/* Derivative of the given order at tau of the cubic with coefficients B
** (Horner form). */
static void horner (const double *B, size_t d, double tau, int order,
                    double *out) {
  const double *B2 = B + d, *B3 = B2 + d, *B4 = B3 + d;
  size_t j;
  switch (order) {
    case 0:
      for (j = 0; j < d; j++)
        out[j] = B[j] + tau * (B2[j] + tau * (B3[j] + tau * B4[j]));
      break;
    case 1:
      for (j = 0; j < d; j++)
        out[j] = B2[j] + tau * (2.0 * B3[j] + tau * 3.0 * B4[j]);
      break;
    case 2:
      for (j = 0; j < d; j++) out[j] = 2.0 * B3[j] + 6.0 * tau * B4[j];
      break;
    default:
      for (j = 0; j < d; j++) out[j] = 6.0 * B4[j];
      break;
  }
}


/* Derivative of the given order of segment seg at tau: one coordinate at a
** time, so no buffer of size d is needed. */
static void cubic_at (const spl_spline *s, size_t seg, double tau, int order,
                      double *out) {
  const size_t d = s->d;
  double B[4];
  size_t j;
  if (d <= 8) {  /* the common case: all coefficients at once, on the stack */
    double Bd[32];
    spl__segment_coeffs(s, seg, Bd);
    horner(Bd, d, tau, order, out);
    return;
  }
  for (j = 0; j < d; j++) {  /* as spl__segment_coeffs, coordinate j */
    const double ih = 1.0 / (SPL__KNOTS(s)[seg + 1] - SPL__KNOTS(s)[seg]);
    const double *P = SPL__POINTS(s) + seg * d + j;
    coeffs1(P[0], P[d], SPL__TOUT(s)[seg * d + j],
            SPL__TIN(s)[(seg + 1) * d + j], ih, B, 1);
    horner(B, 1, tau, order, out + j);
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
  if (s == NULL) return spl__fail(st, SPL_EARG, 0, "spline is NULL");
  if (!s->solved)
    return spl__fail(st, SPL_ESTATE, 0, "the spline has not been solved");
  if (order < 0 || order > 3)
    return spl__fail(st, SPL_EARG, 0,
                     "derivative order must be 0..3 (got %d)", order);
  if (!isfinite(t))
    return spl__fail(st, SPL_EDOMAIN, 0, "t is not finite (%g)", t);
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
  else k = find_segment(s, t, cur);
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
        return spl__fail(st, SPL_EDOMAIN, 0,
                         "t = %g is outside the domain [%g, %g]", t, T[0],
                         T[n - 1]);
      default:  /* the end cubic continues */
        k = last ? n - 2 : 0;
        cubic_at(s, k, t - T[k], order, out);
        return SPL_OK;
    }
  }
  if (order == 0 && t == T[n - 1]) {  /* exactly the last point, no rounding */
    memcpy(out, SPL__POINTS(s) + (n - 1) * s->d, s->d * sizeof(double));
    return SPL_OK;
  }
  k = find_segment(s, t, cur);
  cubic_at(s, k, t - T[k], order, out);
  return SPL_OK;
}


spl_code spl_eval (const spl_spline *s, double t, int order, double *out,
                   spl_cursor *cur, spl_status *st) {
  const spl_code rc = check_call(s, t, order, st);
  if (rc != SPL_OK) return rc;
  return eval1(s, t, order, out, cur, st);
}


spl_code spl_eval_upto (const spl_spline *s, double t, int maxorder,
                        double *out, spl_cursor *cur, spl_status *st) {
  spl_code rc = check_call(s, t, maxorder, st);
  int r;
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
  double B[4], lo = T[k], hi = T[k + 1];
  spl__segment_coeffs(s, k, B);
  for (i = 0; i < m; i++) {
    const double t = ts[i];
    double u;
    if (!(t >= lo && t < hi)) {
      if (!(t >= t0 && t < t1)) break;
      if (t >= hi && t < T[k + 2]) k++;  /* the next segment: no search */
      else k = find_segment(s, t, cur);
      spl__segment_coeffs(s, k, B);
      lo = T[k];
      hi = T[k + 1];
    }
    u = t - lo;
    out[i] = B[0] + u * (B[1] + u * (B[2] + u * B[3]));
  }
  cur->seg = k;
  return i;
}


spl_code spl_eval_many (const spl_spline *s, const double *ts, size_t m,
                        int order, double *out, spl_status *st) {
  spl_cursor cur = SPL_CURSOR_INIT;
  const double *T;
  double t0, t1, B[32];  /* the current segment's coefficients, d <= 8 */
  size_t i, d, k = 0, have = (size_t)-1;
  spl_code rc = check_call(s, 0.0, order, st);
  if (rc != SPL_OK) return rc;
  T = SPL__KNOTS(s);
  d = s->d;
  t0 = T[0];
  t1 = T[s->n - 1];
  for (i = 0; i < m; i++) {
    const double t = ts[i];
    if (order == 0 && d == 1) {
      const size_t done = sweep_1d(s, ts + i, m - i, out + i, &cur);
      i += done;
      if (i == m) break;
    }
    else if (order == 0 && d <= 8 && ts[i] >= t0 && ts[i] < t1) {
      /* inside the domain, a point, the segment usually the previous one;
      ** its coefficients are computed once per segment */
      size_t j;
      double u;
      if (!(T[k] <= t && t < T[k + 1])) {
        cur.seg = k;
        k = find_segment(s, t, &cur);
      }
      if (k != have) {
        spl__segment_coeffs(s, k, B);
        have = k;
      }
      u = t - T[k];
      for (j = 0; j < d; j++)
        out[i * d + j] = B[j] + u * (B[d + j] + u * (B[2 * d + j]
                                                 + u * B[3 * d + j]));
      continue;
    }
    if (!isfinite(ts[i]))
      return spl__fail(st, SPL_EDOMAIN, i, "t[%zu] is not finite (%g)",
                       i + 1, ts[i]);
    if ((rc = eval1(s, ts[i], order, out + i * d, &cur, st)) != SPL_OK) {
      if (st) st->index = i;
      return rc;
    }
    k = cur.seg <= s->n - 2 ? cur.seg : 0;
  }
  return SPL_OK;
}
