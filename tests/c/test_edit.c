/*
** test_edit.c -- every edit (move, insert, remove, append) under every rule
** gives the same spline as a fresh fit of the edited points; a failed edit
** changes nothing.
*/
#include <stdlib.h>

#include "helpers.h"

#define MAXN 16
#define D 2

static const double base[] = {0, 0, 1, 2, 3, 3, 4, 1, 6, 0, 7, 2, 7.5, 4,
                              9, 4.5};
#define BASE_N 8
static const double loop[] = {0, 0, 2, -1, 4, 0, 5, 2, 3, 4, 0, 3, 0, 0};
static const double loop3[] = {0, 0, 2, -1, 0, 0};  /* 2 + the closing point */
#define LOOP_N 7

typedef struct variant {
  const char *name;
  spl_rule rule;
  spl_param param;
  spl_end_kind ends;
  double tension, continuity, bias;
} variant;

static const variant variants[] = {
  {"c2 natural", SPL_RULE_C2, SPL_PARAM_CHORD, SPL_END_NATURAL, 0, 0, 0},
  {"c2 notaknot knots", SPL_RULE_C2, SPL_PARAM_KNOTS, SPL_END_NOTAKNOT, 0, 0, 0},
  {"c2 periodic", SPL_RULE_C2, SPL_PARAM_CENTRIPETAL, SPL_END_PERIODIC, 0, 0, 0},
  {"catmullrom", SPL_RULE_CATMULLROM, SPL_PARAM_CENTRIPETAL, SPL_END_NATURAL, 0, 0, 0},
  {"cardinal uniform", SPL_RULE_CARDINAL, SPL_PARAM_UNIFORM, SPL_END_NOTAKNOT, 0.3, 0, 0},
  {"kb", SPL_RULE_KB, SPL_PARAM_CHORD, SPL_END_NATURAL, 0.1, -0.4, 0.2},
  {"kb periodic", SPL_RULE_KB, SPL_PARAM_CHORD, SPL_END_PERIODIC, 0.1, 0.5, -0.2},
  {"akima", SPL_RULE_AKIMA, SPL_PARAM_CHORD, SPL_END_NATURAL, 0, 0, 0},
  {"makima knots", SPL_RULE_MAKIMA, SPL_PARAM_KNOTS, SPL_END_NATURAL, 0, 0, 0},
  {"akima periodic", SPL_RULE_AKIMA, SPL_PARAM_UNIFORM, SPL_END_PERIODIC, 0, 0, 0},
  {"pchip", SPL_RULE_PCHIP, SPL_PARAM_CHORD, SPL_END_NATURAL, 0, 0, 0},
  {"pchip periodic", SPL_RULE_PCHIP, SPL_PARAM_CHORD, SPL_END_PERIODIC, 0, 0, 0},
  {"given", SPL_RULE_GIVEN, SPL_PARAM_CHORD, SPL_END_NATURAL, 0, 0, 0},
};
#define VARIANTS (sizeof variants / sizeof variants[0])

/* The data a fit takes: points, and knots and tangents where the variant
** uses the caller's. */
typedef struct data {
  size_t n;
  double p[MAXN * D], knots[MAXN], tan[MAXN * D];
} data;


static void data_init (data *x, const variant *v) {
  const double *src = v->ends == SPL_END_PERIODIC ? loop : base;
  size_t i;
  x->n = v->ends == SPL_END_PERIODIC ? LOOP_N : BASE_N;
  memcpy(x->p, src, x->n * D * sizeof(double));
  for (i = 0; i < x->n; i++) {
    x->knots[i] = 1.5 * (double)i + 0.1 * (double)(i * i);
    x->tan[i * D] = cos((double)i);
    x->tan[i * D + 1] = sin(0.5 * (double)i);
  }
}


static spl_fit_opts opts_of (const variant *v, const data *x) {
  spl_fit_opts o = spl_fit_opts_default();
  o.rule = v->rule;
  o.param = v->param;
  o.knots = x->knots;
  o.first.kind = o.last.kind = v->ends;
  o.tension = v->tension;
  o.continuity = v->continuity;
  o.bias = v->bias;
  o.tangents = x->tan;
  return o;
}


static spl_spline *fresh (const variant *v, const data *x) {
  const spl_fit_opts o = opts_of(v, x);
  return fit_ok(x->p, x->n, D, &o);
}


