/*
** test_threads.c -- one spline evaluated from several threads at once, each
** with its own cursor and batch: the same results as one thread. Run under
** ThreadSanitizer by `make sanitize`.
*/
#include <pthread.h>
#include <stdlib.h>

#include "helpers.h"

enum { THREADS = 4, N = 2000, M = 20000 };

typedef struct job {
  const spl_spline *s;
  const double *ts;
  double *out, *batch;
  int order;
} job;


static void *work (void *arg) {
  job *j = (job *)arg;
  spl_cursor cur = SPL_CURSOR_INIT;
  size_t i;
  for (i = 0; i < M; i++) spl_eval(j->s, j->ts[i], j->order, j->out + 2 * i,
                                   &cur, NULL);
  spl_eval_many(j->s, j->ts, M, j->order, j->batch, NULL);
  return NULL;
}


static void many_threads_one_spline (void **state) {
  static double p[2 * N], ts[M];
  static double ref[THREADS][2 * M], out[THREADS][2 * M], batch[THREADS][2 * M];
  pthread_t th[THREADS];
  job jobs[THREADS];
  spl_spline *s;
  double t1;
  size_t i, k;
  (void)state;
  for (i = 0; i < N; i++) {
    p[2 * i] = cos(0.01 * (double)i) * (1.0 + 0.001 * (double)i);
    p[2 * i + 1] = sin(0.013 * (double)i);
  }
  s = fit_ok(p, N, 2, NULL);
  spl_domain(s, NULL, &t1);
  for (i = 0; i < M; i++)  /* scattered, so cursors and index both work */
    ts[i] = t1 * (double)((i * 7919) % M) / (double)M;
  for (k = 0; k < THREADS; k++) {
    jobs[k].s = s;
    jobs[k].ts = ts;
    jobs[k].out = out[k];
    jobs[k].batch = batch[k];
    jobs[k].order = (int)(k % 3);
    for (i = 0; i < M; i++)
      spl_eval(s, ts[i], jobs[k].order, ref[k] + 2 * i, NULL, NULL);
  }
  for (k = 0; k < THREADS; k++)
    assert_int_equal(pthread_create(&th[k], NULL, work, &jobs[k]), 0);
  for (k = 0; k < THREADS; k++) assert_int_equal(pthread_join(th[k], NULL), 0);
  for (k = 0; k < THREADS; k++)
    for (i = 0; i < 2 * M; i++) {
      assert_true(out[k][i] == ref[k][i]);
      assert_true(batch[k][i] == ref[k][i]);
    }
  spl_free(s);
}


int main (void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(many_threads_one_spline),
  };
  return cmocka_run_group_tests_name("threads", tests, NULL, NULL);
}
