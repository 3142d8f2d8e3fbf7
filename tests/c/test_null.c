/*
** test_null.c -- every public function, with NULL in each pointer slot in
** turn: SPL_EARG and a message naming what is missing, or, for the
** accessors that cannot fail, a harmless answer (0, NULL, the defaults).
** Never a crash.
*/
#include "helpers.h"

static const double pts[] = {0, 0, 1, 2, 3, 3, 4, 1};
#define N 4

/* The call fails with SPL_EARG and a message containing part. */
#define refuses(call, part) do { \
    spl_status st_; \
    memset(&st_, 0, sizeof st_); \
    st = &st_; \
    assert_fails((call), st_, SPL_EARG, part); \
  } while (0)


static void building (void **state) {
  spl_spline *s = NULL, *c = NULL;
  spl_status *st;
  double mem[128], knots[N];
  spl_fit_opts o = spl_fit_opts_default();
  (void)state;
  refuses(spl_fit(NULL, N, 2, NULL, NULL, NULL, &s, st), "must not be NULL");
  refuses(spl_fit(pts, N, 2, NULL, NULL, NULL, NULL, st), "must not be NULL");
  refuses(spl_place(NULL, sizeof mem, N, 2, &s, st), "must not be NULL");
  refuses(spl_place(mem, sizeof mem, N, 2, NULL, st), "must not be NULL");
  refuses(spl_solve(NULL, &o, st), "spline is NULL");
  refuses(spl_knots_for(NULL, N, 2, NULL, knots, st), "must not be NULL");
  refuses(spl_knots_for(pts, N, 2, NULL, NULL, st), "must not be NULL");
  s = fit_ok(pts, N, 2, NULL);
  refuses(spl_copy(NULL, mem, sizeof mem, &c, st), "spline is NULL");
  refuses(spl_copy(s, NULL, sizeof mem, &c, st), "must not be NULL");
  refuses(spl_copy(s, mem, sizeof mem, NULL, st), "must not be NULL");
  refuses(spl_attach(NULL, sizeof mem, &c, st), "must not be NULL");
  refuses(spl_attach(mem, sizeof mem, NULL, st), "must not be NULL");
  o.param = SPL_PARAM_KNOTS;  /* option arrays that must be there */
  refuses(spl_fit(pts, N, 2, &o, NULL, NULL, &c, st), "knots expected");
  o.param = SPL_PARAM_LENGTHS;
  refuses(spl_fit(pts, N, 2, &o, NULL, NULL, &c, st), "lengths expected");
  o = spl_fit_opts_default();
  o.first.kind = SPL_END_CLAMPED;
  refuses(spl_fit(pts, N, 2, &o, NULL, NULL, &c, st), "must not be NULL");
  o = spl_fit_opts_default();
  o.rule = SPL_RULE_GIVEN;
  refuses(spl_fit(pts, N, 2, &o, NULL, NULL, &c, st), "needs tangents");
  assert_null(spl_points_buffer(NULL));
  spl_free(NULL);
  spl_free(s);
}


static void editing (void **state) {
  spl_spline *s = fit_ok(pts, N, 2, NULL), *out = NULL, *none = NULL;
  spl_status *st;
  double mem[128];
  size_t lo, hi;
  (void)state;
  refuses(spl_edit_range(NULL, SPL_EDIT_SET, &lo, &hi, st), "spline is NULL");
  refuses(spl_edit_range(s, SPL_EDIT_SET, NULL, &hi, st), "must not be NULL");
  refuses(spl_edit_range(s, SPL_EDIT_SET, &lo, NULL, st), "must not be NULL");
  refuses(spl_set_point(NULL, 1, pts, st), "spline is NULL");
  refuses(spl_set_point(s, 1, NULL, st), "the point is NULL");
  refuses(spl_insert_into(NULL, 1, pts, 0.0, NULL, mem, sizeof mem, &out,
                          st), "spline is NULL");
  refuses(spl_insert_into(s, 1, NULL, 0.0, NULL, mem, sizeof mem, &out, st),
          "the point is NULL");
  refuses(spl_insert_into(s, 1, pts + 2, 0.0, NULL, NULL, sizeof mem, &out,
                          st), "must not be NULL");
  refuses(spl_insert_into(s, 1, pts + 2, 0.0, NULL, mem, sizeof mem, NULL,
                          st), "out is NULL");
  refuses(spl_remove_into(NULL, 1, mem, sizeof mem, &out, st),
          "spline is NULL");
  refuses(spl_remove_into(s, 1, NULL, sizeof mem, &out, st),
          "must not be NULL");
  refuses(spl_remove_into(s, 1, mem, sizeof mem, NULL, st), "out is NULL");
  refuses(spl_insert(NULL, 1, pts, 0.0, NULL, st), "spline is NULL");
  refuses(spl_insert(&none, 1, pts, 0.0, NULL, st), "spline is NULL");
  refuses(spl_insert(&s, 1, NULL, 0.0, NULL, st), "the point is NULL");
  refuses(spl_remove(NULL, 1, st), "spline is NULL");
  refuses(spl_remove(&none, 1, st), "spline is NULL");
  spl_free(s);
}


