/*
** test_surface.c -- the 1.0 surface: each short form gives its full
** entry's answer bit for bit (spl_closest and spl_closest_opts without a
** hierarchy, spl_eval_many and spl_eval_many_cur, both against
** independent truth too: dense sampling, spl_eval per t); the descriptor
** tables row by row; the positive-number check's messages; the version
** macros spell the version string.
*/
#include <stdio.h>
#include <stdlib.h>

#include "helpers.h"

static unsigned long seed = 2023;

static double rnd (void) {  /* uniform in [-0.5, 0.5) */
  seed = seed * 6364136223846793005UL + 1442695040888963407UL;
  return (double)(seed >> 11) / 9007199254740992.0 - 0.5;
}


/* A wiggly curve of n points of dimension d (2 or 3), closed when
** periodic. */
static spl_spline *wiggle (size_t n, size_t d, int periodic) {
  double p[3 * 64];
  spl_fit_opts o = spl_fit_opts_default();
  size_t i, j;
  for (i = 0; i < n; i++)
    for (j = 0; j < d; j++)
      p[i * d + j] = (j == 0 ? 0.5 * (double)i : 0.0) + 2.0 * rnd();
  if (periodic) {
    for (j = 0; j < d; j++) p[(n - 1) * d + j] = p[j];
    o.first.kind = o.last.kind = SPL_END_PERIODIC;
  }
  return fit_ok(p, n, d, &o);
}


/* The smallest distance from q to 400 samples per segment: the nearest
** point is never farther. */
static double sampled (const spl_spline *s, const double *q) {
  const double *T = spl_knots(s);
  double best = INFINITY, p[3];
  size_t k, j;
  int i;
  for (k = 0; k + 1 < spl_count(s); k++)
    for (i = 0; i <= 400; i++) {
      double r = 0.0;
      eval_ok(s, T[k] + (T[k + 1] - T[k]) * i / 400.0, 0, p);
      for (j = 0; j < spl_dim(s); j++) r += (p[j] - q[j]) * (p[j] - q[j]);
      if (sqrt(r) < best) best = sqrt(r);
    }
  return best;
}


static void same_bits (double a, double b) {
  if (memcmp(&a, &b, sizeof a) != 0) {
    print_error("%a differs from %a\n", a, b);
    fail();
  }
}


static void closest_is_closest_opts_without_a_hierarchy (void **state) {
  static const struct { size_t n, d; int periodic; } cases[] = {
    {12, 2, 0}, {12, 2, 1}, {9, 3, 0}, {9, 3, 1}, {70, 2, 0}, {50, 3, 1}};
  size_t c;
  (void)state;
  for (c = 0; c < sizeof cases / sizeof cases[0]; c++) {
    const size_t n = cases[c].n, d = cases[c].d;
    spl_spline *s = wiggle(n, d, cases[c].periodic);
    double *boxes = (double *)malloc(spl_boxes_size(n, d) * sizeof(double));
    int i;
    assert_non_null(boxes);
    assert_int_equal(spl_boxes(s, boxes, NULL), SPL_OK);
    for (i = 0; i < 60; i++) {
      const spl_near_opts none = {NULL, NULL, 0};
      double q[3], t[4], dist[4], point[3];
      size_t j;
      for (j = 0; j < d; j++)
        q[j] = (j == 0 ? 0.25 * (double)n : 0.0) + (double)n * rnd();
      assert_int_equal(spl_closest_opts(s, NULL, q, NULL, &t[0], &dist[0],
                                        point, NULL), SPL_OK);
      assert_int_equal(spl_closest_opts(s, NULL, q, &none, &t[1], &dist[1],
                                        NULL, NULL), SPL_OK);
      assert_int_equal(spl_closest(s, q, NULL, &t[2], &dist[2], NULL),
                       SPL_OK);
      assert_int_equal(spl_closest(s, q, boxes, &t[3], &dist[3], NULL),
                       SPL_OK);
      for (j = 1; j < 4; j++) {
        same_bits(t[j], t[0]);
        same_bits(dist[j], dist[0]);
      }
      /* and it is the nearest point */
      assert_true(dist[0] <= sampled(s, q) * (1.0 + 1e-12));
    }
    free(boxes);
    spl_free(s);
  }
}


static void closest_fails_as_closest_opts (void **state) {
  spl_spline *s = wiggle(6, 2, 0);
  const double bad[2] = {1.0, INFINITY};
  double t, dist;
  spl_status a, b;
  (void)state;
  assert_int_equal(spl_closest(s, bad, NULL, &t, &dist, &a), SPL_ENONFINITE);
  assert_int_equal(spl_closest_opts(s, NULL, bad, NULL, &t, &dist, NULL, &b),
                   SPL_ENONFINITE);
  assert_string_equal(a.message, b.message);
  assert_int_equal(a.field, b.field);
  assert_int_equal(a.coord, b.coord);
  spl_free(s);
}


