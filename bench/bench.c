/*
** bench.c -- libspline against GSL on the same data in one process.
** Not a test: timings are noisy, so every figure is a best of 5 and the
** line that matters is the ratio measured in the same run.
**
**   bench: <workload> ours_ns=<x> gsl_ns=<y> ratio=<x/y>
**   bench: <workload> ours_ns=<x> ref_ns=<y> ratio=<x/y>
**
** ns are per point (per query for the nearest points, whose reference is
** our own query in another setting: a shorter track, or no hint; for
** smoothing, the reference is our interpolating fit of the same data).
** Build and run with `make bench` (GSL from Debian's
** libgsl-dev, for the benchmark only; without it the GSL columns are
** skipped with a message). `./build/bench closest` runs the nearest-point
** benchmarks alone, `./build/bench rot` the rotation splines' (against
** the position spline of as many points).
*/
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "spline.h"
#include "spl_eval_simd.h"  /* the kernel name, printed */

#ifdef HAVE_GSL
#include <gsl/gsl_errno.h>
#include <gsl/gsl_spline.h>
#endif

#define RUNS 5

static double now (void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The thread's CPU time: a machine busy with other work stretches the
** wall clock of a short run, not this. */
static double cpu_now (void) {
  struct timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}


/* Deterministic pseudo-random numbers in [0, 1). */
static double rnd (unsigned long *x) {
  *x = *x * 6364136223846793005UL + 1442695040888963407UL;
  return (double)(*x >> 11) / 9007199254740992.0;
}


static volatile double sink;  /* keeps results alive */

typedef struct data {
  size_t n, m;
  double *x, *y, *p3, *ts;
} data;


/* y(x) on uneven x; a 3-D curve; sorted or random parameters. */
static void make_data (data *D, size_t n, size_t m, int sorted) {
  unsigned long seed = 12345;
  size_t i;
  D->n = n;
  D->m = m;
  D->x = malloc(n * sizeof(double));
  D->y = malloc(n * sizeof(double));
  D->p3 = malloc(3 * n * sizeof(double));
  D->ts = malloc(m * sizeof(double));
  if (!D->x || !D->y || !D->p3 || !D->ts) { fprintf(stderr, "oom\n"); exit(1); }
  for (i = 0; i < n; i++) {
    D->x[i] = (double)i + 0.4 * sin((double)i);
    D->y[i] = sin(0.01 * (double)i) + 0.1 * rnd(&seed);
    D->p3[3 * i] = cos(0.001 * (double)i) * (1.0 + 0.1 * rnd(&seed));
    D->p3[3 * i + 1] = sin(0.001 * (double)i);
    D->p3[3 * i + 2] = 0.001 * (double)i;
  }
  for (i = 0; i < m; i++)
    D->ts[i] = sorted ? D->x[n - 1] * (double)i / (double)(m - 1)
                      : D->x[n - 1] * rnd(&seed);
}


static void free_data (data *D) {
  free(D->x); free(D->y); free(D->p3); free(D->ts);
}


/* ---------------------------------------------------------------- ours */

/* Cold: allocate, fit, free (page faults included: a fresh 64 MB block
** comes from mmap every time). */
static double ours_fit_cold (const data *D, size_t d) {
  spl_fit_opts o = spl_fit_opts_default();
  spl_spline *s;
  double t;
  if (d == 1) { o.param = SPL_PARAM_KNOTS; o.knots = D->x; }
  t = now();
  if (spl_fit(d == 1 ? D->y : D->p3, D->n, d, &o, NULL, NULL, &s, NULL)
      != SPL_OK)
    exit(2);
  sink = spl_tangents_out(s)[D->n / 2];
  spl_free(s);
  return now() - t;
}


/* Warm: refit into the same block, as an engine refitting every frame
** would (placement: no allocation at all). */
static double ours_fit_warm (const data *D, size_t d, void *mem,
                             size_t bytes) {
  spl_fit_opts o = spl_fit_opts_default();
  spl_spline *s;
  double t;
  if (d == 1) { o.param = SPL_PARAM_KNOTS; o.knots = D->x; }
  t = now();
  spl_place(mem, bytes, D->n, d, &s, NULL);
  memcpy(spl_points_buffer(s), d == 1 ? D->y : D->p3,
         D->n * d * sizeof(double));
  if (spl_solve(s, &o, NULL) != SPL_OK) exit(2);
  sink = spl_tangents_out(s)[D->n / 2];
  return now() - t;
}


static spl_spline *ours_spline (const data *D) {
  spl_fit_opts o = spl_fit_opts_default();
  spl_spline *s;
  o.param = SPL_PARAM_KNOTS;
  o.knots = D->x;
  if (spl_fit(D->y, D->n, 1, &o, NULL, NULL, &s, NULL) != SPL_OK) exit(2);
  return s;
}


static double ours_eval (const data *D, const spl_spline *s, double *out) {
  double t = cpu_now();
  if (spl_eval_many(s, D->ts, D->m, 0, out, NULL) != SPL_OK) exit(3);
  t = cpu_now() - t;
  sink = out[D->m / 3];
  return t;
}


/* ---------------------------------------------------------------- GSL */

#ifdef HAVE_GSL
/* GSL has no parametric curve: chord-length knots, then one 1-D spline per
** coordinate (each with its own tridiagonal solve). gs[] are reused when
** warm, allocated and freed here when cold. */
static double gsl_fit (const data *D, size_t d, gsl_spline **gs, double *T,
                       double *c) {
  const size_t n = D->n;
  const int cold = gs[0] == NULL;
  double t = now();
  size_t i, j;
  if (d == 1) {
    if (cold) gs[0] = gsl_spline_alloc(gsl_interp_cspline, n);
    gsl_spline_init(gs[0], D->x, D->y, n);
    sink = gsl_spline_eval_deriv(gs[0], D->x[n / 2], NULL);
  }
  else {
    if (cold) {
      T = malloc(n * sizeof(double));
      c = malloc(n * sizeof(double));
    }
    T[0] = 0.0;
    for (i = 1; i < n; i++) {
      const double *a = D->p3 + 3 * (i - 1), *b = a + 3;
      T[i] = T[i - 1] + sqrt((b[0] - a[0]) * (b[0] - a[0])
                             + (b[1] - a[1]) * (b[1] - a[1])
                             + (b[2] - a[2]) * (b[2] - a[2]));
    }
    for (j = 0; j < 3; j++) {
      if (cold) gs[j] = gsl_spline_alloc(gsl_interp_cspline, n);
      for (i = 0; i < n; i++) c[i] = D->p3[3 * i + j];
      gsl_spline_init(gs[j], T, c, n);
      sink = gsl_spline_eval_deriv(gs[j], T[n / 2], NULL);
    }
  }
  if (cold) {
    for (j = 0; j < d; j++) { gsl_spline_free(gs[j]); gs[j] = NULL; }
    if (d > 1) { free(T); free(c); }
  }
  return now() - t;
}


static double gsl_eval (const data *D, gsl_spline *g, double *out) {
  gsl_interp_accel *acc = gsl_interp_accel_alloc();
  double t = cpu_now();
  size_t i;
  for (i = 0; i < D->m; i++) out[i] = gsl_spline_eval(g, D->ts[i], acc);
  t = cpu_now() - t;
  gsl_interp_accel_free(acc);
  sink = out[D->m / 3];
  return t;
}
#endif


/* ---------------------------------------------------------------- closest */

/* A helix of n points, 100 a turn (radius 1, rising 0.05 a radian), its
** hierarchy, and m queries near it: points of the curve moved by up to
** 0.05 in each coordinate, anywhere along it; or (moving) a point going
** slowly along it, a fifth of a segment per query, 0.03 outside it. */
typedef struct track {
  spl_spline *s;
  double *bvh, *q;
  size_t m;
} track;


static void make_track (track *R, size_t n, size_t m, int moving) {
  double *p = malloc(3 * n * sizeof(double)), t0, t1, h;
  unsigned long seed = 99;
  size_t i, j;
  R->q = malloc(3 * m * sizeof(double));
  if (p == NULL || R->q == NULL) { fprintf(stderr, "oom\n"); exit(1); }
  for (i = 0; i < n; i++) {
    const double a = 2.0 * 3.141592653589793 * (double)i / 100.0;
    p[3 * i] = cos(a);
    p[3 * i + 1] = sin(a);
    p[3 * i + 2] = 0.05 * a;
  }
  if (spl_fit(p, n, 3, NULL, NULL, NULL, &R->s, NULL) != SPL_OK) exit(2);
  free(p);
  R->bvh = malloc(spl_bvh_size(n, 3) * sizeof(double));
  if (R->bvh == NULL || spl_bvh_build(R->s, R->bvh, NULL) != SPL_OK) exit(2);
  R->m = m;
  spl_domain(R->s, &t0, &t1);
  h = (t1 - t0) / (double)(n - 1);
  for (i = 0; i < m; i++) {
    double P[3];
    const double t = moving ? t0 + 0.3 * (t1 - t0) + 0.2 * h * (double)i
                            : t0 + (t1 - t0) * rnd(&seed);
    spl_eval(R->s, t, 0, P, NULL, NULL);
    for (j = 0; j < 3; j++)
      R->q[3 * i + j] = moving ? P[j] * (j < 2 ? 1.03 : 1.0)
                               : P[j] + 0.1 * (rnd(&seed) - 0.5);
  }
}


static void free_track (track *R) {
  spl_free(R->s);
  free(R->bvh);
  free(R->q);
}


/* All m queries; hint: each with the answer before it. */
static double closest_run (const track *R, int hint) {
  spl_near_opts o;
  double t = now(), acc = 0.0, prev = 0.0;
  size_t i;
  memset(&o, 0, sizeof o);
  for (i = 0; i < R->m; i++) {
    double ti, di;
    o.hint = hint && i > 0 ? &prev : NULL;
    if (spl_closest_opts(R->s, R->bvh, R->q + 3 * i, &o, &ti, &di, NULL,
                         NULL) != SPL_OK)
      exit(4);
    prev = ti;
    acc += di;
  }
  t = now() - t;
  sink = acc;
  return t;
}


/* Two query settings timed in turns (so that a busy machine slows both),
** warm: the hierarchies built and each setting run once before. */
static void closest_pair (const char *name, const track *a, int ha,
                          const track *b, int hb) {
  double ta = 1e30, tb = 1e30;
  int r;
  closest_run(a, ha);
  closest_run(b, hb);
  for (r = 0; r < 4 * RUNS; r++) {
    const double x = closest_run(a, ha), y = closest_run(b, hb);
    if (x < ta) ta = x;
    if (y < tb) tb = y;
  }
  ta *= 1e9 / (double)a->m;
  tb *= 1e9 / (double)b->m;
  printf("bench: %s ours_ns=%.2f ref_ns=%.2f ratio=%.3f\n", name, ta, tb,
         ta / tb);
  fflush(stdout);
}


static void closest_benches (void) {
  track small, large, moving;
  make_track(&small, 1000, 20000, 0);
  make_track(&large, 100000, 20000, 0);
  make_track(&moving, 100000, 20000, 1);
  printf("bench: nearest points on helices of 100 points a turn, queries "
         "near the curve, warm (hierarchy built and queried once before)\n");
  closest_pair("closest_1e5_vs_1e3", &large, 0, &small, 0);
  closest_pair("closest_hint", &moving, 1, &moving, 0);
  free_track(&large);
  free_track(&moving);
  {  /* the rest of the sizes the issue names (1e4 to 1e6 points): how
     ** the cost grows as the hierarchy outgrows the caches (1e4: 2 MB,
     ** 1e5: 21 MB, 1e6: 207 MB), one track alive at a time */
    static const size_t sizes[] = { 10000, 1000000 };
    static const char *const names[] = { "closest_1e4_vs_1e3",
                                         "closest_1e6_vs_1e3" };
    size_t z;
    for (z = 0; z < 2; z++) {
      make_track(&large, sizes[z], 20000, 0);
      closest_pair(names[z], &large, 0, &small, 0);
      free_track(&large);
    }
  }
  free_track(&small);
}


/* ---------------------------------------------------------------- scalar */

/* One scalar call per t, as a host calls spl_eval per object per frame: a
** 3-D curve of 1000 points (the whole spline in cache), the t of one run
** sorted (with a cursor) or random (without). Measured in short runs, the
** best of many, so that the figure is the warm cost of a call. */
#define SCALAR_N 1000

static void report (const char *name, double ours, double gsl, size_t per);

#define SCALAR_M 200000
#define SCALAR_RUNS 25

static double ours_scalar (const spl_spline *s, const double *ts, int cursor) {
  spl_cursor cur = SPL_CURSOR_INIT;
  double out[3], acc = 0.0, t = cpu_now();
  size_t i;
  for (i = 0; i < SCALAR_M; i++) {
    spl_eval(s, ts[i], 0, out, cursor ? &cur : NULL, NULL);
    acc += out[0] + out[1] + out[2];
  }
  t = cpu_now() - t;
  sink = acc;
  return t;
}


#ifdef HAVE_GSL
/* GSL's way: one spline per coordinate on the same knots, each with its
** accelerator (the cursor's counterpart). */
static double gsl_scalar (gsl_spline *const *g, gsl_interp_accel *const *acc,
                          const double *ts) {
  double out[3], sum = 0.0, t = cpu_now();
  size_t i;
  int j;
  for (i = 0; i < SCALAR_M; i++) {
    for (j = 0; j < 3; j++) out[j] = gsl_spline_eval(g[j], ts[i], acc[j]);
    sum += out[0] + out[1] + out[2];
  }
  t = cpu_now() - t;
  sink = sum;
  return t;
}
#endif


static void bench_scalar (void) {
  data D;
  spl_spline *s;
  double *sorted = malloc(SCALAR_M * sizeof(double)), *random, t0, t1;
  double ours[2] = {1e30, 1e30}, gsl[2] = {0.0, 0.0};
  unsigned long seed = 777;
  size_t i;
  int w, r;
#ifdef HAVE_GSL
  gsl_spline *g[3];
  gsl_interp_accel *acc[3];
  int j;
#endif
  make_data(&D, SCALAR_N, SCALAR_M, 0);
  random = D.ts;
  if (sorted == NULL
      || spl_fit(D.p3, D.n, 3, NULL, NULL, NULL, &s, NULL) != SPL_OK)
    exit(2);
  spl_domain(s, &t0, &t1);
  for (i = 0; i < SCALAR_M; i++) {
    sorted[i] = t0 + (t1 - t0) * (double)i / (double)(SCALAR_M - 1);
    random[i] = t0 + (t1 - t0) * rnd(&seed);
  }
#ifdef HAVE_GSL
  for (j = 0; j < 3; j++) {
    for (i = 0; i < D.n; i++) D.x[i] = D.p3[3 * i + (size_t)j];
    g[j] = gsl_spline_alloc(gsl_interp_cspline, D.n);
    gsl_spline_init(g[j], spl_knots(s), D.x, D.n);
    acc[j] = gsl_interp_accel_alloc();
  }
  gsl[0] = gsl[1] = 1e30;
#endif
  /* each run times both, one after the other, so that a machine busy with
  ** other work weighs on both alike */
  for (r = 0; r < SCALAR_RUNS; r++)
    for (w = 0; w < 2; w++) {
      const double to = ours_scalar(s, w ? random : sorted, !w);
      if (to < ours[w]) ours[w] = to;
#ifdef HAVE_GSL
      {
        const double tg = gsl_scalar(g, acc, w ? random : sorted);
        if (tg < gsl[w]) gsl[w] = tg;
      }
#endif
    }
#ifdef HAVE_GSL
  for (j = 0; j < 3; j++) {
    gsl_spline_free(g[j]);
    gsl_interp_accel_free(acc[j]);
  }
#endif
  report("eval_scalar_3d", ours[0], gsl[0], SCALAR_M);
  report("eval_scalar_3d_nocursor", ours[1], gsl[1], SCALAR_M);
  spl_free(s);
  free(sorted);
  free_data(&D);
}


/* ------------------------------------------------------- keyframe curves */

#define KEYS_N 1000
#define KEYS_M 200000
#define KEYS_BATCH 1000000

/* KEYS_M scalar evaluations of a curve (keys) or of a spline at ts, each
** with its own cursor, as an animation's per-frame call: CPU seconds. */
static double keys_scalar (const spl_keys *c, const spl_spline *s,
                           const double *ts) {
  spl_keys_cursor kcur = SPL_KEYS_CURSOR_INIT;
  spl_cursor cur = SPL_CURSOR_INIT;
  double out, acc = 0.0, t = cpu_now();
  size_t i;
  for (i = 0; i < KEYS_M; i++) {
    if (c != NULL) spl_keys_eval(c, ts[i], 0, &out, &kcur, NULL);
    else spl_eval(s, ts[i], 0, &out, &cur, NULL);
    acc += out;
  }
  t = cpu_now() - t;
  sink = acc;
  return t;
}


/* Unweighted and weighted keys against spl_eval of the Hermite spline
** with the same times, values and slopes (rule GIVEN), scalar calls at
** times advancing in small steps and at random ones; and a sorted batch
** of KEYS_BATCH times on the weighted curve. */
static void bench_keys (void) {
  double *t = malloc(KEYS_N * sizeof(double)), *v = malloc(KEYS_N * sizeof(double));
  double *w = malloc(KEYS_N * sizeof(double)), *ts = malloc(KEYS_M * sizeof(double));
  double *rs = malloc(KEYS_M * sizeof(double));
  double *bt = malloc(KEYS_BATCH * sizeof(double));
  double *bo = malloc(KEYS_BATCH * sizeof(double));
  unsigned long seed = 4242;
  spl_keys *plain, *weighted;
  spl_keys_def def, got;
  spl_spline *s;
  spl_fit_opts o = spl_fit_opts_default();
  double best[5] = {1e30, 1e30, 1e30, 1e30, 1e30}, batch = 1e30;
  size_t i;
  int r, k;
  if (!t || !v || !w || !ts || !rs || !bt || !bo) { fprintf(stderr, "oom\n"); exit(1); }
  for (i = 0; i < KEYS_N; i++) {
    t[i] = i == 0 ? 0.0 : t[i - 1] + 0.2 + rnd(&seed);
    v[i] = 10.0 * rnd(&seed);
    w[i] = 0.1 + 0.8 * rnd(&seed);
  }
  memset(&def, 0, sizeof def);
  def.n = KEYS_N;
  def.d = 1;
  def.t = t;
  def.v = v;
  if (spl_keys_new(&def, NULL, NULL, &plain, NULL) != SPL_OK) exit(2);
  def.in_weight = def.out_weight = w;
  if (spl_keys_new(&def, NULL, NULL, &weighted, NULL) != SPL_OK) exit(2);
  spl_keys_def_of(plain, &got);
  o.param = SPL_PARAM_KNOTS;
  o.knots = t;
  o.rule = SPL_RULE_GIVEN;
  o.tangents = got.out_slope;
  o.tangents_in = got.in_slope;
  if (spl_fit(v, KEYS_N, 1, &o, NULL, NULL, &s, NULL) != SPL_OK) exit(2);
  for (i = 0; i < KEYS_M; i++) {
    ts[i] = t[KEYS_N - 1] * (double)i / (double)(KEYS_M - 1);
    rs[i] = t[KEYS_N - 1] * rnd(&seed);
  }
  for (i = 0; i < KEYS_BATCH; i++)
    bt[i] = t[KEYS_N - 1] * (double)i / (double)(KEYS_BATCH - 1);
  for (r = 0; r < SCALAR_RUNS; r++) {  /* interleaved, as bench_scalar's */
    const double got_t[5] = {keys_scalar(NULL, s, ts),
                             keys_scalar(plain, NULL, ts),
                             keys_scalar(weighted, NULL, ts),
                             keys_scalar(NULL, s, rs),
                             keys_scalar(plain, NULL, rs)};
    double b = cpu_now();
    spl_keys_eval_many(weighted, bt, KEYS_BATCH, 0, bo, NULL, NULL);
    b = cpu_now() - b;
    if (r < 5 && b < batch) batch = b;
    for (k = 0; k < 5; k++)
      if (got_t[k] < best[k]) best[k] = got_t[k];
  }
  sink = bo[KEYS_BATCH / 2];
  printf("bench: keys_scalar unweighted ours_ns=%.2f spl_eval_ns=%.2f "
         "ratio=%.3f (limit 1.2)\n", 1e9 * best[1] / KEYS_M,
         1e9 * best[0] / KEYS_M, best[1] / best[0]);
  printf("bench: keys_scalar weighted ours_ns=%.2f spl_eval_ns=%.2f "
         "ratio=%.3f (limit 4)\n", 1e9 * best[2] / KEYS_M,
         1e9 * best[0] / KEYS_M, best[2] / best[0]);
  printf("bench: keys_scalar_random unweighted ours_ns=%.2f spl_eval_ns=%.2f "
         "ratio=%.3f\n", 1e9 * best[4] / KEYS_M, 1e9 * best[3] / KEYS_M,
         best[4] / best[3]);
  printf("bench: keys_batch_sorted_1e6_on_1e3_weighted ns_per_t=%.2f "
         "(limit 25)\n", 1e9 * batch / KEYS_BATCH);
  spl_keys_free(plain);
  spl_keys_free(weighted);
  spl_free(s);
  free(t); free(v); free(w); free(ts); free(rs); free(bt); free(bo);
}


/* ---------------------------------------------------------------- runs */

static void report (const char *name, double ours, double gsl, size_t per) {
  const double o = 1e9 * ours / (double)per;
  if (gsl > 0.0) {
    const double g = 1e9 * gsl / (double)per;
    printf("bench: %s ours_ns=%.2f gsl_ns=%.2f ratio=%.3f\n", name, o, g,
           o / g);
  }
  else
    printf("bench: %s ours_ns=%.2f gsl_ns=skipped ratio=skipped\n", name, o);
  fflush(stdout);
}


#define BEST(var, expr) do { int r_; var = 1e30; \
    for (r_ = 0; r_ < RUNS; r_++) { const double t_ = (expr); \
      if (t_ < var) var = t_; } } while (0)


