/*
** spl_length.c -- arc length and its inverse.
**
** In a segment's normalised parameter u (spl_segment.h), |P'(t)| dt =
** |dP/du| du, so a segment's length is the integral of |Q(u)| over u,
** Q(u) = C_2 + 2 C_3 u + 3 C_4 u^2: free of the segment's scale. It is
** integrated by adaptive 8-point Gauss-Legendre: exact for a polynomial of
** degree 15, split in halves until the halves agree with the whole to
** SPL__LEN_TOL of the segment's length (a depth limit stops at cusps,
** where |Q| has a kink). The inverse solves length(u) = L per segment by Newton's method
** (the derivative is |Q|) safeguarded by bisection.
*/
#include <math.h>
#include <string.h>

#include "spl_geometry.h"
#include "spl_segment.h"

#define SPL__LEN_TOL 1e-13   /* relative, per segment */
#define SPL__LEN_DEPTH 30

/* 8-point Gauss-Legendre on [-1, 1] (Abramowitz & Stegun, table 25.4). */
static const double gl_x[4] = {0.1834346424956498, 0.5255324099163290,
                               0.7966664774136267, 0.9602898564975363};
static const double gl_w[4] = {0.3626837833783620, 0.3137066458778873,
                               0.2223810344533745, 0.1012285362903763};

typedef struct speed {
  const double *C;  /* u-form coefficients, 4d */
  size_t d;
} speed;


/* |dP/du| at u. */
static double speed_at (const speed *v, double u) {
  const size_t d = v->d;
  double ss = 0.0, m = 0.0, r = 0.0;
  size_t j;
  for (j = 0; j < d; j++) {
    const double q = spl__ucubic(v->C + j, d, 1, u);
    ss += q * q;
    if (fabs(q) > m) m = fabs(q);
  }
  if (ss > 1e-280 && ss < 1e280) return sqrt(ss);
  if (m == 0.0) return 0.0;
  for (j = 0; j < d; j++) {  /* scaled, as spl__norm */
    const double q = spl__ucubic(v->C + j, d, 1, u) / m;
    r += q * q;
  }
  return m * sqrt(r);
}


static double gl8 (const speed *v, double a, double b) {
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  double s = 0.0;
  int i;
  for (i = 0; i < 4; i++)
    s += gl_w[i] * (speed_at(v, c - h * gl_x[i]) + speed_at(v, c + h * gl_x[i]));
  return s * h;
}


/* Halves until two halves agree with the whole to tol (absolute: each half
** gets half of it, so the errors sum to at most the tolerance asked of the
** whole segment, and a cusp costs a few levels, not a tree). */
static double adapt (const speed *v, double a, double b, double whole,
                     double tol, int depth) {
  const double m = 0.5 * (a + b);
  const double l = gl8(v, a, m), r = gl8(v, m, b);
  if (depth == 0 || fabs(l + r - whole) <= tol) return l + r;
  return adapt(v, a, m, l, 0.5 * tol, depth - 1)
       + adapt(v, m, b, r, 0.5 * tol, depth - 1);
}


static double integrate (const speed *v, double a, double b) {
  const double whole = gl8(v, a, b);
  return adapt(v, a, b, whole, SPL__LEN_TOL * fabs(whole), SPL__LEN_DEPTH);
}


/* The length of segment k between u = a and u = b (0 <= a <= b <= 1). */
static double piece (const spl_spline *s, size_t k, double a, double b,
                     double *C) {
  speed v;
  spl__ucoeffs(s, k, C, NULL);
  v.C = C;
  v.d = s->d;
  if (b <= a) return 0.0;
  return integrate(&v, a, b);
}


/* t as (segment, u) inside the domain. */
static void where (const spl_spline *s, double t, size_t *k, double *u) {
  double tau;
  spl_locate(s, t, k, &tau, NULL, NULL);
  *u = tau / (SPL__KNOTS(s)[*k + 1] - SPL__KNOTS(s)[*k]);
  if (*u > 1.0) *u = 1.0;
  if (*u < 0.0) *u = 0.0;
}


