/*
** test_rules.c -- the tangent rules: SciPy's PCHIP and Akima values (and
** modified Akima), monotonicity, the Catmull-Rom family's identities, ends
** and closed curves, given tangents, and bad options.
*/
#include "helpers.h"
#include "scipy_rules.h"

static const double path[] = {0, 0, 1, 2, 3, 3, 4, 1, 6, 0, 7, 2, 7.5, 4};
#define PATH_N 7


static spl_fit_opts rule_opts (spl_rule rule) {
  spl_fit_opts o = spl_fit_opts_default();
  o.rule = rule;
  return o;
}


static spl_spline *yx_rule (spl_rule rule, const double *x, const double *y,
                            size_t n) {
  spl_fit_opts o = rule_opts(rule);
  o.param = SPL_PARAM_KNOTS;
  o.knots = x;
  return fit_ok(y, n, 1, &o);
}


static void pchip_and_akima_match_scipy (void **state) {
  static const spl_rule rules[] = {SPL_RULE_PCHIP, SPL_RULE_AKIMA,
                                   SPL_RULE_MAKIMA};
  const double *want[] = {rule_pchip, rule_akima, rule_makima};
  const double *at[] = {rule_pchip_at, rule_akima_at, NULL};
  size_t r, i;
  double out[1];
  (void)state;
  for (r = 0; r < 3; r++) {
    spl_spline *s = yx_rule(rules[r], rule_x, rule_y, RULE_N);
    for (i = 0; i < RULE_N; i++) {
      assert_near(spl_tangents_out(s)[i], want[r][i], 1e-13);
      assert_near(spl_tangents_in(s)[i], want[r][i], 1e-13);
    }
    for (i = 0; at[r] && i < RULE_M; i++)
      assert_near(eval_ok(s, rule_ts[i], 0, out)[0], at[r][i], 1e-13);
    spl_free(s);
  }
}


/* Largest overshoot of the curve past the data range of each segment. */
static double overshoot (const spl_spline *s, const double *y, size_t n) {
  const double *T = spl_knots(s);
  double worst = 0.0, out[1];
  size_t k, i;
  for (k = 0; k + 1 < n; k++) {
    const double lo = y[k] < y[k + 1] ? y[k] : y[k + 1];
    const double hi = y[k] < y[k + 1] ? y[k + 1] : y[k];
    for (i = 0; i <= 200; i++) {
      const double v = eval_ok(s, T[k] + (T[k + 1] - T[k]) * i / 200.0, 0,
                               out)[0];
      if (v - hi > worst) worst = v - hi;
      if (lo - v > worst) worst = lo - v;
    }
  }
  return worst;
}


static void pchip_keeps_monotone_data_monotone (void **state) {
  spl_spline *p = yx_rule(SPL_RULE_PCHIP, mono_x, mono_y, MONO_N);
  spl_spline *c = yx_rule(SPL_RULE_C2, mono_x, mono_y, MONO_N);
  double prev = -1e300, out[1];
  size_t i;
  (void)state;
  for (i = 0; i < MONO_N; i++)
    assert_near(spl_tangents_out(p)[i], mono_pchip[i], 1e-13);
  for (i = 0; i <= 5000; i++) {  /* dense samples never decrease */
    const double v = eval_ok(p, 5.0 * i / 5000.0, 0, out)[0];
    assert_true(v >= prev - 1e-15);
    prev = v;
  }
  assert_true(overshoot(p, mono_y, MONO_N) <= 1e-15);
  assert_true(overshoot(c, mono_y, MONO_N) > 0.1);  /* the C2 curve does */
  spl_free(p);
  spl_free(c);
}


