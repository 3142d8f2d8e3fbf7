/*
** test_errors.c -- every bad input gets its code and a message that names
** what and where; a failed fit leaves nothing behind.
*/
#include <stdio.h>

#include "helpers.h"

static const double good[] = {0, 0, 1, 1, 2, 0, 3, 1};  /* 4 points, d = 2 */


/* spl_fit that must fail with want and a message containing part. */
static void fit_fails (const double *p, size_t n, size_t d,
                       const spl_fit_opts *o, spl_code want,
                       const char *part) {
  spl_spline *s = (spl_spline *)&s;  /* non-NULL: must be reset */
  spl_status st;
  memset(&st, 0, sizeof st);
  assert_fails(spl_fit(p, n, d, o, NULL, NULL, &s, &st), st, want, part);
  assert_null(s);
}


static void bad_sizes (void **state) {
  (void)state;
  fit_fails(good, 1, 2, NULL, SPL_EARG, "need n >= 2 points");
  fit_fails(good, 4, 0, NULL, SPL_EARG, "d = 0");
  fit_fails(NULL, 4, 2, NULL, SPL_EARG, "must not be NULL");
  assert_int_equal(spl_size(1, 2), 0);
  assert_int_equal(spl_size(4, 0), 0);
  assert_int_equal(spl_size((size_t)-1 / 8, 3), 0);  /* overflow */
  fit_fails(good, (size_t)-1 / 16, 2, NULL, SPL_ESIZE, "overflow size_t");
}


static void non_finite_coordinates (void **state) {
  double p[8];
  (void)state;
  memcpy(p, good, sizeof p);
  p[5] = NAN;
  fit_fails(p, 4, 2, NULL, SPL_ENONFINITE,
            "point 3, coordinate 2 is not finite (nan)");
  p[5] = -INFINITY;
  fit_fails(p, 4, 2, NULL, SPL_ENONFINITE,
            "point 3, coordinate 2 is not finite (-inf)");
}


/* The check reads the coordinates in blocks of 64: the first bad one is
** named wherever it lies (either side of a block's edge, in the last and
** partial block, with another bad one later in its block or after it),
** its point and coordinate counted from 1 for d = 1, 2, 3 and 5. */
static void the_first_bad_coordinate_in_any_block (void **state) {
  enum { N = 100 };
  static const size_t dims[] = {1, 2, 3, 5};
  static const size_t where[] = {0, 62, 63, 64, 65, 127, 128, 190, 191};
  double p[5 * N], bad[2] = {0.0, 0.0};
  char msg[96];
  size_t a, b, i, w;
  (void)state;
  bad[0] = NAN;
  bad[1] = 1e308;  /* beyond DBL_MAX / 16: "too large" */
  for (a = 0; a < sizeof dims / sizeof dims[0]; a++) {
    const size_t d = dims[a], count = N * d;
    for (w = 0; w < sizeof where / sizeof where[0]; w++)
      for (b = 0; b < 2; b++) {
        const size_t at = where[w] < count ? where[w] : count - 1;
        for (i = 0; i < count; i++) p[i] = (double)(i / d) + 0.5 * (double)(i % d);
        p[at] = bad[b];
        if (at + 1 < count) p[at + 1] = NAN;            /* in its block */
        if (at + 70 < count) p[at + 70] = -INFINITY;    /* in a later one */
        if (b == 0)
          snprintf(msg, sizeof msg, "point %zu, coordinate %zu is not "
                   "finite (nan)", at / d + 1, at % d + 1);
        else
          snprintf(msg, sizeof msg, "point %zu, coordinate %zu (1e+308) is "
                   "too large", at / d + 1, at % d + 1);
        fit_fails(p, N, d, NULL, SPL_ENONFINITE, msg);
      }
  }
}


static void zero_length_segments (void **state) {
  static const double dup[] = {0, 0, 1, 1, 1, 1, 3, 1};
  spl_fit_opts o = spl_fit_opts_default();
  (void)state;
  fit_fails(dup, 4, 2, &o, SPL_EZEROLEN,
            "segment 2 has zero length: points 2 and 3 coincide");
  o.param = SPL_PARAM_CENTRIPETAL;
  fit_fails(dup, 4, 2, &o, SPL_EZEROLEN,
            "segment 2 has zero length: points 2 and 3 coincide");
  o.param = SPL_PARAM_POWER;
  o.alpha = 0.25;
  fit_fails(dup, 4, 2, &o, SPL_EZEROLEN, "segment 2 has zero length");
  o.param = SPL_PARAM_UNIFORM;  /* equal points are fine when t is uniform */
  spl_free(fit_ok(dup, 4, 2, &o));
}


static void bad_knots_and_lengths (void **state) {
  static const double down[] = {0, 2, 1, 3}, flat[] = {0, 1, 1, 3};
  static const double nan_knot[] = {0, 1, NAN, 3};
  static const double short_[] = {1, 0, 2}, neg[] = {1, -2, 2};
  spl_fit_opts o = spl_fit_opts_default();
  (void)state;
  o.param = SPL_PARAM_KNOTS;
  o.knots = down;
  fit_fails(good, 4, 2, &o, SPL_EKNOTS,
            "knots must be strictly increasing: knot 3 (1) <= knot 2 (2)");
  o.knots = flat;
  fit_fails(good, 4, 2, &o, SPL_EKNOTS, "knot 3 (1) <= knot 2 (1)");
  o.knots = nan_knot;
  fit_fails(good, 4, 2, &o, SPL_ENONFINITE, "knot 3 is not finite");
  o.knots = NULL;
  fit_fails(good, 4, 2, &o, SPL_EARG, "knots expected");
  o.param = SPL_PARAM_LENGTHS;
  o.lengths = short_;
  fit_fails(good, 4, 2, &o, SPL_EZEROLEN,
            "segment 2 has length 0: lengths must be positive and finite");
  o.lengths = neg;
  fit_fails(good, 4, 2, &o, SPL_EZEROLEN, "segment 2 has length -2");
  o.param = SPL_PARAM_POWER;
  o.alpha = -1.0;
  fit_fails(good, 4, 2, &o, SPL_EARG, "alpha must be a finite number >= 0");
  o.alpha = NAN;
  fit_fails(good, 4, 2, &o, SPL_EARG, "(got nan)");
  o.param = (spl_param)99;
  fit_fails(good, 4, 2, &o, SPL_EARG, "unknown parameterisation 99");
}


