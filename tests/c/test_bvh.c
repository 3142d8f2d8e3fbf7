/*
** test_bvh.c -- the hierarchy and what queries it: nearest points against
** dense brute force on random curves (open, periodic, self-crossing; 2-D
** and 3-D; several rules), with and without a range and a hint; the
** hierarchy after every kind of edit; many queries at once; crossings of
** planes against dense sign changes; every bad input.
*/
#include <stdlib.h>

#include "helpers.h"

static unsigned long seed = 12345;

static double rnd (void) {
  seed = seed * 6364136223846793005UL + 1442695040888963407UL;
  return (double)(seed >> 11) / 9007199254740992.0;
}


static double dist_at (const spl_spline *s, double t, const double *q) {
  double p[3], r = 0.0;
  size_t j;
  eval_ok(s, t, 0, p);
  for (j = 0; j < spl_dim(s); j++) r += (p[j] - q[j]) * (p[j] - q[j]);
  return sqrt(r);
}


/* Brute force over [a, b]: 200 samples per segment, then golden-section
** refinement around every sample that is a discrete local minimum. */
static double brute (const spl_spline *s, const double *q, double a, double b,
                     double *tb) {
  enum { PER = 200 };
  const double *T = spl_knots(s);
  const size_t n = spl_count(s);
  double best = INFINITY, prev2 = INFINITY, prev = INFINITY, tprev = a;
  double tprev2 = a;
  size_t k;
  int i;
  *tb = a;
  for (k = 0; k + 1 < n; k++) {
    for (i = k > 0; i <= PER; i++) {  /* each knot once */
      double t = i == PER ? T[k + 1] : T[k] + (T[k + 1] - T[k]) * i / PER, dd;
      if (t < a) continue;
      if (t > b) t = b;
      dd = dist_at(s, t, q);
      if (prev < prev2 && prev <= dd) {  /* a local minimum at tprev */
        double lo = tprev2, hi = t;
        int it;
        for (it = 0; it < 200; it++) {
          const double m1 = hi - 0.618033988749895 * (hi - lo);
          const double m2 = lo + 0.618033988749895 * (hi - lo);
          if (dist_at(s, m1, q) < dist_at(s, m2, q)) hi = m2; else lo = m1;
        }
        if (dist_at(s, 0.5 * (lo + hi), q) < best) {
          best = dist_at(s, 0.5 * (lo + hi), q);
          *tb = 0.5 * (lo + hi);
        }
      }
      if (dd < best) { best = dd; *tb = t; }
      prev2 = prev; tprev2 = tprev;
      prev = dd; tprev = t;
      if (t >= b) return best;
    }
  }
  return best;
}


/* A hierarchy for s, built (free it). */
static double *built_bvh (const spl_spline *s) {
  double *bvh = (double *)malloc(spl_bvh_size(spl_count(s), spl_dim(s))
                                 * sizeof(double));
  assert_non_null(bvh);
  assert_int_equal(spl_bvh_build(s, bvh, NULL), SPL_OK);
  return bvh;
}


typedef struct curve {
  spl_spline *s;
  double *bvh;
} curve;


/* A random curve: kind 0 open 2-D, 1 periodic 2-D, 2 open 3-D, 3 periodic
** 3-D; n points scattered in a box (so it crosses itself), rule r. */
static curve random_curve (int kind, size_t n, spl_rule r) {
  const size_t d = kind < 2 ? 2 : 3;
  double p[64 * 3];
  spl_fit_opts o = spl_fit_opts_default();
  curve c;
  size_t i, j;
  for (i = 0; i < n; i++)
    for (j = 0; j < d; j++) p[i * d + j] = 10.0 * rnd();
  if (kind % 2 == 1) {
    for (j = 0; j < d; j++) p[(n - 1) * d + j] = p[j];
    o.first.kind = o.last.kind = SPL_END_PERIODIC;
  }
  o.rule = r;
  o.param = SPL_PARAM_CENTRIPETAL;
  c.s = fit_ok(p, n, d, &o);
  c.bvh = built_bvh(c.s);
  return c;
}


static void free_curve (curve *c) {
  spl_free(c->s);
  free(c->bvh);
}


