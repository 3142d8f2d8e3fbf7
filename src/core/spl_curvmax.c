/*
** spl_curvmax.c -- the largest curvature over a range, and where it is.
**
** Per segment, in its u-form (spl_segment.h): with Q1 = dP/du and
** Q2 = d2P/du2, the curvature is k(u) = |Q1 x Q2| / |Q1|^3 (the powers
** of h of P'(t) = Q1 / h and P''(t) = Q2 / h^2 cancel). A 1-D
** spline y(t) is taken as its graph (t, y(t)): Q1 = (h, y_u),
** Q2 = (0, y_uu). The candidates are 33 evenly spaced u and every minimum
** of the speed (a root of the cubic Q1.Q2, where a near-cusp puts a
** narrow peak that a grid could miss). Each candidate higher than a
** neighbour and no lower than the other is moved onto the maximum it
** stands for by bisection of the sign of the curvature's derivative (an
** exact expression in Q1, Q2, Q3, below) in the bracket its neighbours
** make: the value of k is flat to rounding within 1e-8 of a maximum, its
** derivative's sign is not, so the maximum is located to 1e-9 in t (or
** as finely as u resolves). Bisection never leaves its bracket.
** Where the tangent vanishes (a cusp) the curvature is unbounded: inf.
*/
#include <math.h>

#include "spl_geometry.h"
#include "spl_poly.h"
#include "spl_segment.h"
#include "spl_vec.h"

#define GRID 32          /* intervals of the candidate grid, per segment */
#define T_TOL 1e-9       /* how closely a maximum is located, in t */
#define MAXC (GRID + 1 + 3)

typedef struct curve {
  const double *C;       /* the segment's u-form coefficients, 4d */
  size_t d;
  double h;
} curve;


/* The scaled derivatives Q1, Q2, Q3 at u in q (3 rows of D), D = 2 for
** the graph of a 1-D spline; returns the scale m (0: no speed and no
** acceleration). Dividing by m changes neither the curvature's formula
** below nor the sign of its derivative. */
static double derivs (const curve *c, double u, double *q, size_t *Dp) {
  const size_t D = c->d == 1 ? 2 : c->d;
  double m = 0.0;
  size_t j;
  if (c->d == 1) {  /* the graph (t, y(t)): x = T_k + h u */
    q[0] = c->h;
    q[D] = 0.0;
    q[2 * D] = 0.0;
    q[1] = spl__ucubic(c->C, 1, 1, u);
    q[D + 1] = spl__ucubic(c->C, 1, 2, u);
    q[2 * D + 1] = spl__ucubic(c->C, 1, 3, u);
  }
  else
    for (j = 0; j < D; j++) {
      q[j] = spl__ucubic(c->C + j, D, 1, u);
      q[D + j] = spl__ucubic(c->C + j, D, 2, u);
      q[2 * D + j] = spl__ucubic(c->C + j, D, 3, u);
    }
  for (j = 0; j < 2 * D; j++) if (fabs(q[j]) > m) m = fabs(q[j]);
  if (m > 0.0) for (j = 0; j < 3 * D; j++) q[j] /= m;
  *Dp = D;
  return m;
}


/* a x b . c x d, the inner product of two bivectors (for D = 2 and 3 the
** cross products themselves, so nothing cancels). */
static double wedge_dot (const double *a, const double *b, const double *c,
                         const double *e, size_t D) {
  size_t i, j;
  double s = 0.0;
  if (D == 2) return spl__cross2(a, b) * spl__cross2(c, e);
  if (D == 3) {
    for (i = 0; i < 3; i++) {
      const size_t i1 = (i + 1) % 3, i2 = (i + 2) % 3;
      s += (a[i1] * b[i2] - a[i2] * b[i1]) * (c[i1] * e[i2] - c[i2] * e[i1]);
    }
    return s;
  }
  {  /* (a.c)(b.d) - (a.d)(b.c) */
    double ac = 0.0, be = 0.0, ae = 0.0, bc = 0.0;
    for (j = 0; j < D; j++) {
      ac += a[j] * c[j];
      be += b[j] * e[j];
      ae += a[j] * e[j];
      bc += b[j] * c[j];
    }
    return ac * be - ae * bc;
  }
}


/* The curvature at u. */
static double kappa (const curve *c, double u) {
  double q[3 * (SPL__GEOM_MAX_D + 1)], A, B;
  size_t D;
  const double m = derivs(c, u, q, &D);
  if (m == 0.0) return INFINITY;  /* no speed: a cusp */
  B = spl__dot(q, q, D);
  if (B == 0.0) return INFINITY;
  A = wedge_dot(q, q + D, q, q + D, D);
  if (A < 0.0) A = 0.0;
  return sqrt(A) / (B * sqrt(B)) / m;
}


/* The sign of the curvature's derivative at u: with A = |Q1 x Q2|^2 and
** B = |Q1|^2, k^2 = A / B^3 and (k^2)' has the sign of
** F = A' B - 3 A B', A' = 2 (Q1 x Q2).(Q1 x Q3), B' = 2 Q1.Q2. Its root
** is found to the last bits of u, where k itself is flat to rounding
** long before 1e-9. */
static double slope (const curve *c, double u) {
  double q[3 * (SPL__GEOM_MAX_D + 1)];
  size_t D;
  const double m = derivs(c, u, q, &D);
  const double *q1 = q, *q2 = q + D, *q3 = q + 2 * D;
  double A, B, dA, dB;
  if (m == 0.0) return 0.0;
  A = wedge_dot(q1, q2, q1, q2, D);
  B = spl__dot(q1, q1, D);
  dA = 2.0 * wedge_dot(q1, q2, q1, q3, D);
  dB = 2.0 * spl__dot(q1, q2, D);
  return dA * B - 3.0 * A * dB;
}


