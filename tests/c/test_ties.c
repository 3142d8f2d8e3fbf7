/*
** test_ties.c -- smoothing observations at repeated knots, a target
** number of degrees of freedom, and leave-one-out cross-validation:
** tied data equal to the smoothing of their pooled means (and minimise the
** objective summed over every observation, evaluated here from a fit and
** its second derivatives); GCV over the observations from the residuals
** evaluated here; CV equal to the residuals of leave-one-out smoothings;
** dof met; CV's choice against a scan; the tie tolerance; the fit's
** message; placement; every bad input. Repeated points (chord-like
** parameterisations) and lengths of 0 are repeated knots too. References
** in 45 digits for measured data: tests/c/tied_smooth.h.
*/
#include <float.h>
#include <stdlib.h>

#include "smooth_helpers.h"
#include "spl_pool.h"
#include "tied_smooth.h"


#define assert_rel(a, b, tol) assert_near((a) / (b), 1.0, (tol) / 2.0)


/* 10 observations at 7 distinct knots: runs of 2 at 1, of 3 at 3. */
#define NOBS 10
#define NRUN 7
static const double X[NOBS] = {0, 1, 1, 2, 3, 3, 3, 4, 5, 6};
static const double Y[NOBS] = {0.1, 1.0, 1.4, 0.5, 2.0, 2.2, 1.7, 1.1, 0.4,
                               0.9};
static const double W[NOBS] = {1.0, 0.5, 2.0, 1.5, 1.0, 0.25, 3.0, 1.0, 2.0,
                               0.75};
static const double XD[NRUN] = {0, 1, 2, 3, 4, 5, 6};


static spl_fit_opts knots_opts (const double *x) {
  spl_fit_opts o = spl_fit_opts_default();
  o.param = SPL_PARAM_KNOTS;
  o.knots = x;
  return o;
}

static spl_smooth_opts mode_opts (spl_smooth_mode mode, double v,
                                  const double *w) {
  spl_smooth_opts so = spl_smooth_opts_default();
  so.mode = mode;
  so.lambda = so.dof = so.residual = v;
  so.weights = w;
  return so;
}


static double weight_of (const double *w, size_t i) {
  return w ? w[i] : 1.0;
}


/* The runs of X by hand: summed weights and weighted means of d = 1
** values y. */
static void pool_by_hand (const double *y, const double *w, double *yp,
                          double *wp) {
  size_t i, j = 0;
  for (j = 0; j < NRUN; j++) yp[j] = wp[j] = 0.0;
  for (i = 0, j = 0; i < NOBS; i++) {
    if (i > 0 && X[i] > X[i - 1]) j++;
    wp[j] += weight_of(w, i);
    yp[j] += weight_of(w, i) * y[i];
  }
  for (j = 0; j < NRUN; j++) yp[j] /= wp[j];
}


/* sum_i w_i (y_i - S(x_i))^2 over the observations, and unweighted. */
static double rss_of (const spl_spline *s, const double *x, const double *y,
                      const double *w, size_t n, int weighted) {
  double r = 0.0, v;
  size_t i;
  for (i = 0; i < n; i++) {
    const double e = y[i] - *eval_ok(s, x[i], 0, &v);
    if (weight_of(w, i) > 0.0) r += (weighted ? weight_of(w, i) : 1.0) * e * e;
  }
  return r;
}


static void tied_equals_pooled (void **state) {
  const double lams[3] = {0.01, 0.3, 5.0};
  const double *ws[2] = {NULL, W};
  const spl_fit_opts o = knots_opts(X), op = knots_opts(XD);
  int k, iw;
  size_t j;
  (void)state;
  for (iw = 0; iw < 2; iw++)
    for (k = 0; k < 3; k++) {
      double yp[NRUN], wp[NRUN], within = 0.0, v;
      const spl_smooth_opts so = mode_opts(SPL_SMOOTH_LAMBDA, lams[k],
                                           ws[iw]);
      const spl_smooth_opts sp = mode_opts(SPL_SMOOTH_LAMBDA, lams[k], wp);
      spl_smooth_info a, b;
      spl_spline *s, *t;
      pool_by_hand(Y, ws[iw], yp, wp);
      s = smooth_ok(Y, NOBS, 1, &o, &so, &a);
      t = smooth_ok(yp, NRUN, 1, &op, &sp, &b);
      assert_int_equal(spl_count(s), NRUN);
      for (j = 0; j < NRUN; j++) {
        assert_true(spl_knots(s)[j] == XD[j]);
        assert_near(spl_points(s)[j], spl_points(t)[j], 1e-13);
        assert_near(*eval_ok(s, XD[j] + 0.5, 1, &v),
                    *eval_ok(t, XD[j] + 0.5, 1, &v), 1e-12);
      }
      assert_near(a.dof, b.dof, 1e-12);
      for (j = 0; j < NOBS; j++) {  /* the constant: within the runs */
        const size_t r = (size_t)X[j];
        within += weight_of(ws[iw], j) * (Y[j] - yp[r]) * (Y[j] - yp[r]);
      }
      assert_near(a.residual, b.residual + within, 1e-12);
      assert_near(a.residual, rss_of(s, X, Y, ws[iw], NOBS, 1), 1e-12);
      spl_free(s);
      spl_free(t);
    }
}