spl_code spl_length (const spl_spline *s, double t0, double t1, double *len,
                     spl_status *st) {
  double C[4 * SPL__GEOM_MAX_D], lo, hi, total = 0.0, ua, ub;
  size_t ka, kb, k;
  spl_code rc;
  if ((rc = spl__check_geometry(s, st)) != SPL_OK
      || (rc = spl__need(len, SPL_FIELD_OUTPUT, "len", st)) != SPL_OK)
    return rc;
  if ((rc = spl__check_range(s, t0, t1, st)) != SPL_OK) return rc;
  spl_domain(s, &lo, &hi);
  t0 = t0 < lo ? lo : t0 > hi ? hi : t0;  /* within rounding of an end */
  t1 = t1 < lo ? lo : t1 > hi ? hi : t1;
  if (t1 < t0) { const double x = t0; t0 = t1; t1 = x; }
  where(s, t0, &ka, &ua);
  where(s, t1, &kb, &ub);
  if (t1 == hi) { kb = s->n - 2; ub = 1.0; }
  if (ka == kb) { *len = piece(s, ka, ua, ub, C); return SPL_OK; }
  total = piece(s, ka, ua, 1.0, C);
  for (k = ka + 1; k < kb; k++) total += piece(s, k, 0.0, 1.0, C);
  total += piece(s, kb, 0.0, ub, C);
  *len = total;
  return SPL_OK;
}


spl_code spl_length_table (const spl_spline *s, double *cum, spl_status *st) {
  double C[4 * SPL__GEOM_MAX_D];
  size_t k;
  spl_code rc;
  if ((rc = spl__check_geometry(s, st)) != SPL_OK
      || (rc = spl__need(cum, SPL_FIELD_OUTPUT, "cum", st)) != SPL_OK)
    return rc;
  cum[0] = 0.0;
  for (k = 0; k + 1 < s->n; k++) cum[k + 1] = cum[k] + piece(s, k, 0.0, 1.0, C);
  return SPL_OK;
}


spl_code spl_at_length (const spl_spline *s, const double *cum, double L,
                        double *t, spl_status *st) {
  const size_t n = s ? s->n : 0;
  double C[4 * SPL__GEOM_MAX_D], a = 0.0, b = 1.0, u, target, seg;
  size_t lo, hi, k;
  speed v;
  int it;
  spl_code rc;
  if ((rc = spl__check_geometry(s, st)) != SPL_OK
      || (rc = spl__need(cum, SPL_FIELD_DISTANCE, "cum", st)) != SPL_OK
      || (rc = spl__need(t, SPL_FIELD_OUTPUT, "t", st)) != SPL_OK)
    return rc;
  if (!(L >= 0.0 && L <= cum[n - 1]))
    return spl__fail(st, SPL_EDOMAIN,
                     spl__at_value(SPL_FIELD_DISTANCE, SPL_ITEM_NONE, 0,
                                   SPL_NO_COORD, L), NULL,
                     "the distance %g is outside [0, %g], the curve's length",
                     L, cum[n - 1]);
  lo = 0;
  hi = n - 1;  /* cum[lo] <= L <= cum[hi] */
  while (hi - lo > 1) {
    const size_t mid = lo + (hi - lo) / 2;
    if (cum[mid] <= L) lo = mid; else hi = mid;
  }
  k = lo;
  seg = cum[k + 1] - cum[k];
  target = L - cum[k];
  if (seg <= 0.0 || target <= 0.0) { *t = SPL__KNOTS(s)[k]; return SPL_OK; }
  if (target >= seg) { *t = SPL__KNOTS(s)[k + 1]; return SPL_OK; }
  spl__ucoeffs(s, k, C, NULL);
  v.C = C;
  v.d = s->d;
  u = target / seg;  /* the chord guess */
  for (it = 0; it < 100; it++) {
    const double f = integrate(&v, 0.0, u) - target;
    const double df = speed_at(&v, u);
    double nu;
    if (fabs(f) <= 1e-14 * seg) break;
    if (f > 0.0) b = u; else a = u;
    nu = df > 0.0 ? u - f / df : 0.5 * (a + b);
    if (!(nu > a && nu < b)) nu = 0.5 * (a + b);  /* safeguard */
    if (fabs(nu - u) <= 1e-16) { u = nu; break; }
    u = nu;
  }
  *t = SPL__KNOTS(s)[k] + u * (SPL__KNOTS(s)[k + 1] - SPL__KNOTS(s)[k]);
  return SPL_OK;
}
