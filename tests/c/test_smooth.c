/*
** test_smooth.c -- smoothing splines: equal to SciPy's
** make_smoothing_spline at the same lambda (and to the exact values),
** GCV no worse than SciPy's choice, the limits lambda -> 0 (the
** interpolating spline) and lambda -> infinity (the weighted least-squares
** line, periodic: the weighted mean), the residual target, closed curves
** and rotating their start, vector data as per-coordinate smoothing, points
** of weight 0, exactness under powers of two down to the subnormals,
** memory, and every bad input. References from
** tests/tools/scipy_smoothing.py.
*/
#include <float.h>
#include <stdlib.h>

#include "smooth_helpers.h"
#include "scipy_smooth.h"


#define assert_rel(a, b, tol) assert_near((a) / (b), 1.0, (tol) / 2.0)


/* The reference case called name. */
static const smooth_case *find_case (const char *name) {
  size_t i;
  for (i = 0; i < SMOOTH_CASES; i++)
    if (strcmp(smooth_cases[i].name, name) == 0) return &smooth_cases[i];
  for (i = 0; i < PERIODIC_CASES; i++)
    if (strcmp(periodic_cases[i].name, name) == 0) return &periodic_cases[i];
  fail_msg("no case %s", name);
  return NULL;
}


static spl_fit_opts knots_opts (const double *x, int periodic) {
  spl_fit_opts o = spl_fit_opts_default();
  o.param = SPL_PARAM_KNOTS;
  o.knots = x;
  if (periodic) o.first.kind = o.last.kind = SPL_END_PERIODIC;
  return o;
}


static spl_smooth_opts lambda_opts (double lambda, const double *w) {
  spl_smooth_opts so = spl_smooth_opts_default();
  so.mode = SPL_SMOOTH_LAMBDA;
  so.lambda = lambda;
  so.weights = w;
  return so;
}


static void check_case (const smooth_case *c, int periodic) {
  const spl_fit_opts o = knots_opts(c->x, periodic);
  const spl_smooth_opts so = lambda_opts(c->lambda, c->w);
  spl_smooth_info info;
  spl_spline *s = smooth_ok(c->y, c->n, 1, &o, &so, &info);
  double v;
  size_t i;
  print_message("  case %s\n", c->name);
  for (i = 0; i < c->m; i++) {  /* SciPy's values and slopes */
    assert_near(*eval_ok(s, c->ts[i], 0, &v), c->value[i], 1e-9 * c->scale);
    assert_near(*eval_ok(s, c->ts[i], 1, &v), c->deriv[i], 1e-9 * c->scale);
  }
  for (i = 0; i < c->n; i++) {  /* the exact values, at the knots */
    assert_near(spl_points(s)[i], c->exact[i], 1e-12 * c->scale);
    assert_true(spl_knots(s)[i] == c->x[i]);
  }
  assert_true(info.lambda == c->lambda);
  assert_true(info.dof > (periodic ? 1.0 : 2.0) && info.dof < (double)c->n);
  spl_free(s);
}


static void equals_scipy_at_the_same_lambda (void **state) {
  size_t i;
  (void)state;
  for (i = 0; i < SMOOTH_CASES; i++) check_case(&smooth_cases[i], 0);
}


static void closed_curves_equal_the_exact_values (void **state) {
  size_t i;
  (void)state;
  for (i = 0; i < PERIODIC_CASES; i++) check_case(&periodic_cases[i], 1);
}