/* A run whose every weight is 0 is a knot only, as a point of weight 0. */
static void weightless_run_is_a_knot (void **state) {
  double w[NOBS], yp[NRUN], wp[NRUN];
  const spl_fit_opts o = knots_opts(X), op = knots_opts(XD);
  const spl_smooth_opts so = mode_opts(SPL_SMOOTH_LAMBDA, 0.3, w);
  const spl_smooth_opts sp = mode_opts(SPL_SMOOTH_LAMBDA, 0.3, wp);
  spl_smooth_info a, b;
  spl_spline *s, *t;
  size_t j;
  (void)state;
  memcpy(w, W, sizeof w);
  w[4] = w[5] = w[6] = 0.0;  /* the run of 3 at knot 3 */
  pool_by_hand(Y, w, yp, wp);
  yp[3] = 0.0;  /* 0 / 0 by hand: any value, it weighs nothing */
  s = smooth_ok(Y, NOBS, 1, &o, &so, &a);
  t = smooth_ok(yp, NRUN, 1, &op, &sp, &b);
  assert_int_equal(spl_count(s), NRUN);
  for (j = 0; j < NRUN; j++)
    assert_near(spl_points(s)[j], spl_points(t)[j], 1e-13);
  assert_near(a.dof, b.dof, 1e-12);
  assert_near(a.residual, rss_of(s, X, Y, w, NOBS, 1), 1e-12);
  spl_free(s);
  spl_free(t);
}


/* Two coordinates and a closed curve: the same. */
static void tied_vector_and_closed (void **state) {
  const double x[8] = {0, 1, 1, 2, 3, 3, 4, 5};
  const double xd[6] = {0, 1, 2, 3, 4, 5};
  double p[16], pp[12], wp[6] = {1, 2, 1, 2, 1, 1};
  spl_fit_opts o = knots_opts(x), op = knots_opts(xd);
  const spl_smooth_opts so = mode_opts(SPL_SMOOTH_LAMBDA, 0.2, NULL);
  const spl_smooth_opts sp = mode_opts(SPL_SMOOTH_LAMBDA, 0.2, wp);
  spl_smooth_info a, b;
  spl_spline *s, *t;
  size_t i;
  (void)state;
  for (i = 0; i < 8; i++) {
    p[2 * i] = cos(1.1 * x[i]) + 0.1 * (double)(i % 3);
    p[2 * i + 1] = sin(1.1 * x[i]) - 0.05 * (double)(i % 2);
  }
  p[14] = p[0];  /* the closing point, for the closed curve */
  p[15] = p[1];
  for (i = 0; i < 2; i++) {  /* the means by hand */
    pp[i] = p[i];
    pp[2 + i] = 0.5 * (p[2 + i] + p[4 + i]);
    pp[4 + i] = p[6 + i];
    pp[6 + i] = 0.5 * (p[8 + i] + p[10 + i]);
    pp[8 + i] = p[12 + i];
    pp[10 + i] = p[14 + i];
  }
  s = smooth_ok(p, 8, 2, &o, &so, &a);
  t = smooth_ok(pp, 6, 2, &op, &sp, &b);
  assert_int_equal(spl_count(s), 6);
  for (i = 0; i < 12; i++)
    assert_near(spl_points(s)[i], spl_points(t)[i], 1e-13);
  assert_near(a.dof, b.dof, 1e-12);
  spl_free(s);
  spl_free(t);
  o.first.kind = o.last.kind = SPL_END_PERIODIC;
  op.first.kind = op.last.kind = SPL_END_PERIODIC;
  wp[5] = wp[0];
  s = smooth_ok(p, 8, 2, &o, &so, &a);
  t = smooth_ok(pp, 6, 2, &op, &sp, &b);
  assert_int_equal(spl_count(s), 6);
  for (i = 0; i < 12; i++)
    assert_near(spl_points(s)[i], spl_points(t)[i], 1e-13);
  assert_true(spl_points(s)[10] == spl_points(s)[0]);
  assert_near(a.dof, b.dof, 1e-12);
  spl_free(s);
  spl_free(t);
}


/* The objective over every observation, sum_i w_i (y_i - S(x_i))^2 +
** lambda integral S''^2, for S the natural spline through v at the
** distinct knots; S'' is linear on each segment, so that its integral is
** h/3 (g0^2 + g0 g1 + g1^2) exactly. */
static double objective (const double *v, const double *w, double lambda) {
  const spl_fit_opts o = knots_opts(XD);
  spl_spline *s = fit_ok(v, NRUN, 1, &o);
  double J = rss_of(s, X, Y, w, NOBS, 1), pen = 0.0, g0, g1;
  size_t k;
  for (k = 0; k + 1 < NRUN; k++) {
    const double h = XD[k + 1] - XD[k];
    eval_ok(s, XD[k], 2, &g0);
    eval_ok(s, XD[k + 1], 2, &g1);
    pen += h / 3.0 * (g0 * g0 + g0 * g1 + g1 * g1);
  }
  spl_free(s);
  return J + lambda * pen;
}

static void tied_minimises_the_full_objective (void **state) {
  const double lambda = 0.3, eps = 1e-3;
  const spl_fit_opts o = knots_opts(X);
  const spl_smooth_opts so = mode_opts(SPL_SMOOTH_LAMBDA, lambda, W);
  spl_smooth_info info;
  spl_spline *s = smooth_ok(Y, NOBS, 1, &o, &so, &info);
  double v[NRUN], J;
  size_t k;
  (void)state;
  memcpy(v, spl_points(s), sizeof v);
  J = objective(v, W, lambda);
  for (k = 0; k < NRUN; k++) {  /* a quadratic: central differences exact */
    double up, down;
    v[k] += eps;
    up = objective(v, W, lambda);
    v[k] -= 2.0 * eps;
    down = objective(v, W, lambda);
    v[k] += eps;
    assert_near((up - down) / (2.0 * eps), 0.0, 1e-9);
    assert_true(up > J && down > J);
  }
  spl_free(s);
}


