/*
** test_geometry.c -- arc length against SciPy's quadrature, its inverse,
** exact bounds against dense sampling, the nearest point against brute
** force (near, far, and nearly equidistant from two branches), curvature
** against closed forms.
*/
#include <stdlib.h>

#include "helpers.h"
#include "scipy_geom.h"


static void arc_length_matches_scipy (void **state) {
  const double *pts[2] = {geom2_points, geom3_points};
  const double *ranges[2] = {geom2_ranges, geom3_ranges};
  const double *want[2] = {geom2_lengths, geom3_lengths};
  const size_t n[2] = {GEOM2_N, GEOM3_N}, d[2] = {GEOM2_D, GEOM3_D};
  size_t c, r;
  (void)state;
  for (c = 0; c < 2; c++) {
    spl_spline *s = fit_ok(pts[c], n[c], d[c], NULL);
    for (r = 0; r < 4; r++) {
      double len;
      assert_int_equal(spl_length(s, ranges[c][2 * r], ranges[c][2 * r + 1],
                                  &len, NULL), SPL_OK);
      assert_near(len, want[c][r], 1e-11);  /* the stated bound is 1e-10 */
    }
    spl_free(s);
  }
}


static void at_length_inverts_length (void **state) {
  spl_spline *s = fit_ok(geom2_points, GEOM2_N, 2, NULL);
  double cum[GEOM2_N], prev = -1.0, t, len;
  spl_status st;
  int i;
  (void)state;
  assert_int_equal(spl_length_table(s, cum, NULL), SPL_OK);
  assert_near(cum[GEOM2_N - 1], geom2_lengths[0], 1e-11);
  for (i = 0; i <= 50; i++) {
    const double L = cum[GEOM2_N - 1] * i / 50.0;
    assert_int_equal(spl_at_length(s, cum, L, &t, NULL), SPL_OK);
    assert_true(t > prev || i == 0);
    prev = t;
    assert_int_equal(spl_length(s, 0.0, t, &len, NULL), SPL_OK);
    assert_near(len, L, 1e-12);
  }
  assert_fails(spl_at_length(s, cum, -0.5, &t, &st), st, SPL_EDOMAIN,
               "the distance -0.5 is outside [0, 13.6291878791");
  assert_fails(spl_at_length(s, cum, 14.0, &t, &st), st, SPL_EDOMAIN,
               "outside [0,");
  assert_fails(spl_length(s, -1.0, 2.0, &len, &st), st, SPL_EDOMAIN,
               "is not inside the domain");
  /* a straight segment is its chord, exactly */
  {
    static const double line[] = {0, 0, 3, 4};
    spl_spline *l = fit_ok(line, 2, 2, NULL);
    assert_int_equal(spl_length(l, 0.0, 5.0, &len, NULL), SPL_OK);
    assert_near(len, 5.0, 1e-15);
    spl_free(l);
  }
  spl_free(s);
}


static void bounds_are_exact (void **state) {
  spl_spline *s = fit_ok(geom3_points, GEOM3_N, 3, NULL);
  double lo[3], hi[3], slo[3], shi[3], p[3];
  size_t k, j;
  int i;
  (void)state;
  assert_int_equal(spl_bounds(s, (size_t)-1, lo, hi, NULL), SPL_OK);
  for (j = 0; j < 3; j++) slo[j] = INFINITY, shi[j] = -INFINITY;
  for (k = 0; k + 1 < GEOM3_N; k++) {
    double klo[3], khi[3];
    const double a = spl_knots(s)[k], b = spl_knots(s)[k + 1];
    assert_int_equal(spl_bounds(s, k, klo, khi, NULL), SPL_OK);
    for (i = 0; i <= 20000; i++) {
      eval_ok(s, a + (b - a) * i / 20000.0, 0, p);
      for (j = 0; j < 3; j++) {
        assert_true(p[j] >= klo[j] - 1e-12 && p[j] <= khi[j] + 1e-12);
        if (p[j] < slo[j]) slo[j] = p[j];
        if (p[j] > shi[j]) shi[j] = p[j];
      }
    }
  }
  for (j = 0; j < 3; j++) {  /* tight: the sampled extremes reach them */
    assert_near(lo[j], slo[j], 1e-8);
    assert_near(hi[j], shi[j], 1e-8);
  }
  spl_free(s);
}