static void bad_ends (void **state) {
  static const double v[] = {1, 0}, vnan[] = {1, NAN};
  static const double open_loop[] = {0, 0, 1, 1, 2, 0, 0, 0.001};
  spl_fit_opts o = spl_fit_opts_default();
  (void)state;
  o.first.kind = SPL_END_PERIODIC;
  fit_fails(good, 4, 2, &o, SPL_EARG, "must be set at both ends");
  o.last.kind = SPL_END_PERIODIC;
  fit_fails(open_loop, 4, 2, &o, SPL_EPERIODIC,
            "periodic ends need the last point equal to the first: point 4 "
            "differs from point 1 by 0.001 in coordinate 2");
  fit_fails(good, 2, 2, &o, SPL_EPERIODIC, "at least 3 points (got 2)");
  o = spl_fit_opts_default();
  o.first.kind = SPL_END_CLAMPED;
  fit_fails(good, 4, 2, &o, SPL_EARG, "first end: value must not be NULL");
  o.first.value = vnan;
  fit_fails(good, 4, 2, &o, SPL_ENONFINITE,
            "first end: coordinate 2 of the value is not finite");
  o.first.value = v;
  o.last.kind = (spl_end_kind)42;
  fit_fails(good, 4, 2, &o, SPL_EARG, "last end: unknown end condition 42");
  o.last.kind = SPL_END_ROW;
  o.last.value = v;
  o.last.a = 0.0;
  o.last.b = 0.0;
  fit_fails(good, 4, 2, &o, SPL_ESINGULAR, "last end: the row a P'_end + "
            "b P'_neighbour = r is singular (a = 0 and b = 0)");
  o.last.a = NAN;
  fit_fails(good, 4, 2, &o, SPL_ENONFINITE, "must be finite");
  o.extrapolate = (spl_extrap)7;
  o.last.kind = SPL_END_NATURAL;
  fit_fails(good, 4, 2, &o, SPL_EARG, "unknown extrapolation 7");
}


/* Two end rows that contradict each other: P'_1 + P'_2 = r at both ends of
** two points is one equation for two unknowns. */
static void singular_system (void **state) {
  static const double r1[] = {1.0}, r2[] = {2.0}, y[] = {0.0, 1.0};
  spl_fit_opts o = spl_fit_opts_default();
  (void)state;
  o.first.kind = o.last.kind = SPL_END_ROW;
  o.first.a = o.first.b = o.last.a = o.last.b = 1.0;
  o.first.value = r1;
  o.last.value = r2;
  fit_fails(y, 2, 1, &o, SPL_ESINGULAR,
            "the end conditions make the tangent system singular");
}


static void placement_errors (void **state) {
  union { double d; char c[512]; } buf;
  spl_spline *s;
  spl_status st;
  double out[1];
  (void)state;
  assert_fails(spl_place(buf.c, 16, 4, 2, &s, &st), st, SPL_ESIZE,
               "a block of 16 bytes is too small");
  assert_null(s);
  assert_fails(spl_place(buf.c + 1, 500, 2, 1, &s, &st), st, SPL_ESIZE,
               "not aligned");
  assert_fails(spl_place(NULL, 500, 2, 1, &s, &st), st, SPL_EARG,
               "must not be NULL");
  /* placed but never solved: evaluation refuses */
  assert_int_equal(spl_place(buf.c, sizeof buf, 2, 1, &s, NULL), SPL_OK);
  assert_false(spl_is_solved(s));
  assert_fails(spl_eval(s, 0.0, 0, out, NULL, &st), st, SPL_ESTATE,
               "has not been solved");
  /* a failed solve leaves it unsolved, not half-built */
  spl_points_buffer(s)[0] = 1.0;
  spl_points_buffer(s)[1] = 1.0;
  assert_fails(spl_solve(s, NULL, &st), st, SPL_EZEROLEN, "segment 1");
  assert_false(spl_is_solved(s));
}


static void strerror_names_every_code (void **state) {
  int c;
  (void)state;
  for (c = SPL_OK; c <= SPL_ESTATE; c++)
    assert_string_not_equal(spl_strerror((spl_code)c), "unknown error");
  assert_string_equal(spl_strerror((spl_code)99), "unknown error");
}


int main (void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(bad_sizes),
    cmocka_unit_test(non_finite_coordinates),
    cmocka_unit_test(the_first_bad_coordinate_in_any_block),
    cmocka_unit_test(zero_length_segments),
    cmocka_unit_test(bad_knots_and_lengths),
    cmocka_unit_test(bad_ends),
    cmocka_unit_test(singular_system),
    cmocka_unit_test(placement_errors),
    cmocka_unit_test(strerror_names_every_code),
  };
  return cmocka_run_group_tests_name("errors", tests, NULL, NULL);
}
