/*
** test_energy.c -- the bending energy against closed forms for single
** cubics and against Gauss-Legendre quadrature of |P''|^2 from spl_eval;
** the largest curvature against closed forms (its value and where it is,
** to 1e-9 in t), against dense sampling with spl_curvature (never
** below a sample, and a local maximum), at a cusp,
** and over sub-ranges; both refusing bad input.
*/
#include <stdlib.h>

#include "helpers.h"


/* One segment from (t_a, p_a) to (t_b, p_b) with tangents v_a, v_b: a
** cubic reproduces any polynomial of degree <= 3 exactly. */
static spl_spline *one_cubic (const double *p, const double *v, size_t d,
                              double ta, double tb) {
  spl_fit_opts o = spl_fit_opts_default();
  double knots[2];
  knots[0] = ta;
  knots[1] = tb;
  o.param = SPL_PARAM_KNOTS;
  o.knots = knots;
  o.rule = SPL_RULE_GIVEN;
  o.tangents = v;
  return fit_ok(p, 2, d, &o);
}


/* 5-point Gauss-Legendre of |P''(t)|^2 over each piece of [a, b] between
** knots (a polynomial of degree 2 there: exact), from spl_eval. */
static double quadrature (const spl_spline *s, double a, double b) {
  static const double x[5] = {-0.9061798459386640, -0.5384693101056831, 0.0,
                              0.5384693101056831, 0.9061798459386640};
  static const double w[5] = {0.2369268850561891, 0.4786286704993665,
                              0.5688888888888889, 0.4786286704993665,
                              0.2369268850561891};
  const double *T = spl_knots(s);
  const size_t n = spl_count(s), d = spl_dim(s);
  double total = 0.0, p[8];
  size_t k, j;
  int i;
  for (k = 0; k + 1 < n; k++) {
    const double lo = T[k] > a ? T[k] : a, hi = T[k + 1] < b ? T[k + 1] : b;
    if (!(hi > lo)) continue;
    for (i = 0; i < 5; i++) {
      /* inside the piece, so evaluation uses segment k */
      const double t = 0.5 * (lo + hi) + 0.5 * (hi - lo) * x[i];
      double q = 0.0;
      eval_ok(s, t, 2, p);
      for (j = 0; j < d; j++) q += p[j] * p[j];
      total += 0.5 * (hi - lo) * w[i] * q;
    }
  }
  return total;
}


static void energy_of_single_cubics (void **state) {
  /* P(t) = (t, t^3) on [0, 1]: P'' = (0, 6t), energy 12 (b^3 - a^3) */
  static const double p[] = {0, 0, 1, 1}, v[] = {1, 0, 1, 3};
  static const double y[] = {0, 1}, vy[] = {0, 3};
  spl_spline *s = one_cubic(p, v, 2, 0.0, 1.0);
  spl_spline *g = one_cubic(y, vy, 1, 0.0, 1.0);
  double E;
  (void)state;
  assert_int_equal(spl_energy(s, 0.0, 1.0, &E, NULL), SPL_OK);
  assert_near(E, 12.0, 1e-15);
  assert_int_equal(spl_energy(s, 0.2, 0.7, &E, NULL), SPL_OK);
  assert_near(E, 12.0 * (0.343 - 0.008), 1e-14);
  assert_int_equal(spl_energy(s, 0.7, 0.2, &E, NULL), SPL_OK);  /* either order */
  assert_near(E, 12.0 * (0.343 - 0.008), 1e-14);
  assert_int_equal(spl_energy(s, 0.4, 0.4, &E, NULL), SPL_OK);
  assert_true(E == 0.0);
  assert_int_equal(spl_energy(g, 0.0, 1.0, &E, NULL), SPL_OK);  /* y(x) = x^3 */
  assert_near(E, 12.0, 1e-15);
  spl_free(s);
  spl_free(g);
  {  /* on [10, 12], P(t) = (t - 10)^3 / 8 * (1, 2): P'' = 6 (t - 10) / 8 (1, 2) */
    static const double q[] = {0, 0, 1, 2}, vq[] = {0, 0, 1.5, 3};
    s = one_cubic(q, vq, 2, 10.0, 12.0);
    assert_int_equal(spl_energy(s, 10.0, 12.0, &E, NULL), SPL_OK);
    /* integral of 5 (36/64) x^2 over [0, 2] */
    assert_near(E, 5.0 * 36.0 / 64.0 * 8.0 / 3.0, 1e-14);
    spl_free(s);
  }
  {  /* a straight line bends nowhere */
    static const double line[] = {0, 0, 1, 2, 2, 4, 5, 10};
    s = fit_ok(line, 4, 2, NULL);
    assert_int_equal(spl_energy(s, 0.0, spl_knots(s)[3], &E, NULL), SPL_OK);
    assert_true(E < 1e-25);  /* rounding in the tangents */
    spl_free(s);
  }
}


