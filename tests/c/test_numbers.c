/*
** test_numbers.c -- hostile numbers: coordinates near 1e300, 1e-300 and
** subnormal, mixed scales, timestamps as knots, near-duplicate points, and
** overflow that must be an error rather than a curve of infinities.
*/
#include <float.h>

#include "helpers.h"

static const double base[] = {0, 0, 1, 2, 3, 3, 4, 1, 6, 0, 7, 2};
#define BASE_N 6


/* The base curve scaled by c: under chord lengths the knots scale too, so
** P_c(c t) = c P(t) and P'_c(c t) = P'(t). */
static void scaled_curve_is_the_curve_scaled (double c, double tol) {
  double p[2 * BASE_N], a[2], b[2];
  spl_spline *s0, *s1;
  size_t i, j;
  for (i = 0; i < 2 * BASE_N; i++) p[i] = base[i] * c;
  s0 = fit_ok(base, BASE_N, 2, NULL);
  s1 = fit_ok(p, BASE_N, 2, NULL);
  for (i = 0; i < BASE_N; i++)
    assert_near(spl_knots(s1)[i] / c, spl_knots(s0)[i], 1e-13);
  for (i = 0; i <= 40; i++) {
    const double t = spl_knots(s0)[BASE_N - 1] * (double)i / 40.0;
    const double tc = spl_knots(s1)[BASE_N - 1] * (double)i / 40.0;
    eval_ok(s0, t, 0, a);
    eval_ok(s1, tc, 0, b);
    for (j = 0; j < 2; j++) {
      assert_true(isfinite(b[j]));
      assert_near(b[j] / c, a[j], tol);
    }
    eval_ok(s0, t, 1, a);
    eval_ok(s1, tc, 1, b);
    for (j = 0; j < 2; j++) assert_near(b[j], a[j], tol);
  }
  spl_free(s0);
  spl_free(s1);
}


static void huge_tiny_and_subnormal_coordinates (void **state) {
  (void)state;
  scaled_curve_is_the_curve_scaled(1e300, 1e-12);
  scaled_curve_is_the_curve_scaled(1e-300, 1e-12);
  /* subnormal: only ~40 bits of precision are left in the data */
  scaled_curve_is_the_curve_scaled(1e-310, 1e-9);
}


static void overflow_is_an_error_not_infinity (void **state) {
  static const double big[] = {1e308, -1e308, 1e308};
  static const double near_max[] = {0, 1e307, -1e307};
  static const double large[] = {0, 5e305, -5e305};
  static const double far[] = {0, 0, 1e307, 0, 0, 1e307, 1e307, 1e307};
  static const double zigzag[] = {0, 1, -1, 2, 0.5};
  static const double steep[] = {0, 1e300, 0}, steep_t[] = {0, 1e-10, 2e-10};
  double tight[5];
  spl_fit_opts o = spl_fit_opts_default();
  spl_spline *s;
  spl_status st;
  double out[2];
  size_t i;
  (void)state;
  assert_fails(spl_fit(big, 3, 1, &o, NULL, NULL, &s, &st), st,
               SPL_ENONFINITE, "point 1, coordinate 1 (1e+308) is too large");
  assert_null(s);
  o.param = SPL_PARAM_UNIFORM;  /* steps of 1e307: the sums would overflow */
  assert_fails(spl_fit(near_max, 3, 1, &o, NULL, NULL, &s, &st), st,
               SPL_ENONFINITE, "segment 1 overflows: its tangents times its "
               "length (1) exceed");
  s = fit_ok(large, 3, 1, &o);  /* steps of 5e305: finite everywhere */
  for (i = 0; i <= 20; i++)
    assert_true(isfinite(eval_ok(s, 0.1 * (double)i, 0, out)[0]));
  spl_free(s);
  /* unit steps over knots 2^-1050 apart: slopes of 2^1050, which the
  ** solve meets as inf - inf; a quotient alone is inf itself */
  for (i = 0; i < 5; i++) tight[i] = ldexp((double)i, -1050);
  o.param = SPL_PARAM_KNOTS;
  o.knots = tight;
  assert_fails(spl_fit(zigzag, 5, 1, &o, NULL, NULL, &s, &st), st,
               SPL_ENONFINITE, "the tangent at point 1 overflows: the "
               "coordinates are too large for these segment lengths");
  assert_int_equal(st.index, 0);
  o.knots = steep_t;
  o.rule = SPL_RULE_PCHIP;
  assert_fails(spl_fit(steep, 3, 1, &o, NULL, NULL, &s, &st), st,
               SPL_ENONFINITE, "the tangent at point 1 overflows (to inf): ");
  assert_true(st.value == HUGE_VAL);
  o = spl_fit_opts_default();
  o.param = SPL_PARAM_CHORD;  /* the knots themselves overflow */
  o.t0 = 1.7e308;
  assert_fails(spl_fit(far, 4, 2, &o, NULL, NULL, &s, &st), st,
               SPL_ENONFINITE, "the knots overflow at segment 1");
}


