/*
** test_semantics.c -- what a fit means where the first users found it
** wrong: end conditions under the local rules (each checked by its
** defining property, not by a formula), exactness at the knots, Akima
** without overflow and through two points, the rules that make their own
** ends, and |dP|^0 as the uniform parameterisation it is.
*/
#include <float.h>

#include "helpers.h"

static const double path[] = {0, 0, 1, 2, 3, 3, 4, 1, 6, 0, 7, 2, 7.5, 4};
#define PATH_N 7

/* The rules whose end tangents come from the end conditions. */
static const spl_rule row_rules[] = {SPL_RULE_CATMULLROM, SPL_RULE_CARDINAL,
                                     SPL_RULE_KB, SPL_RULE_FINITEDIFF};


/* The order-th derivative of segment k at its start (at_end 0) or its end. */
static double side (const spl_spline *s, size_t k, int at_end, size_t j,
                    int order) {
  const double h = spl_knots(s)[k + 1] - spl_knots(s)[k];
  return seg_at(s, k, j, at_end ? h : 0.0, order);
}


/* The defining property of end e's condition, coordinate j. */
static void end_holds (const spl_spline *s, int e, const spl_end *end,
                       size_t j) {
  const size_t n = spl_count(s);
  const size_t k = e ? n - 2 : 0;        /* the end segment */
  const double tol = 1e-11;
  switch (end->kind) {
    case SPL_END_NATURAL:
      assert_near(side(s, k, e, j, 2), 0.0, tol);
      break;
    case SPL_END_CLAMPED:
      assert_near(side(s, k, e, j, 1), end->value[j], tol);
      break;
    case SPL_END_SECOND:
      assert_near(side(s, k, e, j, 2), end->value[j], tol);
      break;
    case SPL_END_NOTAKNOT:  /* P''' continuous at the second knot */
      assert_near(side(s, e ? n - 2 : 0, 0, j, 3),
                  side(s, e ? n - 3 : 1, 0, j, 3), tol);
      break;
    case SPL_END_ROW:  /* a P'_end + b P'_neighbour (on the end segment) */
      assert_near(end->a * side(s, k, e, j, 1)
                  + end->b * side(s, k, !e, j, 1), end->value[j], tol);
      break;
    default:
      fail();
  }
}


static void local_rules_honour_every_end_kind (void **state) {
  static const spl_end_kind kinds[] = {SPL_END_NATURAL, SPL_END_CLAMPED,
                                       SPL_END_SECOND, SPL_END_NOTAKNOT,
                                       SPL_END_ROW};
  static const double v[2][2] = {{2.0, -1.0}, {0.5, 3.0}};
  static const size_t sizes[] = {3, 4, 5, 7};
  size_t r, a, b, z, j;
  (void)state;
  for (r = 0; r < 4; r++)
    for (a = 0; a < 5; a++)
      for (b = 0; b < 5; b++)
        for (z = 0; z < 4; z++) {
          spl_fit_opts o = spl_fit_opts_default();
          spl_spline *s;
          o.rule = row_rules[r];
          o.param = SPL_PARAM_CENTRIPETAL;
          o.tension = 0.3;
          o.continuity = 0.4;  /* KB: leaving and arriving tangents differ */
          o.bias = -0.2;
          o.first.kind = kinds[a];
          o.last.kind = kinds[b];
          o.first.value = v[0];
          o.last.value = v[1];
          o.first.a = 2.0; o.first.b = 0.5;
          o.last.a = -1.0; o.last.b = 3.0;
          s = fit_ok(path, sizes[z], 2, &o);
          for (j = 0; j < 2; j++) {
            if (!(sizes[z] == 3 && kinds[a] == SPL_END_NOTAKNOT
                  && kinds[b] == SPL_END_NOTAKNOT)) {
              end_holds(s, 0, &o.first, j);
              end_holds(s, 1, &o.last, j);
            }
            else {  /* both ask the same: each end segment a parabola */
              assert_near(side(s, 0, 0, j, 3), 0.0, 1e-11);
              assert_near(side(s, 1, 0, j, 3), 0.0, 1e-11);
            }
          }
          spl_free(s);
        }
}