/* Same knots, points, tangents and coefficients, bit for bit: an edit
** gives exactly what a fresh fit gives (under chord-like lengths every knot
** after the edit is summed again, and a tangent whose segment length moved
** by an ulp is made again). */
static void assert_same (const spl_spline *a, const spl_spline *b,
                         const char *what) {
  const size_t n = spl_count(b);
  size_t i;
  if (spl_count(a) != n) {
    print_error("%s: %zu points, expected %zu\n", what, spl_count(a), n);
    fail();
  }
  assert_memory_equal(spl_knots(a), spl_knots(b), n * sizeof(double));
  assert_memory_equal(spl_points(a), spl_points(b), n * D * sizeof(double));
  assert_memory_equal(spl_tangents_out(a), spl_tangents_out(b),
                      n * D * sizeof(double));
  assert_memory_equal(spl_tangents_in(a), spl_tangents_in(b),
                      n * D * sizeof(double));
  for (i = 0; i + 1 < n; i++) {
    double ba[4 * D], bb[4 * D];
    assert_int_equal(spl_coeffs(a, i, ba), SPL_OK);
    assert_int_equal(spl_coeffs(b, i, bb), SPL_OK);
    assert_memory_equal(ba, bb, sizeof ba);
  }
}


static void splice_in (data *x, size_t k, const double *p, double knot,
                       const double *tan) {
  memmove(x->p + (k + 1) * D, x->p + k * D, (x->n - k) * D * sizeof(double));
  memmove(x->knots + k + 1, x->knots + k, (x->n - k) * sizeof(double));
  memmove(x->tan + (k + 1) * D, x->tan + k * D,
          (x->n - k) * D * sizeof(double));
  memcpy(x->p + k * D, p, D * sizeof(double));
  memcpy(x->tan + k * D, tan, D * sizeof(double));
  x->knots[k] = knot;
  x->n++;
}


static void splice_out (data *x, size_t k) {
  x->n--;
  memmove(x->p + k * D, x->p + (k + 1) * D, (x->n - k) * D * sizeof(double));
  memmove(x->knots + k, x->knots + k + 1, (x->n - k) * sizeof(double));
  memmove(x->tan + k * D, x->tan + (k + 1) * D,
          (x->n - k) * D * sizeof(double));
}


static void every_edit_equals_a_fresh_fit (void **state) {
  static const double moved[] = {2.2, 2.7}, tan[] = {0.5, -0.25};
  size_t v, k;
  (void)state;
  for (v = 0; v < VARIANTS; v++) {
    const variant *var = &variants[v];
    const int closed = var->ends == SPL_END_PERIODIC;
    data x;
    data_init(&x, var);
    print_message("  %s\n", var->name);
    for (k = 0; k < x.n; k++) {  /* move each point in turn */
      spl_spline *s = fresh(var, &x), *f;
      data y = x;
      double p[D];
      p[0] = x.p[k * D] + 0.3;
      p[1] = x.p[k * D + 1] - 0.45;
      assert_int_equal(spl_set_point(s, k, p, NULL), SPL_OK);
      memcpy(y.p + k * D, p, sizeof p);
      if (closed && (k == 0 || k == x.n - 1))  /* one point, twice */
        memcpy(y.p + (x.n - 1 - k) * D, p, sizeof p);
      f = fresh(var, &y);
      assert_same(s, f, "set");
      spl_free(s);
      spl_free(f);
    }
    for (k = closed ? 1 : 0; k <= (closed ? x.n - 1 : x.n); k++) {
      spl_spline *s = fresh(var, &x), *f;
      data y = x;
      const double knot = k == 0 ? x.knots[0] - 1.0
                        : k == x.n ? x.knots[x.n - 1] + 1.0
                        : 0.5 * (x.knots[k - 1] + x.knots[k]);
      assert_int_equal(spl_insert(&s, k, moved, knot, tan, NULL), SPL_OK);
      splice_in(&y, k, moved, knot, tan);
      f = fresh(var, &y);
      assert_same(s, f, "insert");
      spl_free(s);
      spl_free(f);
    }
    for (k = closed ? 1 : 0; k < (closed ? x.n - 1 : x.n); k++) {
      spl_spline *s = fresh(var, &x), *f;
      data y = x;
      assert_int_equal(spl_remove(&s, k, NULL), SPL_OK);
      splice_out(&y, k);
      f = fresh(var, &y);
      assert_same(s, f, "remove");
      spl_free(s);
      spl_free(f);
    }
  }
}


static void a_failed_edit_changes_nothing (void **state) {
  const variant *cr = &variants[3], *c2 = &variants[0], *kn = &variants[1];
  const size_t bytes = spl_size(BASE_N, D);
  void *copy = malloc(bytes);
  spl_spline *s, *before;
  spl_status st;
  data x;
  size_t v;
  (void)state;
  assert_non_null(copy);
  for (v = 0; v < 2; v++) {
    data_init(&x, v ? c2 : cr);
    s = fresh(v ? c2 : cr, &x);
    memcpy(copy, s, bytes);
    /* moving point 3 onto point 4 makes a zero-length segment */
    assert_fails(spl_set_point(s, 2, base + 3 * D, &st), st, SPL_EZEROLEN,
                 "segment 3 has zero length: points 3 and 4 coincide");
    assert_memory_equal(copy, s, bytes);
    before = s;
    assert_fails(spl_insert(&s, 3, base + 3 * D, 0.0, NULL, &st), st,
                 SPL_EZEROLEN, "zero length");
    assert_true(s == before);
    assert_memory_equal(copy, s, bytes);
    assert_fails(spl_set_point(s, BASE_N, base, &st), st, SPL_EARG,
                 "point 9 is out of range 1..8");
    spl_free(s);
  }
  data_init(&x, kn);
  s = fresh(kn, &x);
  assert_fails(spl_insert(&s, 2, base, x.knots[3], NULL, &st), st,
               SPL_EKNOTS, "must lie strictly between its neighbours' knots");
  assert_fails(spl_insert(&s, 2, base, NAN, NULL, &st), st, SPL_EKNOTS,
               "the inserted point needs its knot, between 1.6000000000000001 "
               "and 3.3999999999999999");
  assert_fails(spl_insert(&s, 2, base, INFINITY, NULL, &st), st, SPL_EKNOTS,
               "the inserted knot (inf) must lie strictly between");
  spl_free(s);
  free(copy);
}