/* Our GCV at SciPy's lambda is SciPy's; at our choice it is no larger. */
static void gcv_no_worse_than_scipy (void **state) {
  size_t i;
  (void)state;
  for (i = 0; i < GCV_CASES; i++) {
    const gcv_case *c = &gcv_cases[i];
    const spl_fit_opts o = knots_opts(c->x, 0);
    spl_smooth_opts so = lambda_opts(c->lambda, c->w);
    spl_smooth_info at, ours;
    print_message("  case %s\n", c->name);
    spl_free(smooth_ok(c->y, c->n, 1, &o, &so, &at));
    assert_rel(at.gcv, c->gcv, 1e-9);
    so.mode = SPL_SMOOTH_GCV;
    spl_free(smooth_ok(c->y, c->n, 1, &o, &so, &ours));
    print_message("    scipy lambda %g gcv %.15g, ours lambda %g gcv %.15g\n",
                  c->lambda, c->gcv, ours.lambda, ours.gcv);
    assert_true(ours.gcv <= c->gcv * (1.0 + 1e-9));
    if (ours.lambda == HUGE_VAL) continue;  /* the line: a limit */
    /* and it is a minimum: GCV at 1.5 ours and ours / 1.5 is not lower */
    so.mode = SPL_SMOOTH_LAMBDA;
    so.lambda = ours.lambda * 1.5;
    spl_free(smooth_ok(c->y, c->n, 1, &o, &so, &at));
    assert_true(at.gcv >= ours.gcv * (1.0 - 1e-12));
    so.lambda = ours.lambda / 1.5;
    spl_free(smooth_ok(c->y, c->n, 1, &o, &so, &at));
    assert_true(at.gcv >= ours.gcv * (1.0 - 1e-12));
  }
}


/* Bit for bit: points, knots and tangents of two splines. */
static void same_spline (const spl_spline *a, const spl_spline *b) {
  const size_t n = spl_count(a), d = spl_dim(a);
  assert_int_equal(spl_count(b), n);
  assert_memory_equal(spl_knots(a), spl_knots(b), n * sizeof(double));
  assert_memory_equal(spl_points(a), spl_points(b), n * d * sizeof(double));
  assert_memory_equal(spl_tangents_out(a), spl_tangents_out(b),
                      n * d * sizeof(double));
}


static void lambda_zero_interpolates (void **state) {
  const smooth_case *c = find_case("cubic40_0");
  const spl_fit_opts o = knots_opts(c->x, 0);
  const spl_smooth_opts so = lambda_opts(0.0, c->w);
  spl_smooth_info info;
  spl_spline *s = smooth_ok(c->y, c->n, 1, &o, &so, &info);
  spl_spline *f = fit_ok(c->y, c->n, 1, &o);
  const smooth_case *r = find_case("ring9_0");
  const spl_fit_opts po = knots_opts(r->x, 1);
  const spl_smooth_opts pso = lambda_opts(0.0, r->w);
  spl_smooth_opts tiny = lambda_opts(1e-20, NULL);
  double v, u;
  size_t i;
  (void)state;
  same_spline(s, f);  /* the natural interpolating spline, bit for bit */
  assert_near(info.dof, (double)c->n, 0.0);
  assert_true(info.residual == 0.0);
  assert_true(isnan(info.gcv));  /* 0 / 0 */
  spl_free(s);
  s = smooth_ok(c->y, c->n, 1, &o, &tiny, &info);  /* and its limit */
  for (i = 0; i < c->m; i++)
    assert_near(*eval_ok(s, c->ts[i], 0, &v), *eval_ok(f, c->ts[i], 0, &u),
                1e-8 * c->scale);
  assert_true(info.dof > (double)c->n - 1e-3);
  spl_free(s);
  spl_free(f);
  s = smooth_ok(r->y, r->n, 1, &po, &pso, &info);  /* periodic: periodic */
  f = fit_ok(r->y, r->n, 1, &po);
  same_spline(s, f);
  assert_int_equal(spl_end_of(s, 0), SPL_END_PERIODIC);
  spl_free(s);
  spl_free(f);
}


/* The weighted least-squares line through (x_i, y_i), per coordinate. */
static void line_fit (const double *x, const double *y, const double *w,
                      size_t n, size_t d, size_t j, double *a, double *b) {
  double sw = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  size_t i;
  for (i = 0; i < n; i++) {
    const double wi = w ? w[i] : 1.0, yi = y[i * d + j];
    sw += wi;
    sx += wi * x[i];
    sy += wi * yi;
  }
  for (i = 0; i < n; i++) {
    const double wi = w ? w[i] : 1.0, u = x[i] - sx / sw;
    sxx += wi * u * u;
    sxy += wi * u * (y[i * d + j] - sy / sw);
  }
  *b = sxy / sxx;
  *a = sy / sw - *b * sx / sw;
}


