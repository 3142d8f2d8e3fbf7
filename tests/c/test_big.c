/*
** test_big.c -- n = 1e7 points: the fit allocates its block and nothing
** else, so the peak memory is the block (61 bytes per point for d = 1)
** plus what the test itself holds.
*/
#include <stdlib.h>
#include <sys/resource.h>

#include "helpers.h"

enum { N = 10000000 };

static size_t peak_bytes (void) {
  struct rusage r;
  getrusage(RUSAGE_SELF, &r);
  return (size_t)r.ru_maxrss * 1024;  /* Linux: kilobytes */
}


typedef struct counter { size_t live, peak; } counter;

static void *count_alloc (void *ud, void *ptr, size_t osize, size_t nsize) {
  counter *c = (counter *)ud;
  if (nsize == 0) { if (ptr) c->live -= osize; free(ptr); return NULL; }
  c->live += nsize - (ptr ? osize : 0);
  if (c->live > c->peak) c->peak = c->live;
  return realloc(ptr, nsize);
}


static void ten_million_points (void **state) {
  double *x = (double *)malloc(N * sizeof(double));
  double *y = (double *)malloc(N * sizeof(double));
  spl_fit_opts o = spl_fit_opts_default();
  counter c = {0, 0};
  spl_spline *s;
  size_t i, before, after;
  double out[1];
  (void)state;
  assert_non_null(x);
  assert_non_null(y);
  for (i = 0; i < N; i++) {
    x[i] = (double)i + 0.3 * sin((double)i);
    y[i] = sin(1e-4 * (double)i);
  }
  o.param = SPL_PARAM_KNOTS;
  o.knots = x;
  before = peak_bytes();
  assert_int_equal(spl_fit(y, N, 1, &o, count_alloc, &c, &s, NULL), SPL_OK);
  after = peak_bytes();
  print_message("  n = 1e7: block %zu bytes (%.1f per point), peak RSS grew "
                "%zu bytes\n", c.peak, (double)c.peak / N, after - before);
  assert_int_equal(c.peak, spl_size(N, 1));  /* one block, nothing else */
  assert_true(c.peak <= 62u * N);
#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
  /* the process grew by the block and little else (sanitizers add their
  ** own shadow memory, so only without them) */
  assert_true(after - before <= c.peak + (16u << 20));
#endif
  for (i = 0; i < N; i += N / 97)
    assert_true(eval_ok(s, x[i], 0, out)[0] == y[i]);
  spl_free(s);
  assert_int_equal(c.live, 0);
  free(x);
  free(y);
}


int main (void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(ten_million_points),
  };
  return cmocka_run_group_tests_name("big", tests, NULL, NULL);
}
