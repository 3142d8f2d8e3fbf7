/*
** test_keys.c -- keyframe curves (spl_keys_*): each mode's slopes against
** its formula, clamped curves inside their keys' range, default weights
** equal to the Hermite spline with the same slopes, weighted values
** against an independent bisection of x(u) = t, insert_at leaving the
** curve unchanged, every extrapolation, the exact range, and every bad
** input named by key and field.
*/
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>

#include "helpers.h"

#define THIRD (1.0 / 3.0)

static spl_keys *build (const spl_keys_def *def) {
  spl_keys *c = NULL;
  spl_status st;
  if (spl_keys_new(def, NULL, NULL, &c, &st) != SPL_OK) {
    print_error("build failed: %s\n", st.message);
    fail();
  }
  return c;
}

static double at (const spl_keys *c, double t, int order) {
  double v[4];
  spl_status st;
  if (spl_keys_eval(c, t, order, v, NULL, &st) != SPL_OK) {
    print_error("eval failed: %s\n", st.message);
    fail();
  }
  return v[0];
}

static spl_keys_def def1 (size_t n, const double *t, const double *v) {
  spl_keys_def def;
  memset(&def, 0, sizeof def);
  def.n = n;
  def.d = 1;
  def.t = t;
  def.v = v;
  return def;
}

/* A deterministic generator in [0, 1). */
static double rnd (unsigned long *s) {
  *s = *s * 6364136223846793005UL + 1442695040888963407UL;
  return (double)((*s >> 11) & ((1UL << 53) - 1)) / 9007199254740992.0;
}

static const double T5[] = {0, 1, 3, 3.5, 6};
static const double V5[] = {0, 2, 1, 4, 4.5};

static double sec (int k) { return (V5[k + 1] - V5[k]) / (T5[k + 1] - T5[k]); }

static void auto_linear_flat_free_slopes (void **state) {
  int modes[5], outm[5];
  double sin_[5], sout[5];
  spl_keys_def def = def1(5, T5, V5), got;
  spl_keys *c;
  int k;
  (void)state;
  c = build(&def);  /* all auto */
  spl_keys_def_of(c, &got);
  for (k = 1; k < 4; k++) {
    const double h0 = T5[k] - T5[k - 1], h1 = T5[k + 1] - T5[k];
    const double want = (h1 * sec(k - 1) + h0 * sec(k)) / (h0 + h1);
    assert_near(got.in_slope[k], want, 1e-15);
    assert_near(got.out_slope[k], want, 1e-15);
  }
  assert_near(got.out_slope[0], sec(0), 1e-15);
  assert_near(got.in_slope[4], sec(3), 1e-15);
  spl_keys_free(c);
  for (k = 0; k < 5; k++) modes[k] = outm[k] = SPL_KEY_LINEAR;
  def.in_mode = modes;
  def.out_mode = outm;
  c = build(&def);
  spl_keys_def_of(c, &got);
  for (k = 0; k < 5; k++) {
    assert_near(got.in_slope[k], sec(k > 0 ? k - 1 : 0), 1e-15);
    assert_near(got.out_slope[k], sec(k < 4 ? k : 3), 1e-15);
  }
  /* a segment linear on both sides is its straight line */
  assert_near(at(c, 2.0, 0), 2.0 + sec(1) * 1.0, 1e-15);
  assert_near(at(c, 2.0, 2), 0.0, 1e-15);
  spl_keys_free(c);
  for (k = 0; k < 5; k++) {
    modes[k] = outm[k] = k % 2 ? SPL_KEY_FLAT : SPL_KEY_FREE;
    sin_[k] = -k;
    sout[k] = 2 * k;
  }
  def.in_slope = sin_;
  def.out_slope = sout;
  c = build(&def);
  spl_keys_def_of(c, &got);
  for (k = 0; k < 5; k++) {
    assert_true(got.in_slope[k] == (k % 2 ? 0.0 : -k));
    assert_true(got.out_slope[k] == (k % 2 ? 0.0 : 2 * k));
    assert_true(got.in_mode[k] == modes[k]);
  }
  spl_keys_free(c);
}