static void catmullrom_family (void **state) {
  spl_fit_opts o = rule_opts(SPL_RULE_CATMULLROM);
  spl_spline *u, *cr, *kb, *card, *box;
  size_t k, j;
  (void)state;
  /* uniform: P'_k = (P_{k+1} - P_{k-1}) / 2 */
  o.param = SPL_PARAM_UNIFORM;
  u = fit_ok(path, PATH_N, 2, &o);
  for (k = 1; k + 1 < PATH_N; k++)
    for (j = 0; j < 2; j++)
      assert_near(spl_tangents_out(u)[k * 2 + j],
                  (path[(k + 1) * 2 + j] - path[(k - 1) * 2 + j]) / 2, 1e-15);
  /* chord: the derivative at T_k of the parabola through three points */
  o.param = SPL_PARAM_CHORD;
  cr = fit_ok(path, PATH_N, 2, &o);
  for (k = 1; k + 1 < PATH_N; k++) {
    const double *T = spl_knots(cr);
    const double t0 = T[k - 1], t1 = T[k], t2 = T[k + 1];
    for (j = 0; j < 2; j++) {  /* Lagrange basis derivatives at t1 */
      const double d = path[(k - 1) * 2 + j] * (t1 - t2) / ((t0 - t1) * (t0 - t2))
        + path[k * 2 + j] * (2 * t1 - t0 - t2) / ((t1 - t0) * (t1 - t2))
        + path[(k + 1) * 2 + j] * (t1 - t0) / ((t2 - t0) * (t2 - t1));
      assert_near(spl_tangents_out(cr)[k * 2 + j], d, 1e-13);
    }
  }
  /* kb with T = C = B = 0 is Catmull-Rom; cardinal is (1 - c) times it */
  o.rule = SPL_RULE_KB;
  kb = fit_ok(path, PATH_N, 2, &o);
  o.rule = SPL_RULE_CARDINAL;
  o.tension = 0.25;
  card = fit_ok(path, PATH_N, 2, &o);
  for (k = 1; k + 1 < PATH_N; k++)
    for (j = 0; j < 2; j++) {
      const double t = spl_tangents_out(cr)[k * 2 + j];
      assert_near(spl_tangents_out(kb)[k * 2 + j], t, 1e-15);
      assert_near(spl_tangents_in(kb)[k * 2 + j], t, 1e-15);
      assert_near(spl_tangents_out(card)[k * 2 + j], 0.75 * t, 1e-15);
    }
  /* continuity = -1: box corners, each tangent along its own chord */
  o.rule = SPL_RULE_KB;
  o.tension = 0.0;
  o.continuity = -1.0;
  box = fit_ok(path, PATH_N, 2, &o);
  for (k = 1; k + 1 < PATH_N; k++) {
    const double *to = spl_tangents_out(box) + k * 2;
    const double *ti = spl_tangents_in(box) + k * 2;
    const double *P = path + k * 2;
    /* leaving along P_{k+1} - P_k, arriving along P_k - P_{k-1} */
    assert_near(to[0] * (P[3] - P[1]) - to[1] * (P[2] - P[0]), 0.0, 1e-13);
    assert_near(ti[0] * (P[1] - P[-1]) - ti[1] * (P[0] - P[-2]), 0.0, 1e-13);
    assert_true(fabs(to[0] - ti[0]) + fabs(to[1] - ti[1]) > 1e-3);
  }
  spl_free(u); spl_free(cr); spl_free(kb); spl_free(card); spl_free(box);
}


static void ends_apply_to_local_rules (void **state) {
  static const double v0[] = {2.0, -1.0};
  spl_fit_opts o = rule_opts(SPL_RULE_CATMULLROM);
  spl_spline *s;
  double T1, out[2];
  (void)state;
  s = fit_ok(path, PATH_N, 2, &o);  /* natural by default: P'' = 0 */
  spl_domain(s, NULL, &T1);
  assert_near(eval_ok(s, 0.0, 2, out)[0], 0.0, 1e-13);
  assert_near(out[1], 0.0, 1e-13);
  assert_near(eval_ok(s, T1, 2, out)[0], 0.0, 1e-12);
  spl_free(s);
  o.first.kind = SPL_END_CLAMPED;
  o.first.value = v0;
  o.rule = SPL_RULE_KB;
  o.bias = 0.3;
  s = fit_ok(path, PATH_N, 2, &o);
  assert_near(eval_ok(s, 0.0, 1, out)[0], 2.0, 1e-15);
  assert_near(out[1], -1.0, 1e-15);
  spl_free(s);
}


