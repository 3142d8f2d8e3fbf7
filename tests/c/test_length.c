/*
** test_length.c -- arc length against truths computed here, apart from
** src/core/spl_length.c: in 1-D the exact total variation (|x| differences
** between the roots of x', found by the quadratic formula from
** spl_coeffs), in d >= 2 composite Gauss-Legendre in long double, split
** where the speed has extrema (roots found here by isolation and
** bisection) and graded geometrically toward every split point. Then:
** cusps and near-cusps, length(T_1, t) never decreasing, at_length round
** trips, the stated bound on thousands of random fits, and the end rules
** of at_length.
*/
#include <float.h>
#include <stdio.h>
#include <stdlib.h>

#include "helpers.h"

#define BOUND 1e-12  /* spline.h: spl_length's stated bound */

/* ------------------------------------------------------------------------
** The reference
** ---------------------------------------------------------------------- */

/* -DNG=16 -DGRADE=50 -DSUBCELLS=4, four times the work, moved no
** reference length of these tests by more than 2e-18 of itself */
#ifndef NG
#define NG 12          /* Gauss-Legendre points per cell */
#define GRADE 30       /* geometric cells toward each end of a piece */
#define SUBCELLS 1     /* uniform cells in each geometric one */
#endif

static long double glx[NG], glw[NG];