static void clamped_slopes (void **state) {
  /* key 2 (index 1) an extremum, key 4 (index 3) limited */
  static const double t[] = {0, 1, 2, 3, 4, 5};
  static const double v[] = {0, 2, 1, 1.1, 3, 3};
  int modes[6];
  double w[6];
  spl_keys_def def = def1(6, t, v), got;
  spl_keys *c;
  int k;
  (void)state;
  for (k = 0; k < 6; k++) modes[k] = SPL_KEY_CLAMPED, w[k] = THIRD;
  def.in_mode = def.out_mode = modes;
  c = build(&def);
  spl_keys_def_of(c, &got);
  assert_true(got.out_slope[0] == 0.0 && got.in_slope[5] == 0.0);
  assert_true(got.in_slope[1] == 0.0 && got.out_slope[1] == 0.0);
  /* index 2: v = 1 equals neither neighbour's side: 2 > 1 < 1.1: extremum */
  assert_true(got.in_slope[2] == 0.0);
  /* index 3: auto (0.1 + 1.9) / 2 = 1, limited by 0.1 / (dt/3) = 0.3 */
  assert_near(got.in_slope[3], 0.3, 1e-15);
  assert_near(got.out_slope[3], 0.3, 1e-15);
  /* index 4: 3 = next value: 0 */
  assert_true(got.in_slope[4] == 0.0);
  spl_keys_free(c);
  /* broken: in clamped, out auto: only the arriving side's limit */
  {
    int in[6], out[6];
    for (k = 0; k < 6; k++) in[k] = SPL_KEY_CLAMPED, out[k] = SPL_KEY_AUTO;
    def.in_mode = in;
    def.out_mode = out;
    c = build(&def);
    spl_keys_def_of(c, &got);
    assert_near(got.in_slope[3], 0.3, 1e-15);
    assert_near(got.out_slope[3], 1.0, 1e-15);
    spl_keys_free(c);
    /* with a smaller leaving weight the leaving limit is 1.9 / 0.1 = 19:
    ** the arriving one still rules a both-sides clamped key */
    for (k = 0; k < 6; k++) in[k] = out[k] = SPL_KEY_CLAMPED, w[k] = 0.1;
    def.in_mode = in;
    def.out_mode = out;
    def.in_weight = w;
    c = build(&def);
    spl_keys_def_of(c, &got);
    assert_near(got.in_slope[3], 1.0, 1e-15);  /* 0.1 / 0.1 = 1: not limiting */
    spl_keys_free(c);
  }
}

static void clamped_stays_in_range (void **state) {
  enum { N = 40 };
  double t[N], v[N], wi[N], wo[N];
  int modes[N];
  unsigned long seed = 7;
  int trial, k, i;
  (void)state;
  for (trial = 0; trial < 50; trial++) {
    spl_keys_def def;
    spl_keys *c;
    t[0] = 0;
    for (k = 0; k < N; k++) {
      if (k > 0) t[k] = t[k - 1] + 0.01 + rnd(&seed) * 3;
      v[k] = (rnd(&seed) - 0.5) * 10;
      wi[k] = 0.02 + 0.98 * rnd(&seed);
      wo[k] = 0.02 + 0.98 * rnd(&seed);
      modes[k] = SPL_KEY_CLAMPED;
    }
    def = def1(N, t, v);
    def.in_mode = def.out_mode = modes;
    def.in_weight = wi;
    def.out_weight = wo;
    c = build(&def);
    for (k = 0; k + 1 < N; k++) {
      const double lo = fmin(v[k], v[k + 1]), hi = fmax(v[k], v[k + 1]);
      for (i = 0; i <= 50; i++) {
        const double x = at(c, t[k] + (t[k + 1] - t[k]) * i / 50.0, 0);
        assert_true(x >= lo - 1e-12 && x <= hi + 1e-12);
      }
    }
    spl_keys_free(c);
  }
}

