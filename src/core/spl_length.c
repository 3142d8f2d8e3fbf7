/*
** spl_length.c -- arc length and its inverse (docs/math.md, "Arc length").
**
** In a segment's normalised parameter u (spl_segment.h), |P'(t)| dt =
** |dP/du| du, so a segment's length is the integral of |Q(u)| over u in
** [0, 1], Q(u) = C_2 + 2 C_3 u + 3 C_4 u^2: free of the segment's scale.
**
** |Q| is not smooth where Q vanishes (a cusp; every zero of x' in 1-D)
** and nearly not at a sharp minimum of the speed; a quadrature whose nodes
** miss such a point near the end of an interval accepts a wrong value. So
** each segment is first split where |Q| has its extrema: at the roots of Q
** in 1-D, of Q . Q' (the derivative of |Q|^2 / 2, a cubic) in d >= 2.
** Between two split points |Q| is monotone, and smooth but for a near-cusp
** at one end, which adaptive bisection resolves. A segment that a cheap
** bound shows to be smooth (smooth(): most of a densely sampled curve) is
** left whole.
**   d = 1: Q keeps its sign on a piece, so the piece's length is exactly
**     |x(b) - x(a)| (the total variation), taken as the integral of Q,
**     (b - a) (C_2 + C_3 (a + b) + C_4 (a^2 + a b + b^2)), which never
**     subtracts two values of x.
**   d >= 2: adaptive 8-point Gauss-Legendre (exact for degree 15): an
**     interval is halved until its halves agree with the whole to
**     SPL__LEN_TOL of the segment's length per unit of u. The accepted
**     halves are the segment's cells: 8 points integrate |Q| to that
**     tolerance over each cell and over any part of one.
** A segment is thus a list of cells with their lengths. Every length, in
** the table or between any two t, and every inverse, is read from the
** same cells: whole cells by their stored lengths, the cell at an end of
** the range by the same rule over the part of it inside. So the length
** from T_1 is continuous and increasing in t, at a knot it is the table's
** entry, and the inverse is Newton's method (the derivative is |Q|)
** safeguarded by bisection inside one cell. Segment lengths are summed
** with Neumaier's compensation: a long curve loses no digits in the sum.
*/
#include <float.h>
#include <math.h>
#include <string.h>

#include "spl_geometry.h"
#include "spl_poly.h"
#include "spl_segment.h"

#define SPL__LEN_TOL 1e-13     /* of the segment's length, per unit of u */
#define SPL__LEN_DEPTH 50
#define SPL__LEN_CELLS 256     /* at most, per segment */
#define SPL__LEN_ENDS (4.0 * DBL_EPSILON)  /* distances this close (relative
                                              to the length) to 0 or L are
                                              that end */

/* 8-point Gauss-Legendre on [-1, 1] (Abramowitz & Stegun, table 25.4). */
static const double gl_x[4] = {0.1834346424956498, 0.5255324099163290,
                               0.7966664774136267, 0.9602898564975363};
static const double gl_w[4] = {0.3626837833783620, 0.3137066458778873,
                               0.2223810344533745, 0.1012285362903763};

/* One segment in cells. Coefficients beyond 2^+-400 are scaled by a power
** of two to at most 1 (exactly: lengths scale back by ldexp), so that
** tolerances neither underflow nor overflow. */
typedef struct seg {
  double C[4 * SPL__GEOM_MAX_D];      /* u-form coefficients, scaled */
  int e;                              /* lengths are ldexp(scaled, e) */
  size_t d;
  double x[SPL__LEN_CELLS + 1];       /* 0 = x[0] < x[1] < .. < x[nc] = 1 */
  double len[SPL__LEN_CELLS];         /* each cell's (scaled) length */
  int nc;
} seg;


