/*
** test_identities.c -- properties that hold whatever the data: C2
** continuity at every joint, every end condition really holding,
** interpolation at the knots, exact reproduction of a cubic, small n.
*/
#include "helpers.h"

/* A wiggly 2-D path with uneven chords. */
static const double path[] = {0, 0, 1, 2, 3, 3, 4, 1, 6, 0, 7, 2, 7.5, 4,
                              9, 4.2};
#define PATH_N 8
static const double v_first[] = {1.0, -2.0}, v_last[] = {0.5, 0.5};
static const double c_first[] = {3.0, 1.0}, c_last[] = {-2.0, 0.25};


static spl_fit_opts opts_ends (spl_end_kind first, spl_end_kind last) {
  spl_fit_opts o = spl_fit_opts_default();
  o.first.kind = first;
  o.last.kind = last;
  o.first.value = first == SPL_END_SECOND ? c_first : v_first;
  o.last.value = last == SPL_END_SECOND ? c_last : v_last;
  o.first.a = 1.0; o.first.b = 0.5;  /* used by SPL_END_ROW only */
  o.last.a = -2.0; o.last.b = 1.0;
  return o;
}


/* Value, 1st and 2nd derivative agree from both sides of every joint. */
static void check_c2 (const spl_spline *s) {
  const size_t n = spl_count(s), d = spl_dim(s);
  const double *T = spl_knots(s), *P = spl_points(s);
  size_t k, j;
  int r;
  for (k = 1; k + 1 < n; k++)
    for (j = 0; j < d; j++) {
      const double h = T[k] - T[k - 1];
      for (r = 0; r <= 2; r++)
        assert_near(seg_at(s, k - 1, j, h, r), seg_at(s, k, j, 0.0, r),
                    1e-12);
      assert_near(seg_at(s, k, j, 0.0, 0), P[k * d + j], 0.0);
      assert_near(seg_at(s, k - 1, j, h, 0), P[k * d + j], 1e-13);
    }
}


static void c2_at_every_joint_for_every_end (void **state) {
  static const spl_end_kind kinds[] = {SPL_END_NATURAL, SPL_END_CLAMPED,
                                       SPL_END_SECOND, SPL_END_NOTAKNOT,
                                       SPL_END_ROW};
  static const spl_param params[] = {SPL_PARAM_CHORD, SPL_PARAM_UNIFORM,
                                     SPL_PARAM_CENTRIPETAL};
  size_t a, b, p;
  (void)state;
  for (p = 0; p < 3; p++)
    for (a = 0; a < 5; a++)
      for (b = 0; b < 5; b++) {
        spl_fit_opts o = opts_ends(kinds[a], kinds[b]);
        spl_spline *s;
        o.param = params[p];
        s = fit_ok(path, PATH_N, 2, &o);
        check_c2(s);
        spl_free(s);
      }
}


