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
    /* compare before converting: a span that overflows gives NaN here */
    const double x = (t - T[0]) * s->bucket_scale;
    const size_t b = x >= 0.0 && x < (double)s->nbuckets ? (size_t)x
                   : x >= (double)s->nbuckets ? s->nbuckets - 1 : 0;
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


/*
** A segment is evaluated in its normalised parameter u = tau / h in [0, 1]:
**     P(u) = C_1 + u (C_2 + u (C_3 + u C_4)),   C_k = B_k h^(k-1),
** so C_1 = P_k, C_2 = h P'_k, C_3 = 3 dP - 2 h P'_k - h P'_{k+1},
** C_4 = h P'_k + h P'_{k+1} - 2 dP (MATH.md, "One segment", times powers
** of h). Every C_k is a difference of points, so it stays finite whatever
** the scale, where B_4 ~ dP / h^3 overflows for h = 1e-300. Derivatives
** with respect to t are those in u divided by h once per order.
*/
typedef struct span {
  double h, ih;      /* length and 1/h (ih = 0 when 1/h overflows) */
  double lo;         /* T_k */
} span;


static void ucoeffs1 (double p0, double p1, double v0, double v1, double h,
                      double *C, size_t stride) {
  const double dP = p1 - p0, a = h * v0, b = h * v1;
  C[0] = p0;
  C[stride] = a;
  C[2 * stride] = 3.0 * dP - 2.0 * a - b;
  C[3 * stride] = a + b - 2.0 * dP;
}


void spl__ucoeffs (const spl_spline *s, size_t k, double *C) {
  const size_t d = s->d;
  const double *P = SPL__POINTS(s) + k * d;
  const double *v0 = SPL__TOUT(s) + k * d, *v1 = SPL__TIN(s) + (k + 1) * d;
  const double h = SPL__KNOTS(s)[k + 1] - SPL__KNOTS(s)[k];
  size_t j;
  for (j = 0; j < d; j++) ucoeffs1(P[j], P[d + j], v0[j], v1[j], h, C + j, d);
}


/* Segment k's u-form coefficients C_1[d] .. C_4[d] into C. */
static void segment_ucoeffs (const spl_spline *s, size_t k, double *C,
                             span *g) {
  const size_t d = s->d;
  const double *P = SPL__POINTS(s) + k * d;
  const double *v0 = SPL__TOUT(s) + k * d, *v1 = SPL__TIN(s) + (k + 1) * d;
  size_t j;
  g->lo = SPL__KNOTS(s)[k];
  g->h = SPL__KNOTS(s)[k + 1] - g->lo;
  g->ih = 1.0 / g->h;
  if (!isfinite(g->ih)) g->ih = 0.0;  /* a subnormal h: divide instead */
  for (j = 0; j < d; j++) ucoeffs1(P[j], P[d + j], v0[j], v1[j], g->h, C + j, d);
}


int spl__segment_bounded (const spl_spline *s, size_t k) {
  const size_t d = s->d;
  const double *P = SPL__POINTS(s) + k * d;
  const double *v0 = SPL__TOUT(s) + k * d, *v1 = SPL__TIN(s) + (k + 1) * d;
  const double h = SPL__KNOTS(s)[k + 1] - SPL__KNOTS(s)[k];
  size_t j;
  for (j = 0; j < d; j++) {
    double C[4];
    int r;
    ucoeffs1(P[j], P[d + j], v0[j], v1[j], h, C, 1);
    for (r = 0; r < 4; r++)
      if (!(fabs(C[r]) <= SPL__MAX_COORD)) return 0;
  }
  return 1;
}


static double u_of (const span *g, double tau) {
  return g->ih != 0.0 ? tau * g->ih : tau / g->h;
}


void spl__segment_coeffs (const spl_spline *s, size_t k, double *B) {
  const size_t d = s->d;
  span g;
  size_t j;
  segment_ucoeffs(s, k, B, &g);
  for (j = 0; j < d; j++) {  /* B_k = C_k / h^(k-1) */
    B[2 * d + j] = B[2 * d + j] / g.h / g.h;
    B[3 * d + j] = B[3 * d + j] / g.h / g.h / g.h;
    B[d + j] = SPL__TOUT(s)[k * d + j];
  }
}


/* Derivative of the given order with respect to t at u of the cubic with
** u-form coefficients C (Horner form). */
static void horner (const double *C, size_t d, double u, int order,
                    const span *g, double *out) {
  const double *C2 = C + d, *C3 = C2 + d, *C4 = C3 + d;
  size_t j;
  int r;
  for (j = 0; j < d; j++) {
    double v;
    switch (order) {
      case 0: v = C[j] + u * (C2[j] + u * (C3[j] + u * C4[j])); break;
      case 1: v = C2[j] + u * (2.0 * C3[j] + u * 3.0 * C4[j]); break;
      case 2: v = 2.0 * C3[j] + 6.0 * u * C4[j]; break;
      default: v = 6.0 * C4[j]; break;
    }
    for (r = 0; r < order; r++) v /= g->h;
    out[j] = v;
  }
}


/* Derivative of the given order of segment k at tau: one coordinate at a
** time when d is large, so no buffer of size d is needed. */
static void cubic_at (const spl_spline *s, size_t k, double tau, int order,
                      double *out) {
  const size_t d = s->d;
  span g;
  size_t j;
  if (d <= 8) {  /* the common case: all coefficients at once, on the stack */
    double C[32];
    segment_ucoeffs(s, k, C, &g);
    horner(C, d, u_of(&g, tau), order, &g, out);
    return;
  }
  g.lo = SPL__KNOTS(s)[k];
  g.h = SPL__KNOTS(s)[k + 1] - g.lo;
  g.ih = 0.0;
  for (j = 0; j < d; j++) {  /* as segment_ucoeffs, coordinate j */
    const double *P = SPL__POINTS(s) + k * d + j;
    double C[4];
    ucoeffs1(P[0], P[d], SPL__TOUT(s)[k * d + j],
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
  double C[4], hi = T[k + 1];
  span g;
  segment_ucoeffs(s, k, C, &g);
  for (i = 0; i < m; i++) {
    const double t = ts[i];
    double u;
    if (!(t >= g.lo && t < hi)) {
      if (!(t >= t0 && t < t1)) break;
      if (t >= hi && t < T[k + 2]) k++;  /* the next segment: no search */
      else k = find_segment(s, t, cur);
      segment_ucoeffs(s, k, C, &g);
      hi = T[k + 1];
    }
    u = u_of(&g, t - g.lo);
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
  span g;
  spl_code rc = check_call(s, 0.0, order, st);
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
        k = find_segment(s, t, &cur);
      }
      if (k != have) {
        segment_ucoeffs(s, k, C, &g);
        have = k;
      }
      horner(C, d, u_of(&g, t - g.lo), 0, &g, out + i * d);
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