/* Default weights: the Hermite spline through the keys with the resolved
** slopes as given tangents, at its knots the keys' times. */
static void default_weights_are_hermite (void **state) {
  static const double t[] = {0, 0.5, 2, 2.25, 4, 7};
  static const double v[] = {1, 0, 3, -1, 2, 1, 0, 0, 5, 5, 1, -2};
  spl_keys_def def, got;
  spl_keys *c;
  spl_spline *s;
  spl_fit_opts o = spl_fit_opts_default();
  int i;
  (void)state;
  memset(&def, 0, sizeof def);
  def.n = 6;
  def.d = 2;
  def.t = t;
  def.v = v;
  c = build(&def);
  spl_keys_def_of(c, &got);
  o.param = SPL_PARAM_KNOTS;
  o.knots = t;
  o.rule = SPL_RULE_GIVEN;
  o.tangents = got.out_slope;
  o.tangents_in = got.in_slope;
  s = fit_ok(v, 6, 2, &o);
  for (i = 0; i <= 700; i++) {
    const double x = 7.0 * i / 700.0;
    double a[2], b[2];
    int order, j;
    for (order = 0; order <= 2; order++) {
      spl_keys_eval(c, x, order, a, NULL, NULL);
      eval_ok(s, x, order, b);
      for (j = 0; j < 2; j++) assert_near(a[j], b[j], 1e-14);
    }
  }
  spl_free(s);
  spl_keys_free(c);
}

/* The Bezier of one segment, its x solved by plain bisection. */
static double by_bisection (double t0, double t1, double a, double b,
                            const double y[4], double t) {
  double lo = 0, hi = 1;
  const double dt = t1 - t0;
  const double x[4] = {t0, t0 + a * dt, t1 - b * dt, t1};
  int i;
  for (i = 0; i < 200 && hi - lo > 1e-16; i++) {
    const double u = 0.5 * (lo + hi), w = 1 - u;
    const double xu = w * w * w * x[0] + 3 * w * w * u * x[1]
                      + 3 * w * u * u * x[2] + u * u * u * x[3];
    if (xu < t) lo = u;
    else hi = u;
  }
  {
    const double u = 0.5 * (lo + hi), w = 1 - u;
    return w * w * w * y[0] + 3 * w * w * u * y[1] + 3 * w * u * u * y[2]
           + u * u * u * y[3];
  }
}

static void weighted_against_bisection (void **state) {
  static const double t[] = {0, 2, 3, 7};
  static const double v[] = {0, 4, -1, 2};
  static const double wi[] = {0.5, 0.9, 0.05, 1.0};
  static const double wo[] = {1.0, 0.2, 0.7, 0.3};
  spl_keys_def def = def1(4, t, v), got;
  spl_keys *c;
  int k, i;
  (void)state;
  def.in_weight = wi;
  def.out_weight = wo;
  c = build(&def);
  spl_keys_def_of(c, &got);
  for (k = 0; k < 3; k++) {
    const double dt = t[k + 1] - t[k];
    const double y[4] = {v[k], v[k] + wo[k] * dt * got.out_slope[k],
                         v[k + 1] - wi[k + 1] * dt * got.in_slope[k + 1],
                         v[k + 1]};
    for (i = 0; i <= 400; i++) {
      const double x = t[k] + dt * i / 400.0;
      assert_near(at(c, x, 0), by_bisection(t[k], t[k + 1], wo[k], wi[k + 1],
                                            y, x), 1e-13);
    }
    /* the slope against a central difference of the bisected values */
    for (i = 1; i < 40; i++) {
      const double x = t[k] + dt * i / 40.0, e = 1e-6;
      const double fd = (by_bisection(t[k], t[k + 1], wo[k], wi[k + 1], y,
                                      x + e)
                         - by_bisection(t[k], t[k + 1], wo[k], wi[k + 1], y,
                                        x - e)) / (2 * e);
      assert_near(at(c, x, 1), fd, 1e-6);
    }
  }
  /* both weights 1: x'(1/2) = 0, still solved to rounding */
  {
    static const double w1[] = {1, 1, 1, 1};
    def.in_weight = def.out_weight = w1;
    spl_keys_free(c);
    c = build(&def);
    spl_keys_def_of(c, &got);
    for (i = 0; i <= 400; i++) {
      const double x = 2.0 + i / 400.0;
      const double y[4] = {4, 4 + got.out_slope[1], -1 - got.in_slope[2], -1};
      /* x'(1/2) = 0: near the middle x(u) = t pins u (so the value) only
      ** to the cube root of the rounding, for any solver */
      assert_near(at(c, x, 0), by_bisection(2, 3, 1, 1, y, x), 1e-4);
    }
  }
  spl_keys_free(c);
}