/* ts for a batch: sorted or shuffled, with knots, the domain's ends and
** points outside it among them. */
static void batch (const spl_spline *s, double *ts, size_t m, int sorted) {
  const double *T = spl_knots(s);
  const size_t n = spl_count(s);
  double a, b;
  size_t i;
  spl_domain(s, &a, &b);
  for (i = 0; i < m; i++) {
    if (i % 7 == 3) ts[i] = T[(i / 7) % n];
    else if (sorted) ts[i] = a + (b - a) * ((double)i / (double)(m - 1));
    else ts[i] = a + (b - a) * (2.0 * rnd() + 0.5) * 1.2 - 0.1 * (b - a);
  }
  ts[0] = a;
  ts[m - 1] = b;
  if (sorted) ts[m / 2] = b + 0.25;  /* one outside, then back */
}


static void eval_many_is_eval_many_cur_without_a_cursor (void **state) {
  enum { M = 200 };
  static const size_t dims[] = {1, 2, 3, 9};
  static const spl_extrap extraps[] = {SPL_EXTRAP_CUBIC, SPL_EXTRAP_LINEAR,
                                       SPL_EXTRAP_CLAMP};
  size_t z, x;
  (void)state;
  for (z = 0; z < sizeof dims / sizeof dims[0]; z++)
    for (x = 0; x < 3; x++) {
      const size_t d = dims[z], n = 17;
      static double p[17 * 9], ts[M], a[M * 9], b[M * 9], c[M * 9], one[9];
      spl_fit_opts o = spl_fit_opts_default();
      spl_spline *s;
      size_t i, j;
      int order, sorted;
      for (i = 0; i < n * d; i++) p[i] = 3.0 * rnd() + (double)(i / d);
      o.extrapolate = extraps[x];
      s = fit_ok(p, n, d, &o);
      for (sorted = 0; sorted < 2; sorted++)
        for (order = 0; order <= 3; order++) {
          spl_cursor stale = {1000};
          batch(s, ts, M, sorted);
          assert_int_equal(spl_eval_many(s, ts, M, order, a, NULL), SPL_OK);
          assert_int_equal(spl_eval_many_cur(s, ts, M, order, b, NULL, NULL),
                           SPL_OK);
          assert_int_equal(spl_eval_many_cur(s, ts, M, order, c, &stale,
                                             NULL), SPL_OK);
          assert_memory_equal(a, b, M * d * sizeof(double));
          assert_memory_equal(a, c, M * d * sizeof(double));
          for (i = 0; i < M; i++) {  /* and each is spl_eval's */
            eval_ok(s, ts[i], order, one);
            for (j = 0; j < d; j++) same_bits(a[i * d + j], one[j]);
          }
        }
      spl_free(s);
    }
}


static void eval_many_fails_as_eval_many_cur (void **state) {
  static const double p[] = {0, 1, 3, 2, 4};
  const double ts[] = {0.5, 1.5, NAN, 2.0};
  double out[4];
  spl_spline *s = fit_ok(p, 5, 1, NULL);
  spl_status a, b;
  (void)state;
  assert_int_equal(spl_eval_many(s, ts, 4, 0, out, &a), SPL_EDOMAIN);
  assert_int_equal(spl_eval_many_cur(s, ts, 4, 0, out, NULL, &b),
                   SPL_EDOMAIN);
  assert_string_equal(a.message, b.message);
  assert_int_equal(a.item, SPL_ITEM_ELEMENT);
  assert_int_equal(a.index, 2);
  assert_int_equal(b.index, 2);
  assert_int_equal(spl_eval_many(s, ts, 4, 4, out, &a), SPL_EARG);
  assert_int_equal(spl_eval_many_cur(s, ts, 4, 4, out, NULL, &b), SPL_EARG);
  assert_string_equal(a.message, b.message);
  spl_free(s);
}