static void every_rule_closes_a_loop (void **state) {
  static const double loop[] = {0, 0, 2, -1, 4, 0, 5, 2, 3, 4, 0, 3, 0, 0};
  size_t r, j;
  (void)state;
  for (r = 0; spl_rule_info_of((spl_rule)r) != NULL; r++) {  /* every rule */
    spl_fit_opts o = rule_opts((spl_rule)r);
    spl_spline *s;
    double t0, t1, a[2], b[2];
    o.first.kind = o.last.kind = SPL_END_PERIODIC;
    o.tension = 0.2;
    o.bias = 0.1;
    if (r == SPL_RULE_GIVEN) continue;  /* its tangents are the caller's */
    s = fit_ok(loop, 7, 2, &o);
    spl_domain(s, &t0, &t1);
    for (j = 0; j < 2; j++)
      assert_near(spl_tangents_out(s)[12 + j], spl_tangents_out(s)[j], 0.0);
    /* C1 across the wrap: the last segment's end meets the first's start */
    for (j = 0; j < 2; j++) {
      const double h = t1 - spl_knots(s)[5];
      assert_near(seg_at(s, 5, j, h, 0), loop[j], 1e-13);
      assert_near(seg_at(s, 5, j, h, 1), seg_at(s, 0, j, 0.0, 1), 1e-13);
    }
    eval_ok(s, t0 + 0.7, 0, a);
    eval_ok(s, t1 + 0.7, 0, b);
    assert_near(a[0], b[0], 1e-12);
    spl_free(s);
  }
}


/* (D_{k-1} + D_k) / 2 at every interior point, whatever the lengths; the
** ends from the end rows, natural by default. */
static void finite_differences (void **state) {
  static const double lengths[] = {1, 3, 1, 2, 0.5, 1};
  spl_fit_opts o = rule_opts(SPL_RULE_FINITEDIFF);
  spl_spline *s, *cr;
  double T1, out[2];
  size_t k, j;
  (void)state;
  o.param = SPL_PARAM_LENGTHS;
  o.lengths = lengths;
  s = fit_ok(path, PATH_N, 2, &o);
  o.rule = SPL_RULE_CATMULLROM;
  cr = fit_ok(path, PATH_N, 2, &o);
  for (k = 1; k + 1 < PATH_N; k++) {
    const double *T = spl_knots(s);
    for (j = 0; j < 2; j++) {
      const double Da = (path[k * 2 + j] - path[(k - 1) * 2 + j])
                        / (T[k] - T[k - 1]);
      const double Db = (path[(k + 1) * 2 + j] - path[k * 2 + j])
                        / (T[k + 1] - T[k]);
      assert_near(spl_tangents_out(s)[k * 2 + j], 0.5 * (Da + Db), 1e-15);
      assert_near(spl_tangents_in(s)[k * 2 + j], 0.5 * (Da + Db), 0.0);
    }
  }
  /* where neighbouring lengths differ, not the Catmull-Rom tangent */
  for (k = 2 * 1, T1 = 0.0; k < 2 * (PATH_N - 1); k++)
    T1 = fmax(T1, fabs(spl_tangents_out(s)[k] - spl_tangents_out(cr)[k]));
  assert_true(T1 > 1e-2);
  spl_domain(s, NULL, &T1);
  assert_near(eval_ok(s, 0.0, 2, out)[0], 0.0, 1e-13);
  assert_near(eval_ok(s, T1, 2, out)[1], 0.0, 1e-12);
  assert_string_equal(spl_rule_info_of(SPL_RULE_FINITEDIFF)->name,
                      "finitediff");
  spl_free(s);
  spl_free(cr);
}


/* The descriptors: a name for each rule, unique; what they say holds. */
static void every_rule_is_described (void **state) {
  const spl_rule_info *a, *b;
  size_t r, q, count = 0;
  (void)state;
  for (r = 0; (a = spl_rule_info_of((spl_rule)r)) != NULL; r++, count++) {
    assert_true(a->name != NULL && a->name[0] != '\0');
    assert_true(a->min_points >= 2);
    assert_true(a->local || a->reach == 0);
    for (q = 0; q < r; q++)
      if ((b = spl_rule_info_of((spl_rule)q)) != NULL)
        assert_true(strcmp(a->name, b->name) != 0);
  }
  assert_int_equal(count, SPL_RULE_FINITEDIFF + 1);
  assert_null(spl_rule_info_of((spl_rule)count));
  assert_null(spl_rule_info_of((spl_rule)-1));
  assert_false(spl_rule_info_of(SPL_RULE_C2)->local);
  assert_true(spl_rule_info_of(SPL_RULE_KB)->split);
  assert_true(spl_rule_info_of(SPL_RULE_PCHIP)->own_ends);
  assert_int_equal(spl_rule_info_of(SPL_RULE_AKIMA)->reach, 2);
  assert_string_equal(spl_end_info_of(SPL_END_CLAMPED)->key, "tangent");
  assert_null(spl_end_info_of(SPL_END_NOTAKNOT)->key);
  assert_true(spl_end_info_of(SPL_END_ANTICYCLIC)->both);
  assert_null(spl_end_info_of((spl_end_kind)7));
  assert_string_equal(spl_param_name(SPL_PARAM_CENTRIPETAL), "centripetal");
  assert_null(spl_param_name((spl_param)6));
  assert_string_equal(spl_extrap_name(SPL_EXTRAP_CLAMP), "clamp");
  assert_null(spl_extrap_name((spl_extrap)5));
}