static void lambda_infinity_is_the_line (void **state) {
  const smooth_case *c = find_case("cos30w_0");  /* weighted */
  const spl_fit_opts o = knots_opts(c->x, 0);
  const double big[3] = {1e8, 1e30, 1e300};
  spl_smooth_info info;
  spl_spline *s;
  double a, b, v;
  size_t i, k;
  (void)state;
  line_fit(c->x, c->y, c->w, c->n, 1, 0, &a, &b);
  for (k = 0; k < 3; k++) {
    const spl_smooth_opts so = lambda_opts(big[k], c->w);
    s = smooth_ok(c->y, c->n, 1, &o, &so, &info);
    for (i = 0; i < c->m; i++)
      assert_near(*eval_ok(s, c->ts[i], 0, &v), a + b * c->ts[i],
                  (k == 0 ? 1e-5 : 1e-13) * c->scale);
    assert_near(info.dof, 2.0, k == 0 ? 1e-5 : 1e-13);
    spl_free(s);
  }
  {  /* closed: the weighted mean */
    const smooth_case *r = find_case("ring25_0");
    const spl_fit_opts po = knots_opts(r->x, 1);
    const spl_smooth_opts so = lambda_opts(1e30, r->w);
    double sw = 0.0, swy = 0.0;
    for (i = 0; i + 1 < r->n; i++) {
      sw += r->w[i];
      swy += r->w[i] * r->y[i];
    }
    s = smooth_ok(r->y, r->n, 1, &po, &so, &info);
    for (i = 0; i < r->m; i++)
      assert_near(*eval_ok(s, r->ts[i], 0, &v), swy / sw, 1e-13 * r->scale);
    assert_near(info.dof, 1.0, 1e-13);
    spl_free(s);
  }
}


static void residual_target_is_met (void **state) {
  const smooth_case *c = find_case("cubic40_0");
  const spl_fit_opts o = knots_opts(c->x, 0);
  spl_smooth_opts so = lambda_opts(0.05, NULL);
  spl_smooth_info at, met;
  spl_status st;
  spl_spline *s;
  double a, b, line = 0.0;
  size_t i;
  (void)state;
  spl_free(smooth_ok(c->y, c->n, 1, &o, &so, &at));
  so.mode = SPL_SMOOTH_RESIDUAL;
  so.residual = at.residual;
  s = smooth_ok(c->y, c->n, 1, &o, &so, &met);
  assert_near(met.residual, at.residual, 1e-9);
  assert_near(met.lambda, 0.05, 1e-6);
  spl_free(s);
  so.residual = 0.5 * at.residual;  /* and its own residual is that */
  spl_free(smooth_ok(c->y, c->n, 1, &o, &so, &met));
  assert_true(fabs(met.residual / so.residual - 1.0) <= 1e-9);
  so.residual = 0.0;  /* 0: interpolation */
  spl_free(smooth_ok(c->y, c->n, 1, &o, &so, &met));
  assert_true(met.lambda == 0.0 && met.residual == 0.0);
  line_fit(c->x, c->y, NULL, c->n, 1, 0, &a, &b);
  for (i = 0; i < c->n; i++)
    line += (c->y[i] - a - b * c->x[i]) * (c->y[i] - a - b * c->x[i]);
  so.residual = line;  /* the most: the line itself */
  spl_free(smooth_ok(c->y, c->n, 1, &o, &so, &met));
  assert_true(met.lambda == HUGE_VAL);
  assert_near(met.residual, line, 1e-12);
  so.residual = line * 1.001;  /* above: an error */
  assert_fails(spl_smooth(c->y, c->n, 1, &o, &so, NULL, NULL, &s, NULL, &st),
               st, SPL_EARG, "that of the weighted straight line");
  assert_int_equal(st.field, SPL_FIELD_RESIDUAL);
}