static void evaluating (void **state) {
  spl_spline *s = fit_ok(pts, N, 2, NULL);
  spl_status *st;
  double out[8], ts[2] = {0.5, 1.0};
  size_t seg;
  (void)state;
  refuses(spl_eval(NULL, 0.5, 0, out, NULL, st), "spline is NULL");
  refuses(spl_eval(s, 0.5, 0, NULL, NULL, st), "out must not be NULL");
  refuses(spl_eval_upto(NULL, 0.5, 1, out, NULL, st), "spline is NULL");
  refuses(spl_eval_upto(s, 0.5, 1, NULL, NULL, st), "out must not be NULL");
  refuses(spl_eval_many(NULL, ts, 2, 0, out, st), "spline is NULL");
  refuses(spl_eval_many(s, NULL, 2, 0, out, st), "ts must not be NULL");
  refuses(spl_eval_many(s, ts, 2, 0, NULL, st), "out must not be NULL");
  assert_int_equal(spl_eval_many(s, NULL, 0, 0, NULL, NULL), SPL_OK);
  refuses(spl_locate(NULL, 0.5, &seg, NULL, NULL, st), "spline is NULL");
  assert_int_equal(spl_locate(s, 0.5, NULL, NULL, NULL, NULL), SPL_OK);
  assert_int_equal(spl_blend(0.5, 1.0, 0, NULL), SPL_EARG);
  assert_int_equal(spl_coeffs(NULL, 0, out), SPL_EARG);
  assert_int_equal(spl_coeffs(s, 0, NULL), SPL_EARG);
  spl_free(s);
}


static void geometry (void **state) {
  spl_spline *s = fit_ok(pts, N, 2, NULL), *y;
  spl_status *st;
  double cum[N], lo[2], hi[2], q[2] = {1, 1}, t, dist, k, v, boxes[64];
  size_t count;
  (void)state;
  y = fit_ok(pts + 1, N, 1, NULL);  /* 1-D, for roots and integrals */
  refuses(spl_length(NULL, 0, 1, &v, st), "spline is NULL");
  refuses(spl_length(s, 0, 1, NULL, st), "len must not be NULL");
  refuses(spl_length_table(NULL, cum, st), "spline is NULL");
  refuses(spl_length_table(s, NULL, st), "cum must not be NULL");
  refuses(spl_at_length(NULL, cum, 0.5, &t, st), "spline is NULL");
  refuses(spl_at_length(s, NULL, 0.5, &t, st), "cum must not be NULL");
  assert_int_equal(spl_length_table(s, cum, NULL), SPL_OK);
  refuses(spl_at_length(s, cum, 0.5, NULL, st), "t must not be NULL");
  refuses(spl_bounds(NULL, (size_t)-1, lo, hi, st), "spline is NULL");
  refuses(spl_bounds(s, (size_t)-1, NULL, hi, st), "lo must not be NULL");
  refuses(spl_bounds(s, (size_t)-1, lo, NULL, st), "hi must not be NULL");
  refuses(spl_boxes(NULL, boxes, st), "spline is NULL");
  refuses(spl_boxes(s, NULL, st), "boxes must not be NULL");
  refuses(spl_closest(NULL, q, NULL, &t, &dist, st), "spline is NULL");
  refuses(spl_closest(s, NULL, NULL, &t, &dist, st), "q must not be NULL");
  refuses(spl_closest(s, q, NULL, NULL, &dist, st), "t must not be NULL");
  refuses(spl_closest(s, q, NULL, &t, NULL, st), "dist must not be NULL");
  refuses(spl_curvature(NULL, 0.5, &k, NULL, st), "spline is NULL");
  refuses(spl_curvature(s, 0.5, NULL, NULL, st), "k must not be NULL");
  assert_int_equal(spl_curvature(s, 0.5, &k, NULL, NULL), SPL_OK);
  refuses(spl_roots(NULL, 0.5, lo, 2, &count, st), "spline is NULL");
  refuses(spl_roots(y, 0.5, lo, 2, NULL, st), "count must not be NULL");
  refuses(spl_roots(y, 0.5, NULL, 2, &count, st), "ts must not be NULL");
  assert_int_equal(spl_roots(y, 0.5, NULL, 0, &count, NULL), SPL_OK);
  refuses(spl_integral(NULL, 0, 1, &v, st), "spline is NULL");
  refuses(spl_integral(y, 0, 1, NULL, st), "I must not be NULL");
  spl_free(s);
  spl_free(y);
}


static void reading (void **state) {
  spl_fit_opts o, def = spl_fit_opts_default();
  double a = 7, b = 7;
  (void)state;
  assert_int_equal(spl_count(NULL), 0);
  assert_int_equal(spl_dim(NULL), 0);
  assert_int_equal(spl_is_solved(NULL), 0);
  assert_null(spl_knots(NULL));
  assert_null(spl_points(NULL));
  assert_null(spl_tangents_out(NULL));
  assert_null(spl_tangents_in(NULL));
  assert_int_equal(spl_param_of(NULL), SPL_PARAM_CHORD);
  assert_int_equal(spl_rule_of(NULL), SPL_RULE_C2);
  assert_int_equal(spl_end_of(NULL, 1), SPL_END_NATURAL);
  assert_int_equal(spl_extrap_of(NULL), SPL_EXTRAP_CUBIC);
  spl_domain(NULL, &a, &b);
  assert_near(a, 0.0, 0.0);
  assert_near(b, 0.0, 0.0);
  spl_domain(NULL, NULL, NULL);
  spl_recipe(NULL, &o);
  assert_memory_equal(&o, &def, sizeof o);
  spl_recipe(NULL, NULL);
  assert_non_null(spl_strerror((spl_code)99));
}


int main (void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(building),
    cmocka_unit_test(editing),
    cmocka_unit_test(evaluating),
    cmocka_unit_test(geometry),
    cmocka_unit_test(reading),
  };
  return cmocka_run_group_tests_name("null", tests, NULL, NULL);
}
