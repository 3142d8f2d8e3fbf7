/*
** test_frames.c -- frames along a curve: orthonormal under every option;
** the rotation-minimising frame of a helix against its closed form (the
** normal turns against the Frenet frame at minus the torsion); a planar
** loop's normal kept; roll reached at the points; closed frames equal at
** both ends; up mode and its fallback; one frame at any t against many
** frames; every bad option.
*/
#include <stdlib.h>

#include "helpers.h"

#define PI 3.141592653589793

static unsigned long seed = 777;

static double rnd (void) {
  seed = seed * 6364136223846793005UL + 1442695040888963407UL;
  return (double)(seed >> 11) / 9007199254740992.0;
}

static double dot (const double *a, const double *b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void cross (const double *a, const double *b, double *c) {
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}


static void assert_orthonormal (const spl_pose *f) {
  double b[3];
  assert_near(dot(f->tangent, f->tangent), 1.0, 1e-12);
  assert_near(dot(f->normal, f->normal), 1.0, 1e-12);
  assert_near(dot(f->tangent, f->normal), 0.0, 1e-12);
  cross(f->tangent, f->normal, b);
  assert_near(b[0], f->binormal[0], 1e-12);
  assert_near(b[1], f->binormal[1], 1e-12);
  assert_near(b[2], f->binormal[2], 1e-12);
}


static void assert_same_frame (const spl_pose *a, const spl_pose *b,
                               double tol) {
  int j;
  for (j = 0; j < 3; j++) {
    assert_near(a->tangent[j], b->tangent[j], tol);
    assert_near(a->normal[j], b->normal[j], tol);
    assert_near(a->binormal[j], b->binormal[j], tol);
  }
}


/* n random points in a box, 3-D; closed: periodic. */
static spl_spline *random_curve (size_t n, int closed) {
  double p[40 * 3];
  spl_fit_opts o = spl_fit_opts_default();
  size_t i;
  for (i = 0; i < 3 * n; i++) p[i] = 10.0 * rnd();
  if (closed) {
    p[3 * (n - 1)] = p[0]; p[3 * (n - 1) + 1] = p[1]; p[3 * (n - 1) + 2] = p[2];
    o.first.kind = o.last.kind = SPL_END_PERIODIC;
  }
  o.param = SPL_PARAM_CENTRIPETAL;
  return fit_ok(p, n, 3, &o);
}


/* m parameters evenly spaced in t over s's domain, the last exactly T_n. */
static void even_ts (const spl_spline *s, size_t m, double *ts) {
  double t0, t1;
  size_t i;
  spl_domain(s, &t0, &t1);
  for (i = 0; i < m; i++) ts[i] = t0 + (t1 - t0) * (double)i / (double)(m - 1);
  ts[m - 1] = t1;
}


/* A roll spline through n angles for s. */
static spl_spline *roll_of (const spl_spline *s, const double *angles) {
  spl_fit_opts o;
  spl_roll_opts(s, &o);
  return fit_ok(angles, spl_count(s), 1, &o);
}


static void frames_are_orthonormal (void **state) {
  enum { M = 300 };
  static spl_pose f[M];
  double ts[M], cum[20], angles[20], up[3] = {0, 0, 1}, nv[3] = {1, 2, 3};
  double extra[M];
  int closed, opt;
  size_t i;
  (void)state;
  for (i = 0; i < M; i++) extra[i] = 0.01 * (double)i;
  for (closed = 0; closed < 2; closed++) {
    spl_spline *s = random_curve(12, closed), *roll;
    for (i = 0; i < 12; i++) angles[i] = 3.0 * rnd() - 1.5;
    if (closed) angles[11] = angles[0];
    roll = roll_of(s, angles);
    assert_int_equal(spl_length_table(s, cum, NULL), SPL_OK);
    even_ts(s, M, ts);
    for (opt = 0; opt < 6; opt++) {
      spl_frame_opts o;
      memset(&o, 0, sizeof o);
      if (opt == 1) o.normal = nv;
      if (opt == 2) o.roll = roll;
      if (opt == 3) o.up = up;
      if (opt == 4) { o.angles = extra; o.roll = roll; }
      if (opt == 5) o.closed = SPL_CLOSE_NO;
      assert_int_equal(spl_frames(s, cum, ts, M, &o, f, NULL), SPL_OK);
      for (i = 0; i < M; i++) {
        double p[3];
        assert_orthonormal(f + i);
        assert_true(f[i].t == ts[i]);
        eval_ok(s, ts[i], 0, p);
        assert_near(f[i].point[0], p[0], 0);
        assert_near(f[i].point[2], p[2], 0);
      }
    }
    spl_free(roll);
    spl_free(s);
  }
  {  /* 2-D: the left normal, the binormal out of the plane */
    static const double p2[] = {0, 0, 1, 1, 2, 0, 4, 1};
    spl_spline *s = fit_ok(p2, 4, 2, NULL);
    even_ts(s, 50, ts);
    assert_int_equal(spl_frames(s, NULL, ts, 50, NULL, f, NULL), SPL_OK);
    for (i = 0; i < 50; i++) {
      double v[2];
      eval_ok(s, ts[i], 1, v);
      assert_orthonormal(f + i);
      assert_near(f[i].normal[0], -f[i].tangent[1], 0);
      assert_near(f[i].normal[1], f[i].tangent[0], 0);
      assert_near(f[i].binormal[2], 1.0, 0);
      assert_near(f[i].tangent[0] * v[1] - f[i].tangent[1] * v[0], 0, 1e-12);
    }
    spl_free(s);
  }
}


/* A helix (r cos a, r sin a, c a): the RMF normal is cos(th) N + sin(th) B
** of the Frenet frame with th = th0 - tau s, tau = c / (r^2 + c^2). */
static void rmf_of_a_helix (void **state) {
  enum { N = 401, M = 2001 };
  static double p[3 * N], ts[M];
  static spl_pose f[M];
  const double r = 2.0, c = 0.5, tau = c / (r * r + c * c);
  const double sp = sqrt(r * r + c * c);
  spl_fit_opts o = spl_fit_opts_default();
  spl_spline *s;
  size_t i;
  (void)state;
  for (i = 0; i < N; i++) {  /* 4 turns, the knots the angle */
    const double a = 8 * PI * (double)i / (N - 1);
    p[3 * i] = r * cos(a);
    p[3 * i + 1] = r * sin(a);
    p[3 * i + 2] = c * a;
  }
  o.param = SPL_PARAM_KNOTS;
  {
    static double k[N];
    for (i = 0; i < N; i++) k[i] = 8 * PI * (double)i / (N - 1);
    o.knots = k;
    o.first.kind = o.last.kind = SPL_END_CLAMPED;
    {
      const double v0[3] = {0, r, c}, v1[3] = {0, r, c};  /* a = 0, 8 pi */
      o.first.value = v0;
      o.last.value = v1;
      s = fit_ok(p, N, 3, &o);
    }
  }
  even_ts(s, M, ts);
  assert_int_equal(spl_frames(s, NULL, ts, M, NULL, f, NULL), SPL_OK);
  for (i = 0; i < M; i++) {
    const double a = ts[i], th = -tau * sp * a;  /* th0 = 0: Frenet at 0 */
    const double NF[3] = {-cos(a), -sin(a), 0};
    const double BF[3] = {c * sin(a) / sp, -c * cos(a) / sp, r / sp};
    size_t j;
    for (j = 0; j < 3; j++)
      assert_near(f[i].normal[j], cos(th) * NF[j] + sin(th) * BF[j], 1e-5);
  }
  spl_free(s);
}


/* A planar loop with the plane's normal as the first normal keeps it; a
** closed loop's twist is zero, so closing changes nothing. */
static void rmf_keeps_a_plane (void **state) {
  enum { N = 33, M = 100 };
  double p[3 * N], ts[M], cum[N];
  const double z[3] = {0, 0, 1};
  spl_pose f[M];
  spl_frame_opts fo;
  spl_fit_opts o = spl_fit_opts_default();
  spl_spline *s;
  size_t i;
  (void)state;
  for (i = 0; i < N; i++) {
    const double a = 2 * PI * (double)i / (N - 1);
    p[3 * i] = 3 * cos(a);
    p[3 * i + 1] = 2 * sin(a);
    p[3 * i + 2] = 1.0;
  }
  o.first.kind = o.last.kind = SPL_END_PERIODIC;
  s = fit_ok(p, N, 3, &o);
  assert_int_equal(spl_length_table(s, cum, NULL), SPL_OK);
  even_ts(s, M, ts);
  memset(&fo, 0, sizeof fo);
  fo.normal = z;
  assert_int_equal(spl_frames(s, cum, ts, M, &fo, f, NULL), SPL_OK);
  for (i = 0; i < M; i++) {
    assert_near(f[i].normal[0], 0.0, 1e-9);
    assert_near(f[i].normal[2], 1.0, 1e-9);
  }
  spl_free(s);
}


/* The roll spline's angle at each knot is the angle from the unrolled
** frame to the rolled one, right-handed about the tangent. */
static void roll_is_reached_at_the_points (void **state) {
  int closed;
  (void)state;
  for (closed = 0; closed < 2; closed++) {
    spl_spline *s = random_curve(15, closed), *roll;
    double angles[15], cum[15];
    spl_pose plain[15], rolled[15];
    spl_frame_opts o;
    size_t i;
    for (i = 0; i < 15; i++) angles[i] = 6.0 * rnd() - 3.0;
    if (closed) angles[14] = angles[0];
    roll = roll_of(s, angles);
    assert_int_equal(spl_length_table(s, cum, NULL), SPL_OK);
    memset(&o, 0, sizeof o);
    assert_int_equal(spl_frames(s, cum, spl_knots(s), 15, &o, plain, NULL),
                     SPL_OK);
    o.roll = roll;
    assert_int_equal(spl_frames(s, cum, spl_knots(s), 15, &o, rolled, NULL),
                     SPL_OK);
    for (i = 0; i < 15; i++) {
      double c[3];
      cross(plain[i].normal, rolled[i].normal, c);
      assert_near(atan2(dot(c, plain[i].tangent),
                        dot(plain[i].normal, rolled[i].normal)),
                  angles[i], 1e-12);
      /* cos(a) N + sin(a) B */
      assert_near(rolled[i].normal[0], cos(angles[i]) * plain[i].normal[0]
                  + sin(angles[i]) * plain[i].binormal[0], 1e-12);
    }
    spl_free(roll);
    spl_free(s);
  }
}


static void closed_frames_close (void **state) {
  enum { M = 500 };
  static spl_pose f[M];
  double ts[M], cum[20], table[4 + 4 * 20], angles[20];
  int trial;
  (void)state;
  for (trial = 0; trial < 6; trial++) {
    spl_spline *s = random_curve(14, 1), *roll;
    spl_frame_opts o;
    spl_pose a, b, g;
    double t0, t1, c[3], phi;
    size_t i;
    memset(&o, 0, sizeof o);
    for (i = 0; i < 14; i++) angles[i] = rnd();
    angles[13] = angles[0];
    roll = roll_of(s, angles);
    if (trial % 2) o.roll = roll;
    assert_int_equal(spl_length_table(s, cum, NULL), SPL_OK);
    spl_domain(s, &t0, &t1);
    even_ts(s, M, ts);
    assert_int_equal(spl_frames(s, cum, ts, M, &o, f, NULL), SPL_OK);
    assert_same_frame(f, f + M - 1, 1e-12);
    for (i = 0; i < 3; i++) assert_near(f[0].point[i], f[M - 1].point[i], 0);
    /* the plain RMF does not close: that is what closing mends */
    o.closed = SPL_CLOSE_NO;
    assert_int_equal(spl_frames(s, cum, ts, M, &o, f, NULL), SPL_OK);
    cross(f[M - 1].normal, f[0].normal, c);
    phi = atan2(dot(c, f[0].tangent), dot(f[M - 1].normal, f[0].normal));
    assert_true(fabs(phi) > 1e-6);
    /* one frame at any t: closed at both ends, and the same as many */
    o.closed = SPL_CLOSE_AUTO;
    assert_int_equal(spl_frame_table_size(14), 4 + 4 * 14);
    assert_int_equal(spl_frame_table(s, &o, table, NULL), SPL_OK);
    assert_int_equal(spl_frame(s, cum, table, t0, &o, &a, NULL), SPL_OK);
    assert_int_equal(spl_frame(s, cum, table, t1, &o, &b, NULL), SPL_OK);
    assert_same_frame(&a, &b, 1e-12);
    assert_int_equal(spl_frame(s, cum, table, t1 + 0.25, &o, &b, NULL),
                     SPL_OK);  /* wraps */
    assert_int_equal(spl_frame(s, cum, table, t0 + 0.25, &o, &g, NULL),
                     SPL_OK);
    assert_same_frame(&b, &g, 1e-12);
    assert_int_equal(spl_frames(s, cum, ts, M, &o, f, NULL), SPL_OK);
    for (i = 0; i < M; i += 7) {
      assert_int_equal(spl_frame(s, cum, table, ts[i], &o, &g, NULL), SPL_OK);
      assert_orthonormal(&g);
      assert_same_frame(&g, f + i, 2e-4);  /* two samplings of one RMF */
    }
    spl_free(roll);
    spl_free(s);
  }
}


/* Up: the normal is up made perpendicular to the tangent; on a vertical
** stretch it is carried from the last good frame. */
static void up_mode_and_its_fallback (void **state) {
  static const double p[] = {0, 0, 0, 2, 0, 0, 3, 0, 1, 3, 0, 2, 3, 0, 3,
                             4, 0, 4, 6, 1, 4};
  enum { M = 400 };
  static spl_pose f[M];
  const double up[3] = {0, 0, 2};
  double ts[M], table[4 + 4 * 7];
  spl_fit_opts fo = spl_fit_opts_default();
  spl_frame_opts o;
  spl_spline *s;
  size_t i, vertical = 0;
  (void)state;
  fo.rule = SPL_RULE_PCHIP;  /* the middle stretch stays vertical */
  s = fit_ok(p, 7, 3, &fo);
  even_ts(s, M, ts);
  memset(&o, 0, sizeof o);
  o.up = up;
  assert_int_equal(spl_frames(s, NULL, ts, M, &o, f, NULL), SPL_OK);
  for (i = 0; i < M; i++) {
    double c[3], pr[3];
    size_t j;
    assert_orthonormal(f + i);
    cross(up, f[i].tangent, c);
    for (j = 0; j < 3; j++) pr[j] = up[j] - dot(up, f[i].tangent) * f[i].tangent[j];
    if (sqrt(dot(pr, pr)) >= 1e-6 * 2) {
      assert_near(dot(f[i].normal, c), 0.0, 1e-12);  /* in up's plane */
      assert_true(dot(f[i].normal, up) > 0);
    }
    else vertical++;
    if (i > 0) assert_true(dot(f[i].normal, f[i - 1].normal) > 0.9);
  }
  assert_true(vertical > 10);
  /* one frame: the same rule, and table may be NULL */
  assert_int_equal(spl_frame_table(s, NULL, table, NULL), SPL_OK);
  for (i = 0; i < M; i += 13) {
    spl_pose g, h;
    assert_int_equal(spl_frame(s, NULL, NULL, ts[i], &o, &g, NULL), SPL_OK);
    assert_int_equal(spl_frame(s, NULL, table, ts[i], &o, &h, NULL), SPL_OK);
    assert_orthonormal(&g);
    assert_same_frame(&g, &h, 1e-12);
    assert_same_frame(&g, f + i, 5e-3);
  }
  spl_free(s);
}


static void frame_options_are_checked (void **state) {
  spl_spline *s = random_curve(8, 0), *c = random_curve(9, 1), *r1, *r2;
  static const double p2[] = {0, 0, 1, 1, 2, 0};
  spl_spline *flat = fit_ok(p2, 3, 2, NULL);
  const double zero[3] = {0, 0, 0}, nan3[3] = {1, NAN, 0}, up[3] = {0, 0, 1};
  double ts[4], cum[8], table[4 + 4 * 8], angles[8] = {0};
  spl_pose f[4];
  spl_frame_opts o;
  spl_status st;
  (void)state;
  even_ts(s, 4, ts);
  memset(&o, 0, sizeof o);
  o.normal = zero;
  assert_fails(spl_frames(s, NULL, ts, 4, &o, f, &st), st, SPL_EARG,
               "normal: the zero vector has no direction");
  assert_int_equal(st.field, SPL_FIELD_NORMAL);
  o.normal = nan3;
  assert_fails(spl_frames(s, NULL, ts, 4, &o, f, &st), st, SPL_ENONFINITE,
               "normal: coordinate 2 is not a finite number");
  o.normal = NULL;
  o.up = zero;
  assert_fails(spl_frames(s, NULL, ts, 4, &o, f, &st), st, SPL_EARG,
               "up: the zero vector has no direction");
  assert_int_equal(st.field, SPL_FIELD_UP);
  o.up = up;
  o.normal = up;
  assert_fails(spl_frames(s, NULL, ts, 4, &o, f, &st), st, SPL_EARG,
               "up and normal exclude each other");
  o.normal = NULL;
  assert_fails(spl_frames(flat, NULL, ts, 3, &o, f, &st), st, SPL_EARG,
               "up needs a 3-D curve");
  o.up = NULL;
  o.closed = SPL_CLOSE_YES;
  assert_fails(spl_frames(s, NULL, ts, 4, &o, f, &st), st, SPL_EARG,
               "closed frames need a closed (periodic) curve");
  o.closed = (spl_closing)7;
  assert_fails(spl_frames(s, NULL, ts, 4, &o, f, &st), st, SPL_EARG,
               "unknown closing 7");
  o.closed = SPL_CLOSE_AUTO;
  even_ts(c, 4, ts);
  assert_fails(spl_frames(c, NULL, ts, 4, &o, f, &st), st, SPL_EARG,
               "closed frames need the length table");
  o.closed = SPL_CLOSE_NO;
  assert_int_equal(spl_frames(c, NULL, ts, 4, &o, f, NULL), SPL_OK);
  /* roll: a 1-D spline over the domain */
  r1 = roll_of(s, angles);
  o.roll = r1;
  assert_fails(spl_frames(flat, NULL, ts, 3, &o, f, &st), st, SPL_EARG,
               "roll needs a 3-D curve");
  {
    static const double k[] = {0, 1};
    r2 = fit_ok(k, 2, 1, NULL);  /* the domain [0, 1] */
    o.roll = r2;
    even_ts(s, 4, ts);
    assert_fails(spl_frames(s, NULL, ts, 4, &o, f, &st), st, SPL_EARG,
                 "roll: a 1-D spline over the curve's domain");
    assert_int_equal(st.field, SPL_FIELD_ROLL);
    spl_free(r2);
  }
  o.roll = s;  /* 3-D */
  assert_fails(spl_frames(s, NULL, ts, 4, &o, f, &st), st, SPL_EARG,
               "roll: a 1-D spline");
  o.roll = NULL;
  ts[2] = NAN;
  assert_fails(spl_frames(s, NULL, ts, 4, &o, f, &st), st, SPL_EDOMAIN,
               "t 3 is not finite");
  {
    static const double p1[] = {0, 1, 0};
    spl_spline *one = fit_ok(p1, 3, 1, NULL);
    assert_fails(spl_frames(one, NULL, ts, 4, NULL, f, &st), st, SPL_EARG,
                 "a curve of dimension 1 has no rotation-minimising frame");
    spl_free(one);
  }
  assert_fails(spl_frames(s, NULL, ts, 4, NULL, NULL, &st), st, SPL_EARG,
               "out must not be NULL");
  /* one frame */
  assert_int_equal(spl_length_table(s, cum, NULL), SPL_OK);
  assert_fails(spl_frame(s, cum, NULL, 1.0, NULL, f, &st), st, SPL_EARG,
               "table must not be NULL");
  assert_int_equal(spl_frame_table(s, NULL, table, NULL), SPL_OK);
  assert_fails(spl_frame(c, cum, table, 1.0, NULL, f, &st), st, SPL_EARG,
               "the frame table was not built for this spline");
  assert_fails(spl_frame(s, cum, table, NAN, NULL, f, &st), st, SPL_EDOMAIN,
               "t is not finite");
  assert_fails(spl_frame(s, cum, table, -1.0, NULL, f, &st), st, SPL_EDOMAIN,
               "is outside the domain");
  assert_fails(spl_frame_table(s, NULL, NULL, &st), st, SPL_EARG,
               "table must not be NULL");
  assert_int_equal(spl_frame_table_size(1), 0);
  {  /* a first normal along the first tangent */
    double v[3];
    eval_ok(s, spl_knots(s)[0], 1, v);
    o.normal = v;
    assert_fails(spl_frames(s, NULL, ts, 2, &o, f, &st), st, SPL_EARG,
                 "normal: parallel to the tangent at the start");
  }
  spl_free(r1);
  spl_free(flat);
  spl_free(c);
  spl_free(s);
}


/* Where the curve stands still the tangent is still a unit vector. */
static void still_points_have_tangents (void **state) {
  static const double p[] = {0, 0, 0, 1, 0, 0, 1, 0, 0, 2, 1, 0};
  spl_fit_opts o = spl_fit_opts_default();
  spl_spline *s;
  spl_pose f[5];
  double ts[5];
  size_t i;
  (void)state;
  o.param = SPL_PARAM_UNIFORM;
  o.rule = SPL_RULE_CATMULLROM;
  s = fit_ok(p, 4, 3, &o);
  for (i = 0; i < 5; i++) ts[i] = 0.75 * (double)i;
  assert_int_equal(spl_frames(s, NULL, ts, 5, NULL, f, NULL), SPL_OK);
  for (i = 0; i < 5; i++) assert_orthonormal(f + i);
  spl_free(s);
}


int main (void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(frames_are_orthonormal),
    cmocka_unit_test(rmf_of_a_helix),
    cmocka_unit_test(rmf_keeps_a_plane),
    cmocka_unit_test(roll_is_reached_at_the_points),
    cmocka_unit_test(closed_frames_close),
    cmocka_unit_test(up_mode_and_its_fallback),
    cmocka_unit_test(frame_options_are_checked),
    cmocka_unit_test(still_points_have_tangents),
  };
  return cmocka_run_group_tests_name("frames", tests, NULL, NULL);
}