/* Rotating the start of a closed curve rotates the smoothed points and
** shifts the parameter; under GCV and under a given lambda. */
static void closed_curve_rotation (void **state) {
  enum { M = 40, K = 7 };
  double P[(M + 1) * 2], Q[(M + 1) * 2], w[M + 1], wq[M + 1];
  double v[2], u[2];
  spl_fit_opts o = spl_fit_opts_default();
  spl_smooth_opts so = spl_smooth_opts_default();
  spl_smooth_info ia, ib;
  spl_spline *a, *b;
  unsigned long seed = 7;
  size_t i, j, mode;
  (void)state;
  for (i = 0; i < M; i++) {
    const double t = 2.0 * 3.141592653589793 * (double)i / M;
    seed = seed * 6364136223846793005UL + 1442695040888963407UL;
    P[2 * i] = 3.0 * cos(t) + 0.4 * ((double)(seed >> 40) / 16777216.0 - 0.5);
    seed = seed * 6364136223846793005UL + 1442695040888963407UL;
    P[2 * i + 1] = 2.0 * sin(t) + 0.4 * ((double)(seed >> 40) / 16777216.0
                                         - 0.5);
    w[i] = 1.0 + 0.5 * sin(3.0 * t);
  }
  P[2 * M] = P[0];
  P[2 * M + 1] = P[1];
  w[M] = w[0];
  for (i = 0; i <= M; i++) {
    const size_t from = (i + K) % M;
    Q[2 * i] = P[2 * from];
    Q[2 * i + 1] = P[2 * from + 1];
    wq[i] = w[from];
  }
  o.first.kind = o.last.kind = SPL_END_PERIODIC;  /* chord lengths */
  for (mode = 0; mode < 2; mode++) {
    so.mode = mode ? SPL_SMOOTH_LAMBDA : SPL_SMOOTH_GCV;
    so.lambda = 0.3;
    so.weights = w;
    a = smooth_ok(P, M + 1, 2, &o, &so, &ia);
    so.weights = wq;
    b = smooth_ok(Q, M + 1, 2, &o, &so, &ib);
    print_message("  lambda %.17g %.17g gcv %.17g %.17g dof %g\n", ia.lambda,
                  ib.lambda, ia.gcv, ib.gcv, ia.dof);
    if (mode == 0) {  /* GCV: the same minimum, to Brent's tolerance */
      assert_rel(ib.lambda, ia.lambda, 1e-3);
      assert_rel(ib.gcv, ia.gcv, 1e-9);
      spl_free(a);
      spl_free(b);
      continue;
    }
    assert_rel(ib.gcv, ia.gcv, 1e-12);
    assert_rel(ib.dof, ia.dof, 1e-12);
    assert_rel(ib.residual, ia.residual, 1e-12);
    for (i = 0; i <= M; i++) {
      const size_t from = (i + K) % M;
      const double shift = spl_knots(a)[K];
      for (j = 0; j < 2; j++) {
        assert_near(spl_points(b)[2 * i + j], spl_points(a)[2 * from + j],
                    1e-12);
        assert_near(spl_tangents_out(b)[2 * i + j],
                    spl_tangents_out(a)[2 * from + j], 1e-11);
      }
      /* between the knots too: b(t) = a(t + shift) */
      eval_ok(b, spl_knots(b)[i] + 0.3, 0, v);
      eval_ok(a, spl_knots(b)[i] + 0.3 + shift, 0, u);
      assert_near(v[0], u[0], 1e-11);
      assert_near(v[1], u[1], 1e-11);
    }
    spl_free(a);
    spl_free(b);
  }
}