/* Brute force: dense samples, then golden-section refinement. */
static double brute (const spl_spline *s, const double *q, size_t d,
                     double *tb) {
  double t1, best = INFINITY, p[3];
  *tb = 0.0;
  int i, it;
  spl_domain(s, NULL, &t1);
  for (i = 0; i <= 20000; i++) {
    const double t = t1 * i / 20000.0;
    double dd = 0.0;
    size_t j;
    eval_ok(s, t, 0, p);
    for (j = 0; j < d; j++) dd += (p[j] - q[j]) * (p[j] - q[j]);
    if (dd < best) { best = dd; *tb = t; }
  }
  {
    double a = fmax(0.0, *tb - t1 / 20000.0), b = fmin(t1, *tb + t1 / 20000.0);
    for (it = 0; it < 100; it++) {
      const double m1 = b - 0.618033988749895 * (b - a);
      const double m2 = a + 0.618033988749895 * (b - a);
      double d1 = 0.0, d2 = 0.0;
      size_t j;
      eval_ok(s, m1, 0, p);
      for (j = 0; j < d; j++) d1 += (p[j] - q[j]) * (p[j] - q[j]);
      eval_ok(s, m2, 0, p);
      for (j = 0; j < d; j++) d2 += (p[j] - q[j]) * (p[j] - q[j]);
      if (d1 < d2) b = m2; else a = m1;
    }
    eval_ok(s, 0.5 * (a + b), 0, p);
    best = 0.0;
    for (it = 0; it < (int)d; it++) best += (p[it] - q[it]) * (p[it] - q[it]);
    if (best < 0.0) best = 0.0;
  }
  return sqrt(best);
}


static void closest_is_the_global_minimum (void **state) {
  /* a U: queries on its axis are nearly equidistant from both branches */
  static const double u[] = {-2, 4, -1.5, 1, 0, 0, 1.5, 1, 2, 4.02};
  static const double queries[][2] = {{0.0, 3.0}, {0.001, 2.5}, {0, -5},
                                      {30, 40}, {-1.7, 2.0}, {0, 0.2},
                                      {1e6, -1e6}, {2.0, 4.02}};
  spl_spline *s = fit_ok(u, 5, 2, NULL);
  double *boxes = (double *)malloc(spl_boxes_size(5, 2) * sizeof(double));
  spl_status st;
  size_t i;
  (void)state;
  assert_non_null(boxes);
  assert_int_equal(spl_boxes(s, boxes, NULL), SPL_OK);
  for (i = 0; i < sizeof queries / sizeof queries[0]; i++) {
    double t, dist, t2, dist2, tb;
    const double want = brute(s, queries[i], 2, &tb);
    assert_int_equal(spl_closest(s, queries[i], NULL, &t, &dist, NULL), SPL_OK);
    assert_int_equal(spl_closest(s, queries[i], boxes, &t2, &dist2, NULL),
                     SPL_OK);
    assert_true(dist <= want * (1 + 1e-12) + 1e-12);  /* never worse */
    assert_near(dist, want, 1e-9);
    assert_near(dist2, dist, 1e-14);
  }
  {
    const double bad[2] = {NAN, 0};
    double t, dist;
    assert_fails(spl_closest(s, bad, boxes, &t, &dist, &st), st,
                 SPL_ENONFINITE, "coordinate 1 of the query point");
  }
  free(boxes);
  spl_free(s);
}