/* ---------------------------------------------------------- smoothing */

/* Smoothing the 1-D data at its knots (lambda given, or chosen by GCV),
** against the interpolating fit of the same data: both allocating through
** the hook (spl_smooth, spl_fit: what spline.smooth and spline.fit do),
** or both into reused memory (spl_smooth_solve, spl_solve). */
static double ours_smooth (const data *D, spl_smooth_mode mode, void *mem,
                           size_t bytes, void *scratch, size_t extra) {
  spl_fit_opts o = spl_fit_opts_default();
  spl_smooth_opts so = spl_smooth_opts_default();
  spl_spline *s;
  double t;
  o.param = SPL_PARAM_KNOTS;
  o.knots = D->x;
  so.mode = mode;
  so.lambda = 100.0;
  t = now();
  if (mem == NULL) {
    if (spl_smooth(D->y, D->n, 1, &o, &so, NULL, NULL, &s, NULL, NULL)
        != SPL_OK)
      exit(4);
  }
  else {
    spl_place(mem, bytes, D->n, 1, &s, NULL);
    memcpy(spl_points_buffer(s), D->y, D->n * sizeof(double));
    if (spl_smooth_solve(s, &o, &so, scratch, extra, NULL, NULL) != SPL_OK)
      exit(4);
  }
  sink = spl_tangents_out(s)[D->n / 2];
  spl_free(s);
  return now() - t;
}