/* The cursor changes the work, never the answer: the same bits as
** without one, whatever it holds -- a forward sweep in small steps (its
** part changing), a backward one, jumps, a cursor another curve left (one
** with the same first keys: the part it holds may be of equal weights and
** times), weights from 0.02 to 1 -- and the cold solve's values to
** rounding, which weighted_against_bisection checks. */
static void cursor_matches_cold_solves (void **state) {
  enum { NK = 40, NT = 6000 };
  double t[NK], v[NK], wi[NK], wo[NK];
  unsigned long seed = 7;
  spl_keys_def def;
  spl_keys *c, *other;
  spl_keys_cursor cur = SPL_KEYS_CURSOR_INIT;
  int i, order, pass;
  (void)state;
  for (i = 0; i < NK; i++) {
    seed = seed * 6364136223846793005UL + 1442695040888963407UL;
    t[i] = i == 0 ? 0.0 : t[i - 1] + 0.05 + (double)(seed >> 40) / 16777216.0;
    v[i] = (double)((seed >> 20) & 1023) / 100.0;
    wi[i] = 0.02 + 0.98 * (double)((seed >> 30) & 1023) / 1023.0;
    wo[i] = i % 7 == 3 ? 1.0 : 0.02 + 0.98 * (double)((seed >> 10) & 1023) / 1023.0;
  }
  def = def1(NK, t, v);
  def.in_weight = wi;
  def.out_weight = wo;
  c = build(&def);
  def.n = 5;
  other = build(&def);
  for (pass = 0; pass < 4; pass++)
    for (i = 0; i < NT; i++) {
      const double f = pass == 0 ? (double)i / NT : pass == 1
                       ? 1.0 - (double)i / NT : pass == 2
                       ? (double)((i * 2654435761u) % NT) / NT
                       : (double)(i / 2) / NT;
      const double x = t[NK - 1] * f;
      double got[4], want;
      if (pass == 3 && i % 2 == 1) {  /* a cursor another curve left */
        double ignored;
        spl_keys_eval(other, t[4] * f, 0, &ignored, &cur, NULL);
      }
      for (order = 0; order <= 2; order++) {
        assert_int_equal(spl_keys_eval(c, x, order, got, &cur, NULL), SPL_OK);
        assert_int_equal(spl_keys_eval(c, x, order, &want, NULL, NULL),
                         SPL_OK);
        if (memcmp(got, &want, sizeof want) != 0)
          fail_msg("order %d at %.17g: %.17g with the cursor, %.17g "
                   "without", order, x, got[0], want);
      }
    }
  spl_keys_free(c);
  spl_keys_free(other);
}

static void insert_at_keeps_the_curve (void **state) {
  static const double t[] = {0, 2, 3, 7, 8};
  static const double v[] = {0, 4, -1, 2, 2};
  static const double wi[] = {0.5, 0.5, THIRD, 0.4, THIRD};
  static const double wo[] = {0.6, THIRD, 0.7, THIRD, THIRD};
  int out_mode[5] = {SPL_KEY_AUTO, SPL_KEY_CLAMPED, SPL_KEY_AUTO,
                     SPL_KEY_CONSTANT, SPL_KEY_AUTO};
  static const double at_t[] = {0.7, 2.5, 4.1, 6.9, 7.5};
  spl_keys_def def = def1(5, t, v);
  spl_keys *c;
  size_t i;
  (void)state;
  def.in_weight = wi;
  def.out_weight = wo;
  def.out_mode = out_mode;
  c = build(&def);
  for (i = 0; i < sizeof at_t / sizeof at_t[0]; i++) {
    const size_t bytes = spl_keys_size(6, 1);
    void *mem = malloc(bytes);
    spl_keys *c2;
    spl_status st;
    int j, order;
    if (spl_keys_insert_at_into(c, at_t[i], mem, bytes, &c2, &st) != SPL_OK) {
      print_error("insert_at(%g): %s\n", at_t[i], st.message);
      fail();
    }
    assert_int_equal(spl_keys_count(c2), 6);
    for (j = -100; j <= 900; j++)
      for (order = 0; order <= 1; order++) {
        const double x = j / 100.0;
        if (order == 1 && x > 6.999 && x < 7.001) continue;  /* the jump */
        assert_near(at(c2, x, order), at(c, x, order), 1e-12);
      }
    free(mem);
  }
  spl_keys_free(c);
}

