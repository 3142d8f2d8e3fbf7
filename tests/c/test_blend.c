/*
** test_blend.c -- the blending functions: closed forms, F1 + F3 = 1,
** derivatives by the chain rule, and agreement with a fitted segment.
*/
#include "helpers.h"


static void closed_forms_and_partition_of_unity (void **state) {
  double F[4];
  int i;
  (void)state;
  for (i = 0; i <= 20; i++) {
    const double u = i / 20.0, h = 2.5;
    assert_int_equal(spl_blend(u, h, 0, F), SPL_OK);
    assert_near(F[0] + F[2], 1.0, 1e-15);
    assert_near(F[0], 2 * u * u * u - 3 * u * u + 1, 1e-15);
    assert_near(F[1], (u * u * u - 2 * u * u + u) * h, 1e-15);
    assert_near(F[2], -2 * u * u * u + 3 * u * u, 1e-15);
    assert_near(F[3], (u * u * u - u * u) * h, 1e-15);
    assert_int_equal(spl_blend(u, h, 1, F), SPL_OK);
    assert_near(F[0] + F[2], 0.0, 1e-15);
  }
  /* the ends: F1(0) = 1, F3(1) = 1, F2'(0) = h, F4'(1) = h */
  spl_blend(0.0, 3.0, 0, F);
  assert_near(F[0], 1.0, 0.0);
  spl_blend(1.0, 3.0, 0, F);
  assert_near(F[2], 1.0, 0.0);
  spl_blend(0.0, 3.0, 1, F);
  assert_near(F[1], 3.0, 0.0);
  spl_blend(1.0, 3.0, 1, F);
  assert_near(F[3], 3.0, 0.0);
}


/* Each order is the u-derivative of the one below (central differences). */
static void derivatives_are_derivatives (void **state) {
  const double e = 1e-6, h = 0.7;
  double lo[4], hi[4], d[4];
  int order, i, k;
  (void)state;
  for (order = 1; order <= 3; order++)
    for (i = 1; i < 10; i++) {
      const double u = i / 10.0;
      spl_blend(u - e, h, order - 1, lo);
      spl_blend(u + e, h, order - 1, hi);
      spl_blend(u, h, order, d);
      for (k = 0; k < 4; k++) assert_near(d[k], (hi[k] - lo[k]) / (2 * e), 1e-7);
    }
}


/* A fitted segment is F1 P_k + F2 P'_k + F3 P_{k+1} + F4 P'_{k+1}, and its
** t-derivatives are u-derivatives divided by h once per order. */
static void a_fitted_segment_is_its_blend (void **state) {
  static const double p[] = {0, 0, 2, 1, 3, 3, 5, 2};
  spl_spline *s = fit_ok(p, 4, 2, NULL);
  const double *T = spl_knots(s), *P = spl_points(s);
  const double *to = spl_tangents_out(s), *ti = spl_tangents_in(s);
  const double h = T[2] - T[1];
  double F[4], out[2];
  int i, r;
  size_t j;
  (void)state;
  for (r = 0; r <= 3; r++)
    for (i = 0; i <= 8; i++) {  /* u = 1 would be the next segment for P''' */
      const double u = i < 8 ? i / 8.0 : 0.999;
      spl_blend(u, h, r, F);
      eval_ok(s, T[1] + u * h, r, out);
      for (j = 0; j < 2; j++) {
        const double b = (F[0] * P[2 + j] + F[1] * to[2 + j]
                          + F[2] * P[4 + j] + F[3] * ti[4 + j]) / pow(h, r);
        assert_near(out[j], b, 1e-12);
      }
    }
  spl_free(s);
}


static void bad_blend_arguments (void **state) {
  double F[4];
  (void)state;
  assert_int_equal(spl_blend(0.5, 1.0, 4, F), SPL_EARG);
  assert_int_equal(spl_blend(0.5, 1.0, -1, F), SPL_EARG);
  assert_int_equal(spl_blend(NAN, 1.0, 0, F), SPL_ENONFINITE);
  assert_int_equal(spl_blend(0.5, INFINITY, 0, F), SPL_ENONFINITE);
}


int main (void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(closed_forms_and_partition_of_unity),
    cmocka_unit_test(derivatives_are_derivatives),
    cmocka_unit_test(a_fitted_segment_is_its_blend),
    cmocka_unit_test(bad_blend_arguments),
  };
  return cmocka_run_group_tests_name("blend", tests, NULL, NULL);
}