static void report_ref (const char *name, double ours, double ref,
                        size_t per) {
  const double o = 1e9 * ours / (double)per, r = 1e9 * ref / (double)per;
  printf("bench: %s ours_ns=%.2f ref_ns=%.2f ratio=%.3f\n", name, o, r,
         o / r);
  fflush(stdout);
}


/* Smoothing the 1-D data at the knots x with so (allocating). */
static double ours_smooth_with (const data *D, const double *x,
                                const spl_smooth_opts *so) {
  spl_fit_opts o = spl_fit_opts_default();
  spl_spline *s;
  double t;
  o.param = SPL_PARAM_KNOTS;
  o.knots = x;
  t = now();
  if (spl_smooth(D->y, D->n, 1, &o, so, NULL, NULL, &s, NULL, NULL) != SPL_OK)
    exit(4);
  sink = spl_tangents_out(s)[spl_count(s) / 2];
  spl_free(s);
  return now() - t;
}


/* Repeated knots (each knot twice: 1e6 observations at 5e5 knots) by GCV,
** the dof search and CV, each against GCV on the 1e6 distinct knots, the
** two runs alternating (best of RUNS each) so that a change of load on a
** shared machine falls on both. */
static void tie_pair (const char *name, const data *D, const double *x,
                      const spl_smooth_opts *so) {
  const spl_smooth_opts gcv = spl_smooth_opts_default();
  double ours = 1e30, ref = 1e30;
  int r;
  for (r = 0; r < RUNS; r++) {
    ref = fmin(ref, ours_smooth_with(D, D->x, &gcv));
    ours = fmin(ours, ours_smooth_with(D, x, so));
  }
  report_ref(name, ours, ref, D->n);
}