static void insert_at_refuses_weights_above_1 (void **state) {
  static const double t[] = {0, 1};
  static const double v[] = {0, 1};
  static const double w[] = {1, 1};
  spl_keys_def def = def1(2, t, v);
  spl_keys *c, *c2;
  spl_status st;
  char mem[1024];
  double *aligned = (double *)(void *)mem;
  (void)state;
  def.in_weight = def.out_weight = w;
  c = build(&def);
  assert_fails(spl_keys_insert_at_into(c, 0.8, aligned, sizeof mem, &c2, &st),
               st, SPL_EARG, "above 1");
  assert_int_equal(st.field, SPL_FIELD_KEY_OUT_WEIGHT);
  assert_int_equal(st.item, SPL_ITEM_KEY);
  assert_int_equal(st.index, 0);
  assert_true(c2 == NULL);
  assert_fails(spl_keys_insert_at_into(c, 0.5, aligned, sizeof mem, &c2, &st),
               st, SPL_EARG, "flat");
  assert_fails(spl_keys_insert_at_into(c, 1.0, aligned, sizeof mem, &c2, &st),
               st, SPL_EDOMAIN, "strictly between");
  /* both weights 1 split nowhere (the right half's in_weight exceeds 1
  ** left of the middle): 0.8 splits */
  assert_fails(spl_keys_insert_at_into(c, 0.2, aligned, sizeof mem, &c2, &st),
               st, SPL_EARG, "key 3's in_weight");
  spl_keys_free(c);
  {
    static const double w8[] = {0.8, 0.8};
    def.in_weight = def.out_weight = w8;
    c = build(&def);
    assert_int_equal(spl_keys_insert_at_into(c, 0.2, aligned, sizeof mem, &c2,
                                             &st), SPL_OK);
    assert_near(at(c2, 0.1, 0), at(c, 0.1, 0), 1e-13);
    spl_keys_free(c);
  }
}

static spl_keys *with_ends (spl_key_extrap pre, spl_key_extrap post) {
  spl_keys_def def = def1(5, T5, V5);
  def.pre = pre;
  def.post = post;
  return build(&def);
}

static void every_extrapolation (void **state) {
  const double P = 6.0, delta = 4.5;
  spl_keys *c;
  spl_keys_def got;
  int i;
  (void)state;
  c = with_ends(SPL_KEYS_CONSTANT, SPL_KEYS_LINEAR);
  spl_keys_def_of(c, &got);
  assert_true(at(c, -3, 0) == 0.0 && at(c, -3, 1) == 0.0);
  assert_near(at(c, 8, 0), 4.5 + 2 * got.in_slope[4], 1e-15);
  assert_near(at(c, 8, 1), got.in_slope[4], 1e-15);
  assert_true(at(c, 8, 2) == 0.0);
  spl_keys_free(c);
  c = with_ends(SPL_KEYS_LINEAR, SPL_KEYS_CYCLE);
  spl_keys_def_of(c, &got);
  assert_near(at(c, -2, 0), -2 * got.out_slope[0], 1e-15);
  for (i = 1; i < 60; i++) {  /* t_1 + P is the last key */
    const double x = 0.1 * i;
    assert_near(at(c, x + P, 0), at(c, x, 0), 1e-13);
    assert_near(at(c, x + 3 * P, 1), at(c, x, 1), 1e-12);
  }
  spl_keys_free(c);
  c = with_ends(SPL_KEYS_CYCLE_OFFSET, SPL_KEYS_CYCLE_OFFSET);
  for (i = 1; i < 60; i++) {
    const double x = 0.1 * i;
    assert_near(at(c, x + P, 0), at(c, x, 0) + delta, 1e-13);
    assert_near(at(c, x - 2 * P, 0), at(c, x, 0) - 2 * delta, 1e-13);
    assert_near(at(c, x - 2 * P, 1), at(c, x, 1), 1e-12);
  }
  spl_keys_free(c);
  c = with_ends(SPL_KEYS_PINGPONG, SPL_KEYS_PINGPONG);
  for (i = 1; i < 60; i++) {
    const double r = 0.1 * i;
    assert_near(at(c, 6 + r, 0), at(c, 6 - r, 0), 1e-13);
    assert_near(at(c, -r, 0), at(c, r, 0), 1e-13);
    assert_near(at(c, -r, 1), -at(c, r, 1), 1e-12);
    assert_near(at(c, 12 + r, 0), at(c, r, 0), 1e-13);
  }
  spl_keys_free(c);
}