/* A query: near the curve (a point of it moved a little), far from it,
** or exactly on it. */
static void random_query (const spl_spline *s, double *q) {
  const size_t d = spl_dim(s);
  double t0, t1, r = rnd();
  size_t j;
  spl_domain(s, &t0, &t1);
  if (r < 0.6) {
    eval_ok(s, t0 + (t1 - t0) * rnd(), 0, q);
    for (j = 0; j < d; j++) q[j] += r < 0.1 ? 0.0 : 0.4 * (rnd() - 0.5);
  }
  else
    for (j = 0; j < d; j++) q[j] = 30.0 * rnd() - 10.0;
}


/* One query checked every way: against brute force, the unpruned solve,
** the old API, the point out, and the same with a hint. */
static void check_query (const curve *c, const double *q, const double *range,
                         double hint) {
  const spl_spline *s = c->s;
  const size_t d = spl_dim(s);
  spl_near_opts o;
  double a, b, t, dist, t2, dist2, tb, want, p[3], pt[3];
  size_t j;
  memset(&o, 0, sizeof o);
  spl_domain(s, &a, &b);
  if (range) { o.range = range; a = range[0]; b = range[1]; }
  want = brute(s, q, a, b, &tb);
  assert_int_equal(spl_closest_opts(s, c->bvh, q, &o, &t, &dist, pt, NULL),
                   SPL_OK);
  if (!(dist <= want * (1 + 1e-12) + 1e-12) || !(fabs(dist - want) <= 1e-9
                                                  * (1 + want))) {
    print_error("q = (%g, %g), dist %.17g, brute %.17g at t %g (ours %g)\n",
                q[0], q[1], dist, want, tb, t);
    fail();
  }
  assert_true(t >= a && t <= b);
  assert_near(dist_at(s, t, q), dist, 1e-12);
  eval_ok(s, t, 0, p);
  for (j = 0; j < d; j++) assert_near(pt[j], p[j], 1e-12);
  /* the unpruned solve: the same answer */
  assert_int_equal(spl_closest_opts(s, NULL, q, &o, &t2, &dist2, NULL, NULL),
                   SPL_OK);
  assert_near(dist2, dist, 1e-14);
  if (range == NULL) {
    assert_int_equal(spl_closest(s, q, NULL, &t2, &dist2, NULL), SPL_OK);
    assert_near(dist2, dist, 1e-14);
  }
  /* a hint changes the work, not the answer */
  o.hint = &hint;
  assert_int_equal(spl_closest_opts(s, c->bvh, q, &o, &t2, &dist2, NULL,
                                    NULL), SPL_OK);
  assert_near(dist2, dist, 1e-14);
  if (fabs(t2 - t) > 1e-9 * (1 + fabs(t)))  /* only between equals */
    assert_near(dist_at(s, t2, q), dist, 1e-12);
  o.hint = &t;  /* the answer itself */
  assert_int_equal(spl_closest_opts(s, c->bvh, q, &o, &t2, &dist2, NULL,
                                    NULL), SPL_OK);
  assert_near(dist2, dist, 1e-14);
}


static void closest_against_brute_force (void **state) {
  static const spl_rule rules[] = {SPL_RULE_C2, SPL_RULE_CATMULLROM,
                                   SPL_RULE_PCHIP};
  int kind, rule, trial, i;
  (void)state;
  for (kind = 0; kind < 4; kind++)
    for (rule = 0; rule < 3; rule++)
      for (trial = 0; trial < 2; trial++) {
        curve c = random_curve(kind, 8 + 10 * (size_t)trial, rules[rule]);
        double t0, t1;
        spl_domain(c.s, &t0, &t1);
        for (i = 0; i < 25; i++) {
          double q[3], range[2];
          random_query(c.s, q);
          check_query(&c, q, NULL, t0 + (t1 - t0) * rnd());
          range[0] = t0 + (t1 - t0) * rnd();
          range[1] = range[0] + (t1 - range[0]) * rnd();
          if (i % 5 == 0) range[1] = spl_knots(c.s)[spl_count(c.s) - 2];
          if (i % 7 == 0) range[0] = range[1];  /* a single point */
          if (range[0] > range[1]) range[0] = range[1];
          check_query(&c, q, range, t0 + (t1 - t0) * rnd());
        }
        free_curve(&c);
      }
}


