/*
** test_scipy.c -- the core against SciPy's CubicSpline: values and 1st to
** 3rd derivatives, inside and outside the domain, for natural, clamped,
** second-derivative, not-a-knot, mixed and periodic ends, on 1-D, 2-D and
** 3-D data. The numbers come from tests/tools/scipy_reference.py.
*/
#include "helpers.h"
#include "scipy_ref.h"


static spl_end end_from (const char *name, const double *value) {
  spl_end e;
  memset(&e, 0, sizeof e);
  e.value = value;
  if (strncmp(name, "clamped", 7) == 0) e.kind = SPL_END_CLAMPED;
  else if (strncmp(name, "second", 6) == 0) e.kind = SPL_END_SECOND;
  else if (strncmp(name, "not-a-knot", 10) == 0) e.kind = SPL_END_NOTAKNOT;
  else if (strncmp(name, "periodic", 8) == 0) e.kind = SPL_END_PERIODIC;
  else e.kind = SPL_END_NATURAL;
  return e;
}


static spl_fit_opts opts_for (const ref_case *c) {
  spl_fit_opts o = spl_fit_opts_default();
  const char *plus = strchr(c->ends, '+');
  if (strcmp(c->param, "knots") == 0) {
    o.param = SPL_PARAM_KNOTS;
    o.knots = c->knots;
  }
  else if (strcmp(c->param, "uniform") == 0) o.param = SPL_PARAM_UNIFORM;
  else if (strcmp(c->param, "centripetal") == 0)
    o.param = SPL_PARAM_CENTRIPETAL;
  else o.param = SPL_PARAM_CHORD;
  o.first = end_from(c->ends, c->first);
  o.last = end_from(plus ? plus + 1 : c->ends, c->last);
  return o;
}


static void test_case (const ref_case *c) {
  const spl_fit_opts o = opts_for(c);
  spl_spline *s = fit_ok(c->points, c->n, c->d, &o);
  double out[3];
  size_t i, j;
  int order;
  for (i = 0; i < c->n; i++)  /* our knots are SciPy's x */
    assert_near(spl_knots(s)[i], c->knots[i], 1e-14);
  for (order = 0; order <= 3; order++)
    for (i = 0; i < c->m; i++) {
      eval_ok(s, c->ts[i], order, out);
      for (j = 0; j < c->d; j++)
        assert_near(out[j], c->value[order][i * c->d + j], 1e-11);
    }
  spl_free(s);
}


static void all_cases (void **state) {
  size_t i;
  (void)state;
  for (i = 0; i < REF_CASES; i++) {
    print_message("  case %s\n", ref_cases[i].name);
    test_case(&ref_cases[i]);
  }
}


int main (void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(all_cases),
  };
  return cmocka_run_group_tests_name("scipy", tests, NULL, NULL);
}
