/*
** test_eval.c -- evaluation: extrapolation modes, wrapping, the cursor, the
** batch call, exactness at knots, argument errors, and that evaluation
** leaves the spline untouched.
*/
#include <stdlib.h>

#include "helpers.h"

static const double ys[] = {0.0, 1.2, -0.5, 2.0, 1.1, -1.0};
static const double xs[] = {0.0, 1.0, 2.5, 3.6, 5.0, 7.0};


static spl_spline *yx (spl_extrap mode) {
  spl_fit_opts o = spl_fit_opts_default();
  o.param = SPL_PARAM_KNOTS;
  o.knots = xs;
  o.extrapolate = mode;
  return fit_ok(ys, 6, 1, &o);
}


static void extrapolation_modes (void **state) {
  spl_spline *cub = yx(SPL_EXTRAP_CUBIC), *lin = yx(SPL_EXTRAP_LINEAR);
  spl_spline *clp = yx(SPL_EXTRAP_CLAMP), *nan_ = yx(SPL_EXTRAP_NAN);
  spl_spline *err = yx(SPL_EXTRAP_ERROR);
  const double v0 = spl_tangents_out(cub)[0], v5 = spl_tangents_in(cub)[5];
  spl_status st;
  double out[1] = {42.0};
  (void)state;
  /* cubic: the end segment's polynomial, continued */
  assert_near(eval_ok(cub, -0.5, 0, out)[0], seg_at(cub, 0, 0, -0.5, 0),
              1e-15);
  assert_near(eval_ok(cub, 7.6, 2, out)[0], seg_at(cub, 4, 0, 2.6, 2), 1e-14);
  /* linear: the end tangent line */
  assert_near(eval_ok(lin, -0.5, 0, out)[0], 0.0 - 0.5 * v0, 1e-15);
  assert_near(eval_ok(lin, 7.5, 0, out)[0], -1.0 + 0.5 * v5, 1e-15);
  assert_near(eval_ok(lin, 7.5, 1, out)[0], v5, 1e-15);
  assert_near(eval_ok(lin, 9.0, 2, out)[0], 0.0, 0.0);
  /* clamp: the end point, flat */
  assert_near(eval_ok(clp, -3.0, 0, out)[0], 0.0, 0.0);
  assert_near(eval_ok(clp, 30.0, 0, out)[0], -1.0, 0.0);
  assert_near(eval_ok(clp, 30.0, 1, out)[0], 0.0, 0.0);
  /* nan: asked for, so given */
  assert_true(isnan(eval_ok(nan_, 7.01, 0, out)[0]));
  assert_near(eval_ok(nan_, 7.0, 0, out)[0], -1.0, 0.0);
  /* error: a status, the output untouched */
  out[0] = 42.0;
  assert_fails(spl_eval(err, 7.25, 0, out, NULL, &st), st, SPL_EDOMAIN,
               "t = 7.25 is outside the domain [0, 7]");
  assert_near(out[0], 42.0, 0.0);
  assert_near(eval_ok(err, 0.0, 0, out)[0], 0.0, 0.0);
  spl_free(cub); spl_free(lin); spl_free(clp); spl_free(nan_); spl_free(err);
}


static void exact_at_knots (void **state) {
  spl_spline *s = yx(SPL_EXTRAP_CUBIC);
  double out[1];
  size_t i;
  (void)state;
  for (i = 0; i < 6; i++)
    assert_true(eval_ok(s, xs[i], 0, out)[0] == ys[i]);  /* bit for bit */
  spl_free(s);
}


/* Deterministic pseudo-random numbers in [0, 1). */
static double rnd (unsigned long *x) {
  *x = *x * 6364136223846793005UL + 1442695040888963407UL;
  return (double)(*x >> 11) / 9007199254740992.0;
}