/* A hint outside the domain wraps (closed) or is clamped (open), and one
** outside the range is clamped into it: the answer stays. */
static void hints_anywhere (void **state) {
  int kind;
  (void)state;
  for (kind = 0; kind < 2; kind++) {
    curve c = random_curve(kind, 12, SPL_RULE_C2);
    double t0, t1, q[2] = {4, 4}, t, dist, t2, dist2, h, range[2];
    spl_near_opts o;
    memset(&o, 0, sizeof o);
    spl_domain(c.s, &t0, &t1);
    assert_int_equal(spl_closest_opts(c.s, c.bvh, q, NULL, &t, &dist, NULL,
                                      NULL), SPL_OK);
    o.hint = &h;
    for (h = t0 - 3 * (t1 - t0); h < t1 + 3 * (t1 - t0); h += 0.37) {
      assert_int_equal(spl_closest_opts(c.s, c.bvh, q, &o, &t2, &dist2, NULL,
                                        NULL), SPL_OK);
      assert_near(dist2, dist, 1e-14);
    }
    range[0] = t0 + 0.3 * (t1 - t0);
    range[1] = t0 + 0.6 * (t1 - t0);
    o.range = range;
    assert_int_equal(spl_closest_opts(c.s, c.bvh, q, NULL, &t, &dist, NULL,
                                      NULL), SPL_OK);
    o.hint = NULL;
    assert_int_equal(spl_closest_opts(c.s, c.bvh, q, &o, &t, &dist, NULL,
                                      NULL), SPL_OK);
    o.hint = &h;
    h = t1 + 100;
    assert_int_equal(spl_closest_opts(c.s, c.bvh, q, &o, &t2, &dist2, NULL,
                                      NULL), SPL_OK);
    assert_near(dist2, dist, 1e-14);
    assert_true(t2 >= range[0] && t2 <= range[1]);
    free_curve(&c);
  }
}


/* A self-crossing track: a figure of eight. Near the crossing both
** branches are close; a range keeps the answer on one. */
static void figure_eight_with_a_range (void **state) {
  enum { N = 41 };
  double p[2 * N], *bvh, t0, t1, t, dist, range[2], tb;
  spl_fit_opts o = spl_fit_opts_default();
  spl_near_opts no;
  spl_spline *s;
  int i;
  (void)state;
  for (i = 0; i < N; i++) {
    const double a = 2 * 3.141592653589793 * i / (N - 1);
    p[2 * i] = sin(a);
    p[2 * i + 1] = sin(a) * cos(a);
  }
  p[2 * (N - 1)] = p[0];
  p[2 * (N - 1) + 1] = p[1];
  o.first.kind = o.last.kind = SPL_END_PERIODIC;
  s = fit_ok(p, N, 2, &o);
  bvh = built_bvh(s);
  spl_domain(s, &t0, &t1);
  memset(&no, 0, sizeof no);
  no.range = range;
  for (i = 0; i < 40; i++) {
    const double q[2] = {0.02 * (rnd() - 0.5), 0.02 * (rnd() - 0.5)};
    range[0] = t0 + 0.3 * (t1 - t0);  /* the branch through the middle */
    range[1] = t0 + 0.7 * (t1 - t0);
    assert_int_equal(spl_closest_opts(s, bvh, q, &no, &t, &dist, NULL, NULL),
                     SPL_OK);
    assert_near(dist, brute(s, q, range[0], range[1], &tb), 1e-9);
    assert_near(t, tb, 1e-5);
    assert_true(t > range[0] && t < range[1]);
  }
  free(bvh);
  spl_free(s);
}