static void closest_on_a_long_curve (void **state) {
  enum { N = 3000 };
  static double p[2 * N];
  double *boxes;
  spl_spline *s;
  size_t i;
  unsigned long seed = 3;
  (void)state;
  for (i = 0; i < N; i++) {  /* a spiral */
    const double a = 0.01 * (double)i;
    p[2 * i] = (1 + 0.05 * a) * cos(a);
    p[2 * i + 1] = (1 + 0.05 * a) * sin(a);
  }
  s = fit_ok(p, N, 2, NULL);
  boxes = (double *)malloc(spl_boxes_size(N, 2) * sizeof(double));
  assert_non_null(boxes);
  spl_boxes(s, boxes, NULL);
  for (i = 0; i < 200; i++) {
    double q[2], t, dist, t2, dist2;
    seed = seed * 6364136223846793005UL + 1442695040888963407UL;
    q[0] = ((double)(seed >> 11) / 9007199254740992.0 - 0.5) * 6;
    seed = seed * 6364136223846793005UL + 1442695040888963407UL;
    q[1] = ((double)(seed >> 11) / 9007199254740992.0 - 0.5) * 6;
    spl_closest(s, q, NULL, &t, &dist, NULL);
    spl_closest(s, q, boxes, &t2, &dist2, NULL);
    assert_near(dist2, dist, 1e-14);
  }
  free(boxes);
  spl_free(s);
}


static void curvature_of_circles_and_lines (void **state) {
  enum { N = 129 };
  static double c[2 * N], h[3 * N];
  static const double line[] = {0, 0, 1, 2, 2};
  spl_fit_opts o = spl_fit_opts_default();
  spl_spline *s;
  spl_status st;
  double k, sk;
  size_t i;
  (void)state;
  for (i = 0; i < N; i++) {
    const double a = 2 * 3.141592653589793 * (double)i / (N - 1);
    c[2 * i] = 3 * cos(a);
    c[2 * i + 1] = 3 * sin(a);
    h[3 * i] = 2 * cos(a);
    h[3 * i + 1] = 2 * sin(a);
    h[3 * i + 2] = 0.5 * a;
  }
  o.first.kind = o.last.kind = SPL_END_PERIODIC;
  s = fit_ok(c, N, 2, &o);
  for (i = 0; i < 10; i++) {
    assert_int_equal(spl_curvature(s, 0.37 * (double)i, &k, &sk, NULL), SPL_OK);
    assert_near(k, 1.0 / 3.0, 1e-3);  /* 128 segments: interpolation error */
    assert_near(sk, 1.0 / 3.0, 1e-3);  /* counter-clockwise: turning left */
  }
  spl_free(s);
  s = fit_ok(h, N, 3, NULL);  /* helix: r / (r^2 + c^2) */
  assert_int_equal(spl_curvature(s, 0.5 * spl_knots(s)[N - 1], &k, NULL,
                                 NULL), SPL_OK);
  assert_near(k, 2.0 / (4.0 + 0.25), 1e-3);
  spl_free(s);
  {
    static const double diag[] = {0, 0, 1, 1, 2, 2};
    s = fit_ok(diag, 3, 2, NULL);
  }
  assert_int_equal(spl_curvature(s, 1.0, &k, &sk, NULL), SPL_OK);
  assert_near(k, 0.0, 1e-15);
  spl_free(s);
  s = fit_ok(line + 1, 3, 1, NULL);  /* y = 0, 1, 2: d = 1 */
  assert_fails(spl_curvature(s, 1.0, &k, NULL, &st), st, SPL_EARG,
               "curvature needs d >= 2");
  spl_free(s);
}


int main (void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(arc_length_matches_scipy),
    cmocka_unit_test(at_length_inverts_length),
    cmocka_unit_test(bounds_are_exact),
    cmocka_unit_test(closest_is_the_global_minimum),
    cmocka_unit_test(closest_on_a_long_curve),
    cmocka_unit_test(curvature_of_circles_and_lines),
  };
  return cmocka_run_group_tests_name("geometry", tests, NULL, NULL);
}