static void energy_matches_quadrature (void **state) {
  enum { N = 23 };
  double p[3 * N], E, Q;
  spl_fit_opts o = spl_fit_opts_default();
  spl_spline *s;
  const double *T;
  size_t i;
  int r, c;
  (void)state;
  for (i = 0; i < N; i++) {
    const double a = 0.7 * (double)i;
    p[3 * i] = cos(a) * (2.0 + 0.3 * sin(3.0 * a)) + 0.01 * (double)(i * i % 7);
    p[3 * i + 1] = sin(a) * (1.0 + 0.2 * (double)(i % 3));
    p[3 * i + 2] = 0.25 * a;
  }
  for (c = 0; c < 4; c++) {
    o = spl_fit_opts_default();
    if (c == 1) o.param = SPL_PARAM_CENTRIPETAL;
    if (c == 2) o.rule = SPL_RULE_KB, o.continuity = -0.4, o.tension = 0.2;
    if (c == 3) o.rule = SPL_RULE_PCHIP, o.param = SPL_PARAM_UNIFORM;
    s = fit_ok(p, N, 3, &o);
    T = spl_knots(s);
    assert_int_equal(spl_energy(s, T[0], T[N - 1], &E, NULL), SPL_OK);
    Q = quadrature(s, T[0], T[N - 1]);
    assert_true(E > 1.0);
    assert_near(E, Q, 1e-12);
    for (r = 0; r < 5; r++) {  /* ranges that start and end inside segments */
      const double a = T[0] + (T[N - 1] - T[0]) * 0.13 * r;
      const double b = a + (T[N - 1] - T[0]) * (0.05 + 0.1 * r);
      assert_int_equal(spl_energy(s, a, b, &E, NULL), SPL_OK);
      assert_near(E, quadrature(s, a, b), 1e-12);
    }
    spl_free(s);
  }
  /* periodic: the whole loop, and a range that ends at T_n */
  for (i = 0; i < N; i++) {
    const double a = 2 * 3.141592653589793 * (double)i / (N - 1);
    p[2 * i] = 3.0 * cos(a) + 0.5 * cos(2.0 * a);
    p[2 * i + 1] = 2.0 * sin(a);
  }
  o = spl_fit_opts_default();
  o.first.kind = o.last.kind = SPL_END_PERIODIC;
  s = fit_ok(p, N, 2, &o);
  T = spl_knots(s);
  assert_int_equal(spl_energy(s, T[0], T[N - 1], &E, NULL), SPL_OK);
  assert_near(E, quadrature(s, T[0], T[N - 1]), 1e-12);
  assert_int_equal(spl_energy(s, 0.5 * T[N - 1], T[N - 1], &E, NULL), SPL_OK);
  assert_near(E, quadrature(s, 0.5 * T[N - 1], T[N - 1]), 1e-12);
  assert_int_equal(spl_energy(s, T[N - 1], T[N - 1], &E, NULL), SPL_OK);
  assert_true(E == 0.0);
  spl_free(s);
}


