/*
** test_tess.c -- tessellation: samples evenly spaced in arc length, a
** polyline within its tolerance (and the tolerance's floor), a split into
** two splines that trace the curve, ribbons at half the width from the
** curve, closed ribbons that repeat their first points; every bad input.
*/
#include <stdlib.h>

#include "helpers.h"

#define PI 3.141592653589793

static const double path[] = {0, 0, 1, 2, 3, 3, 4, 1, 6, 0, 7, 2, 7.5, 4};


static double seg_dist (const double *p, const double *a, const double *b,
                        size_t d) {
  double ab = 0.0, ll = 0.0, u, r = 0.0;
  size_t j;
  for (j = 0; j < d; j++) {
    ab += (b[j] - a[j]) * (p[j] - a[j]);
    ll += (b[j] - a[j]) * (b[j] - a[j]);
  }
  u = ll > 0.0 ? fmax(0.0, fmin(1.0, ab / ll)) : 0.0;
  for (j = 0; j < d; j++) r += pow(a[j] + u * (b[j] - a[j]) - p[j], 2);
  return sqrt(r);
}


static void samples_by_length (void **state) {
  spl_spline *s = fit_ok(path, 7, 2, NULL);
  double cum[7], ts[11], pts[22], len;
  spl_status st;
  size_t i;
  (void)state;
  assert_int_equal(spl_length_table(s, cum, NULL), SPL_OK);
  assert_int_equal(spl_sample_length(s, cum, 11, ts, pts, NULL), SPL_OK);
  assert_true(pts[0] == 0.0 && pts[1] == 0.0);
  assert_true(pts[20] == 7.5 && pts[21] == 4.0);
  assert_true(ts[10] == spl_knots(s)[6]);
  for (i = 0; i < 11; i++) {
    double p[2];
    assert_int_equal(spl_length(s, 0.0, ts[i], &len, NULL), SPL_OK);
    assert_near(len, cum[6] * (double)i / 10.0, 1e-11);
    eval_ok(s, ts[i], 0, p);
    if (i < 10) assert_true(p[0] == pts[2 * i] && p[1] == pts[2 * i + 1]);
  }
  assert_int_equal(spl_sample_length(s, cum, 5, NULL, pts, NULL), SPL_OK);
  assert_int_equal(spl_sample_length(s, cum, 5, ts, NULL, NULL), SPL_OK);
  assert_fails(spl_sample_length(s, cum, 1, ts, pts, &st), st, SPL_EARG,
               "m must be >= 2, got 1");
  assert_fails(spl_sample_length(s, NULL, 5, ts, pts, &st), st, SPL_EARG,
               "cum must not be NULL");
  spl_free(s);
}


static void flatten_within_the_tolerance (void **state) {
  spl_fit_opts o = spl_fit_opts_default();
  spl_spline *s;
  spl_status st;
  double tols[3] = {0.1, 0.01, 1e-4};
  size_t prev = 0;
  int c;
  (void)state;
  o.rule = SPL_RULE_KB;
  o.continuity = -0.3;
  s = fit_ok(path, 7, 2, &o);
  for (c = 0; c < 3; c++) {
    size_t count, count2, i, k;
    double *pts, *ts;
    assert_int_equal(spl_flatten(s, tols[c], NULL, NULL, 0, &count, NULL),
                     SPL_OK);
    assert_true(count > prev);
    prev = count;
    pts = (double *)malloc(2 * count * sizeof(double));
    ts = (double *)malloc(count * sizeof(double));
    assert_non_null(pts);
    assert_non_null(ts);
    assert_int_equal(spl_flatten(s, tols[c], ts, pts, count, &count2, NULL),
                     SPL_OK);
    assert_int_equal(count, count2);
    assert_true(pts[0] == 0.0 && pts[1] == 0.0 && ts[0] == 0.0);
    assert_true(pts[2 * count - 2] == 7.5 && pts[2 * count - 1] == 4.0);
    for (i = 0; i < count; i++) {  /* the points are the curve's, at ts */
      double p[2];
      if (i > 0) assert_true(ts[i] > ts[i - 1]);
      eval_ok(s, ts[i], 0, p);
      assert_near(p[0], pts[2 * i], 1e-12);
      assert_near(p[1], pts[2 * i + 1], 1e-12);
    }
    for (k = 0; k <= 4000; k++) {  /* every point of the curve within tol */
      double p[2], best = INFINITY, t0, t1;
      spl_domain(s, &t0, &t1);
      eval_ok(s, t0 + (t1 - t0) * (double)k / 4000.0, 0, p);
      for (i = 0; i + 1 < count; i++)
        best = fmin(best, seg_dist(p, pts + 2 * i, pts + 2 * i + 2, 2));
      assert_true(best <= tols[c] * (1 + 1e-9));
    }
    free(pts);
    free(ts);
  }
  {
    size_t count;
    assert_fails(spl_flatten(s, 0.0, NULL, NULL, 0, &count, &st), st, SPL_EARG,
                 "tolerance must be a positive number, got 0");
    assert_fails(spl_flatten(s, INFINITY, NULL, NULL, 0, &count, &st), st,
                 SPL_EARG, "tolerance must be a positive number, got inf");
    assert_fails(spl_flatten(s, 1e-300, NULL, NULL, 0, &count, &st), st,
                 SPL_EARG, "tolerance 1e-300 is below the smallest this curve "
                 "allows, 8.5e-10: 1e-10 of its size");
    assert_int_equal(st.field, SPL_FIELD_TOLERANCE);
    assert_fails(spl_flatten(s, 0.1, NULL, NULL, 0, NULL, &st), st, SPL_EARG,
                 "count must not be NULL");
  }
  spl_free(s);
}


