/*
** test_bezier.c -- Bezier control points both ways: every rule under every
** end condition it takes gives control points whose Bezier curve (de
** Casteljau, written here) is the spline, and those control points give
** back the same spline and the same control points; hand-made segments
** with a corner are traced exactly, the corner kept; every bad input.
*/
#include <stdlib.h>

#include "helpers.h"

/* A closed loop (the last point is the first), so periodic ends apply. */
static const double loop[] = {0, 0, 2, 1, 3, 3, 1, 4, -1, 2.5, -1.5, 1,
                              0, 0};
#define NLOOP 7


/* The Bezier curve of four control points B (each d doubles) at u, by de
** Casteljau's repeated interpolation. */
static void casteljau (const double *B, size_t d, double u, double *out) {
  double w[4 * 8];
  size_t r, i, j;
  memcpy(w, B, 4 * d * sizeof(double));
  for (r = 3; r > 0; r--)
    for (i = 0; i < r; i++)
      for (j = 0; j < d; j++)
        w[i * d + j] = (1 - u) * w[i * d + j] + u * w[(i + 1) * d + j];
  memcpy(out, w, d * sizeof(double));
}


/* Every segment of s agrees with the Bezier curve of its control points
** at 9 parameters each. */
static void assert_traces (const spl_spline *s, const double *ctrl,
                           double tol) {
  const double *T = spl_knots(s);
  const size_t n = spl_count(s), d = spl_dim(s);
  size_t k, i, j;
  for (k = 0; k + 1 < n; k++)
    for (i = 0; i <= 8; i++) {
      const double u = i / 8.0;
      double p[8], q[8];
      eval_ok(s, i == 8 ? T[k + 1] : T[k] + u * (T[k + 1] - T[k]), 0, p);
      casteljau(ctrl + 4 * k * d, d, u, q);
      for (j = 0; j < d; j++) assert_near(p[j], q[j], tol);
    }
}


static void round_trip (const spl_spline *s) {
  const size_t n = spl_count(s), d = spl_dim(s);
  double *ctrl = (double *)malloc(4 * (n - 1) * d * sizeof(double));
  double *back = (double *)malloc(4 * (n - 1) * d * sizeof(double));
  spl_bezier_opts o = spl_bezier_opts_default();
  spl_spline *b = NULL;
  spl_status st;
  size_t i;
  assert_int_equal(spl_bezier(s, ctrl, NULL), SPL_OK);
  assert_traces(s, ctrl, 1e-13);
  o.knots = spl_knots(s);
  o.periodic = spl_end_of(s, 0) == SPL_END_PERIODIC;
  if (spl_from_bezier(ctrl, n - 1, d, &o, NULL, NULL, &b, &st) != SPL_OK) {
    print_error("from_bezier: %s\n", st.message);
    fail();
  }
  assert_int_equal(spl_bezier(b, back, NULL), SPL_OK);
  for (i = 0; i < 4 * (n - 1) * d; i++) assert_near(back[i], ctrl[i], 1e-14);
  for (i = 0; i < n; i++) assert_true(spl_knots(b)[i] == spl_knots(s)[i]);
  for (i = 0; i < n * d; i++)
    assert_true(spl_points(b)[i] == spl_points(s)[i]);
  /* the tangents the segments use: leaving points 1..n-1, arriving at
  ** 2..n */
  for (i = 0; i < (n - 1) * d; i++) {
    assert_near(spl_tangents_out(b)[i], spl_tangents_out(s)[i], 1e-13);
    assert_near(spl_tangents_in(b)[i + d], spl_tangents_in(s)[i + d], 1e-13);
  }
  assert_int_equal(spl_rule_of(b), SPL_RULE_GIVEN);
  assert_int_equal(spl_param_of(b), SPL_PARAM_KNOTS);
  spl_free(b);
  free(ctrl);
  free(back);
}


static void round_trips_every_rule_and_end (void **state) {
  static const double v[2] = {1.0, -0.5};
  int r, kind, fitted = 0;
  (void)state;
  for (r = 0; spl_rule_info_of((spl_rule)r) != NULL; r++)
    for (kind = 0; spl_end_info_of((spl_end_kind)kind) != NULL; kind++) {
      spl_fit_opts o = spl_fit_opts_default();
      const double *tan[2];
      spl_spline *s = NULL;
      double given[2 * NLOOP], given_in[2 * NLOOP];
      size_t i;
      for (i = 0; i < 2 * NLOOP; i++) {
        given[i] = cos((double)i);
        given_in[i] = sin((double)i);
      }
      tan[0] = given;
      tan[1] = given_in;
      o.rule = (spl_rule)r;
      o.first.kind = o.last.kind = (spl_end_kind)kind;
      o.first.value = o.last.value = v;
      o.first.a = o.last.a = 2.0;
      o.first.b = o.last.b = 1.0;
      o.tension = 0.25;
      o.continuity = 0.5;  /* KB: split tangents, corners at every point */
      o.bias = -0.25;
      o.tangents = tan[0];
      o.tangents_in = tan[1];
      if (spl_fit(loop, NLOOP, 2, &o, NULL, NULL, &s, NULL) != SPL_OK)
        continue;  /* an end this rule does not take */
      fitted++;
      round_trip(s);
      spl_free(s);
    }
  assert_true(fitted >= 9 + 2 * 5);  /* every rule, C2/FD/CR... every end */
}