/* Knots whose every segment is finite but whose domain T_n - T_1 exceeds
** the largest double: refused by the fit, the smoother (whose GCV search
** spans the domain) and an insertion at either end, the way a baked copy
** with such knots is refused. */
static void a_domain_wider_than_the_largest_double (void **state) {
  static const double y[] = {0, 1, -1, 2};
  static const double wide[] = {-1.5e308, -0.5e308, 0.5e308, 1.5e308};
  static const double right[] = {-1.5e308, -0.5e308, 0.0};
  static const double left[] = {0.0, 0.5e308, 1.5e308};
  static const double five[] = {0, 1, -1, 2, 0};
  static const double steps[] = {5e307, 5e307, 5e307, 5e307};
  spl_fit_opts o = spl_fit_opts_default();
  spl_smooth_opts so = spl_smooth_opts_default();
  spl_smooth_info info;
  double p[1] = {3.0};
  spl_spline *s;
  spl_status st;
  (void)state;
  o.param = SPL_PARAM_KNOTS;
  o.knots = wide;
  assert_fails(spl_fit(y, 4, 1, &o, NULL, NULL, &s, &st), st, SPL_ENONFINITE,
               "the knots span more than the largest double (-1.5e+308 to "
               "1.5e+308)");
  assert_int_equal(st.field, SPL_FIELD_KNOTS);
  assert_null(s);
  assert_fails(spl_smooth(y, 4, 1, &o, &so, NULL, NULL, &s, &info, &st), st,
               SPL_ENONFINITE, "the knots span more than the largest double");
  assert_null(s);
  so.mode = SPL_SMOOTH_LAMBDA;
  so.lambda = 1.0;
  assert_fails(spl_smooth(y, 4, 1, &o, &so, NULL, NULL, &s, &info, &st), st,
               SPL_ENONFINITE, "the knots span more than the largest double");
  /* summed lengths from t0 = -1.7e308: four of 5e307 end at 3e307, each
  ** knot finite, the domain 2e308; three (1.5e308) fit */
  o = spl_fit_opts_default();
  o.param = SPL_PARAM_LENGTHS;
  o.lengths = steps;
  o.t0 = -1.7e308;
  assert_fails(spl_fit(five, 5, 1, &o, NULL, NULL, &s, &st), st,
               SPL_ENONFINITE, "the knots span more than the largest double "
               "(-1.7e+308 to 3e+307)");
  assert_int_equal(st.field, SPL_FIELD_LENGTHS);
  s = fit_ok(five, 4, 1, &o);
  assert_near(spl_knots(s)[3] - spl_knots(s)[0], 1.5e308, 1e-15);
  spl_free(s);
  /* the caller's knots, one more point at either end */
  o = spl_fit_opts_default();
  o.param = SPL_PARAM_KNOTS;
  o.knots = right;
  s = fit_ok(y, 3, 1, &o);
  assert_fails(spl_insert(&s, 3, p, 0.5e308, NULL, &st), st, SPL_EKNOTS,
               "the inserted knot (5e+307) would make the knots span more "
               "than the largest double (-1.5e+308 to 5e+307)");
  assert_int_equal(spl_count(s), 3);
  assert_int_equal(spl_insert(&s, 3, p, 0.25e308, NULL, &st), SPL_OK);
  spl_free(s);
  o.knots = left;
  s = fit_ok(y, 3, 1, &o);
  assert_fails(spl_insert(&s, 0, p, -0.5e308, NULL, &st), st, SPL_EKNOTS,
               "would make the knots span more than the largest double "
               "(-5e+307 to 1.5e+308)");
  assert_int_equal(spl_count(s), 3);
  spl_free(s);
}