/* GCV from the residuals at every observation; CV from leave-one-out
** smoothings: the residual at x_i of the smoothing without observation i
** (its weight 0) is e_i / (1 - A_ii). */
static void check_criteria (const double *x, const double *y, const double *w,
                            size_t n, double lambda, int periodic) {
  spl_fit_opts o = knots_opts(x);
  spl_smooth_opts so = mode_opts(SPL_SMOOTH_LAMBDA, lambda, w);
  spl_smooth_info info, loo;
  spl_spline *s, *t;
  double wl[64], cv = 0.0, v, nobs = 0.0, rss;
  size_t i, m = periodic ? n - 1 : n;
  if (periodic) o.first.kind = o.last.kind = SPL_END_PERIODIC;
  s = smooth_ok(y, n, 1, &o, &so, &info);
  for (i = 0; i < m; i++) nobs += weight_of(w, i) > 0.0;
  rss = rss_of(s, x, y, w, m, 0);
  assert_near(info.gcv, nobs * rss / ((nobs - info.dof) * (nobs - info.dof)),
              1e-10);
  for (i = 0; i < m; i++) {
    size_t k;
    double e;
    if (!(weight_of(w, i) > 0.0)) continue;
    for (k = 0; k < n; k++) wl[k] = weight_of(w, k);
    wl[i] = 0.0;
    if (periodic && i == 0) wl[n - 1] = 0.0;
    so.weights = wl;
    t = smooth_ok(y, n, 1, &o, &so, &loo);
    e = y[i] - *eval_ok(t, x[i], 0, &v);
    cv += weight_of(w, i) * e * e;
    spl_free(t);
  }
  print_message("    lambda %g: cv %.15g, by leaving out %.15g\n", lambda,
                info.cv, cv);
  assert_near(info.cv / cv, 1.0, 1e-9);
  spl_free(s);
}

static void gcv_and_cv_over_observations (void **state) {
  const double lams[3] = {0.02, 0.4, 7.0};
  const double xc[9] = {0, 1, 1, 2, 3, 3, 4, 5, 6};
  const double yc[9] = {0.3, 1.0, 1.4, 0.5, 2.0, 2.2, 1.1, 0.4, 0.3};
  const double wc[9] = {2, 1, 1, 1, 0.5, 1, 1, 3, 2};
  int k;
  (void)state;
  for (k = 0; k < 3; k++) {
    check_criteria(X, Y, NULL, NOBS, lams[k], 0);
    check_criteria(X, Y, W, NOBS, lams[k], 0);
    check_criteria(XD, Y, W, NRUN, lams[k], 0);  /* no ties */
    check_criteria(xc, yc, wc, 9, lams[k], 1);   /* closed */
  }
}


static void dof_is_met (void **state) {
  const double ks[5] = {2.2, 3.0, 4.5, 6.0, 6.999};
  const spl_fit_opts o = knots_opts(X), od = knots_opts(XD);
  spl_fit_opts oc = knots_opts(XD);
  double yc[NRUN];
  int k, iw;
  (void)state;
  memcpy(yc, Y, sizeof yc);
  yc[NRUN - 1] = yc[0];
  oc.first.kind = oc.last.kind = SPL_END_PERIODIC;
  for (iw = 0; iw < 2; iw++)
    for (k = 0; k < 5; k++) {
      const spl_smooth_opts so = mode_opts(SPL_SMOOTH_DOF, ks[k],
                                           iw ? W : NULL);
      spl_smooth_opts sl = so;
      spl_smooth_info info, again;
      spl_free(smooth_ok(Y, NOBS, 1, &o, &so, &info));
      assert_near(info.dof, ks[k], 1e-9);
      sl.mode = SPL_SMOOTH_LAMBDA;  /* and its lambda gives it */
      sl.lambda = info.lambda;
      spl_free(smooth_ok(Y, NOBS, 1, &o, &sl, &again));
      assert_near(again.dof, ks[k], 1e-9);
      spl_free(smooth_ok(Y, NRUN, 1, &od, &so, &info));
      assert_near(info.dof, ks[k], 1e-9);
      if (ks[k] < 6.0) {  /* closed: 6 distinct knots, 1 < dof */
        spl_smooth_opts sc = mode_opts(SPL_SMOOTH_DOF, ks[k] - 1.0, NULL);
        spl_free(smooth_ok(yc, NRUN, 1, &oc, &sc, &info));
        assert_near(info.dof, ks[k] - 1.0, 1e-9);
      }
    }
  {  /* all the distinct knots: the interpolant of the means */
    const spl_smooth_opts so = mode_opts(SPL_SMOOTH_DOF, 7.0, NULL);
    spl_smooth_info info;
    spl_spline *s = smooth_ok(Y, NOBS, 1, &o, &so, &info);
    assert_true(info.lambda == 0.0);
    assert_true(info.dof == 7.0);
    assert_near(spl_points(s)[1], 1.2, 1e-15);
    assert_near(spl_points(s)[3], (2.0 + 2.2 + 1.7) / 3.0, 1e-15);
    spl_free(s);
  }
}


/* lambda = 0: the interpolant of the means, whose GCV and CV are defined
** when knots repeat. */
static void lambda_zero_interpolates_the_means (void **state) {
  const spl_fit_opts o = knots_opts(X);
  const spl_smooth_opts so = mode_opts(SPL_SMOOTH_LAMBDA, 0.0, W);
  double yp[NRUN], wp[NRUN];
  spl_smooth_info info;
  spl_spline *s = smooth_ok(Y, NOBS, 1, &o, &so, &info);
  size_t j;
  (void)state;
  pool_by_hand(Y, W, yp, wp);
  for (j = 0; j < NRUN; j++) assert_near(spl_points(s)[j], yp[j], 1e-15);
  assert_true(info.dof == 7.0);
  assert_near(info.residual, rss_of(s, X, Y, W, NOBS, 1), 1e-14);
  assert_near(info.gcv, 10.0 * rss_of(s, X, Y, W, NOBS, 0) / 9.0, 1e-14);
  assert_true(isnan(info.cv));  /* singletons: leverage 1 */
  spl_free(s);
}