/* Vector data: each coordinate as if smoothed alone, with the same lambda
** and knots. */
static void vector_is_per_coordinate (void **state) {
  enum { N = 40, D = 3 };
  const smooth_case *c = find_case("cubic40_0");
  double P[N * D], y[N];
  const spl_fit_opts o = knots_opts(c->x, 0);
  const spl_smooth_opts so = lambda_opts(0.2, NULL);
  spl_smooth_info iv, ic;
  spl_spline *s, *t;
  size_t i, j;
  (void)state;
  for (i = 0; i < N; i++) {
    P[i * D] = c->y[i];
    P[i * D + 1] = 1000.0 + 3.0 * c->y[(i * 7) % N];
    P[i * D + 2] = 1e-6 * cos((double)i);
  }
  s = smooth_ok(P, N, D, &o, &so, &iv);
  for (j = 0; j < D; j++) {
    for (i = 0; i < N; i++) y[i] = P[i * D + j];
    t = smooth_ok(y, N, 1, &o, &so, &ic);
    for (i = 0; i < N; i++) {
      const double scale = j == 1 ? 1000.0 : j == 2 ? 1e-6 : 1.0;
      assert_near(spl_points(s)[i * D + j], spl_points(t)[i], 1e-13 * scale);
      assert_near(spl_tangents_out(s)[i * D + j], spl_tangents_out(t)[i],
                  1e-12 * scale);
    }
    assert_near(iv.dof, ic.dof, 1e-13);
    spl_free(t);
  }
  spl_free(s);
}


/* Points of weight 0 are knots only: the spline of the others, natural
** (straight) beyond them at the ends. */
static void zero_weights_are_knots_only (void **state) {
  const smooth_case *c = find_case("sin12_0");
  double w[12], x[10], y[10], v, u;
  spl_fit_opts o = knots_opts(c->x, 0);
  spl_smooth_opts so = lambda_opts(0.1, w);
  spl_smooth_info info, sub;
  spl_spline *s, *r;
  size_t i, k = 0;
  (void)state;
  for (i = 0; i < 12; i++) {
    w[i] = (i == 4 || i == 11) ? 0.0 : 1.0;
    if (w[i] > 0.0) { x[k] = c->x[i]; y[k] = c->y[i]; k++; }
  }
  s = smooth_ok(c->y, 12, 1, &o, &so, &info);
  o.knots = x;
  so.weights = NULL;
  r = smooth_ok(y, 10, 1, &o, &so, &sub);
  for (i = 0; i < c->m; i++) {
    const double t = c->ts[i];
    eval_ok(s, t, 0, &v);
    if (t <= x[9]) eval_ok(r, t, 0, &u);
    else {  /* past the last point of weight: the end tangent line */
      double g;
      eval_ok(r, x[9], 0, &u);
      eval_ok(r, x[9], 1, &g);
      u += g * (t - x[9]);
    }
    assert_near(v, u, 1e-12);
  }
  assert_near(info.dof, sub.dof, 1e-12);
  assert_near(info.residual, sub.residual, 1e-12);
  assert_near(info.gcv, sub.gcv, 1e-12);
  spl_free(s);
  spl_free(r);
}


static void recipe_and_placement (void **state) {
  const smooth_case *c = find_case("sin12w_1");
  const spl_fit_opts o = knots_opts(c->x, 0);
  spl_smooth_opts so = lambda_opts(c->lambda, c->w);
  spl_fit_opts r;
  spl_smooth_info info;
  spl_spline *s = smooth_ok(c->y, c->n, 1, &o, &so, &info), *f, *p;
  const size_t bytes = spl_size(c->n, 1);
  const size_t extra = spl_smooth_scratch_size(c->n, 1, &o);
  void *mem = malloc(bytes), *scratch = malloc(extra + 1);
  spl_status st;
  (void)state;
  spl_recipe(s, &r);  /* the interpolating C2 spline of its points */
  assert_int_equal(r.param, SPL_PARAM_KNOTS);
  assert_int_equal(r.rule, SPL_RULE_C2);
  assert_int_equal(r.first.kind, SPL_END_NATURAL);
  f = fit_ok(spl_points(s), c->n, 1, &r);
  same_spline(s, f);
  spl_free(f);
  /* placed: the same, bit for bit; too little scratch is SPL_ESIZE */
  assert_non_null(mem);
  assert_int_equal(spl_place(mem, bytes, c->n, 1, &p, NULL), SPL_OK);
  memcpy(spl_points_buffer(p), c->y, c->n * sizeof(double));
  if (extra > 0) {
    assert_fails(spl_smooth_solve(p, &o, &so, scratch, extra - 8, NULL, &st),
                 st, SPL_ESIZE, "needs");
    assert_false(spl_is_solved(p));
    memcpy(spl_points_buffer(p), c->y, c->n * sizeof(double));
  }
  assert_int_equal(spl_smooth_solve(p, &o, &so, scratch, extra, NULL, &st),
                   SPL_OK);
  same_spline(s, p);
  /* an open curve of dimension 6 or more needs no scratch */
  assert_int_equal(spl_smooth_scratch_size(1000, 6, NULL), 0);
  assert_true(spl_smooth_scratch_size(1000, 3, NULL) > 0);
  assert_true(spl_smooth_scratch_size(1000, 1, &o) < 1000 * 3 * 8);
  spl_free(s);
  free(mem);
  free(scratch);
}


