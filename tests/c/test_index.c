/*
** test_index.c -- the fast paths agree with the plain ones: the bucket
** index with binary search over the knots, on random, clustered and
** exponentially spaced knots; the batch sweep with one-at-a-time
** evaluation, sorted and shuffled, inside and outside the domain.
*/
#include <stdlib.h>

#include "helpers.h"

#define N 3000

static int cmp (const void *a, const void *b) {
  const double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}


/* kind 0: random gaps; 1: clustered (almost all knots in 1e-6 of the
** domain); 2: exponentially spaced. */
static void make_knots (double *T, size_t n, int kind, unsigned long *seed) {
  size_t i;
  T[0] = kind == 2 ? 1.0 : 0.0;
  for (i = 1; i < n; i++) {
    double gap;
    switch (kind) {
      case 0: gap = 0.01 + lcg_unit(seed); break;
      case 1: gap = (i == n / 2 || i == n - 1) ? 1e3
                                               : 1e-9 * (1 + lcg_unit(seed));
              break;
      default: gap = T[i - 1] * 0.01; break;
    }
    T[i] = T[i - 1] + gap;
  }
}


static void index_agrees_with_binary_search (void **state) {
  static double T[N], y[N], ts[4 * N], got[4 * N], one[1];
  unsigned long seed = 99;
  int kind;
  (void)state;
  for (kind = 0; kind < 3; kind++) {
    spl_fit_opts o = spl_fit_opts_default();
    spl_spline *s;
    size_t i, m = 0;
    make_knots(T, N, kind, &seed);
    for (i = 0; i < N; i++) y[i] = sin((double)i);
    o.param = SPL_PARAM_KNOTS;
    o.knots = T;
    s = fit_ok(y, N, 1, &o);
    for (i = 0; i < N; i++) {  /* every knot, its neighbours, random t */
      ts[m++] = T[i];
      if (i > 0) ts[m++] = nextafter(T[i], -INFINITY);
      ts[m++] = T[0] + (T[N - 1] - T[0]) * lcg_unit(&seed);
    }
    for (i = 0; i < m; i++) {
      size_t k;
      double tau;
      assert_int_equal(spl_locate(s, ts[i], &k, &tau, NULL, NULL), SPL_OK);
      if (k != reference_segment(T, N, ts[i])) {
        print_error("kind %d: t = %.17g in segment %zu, expected %zu\n", kind,
                    ts[i], k, reference_segment(T, N, ts[i]));
        fail();
      }
    }
    /* the batch sweep, unsorted then sorted, equals one-at-a-time */
    assert_int_equal(spl_eval_many(s, ts, m, 0, got, NULL), SPL_OK);
    for (i = 0; i < m; i++)
      assert_true(got[i] == eval_ok(s, ts[i], 0, one)[0]);
    qsort(ts, m, sizeof ts[0], cmp);
    assert_int_equal(spl_eval_many(s, ts, m, 0, got, NULL), SPL_OK);
    for (i = 0; i < m; i++)
      assert_true(got[i] == eval_ok(s, ts[i], 0, one)[0]);
    spl_free(s);
  }
}


static void batch_in_3d_with_ends_and_orders (void **state) {
  enum { M = 500 };
  static const double p[] = {0, 0, 0, 1, 2, 1, 3, 3, 0, 4, 1, 2, 6, 0, 1};
  double ts[M], got[3 * M], one[3], t1;
  spl_fit_opts o = spl_fit_opts_default();
  spl_spline *s;
  size_t i, j;
  int order, mode;
  (void)state;
  for (mode = 0; mode < 2; mode++) {
    o.extrapolate = mode ? SPL_EXTRAP_LINEAR : SPL_EXTRAP_CUBIC;
    o.first.kind = o.last.kind = SPL_END_NATURAL;
    s = fit_ok(p, 5, 3, &o);
    spl_domain(s, NULL, &t1);
    for (i = 0; i < M; i++) ts[i] = -1.0 + (t1 + 2.0) * (double)i / (M - 1);
    for (order = 0; order <= 3; order++) {
      assert_int_equal(spl_eval_many(s, ts, M, order, got, NULL), SPL_OK);
      for (i = 0; i < M; i++) {
        eval_ok(s, ts[i], order, one);
        for (j = 0; j < 3; j++) assert_true(got[3 * i + j] == one[j]);
      }
    }
    spl_free(s);
  }
}


static void index_follows_edits (void **state) {
  static double T[40], y[40];
  spl_fit_opts o = spl_fit_opts_default();
  spl_spline *s;
  double pt[1] = {0.5};
  size_t i, k;
  unsigned long seed = 5;
  (void)state;
  make_knots(T, 40, 0, &seed);
  for (i = 0; i < 40; i++) y[i] = (double)(i % 3);
  o.param = SPL_PARAM_KNOTS;
  o.knots = T;
  s = fit_ok(y, 40, 1, &o);
  assert_int_equal(spl_insert(&s, 20, pt, 0.5 * (T[19] + T[20]), NULL, NULL),
                   SPL_OK);
  for (i = 0; i < 200; i++) {
    const double t = T[0] + (T[39] - T[0]) * lcg_unit(&seed);
    assert_int_equal(spl_locate(s, t, &k, NULL, NULL, NULL), SPL_OK);
    assert_int_equal(k, reference_segment(spl_knots(s), 41, t));
  }
  spl_free(s);
  /* chord lengths: an edit recomputes the knots, and the index with them */
  for (i = 0; i < 40; i++) y[i] = (double)i + 0.3 * (double)(i % 3);
  s = fit_ok(y, 40, 1, NULL);
  pt[0] = 30.25;
  assert_int_equal(spl_insert(&s, 30, pt, 0.0, NULL, NULL), SPL_OK);
  assert_int_equal(spl_remove(&s, 5, NULL), SPL_OK);
  for (i = 0; i < 200; i++) {
    double t1, t;
    spl_domain(s, NULL, &t1);
    t = t1 * lcg_unit(&seed);
    assert_int_equal(spl_locate(s, t, &k, NULL, NULL, NULL), SPL_OK);
    assert_int_equal(k, reference_segment(spl_knots(s), 40, t));
  }
  spl_free(s);
}


int main (void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(index_agrees_with_binary_search),
    cmocka_unit_test(batch_in_3d_with_ends_and_orders),
    cmocka_unit_test(index_follows_edits),
  };
  return cmocka_run_group_tests_name("index", tests, NULL, NULL);
}