/* CV's choice is no worse than any of a scan of 600 lambdas, and a
** minimum. */
static void cv_choice_against_a_scan (void **state) {
  const spl_fit_opts o = knots_opts(X);
  const double *ws[2] = {NULL, W};
  int iw, k;
  (void)state;
  for (iw = 0; iw < 2; iw++) {
    spl_smooth_opts so = mode_opts(SPL_SMOOTH_CV, 0.0, ws[iw]);
    spl_smooth_info ours, at;
    double best = HUGE_VAL, lbest = 0.0;
    spl_free(smooth_ok(Y, NOBS, 1, &o, &so, &ours));
    so.mode = SPL_SMOOTH_LAMBDA;
    for (k = 0; k < 600; k++) {
      so.lambda = pow(10.0, -6.0 + 10.0 * k / 599.0);
      spl_free(smooth_ok(Y, NOBS, 1, &o, &so, &at));
      if (at.cv < best) { best = at.cv; lbest = so.lambda; }
    }
    print_message("    cv: ours lambda %.10g cv %.15g, scan %.10g %.15g\n",
                  ours.lambda, ours.cv, lbest, best);
    assert_true(ours.cv <= best * (1.0 + 1e-12));
    assert_near(log(ours.lambda), log(lbest), 0.04);
    so.lambda = ours.lambda * 1.01;
    spl_free(smooth_ok(Y, NOBS, 1, &o, &so, &at));
    assert_true(at.cv >= ours.cv);
    so.lambda = ours.lambda / 1.01;
    spl_free(smooth_ok(Y, NOBS, 1, &o, &so, &at));
    assert_true(at.cv >= ours.cv);
  }
}


static void tie_tolerance (void **state) {
  const double xn[NOBS] = {0, 1, 1 + 1e-10, 2, 3, 3 + 1e-10, 3 + 2e-10, 4, 5,
                           6};
  const double chain[6] = {0, 0.5, 1, 1.5, 2, 2.5};
  const spl_fit_opts o = knots_opts(X), on = knots_opts(xn);
  spl_smooth_opts so = mode_opts(SPL_SMOOTH_LAMBDA, 0.3, W);
  spl_smooth_info a, b;
  spl_spline *s, *t;
  size_t j;
  (void)state;
  s = smooth_ok(Y, NOBS, 1, &o, &so, &a);
  t = smooth_ok(Y, NOBS, 1, &on, &so, &b);  /* 0: exact ties only */
  assert_int_equal(spl_count(t), NOBS);
  spl_free(t);
  so.tie_tolerance = 1e-9;
  t = smooth_ok(Y, NOBS, 1, &on, &so, &b);
  assert_int_equal(spl_count(t), NRUN);
  for (j = 0; j < NRUN; j++) {  /* the first knot of a run stands for it */
    assert_true(spl_knots(t)[j] == XD[j]);
    assert_near(spl_points(t)[j], spl_points(s)[j], 1e-13);
  }
  assert_near(a.dof, b.dof, 1e-12);
  assert_near(a.residual, b.residual, 1e-12);
  spl_free(s);
  spl_free(t);
  /* a run is measured from its first knot, not chained */
  assert_int_equal(spl__pool_count(chain, 6, 0.0), 6);
  assert_int_equal(spl__pool_count(chain, 6, 0.5), 3);
  assert_int_equal(spl__pool_count(chain, 6, 0.75), 3);
  assert_int_equal(spl__pool_count(chain, 6, 1.0), 2);
  assert_int_equal(spl__pool_count(chain, 6, 2.5), 1);
}


static void fit_says_smooth_takes_them (void **state) {
  const double p[4] = {0, 1, 2, 3};
  const double tied[4] = {0, 1, 1, 2}, down[4] = {0, 2, 1, 3};
  spl_fit_opts o = knots_opts(tied);
  spl_spline *s = NULL;
  spl_status st;
  (void)state;
  assert_fails(spl_fit(p, 4, 1, &o, NULL, NULL, &s, &st), st, SPL_EKNOTS,
               "knots must be strictly increasing: knot 3 (1) <= knot 2 (1) "
               "(spline.smooth takes repeated knots)");
  o.knots = down;
  assert_fails(spl_fit(p, 4, 1, &o, NULL, NULL, &s, &st), st, SPL_EKNOTS,
               "knot 3 (1) <= knot 2 (2)");
  assert_null(strstr(st.message, "spline.smooth"));
}