/* An allocator that counts, and fails the n-th allocation. */

/* The smoother works in powers of 2 of the domain, the weights and the
** coordinates; below the normal range (a domain of 1e-310, weights of
** 1e-318) the scales stop at 2^1023 and the data stay in range. Dyadic
** data scale exactly, so the smoothing of 2^-1040 T, 2^-1040 P is 2^-1040
** times the smoothing of T, P, and weights of 2^-1060 give the spline of
** weights 1 (GCV is the same function of lambda / w), up to the tolerance
** of GCV's search. */
static void subnormal_domain_weights_and_points (void **state) {
  enum { N = 40 };
  const double tiny = ldexp(1.0, -1040);
  double x[N], y[N], xs[N], ys[N], w[N], a[1], b[1];
  spl_fit_opts o, os;
  spl_smooth_opts so = spl_smooth_opts_default();
  spl_smooth_info i1, i2, i3;
  spl_spline *s1, *s2, *s3;
  size_t i;
  (void)state;
  for (i = 0; i < N; i++) {
    x[i] = (double)i + (double)(i % 3) / 4.0;
    y[i] = floor(64.0 * (4.0 * sin(x[i] / 3.0)
                         + (double)((int)(i * 37 % 17) - 8) / 16.0)) / 64.0;
    xs[i] = x[i] * tiny;
    ys[i] = y[i] * tiny;
    w[i] = ldexp(1.0, -1060);
    assert_true(xs[i] / tiny == x[i] && ys[i] / tiny == y[i]);
  }
  o = knots_opts(x, 0);
  os = knots_opts(xs, 0);
  s1 = smooth_ok(y, N, 1, &o, &so, &i1);
  s2 = smooth_ok(ys, N, 1, &os, &so, &i2);
  so.weights = w;
  s3 = smooth_ok(y, N, 1, &o, &so, &i3);
  assert_true(i1.dof > 10.0 && i1.dof < 30.0);  /* neither limit */
  /* the same solve: GCV chose the same scaled lambda */
  assert_true(i2.dof == i1.dof && i3.dof == i1.dof);
  assert_true(i3.lambda == ldexp(i1.lambda, -1060));
  assert_true(i3.gcv == i1.gcv && i3.residual == ldexp(i1.residual, -1060));
  /* lambda scales as w T^3: 2^-3120 is below the doubles, so it reads 0;
  ** GCV and the residual scale as P^2 and underflow too */
  assert_true(i2.lambda == 0.0 && i2.gcv == 0.0 && i2.residual == 0.0);
  for (i = 0; i < N; i++) {
    eval_ok(s1, x[i], 0, a);
    eval_ok(s2, xs[i], 0, b);
    assert_near(b[0] / tiny, a[0], 1e-9);  /* 2^-1074: 34 bits left */
    eval_ok(s3, x[i], 0, b);
    assert_true(b[0] == a[0]);
  }
  spl_free(s1);
  spl_free(s2);
  spl_free(s3);
}