static void cursor_and_batch_agree_with_plain_lookup (void **state) {
  enum { N = 200, M = 2000 };
  double pts[N * 3], ts[M], batch[M * 3], one[3], two[3];
  unsigned long seed = 7;
  spl_fit_opts o = spl_fit_opts_default();
  spl_cursor cur = SPL_CURSOR_INIT;
  spl_spline *s;
  spl_status st;
  size_t i, j;
  (void)state;
  for (i = 0; i < N * 3; i++) pts[i] = rnd(&seed) * 10.0;
  s = fit_ok(pts, N, 3, &o);
  for (i = 0; i < M; i++) {  /* sorted sweep, past both ends too */
    double t0, t1;
    spl_domain(s, &t0, &t1);
    ts[i] = t0 - 1.0 + (t1 - t0 + 2.0) * (double)i / (M - 1);
  }
  assert_int_equal(spl_eval_many(s, ts, M, 1, batch, &st), SPL_OK);
  for (i = 0; i < M; i++) {
    assert_int_equal(spl_eval(s, ts[i], 1, one, &cur, NULL), SPL_OK);
    assert_int_equal(spl_eval(s, ts[i], 1, two, NULL, NULL), SPL_OK);
    for (j = 0; j < 3; j++) {
      assert_true(one[j] == two[j]);
      assert_true(batch[i * 3 + j] == two[j]);
    }
  }
  for (i = 0; i < M; i++) {  /* random order, stale cursor */
    const double t = ts[(size_t)(rnd(&seed) * M)];
    assert_int_equal(spl_eval(s, t, 0, one, &cur, NULL), SPL_OK);
    assert_int_equal(spl_eval(s, t, 0, two, NULL, NULL), SPL_OK);
    for (j = 0; j < 3; j++) assert_true(one[j] == two[j]);
  }
  cur.seg = (size_t)-1;  /* garbage cursor: still safe */
  assert_int_equal(spl_eval(s, ts[5], 0, one, &cur, NULL), SPL_OK);
  spl_free(s);
}


static void locate_and_upto (void **state) {
  spl_spline *s = yx(SPL_EXTRAP_CUBIC);
  double tau, all[4], one[1];
  size_t k;
  int r;
  (void)state;
  assert_int_equal(spl_locate(s, 2.6, &k, &tau, NULL, NULL), SPL_OK);
  assert_int_equal(k, 2);
  assert_near(tau, 0.1, 1e-14);
  assert_int_equal(spl_locate(s, 7.0, &k, &tau, NULL, NULL), SPL_OK);
  assert_int_equal(k, 4);
  assert_int_equal(spl_locate(s, 2.5, &k, NULL, NULL, NULL), SPL_OK);
  assert_int_equal(k, 2);
  assert_int_equal(spl_eval_upto(s, 4.2, 3, all, NULL, NULL), SPL_OK);
  for (r = 0; r <= 3; r++)
    assert_near(all[r], eval_ok(s, 4.2, r, one)[0], 0.0);
  spl_free(s);
}


static void bad_evaluation_arguments (void **state) {
  spl_spline *s = yx(SPL_EXTRAP_CUBIC);
  double out[1], ts[3] = {0.5, NAN, 1.0};
  spl_status st;
  (void)state;
  assert_fails(spl_eval(s, 1.0, 4, out, NULL, &st), st, SPL_EARG,
               "derivative order must be 0..3 (got 4)");
  assert_fails(spl_eval(s, 1.0, -1, out, NULL, &st), st, SPL_EARG,
               "(got -1)");
  assert_fails(spl_eval(s, NAN, 0, out, NULL, &st), st, SPL_EDOMAIN,
               "t is not finite");
  assert_fails(spl_eval(s, INFINITY, 0, out, NULL, &st), st, SPL_EDOMAIN,
               "t is not finite (inf)");
  assert_fails(spl_eval_many(s, ts, 3, 0, out, &st), st, SPL_EDOMAIN,
               "t[2] is not finite");
  assert_int_equal(st.index, 1);
  spl_free(s);
}


static void evaluation_does_not_write (void **state) {
  spl_spline *s = yx(SPL_EXTRAP_CUBIC);
  const size_t bytes = spl_size(6, 1);
  void *copy = malloc(bytes);
  spl_cursor cur = SPL_CURSOR_INIT;
  double out[1];
  int i;
  (void)state;
  assert_non_null(copy);
  memcpy(copy, s, bytes);
  for (i = -20; i < 100; i++) {
    spl_eval(s, 0.1 * i, i & 3, out, &cur, NULL);
    spl_eval(s, 0.1 * i, 0, out, NULL, NULL);
  }
  assert_memory_equal(copy, s, bytes);
  free(copy);
  spl_free(s);
}


int main (void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(extrapolation_modes),
    cmocka_unit_test(exact_at_knots),
    cmocka_unit_test(cursor_and_batch_agree_with_plain_lookup),
    cmocka_unit_test(locate_and_upto),
    cmocka_unit_test(bad_evaluation_arguments),
    cmocka_unit_test(evaluation_does_not_write),
  };
  return cmocka_run_group_tests_name("eval", tests, NULL, NULL);
}