static void constant_and_keys (void **state) {
  int out_mode[5] = {SPL_KEY_CONSTANT, SPL_KEY_AUTO, SPL_KEY_CONSTANT,
                     SPL_KEY_AUTO, SPL_KEY_AUTO};
  spl_keys_def def = def1(5, T5, V5), got;
  spl_keys *c;
  int k;
  (void)state;
  def.out_mode = out_mode;
  c = build(&def);
  assert_true(at(c, 0.999, 0) == 0.0 && at(c, 1.0, 0) == 2.0);
  assert_true(at(c, 3.4, 0) == 1.0 && at(c, 3.5, 0) == 4.0);
  assert_true(at(c, 0.5, 1) == 0.0);
  for (k = 0; k < 5; k++) assert_true(at(c, T5[k], 0) == V5[k]);
  spl_keys_def_of(c, &got);
  assert_true(isnan(got.out_slope[0]) && isnan(got.out_slope[2]));
  spl_keys_free(c);
}

static void range_is_exact (void **state) {
  static const double t[] = {0, 2, 3, 7};
  static const double v[] = {0, 4, -1, 2};
  static const double wi[] = {0.5, 0.9, 0.05, 1.0};
  static const double wo[] = {1.0, 0.2, 0.7, 0.3};
  static const double spans[][2] = {{0, 7}, {0.5, 2.7}, {-3, 20},
                                    {-30, -12.5}, {5, 5}};
  int e;
  (void)state;
  for (e = SPL_KEYS_CONSTANT; e <= SPL_KEYS_PINGPONG; e++) {
    spl_keys_def def = def1(4, t, v);
    spl_keys *c;
    size_t s;
    def.in_weight = wi;
    def.out_weight = wo;
    def.pre = def.post = (spl_key_extrap)e;
    c = build(&def);
    for (s = 0; s < sizeof spans / sizeof spans[0]; s++) {
      double lo, hi, slo = HUGE_VAL, shi = -HUGE_VAL;
      int i;
      const int m = 200000;
      assert_int_equal(spl_keys_range(c, spans[s][0], spans[s][1], &lo, &hi,
                                      NULL), SPL_OK);
      for (i = 0; i <= m; i++) {
        const double x = at(c, spans[s][0] + (spans[s][1] - spans[s][0]) * i
                               / m, 0);
        slo = fmin(slo, x);
        shi = fmax(shi, x);
      }
      assert_true(lo <= slo + 1e-12 && hi >= shi - 1e-12);
      assert_near(lo, slo, 1e-6);
      assert_near(hi, shi, 1e-6);
    }
    spl_keys_free(c);
  }
}

static void batch_equals_scalar (void **state) {
  static const double wi[] = {0.5, 0.9, 0.05, 1.0, 0.3};
  spl_keys_def def = def1(5, T5, V5);
  spl_keys *c;
  double ts[300], out[300];
  spl_keys_cursor cur = SPL_KEYS_CURSOR_INIT;
  int i;
  (void)state;
  def.in_weight = wi;
  def.pre = SPL_KEYS_PINGPONG;
  def.post = SPL_KEYS_CYCLE_OFFSET;
  c = build(&def);
  for (i = 0; i < 300; i++) ts[i] = -8 + 0.07 * i;
  assert_int_equal(spl_keys_eval_many(c, ts, 300, 0, out, &cur, NULL), SPL_OK);
  for (i = 0; i < 300; i++) {  /* the cursor's guesses: the same bits */
    const double want = at(c, ts[i], 0);
    assert_memory_equal(&out[i], &want, sizeof want);
  }
  ts[7] = NAN;
  {
    spl_status st;
    assert_fails(spl_keys_eval_many(c, ts, 300, 0, out, NULL, &st), st,
                 SPL_EDOMAIN, "not finite");
    assert_int_equal(st.index, 7);
  }
  spl_keys_free(c);
}

