/*
** test_random.c -- the batch kernel for random t (spl_eval_random.h)
** against the definitions: the segment of each t is the one plain binary
** search over the knots finds, the values are spl_eval's one t at a time,
** bit for bit. On knots nearly even, random, clustered (buckets of
** thousands of segments, and empty ones), exponentially spaced, spanning
** almost the whole range of the doubles, and subnormal segments (1/h
** overflows: u = tau / h); t at
** random mixed with knots, their neighbours, the ends, t outside, repeats
** and NaN; after every edit, a copy and an attach, and smoothing.
*/
#include <stdlib.h>

#include "helpers.h"
#include "spl_eval_random.h"

#define KINDS 6

/* n knots of a kind: 0 nearly even (i + 0.4 sin i), 1 random gaps, 2
** clustered (gaps of 1e-9 but two of 1e3), 3 exponentially spaced, 4 from
** -0.85e308 to 0.85e308 (the widest span a fit takes), 5 gaps of about 1e-310
** (subnormal). */
static void make_knots (double *T, size_t n, int kind, unsigned long *seed) {
  size_t i;
  for (i = 0; i < n; i++) {
    switch (kind) {
      case 0: T[i] = (double)i + 0.4 * sin((double)i); break;
      case 1: T[i] = i ? T[i - 1] + 0.01 + lcg_unit(seed) : 0.0; break;
      case 2: T[i] = i ? T[i - 1] + ((i == n / 3 || i == n - 1) ? 1e3
                                     : 1e-9 * (1.0 + lcg_unit(seed)))
                       : 0.0;
              break;
      case 3: T[i] = i ? T[i - 1] * 1.01 : 1.0; break;
      case 4: T[i] = 0.85e308 * (2.0 * (double)i / (double)(n - 1) - 1.0);
              break;
      default: T[i] = i ? T[i - 1] + 1e-310 * (1.0 + 0.25 * (double)(i % 3))
                        : 0.0;
    }
  }
}


/* m t over the knots: mostly random (uniform over the domain, or over a
** random segment, which clustered knots need), with knots, a knot's
** neighbours, the ends, t outside, repeats (the same segment twice) and
** the next segment mixed in. */
static void make_ts (double *ts, size_t m, const double *T, size_t n,
                     unsigned long *seed) {
  const double t0 = T[0], t1 = T[n - 1];
  size_t i;
  for (i = 0; i < m; i++) {
    const size_t k = (size_t)(lcg_unit(seed) * (double)(n - 1));
    double t = i % 2 ? t0 + (t1 - t0) * lcg_unit(seed)
                     : T[k] + (T[k + 1] - T[k]) * lcg_unit(seed);
    if (!(t > t0 && t < t1)) t = T[k];  /* (t1 - t0 may overflow) */
    if (i % 23 == 7) t = T[k];
    if (i % 29 == 3) t = nextafter(T[k], k % 2 ? -INFINITY : INFINITY);
    if (i % 31 == 11) t = k % 2 ? t0 : t1;
    if (i % 37 == 13) t = k % 2 ? nextafter(t0, -INFINITY)
                                : nextafter(t1, INFINITY);
    if (i % 41 == 17 && i > 0) t = ts[i - 1];
    if (i % 43 == 19 && i > 0) {
      const size_t c = reference_segment(T, n, ts[i - 1]);
      if (c + 2 < n) t = 0.5 * T[c + 1] + 0.5 * T[c + 2];
    }
    ts[i] = t;
  }
}


static void same_bits (const void *a, const void *b, size_t bytes,
                       const char *what, size_t i) {
  if (memcmp(a, b, bytes) != 0) {
    print_error("%s differs from spl_eval at t[%zu]\n", what, i);
    fail();
  }
}


#define M 3000

