/*
** test_paths.c -- the evaluation paths hosts use: the straight path of a
** scalar spl_eval (a cursor that holds t, the inline index) against the
** checked one and against the segment's own polynomial; the batch with
** the caller's cursor (spl_eval_many_cur); the batch into floats with a
** stride (spl_eval_many_float), and every error of each.
*/
#include <float.h>
#include <stdlib.h>

#include "helpers.h"

static double rnd (unsigned long *x) {
  *x = *x * 6364136223846793005UL + 1442695040888963407UL;
  return (double)(*x >> 11) / 9007199254740992.0;
}


/* A spline of n random points of dimension d (d <= 16), chord knots. */
static spl_spline *random_spline (size_t n, size_t d, unsigned long seed,
                                  spl_extrap mode) {
  double p[40 * 16];
  spl_fit_opts o = spl_fit_opts_default();
  size_t i;
  for (i = 0; i < n * d; i++) p[i] = 10.0 * rnd(&seed) - 5.0;
  o.extrapolate = mode;
  return fit_ok(p, n, d, &o);
}


/* Every t kind a call can get: inside segments, at knots, at both ends,
** outside the domain; sorted when sorted is 1. */
static size_t some_ts (const spl_spline *s, double *ts, size_t m, int sorted,
                       unsigned long seed) {
  const double *T = spl_knots(s);
  const size_t n = spl_count(s);
  double t0, t1;
  size_t i;
  spl_domain(s, &t0, &t1);
  for (i = 0; i < m; i++) {
    const double r = rnd(&seed);
    if (i % 7 == 3) ts[i] = T[(size_t)(r * (double)n) % n];  /* a knot */
    else ts[i] = t0 - 0.5 + (t1 - t0 + 1.0) * r;
  }
  if (sorted) {
    size_t a, b;
    for (a = 1; a < m; a++)  /* insertion sort: m is small */
      for (b = a; b > 0 && ts[b - 1] > ts[b]; b--) {
        const double x = ts[b];
        ts[b] = ts[b - 1];
        ts[b - 1] = x;
      }
  }
  return m;
}


/* Scalar calls with a cursor, without one, with a stale one, the batch and
** the batch with a cursor all give the same bits; inside the domain they
** agree with the segment's polynomial in tau (an independent form). */
static void every_path_gives_the_same_values (void **state) {
  static const size_t dims[] = {1, 2, 3, 4, 9};
  enum { M = 300 };
  double ts[M], batch[M * 16], batch2[M * 16];
  size_t w, i, j;
  (void)state;
  for (w = 0; w < 5; w++) {
    const size_t d = dims[w];
    spl_spline *s = random_spline(30, d, 99 + w, SPL_EXTRAP_CUBIC);
    int order, sorted;
    for (sorted = 0; sorted < 2; sorted++) {
      some_ts(s, ts, M, sorted, 7 + w);
      for (order = 0; order <= 3; order++) {
        spl_cursor cur = SPL_CURSOR_INIT, bcur = SPL_CURSOR_INIT;
        spl_cursor stale = {123456789};
        assert_int_equal(spl_eval_many(s, ts, M, order, batch, NULL), SPL_OK);
        /* in two halves with one cursor: the same as one call */
        assert_int_equal(spl_eval_many_cur(s, ts, M / 2, order, batch2,
                                           &bcur, NULL), SPL_OK);
        assert_int_equal(spl_eval_many_cur(s, ts + M / 2, M - M / 2, order,
                                           batch2 + (M / 2) * d, &bcur,
                                           NULL), SPL_OK);
        assert_true(bcur.seg < spl_count(s) - 1);
        for (i = 0; i < M; i++) {
          double a[16], b[16], c[16];
          size_t k;
          double tau, t0, t1;
          assert_int_equal(spl_eval(s, ts[i], order, a, &cur, NULL), SPL_OK);
          assert_int_equal(spl_eval(s, ts[i], order, b, NULL, NULL), SPL_OK);
          stale.seg = (size_t)-1 - i;  /* garbage: still safe */
          assert_int_equal(spl_eval(s, ts[i], order, c, &stale, NULL),
                           SPL_OK);
          spl_domain(s, &t0, &t1);
          spl_locate(s, ts[i], &k, &tau, NULL, NULL);
          for (j = 0; j < d; j++) {
            assert_true(memcmp(&a[j], &b[j], sizeof a[j]) == 0);
            assert_true(memcmp(&c[j], &b[j], sizeof c[j]) == 0);
            assert_true(batch[i * d + j] == b[j]);
            assert_true(batch2[i * d + j] == b[j]);
            if (d <= 8 && ts[i] > t0 && ts[i] < t1)
              assert_near(b[j], seg_at(s, k, j, tau, order), 1e-9);
          }
        }
      }
    }
    spl_free(s);
  }
}