/* A bad key: the code, the field, the key (0-based) and a message naming
** the key (1-based). */
static void expect_bad (const spl_keys_def *def, spl_code code,
                        spl_field field, size_t key, const char *part) {
  spl_keys *c = (spl_keys *)1;
  spl_status st;
  char name[16];
  assert_fails(spl_keys_new(def, NULL, NULL, &c, &st), st, code, part);
  assert_true(c == NULL);
  assert_int_equal(st.field, field);
  assert_int_equal(st.item, SPL_ITEM_KEY);
  assert_int_equal(st.index, key);
  snprintf(name, sizeof name, "key %d:", (int)key + 1);
  assert_non_null(strstr(st.message, name));
}

static void bad_input (void **state) {
  static const double t_bad[] = {0, 1, 1, 2};
  static const double v[] = {0, 1, 2, 3};
  static const double t[] = {0, 1, 2, 3};
  spl_keys_def def = def1(4, t_bad, v);
  int in[4] = {0, 0, 0, 0}, out[4] = {0, 0, 0, 0};
  double w[4] = {THIRD, THIRD, 1.5, THIRD};
  double slopes[4] = {NAN, NAN, NAN, NAN};
  (void)state;
  expect_bad(&def, SPL_EKNOTS, SPL_FIELD_KEY_T, 2, "not increasing");
  def.t = t;
  def.in_weight = w;
  expect_bad(&def, SPL_EARG, SPL_FIELD_KEY_IN_WEIGHT, 2,
             "in_weight must be in (0, 1]");
  w[2] = 0.0;
  expect_bad(&def, SPL_EARG, SPL_FIELD_KEY_IN_WEIGHT, 2, "got 0");
  def.in_weight = NULL;
  def.in_mode = in;
  def.out_mode = out;
  out[1] = 17;
  expect_bad(&def, SPL_EARG, SPL_FIELD_KEY_OUT_MODE, 1, "unknown out_mode 17");
  out[1] = SPL_KEY_FREE;
  expect_bad(&def, SPL_EARG, SPL_FIELD_KEY_OUT_SLOPE, 1, "no out_slope");
  def.out_slope = slopes;
  expect_bad(&def, SPL_EARG, SPL_FIELD_KEY_OUT_SLOPE, 1, "no out_slope");
  slopes[1] = 2.0;
  out[3] = SPL_KEY_CONSTANT;
  slopes[3] = 1.0;
  expect_bad(&def, SPL_EARG, SPL_FIELD_KEY_OUT_SLOPE, 3, "constant side");
  slopes[3] = NAN;
  in[2] = SPL_KEY_CONSTANT;
  expect_bad(&def, SPL_EARG, SPL_FIELD_KEY_IN_MODE, 2,
             "in_mode cannot be constant");
  in[2] = SPL_KEY_AUTO;
  {
    spl_keys *c = build(&def);
    spl_status st;
    double x;
    assert_fails(spl_keys_eval(c, 1, 3, &x, NULL, &st), st, SPL_EARG, "order");
    assert_fails(spl_keys_eval(c, INFINITY, 0, &x, NULL, &st), st,
                 SPL_EDOMAIN, "not finite");
    assert_fails(spl_keys_range(c, 2, 1, &x, &x, &st), st, SPL_EDOMAIN, "t0");
    assert_fails(spl_keys_eval(NULL, 1, 0, &x, NULL, &st), st, SPL_EARG,
                 "keys");
    spl_keys_free(c);
  }
  def.n = 1;
  {
    spl_keys *c;
    spl_status st;
    assert_fails(spl_keys_new(&def, NULL, NULL, &c, &st), st, SPL_EARG,
                 "at least 2 keys");
  }
  spl_keys_free(NULL);
  {  /* NULL anywhere: an error, never a crash */
    spl_status st;
    spl_keys *c = NULL;
    double x;
    assert_int_equal(spl_keys_build(&def, NULL, 0, &c, &st), SPL_EARG);
    assert_int_equal(spl_keys_build(&def, &x, sizeof x, NULL, &st), SPL_EARG);
    assert_int_equal(spl_keys_new(NULL, NULL, NULL, &c, &st), SPL_EARG);
    assert_int_equal(spl_keys_new(&def, NULL, NULL, NULL, &st), SPL_EARG);
    assert_int_equal(spl_keys_range(NULL, 0, 1, &x, &x, &st), SPL_EARG);
    assert_int_equal(spl_keys_eval_many(NULL, &x, 1, 0, &x, NULL, &st),
                     SPL_EARG);
    assert_int_equal(spl_keys_insert_at_into(NULL, 0.5, &x, sizeof x, &c,
                                             &st), SPL_EARG);
    assert_int_equal(spl_keys_count(NULL), 0);
    spl_keys_def_of(NULL, NULL);
  }
}