/* A placed spline: the scratch for repeated knots, and the block of 10 points
** becomes one of 7. */
static void placed_tied (void **state) {
  const spl_fit_opts o = knots_opts(X), od = knots_opts(XD);
  const spl_smooth_opts so = mode_opts(SPL_SMOOTH_LAMBDA, 0.3, W);
  const size_t bytes = spl_size(NOBS, 1);
  const size_t small = spl_smooth_scratch_size(NOBS, 1, &o);
  const size_t need = spl_smooth_scratch_size_for(NOBS, 1, &o, &so);
  double *mem = (double *)malloc(bytes), v, c, c0;
  double *scratch = (double *)malloc(need);
  spl_smooth_info info;
  spl_spline *p = NULL, *s;
  spl_status st;
  size_t j;
  (void)state;
  assert_true(need > small);  /* and the same when knots cannot repeat */
  assert_int_equal(spl_smooth_scratch_size_for(NRUN, 1, &od, &so),
                   spl_smooth_scratch_size(NRUN, 1, &od));
  assert_int_equal(spl_place(mem, bytes, NOBS, 1, &p, &st), SPL_OK);
  memcpy(spl_points_buffer(p), Y, sizeof Y);
  assert_fails(spl_smooth_solve(p, &o, &so, scratch, small, &info, &st), st,
               SPL_ESIZE, "spl_smooth_scratch_size_for");
  memcpy(spl_points_buffer(p), Y, sizeof Y);
  assert_int_equal(spl_smooth_solve(p, &o, &so, scratch, need, &info, &st),
                   SPL_OK);
  s = smooth_ok(Y, NOBS, 1, &o, &so, NULL);
  assert_int_equal(spl_count(p), NRUN);
  for (j = 0; j < NRUN; j++) {
    assert_true(spl_points(p)[j] == spl_points(s)[j]);
    assert_true(spl_knots(p)[j] == XD[j]);
    assert_true(*eval_ok(p, XD[j] + 0.25, 1, &v)
                == *eval_ok(s, XD[j] + 0.25, 1, &c));
  }
  {  /* a block of its shape: copied and attached as any other */
    const size_t small_bytes = spl_size(NRUN, 1);
    double *copy = (double *)malloc(small_bytes);
    spl_spline *cp = NULL, *a = NULL;
    assert_int_equal(spl_copy(p, copy, small_bytes, &cp, &st), SPL_OK);
    assert_int_equal(spl_attach(copy, small_bytes, &a, &st), SPL_OK);
    assert_true(*eval_ok(a, 2.5, 0, &v) == *eval_ok(s, 2.5, 0, &c0));
    assert_int_equal(spl_copy(s, copy, small_bytes, &cp, &st), SPL_OK);
    assert_int_equal(spl_attach(copy, small_bytes, &a, &st), SPL_OK);
    free(copy);
  }
  spl_free(s);
  free(scratch);
  free(mem);
}


/* spl_smooth of tied data: two allocations and the block moved into one
** of its shape (three), none left but the result; each failing frees all. */
static void memory_of_tied_smoothing (void **state) {
  const spl_fit_opts o = knots_opts(X);
  const spl_smooth_opts so = mode_opts(SPL_SMOOTH_LAMBDA, 0.3, NULL);
  counter k;
  spl_spline *s = NULL;
  spl_status st;
  int fail;
  (void)state;
  memset(&k, 0, sizeof k);
  assert_int_equal(spl_smooth(Y, NOBS, 1, &o, &so, count_alloc, &k, &s, NULL,
                              &st), SPL_OK);
  assert_int_equal(k.calls, 3);
  assert_int_equal(k.live, 1);
  assert_int_equal(k.bytes, spl_size(NRUN, 1));
  spl_free(s);
  assert_int_equal(k.live, 0);
  for (fail = 1; fail <= 3; fail++) {
    memset(&k, 0, sizeof k);
    k.fail_at = fail;
    assert_fails(spl_smooth(Y, NOBS, 1, &o, &so, count_alloc, &k, &s, NULL,
                            &st), st, SPL_ENOMEM, "out of memory");
    assert_null(s);
    assert_int_equal(k.live, 0);
  }
}


static void bad_tied_input (void **state) {
  const double down[NOBS] = {0, 1, 1, 2, 3, 2.5, 3, 4, 5, 6};
  const double two[6] = {0, 0, 0, 1, 1, 1};
  const double xc[5] = {0, 1, 1, 2, 2}, yc[5] = {1, 2, 3, 0, 1};
  spl_fit_opts o = knots_opts(X);
  spl_smooth_opts so = mode_opts(SPL_SMOOTH_DOF, 2.0, NULL);
  (void)state;
  smooth_fails(Y, NOBS, &o, &so, SPL_EARG, SPL_FIELD_DOF,
               "dof must be above 2 and at most 7, the distinct knots of "
               "nonzero weight (got 2)");
  so.dof = 7.5;
  smooth_fails(Y, NOBS, &o, &so, SPL_EARG, SPL_FIELD_DOF, "(got 7.5)");
  so.dof = -1.0;
  smooth_fails(Y, NOBS, &o, &so, SPL_EARG, SPL_FIELD_DOF,
               "dof must be a finite number >= 0 (got -1)");
  so.dof = NAN;
  smooth_fails(Y, NOBS, &o, &so, SPL_ENONFINITE, SPL_FIELD_DOF,
               "dof must be a finite number >= 0 (got nan)");
  so = mode_opts(SPL_SMOOTH_CV, 0.0, NULL);
  so.tie_tolerance = -1e-3;
  smooth_fails(Y, NOBS, &o, &so, SPL_EARG, SPL_FIELD_TIE_TOLERANCE,
               "tie_tolerance must be a finite number >= 0 (got -0.001)");
  so.tie_tolerance = INFINITY;
  smooth_fails(Y, NOBS, &o, &so, SPL_ENONFINITE, SPL_FIELD_TIE_TOLERANCE,
               "tie_tolerance must be a finite number >= 0 (got inf)");
  so.tie_tolerance = 0.0;
  o.knots = down;
  smooth_fails(Y, NOBS, &o, &so, SPL_EKNOTS, SPL_FIELD_KNOTS,
               "knots must be nondecreasing: knot 6 (2.5) < knot 5 (3)");
  o.knots = two;
  smooth_fails(Y, 6, &o, &so, SPL_EARG, SPL_FIELD_KNOTS,
               "smoothing needs at least 3 distinct knots with a nonzero "
               "weight (got 2)");
  o.knots = xc;
  o.first.kind = o.last.kind = SPL_END_PERIODIC;
  smooth_fails(yc, 5, &o, &so, SPL_EKNOTS, SPL_FIELD_KNOTS,
               "the closing knot 5 (2) must be above the last distinct knot "
               "(2)");
}