/* At every knot the straight path gives way to the exact values, also
** when the cursor points at the knot's segment or the one before. */
static void knots_exact_on_every_path (void **state) {
  spl_fit_opts o = spl_fit_opts_default();
  spl_spline *s;
  double p[3 * 12];
  unsigned long seed = 5;
  size_t i, j, n = 12;
  (void)state;
  for (i = 0; i < 3 * n; i++) p[i] = rnd(&seed) * 7.0;
  o.rule = SPL_RULE_KB;
  o.continuity = 0.5;  /* arriving and leaving tangents differ */
  s = fit_ok(p, n, 3, &o);
  for (i = 0; i < n; i++) {
    const double t = spl_knots(s)[i];
    const double *pt = spl_points(s) + 3 * i;
    const double *tan = (i + 1 == n ? spl_tangents_in(s)
                                    : spl_tangents_out(s)) + 3 * i;
    spl_cursor at = {i}, before = {i ? i - 1 : 0};
    double v[3], w[3], both[6];
    assert_int_equal(spl_eval(s, t, 0, v, &at, NULL), SPL_OK);
    assert_int_equal(spl_eval(s, t, 1, w, &before, NULL), SPL_OK);
    assert_int_equal(spl_eval_upto(s, t, 1, both, NULL, NULL), SPL_OK);
    for (j = 0; j < 3; j++) {
      assert_true(memcmp(&v[j], &pt[j], sizeof v[j]) == 0);
      assert_true(memcmp(&w[j], &tan[j], sizeof w[j]) == 0);
      assert_true(memcmp(&both[j], &pt[j], sizeof v[j]) == 0);
      assert_true(memcmp(&both[3 + j], &tan[j], sizeof v[j]) == 0);
    }
  }
  spl_free(s);
}


/* spl_eval_upto's straight path: value and derivatives as spl_eval's. */
static void upto_is_each_order (void **state) {
  spl_spline *s = random_spline(20, 3, 41, SPL_EXTRAP_LINEAR);
  unsigned long seed = 3;
  double t0, t1;
  size_t i, j;
  (void)state;
  spl_domain(s, &t0, &t1);
  for (i = 0; i < 200; i++) {
    const double t = t0 - 1.0 + (t1 - t0 + 2.0) * rnd(&seed);
    spl_cursor cur = SPL_CURSOR_INIT;
    double all[12], one[3];
    int r;
    assert_int_equal(spl_eval_upto(s, t, 3, all, &cur, NULL), SPL_OK);
    for (r = 0; r <= 3; r++) {
      assert_int_equal(spl_eval(s, t, r, one, NULL, NULL), SPL_OK);
      for (j = 0; j < 3; j++) assert_true(all[3 * r + j] == one[j]);
    }
  }
  spl_free(s);
}