/* The nodes and weights on [-1, 1], by Newton's method on P_NG. */
static void gl_init (void) {
  const long double pi = 3.141592653589793238462643383279503L;
  int i, k, it;
  for (i = 0; i < NG; i++) {
    long double x = cosl(pi * (i + 0.75L) / (NG + 0.5L)), dp = 0.0L;
    for (it = 0; it < 100; it++) {
      long double p0 = 1.0L, p1 = x, dx;
      for (k = 2; k <= NG; k++) {
        const long double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = NG * (x * p1 - p0) / (x * x - 1.0L);
      dx = p1 / dp;
      x -= dx;
      if (fabsl(dx) < 1e-21L) break;
    }
    glx[i] = x;
    glw[i] = 2.0L / ((1.0L - x * x) * dp * dp);
  }
}


typedef struct rseg {  /* one segment in tau = t - T_k, from spl_coeffs */
  long double B[4][4];  /* B[order][coordinate] */
  size_t d;
} rseg;

static void rseg_of (const spl_spline *s, size_t k, rseg *r) {
  double B[16];
  size_t j, i;
  r->d = spl_dim(s);
  assert_int_equal(spl_coeffs(s, k, B), SPL_OK);
  for (i = 0; i < 4; i++)
    for (j = 0; j < r->d; j++) r->B[i][j] = B[i * r->d + j];
}

static long double rval (const rseg *r, size_t j, long double x) {
  return r->B[0][j] + x * (r->B[1][j] + x * (r->B[2][j] + x * r->B[3][j]));
}

static long double rspeed (const rseg *r, long double x) {
  long double ss = 0.0L;
  size_t j;
  for (j = 0; j < r->d; j++) {
    const long double q = r->B[1][j] + x * (2 * r->B[2][j] + x * 3 * r->B[3][j]);
    ss += q * q;
  }
  return sqrtl(ss);
}

/* The real roots of c0 + c1 x + c2 x^2 strictly inside (a, b), ascending. */
static int quad_roots (long double c0, long double c1, long double c2,
                       long double a, long double b, long double *out) {
  long double x[2];
  int n = 0, i, m = 0;
  if (c2 == 0.0L) {
    if (c1 != 0.0L) x[n++] = -c0 / c1;
  }
  else {
    const long double disc = c1 * c1 - 4.0L * c2 * c0;
    if (disc >= 0.0L) {
      const long double q = -0.5L * (c1 + (c1 < 0 ? -sqrtl(disc) : sqrtl(disc)));
      if (q == 0.0L) x[n++] = 0.0L;
      else { x[n++] = q / c2; x[n++] = c0 / q; }
    }
  }
  if (n == 2 && x[1] < x[0]) { const long double y = x[0]; x[0] = x[1]; x[1] = y; }
  for (i = 0; i < n; i++) if (x[i] > a && x[i] < b) out[m++] = x[i];
  return m;
}

static long double cubic_at (const long double *c, long double x) {
  return c[0] + x * (c[1] + x * (c[2] + x * c[3]));
}

/* The roots of the cubic c inside (a, b) where it changes sign: between
** its critical points (closed form) it is monotone; bisection there. */
static int cubic_roots (const long double *c, long double a, long double b,
                        long double *out) {
  long double ends[4], crit[2];
  int nc, i, m = 0, n = 0;
  nc = quad_roots(c[1], 2 * c[2], 3 * c[3], a, b, crit);
  ends[m++] = a;
  for (i = 0; i < nc; i++) ends[m++] = crit[i];
  ends[m++] = b;
  for (i = 0; i + 1 < m; i++) {
    long double lo = ends[i], hi = ends[i + 1];
    long double flo = cubic_at(c, lo), fhi = cubic_at(c, hi);
    int it;
    if (flo == 0.0L) { if (lo > a && (n == 0 || out[n - 1] < lo)) out[n++] = lo; continue; }
    if (fhi == 0.0L || (flo < 0) == (fhi < 0)) continue;
    for (it = 0; it < 200; it++) {
      const long double mid = 0.5L * (lo + hi);
      const long double fm = cubic_at(c, mid);
      if (!(mid > lo && mid < hi)) break;
      if ((fm < 0) == (flo < 0)) { lo = mid; flo = fm; } else hi = mid;
    }
    out[n++] = 0.5L * (lo + hi);
  }
  return n;
}

/* The split points of a segment over (a, b): roots of x' (d = 1) or of
** Q . Q' (d >= 2), Q = dP/dtau. */
static int rsplit (const rseg *r, long double a, long double b,
                   long double *out) {
  size_t j;
  if (r->d == 1)
    return quad_roots(r->B[1][0], 2 * r->B[2][0], 3 * r->B[3][0], a, b, out);
  {
    long double c[4] = {0, 0, 0, 0};
    for (j = 0; j < r->d; j++) {
      const long double q0 = r->B[1][j], q1 = 2 * r->B[2][j], q2 = 3 * r->B[3][j];
      c[0] += q0 * q1;
      c[1] += q1 * q1 + 2 * q0 * q2;
      c[2] += 3 * q1 * q2;
      c[3] += 2 * q2 * q2;
    }
    return cubic_roots(c, a, b, out);
  }
}

static long double gl_cell (const rseg *r, long double a, long double b) {
  const long double c = 0.5L * (a + b), h = 0.5L * (b - a);
  long double sum = 0.0L;
  int i;
  for (i = 0; i < NG; i++) sum += glw[i] * rspeed(r, c + h * glx[i]);
  return sum * h;
}

/* [a, b] in cells shrinking by halves toward a and toward b. */
static long double graded (const rseg *r, long double a, long double b) {
  const long double H = 0.5L * (b - a);
  long double sum = 0.0L;
  int side, g, c;
  for (side = 0; side < 2; side++) {
    const long double end = side ? b : a, dir = side ? -1.0L : 1.0L;
    long double outer = H;
    for (g = 0; g < GRADE; g++) {
      const long double inner = 0.5L * outer, w = (outer - inner) / SUBCELLS;
      for (c = 0; c < SUBCELLS; c++)
        sum += gl_cell(r, end + dir * (inner + c * w), end + dir * (inner + (c + 1) * w)) * dir;
      outer = inner;
    }
    sum += gl_cell(r, end, end + dir * outer) * dir;
  }
  return sum;
}

/* The reference length of segment k between tau = a and tau = b. */
static long double rlength_seg (const spl_spline *s, size_t k, long double a,
                                long double b) {
  rseg r;
  long double x[5], len = 0.0L;
  int m, i;
  rseg_of(s, k, &r);
  x[0] = a;
  m = 1 + rsplit(&r, a, b, x + 1);
  x[m] = b;
  for (i = 0; i < m; i++) {
    if (r.d == 1) len += fabsl(rval(&r, 0, x[i + 1]) - rval(&r, 0, x[i]));
    else len += graded(&r, x[i], x[i + 1]);
  }
  return len;
}

/* The reference length between t0 <= t1 (both in the domain), given the
** reference length of each segment in full (NULL: computed here), and in
** *touched the length of the segments the range touches. */
static long double rlength (const spl_spline *s, const long double *full,
                            double t0, double t1, long double *touched) {
  const double *T = spl_knots(s);
  const size_t n = spl_count(s);
  long double len = 0.0L, all = 0.0L;
  size_t k;
  for (k = 0; k + 1 < n; k++) {
    const double a = t0 > T[k] ? t0 : T[k], b = t1 < T[k + 1] ? t1 : T[k + 1];
    const long double whole = full ? full[k]
                            : rlength_seg(s, k, 0.0L, (long double)T[k + 1] - T[k]);
    if (b < a || (b == a && t0 != t1)) continue;
    len += a == T[k] && b == T[k + 1] ? whole
         : rlength_seg(s, k, (long double)a - T[k], (long double)b - T[k]);
    all += whole;
  }
  if (touched) *touched = all;
  return len;
}


/* ------------------------------------------------------------------------
** Random fits
** ---------------------------------------------------------------------- */

typedef struct rng {
  uint64_t s;
} rng;

static uint64_t next (rng *g) {  /* splitmix64 */
  uint64_t z = (g->s += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

static double uni (rng *g, double lo, double hi) {
  return lo + (hi - lo) * ((double)(next(g) >> 11) * 0x1.0p-53);
}

static int pick (rng *g, int m) { return (int)(next(g) % (uint64_t)m); }

/* A random fit of dimension d: random n, points (sometimes repeated or
** with a zero tangent), rule, parameterisation, ends. NULL if the fit
** refuses the draw. */
static spl_spline *random_fit (rng *g, size_t d) {
  double p[40 * 4], knots[40], lengths[40], tan[40 * 4], val[2][4];
  const size_t n = (size_t)(pick(g, 6) == 0 ? 2 + pick(g, 38) : 2 + pick(g, 10));
  const double scale = pow(10.0, uni(g, -3.0, 3.0));
  spl_fit_opts o = spl_fit_opts_default();
  spl_spline *s = NULL;
  size_t i, j;
  for (i = 0; i < n; i++) {
    for (j = 0; j < d; j++) {
      p[i * d + j] = scale * uni(g, -1.0, 1.0);
      tan[i * d + j] = pick(g, 5) == 0 ? 0.0 : scale * uni(g, -3.0, 3.0);
    }
    if (i > 0 && pick(g, 8) == 0) memcpy(p + i * d, p + (i - 1) * d, d * sizeof(double));
    lengths[i] = uni(g, 0.1, 2.0);
    knots[i] = i == 0 ? uni(g, -5.0, 5.0) : knots[i - 1] + lengths[i];
  }
  for (i = 0; i < 2; i++)
    for (j = 0; j < 4; j++) val[i][j] = scale * uni(g, -2.0, 2.0);
  o.param = (spl_param)pick(g, 6);
  o.alpha = uni(g, 0.0, 1.0);
  o.lengths = lengths;
  o.knots = knots;
  o.t0 = uni(g, -3.0, 3.0);
  o.rule = (spl_rule)pick(g, 9);
  o.tension = uni(g, -1.0, 1.0);
  o.continuity = uni(g, -1.0, 1.0);
  o.bias = uni(g, -1.0, 1.0);
  o.tangents = tan;
  o.tangents_in = pick(g, 2) ? tan : NULL;
  for (i = 0; i < 2; i++) {
    spl_end *e = i ? &o.last : &o.first;
    e->kind = (spl_end_kind)pick(g, 6);
    e->value = val[i];
    e->a = uni(g, 0.5, 2.0);
    e->b = uni(g, -1.0, 1.0);
  }
  if (o.first.kind == SPL_END_PERIODIC || o.last.kind == SPL_END_PERIODIC) {
    o.first.kind = o.last.kind = SPL_END_PERIODIC;
    memcpy(p + (n - 1) * d, p, d * sizeof(double));
  }
  if (spl_fit(p, n, d, &o, NULL, NULL, &s, NULL) != SPL_OK) return NULL;
  return s;
}

/* ------------------------------------------------------------------------
** Tests
** ---------------------------------------------------------------------- */

static double worst_whole, worst_part;

/* The whole length and a few parts of s against the reference: the error
** relative to the length (of the segments touched, for a part) within the
** bound, the largest kept in worst_whole and worst_part. */
static void check_against_reference (const spl_spline *s, rng *g) {
  const size_t n = spl_count(s);
  double cum[64], lo, hi, len;
  long double want, touched, full[64];
  size_t k;
  int r;
  spl_domain(s, &lo, &hi);
  assert_true(n <= 64);
  assert_int_equal(spl_length_table(s, cum, NULL), SPL_OK);
  for (k = 0; k + 1 < n; k++)
    full[k] = rlength_seg(s, k, 0.0L, (long double)spl_knots(s)[k + 1] - spl_knots(s)[k]);
  want = rlength(s, full, lo, hi, NULL);
  if (want > 0.0L) {
    const double e = (double)(fabsl(cum[n - 1] - want) / want);
    if (e > worst_whole) worst_whole = e;
    if (!(e <= BOUND)) {
      print_error("whole length %.17g, reference %.17Lg: relative error %g\n",
                  cum[n - 1], want, e);
      fail();
    }
  }
  else assert_true(cum[n - 1] == 0.0);
  for (r = 0; r < 3; r++) {
    double t0 = uni(g, lo, hi), t1 = uni(g, lo, hi);
    double e;
    if (r == 0) t0 = lo;  /* as the table is used */
    assert_int_equal(spl_length(s, t0, t1, &len, NULL), SPL_OK);
    if (t1 < t0) { const double x = t0; t0 = t1; t1 = x; }
    want = rlength(s, full, t0, t1, &touched);
    e = touched > 0.0L ? (double)(fabsl(len - want) / touched) : fabs(len);
    if (e > worst_part) worst_part = e;
    if (!(e <= BOUND)) {
      print_error("length(%.17g, %.17g) = %.17g, reference %.17Lg: error %g "
                  "of the segments touched\n", t0, t1, len, want, e);
      fail();
    }
  }
}


static void one_d_is_the_total_variation (void **state) {
  rng g = {16};
  int fits = 0;
  (void)state;
  worst_whole = worst_part = 0.0;
  while (fits < 1200) {
    spl_spline *s = random_fit(&g, 1);
    if (s == NULL) continue;
    check_against_reference(s, &g);
    spl_free(s);
    fits++;
  }
  print_message("1-D, %d random fits: largest relative error %.3g (whole), "
                "%.3g (parts, of the segments touched)\n", fits, worst_whole,
                worst_part);
}


static void random_fits_meet_the_bound (void **state) {
  rng g = {1365};
  int fits = 0;
  size_t d;
  (void)state;
  for (d = 2; d <= 4; d++) {
    worst_whole = worst_part = 0.0;
    for (fits = 0; fits < 800;) {
      spl_spline *s = random_fit(&g, d);
      if (s == NULL) continue;
      check_against_reference(s, &g);
      spl_free(s);
      fits++;
    }
    print_message("d = %zu, %d random fits: largest relative error %.3g "
                  "(whole), %.3g (parts, of the segments touched)\n", d, fits,
                  worst_whole, worst_part);
  }
}


/* A single segment over t in [0, 1] through the cubic
**     P(u) = A + B (u - c)^2 + E (u - c)^3 (+ eps F u),
** which stops (P'(c) = 0, a cusp) at u = c when eps = 0 and nearly stops
** when it is small: its ends and end tangents given as Hermite data. */
static spl_spline *cusp_fit (size_t d, double c, double eps, const double *B,
                             const double *E, const double *F) {
  double p[8], tan[8];
  static const double knots[2] = {0.0, 1.0};
  spl_fit_opts o = spl_fit_opts_default();
  size_t j;
  for (j = 0; j < d; j++) {
    const double a = -c, b = 1.0 - c;  /* u - c at the ends */
    p[j] = B[j] * a * a + E[j] * a * a * a;
    p[d + j] = B[j] * b * b + E[j] * b * b * b + eps * F[j];
    tan[j] = 2.0 * B[j] * a + 3.0 * E[j] * a * a + eps * F[j];
    tan[d + j] = 2.0 * B[j] * b + 3.0 * E[j] * b * b + eps * F[j];
  }
  o.param = SPL_PARAM_KNOTS;
  o.knots = knots;
  o.rule = SPL_RULE_GIVEN;
  o.tangents = tan;
  return fit_ok(p, 2, d, &o);
}


static void cusps_and_near_cusps (void **state) {
  static const double B[4] = {1.0, -0.5, 0.75, 0.25};
  static const double E[4] = {0.5, 2.0, -1.0, 1.5};
  static const double F[4] = {0.3, 1.0, -0.7, 0.2};
  /* where the old quadrature's nodes missed the kink: near the ends of
  ** its halves and quarters, and at them */
  static const double cs[] = {0.5, 0.25, 0.75, 0.5 + 1e-9, 0.25 - 1e-7,
                              0.125 + 3e-6, 0.3, 0.9, 1e-3, 1.0 - 1e-5};
  static const double epss[] = {0.0, 1e-2, 1e-4, 1e-6, 1e-9, 1e-12};
  size_t d, ci, ei;
  double worst = 0.0;
  (void)state;
  for (d = 2; d <= 4; d++)
    for (ci = 0; ci < sizeof cs / sizeof cs[0]; ci++)
      for (ei = 0; ei < sizeof epss / sizeof epss[0]; ei++) {
        spl_spline *s = cusp_fit(d, cs[ci], epss[ei], B, E, F);
        double len, cum[2], e;
        long double want;
        rseg r;
        long double x[4];
        int m;
        /* the reference splits where the test's own root finder says, and
        ** for the exact cusp that is c */
        rseg_of(s, 0, &r);
        m = rsplit(&r, 0.0L, 1.0L, x);
        if (epss[ei] == 0.0) {
          int i, found = 0;
          for (i = 0; i < m; i++)
            if (fabsl(x[i] - cs[ci]) < 1e-12L) found = 1;
          assert_true(found);
          assert_true(rspeed(&r, cs[ci]) < 1e-14L);
        }
        want = rlength(s, NULL, 0.0, 1.0, NULL);
        assert_int_equal(spl_length(s, 0.0, 1.0, &len, NULL), SPL_OK);
        assert_int_equal(spl_length_table(s, cum, NULL), SPL_OK);
        assert_true(cum[1] == len);
        e = (double)(fabsl(len - want) / want);
        if (e > worst) worst = e;
        if (!(e <= BOUND)) {
          print_error("d = %zu, cusp at %.17g, eps %g: %.17g, reference "
                      "%.17Lg (error %g)\n", d, cs[ci], epss[ei], len, want, e);
          fail();
        }
        /* up to the cusp and beyond it */
        assert_int_equal(spl_length(s, 0.0, cs[ci], &len, NULL), SPL_OK);
        want = rlength(s, NULL, 0.0, cs[ci], NULL);
        assert_true(fabsl(len - want) <= BOUND * rlength(s, NULL, 0.0, 1.0, NULL));
        spl_free(s);
      }
  print_message("cusps and near-cusps, d = 2..4: largest relative error "
                "%.3g\n", worst);
}


static double worst_trip_len, worst_trip_t;

/* length(T_1, t) on a grid of s's domain and around the given points (in
** steps of 1e-6 of their segment): never down, and at_length(length) back
** at t within 8 DBL_EPSILON L of arc length, which is within 1e-11 of the
** domain in t where the speed is above 1e-3 of the mean speed. */
static void check_monotone_and_round_trip (const spl_spline *s,
                                           const double *around, int na) {
  const size_t n = spl_count(s);
  const double *T = spl_knots(s);
  double cum[64], prev, lo, hi, step;
  int i, a;
  size_t k;
  spl_domain(s, &lo, &hi);
  assert_true(n <= 64);
  assert_int_equal(spl_length_table(s, cum, NULL), SPL_OK);
  for (a = -1; a < na; a++) {
    const int steps = a < 0 ? 3000 : 200;
    if (a >= 0) {
      for (k = 0; k + 2 < n && T[k + 1] <= around[a]; k++) {}
      step = 1e-6 * (T[k + 1] - T[k]);
    }
    else step = (hi - lo) / steps;
    prev = 0.0;
    for (i = 0; i <= steps; i++) {
      double t = a < 0 ? lo + step * i : around[a] + step * (i - steps / 2);
      double len, t2, len2, v[4], sp = 0.0;
      size_t j;
      if (t < lo) t = lo;
      if (t > hi) t = hi;
      assert_int_equal(spl_length(s, lo, t, &len, NULL), SPL_OK);
      if (!(len >= prev)) {
        print_error("length(T_1, %.17g) = %.17g < %.17g, the length a step "
                    "before\n", t, len, prev);
        fail();
      }
      prev = len;
      /* the round trip, in distance: back at the same length */
      assert_int_equal(spl_at_length(s, cum, len, &t2, NULL), SPL_OK);
      assert_int_equal(spl_length(s, lo, t2, &len2, NULL), SPL_OK);
      if (cum[n - 1] > 0.0 && fabs(len2 - len) / cum[n - 1] > worst_trip_len)
        worst_trip_len = fabs(len2 - len) / cum[n - 1];
      if (!(fabs(len2 - len) <= 8 * DBL_EPSILON * cum[n - 1])) {
        print_error("at_length(%.17g) = %.17g (from t = %.17g), whose length "
                    "is %.17g\n", len, t2, t, len2);
        fail();
      }
      /* and in t, where the curve moves */
      eval_ok(s, t, 1, v);
      for (j = 0; j < spl_dim(s); j++) sp += v[j] * v[j];
      if (sqrt(sp) * (hi - lo) > 1e-3 * cum[n - 1]) {
        if (fabs(t2 - t) / (hi - lo) > worst_trip_t)
          worst_trip_t = fabs(t2 - t) / (hi - lo);
        if (!(fabs(t2 - t) <= 1e-11 * (hi - lo))) {
          print_error("at_length(length(T_1, %.17g)) = %.17g\n", t, t2);
          fail();
        }
      }
    }
  }
}


static void length_from_the_start_never_decreases (void **state) {
  static const double B[3] = {1.0, -0.5, 0.75};
  static const double E[3] = {0.5, 2.0, -1.0};
  static const double F[3] = {0.3, 1.0, -0.7};
  rng g = {77};
  int fits = 0;
  (void)state;
  /* 1-D: around every root of x' */
  while (fits < 80) {
    spl_spline *s = random_fit(&g, 1);
    double around[64 * 2];
    int na = 0;
    size_t k;
    if (s == NULL) continue;
    for (k = 0; k + 1 < spl_count(s) && na < 120; k++) {
      rseg r;
      long double x[2];
      int m, i;
      rseg_of(s, k, &r);
      m = rsplit(&r, 0.0L, (long double)spl_knots(s)[k + 1] - spl_knots(s)[k], x);
      for (i = 0; i < m; i++) around[na++] = spl_knots(s)[k] + (double)x[i];
    }
    check_monotone_and_round_trip(s, around, na);
    spl_free(s);
    fits++;
  }
  /* cusps and near-cusps in 2-D and 3-D */
  {
    static const double cs[] = {0.5, 0.25 - 1e-7, 0.3};
    static const double epss[] = {0.0, 1e-6, 1e-10};
    size_t d, ci, ei;
    for (d = 2; d <= 3; d++)
      for (ci = 0; ci < 3; ci++)
        for (ei = 0; ei < 3; ei++) {
          spl_spline *s = cusp_fit(d, cs[ci], epss[ei], B, E, F);
          check_monotone_and_round_trip(s, cs + ci, 1);
          spl_free(s);
        }
  }
  print_message("round trips: largest error %.3g of the length in distance, "
                "%.3g of the domain in t\n", worst_trip_len, worst_trip_t);
}


static spl_spline *keyframes (const double *y, size_t n, spl_rule rule) {
  static const double knots[] = {0, 1, 2, 3, 4, 5};
  spl_fit_opts o = spl_fit_opts_default();
  o.param = SPL_PARAM_KNOTS;
  o.knots = knots;
  o.rule = rule;
  return fit_ok(y, n, 1, &o);
}


static void at_length_ends (void **state) {
  static const double path[] = {0, 0, 1, 2, 3, 3, 4, 1, 6, 0};
  spl_spline *s = fit_ok(path, 5, 2, NULL);
  const double *T = spl_knots(s);
  double cum[5], L, t;
  char msg[SPL_MSG_SIZE];
  spl_status st;
  int m;
  (void)state;
  assert_int_equal(spl_length_table(s, cum, NULL), SPL_OK);
  L = cum[4];
  /* within 4 DBL_EPSILON of L (relative) is the end, exactly T_n */
  assert_int_equal(spl_at_length(s, cum, L, &t, NULL), SPL_OK);
  assert_true(t == T[4]);
  assert_int_equal(spl_at_length(s, cum, L * (1 + DBL_EPSILON), &t, NULL), SPL_OK);
  assert_true(t == T[4]);
  assert_int_equal(spl_at_length(s, cum, L + 4 * DBL_EPSILON * L, &t, NULL), SPL_OK);
  assert_true(t == T[4]);
  for (m = 2; m < 1000; m++) {  /* as sample(m, "length") computes its last */
    assert_int_equal(spl_at_length(s, cum, L * ((double)(m - 1) / (double)(m - 1)),
                                   &t, NULL), SPL_OK);
    assert_true(t == T[4]);
    assert_int_equal(spl_at_length(s, cum, L * m / m, &t, NULL), SPL_OK);
    assert_true(t == T[4]);
    assert_int_equal(spl_at_length(s, cum, L / m * m, &t, NULL), SPL_OK);
    assert_true(t == T[4]);
  }
  /* and within that of 0 is T_1 */
  assert_int_equal(spl_at_length(s, cum, 0.0, &t, NULL), SPL_OK);
  assert_true(t == T[0]);
  assert_int_equal(spl_at_length(s, cum, -0.0, &t, NULL), SPL_OK);
  assert_true(t == T[0]);
  assert_int_equal(spl_at_length(s, cum, -DBL_EPSILON * L, &t, NULL), SPL_OK);
  assert_true(t == T[0]);
  /* beyond: an error that shows both numbers to 17 digits */
  assert_fails(spl_at_length(s, cum, L * (1 + 1e-10), &t, &st), st,
               SPL_EDOMAIN, "outside [0, ");
  snprintf(msg, sizeof msg, "the distance %.17g is outside [0, %.17g], the "
           "curve's length", L * (1 + 1e-10), L);
  assert_string_equal(st.message, msg);
  assert_int_equal(st.field, SPL_FIELD_DISTANCE);
  assert_true(st.value == L * (1 + 1e-10));
  assert_fails(spl_at_length(s, cum, L + 8 * DBL_EPSILON * L, &t, &st), st,
               SPL_EDOMAIN, "outside [0, ");
  assert_fails(spl_at_length(s, cum, -1e-10 * L, &t, &st), st, SPL_EDOMAIN,
               "outside [0, ");
  assert_true(st.value == -1e-10 * L);
  assert_fails(spl_at_length(s, cum, NAN, &t, &st), st, SPL_EDOMAIN,
               "the distance nan is outside");
  assert_fails(spl_at_length(s, cum, INFINITY, &t, &st), st, SPL_EDOMAIN,
               "the distance inf is outside");
  assert_fails(spl_at_length(s, NULL, 1.0, &t, &st), st, SPL_EARG,
               "must not be NULL");
  assert_fails(spl_length_table(s, NULL, &st), st, SPL_EARG, "must not be NULL");
  assert_fails(spl_length(s, 0.0, 1.0, NULL, &st), st, SPL_EARG,
               "must not be NULL");
  /* knots inside come back exactly */
  for (m = 1; m < 4; m++) {
    assert_int_equal(spl_at_length(s, cum, cum[m], &t, NULL), SPL_OK);
    assert_true(t == T[m]);
  }
  spl_free(s);
}


static void holds_at_the_ends_and_inside (void **state) {
  static const double hold[] = {0, 0, 1, 1};     /* holds first and last */
  static const double mid[] = {0, 1, 1, 2};      /* a hold inside */
  static const double flat[] = {5, 5, 5};        /* no length at all */
  double cum[4], t, len;
  spl_spline *s;
  spl_status st;
  (void)state;
  /* PCHIP keeps a flat stretch flat: segments 1 and 3 have no length */
  s = keyframes(hold, 4, SPL_RULE_PCHIP);
  assert_int_equal(spl_length_table(s, cum, NULL), SPL_OK);
  assert_true(cum[0] == 0.0 && cum[1] == 0.0);
  assert_near(cum[2], 1.0, 1e-15);
  assert_true(cum[3] == cum[2]);
  assert_int_equal(spl_at_length(s, cum, 0.0, &t, NULL), SPL_OK);
  assert_true(t == 0.0);
  assert_int_equal(spl_at_length(s, cum, cum[3], &t, NULL), SPL_OK);
  assert_true(t == 3.0);
  assert_int_equal(spl_at_length(s, cum, cum[3] * (1 + DBL_EPSILON), &t, NULL), SPL_OK);
  assert_true(t == 3.0);
  /* within 4 DBL_EPSILON of 0 (relative to the length) is still T_1 */
  assert_int_equal(spl_at_length(s, cum, 1e-300, &t, NULL), SPL_OK);
  assert_true(t == 0.0);
  assert_int_equal(spl_at_length(s, cum, 4 * DBL_EPSILON * cum[3], &t, NULL), SPL_OK);
  assert_true(t == 0.0);
  /* past that, the first t at that distance: inside segment 2, where
  ** x = 3 s^2 - 2 s^3 */
  assert_int_equal(spl_at_length(s, cum, 3e-12, &t, NULL), SPL_OK);
  assert_near(t, 1.0 + 1e-6, 1e-12);
  assert_int_equal(spl_at_length(s, cum, 0.5, &t, NULL), SPL_OK);
  assert_near(t, 1.5, 1e-15);  /* the symmetric S */
  assert_int_equal(spl_length(s, 0.0, t, &len, NULL), SPL_OK);
  assert_near(len, 0.5, 1e-15);
  spl_free(s);
  /* the C2 spline through the same keyframes overshoots: no hold, the
  ** same ends */
  s = keyframes(hold, 4, SPL_RULE_C2);
  assert_int_equal(spl_length_table(s, cum, NULL), SPL_OK);
  assert_true(cum[1] > 0.0 && cum[3] > cum[2]);
  assert_int_equal(spl_at_length(s, cum, 0.0, &t, NULL), SPL_OK);
  assert_true(t == 0.0);
  assert_int_equal(spl_at_length(s, cum, cum[3], &t, NULL), SPL_OK);
  assert_true(t == 3.0);
  spl_free(s);
  /* a hold inside: its distance is the hold's first t */
  s = keyframes(mid, 4, SPL_RULE_PCHIP);
  assert_int_equal(spl_length_table(s, cum, NULL), SPL_OK);
  assert_true(cum[2] == cum[1]);
  assert_int_equal(spl_at_length(s, cum, cum[1], &t, NULL), SPL_OK);
  assert_true(t == 1.0);
  assert_int_equal(spl_at_length(s, cum, cum[1] * (1 + 1e-15), &t, NULL), SPL_OK);
  assert_true(t > 2.0 && t < 2.0 + 1e-7);
  spl_free(s);
  /* a curve of no length: 0 is T_1, anything else an error */
  s = keyframes(flat, 3, SPL_RULE_C2);
  assert_int_equal(spl_length_table(s, cum, NULL), SPL_OK);
  assert_true(cum[2] == 0.0);
  assert_int_equal(spl_at_length(s, cum, 0.0, &t, NULL), SPL_OK);
  assert_true(t == 0.0);
  assert_fails(spl_at_length(s, cum, 1e-300, &t, &st), st, SPL_EDOMAIN,
               "outside [0, 0]");
  spl_free(s);
}


int main (void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(one_d_is_the_total_variation),
    cmocka_unit_test(cusps_and_near_cusps),
    cmocka_unit_test(random_fits_meet_the_bound),
    cmocka_unit_test(length_from_the_start_never_decreases),
    cmocka_unit_test(at_length_ends),
    cmocka_unit_test(holds_at_the_ends_and_inside),
  };
  gl_init();
  return cmocka_run_group_tests(tests, NULL, NULL);
}