static void energy_scales_and_refuses (void **state) {
  static const double base[] = {0, 0, 1, 2, 3, 1, 4, 4};
  static const double knots[] = {0, 1, 2, 3};
  double p[8], E0, E;
  spl_fit_opts o = spl_fit_opts_default();
  spl_spline *s;
  spl_status st;
  int i, c;
  (void)state;
  o.param = SPL_PARAM_KNOTS;
  o.knots = knots;
  s = fit_ok(base, 4, 2, &o);
  assert_int_equal(spl_energy(s, 0.0, 3.0, &E0, NULL), SPL_OK);
  spl_free(s);
  for (c = 0; c < 2; c++) {  /* P -> cP with the same knots: E -> c^2 E */
    const double f = c == 0 ? 1e150 : 1e-150;
    for (i = 0; i < 8; i++) p[i] = f * base[i];
    s = fit_ok(p, 4, 2, &o);
    assert_int_equal(spl_energy(s, 0.0, 3.0, &E, NULL), SPL_OK);
    assert_near(E / (f * f), E0, 1e-13);
    spl_free(s);
  }
  s = fit_ok(base, 4, 2, &o);
  assert_fails(spl_energy(s, -1.0, 2.0, &E, &st), st, SPL_EDOMAIN,
               "is not inside the domain");
  assert_fails(spl_energy(s, 0.0, NAN, &E, &st), st, SPL_EDOMAIN,
               "is not inside the domain");
  assert_fails(spl_energy(s, 0.0, 1.0, NULL, &st), st, SPL_EARG,
               "must not be NULL");
  assert_fails(spl_energy(NULL, 0.0, 1.0, &E, &st), st, SPL_EARG, "");
  spl_free(s);
  {  /* 1e300 over knots 1e-5 apart: an energy beyond DBL_MAX */
    static const double big[] = {0, 1e300, -1e300};
    static const double tiny[] = {0, 1e-5, 2e-5};
    o.knots = tiny;
    s = fit_ok(big, 3, 1, &o);
    assert_fails(spl_energy(s, 0.0, 2e-5, &E, &st), st, SPL_ENONFINITE,
                 "the bending energy over [0, 2e-05] overflows");
    spl_free(s);
  }
}


static void max_curvature_closed_forms (void **state) {
  /* (t, t^3): k = 6t / (1 + 9t^4)^(3/2), largest at t = 45^(-1/4) */
  static const double p[] = {0, 0, 1, 1}, v[] = {1, 0, 1, 3};
  static const double y[] = {0, 1}, vy[] = {0, 3};
  /* (t, t^2) on [-0.7, 1.9]: k = 2 / (1 + 4t^2)^(3/2), largest at 0 */
  static const double q[] = {-0.7, 0.49, 1.9, 3.61}, vq[] = {1, -1.4, 1, 3.8};
  const double tstar = pow(45.0, -0.25);
  const double kstar = 6.0 * tstar / pow(1.2, 1.5);
  spl_spline *s;
  double t, k;
  (void)state;
  s = one_cubic(p, v, 2, 0.0, 1.0);
  assert_int_equal(spl_max_curvature(s, 0.0, 1.0, &t, &k, NULL), SPL_OK);
  assert_true(fabs(t - tstar) <= 1e-9);
  assert_near(k, kstar, 1e-14);
  /* a sub-range where k only falls: its start */
  assert_int_equal(spl_max_curvature(s, 0.6, 0.9, &t, &k, NULL), SPL_OK);
  assert_true(t == 0.6);
  assert_near(k, 3.6 / pow(1.0 + 9.0 * 0.1296, 1.5), 1e-14);
  spl_free(s);
  s = one_cubic(y, vy, 1, 0.0, 1.0);  /* the graph of y = x^3 */
  assert_int_equal(spl_max_curvature(s, 0.0, 1.0, &t, &k, NULL), SPL_OK);
  assert_true(fabs(t - tstar) <= 1e-9);
  assert_near(k, kstar, 1e-14);
  spl_free(s);
  s = one_cubic(q, vq, 2, -0.7, 1.9);
  assert_int_equal(spl_max_curvature(s, -0.7, 1.9, &t, &k, NULL), SPL_OK);
  assert_true(fabs(t) <= 1e-9);
  assert_near(k, 2.0, 1e-14);
  spl_free(s);
  {  /* the same cubic on [1e6, 1e6 + 1] (u does not change) */
    s = one_cubic(p, v, 2, 1e6, 1e6 + 1.0);
    assert_int_equal(spl_max_curvature(s, 1e6, 1e6 + 1.0, &t, &k, NULL),
                     SPL_OK);
    assert_true(fabs(t - 1e6 - tstar) <= 1e-9);
    assert_near(k, kstar, 1e-13);
    spl_free(s);
  }
  {  /* a cusp: (t^2, t^3) on [-1, 1], no speed at t = 0 */
    static const double c[] = {1, -1, 1, 1}, vc[] = {-2, 3, 2, 3};
    s = one_cubic(c, vc, 2, -1.0, 1.0);
    assert_int_equal(spl_max_curvature(s, -1.0, 1.0, &t, &k, NULL), SPL_OK);
    assert_true(k > 1e12);
    assert_true(fabs(t) <= 1e-9);
    spl_free(s);
  }
}