/* Bad input never takes the straight path: each error as before. */
static void straight_path_keeps_every_check (void **state) {
  spl_spline *s = random_spline(10, 2, 8, SPL_EXTRAP_ERROR), *u;
  spl_cursor cur = SPL_CURSOR_INIT;
  spl_status st;
  double out[2] = {42.0, 42.0}, t0, t1, mem[256];
  (void)state;
  spl_domain(s, &t0, &t1);
  cur.seg = 3;
  assert_fails(spl_eval(NULL, 0.5, 0, out, &cur, &st), st, SPL_EARG,
               "spline is NULL");
  assert_fails(spl_eval(s, 0.5 * (t0 + t1), 0, NULL, &cur, &st), st,
               SPL_EARG, "out must not be NULL");
  assert_fails(spl_eval(s, 0.5 * (t0 + t1), 4, out, &cur, &st), st, SPL_EARG,
               "derivative order must be 0..3");
  assert_fails(spl_eval(s, 0.5 * (t0 + t1), -1, out, NULL, &st), st,
               SPL_EARG, "derivative order must be 0..3");
  assert_fails(spl_eval(s, NAN, 0, out, &cur, &st), st, SPL_EDOMAIN,
               "t is not finite");
  assert_fails(spl_eval(s, NAN, 0, out, NULL, &st), st, SPL_EDOMAIN,
               "t is not finite");
  assert_fails(spl_eval(s, INFINITY, 1, out, &cur, &st), st, SPL_EDOMAIN,
               "t is not finite");
  assert_fails(spl_eval(s, t1 + 1.0, 0, out, &cur, &st), st, SPL_EDOMAIN,
               "outside the domain");
  assert_fails(spl_eval_upto(s, t0 - 1.0, 1, out, NULL, &st), st,
               SPL_EDOMAIN, "outside the domain");
  assert_fails(spl_eval_upto(s, 0.5 * (t0 + t1), 4, out, NULL, &st), st,
               SPL_EARG, "derivative order must be 0..3");
  assert_true(out[0] == 42.0 && out[1] == 42.0);
  /* a placed spline never solved */
  assert_int_equal(spl_place(mem, sizeof mem, 3, 1, &u, NULL), SPL_OK);
  assert_fails(spl_eval(u, 0.5, 0, out, &cur, &st), st, SPL_ESTATE,
               "not been solved");
  assert_fails(spl_eval_many_cur(u, &t0, 1, 0, out, &cur, &st), st,
               SPL_ESTATE, "not been solved");
  spl_free(s);
}


/* A periodic spline wraps on every path. */
static void periodic_on_every_path (void **state) {
  static const double p[] = {0, 0, 2, 1, 3, 3, 1, 4, 0, 0};
  spl_fit_opts o = spl_fit_opts_default();
  spl_spline *s;
  double t0, t1;
  size_t i;
  (void)state;
  o.first.kind = o.last.kind = SPL_END_PERIODIC;
  s = fit_ok(p, 5, 2, &o);
  spl_domain(s, &t0, &t1);
  for (i = 0; i < 50; i++) {
    const double t = t0 + (t1 - t0) * (double)i / 49.0 * 0.999;
    spl_cursor cur = SPL_CURSOR_INIT;
    double a[2], b[2];
    float f[2];
    assert_int_equal(spl_eval(s, t + 3.0 * (t1 - t0), 0, a, &cur, NULL),
                     SPL_OK);
    assert_int_equal(spl_eval(s, t, 0, b, &cur, NULL), SPL_OK);
    assert_near(a[0], b[0], 1e-12);
    assert_near(a[1], b[1], 1e-12);
    assert_int_equal(spl_eval_many_float(s, &t, 1, 0, f, 2, NULL, NULL),
                     SPL_OK);
    assert_true(f[0] == (float)b[0] && f[1] == (float)b[1]);
  }
  spl_free(s);
}