static void bench_ties (const data *D) {
  spl_smooth_opts so = spl_smooth_opts_default();
  double *tied = malloc(D->n * sizeof(double));
  size_t i;
  if (tied == NULL) { fprintf(stderr, "oom\n"); exit(1); }
  for (i = 0; i < D->n; i++) tied[i] = D->x[i - i % 2];
  tie_pair("smooth_1e6_tied_gcv_vs_gcv", D, tied, &so);
  so.mode = SPL_SMOOTH_DOF;
  so.dof = 2000.0;
  tie_pair("smooth_1e6_dof_vs_gcv", D, D->x, &so);
  tie_pair("smooth_1e6_tied_dof_vs_gcv", D, tied, &so);
  so.mode = SPL_SMOOTH_CV;
  tie_pair("smooth_1e6_cv_vs_gcv", D, D->x, &so);
  free(tied);
}


static void bench_smoothing (void) {
  data D;
  spl_fit_opts o = spl_fit_opts_default();
  size_t bytes, extra;
  void *mem, *scratch;
  double ours, ref;
  make_data(&D, 1000000, 2, 1);
  o.param = SPL_PARAM_KNOTS;
  o.knots = D.x;
  bytes = spl_size(D.n, 1);
  extra = spl_smooth_scratch_size(D.n, 1, &o);
  mem = malloc(bytes);
  scratch = malloc(extra + 1);
  if (mem == NULL || scratch == NULL) { fprintf(stderr, "oom\n"); exit(1); }
  BEST(ref, ours_fit_cold(&D, 1));
  BEST(ours, ours_smooth(&D, SPL_SMOOTH_LAMBDA, NULL, 0, NULL, 0));
  report_ref("smooth_1e6_lambda", ours, ref, D.n);
  BEST(ours, ours_smooth(&D, SPL_SMOOTH_GCV, NULL, 0, NULL, 0));
  report_ref("smooth_1e6_gcv", ours, ref, D.n);
  BEST(ref, ours_fit_warm(&D, 1, mem, bytes));
  BEST(ours, ours_smooth(&D, SPL_SMOOTH_LAMBDA, mem, bytes, scratch, extra));
  report_ref("smooth_1e6_lambda_warm", ours, ref, D.n);
  BEST(ours, ours_smooth(&D, SPL_SMOOTH_GCV, mem, bytes, scratch, extra));
  report_ref("smooth_1e6_gcv_warm", ours, ref, D.n);
  bench_ties(&D);
  printf("bench: smoothing memory: the block and %.1f bytes per point of "
         "scratch (d = 1, open)\n", (double)extra / (double)D.n);
  free(mem);
  free(scratch);
  free_data(&D);
}