static void split_traces_the_curve (void **state) {
  spl_fit_opts o = spl_fit_opts_default();
  spl_spline *s;
  const double *T;
  double where[4];
  int w;
  (void)state;
  o.rule = SPL_RULE_KB;
  o.continuity = -0.3;  /* arriving and leaving tangents differ */
  s = fit_ok(path, 7, 2, &o);
  T = spl_knots(s);
  where[0] = 3.3;
  where[1] = T[2];
  where[2] = 0.01;
  where[3] = T[6] - 0.01;
  for (w = 0; w < 4; w++) {
    const double t = where[w];
    size_t bl, br, i;
    void *ml, *mr;
    spl_spline *l, *r;
    double lt0, lt1, rt0, rt1;
    assert_int_equal(spl_split_size(s, t, &bl, &br, NULL), SPL_OK);
    ml = malloc(bl);
    mr = malloc(br);
    assert_non_null(ml);
    assert_non_null(mr);
    assert_int_equal(spl_split(s, t, ml, bl, mr, br, &l, &r, NULL), SPL_OK);
    spl_domain(l, &lt0, &lt1);
    spl_domain(r, &rt0, &rt1);
    assert_true(lt0 == T[0] && lt1 == t && rt0 == t && rt1 == T[6]);
    assert_int_equal(spl_rule_of(l), SPL_RULE_GIVEN);
    assert_int_equal(spl_param_of(r), SPL_PARAM_KNOTS);
    for (i = 0; i <= 60; i++) {
      double a[2], b[2];
      const double x = T[0] + (t - T[0]) * (double)i / 60.0;
      const double y = t + (T[6] - t) * (double)i / 60.0;
      int order;
      for (order = 0; order < 2; order++) {
        eval_ok(l, x, order, a);
        eval_ok(s, x, order, b);
        if (order == 0 || i < 60 || w != 1) {  /* (at a knot: one-sided) */
          assert_near(a[0], b[0], 1e-12);
          assert_near(a[1], b[1], 1e-12);
        }
        eval_ok(r, y, order, a);
        eval_ok(s, y, order, b);
        assert_near(a[0], b[0], 1e-12);
        assert_near(a[1], b[1], 1e-12);
      }
    }
    assert_int_equal(spl_count(l) + spl_count(r), 7 + (w == 1 ? 1 : 2));
    free(ml);
    free(mr);
  }
  {
    spl_status st;
    size_t bl, br;
    char small[64];
    double mem[512];
    spl_spline *l, *r;
    assert_fails(spl_split_size(s, T[0], &bl, &br, &st), st, SPL_EDOMAIN,
                 "t must lie inside the domain (0, ");
    assert_fails(spl_split_size(s, NAN, &bl, &br, &st), st, SPL_EDOMAIN,
                 "got nan");
    assert_fails(spl_split(s, 3.0, small, sizeof small, mem, sizeof mem, &l,
                           &r, &st), st, SPL_ESIZE, "too small");
    assert_null(l);
    assert_fails(spl_split(s, 3.0, mem, sizeof mem, mem, sizeof mem, NULL, &r,
                           &st), st, SPL_EARG, "left must not be NULL");
  }
  spl_free(s);
}