/* The descriptor tables, row by row as spline.h describes them: each at
** its enum value, every column where it belongs, none left out. */
static void descriptors_sit_at_their_values (void **state) {
  static const struct {
    spl_rule r;
    const char *name;
    int local;
    size_t reach, min_points;
    int own_ends, anticyclic, split;
  } rules[] = {
    {SPL_RULE_C2, "c2", 0, 0, 2, 0, 1, 0},
    {SPL_RULE_CATMULLROM, "catmullrom", 1, 1, 2, 0, 0, 0},
    {SPL_RULE_CARDINAL, "cardinal", 1, 1, 2, 0, 0, 0},
    {SPL_RULE_KB, "kb", 1, 1, 2, 0, 0, 1},
    {SPL_RULE_AKIMA, "akima", 1, 2, 2, 1, 0, 0},
    {SPL_RULE_MAKIMA, "makima", 1, 2, 2, 1, 0, 0},
    {SPL_RULE_PCHIP, "pchip", 1, 1, 2, 1, 0, 0},
    {SPL_RULE_GIVEN, "given", 1, 0, 2, 1, 0, 1},
    {SPL_RULE_FINITEDIFF, "finitediff", 1, 1, 2, 0, 0, 0}};
  static const struct {
    spl_end_kind k;
    const char *name, *key;
    int both;
  } ends[] = {
    {SPL_END_NATURAL, "natural", NULL, 0},
    {SPL_END_CLAMPED, "tangent", "tangent", 0},
    {SPL_END_SECOND, "second", "second", 0},
    {SPL_END_NOTAKNOT, "notaknot", NULL, 0},
    {SPL_END_ROW, "row", "r", 0},
    {SPL_END_PERIODIC, "periodic", NULL, 1},
    {SPL_END_ANTICYCLIC, "anticyclic", NULL, 1}};
  size_t i;
  (void)state;
  for (i = 0; i < sizeof rules / sizeof rules[0]; i++) {
    const spl_rule_info *r = spl_rule_info_of(rules[i].r);
    assert_non_null(r);
    assert_string_equal(r->name, rules[i].name);
    assert_int_equal(r->local, rules[i].local);
    assert_int_equal(r->reach, rules[i].reach);
    assert_int_equal(r->min_points, rules[i].min_points);
    assert_int_equal(r->own_ends, rules[i].own_ends);
    assert_int_equal(r->anticyclic, rules[i].anticyclic);
    assert_int_equal(r->split, rules[i].split);
  }
  assert_null(spl_rule_info_of((spl_rule)i));
  for (i = 0; i < sizeof ends / sizeof ends[0]; i++) {
    const spl_end_info *e = spl_end_info_of(ends[i].k);
    assert_non_null(e);
    assert_string_equal(e->name, ends[i].name);
    if (ends[i].key == NULL) assert_null(e->key);
    else assert_string_equal(e->key, ends[i].key);
    assert_int_equal(e->both, ends[i].both);
  }
  assert_null(spl_end_info_of((spl_end_kind)i));
  assert_string_equal(spl_param_name(SPL_PARAM_POWER), "alpha");
  assert_string_equal(spl_param_name(SPL_PARAM_KNOTS), "knots");
  assert_null(spl_param_name((spl_param)(SPL_PARAM_KNOTS + 1)));
  assert_string_equal(spl_extrap_name(SPL_EXTRAP_CLAMP), "clamp");
  assert_string_equal(spl_extrap_name(SPL_EXTRAP_ERROR), "error");
  assert_null(spl_extrap_name((spl_extrap)(SPL_EXTRAP_ERROR + 1)));
}


/* The one check of "a positive finite number": every bad value named in
** the message as printf prints it (a NaN of either sign as nan), the
** field and the value in the status. */
static void positive_numbers_refused_alike (void **state) {
  static const double p[] = {0, 0, 1, 1, 2, 0, 3, 1};
  const double zero = 0.0, bad[] = {0.0, -1.0, -INFINITY, INFINITY,
                                    zero / zero, -(zero / zero)};
  static const char *const shown[] = {"0", "-1", "-inf", "inf", "nan",
                                      "nan"};
  spl_spline *s = fit_ok(p, 4, 2, NULL);
  double cum[4];
  size_t count, i;
  (void)state;
  assert_int_equal(spl_length_table(s, cum, NULL), SPL_OK);
  for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    char want[80];
    spl_status st;
    snprintf(want, sizeof want, "width must be a positive number, got %s",
             shown[i]);
    assert_int_equal(spl_ribbon(s, cum, bad[i], 0.01, NULL, NULL, NULL,
                                NULL, 0, &count, &st), SPL_EARG);
    assert_string_equal(st.message, want);
    assert_int_equal(st.field, SPL_FIELD_WIDTH);
    assert_memory_equal(&st.value, &bad[i], sizeof st.value);
    snprintf(want, sizeof want,
             "tolerance must be a positive number, got %s", shown[i]);
    assert_int_equal(spl_flatten(s, bad[i], NULL, NULL, 0, &count, &st),
                     SPL_EARG);
    assert_string_equal(st.message, want);
    assert_int_equal(st.field, SPL_FIELD_TOLERANCE);
    assert_int_equal(spl_ribbon(s, cum, 1.0, bad[i], NULL, NULL, NULL,
                                NULL, 0, &count, &st), SPL_EARG);
    assert_string_equal(st.message, want);
  }
  spl_free(s);
}


static void version_macros_spell_the_version (void **state) {
  char v[64];
  (void)state;
  snprintf(v, sizeof v, "%d.%d.%d", SPL_VERSION_MAJOR, SPL_VERSION_MINOR,
           SPL_VERSION_PATCH);
  assert_string_equal(v, SPL_VERSION);
#if SPL_VERSION_MAJOR < 0 || SPL_VERSION_MINOR < 0 || SPL_VERSION_PATCH < 0
  fail();  /* (they are numbers the preprocessor compares) */
#endif
}


int main (void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(closest_is_closest_opts_without_a_hierarchy),
    cmocka_unit_test(closest_fails_as_closest_opts),
    cmocka_unit_test(eval_many_is_eval_many_cur_without_a_cursor),
    cmocka_unit_test(eval_many_fails_as_eval_many_cur),
    cmocka_unit_test(descriptors_sit_at_their_values),
    cmocka_unit_test(positive_numbers_refused_alike),
    cmocka_unit_test(version_macros_spell_the_version),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