/* ---------------------------------------------------------- rotations */

typedef struct rot_data {
  size_t n, m;
  double *t, *q, *p3, *ts;
} rot_data;

/* n keys a random walk of turns up to 0.6 rad at uneven times, and a 3-D
** path through as many points (the reference); m random times. */
static void make_rot_data (rot_data *R, size_t n, size_t m) {
  unsigned long seed = 2626;
  size_t k, i;
  R->n = n;
  R->m = m;
  R->t = malloc(n * sizeof(double));
  R->q = malloc(4 * n * sizeof(double));
  R->p3 = malloc(3 * n * sizeof(double));
  R->ts = malloc(m * sizeof(double));
  if (!R->t || !R->q || !R->p3 || !R->ts) { fprintf(stderr, "oom\n"); exit(1); }
  for (k = 0; k < n; k++) {
    double v[3], e[4];
    R->t[k] = k == 0 ? 0.0 : R->t[k - 1] + 0.5 + rnd(&seed);
    for (i = 0; i < 3; i++) {
      v[i] = 0.7 * (rnd(&seed) - 0.5);
      R->p3[3 * k + i] = (double)k + v[i];
    }
    spl_quat_from_rotvec(v, e);
    if (k == 0) memcpy(R->q, e, sizeof e);
    else spl_quat_mul(R->q + 4 * k - 4, e, R->q + 4 * k);
  }
  for (i = 0; i < m; i++) R->ts[i] = R->t[n - 1] * rnd(&seed);
}