/* 2-D observations along a curve with repeats: point 2 twice, point 5
** three times (a sensor that reported one position again), 9 in all at 6
** distinct positions. */
#define NREP 9
#define NDIS 6
static const size_t REPEAT_OF[NREP] = {0, 1, 1, 2, 3, 4, 4, 4, 5};

static void repeated_points (double *p, double *pd) {
  size_t i;
  for (i = 0; i < NDIS; i++) {
    pd[2 * i] = cos(0.7 * (double)i) + 0.05 * (double)(i % 2);
    pd[2 * i + 1] = sin(0.9 * (double)i) - 0.03 * (double)(i % 3);
  }
  for (i = 0; i < NREP; i++) {
    p[2 * i] = pd[2 * REPEAT_OF[i]];
    p[2 * i + 1] = pd[2 * REPEAT_OF[i] + 1];
  }
}

/* The knots the parameterisation implies: those of the distinct points
** (the same chords), each repeated as its point is. */
static void implied_knots (const double *pd, const spl_fit_opts *o,
                           double *kd, double *k) {
  spl_status st;
  size_t i;
  assert_int_equal(spl_knots_for(pd, NDIS, 2, o, kd, &st), SPL_OK);
  for (i = 0; i < NREP; i++) k[i] = kd[REPEAT_OF[i]];
}

/* The same spline and tr A; with every observation (same), the same
** residual and criteria too, which the pooled data count differently. */
static void assert_same_smoothing (const spl_spline *s, const spl_spline *t,
                                   const spl_smooth_info *a,
                                   const spl_smooth_info *b, double tol,
                                   int same) {
  size_t i;
  assert_int_equal(spl_count(s), spl_count(t));
  for (i = 0; i < spl_count(s); i++)
    assert_near(spl_knots(s)[i], spl_knots(t)[i], tol);
  for (i = 0; i < 2 * spl_count(s); i++)
    assert_near(spl_points(s)[i], spl_points(t)[i], tol);
  assert_near(a->lambda, b->lambda, tol * (1.0 + fabs(b->lambda)));
  assert_near(a->dof, b->dof, tol * 10.0);
  if (!same) return;
  assert_true(a->residual == b->residual);
  assert_true(a->gcv == b->gcv);
  assert_true(a->cv == b->cv);
}

/* Repeated points under a chord-like parameterisation share a parameter
** value: the smoothing equals that of the implied repeated knots (the
** same knots, so bit for bit: by a given lambda, GCV and CV over every
** observation) and, at the same lambda, that of the pooled distinct points
** (the runs' counts as weights). */
static void repeated_points_are_ties (void **state) {
  const spl_param params[3] = {SPL_PARAM_CHORD, SPL_PARAM_CENTRIPETAL,
                               SPL_PARAM_POWER};
  const spl_smooth_mode modes[3] = {SPL_SMOOTH_LAMBDA, SPL_SMOOTH_GCV,
                                    SPL_SMOOTH_CV};
  const double wd[NDIS] = {1, 2, 1, 1, 3, 1};
  double p[2 * NREP], pd[2 * NDIS], k[NREP], kd[NDIS];
  size_t ip, im;
  (void)state;
  repeated_points(p, pd);
  for (ip = 0; ip < 3; ip++)
    for (im = 0; im < 3; im++) {
      spl_fit_opts o = spl_fit_opts_default(), ok, od;
      const spl_smooth_opts so = mode_opts(modes[im], 0.05, NULL);
      spl_smooth_opts sd = mode_opts(SPL_SMOOTH_LAMBDA, 0.0, wd);
      spl_smooth_info a, b, c;
      spl_spline *s, *t, *u;
      o.param = params[ip];
      o.alpha = 0.3;
      implied_knots(pd, &o, kd, k);
      ok = knots_opts(k);
      od = knots_opts(kd);
      s = smooth_ok(p, NREP, 2, &o, &so, &a);
      t = smooth_ok(p, NREP, 2, &ok, &so, &b);
      assert_same_smoothing(s, t, &a, &b, 0.0, 1);
      spl_free(t);
      sd.lambda = a.lambda;  /* the criteria count the observations */
      u = smooth_ok(pd, NDIS, 2, &od, &sd, &c);
      assert_same_smoothing(s, u, &a, &c, 1e-12, 0);
      assert_near(a.residual, c.residual, 1e-14);  /* runs without scatter */
      spl_free(s);
      spl_free(u);
    }
}