/* After every kind of edit the hierarchy is built again; one of another
** shape is refused. */
static void the_hierarchy_follows_edits (void **state) {
  curve c = random_curve(0, 12, SPL_RULE_CATMULLROM);
  double np[2] = {5, 5};
  double q[2], t, dist, tb, *b2;
  spl_status st;
  int op, i;
  (void)state;
  for (op = 0; op < 3; op++) {
    double *old = c.bvh;
    size_t n;
    if (op < 2) np[0] = 5.0 + op;  /* a new place; the remove keeps it */
    if (op == 0) assert_int_equal(spl_set_point(c.s, 3, np, NULL), SPL_OK);
    else if (op == 1)
      assert_int_equal(spl_insert(&c.s, 4, np, 0, NULL, NULL), SPL_OK);
    else assert_int_equal(spl_remove(&c.s, 2, NULL), SPL_OK);
    n = spl_count(c.s);
    if (op > 0)  /* the old one has the old shape: refused */
      assert_fails(spl_closest_opts(c.s, old, np, NULL, &t, &dist, NULL, &st),
                   st, SPL_EARG, "the bvh was not built for this spline");
    c.bvh = (double *)malloc(spl_bvh_size(n, 2) * sizeof(double));
    assert_non_null(c.bvh);
    free(old);
    assert_int_equal(spl_bvh_build(c.s, c.bvh, NULL), SPL_OK);
    for (i = 0; i < 20; i++) {
      double a, b;
      random_query(c.s, q);
      spl_domain(c.s, &a, &b);
      assert_int_equal(spl_closest_opts(c.s, c.bvh, q, NULL, &t, &dist, NULL,
                                        NULL), SPL_OK);
      assert_near(dist, brute(c.s, q, a, b, &tb), 1e-9);
    }
    assert_int_equal(spl_closest_opts(c.s, c.bvh, np, NULL, &t, &dist, NULL,
                                      NULL), SPL_OK);
    assert_near(dist, 0.0, 1e-12);  /* the new point is on the curve */
  }
  /* a hierarchy of another spline of another dimension */
  {
    curve c3 = random_curve(2, 12, SPL_RULE_C2);
    assert_fails(spl_closest_opts(c.s, c3.bvh, np, NULL, &t, &dist, NULL, &st),
                 st, SPL_EARG, "was not built for this spline");
    b2 = c3.bvh;
    b2[0] = 0;  /* not a hierarchy at all */
    assert_fails(spl_closest_opts(c3.s, b2, np, NULL, &t, &dist, NULL, &st),
                 st, SPL_EARG, "build it with spl_bvh_build");
    free_curve(&c3);
  }
  free_curve(&c);
}


/* Long curves: the answer with the hierarchy is the unpruned one. */
static void long_curves (void **state) {
  enum { N = 5000 };
  static double p[3 * N];
  spl_spline *s;
  double *bvh, h = 0.0;
  spl_near_opts o;
  size_t i;
  (void)state;
  for (i = 0; i < N; i++) {  /* a helix, 100 points a turn */
    const double a = 2 * 3.141592653589793 * (double)i / 100.0;
    p[3 * i] = cos(a);
    p[3 * i + 1] = sin(a);
    p[3 * i + 2] = 0.05 * a;
  }
  s = fit_ok(p, N, 3, NULL);
  bvh = built_bvh(s);
  memset(&o, 0, sizeof o);
  for (i = 0; i < 300; i++) {
    double q[3], t, dist, t2, dist2;
    random_query(s, q);
    q[2] = q[2] * 0.1 + 0.05 * 2 * 3.141592653589793 * 50 * rnd();
    assert_int_equal(spl_closest_opts(s, bvh, q, &o, &t, &dist, NULL, NULL),
                     SPL_OK);
    assert_int_equal(spl_closest_opts(s, NULL, q, NULL, &t2, &dist2, NULL,
                                      NULL), SPL_OK);
    assert_near(dist, dist2, 1e-14);
    if (i > 0) o.hint = &h;
    h = t;
  }
  free(bvh);
  spl_free(s);
}