/* Batches of s at ts (the double, float and cursor forms) against spl_eval
** one t at a time. */
static void batches_match (const spl_spline *s, const double *ts, size_t m,
                           int order) {
  static double want[M * 8], got[M * 8], one[8];
  static float f[M * 9];
  const size_t d = spl_dim(s);
  spl_cursor cur = SPL_CURSOR_INIT;
  spl_status st;
  size_t i, j;
  for (i = 0; i < m; i++) {
    eval_ok(s, ts[i], order, one);
    memcpy(want + i * d, one, d * sizeof(double));
  }
  assert_int_equal(spl_eval_many(s, ts, m, order, got, &st), SPL_OK);
  for (i = 0; i < m; i++)
    same_bits(want + i * d, got + i * d, d * sizeof(double), "batch", i);
  memset(got, 0, sizeof got);
  assert_int_equal(spl_eval_many_cur(s, ts, m / 3, order, got, &cur, &st),
                   SPL_OK);
  assert_int_equal(spl_eval_many_cur(s, ts + m / 3, m - m / 3, order,
                                     got + m / 3 * d, &cur, &st), SPL_OK);
  for (i = 0; i < m; i++)
    same_bits(want + i * d, got + i * d, d * sizeof(double), "cursor", i);
  assert_int_equal(spl_eval_many_float(s, ts, m, order, f, d + 1, NULL, &st),
                   SPL_OK);
  for (i = 0; i < m; i++)
    for (j = 0; j < d; j++) {
      const float w = (float)want[i * d + j];
      same_bits(&w, f + i * (d + 1) + j, sizeof w, "float batch", i);
    }
}


/* The kernel itself from segment `from`: each t it evaluates lies in the
** reference segment, strictly inside and two or more segments from the
** one before; it stops at the first that is not (a knot, outside, its
** segment the one before or the next), with *k that t's segment when it
** was found; its values are spl_eval's. */
static void kernel_keeps_its_contract (const spl_spline *s, const double *ts,
                                       size_t m, size_t from) {
  static double got[M * 8], one[8];
  const double *T = spl_knots(s);
  const size_t n = spl_count(s), d = spl_dim(s);
  size_t i = 0, k, prev;
  while (i < m) {
    size_t r, c;
    k = prev = i ? reference_segment(T, n, ts[i - 1]) : from;
    r = spl__eval_random(s, ts + i, m - i, 0, got, NULL, d, &k);
    for (c = 0; c < r; c++) {
      const double t = ts[i + c];
      const size_t ref = reference_segment(T, n, t);
      assert_true(t > T[0] && t < T[n - 1] && t != T[ref]);
      assert_true(ref - prev > 1);  /* (unsigned: ref < prev counts) */
      same_bits(eval_ok(s, t, 0, one), got + c * d, d * sizeof(double),
                "kernel", i + c);
      prev = ref;
    }
    if (i + r == m) {
      assert_int_equal(k, prev);
      break;
    }
    {
      const double t = ts[i + r];
      if (t > T[0] && t < T[n - 1]) {  /* found, then refused */
        const size_t ref = reference_segment(T, n, t);
        assert_int_equal(k, ref);
        assert_true(t == T[ref] || ref - prev <= 1);
      }
      else
        assert_int_equal(k, prev);
    }
    i += r + 1;  /* the driver takes that one */
  }
}


static void random_t_on_every_kind_of_knots (void **state) {
  static const size_t ns[] = {2, 3, 50, 3000, 20000};
  static const size_t ds[] = {1, 3, 8};
  static double T[20000], y[20000 * 8], ts[M];
  unsigned long seed = 2027;
  int kind;
  (void)state;
  for (kind = 0; kind < KINDS; kind++) {
    size_t a, b, i;
    for (a = 0; a < sizeof ns / sizeof ns[0]; a++)
      for (b = 0; b < sizeof ds / sizeof ds[0]; b++) {
        const size_t n = ns[a], d = ds[b];
        spl_fit_opts o = spl_fit_opts_default();
        spl_spline *s;
        int order;
        make_knots(T, n, kind, &seed);
        for (i = 0; i < n * d; i++)  /* (subnormal h: tangents of 1e10) */
          y[i] = (sin(0.37 * (double)i) + lcg_unit(&seed))
                 * (kind == 5 ? 1e-300 : 1.0);
        o.param = SPL_PARAM_KNOTS;
        o.knots = T;
        o.extrapolate = kind % 2 ? SPL_EXTRAP_LINEAR : SPL_EXTRAP_CUBIC;
        s = fit_ok(y, n, d, &o);
        make_ts(ts, M, T, n, &seed);
        for (order = 0; order <= 3; order++) batches_match(s, ts, M, order);
        kernel_keeps_its_contract(s, ts, M, n / 2);
        spl_free(s);
      }
  }
}