/* Lengths containing zeros are repeated knots: their running sums. */
static void zero_lengths_are_ties (void **state) {
  const double len[NREP - 1] = {0.5, 0.0, 1.25, 0.75, 2.0, 0.0, 0.0, 1.0};
  const double wd[NDIS] = {1, 2, 1, 1, 3, 1};
  double p[2 * NREP], pd[2 * NDIS], k[NREP], kd[NDIS];
  spl_fit_opts o = spl_fit_opts_default(), ok = knots_opts(k),
               od = knots_opts(kd);
  spl_smooth_opts so = mode_opts(SPL_SMOOTH_GCV, 0.0, NULL);
  spl_smooth_opts sd = mode_opts(SPL_SMOOTH_LAMBDA, 0.0, wd);
  spl_smooth_info a, b, c;
  spl_spline *s, *t, *u;
  size_t i, j = 1;
  (void)state;
  /* distinct positions, each repeat of a point moved off it a little:
  ** pooled, the means stand for them */
  repeated_points(p, pd);
  for (i = 0; i < NREP; i++) p[2 * i] += 0.01 * (double)(i % 2);
  o.param = SPL_PARAM_LENGTHS;
  o.lengths = len;
  k[0] = kd[0] = 0.0;
  for (i = 0; i + 1 < NREP; i++) {
    k[i + 1] = k[i] + len[i];
    if (len[i] != 0.0) kd[j++] = k[i + 1];
  }
  for (i = 0; i < NDIS; i++) {  /* the runs' means by hand */
    size_t r, cnt = 0;
    pd[2 * i] = pd[2 * i + 1] = 0.0;
    for (r = 0; r < NREP; r++)
      if (REPEAT_OF[r] == i) {
        pd[2 * i] += p[2 * r];
        pd[2 * i + 1] += p[2 * r + 1];
        cnt++;
      }
    pd[2 * i] /= (double)cnt;
    pd[2 * i + 1] /= (double)cnt;
  }
  s = smooth_ok(p, NREP, 2, &o, &so, &a);
  t = smooth_ok(p, NREP, 2, &ok, &so, &b);
  assert_same_smoothing(s, t, &a, &b, 0.0, 1);
  spl_free(t);
  sd.lambda = a.lambda;
  u = smooth_ok(pd, NDIS, 2, &od, &sd, &c);
  assert_same_smoothing(s, u, &a, &c, 1e-12, 0);
  spl_free(s);
  spl_free(u);
  so = mode_opts(SPL_SMOOTH_LAMBDA, 0.0, NULL);  /* the means' interpolant */
  sd = mode_opts(SPL_SMOOTH_LAMBDA, 0.0, wd);
  s = smooth_ok(p, NREP, 2, &o, &so, &a);
  u = smooth_ok(pd, NDIS, 2, &od, &sd, &c);
  for (i = 0; i < 2 * NDIS; i++)
    assert_near(spl_points(s)[i], pd[i], 1e-12);
  assert_true(isfinite(a.gcv));  /* n - tr A is the 3 repeats */
  spl_free(s);
  spl_free(u);
}

/* A closed chord-parameterised curve with a repeated point: as its implied
** knots (the closing point's chord from the copied first point). */
static void repeated_points_closed (void **state) {
  double p[2 * (NREP + 1)], pd[2 * (NDIS + 1)], k[NREP + 1], kd[NDIS + 1];
  spl_fit_opts o = spl_fit_opts_default(), ok = knots_opts(k);
  const spl_smooth_opts so = mode_opts(SPL_SMOOTH_GCV, 0.0, NULL);
  spl_smooth_info a, b;
  spl_spline *s, *t;
  spl_status st;
  size_t i;
  (void)state;
  repeated_points(p, pd);
  p[2 * NREP] = pd[2 * NDIS] = p[0];
  p[2 * NREP + 1] = pd[2 * NDIS + 1] = p[1];
  o.first.kind = o.last.kind = SPL_END_PERIODIC;
  ok.first.kind = ok.last.kind = SPL_END_PERIODIC;
  assert_int_equal(spl_knots_for(pd, NDIS + 1, 2, &o, kd, &st), SPL_OK);
  for (i = 0; i < NREP; i++) k[i] = kd[REPEAT_OF[i]];
  k[NREP] = kd[NDIS];
  s = smooth_ok(p, NREP + 1, 2, &o, &so, &a);
  t = smooth_ok(p, NREP + 1, 2, &ok, &so, &b);
  assert_int_equal(spl_count(s), NDIS + 1);
  assert_same_smoothing(s, t, &a, &b, 0.0, 1);
  spl_free(s);
  spl_free(t);
}

/* The fit still refuses a zero-length segment, with the same words; and
** smoothing refuses points that all share one parameter value. */
static void zero_length_refusals (void **state) {
  const double len[NREP - 1] = {0.5, 0.0, 1.25, 0.75, 2.0, 0.0, 0.0, 1.0};
  const double zeros[4] = {0, 0, 0, 0}, same[5] = {2, 2, 2, 2, 2};
  double p[2 * NREP], pd[2 * NDIS];
  spl_fit_opts o = spl_fit_opts_default();
  spl_smooth_opts so = mode_opts(SPL_SMOOTH_GCV, 0.0, NULL);
  spl_spline *s = NULL;
  spl_status st;
  (void)state;
  repeated_points(p, pd);
  assert_fails(spl_fit(p, NREP, 2, &o, NULL, NULL, &s, &st), st,
               SPL_EZEROLEN, "segment 2 has zero length: points 2 and 3 "
               "coincide");
  assert_null(s);
  o.param = SPL_PARAM_CENTRIPETAL;
  assert_fails(spl_fit(p, NREP, 2, &o, NULL, NULL, &s, &st), st,
               SPL_EZEROLEN, "segment 2 has zero length");
  o.param = SPL_PARAM_LENGTHS;
  o.lengths = len;
  assert_fails(spl_fit(p, NREP, 2, &o, NULL, NULL, &s, &st), st,
               SPL_EZEROLEN, "segment 2 has length 0: lengths must be "
               "positive and finite");
  o.param = SPL_PARAM_CHORD;
  smooth_fails(same, 5, &o, &so, SPL_EZEROLEN, SPL_FIELD_POINTS,
               "every segment has zero length (the points all coincide): "
               "the 5 points share one parameter value");
  o.param = SPL_PARAM_LENGTHS;
  o.lengths = zeros;
  smooth_fails(same, 5, &o, &so, SPL_EZEROLEN, SPL_FIELD_LENGTHS,
               "every segment has zero length (the lengths are all 0)");
  o.param = SPL_PARAM_UNIFORM;  /* never repeats: the constant */
  spl_free(smooth_ok(same, 5, 1, &o, &so, NULL));
}