/* Curves and queries scaled by 2^-480 .. 2^480: the same nearest points
** (distances scaled, relative 1e-9), through the solver that needs no
** scaling (coefficients within 1e-64 .. 1e64) and past it (the scaled
** quintic's roots), with and without the hierarchy and a hint. */
static void nearest_points_at_every_scale (void **state) {
  static const int shifts[] = {-480, -240, -200, -100, 0, 100, 200, 240, 480};
  int kind, i, sh;
  (void)state;
  for (kind = 2; kind < 4; kind++) {
    curve c = random_curve(kind, 12, SPL_RULE_C2);
    const size_t n = spl_count(c.s), d = spl_dim(c.s);
    double p[12 * 3], qs[20][3], want[20];
    spl_fit_opts o = spl_fit_opts_default();
    size_t k, j;
    for (k = 0; k < n; k++) eval_ok(c.s, spl_knots(c.s)[k], 0, p + k * d);
    for (i = 0; i < 20; i++) {
      double t;
      random_query(c.s, qs[i]);
      assert_int_equal(spl_closest_opts(c.s, c.bvh, qs[i], NULL, &t, want + i,
                                        NULL, NULL), SPL_OK);
    }
    if (kind == 3) o.first.kind = o.last.kind = SPL_END_PERIODIC;
    o.param = SPL_PARAM_CENTRIPETAL;
    for (sh = 0; sh < (int)(sizeof shifts / sizeof shifts[0]); sh++) {
      const double f = ldexp(1.0, shifts[sh]);
      double sp[12 * 3], *bvh;
      spl_spline *s;
      for (k = 0; k < n * d; k++) sp[k] = p[k] * f;
      s = fit_ok(sp, n, d, &o);
      bvh = built_bvh(s);
      for (i = 0; i < 20; i++) {
        spl_near_opts no;
        double q[3], t, dist, t2, dist2, pt[3];
        for (j = 0; j < d; j++) q[j] = qs[i][j] * f;
        assert_int_equal(spl_closest_opts(s, bvh, q, NULL, &t, &dist, pt,
                                          NULL), SPL_OK);
        assert_true(fabs(dist / f - want[i]) <= 1e-9 * (1.0 + want[i]));
        assert_int_equal(spl_closest_opts(s, NULL, q, NULL, &t2, &dist2, NULL,
                                          NULL), SPL_OK);
        assert_true(fabs(dist2 - dist) <= 1e-14 * dist);
        memset(&no, 0, sizeof no);
        no.hint = &t2;
        assert_int_equal(spl_closest_opts(s, bvh, q, &no, &t2, &dist2, NULL,
                                          NULL), SPL_OK);
        assert_true(fabs(dist2 - dist) <= 1e-14 * dist);
        for (j = 0; j < d; j++) pt[j] = (pt[j] - q[j]) / f;
        assert_near(sqrt(pt[0] * pt[0] + pt[1] * pt[1] + pt[2] * pt[2]),
                    want[i], 1e-9 * (1.0 + want[i]));
      }
      free(bvh);
      spl_free(s);
    }
    free_curve(&c);
  }
}


/* Queries moving along a closed loop, each hinted with the answer before:
** the hint's shortcut (its segment, its window, its clearance) gives the
** unpruned answer, with and without ranges, across the closing point. */
static void hinted_queries_on_a_loop (void **state) {
  enum { N = 401 };
  static double p[2 * N];
  spl_fit_opts fo = spl_fit_opts_default();
  spl_spline *s;
  spl_near_opts o;
  double *bvh, h = 0.0, t0, t1, range[2];
  size_t i;
  (void)state;
  for (i = 0; i < N; i++) {
    const double a = 2 * 3.141592653589793 * (double)i / (N - 1);
    p[2 * i] = 3 * cos(a) + 0.3 * cos(5 * a);
    p[2 * i + 1] = 2 * sin(a);
  }
  fo.first.kind = fo.last.kind = SPL_END_PERIODIC;
  s = fit_ok(p, N, 2, &fo);
  bvh = built_bvh(s);
  spl_domain(s, &t0, &t1);
  memset(&o, 0, sizeof o);
  for (i = 0; i < 3000; i++) {
    const double t = t0 + (t1 - t0) * (0.97 + 0.0001 * (double)i);
    double P[2], q[2], ta, da, tb, db;
    int r;
    eval_ok(s, t, 0, P);
    q[0] = P[0] * (1.0 + 0.02 * sin(0.01 * (double)i));
    q[1] = P[1] * (1.0 + 0.02 * cos(0.013 * (double)i));
    for (r = 0; r < 3; r++) {
      o.range = NULL;
      if (r == 1) {  /* the last tenth, or the first */
        range[0] = t1 - 0.1 * (t1 - t0);
        range[1] = t1;
        o.range = range;
      }
      else if (r == 2) {
        range[0] = t0;
        range[1] = t0 + 0.1 * (t1 - t0);
        o.range = range;
      }
      o.hint = i > 0 ? &h : NULL;
      assert_int_equal(spl_closest_opts(s, bvh, q, &o, &ta, &da, NULL, NULL),
                       SPL_OK);
      o.hint = NULL;
      assert_int_equal(spl_closest_opts(s, NULL, q, &o, &tb, &db, NULL, NULL),
                       SPL_OK);
      assert_near(da, db, 1e-14);
      if (r == 0) h = ta;
    }
  }
  free(bvh);
  spl_free(s);
}