static void memory_through_the_hook (void **state) {
  const smooth_case *c = find_case("ring9_0");  /* closed: needs scratch */
  const spl_fit_opts o = knots_opts(c->x, 1);
  spl_smooth_opts so = lambda_opts(c->lambda, c->w);
  counter k;
  spl_spline *s;
  spl_status st;
  int fail;
  (void)state;
  assert_true(spl_smooth_scratch_size(c->n, 1, &o) > 0);
  memset(&k, 0, sizeof k);
  assert_int_equal(spl_smooth(c->y, c->n, 1, &o, &so, count_alloc, &k, &s,
                              NULL, &st), SPL_OK);
  assert_int_equal(k.calls, 2);  /* the block and the scratch */
  assert_int_equal(k.live, 1);   /* the scratch is freed */
  spl_free(s);
  assert_int_equal(k.live, 0);
  for (fail = 1; fail <= 2; fail++) {  /* each allocation failing */
    memset(&k, 0, sizeof k);
    k.fail_at = fail;
    assert_fails(spl_smooth(c->y, c->n, 1, &o, &so, count_alloc, &k, &s,
                            NULL, &st), st, SPL_ENOMEM, "out of memory");
    assert_null(s);
    assert_int_equal(k.live, 0);
  }
  so.lambda = -1.0;  /* a failed smoothing frees both */
  memset(&k, 0, sizeof k);
  assert_fails(spl_smooth(c->y, c->n, 1, &o, &so, count_alloc, &k, &s, NULL,
                          &st), st, SPL_EARG, "lambda must be");
  assert_int_equal(k.live, 0);
}


static void bad_input (void **state) {
  const double x[6] = {0, 1, 2, 3, 4, 5}, y[6] = {1, 2, 0, 1, 3, 2};
  const double bad_x[6] = {0, 1, 2, 1.5, 4, 5};
  double w[6] = {1, 1, 1, 1, 1, 1};
  spl_fit_opts o = knots_opts(x, 0);
  spl_smooth_opts so = lambda_opts(0.1, w);
  spl_status st;
  (void)state;
  o.knots = bad_x;
  smooth_fails(y, 6, &o, &so, SPL_EKNOTS, SPL_FIELD_KNOTS,
               "knots must be nondecreasing: knot 4 (1.5) < knot 3 (2)");
  o.knots = x;
  w[2] = -0.5;
  smooth_fails(y, 6, &o, &so, SPL_EARG, SPL_FIELD_WEIGHTS,
               "weight 3 is negative (-0.5)");
  w[2] = NAN;
  smooth_fails(y, 6, &o, &so, SPL_ENONFINITE, SPL_FIELD_WEIGHTS,
               "weight 3 is not finite (nan)");
  w[2] = INFINITY;
  smooth_fails(y, 6, &o, &so, SPL_ENONFINITE, SPL_FIELD_WEIGHTS,
               "weight 3 is not finite (inf)");
  w[2] = 1e-20;
  smooth_fails(y, 6, &o, &so, SPL_EARG, SPL_FIELD_WEIGHTS,
               "weight 3 (1e-20) is below 1e-16 times the largest (1)");
  memset(w, 0, sizeof w);
  smooth_fails(y, 6, &o, &so, SPL_EARG, SPL_FIELD_WEIGHTS,
               "all weights are 0");
  w[0] = w[5] = 1.0;
  smooth_fails(y, 6, &o, &so, SPL_EARG, SPL_FIELD_WEIGHTS,
               "at least 3 points with a nonzero weight (got 2)");
  w[3] = 2.0;
  spl_free(smooth_ok(y, 6, 1, &o, &so, NULL));  /* 3 will do */
  so.weights = NULL;
  smooth_fails(y, 2, &o, &so, SPL_EARG, SPL_FIELD_SHAPE,
               "at least 3 points with a nonzero weight (got 2)");
  so.lambda = -1.0;
  smooth_fails(y, 6, &o, &so, SPL_EARG, SPL_FIELD_LAMBDA,
               "lambda must be a finite number >= 0 (got -1)");
  so.lambda = NAN;
  smooth_fails(y, 6, &o, &so, SPL_ENONFINITE, SPL_FIELD_LAMBDA,
               "lambda must be a finite number >= 0 (got nan)");
  so.lambda = INFINITY;
  smooth_fails(y, 6, &o, &so, SPL_ENONFINITE, SPL_FIELD_LAMBDA,
               "lambda must be a finite number >= 0 (got inf)");
  so.mode = SPL_SMOOTH_RESIDUAL;
  so.residual = -1e-3;
  smooth_fails(y, 6, &o, &so, SPL_EARG, SPL_FIELD_RESIDUAL,
               "residual must be a finite number >= 0");
  so.residual = NAN;
  smooth_fails(y, 6, &o, &so, SPL_ENONFINITE, SPL_FIELD_RESIDUAL,
               "residual must be a finite number >= 0");
  so.mode = (spl_smooth_mode)7;
  smooth_fails(y, 6, &o, &so, SPL_EARG, SPL_FIELD_LAMBDA,
               "unknown smoothing mode 7");
  so.mode = SPL_SMOOTH_GCV;
  o.first.kind = SPL_END_NOTAKNOT;
  smooth_fails(y, 6, &o, &so, SPL_EARG, SPL_FIELD_ENDS,
               "first end: smoothing takes natural or periodic ends only "
               "(got notaknot)");
  o.first.kind = SPL_END_PERIODIC;
  smooth_fails(y, 6, &o, &so, SPL_EARG, SPL_FIELD_ENDS,
               "periodic ends must be set at both ends");
  o.first.kind = SPL_END_NATURAL;
  o.rule = SPL_RULE_CATMULLROM;
  smooth_fails(y, 6, &o, &so, SPL_EARG, SPL_FIELD_RULE,
               "smoothing makes the c2 spline (got the catmullrom rule)");
  o.rule = SPL_RULE_C2;
  assert_fails(spl_smooth_solve(NULL, &o, &so, NULL, 0, NULL, &st), st,
               SPL_EARG, "spline is NULL");
  smooth_fails(NULL, 6, &o, &so, SPL_EARG, SPL_FIELD_POINTS,
               "must not be NULL");
}