/* |dP/du| at u (scaled). */
static double speed_at (const seg *v, double u) {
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


static double gl8 (const seg *v, double a, double b) {
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  double s = 0.0;
  int i;
  for (i = 0; i < 4; i++)
    s += gl_w[i] * (speed_at(v, c - h * gl_x[i]) + speed_at(v, c + h * gl_x[i]));
  return s * h;
}


/* The (scaled) length over [a, b], inside one piece and one cell. */
static double part (const seg *v, double a, double b) {
  const double *C = v->C;
  if (!(b > a)) return 0.0;
  if (v->d == 1)  /* the integral of Q, of one sign on the piece */
    return fabs((b - a) * (C[1] + C[2] * (a + b) + C[3] * (a * a + a * b + b * b)));
  return gl8(v, a, b);
}


static void cell (seg *v, double b, double len) {
  v->x[++v->nc] = b;
  v->len[v->nc - 1] = len;
}


/* Halves [a, b] until two halves agree with the whole to tol (absolute, in
** proportion to the width: each half gets half of it, so the errors sum
** to at most the tolerance of the whole piece, and it stays above the
** rounding of |Q|); the halves are cells. On a monotone piece only a
** near-cusp at one end asks for depth, a level per factor of 2 in its
** sharpness; budget (refinements left) keeps the cells in the array. */
static void refine (seg *v, double a, double b, double whole, double tol,
                    int depth, int *budget) {
  const double m = 0.5 * (a + b);
  const double l = gl8(v, a, m), r = gl8(v, m, b);
  if (!(m > a && m < b)) { cell(v, b, l + r); return; }
  if (fabs(l + r - whole) <= tol || depth == 0 || *budget <= 0) {
    cell(v, m, l);
    cell(v, b, r);
    return;
  }
  --*budget;
  refine(v, a, m, l, 0.5 * tol, depth - 1, budget);
  refine(v, m, b, r, 0.5 * tol, depth - 1, budget);
}


/* The split points of v (scaled): the roots in [0, 1] of Q (d = 1) or of
** Q . Q' (d >= 2), Q = q0 + q1 u + q2 u^2. */
static int split_points (const seg *v, double *r) {
  const size_t d = v->d;
  const double *C = v->C;
  double c[4] = {0.0, 0.0, 0.0, 0.0};
  size_t j;
  for (j = 0; j < d; j++) {
    const double q0 = C[d + j], q1 = 2.0 * C[2 * d + j];
    const double q2 = 3.0 * C[3 * d + j];
    if (d == 1) {
      c[0] = q0, c[1] = q1, c[2] = q2;
    }
    else {  /* (q0 + q1 u + q2 u^2) . (q1 + 2 q2 u) */
      c[0] += q0 * q1;
      c[1] += q1 * q1 + 2.0 * q0 * q2;
      c[2] += 3.0 * q1 * q2;
      c[3] += 2.0 * q2 * q2;
    }
  }
  return spl__poly_roots(c, d == 1 ? 2 : 3, 0.0, 1.0, r);
}


/* 1 if |Q| is provably smooth at the scale of the segment, so that it needs
** no split: Q . Q, continued to z = u + i y, has a positive real part for
** u in [0, 1] and |y| <= 1/8. With Q(u) = Q_h + Q'_h (u - 1/2) + q2 (u -
** 1/2)^2 (Q_h, Q'_h at u = 1/2), |Q| lies in [m, M] = |Q_h| -+ (|Q'_h| / 2
** + |q2| / 4) and |Q'| <= M1 = |Q'_h| + |q2| over the segment, and Re Q(z) .
** Q(z) >= |Q|^2 - y^2 (2 |Q| |q2| + |Q'|^2), positive if 64 m^2 > 2 M |q2|
** + M1^2. Dense points on a smooth curve pass it (splitting would buy
** nothing there); a segment whose speed changes by much of itself along
** it fails it and is cut. */
static int smooth (const seg *v) {
  const size_t d = v->d;
  const double *C = v->C;
  double qh = 0.0, dqh = 0.0, q2 = 0.0, m, M, M1, spread;
  size_t j;
  if (d == 1) return 0;  /* the roots of x' are cheap and the length exact */
  for (j = 0; j < d; j++) {
    const double c2 = C[d + j], c3 = C[2 * d + j], c4 = C[3 * d + j];
    const double a = c2 + 0.5 * (2.0 * c3) + 0.25 * (3.0 * c4);
    const double b = 2.0 * c3 + 3.0 * c4;  /* Q'(1/2) = q1 + q2 */
    qh += a * a;
    dqh += b * b;
    q2 += 9.0 * c4 * c4;
  }
  qh = sqrt(qh);
  dqh = sqrt(dqh);
  q2 = sqrt(q2);
  spread = 0.5 * dqh + 0.25 * q2;
  m = qh - spread;
  M = qh + spread;
  M1 = dqh + q2;
  return m > 0.0 && 64.0 * m * m > 2.0 * M * q2 + M1 * M1;
}


/* Segment k in cells: its scaled coefficients, the split points (the
** roots in (0, 1) of Q for d = 1, of Q . Q' for d >= 2), and the cells of
** each piece between them. */
static void build (const spl_spline *s, size_t k, seg *v) {
  const size_t d = s->d;
  double *C = v->C;
  double big = 0.0, r[3], u[5], w[4], est = 0.0;
  size_t j;
  int i, m = 0, budget;
  spl__ucoeffs(s, k, C, NULL);
  v->d = d;
  v->e = 0;
  u[0] = 0.0;
  for (j = d; j < 4 * d; j++) if (fabs(C[j]) > big) big = fabs(C[j]);
  if (big > 0.0 && isfinite(big)) {
    if (big < 0x1p-400 || big > 0x1p400) {  /* else nothing is near a limit */
      (void)frexp(big, &v->e);
      for (j = d; j < 4 * d; j++) C[j] = ldexp(C[j], -v->e);
    }
    if (!smooth(v)) {
      const int nr = split_points(v, r);
      for (i = 0; i < nr; i++)
        if (r[i] > u[m] && r[i] < 1.0) u[++m] = r[i];
    }
  }
  u[++m] = 1.0;
  v->x[0] = 0.0;
  v->nc = 0;
  if (d == 1) {  /* a piece is a cell, its length exact */
    for (i = 0; i < m; i++) cell(v, u[i + 1], part(v, u[i], u[i + 1]));
    return;
  }
  for (i = 0; i < m; i++) est += w[i] = gl8(v, u[i], u[i + 1]);
  budget = (SPL__LEN_CELLS - 2 * m) / 2;
  for (i = 0; i < m; i++)
    refine(v, u[i], u[i + 1], w[i], SPL__LEN_TOL * est * (u[i + 1] - u[i]),
           SPL__LEN_DEPTH, &budget);
  v->x[v->nc] = 1.0;
}


/* The length of segment v between u = a and u = b, 0 <= a <= b <= 1: whole
** cells by their lengths, in order, so that [0, 1] gives what the table
** holds and [0, x[c]] a sum the longer ranges extend. */
static double between (const seg *v, double a, double b) {
  double len = 0.0;
  int c;
  for (c = 0; c < v->nc && v->x[c] < b; c++) {
    const double lo = v->x[c], hi = v->x[c + 1];
    if (hi <= a) continue;
    len += a <= lo && hi <= b ? v->len[c]
         : part(v, a > lo ? a : lo, b < hi ? b : hi);
  }
  return v->e == 0 ? len : ldexp(len, v->e);
}


/* A sum of many lengths without the loss of n roundings (Neumaier). */
typedef struct sum {
  double s, c;
} sum;

static void add (sum *a, double x) {
  const double t = a->s + x;
  if (fabs(a->s) >= fabs(x)) a->c += (a->s - t) + x;
  else a->c += (x - t) + a->s;
  a->s = t;
}

static double total (const sum *a) {
  return isfinite(a->s) ? a->s + a->c : a->s;  /* no inf - inf */
}


/* t as (segment, u) inside the domain; the domain's end is the last
** segment's u = 1 (a periodic lookup would wrap it to the start). */
static void where (const spl_spline *s, double t, size_t *k, double *u) {
  const double *T = SPL__KNOTS(s);
  double tau;
  if (t >= T[s->n - 1]) { *k = s->n - 2; *u = 1.0; return; }
  spl_locate(s, t, k, &tau, NULL, NULL);
  *u = tau / (T[*k + 1] - T[*k]);
  if (*u > 1.0) *u = 1.0;
  if (*u < 0.0) *u = 0.0;
}


/* t, which spl__check_range has let through, inside the domain. */
static double clamp_to_domain (const spl_spline *s, double t) {
  const double lo = SPL__KNOTS(s)[0], hi = SPL__KNOTS(s)[s->n - 1];
  return t < lo ? lo : t > hi ? hi : t;
}


spl_code spl_length (const spl_spline *s, double t0, double t1, double *len,
                     spl_status *st) {
  seg v;
  sum acc = {0.0, 0.0};
  double ua, ub;
  size_t ka, kb, k;
  spl_code rc;
  if ((rc = spl__check_geometry(s, st)) != SPL_OK
      || (rc = spl__need(len, SPL_FIELD_OUTPUT, "len", st)) != SPL_OK)
    return rc;
  if ((rc = spl__check_range(s, t0, t1, st)) != SPL_OK) return rc;
  t0 = clamp_to_domain(s, t0);  /* within rounding of an end: the end */
  t1 = clamp_to_domain(s, t1);
  if (t1 < t0) { const double x = t0; t0 = t1; t1 = x; }
  where(s, t0, &ka, &ua);
  where(s, t1, &kb, &ub);
  if (ka == kb) {
    build(s, ka, &v);
    *len = between(&v, ua, ub);
    return SPL_OK;
  }
  /* the same sums in the same order as spl_length_table, so that from T_1
  ** the length at a knot is the table's entry */
  build(s, ka, &v);
  add(&acc, between(&v, ua, 1.0));
  for (k = ka + 1; k < kb; k++) {
    build(s, k, &v);
    add(&acc, between(&v, 0.0, 1.0));
  }
  build(s, kb, &v);
  add(&acc, between(&v, 0.0, ub));
  *len = total(&acc);
  return SPL_OK;
}


spl_code spl_length_table (const spl_spline *s, double *cum, spl_status *st) {
  seg v;
  sum acc = {0.0, 0.0};
  size_t k;
  spl_code rc;
  if ((rc = spl__check_geometry(s, st)) != SPL_OK
      || (rc = spl__need(cum, SPL_FIELD_OUTPUT, "cum", st)) != SPL_OK)
    return rc;
  cum[0] = 0.0;
  for (k = 0; k + 1 < s->n; k++) {
    double c;
    build(s, k, &v);
    add(&acc, between(&v, 0.0, 1.0));
    c = total(&acc);
    cum[k + 1] = c >= cum[k] ? c : cum[k];  /* never down, not even an ulp */
  }
  return SPL_OK;
}


/* The u in cell c of v where the (scaled) length from the cell's start
** reaches target, 0 < target < v->len[c]. */
static double invert (const seg *v, int c, double target) {
  const double lo = v->x[c], len = v->len[c];
  double a = lo, b = v->x[c + 1];
  double u = a + (b - a) * (target / len);  /* the chord guess */
  int it;
  for (it = 0; it < 60; it++) {
    const double f = part(v, lo, u) - target;
    const double df = speed_at(v, u);
    double nu;
    if (f == 0.0) break;
    if (f > 0.0) b = u; else a = u;
    nu = df > 0.0 ? u - f / df : 0.5 * (a + b);
    if (!(nu > a && nu < b)) nu = 0.5 * (a + b);  /* safeguard */
    if (fabs(nu - u) <= DBL_EPSILON * u || !(nu > a && nu < b)) break;
    u = nu;
  }
  return u;
}


spl_code spl_at_length (const spl_spline *s, const double *cum, double L,
                        double *t, spl_status *st) {
  const size_t n = s ? s->n : 0;
  const double *T;
  double whole, slack, target;
  size_t lo, hi, k;
  seg v;
  int i;
  spl_code rc;
  if ((rc = spl__check_geometry(s, st)) != SPL_OK
      || (rc = spl__need(cum, SPL_FIELD_DISTANCE, "cum", st)) != SPL_OK
      || (rc = spl__need(t, SPL_FIELD_OUTPUT, "t", st)) != SPL_OK)
    return rc;
  T = SPL__KNOTS(s);
  whole = cum[n - 1];
  slack = SPL__LEN_ENDS * whole;
  if (!(L >= -slack && L <= whole + slack))
    return spl__fail(st, SPL_EDOMAIN,
                     spl__at_value(SPL_FIELD_DISTANCE, SPL_ITEM_NONE, 0,
                                   SPL_NO_COORD, L), NULL,
                     "the distance %.17g is outside [0, %.17g], the curve's "
                     "length", L, whole);
  /* the ends, and distances within slack of them: T_1 and T_n, whatever
  ** zero-length segments (a hold) lie next to them */
  if (L <= slack) { *t = T[0]; return SPL_OK; }
  if (L >= whole - slack) { *t = T[n - 1]; return SPL_OK; }
  /* elsewhere the first t at that distance: the segment k with cum[k] <
  ** L <= cum[k + 1], which has a positive length */
  lo = 0;
  hi = n - 1;
  while (hi - lo > 1) {
    const size_t mid = lo + (hi - lo) / 2;
    if (cum[mid] < L) lo = mid; else hi = mid;
  }
  k = lo;
  if (L >= cum[k + 1]) { *t = T[k + 1]; return SPL_OK; }
  build(s, k, &v);
  target = L - cum[k];
  if (v.e != 0) target = ldexp(target, -v.e);  /* in the scaled units */
  for (i = 0; i < v.nc; i++) {
    double u;
    if (target > v.len[i] && i + 1 < v.nc) { target -= v.len[i]; continue; }
    u = target >= v.len[i] ? v.x[i + 1] : invert(&v, i, target);
    *t = u >= 1.0 ? T[k + 1] : T[k] + u * (T[k + 1] - T[k]);
    return SPL_OK;
  }
  *t = T[k + 1];  /* not reached: the last piece takes what is left */
  return SPL_OK;
}