static void many_at_once (void **state) {
  curve c = random_curve(3, 20, SPL_RULE_C2);
  enum { M = 50 };
  double qs[3 * M], ts[M], ds[M], ps[3 * M], h = 1.5;
  spl_near_opts o;
  spl_status st;
  size_t i;
  (void)state;
  for (i = 0; i < M; i++) random_query(c.s, qs + 3 * i);
  memset(&o, 0, sizeof o);
  for (i = 0; i < 2; i++) {
    size_t k;
    o.chain = (int)i;
    o.hint = i ? &h : NULL;
    assert_int_equal(spl_closest_many(c.s, c.bvh, qs, M, &o, ts, ds, ps, NULL),
                     SPL_OK);
    for (k = 0; k < M; k++) {
      double t, dist, p[3];
      assert_int_equal(spl_closest_opts(c.s, c.bvh, qs + 3 * k, NULL, &t,
                                        &dist, p, NULL), SPL_OK);
      assert_near(ds[k], dist, 1e-14);
      assert_near(ps[3 * k], p[0], 1e-9);
    }
  }
  assert_int_equal(spl_closest_many(c.s, c.bvh, NULL, 0, NULL, NULL, NULL,
                                    NULL, NULL), SPL_OK);
  qs[3 * 7 + 1] = NAN;
  assert_fails(spl_closest_many(c.s, c.bvh, qs, M, NULL, ts, ds, NULL, &st),
               st, SPL_ENONFINITE, "coordinate 2 of the query point");
  assert_int_equal(st.item, SPL_ITEM_ELEMENT);
  assert_int_equal(st.index, 7);
  assert_fails(spl_closest_many(c.s, c.bvh, qs, M, NULL, NULL, ds, NULL, &st),
               st, SPL_EARG, "ts must not be NULL");
  free_curve(&c);
}


static void closest_refuses_bad_input (void **state) {
  curve c = random_curve(0, 10, SPL_RULE_C2);
  const double q[2] = {1, 1}, inf[2] = {INFINITY, 0};
  double t, dist, t0, t1, range[2], h;
  spl_near_opts o;
  spl_status st;
  (void)state;
  spl_domain(c.s, &t0, &t1);
  memset(&o, 0, sizeof o);
  o.range = range;
  range[0] = t0 + 1; range[1] = t0 + 0.5;
  assert_fails(spl_closest_opts(c.s, c.bvh, q, &o, &t, &dist, NULL, &st), st,
               SPL_EDOMAIN, "t0 > t1");
  assert_int_equal(st.field, SPL_FIELD_RANGE);
  range[0] = t0 - 1; range[1] = t0 + 0.5;
  assert_fails(spl_closest_opts(c.s, c.bvh, q, &o, &t, &dist, NULL, &st), st,
               SPL_EDOMAIN, "is not inside the domain");
  range[0] = t0; range[1] = t1 + 1e-9;
  assert_fails(spl_closest_opts(c.s, c.bvh, q, &o, &t, &dist, NULL, &st), st,
               SPL_EDOMAIN, "is not inside the domain");
  range[0] = NAN; range[1] = t1;
  assert_fails(spl_closest_opts(c.s, c.bvh, q, &o, &t, &dist, NULL, &st), st,
               SPL_EDOMAIN, "is not finite");
  o.range = NULL;
  o.hint = &h;
  h = NAN;
  assert_fails(spl_closest_opts(c.s, c.bvh, q, &o, &t, &dist, NULL, &st), st,
               SPL_EDOMAIN, "hint is not finite (nan)");
  assert_int_equal(st.field, SPL_FIELD_HINT);
  h = INFINITY;
  assert_fails(spl_closest_opts(c.s, c.bvh, q, &o, &t, &dist, NULL, &st), st,
               SPL_EDOMAIN, "hint is not finite (inf)");
  assert_fails(spl_closest_opts(c.s, c.bvh, inf, NULL, &t, &dist, NULL, &st),
               st, SPL_ENONFINITE, "coordinate 1 of the query point");
  assert_fails(spl_closest_opts(c.s, c.bvh, NULL, NULL, &t, &dist, NULL, &st),
               st, SPL_EARG, "q must not be NULL");
  assert_fails(spl_closest_opts(c.s, c.bvh, q, NULL, NULL, &dist, NULL, &st),
               st, SPL_EARG, "t must not be NULL");
  assert_fails(spl_closest_opts(NULL, c.bvh, q, NULL, &t, &dist, NULL, &st),
               st, SPL_EARG, "NULL");
  assert_fails(spl_bvh_build(c.s, NULL, &st), st, SPL_EARG,
               "bvh must not be NULL");
  assert_int_equal(spl_bvh_size(1, 2), 0);
  assert_int_equal(spl_bvh_size(5, 0), 0);
  assert_int_equal(spl_bvh_size(5, 65), 0);
  assert_int_equal(spl_bvh_size((size_t)-1 / 4, 64), 0);  /* overflow */
  free_curve(&c);
}