/* A t that is not finite stops the batch with its index, as ever, the
** points before it written with spl_eval's bits; t outside the domain
** under SPL_EXTRAP_ERROR likewise. */
static void nan_and_outside_stop_the_batch (void **state) {
  static double T[5000], y[5000], ts[M], got[M], one[1];
  static const double bad[3] = {NAN, -INFINITY, 1e300};
  unsigned long seed = 31;
  spl_fit_opts o = spl_fit_opts_default();
  spl_status st;
  spl_spline *s;
  size_t i, w;
  (void)state;
  make_knots(T, 5000, 0, &seed);
  for (i = 0; i < 5000; i++) y[i] = lcg_unit(&seed);
  o.param = SPL_PARAM_KNOTS;
  o.knots = T;
  o.extrapolate = SPL_EXTRAP_ERROR;
  s = fit_ok(y, 5000, 1, &o);
  for (w = 0; w < 3; w++) {
    const size_t at = 777 + 500 * w;
    for (i = 0; i < M; i++) ts[i] = T[0] + (T[4999] - T[0]) * lcg_unit(&seed);
    ts[at] = bad[w];
    memset(got, 0, sizeof got);
    assert_int_equal(spl_eval_many(s, ts, M, 0, got, &st), SPL_EDOMAIN);
    assert_int_equal(st.index, at);
    assert_int_equal(st.item, SPL_ITEM_ELEMENT);
    for (i = 0; i < at; i++)
      same_bits(eval_ok(s, ts[i], 0, one), got + i, sizeof(double), "batch",
                i);
    for (i = at; i < M; i++) assert_true(got[i] == 0.0);  /* untouched */
  }
  spl_free(s);
}


/* Random t on s: the batch against spl_eval, and the kernel's segments
** against binary search. */
static void check_random (const spl_spline *s, unsigned long *seed) {
  static double ts[M];
  make_ts(ts, M, spl_knots(s), spl_count(s), seed);
  batches_match(s, ts, M, 0);
  batches_match(s, ts, M, 1);
  kernel_keeps_its_contract(s, ts, M, 0);
}


/* Every way a spline's knots change keeps the index the kernel reads in
** step: a point moved (chord knots recomputed), inserted, removed; a copy
** and a block attached; a smoothing fit. */
static void index_follows_every_edit (void **state) {
  enum { N = 4000, D = 2 };
  static double p[N * D], q[D];
  unsigned long seed = 8;
  spl_smooth_opts so = spl_smooth_opts_default();
  spl_spline *s, *c, *a;
  void *mem;
  size_t i, bytes;
  (void)state;
  for (i = 0; i < N; i++) {
    p[D * i] = (double)i + 0.5 * lcg_unit(&seed);
    p[D * i + 1] = sin(0.01 * (double)i);
  }
  s = fit_ok(p, N, D, NULL);  /* chord lengths */
  check_random(s, &seed);
  q[0] = 1500.0, q[1] = 40.0;  /* a long detour: every knot after moves */
  assert_int_equal(spl_set_point(s, 1500, q, NULL), SPL_OK);
  check_random(s, &seed);
  q[0] = 2000.25, q[1] = -3.0;
  assert_int_equal(spl_insert(&s, 2000, q, 0.0, NULL, NULL), SPL_OK);
  check_random(s, &seed);
  assert_int_equal(spl_remove(&s, 10, NULL), SPL_OK);
  assert_int_equal(spl_remove(&s, spl_count(s) - 1, NULL), SPL_OK);
  check_random(s, &seed);
  bytes = spl_size(spl_count(s), D);
  mem = malloc(bytes);
  assert_non_null(mem);
  assert_int_equal(spl_copy(s, mem, bytes, &c, NULL), SPL_OK);
  check_random(c, &seed);
  assert_int_equal(spl_attach(mem, bytes, &a, NULL), SPL_OK);
  check_random(a, &seed);
  free(mem);
  spl_free(s);
  so.mode = SPL_SMOOTH_LAMBDA;
  so.lambda = 10.0;
  assert_int_equal(spl_smooth(p, N, D, NULL, &so, NULL, NULL, &s, NULL,
                              NULL), SPL_OK);
  check_random(s, &seed);
  spl_free(s);
}


int main (void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(random_t_on_every_kind_of_knots),
    cmocka_unit_test(nan_and_outside_stop_the_batch),
    cmocka_unit_test(index_follows_every_edit),
  };
  return cmocka_run_group_tests_name("random", tests, NULL, NULL);
}