static void max_curvature_against_sampling (void **state) {
  enum { N = 17, M = 4000 };
  double p[3 * N], t, k, kk;
  spl_fit_opts o = spl_fit_opts_default();
  spl_spline *s;
  spl_status st;
  size_t i, d;
  int c;
  (void)state;
  for (i = 0; i < N; i++) {
    const double a = 0.9 * (double)i;
    p[3 * i] = (double)i + 0.8 * cos(a);
    p[3 * i + 1] = sin(1.3 * a) * (1.0 + (double)(i % 4));
    p[3 * i + 2] = 0.3 * cos(2.1 * a);
  }
  for (c = 0; c < 6; c++) {
    const double *T;
    double best = 0.0, tb = 0.0;
    d = c < 3 ? 2 : 3;
    if (d == 2) for (i = 0; i < N; i++) p[2 * i] = p[3 * i], p[2 * i + 1] = p[3 * i + 1];
    o = spl_fit_opts_default();
    if (c % 3 == 1) o.param = SPL_PARAM_CENTRIPETAL, o.rule = SPL_RULE_CATMULLROM;
    if (c % 3 == 2) o.rule = SPL_RULE_KB, o.continuity = 0.5;
    s = fit_ok(p, N, d, &o);
    T = spl_knots(s);
    for (i = 0; i <= (N - 1) * (size_t)M; i++) {
      const double tt = T[0] + (T[N - 1] - T[0]) * (double)i / ((N - 1) * M);
      assert_int_equal(spl_curvature(s, tt, &kk, NULL, NULL), SPL_OK);
      if (kk > best) best = kk, tb = tt;
    }
    assert_int_equal(spl_max_curvature(s, T[0], T[N - 1], &t, &k, NULL),
                     SPL_OK);
    assert_true(k >= best * (1.0 - 1e-14));  /* never below a sample */
    assert_true(fabs(t - tb) <= 1e-3 * (T[N - 1] - T[0]));
    for (i = 0; i <= 20000; i++) {  /* and no sample near it is higher */
      const double tt = t + 1e-3 * ((double)i / 10000.0 - 1.0);
      if (tt < T[0] || tt > T[N - 1]) continue;
      assert_int_equal(spl_curvature(s, tt, &kk, NULL, NULL), SPL_OK);
      assert_true(kk <= k * (1.0 + 1e-13));
    }
    if (o.rule == SPL_RULE_C2) {  /* C2: the curvature is continuous */
      assert_int_equal(spl_curvature(s, t, &kk, NULL, NULL), SPL_OK);
      assert_near(kk, k, 1e-12);
    }
    spl_free(s);
  }
  s = fit_ok(p, N, 2, NULL);
  assert_fails(spl_max_curvature(s, 0.0, 1e9, &t, &k, &st), st, SPL_EDOMAIN,
               "is not inside the domain");
  assert_fails(spl_max_curvature(s, 0.0, 1.0, NULL, &k, &st), st, SPL_EARG,
               "must not be NULL");
  spl_free(s);
  {
    static double wide[2 * 65];
    for (i = 0; i < 65; i++) wide[65 + i] = 1.0;
    s = fit_ok(wide, 2, 65, NULL);
    assert_fails(spl_max_curvature(s, 0.0, 1.0, &t, &k, &st), st, SPL_EARG,
                 "geometry takes d <= 64");
    spl_free(s);
  }
}


int main (void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(energy_of_single_cubics),
    cmocka_unit_test(energy_matches_quadrature),
    cmocka_unit_test(energy_scales_and_refuses),
    cmocka_unit_test(max_curvature_closed_forms),
    cmocka_unit_test(max_curvature_against_sampling),
  };
  return cmocka_run_group_tests_name("energy", tests, NULL, NULL);
}