/* Crossings against dense sign changes: each sign change of the sampled
** n . P - c brackets one crossing; ours are exact roots. */
static void crossings_against_sign_changes (void **state) {
  int kind, trial;
  (void)state;
  for (kind = 0; kind < 4; kind++)
    for (trial = 0; trial < 10; trial++) {
      curve c = random_curve(kind, 15, trial % 2 ? SPL_RULE_CATMULLROM
                                                   : SPL_RULE_C2);
      const size_t d = spl_dim(c.s);
      double nv[3], cc, ts[200], ts2[200], t0, t1, prev = 0.0;
      size_t count, count2, j, i, changes = 0, r = 0;
      enum { SAMPLES = 200000 };
      for (j = 0; j < d; j++) nv[j] = rnd() - 0.5;
      cc = 0.0;
      for (j = 0; j < d; j++) cc += nv[j] * 5.0;
      assert_int_equal(spl_crossings(c.s, c.bvh, nv, cc, ts, 200, &count,
                                     NULL), SPL_OK);
      assert_int_equal(spl_crossings(c.s, NULL, nv, cc, ts2, 200, &count2,
                                     NULL), SPL_OK);
      assert_int_equal(count, count2);
      for (i = 0; i < count; i++) {
        double p[3], v = -cc;
        assert_true(ts[i] == ts2[i]);
        if (i > 0) assert_true(ts[i] > ts[i - 1]);
        eval_ok(c.s, ts[i], 0, p);
        for (j = 0; j < d; j++) v += nv[j] * p[j];
        assert_near(v, 0.0, 1e-12);
      }
      spl_domain(c.s, &t0, &t1);
      for (i = 0; i <= SAMPLES; i++) {  /* each change brackets one of ours */
        const double t = t0 + (t1 - t0) * i / SAMPLES;
        double p[3], v = -cc;
        eval_ok(c.s, t, 0, p);
        for (j = 0; j < d; j++) v += nv[j] * p[j];
        if (i > 0 && (v < 0) != (prev < 0)) {
          const double ta = t0 + (t1 - t0) * (i - 1) / SAMPLES;
          while (r < count && ts[r] < ta) r++;
          assert_true(r < count && ts[r] <= t);
          changes++;
        }
        prev = v;
      }
      /* no tangencies in random data: as many crossings as changes (a
      ** closed curve's closing point is not a change) */
      assert_int_equal(count, changes);
      free_curve(&c);
    }
}