static void round_trips_params_and_dimensions (void **state) {
  static const double line[] = {0, 1, 0.5, 4, 2, 2, 3, -1};
  spl_fit_opts o = spl_fit_opts_default();
  spl_spline *s;
  (void)state;
  o.param = SPL_PARAM_CENTRIPETAL;
  s = fit_ok(loop, NLOOP - 1, 2, &o);
  round_trip(s);
  spl_free(s);
  o.param = SPL_PARAM_UNIFORM;
  o.t0 = -3.0;
  s = fit_ok(line, 8, 1, &o);  /* 1-D */
  round_trip(s);
  spl_free(s);
  o.param = SPL_PARAM_CHORD;
  s = fit_ok(line, 2, 4, &o);  /* one segment in 4-D */
  round_trip(s);
  spl_free(s);
}


/* Two segments meeting at a corner: (0,0) -> (3,0) leaving along +x with
** handles a third of the way, then (3,0) -> (3,3) leaving along +y. */
static const double corner[] = {0, 0, 1, 0, 2, 0, 3, 0,
                                3, 0, 3, 1, 2, 3, 3, 3};


static void traces_given_segments (void **state) {
  static const double knots[] = {0.0, 0.5, 2.0};
  spl_bezier_opts o = spl_bezier_opts_default();
  spl_spline *s;
  spl_status st;
  double back[16];
  size_t i;
  (void)state;
  assert_int_equal(spl_from_bezier(corner, 2, 2, NULL, NULL, NULL, &s, &st),
                   SPL_OK);
  assert_true(spl_knots(s)[0] == 0.0 && spl_knots(s)[2] == 2.0);
  assert_traces(s, corner, 1e-15);
  /* the corner: arriving along +x at 3 units per unit t, leaving along +y */
  assert_near(spl_tangents_in(s)[2], 3.0, 1e-15);
  assert_near(spl_tangents_in(s)[3], 0.0, 1e-15);
  assert_near(spl_tangents_out(s)[2], 0.0, 1e-15);
  assert_near(spl_tangents_out(s)[3], 3.0, 1e-15);
  spl_free(s);
  o.knots = knots;
  assert_int_equal(spl_from_bezier(corner, 2, 2, &o, NULL, NULL, &s, &st),
                   SPL_OK);
  assert_traces(s, corner, 1e-15);
  assert_int_equal(spl_bezier(s, back, NULL), SPL_OK);
  for (i = 0; i < 16; i++) assert_near(back[i], corner[i], 1e-15);
  spl_free(s);
}


/* A closed loop of two segments made periodic, in placed memory. */
static void periodic_in_placed_memory (void **state) {
  static const double lens[] = {0, 0, 1, 1, 2, 1, 3, 0,
                                3, 0, 2, -1, 1, -1, 0, 0};
  spl_bezier_opts o = spl_bezier_opts_default();
  const size_t bytes = spl_size(3, 2);
  void *mem = malloc(bytes);  /* aligned for any type */
  spl_spline *s;
  spl_status st;
  double p[2];
  (void)state;
  o.periodic = 1;
  assert_int_equal(spl_place(mem, bytes, 3, 2, &s, NULL), SPL_OK);
  assert_int_equal(spl_bezier_solve(s, lens, 2, &o, &st), SPL_OK);
  assert_int_equal(spl_end_of(s, 0), SPL_END_PERIODIC);
  assert_traces(s, lens, 1e-15);
  {
    double q[2];
    eval_ok(s, 2.5, 0, p);  /* wraps to 0.5 */
    casteljau(lens, 2, 0.5, q);
    assert_near(p[0], q[0], 1e-15);
    assert_near(p[1], q[1], 1e-15);
  }
  /* the wrap's tangents: arriving at point 1 is the last segment's */
  assert_near(spl_tangents_in(s)[0], -3.0, 1e-15);
  assert_near(spl_tangents_in(s)[1], 3.0, 1e-15);
  assert_fails(spl_bezier_solve(s, lens, 3, &o, &st), st, SPL_EARG,
               "3 segments need a spline of 4 points, not 3");
  assert_int_equal(spl_is_solved(s), 0);
  free(mem);
}


static void *no_memory (void *ud, void *ptr, size_t osize, size_t nsize) {
  (void)ud; (void)osize;
  if (nsize == 0) { free(ptr); return NULL; }
  return NULL;
}