static void caller_memory (void **state) {
  spl_keys_def def = def1(5, T5, V5);
  const size_t bytes = spl_keys_size(5, 1);
  double *mem = (double *)malloc(bytes);
  spl_keys *c;
  spl_status st;
  (void)state;
  assert_true(spl_keys_size(1, 1) == 0 && spl_keys_size(5, 0) == 0);
  assert_fails(spl_keys_build(&def, mem, bytes - 8, &c, &st), st, SPL_ESIZE,
               "bytes");
  assert_int_equal(spl_keys_build(&def, mem, bytes, &c, &st), SPL_OK);
  assert_near(at(c, 2.0, 0), at(c, 2.0, 0), 0);
  spl_keys_free(c);  /* caller memory: ignored */
  assert_int_equal(spl_keys_count(c), 5);
  assert_int_equal(spl_keys_dim(c), 1);
  free(mem);
}

/* Threads reading one curve at once, each with its own cursor, get the
** values one thread gets. */
enum { THREADS = 4, PER_THREAD = 2000 };

typedef struct reader {
  const spl_keys *c;
  const double *want;
  int bad;
} reader;

static void *read_curve (void *arg) {
  reader *r = (reader *)arg;
  spl_keys_cursor cur = SPL_KEYS_CURSOR_INIT;
  int i;
  for (i = 0; i < PER_THREAD; i++) {
    double v;
    spl_keys_eval(r->c, -2.0 + 0.005 * i, 0, &v, &cur, NULL);
    if (fabs(v - r->want[i]) > 1e-13 * (1.0 + fabs(r->want[i]))) r->bad++;
  }
  return NULL;
}

static void threads_read_one_curve (void **state) {
  static const double wi[] = {0.5, 0.9, 0.05, 1.0, 0.3};
  static double want[PER_THREAD];
  spl_keys_def def = def1(5, T5, V5);
  pthread_t th[THREADS];
  reader r[THREADS];
  spl_keys *c;
  int i;
  (void)state;
  def.in_weight = wi;
  def.post = SPL_KEYS_PINGPONG;
  c = build(&def);
  for (i = 0; i < PER_THREAD; i++) want[i] = at(c, -2.0 + 0.005 * i, 0);
  for (i = 0; i < THREADS; i++) {
    r[i].c = c;
    r[i].want = want;
    r[i].bad = 0;
    assert_int_equal(pthread_create(&th[i], NULL, read_curve, &r[i]), 0);
  }
  for (i = 0; i < THREADS; i++) {
    pthread_join(th[i], NULL);
    assert_int_equal(r[i].bad, 0);
  }
  spl_keys_free(c);
}

int main (void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(auto_linear_flat_free_slopes),
    cmocka_unit_test(clamped_slopes),
    cmocka_unit_test(clamped_stays_in_range),
    cmocka_unit_test(default_weights_are_hermite),
    cmocka_unit_test(weighted_against_bisection),
    cmocka_unit_test(cursor_matches_cold_solves),
    cmocka_unit_test(insert_at_keeps_the_curve),
    cmocka_unit_test(insert_at_refuses_weights_above_1),
    cmocka_unit_test(every_extrapolation),
    cmocka_unit_test(constant_and_keys),
    cmocka_unit_test(range_is_exact),
    cmocka_unit_test(batch_equals_scalar),
    cmocka_unit_test(bad_input),
    cmocka_unit_test(caller_memory),
    cmocka_unit_test(threads_read_one_curve),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