/* Floats with a stride: each value the double one rounded, the other
** floats of each stride untouched, every order, both ends and beyond,
** any d (d > 8 goes 8 coordinates at a time). */
static void floats_with_a_stride (void **state) {
  static const size_t dims[] = {1, 2, 3, 11};
  enum { M = 120, PAD = 3 };
  size_t w, i, j;
  (void)state;
  for (w = 0; w < 4; w++) {
    const size_t d = dims[w], stride = d + PAD;
    spl_spline *s = random_spline(15, d, 17 + w, SPL_EXTRAP_LINEAR);
    double ts[M], want[M * 16];
    float got[M * (16 + PAD)];
    int order, sorted;
    for (sorted = 0; sorted < 2; sorted++) {
      some_ts(s, ts, M, sorted, 3 + w);
      for (order = 0; order <= 3; order++) {
        spl_cursor cur = SPL_CURSOR_INIT;
        for (i = 0; i < M * stride; i++) got[i] = -7.0f;
        assert_int_equal(spl_eval_many(s, ts, M, order, want, NULL), SPL_OK);
        assert_int_equal(spl_eval_many_float(s, ts, M, order, got, stride,
                                             &cur, NULL), SPL_OK);
        for (i = 0; i < M; i++) {
          for (j = 0; j < d; j++)
            assert_true(got[i * stride + j] == (float)want[i * d + j]);
          for (j = d; j < stride; j++)  /* not touched */
            assert_true(got[i * stride + j] == -7.0f);
        }
      }
    }
    spl_free(s);
  }
}


static void float_errors (void **state) {
  spl_spline *s = random_spline(6, 3, 2, SPL_EXTRAP_ERROR);
  spl_status st;
  float out[4 * 8];
  double ts[4], t0, t1;
  (void)state;
  spl_domain(s, &t0, &t1);
  ts[0] = t0;
  ts[1] = 0.5 * (t0 + t1);
  ts[2] = t1 + 1.0;
  ts[3] = t1;
  assert_fails(spl_eval_many_float(s, ts, 2, 0, out, 2, NULL, &st), st,
               SPL_EARG, "stride 2 is less than the dimension 3");
  assert_int_equal(st.field, SPL_FIELD_OUTPUT);
  assert_fails(spl_eval_many_float(s, ts, 2, 0, NULL, 3, NULL, &st), st,
               SPL_EARG, "out must not be NULL");
  assert_fails(spl_eval_many_float(s, NULL, 2, 0, out, 3, NULL, &st), st,
               SPL_EARG, "ts must not be NULL");
  assert_fails(spl_eval_many_float(NULL, ts, 2, 0, out, 3, NULL, &st), st,
               SPL_EARG, "spline is NULL");
  assert_fails(spl_eval_many_float(s, ts, 2, 5, out, 3, NULL, &st), st,
               SPL_EARG, "derivative order must be 0..3");
  assert_fails(spl_eval_many_float(s, ts, (size_t)-1 / 4, 0, out,
                                   (size_t)-1 / 8, NULL, &st), st, SPL_ESIZE,
               "overflow");
  assert_fails(spl_eval_many_float(s, ts, 4, 0, out, 8, NULL, &st), st,
               SPL_EDOMAIN, "outside the domain");
  assert_int_equal(st.item, SPL_ITEM_ELEMENT);
  assert_int_equal(st.index, 2);
  ts[1] = NAN;
  assert_fails(spl_eval_many_float(s, ts, 4, 0, out, 8, NULL, &st), st,
               SPL_EDOMAIN, "t[2] is not finite");
  assert_int_equal(st.index, 1);
  assert_fails(spl_eval_many_cur(s, ts, 4, 0, (double *)NULL, NULL, &st), st,
               SPL_EARG, "out must not be NULL");
  /* nothing to do is no error, whatever the pointers */
  assert_int_equal(spl_eval_many_float(s, NULL, 0, 0, NULL, 3, NULL, NULL),
                   SPL_OK);
  spl_free(s);
}


int main (void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(every_path_gives_the_same_values),
    cmocka_unit_test(knots_exact_on_every_path),
    cmocka_unit_test(upto_is_each_order),
    cmocka_unit_test(straight_path_keeps_every_check),
    cmocka_unit_test(periodic_on_every_path),
    cmocka_unit_test(floats_with_a_stride),
    cmocka_unit_test(float_errors),
  };
  return cmocka_run_group_tests_name("paths", tests, NULL, NULL);
}