static void bad_input (void **state) {
  static const double bad_knots[] = {0.0, 1.0, 1.0};
  double gap[16], ctrl[16];
  spl_bezier_opts o = spl_bezier_opts_default();
  spl_spline *s = NULL;
  spl_status st;
  (void)state;
  memcpy(gap, corner, sizeof gap);
  gap[9] = 0.25;  /* segment 2 starts at (3, 0.25) */
  assert_fails(spl_from_bezier(gap, 2, 2, NULL, NULL, NULL, &s, &st), st,
               SPL_EARG, "segments 1 and 2 do not join: a gap of 0.25 in "
               "coordinate 2 (0 to 0.25)");
  assert_true(s == NULL);
  assert_int_equal(st.field, SPL_FIELD_POINTS);
  assert_int_equal(st.item, SPL_ITEM_SEGMENT);
  assert_int_equal(st.index, 0);
  assert_int_equal(st.coord, 1);
  assert_true(st.value == 0.25);
  o.tol = 0.25;  /* accepted: the knot is segment 2's start */
  assert_int_equal(spl_from_bezier(gap, 2, 2, &o, NULL, NULL, &s, &st),
                   SPL_OK);
  assert_true(spl_points(s)[3] == 0.25);
  spl_free(s);
  o.tol = 0.0;
  o.periodic = 1;
  assert_fails(spl_from_bezier(corner, 2, 2, &o, NULL, NULL, &s, &st), st,
               SPL_EARG, "segments 2 and 1 do not join: a gap of -3 in "
               "coordinate 1 (3 to 0)");
  o = spl_bezier_opts_default();
  o.tol = -1.0;
  assert_fails(spl_from_bezier(corner, 2, 2, &o, NULL, NULL, &s, &st), st,
               SPL_EARG, "tolerance must be finite and >= 0 (got -1)");
  o.tol = NAN;
  assert_fails(spl_from_bezier(corner, 2, 2, &o, NULL, NULL, &s, &st), st,
               SPL_EARG, "tolerance");
  o = spl_bezier_opts_default();
  o.extrapolate = (spl_extrap)99;
  assert_fails(spl_from_bezier(corner, 2, 2, &o, NULL, NULL, &s, &st), st,
               SPL_EARG, "unknown extrapolation 99");
  o = spl_bezier_opts_default();
  o.knots = bad_knots;
  assert_fails(spl_from_bezier(corner, 2, 2, &o, NULL, NULL, &s, &st), st,
               SPL_EKNOTS, "");
  memcpy(ctrl, corner, sizeof ctrl);
  ctrl[5] = NAN;
  assert_fails(spl_from_bezier(ctrl, 2, 2, NULL, NULL, NULL, &s, &st), st,
               SPL_ENONFINITE, "segment 1, control point 2, coordinate 2 is "
               "not finite");
  ctrl[5] = 0.0;
  ctrl[13] = HUGE_VAL;
  assert_fails(spl_from_bezier(ctrl, 2, 2, NULL, NULL, NULL, &s, &st), st,
               SPL_ENONFINITE, "segment 2, control point 2, coordinate 2");
  /* handles near the largest coordinate over a tiny knot span overflow */
  ctrl[13] = 1e300;
  o.knots = NULL;
  {
    static const double tiny[] = {0.0, 1e-300, 2e-300};
    o.knots = tiny;
    assert_fails(spl_from_bezier(ctrl, 2, 2, &o, NULL, NULL, &s, &st), st,
                 SPL_ENONFINITE, "");
  }
  assert_fails(spl_from_bezier(corner, 0, 2, NULL, NULL, NULL, &s, &st), st,
               SPL_EARG, "at least one segment is needed");
  assert_fails(spl_from_bezier(NULL, 2, 2, NULL, NULL, NULL, &s, &st), st,
               SPL_EARG, "ctrl must not be NULL");
  assert_fails(spl_from_bezier(corner, 2, 2, NULL, NULL, NULL, NULL, &st), st,
               SPL_EARG, "must not be NULL");
  assert_int_equal(spl_from_bezier(gap, 2, 2, NULL, NULL, NULL, &s, NULL),
                   SPL_EARG);  /* no status: the code alone */
  assert_true(s == NULL);
  assert_fails(spl_from_bezier(corner, 2, 0, NULL, NULL, NULL, &s, &st), st,
               SPL_EARG, "");
  assert_fails(spl_from_bezier(corner, 2, 2, NULL, no_memory, NULL, &s, &st),
               st, SPL_ENOMEM, "out of memory");
  assert_fails(spl_bezier(NULL, ctrl, &st), st, SPL_EARG, "");
  assert_fails(spl_bezier_solve(NULL, corner, 2, NULL, &st), st, SPL_EARG,
               "spline is NULL");
  assert_int_equal(spl_from_bezier(corner, 2, 2, NULL, NULL, NULL, &s, &st),
                   SPL_OK);
  assert_fails(spl_bezier(s, NULL, &st), st, SPL_EARG,
               "ctrl must not be NULL");
  assert_fails(spl_bezier_solve(s, NULL, 2, NULL, &st), st, SPL_EARG,
               "ctrl must not be NULL");
  assert_fails(spl_bezier(s, ctrl, &st), st, SPL_ESTATE, "");
  spl_free(s);
}


int main (void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(round_trips_every_rule_and_end),
    cmocka_unit_test(round_trips_params_and_dimensions),
    cmocka_unit_test(traces_given_segments),
    cmocka_unit_test(periodic_in_placed_memory),
    cmocka_unit_test(bad_input),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
