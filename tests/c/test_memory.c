/*
** test_memory.c -- the allocator hook, placement in caller memory, and
** relocation: one block per spline, nothing leaked on any path.
*/
#include <stdlib.h>

#include "helpers.h"

typedef struct counting {
  int allocs, frees, fail_at;  /* fail_at: the call that returns NULL */
  size_t live;
} counting;


static void *count_alloc (void *ud, void *ptr, size_t osize, size_t nsize) {
  counting *c = (counting *)ud;
  if (nsize == 0) {
    if (ptr != NULL) { c->frees++; c->live -= osize; }
    free(ptr);
    return NULL;
  }
  if (++c->allocs == c->fail_at) return NULL;
  c->live += nsize - (ptr ? osize : 0);
  return realloc(ptr, nsize);
}

static const double pts[] = {0, 0, 0, 1, 2, 3, 2, 2, 1, 4, 0, 0, 5, 1, 1};


static void one_block_through_the_hook (void **state) {
  counting c = {0, 0, 0, 0};
  spl_spline *s;
  (void)state;
  assert_int_equal(spl_fit(pts, 5, 3, NULL, count_alloc, &c, &s, NULL),
                   SPL_OK);
  assert_int_equal(c.allocs, 1);
  assert_int_equal(c.live, spl_size(5, 3));
  spl_free(s);
  assert_int_equal(c.frees, 1);
  assert_int_equal(c.live, 0);
  spl_free(NULL);  /* harmless */
}


static void failed_fit_leaks_nothing (void **state) {
  static const double dup[] = {0, 0, 0, 0, 0, 0, 1, 1, 1};
  counting c = {0, 0, 0, 0};
  spl_spline *s;
  spl_status st;
  (void)state;
  assert_int_equal(spl_fit(dup, 3, 3, NULL, count_alloc, &c, &s, &st),
                   SPL_EZEROLEN);
  assert_null(s);
  assert_int_equal(c.allocs, 1);
  assert_int_equal(c.frees, 1);
  assert_int_equal(c.live, 0);
}


static void allocation_failure (void **state) {
  counting c = {0, 0, 1, 0};
  spl_spline *s;
  spl_status st;
  (void)state;
  assert_fails(spl_fit(pts, 5, 3, NULL, count_alloc, &c, &s, &st), st,
               SPL_ENOMEM, "out of memory");
  assert_null(s);
  assert_int_equal(c.live, 0);
}


static void placed_equals_allocated_and_allocates_nothing (void **state) {
  const size_t bytes = spl_size(5, 3);
  double *mem = (double *)malloc(bytes), *moved = (double *)malloc(bytes);
  spl_spline *a = fit_ok(pts, 5, 3, NULL), *b, *c;
  double x[3], y[3], z[3];
  int i;
  size_t j;
  (void)state;
  assert_non_null(mem);
  assert_non_null(moved);
  assert_int_equal(spl_place(mem, bytes, 5, 3, &b, NULL), SPL_OK);
  memcpy(spl_points_buffer(b), pts, sizeof pts);
  assert_int_equal(spl_solve(b, NULL, NULL), SPL_OK);
  /* the block stores no pointers into itself: a copy is a spline too */
  memcpy(moved, mem, bytes);
  c = (spl_spline *)moved;
  for (i = -5; i <= 40; i++) {
    eval_ok(a, 0.25 * i, 0, x);
    eval_ok(b, 0.25 * i, 0, y);
    eval_ok(c, 0.25 * i, 0, z);
    for (j = 0; j < 3; j++) {
      assert_true(x[j] == y[j]);
      assert_true(x[j] == z[j]);
    }
  }
  spl_free(b);  /* placed: ignored, the memory is the caller's */
  spl_free(a);
  free(mem);
  free(moved);
}


static void knots_for_matches_the_fit (void **state) {
  spl_fit_opts o = spl_fit_opts_default();
  double knots[5];
  spl_spline *s;
  size_t i;
  (void)state;
  o.param = SPL_PARAM_CENTRIPETAL;
  o.t0 = 10.0;
  assert_int_equal(spl_knots_for(pts, 5, 3, &o, knots, NULL), SPL_OK);
  s = fit_ok(pts, 5, 3, &o);
  for (i = 0; i < 5; i++) assert_true(knots[i] == spl_knots(s)[i]);
  assert_near(knots[0], 10.0, 0.0);
  assert_near(knots[1] - knots[0], pow(14.0, 0.25), 1e-15);
  spl_free(s);
}


