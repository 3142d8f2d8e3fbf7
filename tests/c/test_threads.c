/*
** test_threads.c -- one spline evaluated from several threads at once, each
** with its own cursor and batch: the same results as one thread; and its
** hierarchy and frame table queried from several threads at once. Run
** under ThreadSanitizer by `make sanitize`.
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


typedef struct rail_job {
  const spl_spline *s;
  const double *bvh, *cum, *table;
  double t[200], dist[200], nx[200];
} rail_job;


static void *rail_work (void *arg) {
  rail_job *j = (rail_job *)arg;
  double prev = 0.0;
  size_t i;
  for (i = 0; i < 200; i++) {
    const double q[3] = {cos(0.05 * (double)i), 0.9 * sin(0.05 * (double)i),
                         0.1};
    spl_near_opts o;
    spl_pose f;
    memset(&o, 0, sizeof o);
    o.hint = i > 0 ? &prev : NULL;
    spl_closest_opts(j->s, j->bvh, q, &o, j->t + i, j->dist + i, NULL, NULL);
    prev = j->t[i];
    spl_frame(j->s, j->cum, j->table, j->t[i], NULL, &f, NULL);
    j->nx[i] = f.normal[0];
  }
  return NULL;
}


/* Nearest points and frames: the caller's hierarchy, length table and
** frame table are only read, so threads may share them. */
static void many_threads_one_hierarchy (void **state) {
  static double p[3 * N];
  static rail_job jobs[THREADS];
  pthread_t th[THREADS];
  spl_spline *s;
  double *bvh, *cum, *table;
  size_t i, k;
  (void)state;
  for (i = 0; i < N; i++) {
    p[3 * i] = cos(0.01 * (double)i) * (1.0 + 0.001 * (double)i);
    p[3 * i + 1] = sin(0.013 * (double)i);
    p[3 * i + 2] = 0.001 * (double)i;
  }
  s = fit_ok(p, N, 3, NULL);
  bvh = (double *)malloc(spl_bvh_size(N, 3) * sizeof(double));
  cum = (double *)malloc(N * sizeof(double));
  table = (double *)malloc(spl_frame_table_size(N) * sizeof(double));
  assert_non_null(bvh);
  assert_non_null(cum);
  assert_non_null(table);
  assert_int_equal(spl_bvh_build(s, bvh, NULL), SPL_OK);
  assert_int_equal(spl_length_table(s, cum, NULL), SPL_OK);
  assert_int_equal(spl_frame_table(s, NULL, table, NULL), SPL_OK);
  for (k = 0; k < THREADS; k++) {
    jobs[k].s = s;
    jobs[k].bvh = bvh;
    jobs[k].cum = cum;
    jobs[k].table = table;
    assert_int_equal(pthread_create(&th[k], NULL, rail_work, &jobs[k]), 0);
  }
  for (k = 0; k < THREADS; k++) assert_int_equal(pthread_join(th[k], NULL), 0);
  for (k = 1; k < THREADS; k++)
    for (i = 0; i < 200; i++) {
      assert_true(jobs[k].t[i] == jobs[0].t[i]);
      assert_true(jobs[k].dist[i] == jobs[0].dist[i]);
      assert_true(jobs[k].nx[i] == jobs[0].nx[i]);
    }
  free(bvh);
  free(cum);
  free(table);
  spl_free(s);
}


int main (void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(many_threads_one_spline),
    cmocka_unit_test(many_threads_one_hierarchy),
  };
  return cmocka_run_group_tests_name("threads", tests, NULL, NULL);
}
