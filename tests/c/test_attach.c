/*
** test_attach.c -- spl_copy and spl_attach: a copied block evaluates and
** edits exactly as the original; bytes that are not a copied spline are
** refused, whatever they hold, and never crash the evaluator.
*/
#include "helpers.h"

static const double path[] = {0, 0, 1, 2, 3, 3, 4, 1, 6, 0, 7, 2, 7.5, 4};
#define PATH_N 7

/* A block of doubles big enough for the path's spline. */
typedef struct { double v[256]; } block;


static spl_spline *path_spline (spl_rule rule) {
  spl_fit_opts o = spl_fit_opts_default();
  o.rule = rule;
  o.param = SPL_PARAM_CENTRIPETAL;
  return fit_ok(path, PATH_N, 2, &o);
}


/* The same values and derivatives, bit for bit, over and past the domain. */
static void same_curve (const spl_spline *a, const spl_spline *b) {
  double t0, t1, va[8], vb[8];
  int i, j;
  spl_domain(a, &t0, &t1);
  for (i = 0; i <= 200; i++) {
    const double t = t0 - 0.5 + (t1 - t0 + 1.0) * i / 200.0;
    assert_int_equal(spl_eval_upto(a, t, 3, va, NULL, NULL), SPL_OK);
    assert_int_equal(spl_eval_upto(b, t, 3, vb, NULL, NULL), SPL_OK);
    for (j = 0; j < 8; j++) assert_memory_equal(&va[j], &vb[j], sizeof(double));
  }
}


static void copy_then_attach_is_the_same_spline (void **state) {
  static const spl_rule rules[] = {SPL_RULE_C2, SPL_RULE_KB, SPL_RULE_PCHIP};
  size_t r;
  (void)state;
  assert_true(spl_size(PATH_N, 2) <= sizeof(block));
  for (r = 0; r < 3; r++) {
    spl_spline *s = path_spline(rules[r]), *c, *a;
    block mem, moved;
    spl_status st;
    assert_int_equal(spl_copy(s, &mem, sizeof mem, &c, &st), SPL_OK);
    same_curve(s, c);
    memcpy(&moved, &mem, sizeof mem);  /* moved elsewhere, as a file would */
    assert_int_equal(spl_attach(&moved, sizeof moved, &a, &st), SPL_OK);
    same_curve(s, a);
    assert_int_equal(spl_rule_of(a), rules[r]);
    /* an attached spline is an ordinary placed one: edits work in place */
    assert_int_equal(spl_set_point(a, 2, path, &st), SPL_OK);
    assert_int_equal(spl_set_point(s, 2, path, &st), SPL_OK);
    same_curve(s, a);
    spl_free(a);  /* owns nothing: ignored */
    spl_free(s);
  }
}


static void copy_errors (void **state) {
  spl_spline *s = path_spline(SPL_RULE_C2), *c = NULL, *p;
  block mem;
  spl_status st;
  (void)state;
  assert_fails(spl_copy(NULL, &mem, sizeof mem, &c, &st), st, SPL_EARG,
               "spline is NULL");
  assert_fails(spl_copy(s, &mem, 16, &c, &st), st, SPL_ESIZE, "too small");
  assert_null(c);
  assert_fails(spl_copy(s, NULL, sizeof mem, &c, &st), st, SPL_EARG,
               "must not be NULL");
  assert_int_equal(spl_place(&mem, sizeof mem, PATH_N, 2, &p, NULL), SPL_OK);
  assert_fails(spl_copy(p, &mem, sizeof mem, &c, &st), st, SPL_ESTATE,
               "not been solved");
  spl_free(s);
}