static void bad_edits (void **state) {
  static const double nanp[] = {NAN, 0};
  data x;
  spl_spline *s, *g, *p;
  spl_status st;
  union { double d; char c[4096]; } mem;
  spl_fit_opts o = spl_fit_opts_default();
  (void)state;
  data_init(&x, &variants[2]);  /* c2 periodic */
  s = fresh(&variants[2], &x);
  assert_fails(spl_remove(&s, 0, &st), st, SPL_EARG,
               "point 1 is out of range 2..6");
  assert_fails(spl_insert(&s, 0, base, 0.0, NULL, &st), st, SPL_EARG,
               "insert position 1 is out of range 2..7");
  assert_fails(spl_set_point(s, 1, nanp, &st), st, SPL_ENONFINITE,
               "point 2, coordinate 1 is not finite");
  spl_free(s);
  data_init(&x, &variants[12]);  /* given tangents */
  g = fresh(&variants[12], &x);
  assert_fails(spl_insert(&g, 1, base + 2, 0.0, NULL, &st), st, SPL_EARG,
               "needs a tangent for the inserted point");
  spl_free(g);
  /* removing down to the minimum */
  s = fit_ok(base, 2, D, NULL);
  assert_fails(spl_remove(&s, 0, &st), st, SPL_EARG,
               "2 points left, and this spline needs at least 2");
  spl_free(s);
  o.first.kind = o.last.kind = SPL_END_PERIODIC;  /* a loop needs 3 */
  s = fit_ok(loop3, 3, D, &o);
  assert_fails(spl_remove(&s, 1, &st), st, SPL_EARG, "needs at least 3");
  spl_free(s);
  /* a placed spline cannot grow in place: the _into call can */
  assert_int_equal(spl_place(mem.c, sizeof mem, 4, D, &p, NULL), SPL_OK);
  memcpy(spl_points_buffer(p), base, 4 * D * sizeof(double));
  assert_int_equal(spl_solve(p, NULL, NULL), SPL_OK);
  assert_fails(spl_insert(&p, 1, base + 8, 0.0, NULL, &st), st, SPL_ESIZE,
               "a placed spline cannot be resized");
  {
    union { double d; char c[4096]; } more;
    spl_spline *q;
    assert_int_equal(spl_insert_into(p, 1, base + 8, 0.0, NULL, more.c,
                                     sizeof more, &q, &st), SPL_OK);
    assert_int_equal(spl_count(q), 5);
    assert_fails(spl_insert_into(p, 1, base + 8, 0.0, NULL, more.c, 64, &q,
                                 &st), st, SPL_ESIZE, "too small");
    assert_null(q);
  }
}


static int fail_next;
static void *failing_alloc (void *ud, void *ptr, size_t osize, size_t nsize) {
  (void)ud; (void)osize;
  if (nsize == 0) { free(ptr); return NULL; }
  if (fail_next) return NULL;
  return realloc(ptr, nsize);
}


static void out_of_memory_on_insert (void **state) {
  spl_spline *s, *before;
  spl_status st;
  (void)state;
  fail_next = 0;
  assert_int_equal(spl_fit(base, 4, D, NULL, failing_alloc, NULL, &s, NULL),
                   SPL_OK);
  before = s;
  fail_next = 1;
  assert_fails(spl_insert(&s, 4, base + 10, 0.0, NULL, &st), st, SPL_ENOMEM,
               "out of memory");
  assert_true(s == before);
  assert_int_equal(spl_count(s), 4);
  fail_next = 0;
  assert_int_equal(spl_insert(&s, 4, base + 10, 0.0, NULL, NULL), SPL_OK);
  assert_int_equal(spl_count(s), 5);
  spl_free(s);
}


int main (void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(every_edit_equals_a_fresh_fit),
    cmocka_unit_test(a_failed_edit_changes_nothing),
    cmocka_unit_test(bad_edits),
    cmocka_unit_test(out_of_memory_on_insert),
  };
  return cmocka_run_group_tests_name("edit", tests, NULL, NULL);
}