static void free_rot_data (rot_data *R) {
  free(R->t); free(R->q); free(R->p3); free(R->ts);
}

static double rot_fit (const rot_data *R, spl_rot_method method, void *mem,
                       size_t bytes, void *scratch, size_t extra,
                       spl_rot **out) {
  spl_rot_opts o = spl_rot_opts_default();
  spl_status st;
  double t;
  o.method = method;
  t = cpu_now();
  if (spl_rot_fit(R->t, R->q, R->n, &o, mem, bytes, scratch, extra, out, &st)
      != SPL_OK) {
    fprintf(stderr, "rotation fit: %s\n", st.message);
    exit(5);
  }
  return cpu_now() - t;
}

/* what: 0 the rotation, 1 with rate and acceleration too */
static double rot_eval (const rot_data *R, const spl_rot *r, int what) {
  double q[4], w[3], a[3], acc = 0.0, t = cpu_now();
  size_t i;
  for (i = 0; i < R->m; i++) {
    spl_rot_eval(r, R->ts[i], q, what ? w : NULL, what ? a : NULL, NULL);
    acc += q[0];
  }
  sink = acc;
  return cpu_now() - t;
}

static double point_eval (const rot_data *R, const spl_spline *s) {
  double p[3], acc = 0.0, t = cpu_now();
  size_t i;
  for (i = 0; i < R->m; i++) {
    spl_eval(s, R->ts[i], 0, p, NULL, NULL);
    acc += p[0];
  }
  sink = acc;
  return cpu_now() - t;
}

/* Rotation splines against the position spline of as many points (the
** same t): fitting 1e5 keys (the issue asks <= 2 us a key) and
** evaluating one rotation of 1e3 keys (<= 60 ns in C). In the thread's
** CPU time, as bench_scalar: on a shared machine the wall clock of these
** runs stretches with the others' work. */
static void bench_rotations (void) {
  static const size_t sizes[2] = { 100000, 1000 };
  size_t z;
  for (z = 0; z < 2; z++) {
    rot_data R;
    spl_fit_opts fo = spl_fit_opts_default();
    spl_rot_opts ro = spl_rot_opts_default();
    const size_t bytes = spl_rot_size(sizes[z]);
    const size_t extra = spl_rot_scratch_size(sizes[z], &ro);
    void *mem = malloc(bytes), *scratch = malloc(extra);
    spl_spline *s;
    spl_rot *r;
    double ours, ref;
    if (mem == NULL || scratch == NULL) { fprintf(stderr, "oom\n"); exit(1); }
    make_rot_data(&R, sizes[z], 1000000);
    fo.param = SPL_PARAM_KNOTS;
    fo.knots = R.t;
    if (spl_fit(R.p3, R.n, 3, &fo, NULL, NULL, &s, NULL) != SPL_OK) exit(5);
    if (z == 0) {  /* both into reused memory */
      data P;
      const size_t pbytes = spl_size(R.n, 3);
      void *pmem = malloc(pbytes);
      if (pmem == NULL) { fprintf(stderr, "oom\n"); exit(1); }
      memset(&P, 0, sizeof P);
      P.n = R.n;
      P.p3 = R.p3;
      BEST(ours, rot_fit(&R, SPL_ROT_C2, mem, bytes, scratch, extra, &r));
      BEST(ref, ours_fit_warm(&P, 3, pmem, pbytes));
      free(pmem);
      report_ref("rot_c2_fit_1e5", ours, ref, R.n);
      printf("bench: rot_c2_fit_1e5 %.0f ns a key (issue: <= 2000), %zu "
             "iterations of the rates, %.1f bytes a key of block and %.1f "
             "of scratch\n", 1e9 * ours / (double)R.n, spl_rot_iterations(r),
             (double)bytes / (double)R.n, (double)extra / (double)R.n);
    } else {
      rot_fit(&R, SPL_ROT_C2, mem, bytes, scratch, extra, &r);
      BEST(ref, point_eval(&R, s));
      BEST(ours, rot_eval(&R, r, 0));
      report_ref("rot_c2_eval_1e3", ours, ref, R.m);
      printf("bench: rot_c2_eval_1e3 %.1f ns a rotation (issue: <= 60)\n",
             1e9 * ours / (double)R.m);
      BEST(ours, rot_eval(&R, r, 1));
      report_ref("rot_c2_eval_rate_accel_1e3", ours, ref, R.m);
      rot_fit(&R, SPL_ROT_SQUAD, mem, bytes, scratch, extra, &r);
      BEST(ours, rot_eval(&R, r, 0));
      report_ref("rot_squad_eval_1e3", ours, ref, R.m);
      rot_fit(&R, SPL_ROT_SLERP, mem, bytes, scratch, extra, &r);
      BEST(ours, rot_eval(&R, r, 0));
      report_ref("rot_slerp_eval_1e3", ours, ref, R.m);
    }
    spl_free(s);
    free(mem);
    free(scratch);
    free_rot_data(&R);
  }
}