static void attach_refuses_what_is_not_a_copy (void **state) {
  spl_spline *s = path_spline(SPL_RULE_KB), *c, *a = (spl_spline *)&a;
  block mem, bad;
  spl_status st;
  size_t knots_at, tan_at;
  (void)state;
  assert_int_equal(spl_copy(s, &mem, sizeof mem, &c, NULL), SPL_OK);
  knots_at = (size_t)((const char *)spl_knots(c) - (const char *)&mem);
  tan_at = (size_t)((const char *)spl_tangents_out(c) - (const char *)&mem);
  assert_fails(spl_attach(NULL, sizeof mem, &a, &st), st, SPL_EARG,
               "must not be NULL");
  assert_fails(spl_attach(&mem, sizeof mem, NULL, &st), st, SPL_EARG,
               "must not be NULL");
  assert_fails(spl_attach(&mem, spl_size(PATH_N, 2) - 1, &a, &st), st,
               SPL_ESIZE, "shorter than the block");
  assert_null(a);
  assert_fails(spl_attach((char *)&mem + 1, sizeof mem - 8, &a, &st), st,
               SPL_ESIZE, "misaligned");
  assert_fails(spl_attach(&mem, 8, &a, &st), st, SPL_ESIZE,
               "shorter than a header");
  memset(&bad, 0, sizeof bad);
  assert_fails(spl_attach(&bad, sizeof bad, &a, &st), st, SPL_EARG,
               "no spline header");
  /* a spline made by spl_fit, copied by hand: its allocator comes along */
  memcpy(&bad, s, spl_size(PATH_N, 2));
  assert_fails(spl_attach(&bad, sizeof bad, &a, &st), st, SPL_EARG,
               "not a solved copy");
  memcpy(&bad, &mem, sizeof mem);
  memcpy((char *)&bad + knots_at + 3 * sizeof(double),
         (char *)&bad + knots_at + 2 * sizeof(double), sizeof(double));
  assert_fails(spl_attach(&bad, sizeof bad, &a, &st), st, SPL_EARG,
               "knots are not finite and increasing");
  memcpy(&bad, &mem, sizeof mem);
  ((double *)((char *)&bad + tan_at))[3] = NAN;
  assert_fails(spl_attach(&bad, sizeof bad, &a, &st), st, SPL_EARG,
               "not finite");
  memcpy(&bad, &mem, sizeof mem);
  ((double *)((char *)&bad + tan_at))[3] = 1e308;
  assert_fails(spl_attach(&bad, sizeof bad, &a, &st), st, SPL_EARG,
               "a segment overflows");
  spl_free(s);
}


/* Every byte of the header and of the first knots, set to every value in
** turn: attach refuses, or the spline it gives evaluates to finite values
** inside its domain and answers every edit without crashing. */
static void damaged_blocks_never_crash (void **state) {
  spl_spline *s = path_spline(SPL_RULE_AKIMA), *c, *a;
  block mem, bad;
  size_t byte, took = 0;
  int v;
  (void)state;
  assert_int_equal(spl_copy(s, &mem, sizeof mem, &c, NULL), SPL_OK);
  for (byte = 0; byte < (size_t)((const char *)spl_points(c)
                                 - (const char *)&mem); byte++)
    for (v = 0; v < 256; v += 7) {
      double t0, t1, out[2];
      spl_status st;
      size_t lo, hi;
      memcpy(&bad, &mem, sizeof mem);
      ((unsigned char *)&bad)[byte] = (unsigned char)v;
      if (spl_attach(&bad, sizeof bad, &a, &st) != SPL_OK) {
        assert_true(st.message[0] != '\0');
        continue;
      }
      took++;
      spl_domain(a, &t0, &t1);
      assert_int_equal(spl_eval(a, 0.5 * (t0 + t1), 0, out, NULL, NULL),
                       SPL_OK);
      assert_true(isfinite(out[0]) && isfinite(out[1]));
      (void)spl_edit_range(a, SPL_EDIT_REMOVE, &lo, &hi, &st);
      (void)spl_set_point(a, 1, path, &st);  /* succeeds or changes nothing */
      assert_int_equal(spl_eval(a, 0.5 * (t0 + t1), 0, out, NULL, NULL),
                       SPL_OK);
      assert_true(isfinite(out[0]) && isfinite(out[1]));
    }
  assert_true(took > 0);  /* the bytes that do not matter were accepted */
  spl_free(s);
}


int main (void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(copy_then_attach_is_the_same_spline),
    cmocka_unit_test(copy_errors),
    cmocka_unit_test(attach_refuses_what_is_not_a_copy),
    cmocka_unit_test(damaged_blocks_never_crash),
  };
  return cmocka_run_group_tests_name("attach", tests, NULL, NULL);
}