/* The scratch for a chord-like parameterisation counts the pool (the
** points are not known when it is sized); lengths only with a 0, uniform
** never. A placed smoothing with it is the allocating one's. */
static void scratch_for_repeated_points (void **state) {
  const double len[NREP - 1] = {0.5, 0.0, 1.25, 0.75, 2.0, 0.0, 0.0, 1.0};
  const double pos[NREP - 1] = {1, 1, 1, 1, 1, 1, 1, 1};
  const spl_smooth_opts so = mode_opts(SPL_SMOOTH_GCV, 0.0, NULL);
  spl_fit_opts o = spl_fit_opts_default();
  const size_t bytes = spl_size(NREP, 2);
  const size_t need = spl_smooth_scratch_size_for(NREP, 2, &o, &so);
  double p[2 * NREP], pd[2 * NDIS];
  double *mem = (double *)malloc(bytes), *scratch = (double *)malloc(need);
  spl_smooth_info info;
  spl_spline *pl = NULL, *s;
  spl_status st;
  size_t j;
  (void)state;
  repeated_points(p, pd);
  assert_true(need > spl_smooth_scratch_size(NREP, 2, &o));
  assert_int_equal(spl_smooth_scratch_size_for(NREP, 2, NULL, &so), need);
  assert_int_equal(spl_place(mem, bytes, NREP, 2, &pl, &st), SPL_OK);
  memcpy(spl_points_buffer(pl), p, sizeof p);
  assert_int_equal(spl_smooth_solve(pl, &o, &so, scratch, need, &info, &st),
                   SPL_OK);
  s = smooth_ok(p, NREP, 2, &o, &so, NULL);
  assert_int_equal(spl_count(pl), NDIS);
  for (j = 0; j < 2 * NDIS; j++)
    assert_true(spl_points(pl)[j] == spl_points(s)[j]);
  spl_free(s);
  o.param = SPL_PARAM_LENGTHS;
  o.lengths = len;
  assert_int_equal(spl_smooth_scratch_size_for(NREP, 2, &o, &so), need);
  o.lengths = pos;
  assert_int_equal(spl_smooth_scratch_size_for(NREP, 2, &o, &so),
                   spl_smooth_scratch_size(NREP, 2, &o));
  o.param = SPL_PARAM_UNIFORM;
  assert_int_equal(spl_smooth_scratch_size_for(NREP, 2, &o, &so),
                   spl_smooth_scratch_size(NREP, 2, &o));
  free(scratch);
  free(mem);
}


static void measured_data_against_45_digits (void **state) {
  size_t i, j;
  (void)state;
  for (i = 0; i < TIED_CASES; i++) {
    const tied_case *c = &tied_cases[i];
    const spl_fit_opts o = knots_opts(c->x);
    spl_smooth_opts so = mode_opts(SPL_SMOOTH_LAMBDA, c->lambda, NULL);
    spl_smooth_info info;
    spl_spline *s = smooth_ok(c->y, c->n, 1, &o, &so, &info);
    print_message("  case %s\n", c->name);
    assert_int_equal(spl_count(s), c->m);
    for (j = 0; j < c->m; j++)
      assert_near(spl_points(s)[j], c->value[j], 1e-12 * c->scale);
    assert_near(info.dof, c->dof, 1e-11);
    assert_rel(info.gcv, c->gcv, 1e-11);
    assert_rel(info.cv, c->cv, 1e-11);
    assert_rel(info.residual, c->residual, 1e-11);
    spl_free(s);
    so = mode_opts(SPL_SMOOTH_DOF, c->dof_target, NULL);  /* dof = k */
    spl_free(smooth_ok(c->y, c->n, 1, &o, &so, &info));
    assert_near(info.dof, c->dof_target, 1e-9);
    assert_rel(info.lambda, c->dof_lambda, 1e-8);
    so = mode_opts(SPL_SMOOTH_CV, 0.0, NULL);  /* CV's minimum */
    spl_free(smooth_ok(c->y, c->n, 1, &o, &so, &info));
    print_message("    cv: lambda %.10g (reference %.10g), cv %.15g (%.15g)"
                  "\n", info.lambda, c->cv_lambda, info.cv, c->cv_min);
    assert_true(info.cv <= c->cv_min * (1.0 + 1e-10));
    assert_rel(info.lambda, c->cv_lambda, 2e-3);
  }
}


int main (void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(tied_equals_pooled),
    cmocka_unit_test(weightless_run_is_a_knot),
    cmocka_unit_test(tied_vector_and_closed),
    cmocka_unit_test(tied_minimises_the_full_objective),
    cmocka_unit_test(gcv_and_cv_over_observations),
    cmocka_unit_test(dof_is_met),
    cmocka_unit_test(lambda_zero_interpolates_the_means),
    cmocka_unit_test(cv_choice_against_a_scan),
    cmocka_unit_test(tie_tolerance),
    cmocka_unit_test(fit_says_smooth_takes_them),
    cmocka_unit_test(placed_tied),
    cmocka_unit_test(memory_of_tied_smoothing),
    cmocka_unit_test(bad_tied_input),
    cmocka_unit_test(repeated_points_are_ties),
    cmocka_unit_test(zero_lengths_are_ties),
    cmocka_unit_test(repeated_points_closed),
    cmocka_unit_test(zero_length_refusals),
    cmocka_unit_test(scratch_for_repeated_points),
    cmocka_unit_test(measured_data_against_45_digits),
  };
  return cmocka_run_group_tests_name("ties", tests, NULL, NULL);
}