/* The measurement the issue gives: centripetal Catmull-Rom through five
** points, not-a-knot: P''' at the second knot was 0 on the left and -0.54
** on the right. */
static void catmullrom_notaknot_is_c3_at_the_second_knot (void **state) {
  static const double p5[] = {0, 0, 1, 2, 3, 3, 4, 1, 6, 0};
  spl_fit_opts o = spl_fit_opts_default();
  spl_spline *s;
  size_t j;
  (void)state;
  o.rule = SPL_RULE_CATMULLROM;
  o.param = SPL_PARAM_CENTRIPETAL;
  o.first.kind = o.last.kind = SPL_END_NOTAKNOT;
  s = fit_ok(p5, 5, 2, &o);
  for (j = 0; j < 2; j++) {
    assert_near(side(s, 0, 1, j, 3), side(s, 1, 0, j, 3), 1e-12);
    assert_near(side(s, 3, 0, j, 3), side(s, 2, 0, j, 3), 1e-12);
  }
  assert_true(fabs(side(s, 1, 0, 1, 3)) > 0.1);  /* not trivially zero */
  spl_free(s);
}


/* eval at a knot is the stored point, deriv(t, 1) the stored tangent, bit
** for bit: at the last knot the arriving tangent (the left limit). */
static void exact_at_every_knot (void **state) {
  static const spl_rule rules[] = {SPL_RULE_C2, SPL_RULE_KB, SPL_RULE_AKIMA,
                                   SPL_RULE_PCHIP};
  double xs[40], ys[40];
  size_t r, i, n = 40;
  unsigned seed = 12345u;
  (void)state;
  for (i = 0; i < n; i++) {  /* uneven knots and values: rounding shows */
    seed = seed * 1103515245u + 12345u;
    xs[i] = (i ? xs[i - 1] : 0.0) + 0.1 + (double)(seed >> 16) / 65536.0;
    ys[i] = (double)((seed >> 8) % 1000) / 37.0;
  }
  for (r = 0; r < 4; r++) {
    spl_fit_opts o = spl_fit_opts_default();
    spl_spline *s;
    double v;
    o.rule = rules[r];
    o.param = SPL_PARAM_KNOTS;
    o.knots = xs;
    o.continuity = 0.5;
    s = fit_ok(ys, n, 1, &o);
    for (i = 0; i < n; i++) {
      const double *want = (i + 1 == n ? spl_tangents_in(s)
                                       : spl_tangents_out(s)) + i;
      eval_ok(s, xs[i], 0, &v);
      assert_memory_equal(&v, &ys[i], sizeof v);
      eval_ok(s, xs[i], 1, &v);
      assert_memory_equal(&v, want, sizeof v);
    }
    spl_free(s);
  }
}


/* SciPy's test_no_overflow: a step of A = 1e6 sqrt(DBL_MAX), whose
** tangents are representable, so the fit must not fail; they must be A
** times those of the step of height 1. */
static void akima_does_not_overflow (void **state) {
  const double A = 1e6 * sqrt(DBL_MAX);
  double x[9], y[9], y1[9], v;
  size_t i, r;
  (void)state;
  for (i = 0; i < 9; i++) {
    const double h = i + 1.0 < 4.0 ? 0.0 : i + 1.0 == 4.0 ? 0.5 : 1.0;
    x[i] = i + 1.0;
    y[i] = A * h;
    y1[i] = h;
  }
  for (r = 0; r < 2; r++) {
    spl_fit_opts o = spl_fit_opts_default();
    spl_spline *s, *unit;
    o.rule = r ? SPL_RULE_MAKIMA : SPL_RULE_AKIMA;
    o.param = SPL_PARAM_KNOTS;
    o.knots = x;
    s = fit_ok(y, 9, 1, &o);
    unit = fit_ok(y1, 9, 1, &o);
    for (i = 0; i < 9; i++) {
      assert_near(spl_tangents_out(s)[i] / A, spl_tangents_out(unit)[i],
                  1e-15);
      assert_near(eval_ok(s, x[i], 0, &v)[0], y[i], 0.0);
    }
    assert_near(eval_ok(s, 2.5, 0, &v)[0] / A,
                eval_ok(unit, 2.5, 0, &v)[0], 1e-15);
    spl_free(s);
    spl_free(unit);
  }
}