static void each_end_condition_holds (void **state) {
  static const spl_end_kind kinds[] = {SPL_END_NATURAL, SPL_END_CLAMPED,
                                       SPL_END_SECOND, SPL_END_NOTAKNOT,
                                       SPL_END_ROW};
  size_t a, j;
  (void)state;
  for (a = 0; a < 5; a++) {
    const spl_fit_opts o = opts_ends(kinds[a], kinds[a]);
    spl_spline *s = fit_ok(path, PATH_N, 2, &o);
    const double *T = spl_knots(s), *tan = spl_tangents_out(s);
    const size_t n = PATH_N, L = n - 2;  /* L: the last segment */
    const double hL = T[n - 1] - T[n - 2];
    for (j = 0; j < 2; j++) {
      switch (kinds[a]) {
        case SPL_END_NATURAL:
          assert_near(seg_at(s, 0, j, 0.0, 2), 0.0, 1e-12);
          assert_near(seg_at(s, L, j, hL, 2), 0.0, 1e-12);
          break;
        case SPL_END_CLAMPED:
          assert_near(seg_at(s, 0, j, 0.0, 1), v_first[j], 1e-13);
          assert_near(seg_at(s, L, j, hL, 1), v_last[j], 1e-12);
          break;
        case SPL_END_SECOND:
          assert_near(seg_at(s, 0, j, 0.0, 2), c_first[j], 1e-12);
          assert_near(seg_at(s, L, j, hL, 2), c_last[j], 1e-12);
          break;
        case SPL_END_NOTAKNOT:  /* P''' continuous at P_2 and P_{n-1} */
          assert_near(seg_at(s, 0, j, 0.0, 3), seg_at(s, 1, j, 0.0, 3),
                      1e-11);
          assert_near(seg_at(s, L - 1, j, 0.0, 3), seg_at(s, L, j, 0.0, 3),
                      1e-11);
          break;
        default:  /* a P'_end + b P'_neighbour = r */
          assert_near(1.0 * tan[j] + 0.5 * tan[2 + j], v_first[j], 1e-13);
          assert_near(-2.0 * tan[(n - 1) * 2 + j] + tan[(n - 2) * 2 + j],
                      v_last[j], 1e-12);
          break;
      }
    }
    spl_free(s);
  }
}


static void periodic_and_anticyclic_close_up (void **state) {
  /* a closed 2-D loop: last point = first */
  static const double loop[] = {0, 0, 2, -1, 4, 0, 5, 2, 3, 4, 0, 3, 0, 0};
  size_t r, j;
  int w;
  (void)state;
  for (w = 0; w < 2; w++) {
    spl_fit_opts o = spl_fit_opts_default();
    spl_spline *s;
    double t0, t1, a[2], b[2];
    o.first.kind = o.last.kind = w ? SPL_END_ANTICYCLIC : SPL_END_PERIODIC;
    s = fit_ok(loop, 7, 2, &o);
    check_c2(s);
    spl_domain(s, &t0, &t1);
    for (r = 1; r <= 2; r++) {
      const double hL = t1 - spl_knots(s)[5];
      for (j = 0; j < 2; j++) {
        const double start = seg_at(s, 0, j, 0.0, (int)r);
        const double end = seg_at(s, 5, j, hL, (int)r);
        assert_near(start, w ? -end : end, 1e-11);
      }
    }
    if (!w) {  /* wraps: t and t + period are the same point */
      eval_ok(s, 1.3, 0, a);
      eval_ok(s, 1.3 + 2 * (t1 - t0), 0, b);
      assert_near(a[0], b[0], 1e-12);
      assert_near(a[1], b[1], 1e-12);
      eval_ok(s, 1.3 - 3 * (t1 - t0), 1, a);
      eval_ok(s, 1.3, 1, b);
      assert_near(a[0], b[0], 1e-11);
    }
    spl_free(s);
  }
}


/* p(t) = 1 - 2t + 0.5t^2 + 0.3t^3 and its derivatives. */
static double cubic (double t, int r) {
  switch (r) {
    case 0: return 1 - 2 * t + 0.5 * t * t + 0.3 * t * t * t;
    case 1: return -2 + t + 0.9 * t * t;
    case 2: return 1 + 1.8 * t;
    default: return 1.8;
  }
}


static void reproduces_a_cubic (void **state) {
  static const double knots[] = {-1.0, -0.3, 0.4, 2.0, 2.2, 3.5};
  double y[6], v0, v1, out[1];
  size_t i, pass;
  int r;
  (void)state;
  for (i = 0; i < 6; i++) y[i] = cubic(knots[i], 0);
  v0 = cubic(knots[0], 1);
  v1 = cubic(knots[5], 1);
  for (pass = 0; pass < 2; pass++) {
    spl_fit_opts o = spl_fit_opts_default();
    spl_spline *s;
    o.param = SPL_PARAM_KNOTS;
    o.knots = knots;
    if (pass == 0) o.first.kind = o.last.kind = SPL_END_NOTAKNOT;
    else {
      o.first.kind = o.last.kind = SPL_END_CLAMPED;
      o.first.value = &v0;
      o.last.value = &v1;
    }
    s = fit_ok(y, 6, 1, &o);
    for (i = 0; i <= 60; i++) {
      const double t = -1.5 + 5.5 * (double)i / 60.0;  /* outside too */
      for (r = 0; r <= 3; r++)
        assert_near(eval_ok(s, t, r, out)[0], cubic(t, r), 1e-12);
    }
    spl_free(s);
  }
}