/* -------------------------------------------------------------- sweeps */

/* A 16-sided tube (17 profile points: the seam) along a 1e4-point helix,
** into an interleaved float buffer of position, normal and uv, the size
** call included: the cost per vertex, in CPU time (as the scalar lines:
** the machine's other work stretches wall time, not this). */
static double ours_sweep (const spl_spline *s, const double *cum,
                          const double *profile, float *buf, size_t cap,
                          double *rings, size_t *vertices) {
  spl_sweep_sizes z;
  spl_mesh out;
  double t = cpu_now();
  if (spl_sweep_size(s, cum, profile, 17, 1e-3, NULL, &z, NULL) != SPL_OK
      || z.vertices > cap)
    exit(5);
  memset(&out, 0, sizeof out);
  out.floats = buf;
  out.stride = 8;
  out.position_at = 0;
  out.normal_at = 3;
  out.uv_at = 6;
  out.ring_t = rings;
  out.ring_l = rings + z.rings;
  out.indices = (unsigned int *)(buf + 8 * z.vertices);
  if (spl_sweep(s, cum, profile, 17, 1e-3, NULL, &z, &out, NULL) != SPL_OK)
    exit(5);
  t = cpu_now() - t;
  sink = buf[8 * (z.vertices / 2)];
  *vertices = z.vertices;
  return t;
}


static void bench_sweep (void) {
  const size_t n = 10000;
  double *p = malloc(3 * n * sizeof(double)), *cum = malloc(n * sizeof(double));
  double profile[34], ours, *rings;
  size_t i, vertices, cap;
  spl_sweep_sizes z;
  spl_spline *s;
  float *buf;
  if (p == NULL || cum == NULL) { fprintf(stderr, "oom\n"); exit(1); }
  for (i = 0; i < n; i++) {
    const double a = 2.0 * 3.141592653589793 * (double)i / 100.0;
    p[3 * i] = cos(a);
    p[3 * i + 1] = sin(a);
    p[3 * i + 2] = 0.05 * a;
  }
  for (i = 0; i <= 16; i++) {
    const double a = 2.0 * 3.141592653589793 * (double)(i % 16) / 16.0;
    profile[2 * i] = 0.02 * cos(a);
    profile[2 * i + 1] = 0.02 * sin(a);
  }
  if (spl_fit(p, n, 3, NULL, NULL, NULL, &s, NULL) != SPL_OK
      || spl_length_table(s, cum, NULL) != SPL_OK
      || spl_sweep_size(s, cum, profile, 17, 1e-3, NULL, &z, NULL) != SPL_OK)
    exit(5);
  cap = z.vertices;
  buf = malloc((8 * cap + 3 * z.triangles) * sizeof(float));
  rings = malloc(2 * z.rings * sizeof(double));
  if (buf == NULL || rings == NULL) { fprintf(stderr, "oom\n"); exit(1); }
  BEST(ours, ours_sweep(s, cum, profile, buf, cap, rings, &vertices));
  printf("bench: sweep_tube16_1e4 ns_per_vertex=%.2f (vertices=%zu rings=%zu "
         "triangles=%zu, floats with normals and uvs, the size call "
         "included; target <= 40)\n", 1e9 * ours / (double)vertices,
         vertices, z.rings, z.triangles);
  fflush(stdout);
  free(buf);
  free(rings);
  free(cum);
  free(p);
  spl_free(s);
}


/* ---------------------------------------------------------- batches */

/* The 3-D batch: spl_eval_many on the 3-D spline at sorted t. */
static double ours_eval3 (const data *D, const spl_spline *s, double *out) {
  double t = cpu_now();
  if (spl_eval_many(s, D->ts, D->m, 0, out, NULL) != SPL_OK) exit(3);
  t = cpu_now() - t;
  sink = out[D->m];
  return t;
}


#ifdef HAVE_GSL
/* The same with three GSL splines, one per coordinate, on our knots. */
static double gsl_eval3 (const data *D, gsl_spline *const *g, double *out) {
  gsl_interp_accel *acc[3];
  double t;
  size_t i, j;
  for (j = 0; j < 3; j++) acc[j] = gsl_interp_accel_alloc();
  t = cpu_now();
  for (i = 0; i < D->m; i++)
    for (j = 0; j < 3; j++)
      out[3 * i + j] = gsl_spline_eval(g[j], D->ts[i], acc[j]);
  t = cpu_now() - t;
  for (j = 0; j < 3; j++) gsl_interp_accel_free(acc[j]);
  sink = out[D->m];
  return t;
}
#endif