static void mixed_scales (void **state) {
  /* x of order 1e8 and y of order 1e-8 in one curve */
  static const double p[] = {0, 0, 1e8, 2e-8, 3e8, 1e-8, 4e8, 3e-8};
  /* segments from 1e-8 long to 1e8 long: the short ones first */
  static const double grow[] = {0, 1e-8, 3e-8, 1e8, 3e8};
  /* a 1e-8 step after a 1e8 one is lost in the knot's rounding */
  static const double shrink[] = {0, 0, 1e8, 0, 1e8, 1e-9, 2e8, 0};
  spl_spline *s;
  spl_status st;
  double out[2];
  size_t i, j;
  (void)state;
  s = fit_ok(p, 4, 2, NULL);
  for (i = 0; i < 4; i++)
    for (j = 0; j < 2; j++)
      assert_true(eval_ok(s, spl_knots(s)[i], 0, out)[j] == p[2 * i + j]);
  for (i = 1; i < 3; i++)  /* C2 at the joints, each axis at its scale */
    for (j = 0; j < 2; j++) {
      const double h = spl_knots(s)[i] - spl_knots(s)[i - 1];
      assert_near(seg_at(s, i - 1, j, h, 1), seg_at(s, i, j, 0.0, 1), 1e-9);
    }
  spl_free(s);
  s = fit_ok(grow, 5, 1, NULL);
  assert_true(eval_ok(s, spl_knots(s)[1], 0, out)[0] == 1e-8);
  assert_true(isfinite(spl_tangents_out(s)[1]));
  spl_free(s);
  assert_fails(spl_fit(shrink, 4, 2, NULL, NULL, NULL, &s, &st), st,
               SPL_EZEROLEN, "segment 2 (length 1e-09) vanishes against knot");
}


/* Unix timestamps as knots: 1.7e9 with steps of 1e-3. Evaluation works in
** the segment's own offset tau = t - T_k, so the spline on these knots
** equals the spline on the same knots shifted to start at 0. */
static void timestamps_as_knots (void **state) {
  enum { N = 1000 };
  static double T[N], S[N], y[N];
  spl_fit_opts o = spl_fit_opts_default();
  spl_spline *a, *b;
  double worst = 0.0, va[1], vb[1];
  size_t i;
  (void)state;
  for (i = 0; i < N; i++) {
    T[i] = 1.7e9 + 1e-3 * (double)i;
    S[i] = T[i] - 1.7e9;  /* exact: the same knots, shifted */
    y[i] = sin(0.05 * (double)i);
  }
  o.param = SPL_PARAM_KNOTS;
  o.knots = T;
  a = fit_ok(y, N, 1, &o);
  o.knots = S;
  b = fit_ok(y, N, 1, &o);
  for (i = 0; i + 1 < N; i++) {  /* midpoints, as represented near 1.7e9 */
    const double t = T[i] + 0.5 * (T[i + 1] - T[i]);
    eval_ok(a, t, 0, va);
    eval_ok(b, t - 1.7e9, 0, vb);
    if (fabs(va[0] - vb[0]) > worst) worst = fabs(va[0] - vb[0]);
  }
  print_message("  timestamps: worst difference from the shifted fit %.3g\n",
                worst);
  assert_true(worst <= 1e-14);
  for (i = 0; i < N; i++) assert_true(eval_ok(a, T[i], 0, va)[0] == y[i]);
  spl_free(a);
  spl_free(b);
}


/* Near duplicates: points whose every coordinate is within 16 ulps are one
** point (a zero-length segment); 64 ulps, or a relative gap of 1e-12, is a
** real segment. */
static void near_duplicate_points (void **state) {
  double p[] = {1.0, 2.0, 3.0, 3.0, 5.0};
  spl_spline *s;
  spl_status st;
  double out[1];
  (void)state;
  p[3] = nextafter(nextafter(3.0, 4.0), 4.0);  /* 2 ulps apart */
  assert_fails(spl_fit(p, 5, 1, NULL, NULL, NULL, &s, &st), st,
               SPL_EZEROLEN, "segment 3 has zero length: points 3 and 4 "
               "coincide");
  p[3] = 3.0 * (1.0 + 64 * DBL_EPSILON);  /* 64 ulps: a segment */
  assert_int_equal(spl_fit(p, 5, 1, NULL, NULL, NULL, &s, &st), SPL_OK);
  spl_free(s);
  p[3] = 3.0 * (1.0 + 1e-12);  /* a real, short segment */
  s = fit_ok(p, 5, 1, NULL);
  assert_true(eval_ok(s, spl_knots(s)[3], 0, out)[0] == p[3]);
  assert_true(isfinite(spl_tangents_out(s)[3]));
  spl_free(s);
}


int main (void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(huge_tiny_and_subnormal_coordinates),
    cmocka_unit_test(overflow_is_an_error_not_infinity),
    cmocka_unit_test(a_domain_wider_than_the_largest_double),
    cmocka_unit_test(mixed_scales),
    cmocka_unit_test(timestamps_as_knots),
    cmocka_unit_test(near_duplicate_points),
  };
  return cmocka_run_group_tests_name("numbers", tests, NULL, NULL);
}