static void given_tangents (void **state) {
  static const double y[] = {0, 1, 0};
  static const double tan[] = {1, 0, -1}, tan_in[] = {1, 2, -1};
  spl_fit_opts o = rule_opts(SPL_RULE_GIVEN);
  spl_spline *s;
  double F[4], out[1];
  (void)state;
  o.param = SPL_PARAM_UNIFORM;
  o.tangents = tan;
  o.tangents_in = tan_in;
  s = fit_ok(y, 3, 1, &o);
  assert_near(spl_tangents_out(s)[1], 0.0, 0.0);
  assert_near(spl_tangents_in(s)[1], 2.0, 0.0);
  spl_blend(0.4, 1.0, 0, F);  /* segment 1: P_1, out_1, P_2, in_2 */
  assert_near(eval_ok(s, 0.4, 0, out)[0], F[1] * 1 + F[2] * 1 + F[3] * 2,
              1e-15);
  spl_free(s);
}


static void bad_rule_options (void **state) {
  static const double y[] = {0, 1, 0}, bad_tan[] = {1, NAN, 0};
  static const double zero[] = {0.0};
  spl_fit_opts o = rule_opts((spl_rule)77);
  spl_spline *s;
  spl_status st;
  (void)state;
  assert_fails(spl_fit(path, PATH_N, 2, &o, NULL, NULL, &s, &st), st,
               SPL_EARG, "unknown tangent rule 77");
  o = rule_opts(SPL_RULE_KB);
  o.continuity = NAN;
  assert_fails(spl_fit(path, PATH_N, 2, &o, NULL, NULL, &s, &st), st,
               SPL_ENONFINITE, "continuity must be a finite number");
  o = rule_opts(SPL_RULE_CARDINAL);
  o.tension = INFINITY;
  assert_fails(spl_fit(path, PATH_N, 2, &o, NULL, NULL, &s, &st), st,
               SPL_ENONFINITE, "tension must be a finite number (got inf)");
  o = rule_opts(SPL_RULE_PCHIP);
  o.first.kind = o.last.kind = SPL_END_ANTICYCLIC;
  assert_fails(spl_fit(path, PATH_N, 2, &o, NULL, NULL, &s, &st), st,
               SPL_EARG, "anticyclic ends need the c2 rule (got pchip)");
  o = rule_opts(SPL_RULE_GIVEN);
  assert_fails(spl_fit(y, 3, 1, &o, NULL, NULL, &s, &st), st, SPL_EARG,
               "needs tangents");
  o.tangents = bad_tan;
  assert_fails(spl_fit(y, 3, 1, &o, NULL, NULL, &s, &st), st,
               SPL_ENONFINITE, "given tangent 2, coordinate 1 is not finite");
  /* a row with a = 0 cannot give a local rule its end tangent */
  o = rule_opts(SPL_RULE_CATMULLROM);
  o.first.kind = SPL_END_ROW;
  o.first.a = 0.0;
  o.first.b = 1.0;
  o.first.value = zero;
  assert_fails(spl_fit(y, 3, 1, &o, NULL, NULL, &s, &st), st,
               SPL_ESINGULAR, "first end: a = 0 leaves P'_1 undetermined");
  assert_null(s);
}


int main (void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(pchip_and_akima_match_scipy),
    cmocka_unit_test(pchip_keeps_monotone_data_monotone),
    cmocka_unit_test(catmullrom_family),
    cmocka_unit_test(ends_apply_to_local_rules),
    cmocka_unit_test(every_rule_closes_a_loop),
    cmocka_unit_test(finite_differences),
    cmocka_unit_test(every_rule_is_described),
    cmocka_unit_test(given_tangents),
    cmocka_unit_test(bad_rule_options),
  };
  return cmocka_run_group_tests_name("rules", tests, NULL, NULL);
}