static void akima_through_two_points_is_a_line (void **state) {
  static const double p[] = {0, 1, 4, 3};
  size_t r, j;
  (void)state;
  for (r = 0; r < 2; r++) {
    spl_fit_opts o = spl_fit_opts_default();
    spl_spline *s;
    double out[2];
    o.rule = r ? SPL_RULE_MAKIMA : SPL_RULE_AKIMA;
    s = fit_ok(p, 2, 2, &o);
    for (j = 0; j < 2; j++) {
      assert_near(spl_tangents_out(s)[j], (p[2 + j] - p[j]) / sqrt(20.0),
                  1e-15);
      assert_near(eval_ok(s, 1.0, 2, out)[j], 0.0, 1e-15);
    }
    spl_free(s);
  }
}


static void own_end_rules_refuse_other_ends (void **state) {
  static const spl_rule rules[] = {SPL_RULE_AKIMA, SPL_RULE_MAKIMA,
                                   SPL_RULE_PCHIP, SPL_RULE_GIVEN};
  static const double v[2] = {1, 0}, tan[PATH_N * 2] = {0};
  static const char *const want[] = {
    "the akima rule makes its own end tangents: only periodic ends apply "
    "(got tangent)",
    "the makima rule makes its own end tangents: only periodic ends apply "
    "(got notaknot)",
    "the pchip rule makes its own end tangents: only periodic ends apply "
    "(got second)",
    "the given rule makes its own end tangents: only periodic ends apply "
    "(got row)"};
  static const spl_end_kind kinds[] = {SPL_END_CLAMPED, SPL_END_NOTAKNOT,
                                       SPL_END_SECOND, SPL_END_ROW};
  size_t r;
  (void)state;
  for (r = 0; r < 4; r++) {
    spl_fit_opts o = spl_fit_opts_default();
    spl_spline *s;
    spl_status st;
    o.rule = rules[r];
    o.tangents = tan;
    o.last.kind = kinds[r];
    o.last.value = v;
    o.last.a = 1.0;
    assert_fails(spl_fit(path, PATH_N, 2, &o, NULL, NULL, &s, &st), st,
                 SPL_EARG, want[r]);
    assert_int_equal(st.field, SPL_FIELD_ENDS);
    o.last.kind = SPL_END_NATURAL;  /* the default: no end asked for */
    spl_free(fit_ok(path, PATH_N, 2, &o));
  }
}


/* |dP|^0 = 1: repeated points are fine, and the knots are uniform's. */
static void power_zero_is_uniform (void **state) {
  static const double dup[] = {0, 0, 1, 1, 1, 1, 3, 1};
  spl_fit_opts o = spl_fit_opts_default(), u = spl_fit_opts_default();
  spl_spline *a, *b;
  size_t i;
  (void)state;
  o.param = SPL_PARAM_POWER;
  o.alpha = 0.0;
  u.param = SPL_PARAM_UNIFORM;
  a = fit_ok(dup, 4, 2, &o);
  b = fit_ok(dup, 4, 2, &u);
  assert_memory_equal(spl_knots(a), spl_knots(b), 4 * sizeof(double));
  for (i = 0; i < 8; i++)
    assert_memory_equal(spl_tangents_out(a) + i, spl_tangents_out(b) + i,
                        sizeof(double));
  spl_free(a);
  spl_free(b);
}


int main (void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(local_rules_honour_every_end_kind),
    cmocka_unit_test(catmullrom_notaknot_is_c3_at_the_second_knot),
    cmocka_unit_test(exact_at_every_knot),
    cmocka_unit_test(akima_does_not_overflow),
    cmocka_unit_test(akima_through_two_points_is_a_line),
    cmocka_unit_test(own_end_rules_refuse_other_ends),
    cmocka_unit_test(power_zero_is_uniform),
  };
  return cmocka_run_group_tests_name("semantics", tests, NULL, NULL);
}