/* Batch evaluation, warm: the output buffer is written once before the
** best of RUNS is taken, so no figure includes its page faults (both
** sides write the same buffer); CPU time, as the scalar lines. 1e7 sorted t write 80 MB and read 80 MB:
** that line runs at memory speed. */
static void bench_eval (void) {
  data D;
  double ours, gsl = 0.0, *out;
  spl_spline *s;
  size_t j;
#ifdef HAVE_GSL
  gsl_spline *g, *g3[3];
#endif
  spl_fit_opts o = spl_fit_opts_default();
  printf("bench: batches warm (output written before timing), kernel %s\n",
         spl__path_name(spl__path_best()));
  make_data(&D, 100000, 10000000, 1);
  out = malloc(3 * D.m * sizeof(double));
  if (out == NULL) { fprintf(stderr, "oom\n"); exit(1); }
  memset(out, 0, 3 * D.m * sizeof(double));
  s = ours_spline(&D);
  BEST(ours, ours_eval(&D, s, out));
#ifdef HAVE_GSL
  g = gsl_spline_alloc(gsl_interp_cspline, D.n);
  gsl_spline_init(g, D.x, D.y, D.n);
  BEST(gsl, gsl_eval(&D, g, out));
#endif
  report("eval_sorted_1e7", ours, gsl, D.m);
  free_data(&D);

  make_data(&D, 100000, 1000000, 0);
  BEST(ours, ours_eval(&D, s, out));
#ifdef HAVE_GSL
  BEST(gsl, gsl_eval(&D, g, out));
  gsl_spline_free(g);
#endif
  report("eval_random_1e6", ours, gsl, D.m);
  spl_free(s);
  free_data(&D);

  make_data(&D, 100000, 1000000, 1);  /* 3-D, sorted over its domain */
  if (spl_fit(D.p3, D.n, 3, &o, NULL, NULL, &s, NULL) != SPL_OK) exit(2);
  for (j = 0; j < D.m; j++)
    D.ts[j] = spl_knots(s)[D.n - 1] * (double)j / (double)(D.m - 1);
  BEST(ours, ours_eval3(&D, s, out));
#ifdef HAVE_GSL
  for (j = 0; j < 3; j++) {
    size_t i;
    for (i = 0; i < D.n; i++) D.y[i] = D.p3[3 * i + j];
    g3[j] = gsl_spline_alloc(gsl_interp_cspline, D.n);
    gsl_spline_init(g3[j], spl_knots(s), D.y, D.n);
  }
  BEST(gsl, gsl_eval3(&D, g3, out));
  for (j = 0; j < 3; j++) gsl_spline_free(g3[j]);
#endif
  report("eval3d_sorted_1e6", ours, gsl, D.m);
  spl_free(s);
  free(out);
  free_data(&D);
}


int main (int argc, char **argv) {
  data D;
  double ours, gsl = 0.0;
#ifdef HAVE_GSL
  gsl_set_error_handler_off();
#endif
  if (argc > 1 && strcmp(argv[1], "closest") == 0) {  /* those alone */
    closest_benches();
    return 0;
  }
  if (argc > 1 && strcmp(argv[1], "smooth") == 0) {
    bench_smoothing();
    return 0;
  }
  if (argc > 1 && strcmp(argv[1], "rot") == 0) {
    bench_rotations();
    return 0;
  }
  if (argc > 1 && strcmp(argv[1], "sweep") == 0) {
    bench_sweep();
    return 0;
  }
  if (argc > 1 && strcmp(argv[1], "keys") == 0) {
    bench_keys();
    return 0;
  }
  if (argc > 1 && strcmp(argv[1], "eval") == 0) {
    bench_eval();
    return 0;
  }
#ifndef HAVE_GSL
  printf("bench: GSL not found (install libgsl-dev): GSL columns skipped\n");
#endif

  bench_scalar();
  bench_keys();

  make_data(&D, 1000000, 2, 1);
  {
    const size_t d_of[2] = {1, 3};
    const char *const warm_name[2] = {"fit1d_1e6", "fit3d_1e6"};
    const char *const cold_name[2] = {"fit1d_1e6_cold", "fit3d_1e6_cold"};
    int w;
    for (w = 0; w < 2; w++) {
      const size_t d = d_of[w], bytes = spl_size(D.n, d);
      void *mem = malloc(bytes);
#ifdef HAVE_GSL
      gsl_spline *gs[3] = {NULL, NULL, NULL};
      double *T = malloc(D.n * sizeof(double)), *c = malloc(D.n * sizeof(double));
      size_t j;
#endif
      if (mem == NULL) { fprintf(stderr, "oom\n"); return 1; }
      BEST(ours, ours_fit_warm(&D, d, mem, bytes));
#ifdef HAVE_GSL
      for (j = 0; j < d; j++) gs[j] = gsl_spline_alloc(gsl_interp_cspline, D.n);
      BEST(gsl, gsl_fit(&D, d, gs, T, c));
      for (j = 0; j < d; j++) gsl_spline_free(gs[j]);
      free(T);
      free(c);
#endif
      report(warm_name[w], ours, gsl, D.n);
      free(mem);
      BEST(ours, ours_fit_cold(&D, d));
#ifdef HAVE_GSL
      {
        gsl_spline *none[3] = {NULL, NULL, NULL};
        BEST(gsl, gsl_fit(&D, d, none, NULL, NULL));
      }
#endif
      report(cold_name[w], ours, gsl, D.n);
    }
    printf("bench: fit memory: the block, %.1f bytes per point for d = 1 "
           "and %.1f for d = 3; no other allocation\n",
           (double)spl_size(D.n, 1) / (double)D.n,
           (double)spl_size(D.n, 3) / (double)D.n);
  }
  free_data(&D);

  bench_eval();
  closest_benches();
  bench_smoothing();
  bench_rotations();
  bench_sweep();
  return 0;
}