static void bad_closed_input (void **state) {
  const double x[5] = {0, 1, 2, 3, 4};
  const double y[5] = {1, 2, 0, 3, 1}, open_y[5] = {1, 2, 0, 3, 1.5};
  double w[5] = {1, 2, 1, 1, 3};
  const spl_fit_opts o = knots_opts(x, 1);
  const spl_smooth_opts so = lambda_opts(0.1, w);
  const spl_smooth_opts none = lambda_opts(0.1, NULL);
  (void)state;
  smooth_fails(y, 5, &o, &so, SPL_EPERIODIC, SPL_FIELD_WEIGHTS,
               "periodic ends need the last weight equal to the first: "
               "weight 5 is 3, weight 1 is 1");
  w[4] = 1.0;
  smooth_fails(open_y, 5, &o, &so, SPL_EPERIODIC, SPL_FIELD_ENDS,
               "last point equal to the first");
  spl_free(smooth_ok(y, 5, 1, &o, &so, NULL));
  w[1] = w[2] = 0.0;  /* four distinct points, two of weight 0 */
  smooth_fails(y, 5, &o, &so, SPL_EARG, SPL_FIELD_WEIGHTS,
               "at least 3 distinct points with a nonzero weight (got 2)");
  smooth_fails(y, 3, &o, &none, SPL_EARG, SPL_FIELD_SHAPE,
               "at least 3 distinct points with a nonzero weight (got 2)");
}


int main (void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(equals_scipy_at_the_same_lambda),
    cmocka_unit_test(closed_curves_equal_the_exact_values),
    cmocka_unit_test(gcv_no_worse_than_scipy),
    cmocka_unit_test(lambda_zero_interpolates),
    cmocka_unit_test(lambda_infinity_is_the_line),
    cmocka_unit_test(residual_target_is_met),
    cmocka_unit_test(closed_curve_rotation),
    cmocka_unit_test(vector_is_per_coordinate),
    cmocka_unit_test(zero_weights_are_knots_only),
    cmocka_unit_test(recipe_and_placement),
    cmocka_unit_test(subnormal_domain_weights_and_points),
    cmocka_unit_test(memory_through_the_hook),
    cmocka_unit_test(bad_input),
    cmocka_unit_test(bad_closed_input),
  };
  return cmocka_run_group_tests_name("smooth", tests, NULL, NULL);
}