/* Every call that allocates, failing at each of its allocations in turn:
** a clean ENOMEM, nothing leaked, the spline it edits unchanged. */
static void every_allocation_may_fail (void **state) {
  static const double p[] = {0, 0, 1, 1, 2, 0, 3, 1, 4, 0};
  const double q[2] = {2.5, 0.5};
  int k, op;
  (void)state;
  for (op = 0; op < 3; op++)
    for (k = 1; k <= 3; k++) {
      counting c = {0, 0, 0, 0};
      spl_spline *s = NULL, *before;
      spl_status st;
      spl_code rc;
      if (op == 0) {
        c.fail_at = k;
        rc = spl_fit(p, 5, 2, NULL, count_alloc, &c, &s, &st);
        assert_int_equal(rc, k == 1 ? SPL_ENOMEM : SPL_OK);
        assert_true(k == 1 ? s == NULL : s != NULL);
      }
      else {
        assert_int_equal(spl_fit(p, 5, 2, NULL, count_alloc, &c, &s, NULL),
                         SPL_OK);
        c.fail_at = c.allocs + k;
        before = s;
        rc = op == 1 ? spl_insert(&s, 2, q, 0.0, NULL, &st)
                     : spl_remove(&s, 2, &st);
        assert_int_equal(rc, k == 1 ? SPL_ENOMEM : SPL_OK);
        if (k == 1) {
          assert_true(s == before);
          assert_int_equal(spl_count(s), 5);
          assert_non_null(strstr(st.message, "out of memory"));
        }
      }
      spl_free(s);
      assert_int_equal(c.live, 0);
    }
}


/* spl_recipe gives back options that rebuild the same spline, for every
** kind of recipe. */
static void recipe_rebuilds_the_spline (void **state) {
  static const double p[] = {0, 0, 1, 2, 3, 3, 4, 1, 6, 0};
  static const double knots[] = {0, 1, 2.5, 3, 5}, v[] = {1, -1};
  static const double tan[] = {1, 0, 0, 1, 1, 1, -1, 0, 0, -1};
  spl_fit_opts o[4];
  size_t c, i;
  (void)state;
  for (c = 0; c < 4; c++) o[c] = spl_fit_opts_default();
  o[1].param = SPL_PARAM_KNOTS; o[1].knots = knots;
  o[1].first.kind = SPL_END_ROW; o[1].first.a = 1; o[1].first.b = 0.5;
  o[1].first.value = v; o[1].last.kind = SPL_END_NOTAKNOT;
  o[2].rule = SPL_RULE_KB; o[2].continuity = 0.4; o[2].param = SPL_PARAM_POWER;
  o[2].alpha = 0.3; o[2].t0 = 7; o[2].extrapolate = SPL_EXTRAP_LINEAR;
  o[3].rule = SPL_RULE_GIVEN; o[3].tangents = tan;
  o[3].last.value = v;
  for (c = 0; c < 4; c++) {
    spl_spline *a = fit_ok(p, 5, 2, &o[c]), *b;
    spl_fit_opts r;
    spl_recipe(a, &r);
    b = fit_ok(spl_points(a), 5, 2, &r);
    for (i = 0; i < 5; i++) assert_true(spl_knots(a)[i] == spl_knots(b)[i]);
    for (i = 0; i < 10; i++) {
      assert_true(spl_tangents_out(a)[i] == spl_tangents_out(b)[i]);
      assert_true(spl_tangents_in(a)[i] == spl_tangents_in(b)[i]);
    }
    assert_int_equal(spl_extrap_of(b), spl_extrap_of(a));
    spl_free(a);
    spl_free(b);
  }
}


int main (void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(one_block_through_the_hook),
    cmocka_unit_test(failed_fit_leaks_nothing),
    cmocka_unit_test(allocation_failure),
    cmocka_unit_test(placed_equals_allocated_and_allocates_nothing),
    cmocka_unit_test(knots_for_matches_the_fit),
    cmocka_unit_test(every_allocation_may_fail),
    cmocka_unit_test(recipe_rebuilds_the_spline),
  };
  return cmocka_run_group_tests_name("memory", tests, NULL, NULL);
}