static void small_n (void **state) {
  static const double two[] = {1, 2, 4, 6};  /* 2 points in 2-D */
  static const double three[] = {0, 1, 0};
  static const double three_knots[] = {0, 1, 3};
  spl_fit_opts o = spl_fit_opts_default();
  spl_spline *s;
  double out[2];
  size_t i;
  (void)state;
  /* n = 2, natural and not-a-knot: the straight chord */
  for (i = 0; i < 2; i++) {
    o.first.kind = o.last.kind = i ? SPL_END_NOTAKNOT : SPL_END_NATURAL;
    s = fit_ok(two, 2, 2, &o);
    eval_ok(s, 0.3 * spl_knots(s)[1], 0, out);
    assert_near(out[0], 1 + 0.3 * 3, 1e-14);
    assert_near(out[1], 2 + 0.3 * 4, 1e-14);
    eval_ok(s, 0.7, 2, out);
    assert_near(out[0], 0.0, 1e-14);
    spl_free(s);
  }
  /* n = 2 anticyclic: P'_1 = P'_2 = 0 */
  o.first.kind = o.last.kind = SPL_END_ANTICYCLIC;
  s = fit_ok(two, 2, 2, &o);
  for (i = 0; i < 4; i++) {
    assert_near(spl_tangents_out(s)[i], 0.0, 1e-15);
    assert_near(spl_tangents_in(s)[i], 0.0, 1e-15);
  }
  spl_free(s);
  /* n = 3 not-a-knot: the parabola through (0,0), (1,1), (3,0) */
  o = spl_fit_opts_default();
  o.param = SPL_PARAM_KNOTS;
  o.knots = three_knots;
  o.first.kind = o.last.kind = SPL_END_NOTAKNOT;
  s = fit_ok(three, 3, 1, &o);
  for (i = 0; i < 7; i++) {
    const double t = 0.5 * (double)i;
    assert_near(eval_ok(s, t, 3, out)[0], 0.0, 1e-13);
    assert_near(eval_ok(s, t, 0, out)[0], -t * t / 2 + 1.5 * t, 1e-13);
  }
  spl_free(s);
}


/* A row with a zero diagonal, "P'_2 = v", needs the pivoting solver. */
static void row_without_diagonal (void **state) {
  static const double y[] = {0, 1, 0, 2, 1};
  static const double v = 0.75, zero = 0.0;
  spl_fit_opts o = spl_fit_opts_default();
  spl_spline *s;
  (void)state;
  o.param = SPL_PARAM_UNIFORM;
  o.first.kind = SPL_END_ROW;
  o.first.a = 0.0;
  o.first.b = 1.0;
  o.first.value = &v;
  o.last.kind = SPL_END_CLAMPED;
  o.last.value = &zero;
  s = fit_ok(y, 5, 1, &o);
  assert_near(spl_tangents_out(s)[1], v, 1e-14);
  assert_near(spl_tangents_out(s)[4], 0.0, 1e-14);
  check_c2(s);
  spl_free(s);
}


int main (void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(c2_at_every_joint_for_every_end),
    cmocka_unit_test(each_end_condition_holds),
    cmocka_unit_test(periodic_and_anticyclic_close_up),
    cmocka_unit_test(reproduces_a_cubic),
    cmocka_unit_test(small_n),
    cmocka_unit_test(row_without_diagonal),
  };
  return cmocka_run_group_tests_name("identities", tests, NULL, NULL);
}