static void crossings_at_knots_planes_and_closings (void **state) {
  /* a square loop through (0,0) (2,0) (2,2) (0,2): x = 2 at a knot, once */
  static const double sq[] = {0, 0, 2, 0, 2, 2, 0, 2, 0, 0};
  static const double flat[] = {0, 0, 1, 0, 2, 0, 3, 1, 4, 0};
  spl_fit_opts o = spl_fit_opts_default();
  spl_spline *s;
  double nx[2] = {1, 0}, ny[2] = {0, 1}, ts[16], *bvh, zero[2] = {0, 0};
  double bad[2] = {NAN, 1};
  size_t count;
  spl_status st;
  (void)state;
  o.first.kind = o.last.kind = SPL_END_PERIODIC;
  o.param = SPL_PARAM_UNIFORM;
  s = fit_ok(sq, 5, 2, &o);
  bvh = built_bvh(s);
  /* y = 0 through the closing point (0, 0) at t = 0 and t = 4: once */
  assert_int_equal(spl_crossings(s, bvh, ny, 0.0, ts, 16, &count, NULL),
                   SPL_OK);
  assert_true(count >= 1);
  assert_true(ts[0] == 0.0);
  assert_true(ts[count - 1] < 4.0);
  /* x = 2 through the knot (2, 0) at t = 1 and (2, 2) at t = 2 */
  assert_int_equal(spl_crossings(s, bvh, nx, 2.0, ts, 16, &count, NULL),
                   SPL_OK);
  {
    size_t i, ones = 0, twos = 0;
    for (i = 0; i < count; i++) {
      ones += ts[i] == 1.0;
      twos += ts[i] == 2.0;
    }
    assert_int_equal(ones, 1);
    assert_int_equal(twos, 1);
  }
  /* count beyond cap: the size, and the same when asked with room */
  {
    size_t c2;
    assert_int_equal(spl_crossings(s, bvh, nx, 1.0, NULL, 0, &count, NULL),
                     SPL_OK);
    assert_int_equal(spl_crossings(s, bvh, nx, 1.0, ts, 16, &c2, NULL),
                     SPL_OK);
    assert_int_equal(count, c2);
    assert_int_equal(count, 2);
  }
  free(bvh);
  spl_free(s);
  /* two segments lying on y = 0: the stretch once, by its start */
  o = spl_fit_opts_default();
  o.rule = SPL_RULE_PCHIP;  /* keeps a flat run flat */
  s = fit_ok(flat, 5, 2, &o);
  assert_int_equal(spl_crossings(s, NULL, ny, 0.0, ts, 16, &count, NULL),
                   SPL_OK);
  assert_int_equal(count, 2);  /* the stretch from t = 0, then the end */
  assert_true(ts[0] == 0.0);
  assert_true(ts[1] == spl_knots(s)[4]);
  assert_fails(spl_crossings(s, NULL, zero, 0.0, ts, 16, &count, &st), st,
               SPL_EARG, "normal: the zero vector has no direction");
  assert_fails(spl_crossings(s, NULL, bad, 0.0, ts, 16, &count, &st), st,
               SPL_ENONFINITE, "normal: coordinate 1 is not finite");
  assert_fails(spl_crossings(s, NULL, nx, NAN, ts, 16, &count, &st), st,
               SPL_ENONFINITE, "c is not finite");
  assert_fails(spl_crossings(s, NULL, NULL, 0.0, ts, 16, &count, &st), st,
               SPL_EARG, "normal must not be NULL");
  assert_fails(spl_crossings(s, NULL, nx, 0.0, NULL, 16, &count, &st), st,
               SPL_EARG, "ts must not be NULL");
  spl_free(s);
}


int main (void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(closest_against_brute_force),
    cmocka_unit_test(hints_anywhere),
    cmocka_unit_test(figure_eight_with_a_range),
    cmocka_unit_test(the_hierarchy_follows_edits),
    cmocka_unit_test(long_curves),
    cmocka_unit_test(nearest_points_at_every_scale),
    cmocka_unit_test(hinted_queries_on_a_loop),
    cmocka_unit_test(many_at_once),
    cmocka_unit_test(closest_refuses_bad_input),
    cmocka_unit_test(crossings_against_sign_changes),
    cmocka_unit_test(crossings_at_knots_planes_and_closings),
  };
  return cmocka_run_group_tests_name("bvh", tests, NULL, NULL);
}