/* The roots in (a, b) of Q1.Q2, the derivative of half the squared speed
** (a cubic), into u; returns how many. */
static int speed_minima (const curve *c, double a, double b, double *u) {
  const size_t d = c->d;
  double p[4] = {0.0, 0.0, 0.0, 0.0}, m = 0.0;
  size_t j;
  for (j = 0; j < 4 * d; j++) if (fabs(c->C[j]) > m) m = fabs(c->C[j]);
  if (m == 0.0) return 0;
  for (j = 0; j < d; j++) {  /* scaled by 1/m^2: the roots do not change */
    const double c2 = c->C[d + j] / m, c3 = c->C[2 * d + j] / m;
    const double c4 = c->C[3 * d + j] / m;
    p[0] += 2.0 * c2 * c3;
    p[1] += 6.0 * c2 * c4 + 4.0 * c3 * c3;
    p[2] += 18.0 * c3 * c4;
    p[3] += 18.0 * c4 * c4;
  }
  return spl__poly_roots(p, 3, a, b, u);
}


/* The local maximum in [lo, hi], where the curvature rises at lo and
** falls at hi (fl > 0 > fh), by bisection of the slope's sign: the
** bracket never grows and every step halves it. */
static double refine (const curve *c, double lo, double hi) {
  const double tol = 0.01 * T_TOL / c->h;
  int it;
  for (it = 0; it < 200 && hi - lo > tol && hi - lo > 4.0 * DBL_EPSILON;
       it++) {
    const double mid = 0.5 * (lo + hi), f = slope(c, mid);
    if (f == 0.0) return mid;
    if (f > 0.0) lo = mid; else hi = mid;
  }
  return 0.5 * (lo + hi);
}


/* Candidate i, a sampled local maximum, moved onto the maximum it stands
** for: inside the bracket its neighbours make, on the side where the
** slope changes sign; a maximum at an end of the range stays there. */
static void polish (const curve *c, double *u, double *v, int i, int m) {
  const double f = slope(c, u[i]);
  double lo, hi;
  if (f == 0.0) return;
  if (f > 0.0) {
    if (i + 1 == m || !(slope(c, u[i + 1]) < 0.0)) return;
    lo = u[i];
    hi = u[i + 1];
  }
  else {
    if (i == 0 || !(slope(c, u[i - 1]) > 0.0)) return;
    lo = u[i - 1];
    hi = u[i];
  }
  u[i] = refine(c, lo, hi);
  v[i] = kappa(c, u[i]);
}


/* The largest curvature of segment k between u = a and u = b, and its u. */
static double segment_max (const spl_spline *s, size_t k, double a, double b,
                           double *C, double *ubest) {
  double u[MAXC], v[MAXC], r[3], best;
  int w[MAXC];
  curve c;
  int i, j, m = 0, nr;
  spl__ucoeffs(s, k, C, NULL);
  c.C = C;
  c.d = s->d;
  c.h = SPL__KNOTS(s)[k + 1] - SPL__KNOTS(s)[k];
  for (i = 0; i <= GRID; i++) u[m++] = a + (b - a) * ((double)i / GRID);
  u[GRID] = b;
  nr = b > a ? speed_minima(&c, a, b, r) : 0;
  for (j = 0; j < nr; j++) {  /* into the sorted grid */
    for (i = m; i > 0 && u[i - 1] > r[j]; i--) u[i] = u[i - 1];
    u[i] = r[j];
    m++;
  }
  for (i = 0; i < m; i++) v[i] = kappa(&c, u[i]);
  for (i = 0; i < m; i++) {  /* every local maximum but plateaus */
    const double left = i > 0 ? v[i - 1] : -1.0;
    const double right = i + 1 < m ? v[i + 1] : -1.0;
    if (v[i] < INFINITY && v[i] >= left && v[i] >= right
        && (v[i] > left || v[i] > right))
      w[i] = 1;
    else w[i] = 0;
  }
  for (i = 0; i < m; i++) if (w[i]) polish(&c, u, v, i, m);
  best = -1.0;
  for (i = 0; i < m; i++)
    if (v[i] > best) { best = v[i]; *ubest = u[i]; }
  return best;
}


spl_code spl_max_curvature (const spl_spline *s, double t0, double t1,
                            double *t, double *k, spl_status *st) {
  double C[4 * SPL__GEOM_MAX_D], ua, ub, best = -1.0, ubest = 0.0;
  size_t ka, kb, seg, kbest = 0;
  spl_code rc;
  if ((rc = spl__check_geometry(s, st)) != SPL_OK) return rc;
  if ((rc = spl__check_range(s, t0, t1, st)) != SPL_OK) return rc;
  if (t == NULL || k == NULL)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_OUTPUT, SPL_ITEM_NONE, 0),
                     NULL, "t and k must not be NULL");
  if (t1 < t0) { const double x = t0; t0 = t1; t1 = x; }
  spl__range_of(s, t0, t1, &ka, &ua, &kb, &ub);
  for (seg = ka; seg <= kb; seg++) {
    double u = 0.0;
    const double v = segment_max(s, seg, seg == ka ? ua : 0.0,
                                 seg == kb ? ub : 1.0, C, &u);
    if (v > best) { best = v; ubest = u; kbest = seg; }
  }
  *k = best;
  *t = ubest == 1.0 ? SPL__KNOTS(s)[kbest + 1]
     : SPL__KNOTS(s)[kbest]
       + ubest * (SPL__KNOTS(s)[kbest + 1] - SPL__KNOTS(s)[kbest]);
  return SPL_OK;
}
