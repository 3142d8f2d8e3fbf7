/*
** test_simd.c -- the batch kernels (spl_eval_simd.h) give the scalar
** code's bits: every vector path this CPU runs against the scalar loop on
** random runs (orders 0-3, d = 1..4, doubles and floats, strides, 1/h and
** the division for a subnormal h, runs that end mid-vector), and whole
** batches (sorted, random, outside the domain, at knots; the cursor form
** and floats) against spl_eval one t at a time.
*/
#include <stdio.h>
#include <stdlib.h>

#include "helpers.h"
#include "spl_eval_simd.h"

typedef struct lcg { unsigned long x; } lcg;

static double rnd (lcg *g) {  /* [0, 1) */
  g->x = (g->x * 1103515245ul + 12345ul) & 0x7ffffffful;
  return (double)g->x / 2147483648.0;
}


/* The paths this CPU runs: the scalar loop, the best and those beneath it
** on the same architecture. */
static size_t paths (spl__path *p) {
  const spl__path best = spl__path_best();
  size_t n = 0;
  p[n++] = SPL__PATH_SCALAR;
  if (best == SPL__PATH_SSE2 || best == SPL__PATH_AVX2)
    p[n++] = SPL__PATH_SSE2;
  if (best == SPL__PATH_AVX2 || best == SPL__PATH_NEON) p[n++] = best;
  return n;
}


static void same_bits (const void *a, const void *b, size_t bytes,
                       const char *what, size_t i) {
  if (memcmp(a, b, bytes) != 0) {
    print_error("%s differs from the scalar path (case %zu)\n", what, i);
    fail();
  }
}


#define M 61      /* t of a run: not a multiple of any vector width */
#define STRIDE 5  /* >= d, so that the gaps stay untouched */

/* Random runs through each path against the scalar loop. */
static void kernels_match_scalar (void **state) {
  spl__path p[3];
  const size_t np = paths(p);
  lcg g = {7};
  size_t c;
  (void)state;
  print_message("batch kernel on this CPU: %s\n",
                spl__path_name(spl__path_best()));
  for (c = 0; c < 4000; c++) {
    double C[32], ts[M], want[M * STRIDE], got[M * STRIDE];
    float wantf[M * STRIDE], gotf[M * STRIDE];
    spl__run r;
    size_t i, q, stop = (size_t)(rnd(&g) * (M + 8)), n0, n1;
    r.d = 1 + c % 4;
    r.order = (int)(c / 4 % 4);
    r.stride = c % 3 == 0 ? r.d : STRIDE;
    r.C = C;
    for (i = 0; i < 4 * r.d; i++) C[i] = 4.0 * rnd(&g) - 2.0;
    r.g.lo = c % 7 == 0 ? 1e-311 : 10.0 * rnd(&g) - 5.0;
    r.g.h = c % 7 == 0 ? 4e-310 : 0.01 + rnd(&g);  /* subnormal: 1/h = inf */
    r.g.ih = 1.0 / r.g.h;
    if (!(r.g.ih <= 1.7976931348623157e308)) r.g.ih = 0.0;
    r.hi = r.g.lo + r.g.h;
    for (i = 0; i < M; i++) {  /* inside, sorted or not, up to t[stop] */
      const double f = c % 2 ? rnd(&g) : (i + rnd(&g)) / (M + 1);
      ts[i] = r.g.lo + (f > 0.0 ? f : 0.5) * r.g.h;
      if (!(ts[i] > r.g.lo && ts[i] < r.hi)) ts[i] = r.g.lo + 0.5 * r.g.h;
    }
    if (stop < M) ts[stop] = c % 5 == 0 ? r.hi : r.g.lo - 1.0;
    for (q = 0; q < np; q++) {
      for (i = 0; i < M * STRIDE; i++) want[i] = got[i] = -7.0;
      for (i = 0; i < M * STRIDE; i++) wantf[i] = gotf[i] = -7.0f;
      r.of = NULL;
      r.od = want;
      n0 = spl__run_eval(SPL__PATH_SCALAR, &r, ts, M);
      r.od = got;
      n1 = spl__run_eval(p[q], &r, ts, M);
      assert_int_equal(n0, stop < M ? stop : M);
      assert_int_equal(n1, n0);
      same_bits(want, got, sizeof want, spl__path_name(p[q]), c);
      r.od = NULL;
      r.of = wantf;
      n0 = spl__run_eval(SPL__PATH_SCALAR, &r, ts, M);
      r.of = gotf;
      n1 = spl__run_eval(p[q], &r, ts, M);
      assert_int_equal(n1, n0);
      same_bits(wantf, gotf, sizeof wantf, spl__path_name(p[q]), c);
    }
  }
}


#define N 40    /* points of a spline */
#define BM 500  /* t of a batch */

/* Batches of each kind against spl_eval one t at a time. */
static void batches_match_scalar_calls (void **state) {
  lcg g = {11};
  size_t c;
  (void)state;
  for (c = 0; c < 96; c++) {
    const size_t d = 1 + c % 4;
    const int order = (int)(c / 4 % 4), kind = (int)(c / 16 % 3);
    spl_fit_opts o = spl_fit_opts_default();
    static double p[N * 4], ts[BM], want[BM * 4], got[BM * 4];
    static float f[BM * 5];
    spl_cursor cur = SPL_CURSOR_INIT;
    spl_status st;
    spl_spline *s;
    const double *T;
    double t0, t1;
    size_t i, j;
    for (i = 0; i < N * d; i++) p[i] = 10.0 * rnd(&g) - 5.0;
    o.extrapolate = c % 2 ? SPL_EXTRAP_CUBIC : SPL_EXTRAP_LINEAR;
    s = fit_ok(p, N, d, &o);
    T = spl_knots(s);
    t0 = T[0], t1 = T[N - 1];
    for (i = 0; i < BM; i++) {
      double f01 = kind == 0 ? (double)i / BM : rnd(&g);
      if (kind == 2) f01 = 1.4 * f01 - 0.2;  /* outside the domain too */
      ts[i] = t0 + f01 * (t1 - t0);
      if (i % 37 == 5) ts[i] = T[i % N];  /* knots */
    }
    if (kind == 0) ts[BM - 1] = t1;
    for (i = 0; i < BM; i++) eval_ok(s, ts[i], order, want + i * d);
    assert_int_equal(spl_eval_many(s, ts, BM, order, got, &st), SPL_OK);
    same_bits(want, got, BM * d * sizeof(double), "spl_eval_many", c);
    memset(got, 0, sizeof got);
    assert_int_equal(spl_eval_many_cur(s, ts, BM / 3, order, got, &cur, &st),
                     SPL_OK);
    assert_int_equal(spl_eval_many_cur(s, ts + BM / 3, BM - BM / 3, order,
                                       got + BM / 3 * d, &cur, &st), SPL_OK);
    same_bits(want, got, BM * d * sizeof(double), "spl_eval_many_cur", c);
    assert_int_equal(spl_eval_many_float(s, ts, BM, order, f, 5, NULL, &st),
                     SPL_OK);
    for (i = 0; i < BM; i++)
      for (j = 0; j < d; j++) {
        const float w = (float)want[i * d + j];
        same_bits(&w, f + i * 5 + j, sizeof w, "spl_eval_many_float", c);
      }
    spl_free(s);
  }
}


int main (void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(kernels_match_scalar),
    cmocka_unit_test(batches_match_scalar_calls),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