/* The ribbon's edges lie half the width from the curve, on either side,
** across the tangent; a closed one repeats its first points. */
static void ribbons (void **state) {
  enum { N = 25 };
  double p[3 * N], cum[N];
  spl_fit_opts o = spl_fit_opts_default();
  spl_spline *s;
  spl_status st;
  int dim;
  size_t i;
  (void)state;
  for (i = 0; i < N; i++) {  /* a closed, climbing and falling track */
    const double a = 2 * PI * (double)i / (N - 1);
    p[3 * i] = 10 * cos(a);
    p[3 * i + 1] = 6 * sin(a);
    p[3 * i + 2] = sin(3 * a);
  }
  o.first.kind = o.last.kind = SPL_END_PERIODIC;
  for (dim = 2; dim <= 3; dim++) {
    double q[3 * N];
    size_t count, count2, j;
    double *ts, *left, *right;
    for (i = 0; i < N; i++)
      for (j = 0; j < (size_t)dim; j++) q[i * dim + j] = p[3 * i + j];
    s = fit_ok(q, N, (size_t)dim, &o);
    assert_int_equal(spl_length_table(s, cum, NULL), SPL_OK);
    assert_int_equal(spl_ribbon(s, cum, 2.0, 1e-3, NULL, NULL, NULL, NULL, 0,
                                &count, NULL), SPL_OK);
    ts = (double *)malloc(count * sizeof(double));
    left = (double *)malloc(3 * count * sizeof(double));
    right = (double *)malloc(3 * count * sizeof(double));
    assert_non_null(ts);
    assert_non_null(left);
    assert_non_null(right);
    assert_int_equal(spl_ribbon(s, cum, 2.0, 1e-3, NULL, ts, left, right,
                                count, &count2, NULL), SPL_OK);
    assert_int_equal(count, count2);
    for (i = 0; i < count; i++) {
      double P[3] = {0, 0, 0}, v[3] = {0, 0, 0}, dl = 0, dr = 0, across = 0;
      double side = 0.0;
      eval_ok(s, ts[i], 0, P);
      eval_ok(s, ts[i], 1, v);
      for (j = 0; j < (size_t)dim; j++) {
        dl += pow(left[i * dim + j] - P[j], 2);
        dr += pow(right[i * dim + j] - P[j], 2);
        across += (left[i * dim + j] - right[i * dim + j]) * v[j];
      }
      assert_near(sqrt(dl), 1.0, 1e-12);
      assert_near(sqrt(dr), 1.0, 1e-12);
      assert_near(across, 0.0, 1e-12);
      if (dim == 2) {  /* left of the direction of travel */
        side = v[0] * (left[2 * i + 1] - P[1]) - v[1] * (left[2 * i] - P[0]);
        assert_true(side > 0.0);
      }
      else assert_true(left[3 * i + 2] - P[2] < 0.9);  /* not straight up */
    }
    for (j = 0; j < (size_t)dim; j++) {  /* closed: the first points again */
      assert_true(left[(count - 1) * dim + j] == left[j]);
      assert_true(right[(count - 1) * dim + j] == right[j]);
    }
    assert_fails(spl_ribbon(s, cum, 0.0, 1e-3, NULL, ts, left, right, count,
                            &count2, &st), st, SPL_EARG,
                 "width must be a positive number, got 0");
    assert_int_equal(st.field, SPL_FIELD_WIDTH);
    assert_fails(spl_ribbon(s, cum, -1.0, 1e-3, NULL, ts, left, right, count,
                            &count2, &st), st, SPL_EARG, "got -1");
    assert_fails(spl_ribbon(s, cum, 1.0, 0.0, NULL, ts, left, right, count,
                            &count2, &st), st, SPL_EARG,
                 "tolerance must be a positive number");
    assert_fails(spl_ribbon(s, cum, 1.0, 1e-3, NULL, NULL, left, right,
                            count, &count2, &st), st, SPL_EARG,
                 "ts must not be NULL");
    free(ts);
    free(left);
    free(right);
    spl_free(s);
  }
  {  /* a 3-D ribbon with up = z lies flat: the edges level with the curve */
    static const double flat[] = {0, 0, 0, 4, 0, 0, 4, 4, 0, 8, 4, 0};
    const double up[3] = {0, 0, 1};
    spl_frame_opts fo;
    double ts[400], left[1200], right[1200];
    size_t count;
    s = fit_ok(flat, 4, 3, NULL);
    memset(&fo, 0, sizeof fo);
    fo.up = up;
    assert_int_equal(spl_ribbon(s, NULL, 1.0, 1e-2, &fo, ts, left, right, 400,
                                &count, NULL), SPL_OK);
    assert_true(count > 4 && count <= 400);
    for (i = 0; i < count; i++) {
      double v[3];
      eval_ok(s, ts[i], 1, v);
      assert_near(left[3 * i + 2], 0.0, 1e-15);
      /* left of forward with z up: z x T is the left */
      assert_true((left[3 * i] - right[3 * i]) * -v[1]
                  + (left[3 * i + 1] - right[3 * i + 1]) * v[0] > 0);
    }
    spl_free(s);
  }
}


int main (void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(samples_by_length),
    cmocka_unit_test(flatten_within_the_tolerance),
    cmocka_unit_test(split_traces_the_curve),
    cmocka_unit_test(ribbons),
  };
  return cmocka_run_group_tests_name("tess", tests, NULL, NULL);
}
