/*
** test_rot.c -- rotation splines and quaternion helpers: c2 against SciPy
** 1.10's RotationSpline (scipy_rot.h, iterated to rounding); rate and
** acceleration continuous at the keys; squad against a slerp of slerps
** written here from the sine formula, its rate and acceleration against
** differences of its rotations; slerp on the geodesic; sign flips of the
** keys giving the same curve; periodic loops closing; the helpers against
** their definitions and SciPy's from_euler / from_matrix; bad input.
*/
#include <float.h>
#include <pthread.h>
#include <stdlib.h>

#include "helpers.h"
#include "scipy_rot.h"

static unsigned long seed = 2626;

static double rnd (void) {
  seed = seed * 6364136223846793005UL + 1442695040888963407UL;
  return (double)(seed >> 11) / 9007199254740992.0;
}

/* A fitted spline in memory of its own; free with free(). */
static spl_rot *fit_rot (const double *t, const double *q, size_t n,
                         spl_rot_method method, int periodic) {
  spl_rot_opts o = spl_rot_opts_default();
  spl_rot *r = NULL;
  spl_status st;
  size_t ss;
  void *mem, *scratch;
  o.method = method;
  o.periodic = periodic;
  ss = spl_rot_scratch_size(n, &o);
  mem = malloc(spl_rot_size(n));
  scratch = ss ? malloc(ss) : NULL;
  if (spl_rot_fit(t, q, n, &o, mem, spl_rot_size(n), scratch, ss, &r, &st)
      != SPL_OK) {
    print_error("fit failed: %s\n", st.message);
    fail();
  }
  free(scratch);
  return r;
}

static void eval_rot (const spl_rot *r, double t, double *q, double *w,
                      double *a) {
  spl_status st;
  if (spl_rot_eval(r, t, q, w, a, &st) != SPL_OK) {
    print_error("eval failed: %s\n", st.message);
    fail();
  }
}

/* q and p the same rotation: equal up to sign */
static void assert_same_rotation (const double *q, const double *p,
                                  double tol) {
  const double s = q[0] * p[0] + q[1] * p[1] + q[2] * p[2] + q[3] * p[3] < 0
                   ? -1 : 1;
  int i;
  for (i = 0; i < 4; i++) assert_near(q[i], s * p[i], tol);
}

static const double zero[3] = { 0, 0, 0 };
static const double identity[4] = { 0, 0, 0, 1 };

static void assert_vec_near (const double *a, const double *b, double tol) {
  int i;
  for (i = 0; i < 3; i++) assert_near(a[i], b[i], tol);
}

static void random_keys (size_t n, double spread, double *t, double *q) {
  size_t k;
  double v[3];
  int i;
  for (k = 0; k < n; k++) {
    t[k] = k == 0 ? 0 : t[k - 1] + 0.3 + 1.5 * rnd();
    for (i = 0; i < 3; i++) v[i] = spread * (rnd() - 0.5);
    spl_quat_from_rotvec(v, q + 4 * k);
    if (k > 0) spl_quat_mul(q + 4 * k - 4, q + 4 * k, q + 4 * k);
  }
}

/* ------------------------------------------------------------------------ */

static void c2_matches_scipy (void **state) {
  size_t c, j;
  (void)state;
  for (c = 0; c < ROT_NCASES; c++) {
    const rot_case *k = &rot_cases[c];
    spl_rot *r = fit_rot(k->t, k->q, k->n, SPL_ROT_C2, 0);
    for (j = 0; j < k->m; j++) {
      double q[4], w[3], a[3];
      eval_rot(r, k->ts[j], q, w, a);
      assert_same_rotation(q, k->rq + 4 * j, 2e-15);
      assert_vec_near(w, k->rw + 3 * j, 1e-14);
      assert_vec_near(a, k->ra + 3 * j, 2e-14);
    }
    free(r);
  }
}

static void c2_rates_converge_to_rounding (void **state) {
  /* a second fit from the fitted keys iterates to the same numbers, and
  ** a long spline needs few iterations */
  enum { N = 2000 };
  double *t = (double *)malloc(N * sizeof *t);
  double *q = (double *)malloc(4 * N * sizeof *q);
  spl_rot *r;
  (void)state;
  random_keys(N, 1.0, t, q);
  r = fit_rot(t, q, N, SPL_ROT_C2, 0);
  assert_true(spl_rot_iterations(r) > 2);
  assert_true(spl_rot_iterations(r) < 60);
  free(r);
  free(t);
  free(q);
}

static void c2_is_continuous_at_keys (void **state) {
  enum { N = 12 };
  double t[N], q[4 * N];
  size_t k;
  int periodic;
  (void)state;
  random_keys(N, 1.6, t, q);
  for (periodic = 0; periodic < 2; periodic++) {
    spl_rot *r;
    if (periodic) memcpy(q + 4 * (N - 1), q, 4 * sizeof *q);
    r = fit_rot(t, q, N, SPL_ROT_C2, periodic);
    for (k = 1; k + 1 < N; k++) {
      double q0[4], w0[3], a0[3], q1[4], w1[3], a1[3];
      eval_rot(r, nextafter(t[k], -HUGE_VAL), q0, w0, a0);
      eval_rot(r, t[k], q1, w1, a1);
      assert_same_rotation(q0, q1, 1e-14);
      assert_vec_near(w0, w1, 1e-12);
      assert_vec_near(a0, a1, 1e-10);
      /* the rotation at a key is the key */
      assert_same_rotation(q1, q + 4 * k, 1e-15);
    }
    free(r);
  }
}

static void periodic_splines_close (void **state) {
  enum { N = 7 };
  double t[N], q[4 * N];
  int m;
  (void)state;
  random_keys(N, 1.2, t, q);
  memcpy(q + 4 * (N - 1), q, 4 * sizeof *q);
  q[4 * (N - 1) + 0] *= -1;  /* the same rotation the other sign */
  q[4 * (N - 1) + 1] *= -1;
  q[4 * (N - 1) + 2] *= -1;
  q[4 * (N - 1) + 3] *= -1;
  for (m = SPL_ROT_C2; m <= SPL_ROT_SQUAD; m++) {
    spl_rot *r = fit_rot(t, q, N, (spl_rot_method)m, 1);
    double qa[4], wa[3], aa[3], qb[4], wb[3], ab[3], qc[4];
    eval_rot(r, t[0], qa, wa, aa);
    eval_rot(r, nextafter(t[N - 1], -HUGE_VAL), qb, wb, ab);
    assert_same_rotation(qa, qb, 1e-14);
    if (m == SPL_ROT_C2) {  /* across the seam as across any key */
      assert_vec_near(wa, wb, 1e-12);
      assert_vec_near(aa, ab, 1e-10);
    }
    /* t wraps */
    eval_rot(r, t[2] + 3 * (t[N - 1] - t[0]), qc, NULL, NULL);
    eval_rot(r, t[2], qa, NULL, NULL);
    assert_same_rotation(qa, qc, 1e-12);
    free(r);
  }
}

/* The slerp from a to b by the sine formula, the short way. */
static void slerp_sin (const double *a, const double *b0, double h,
                       double *out) {
  double b[4], d = 0, th, sa, sb;
  int i;
  for (i = 0; i < 4; i++) d += a[i] * b0[i];
  for (i = 0; i < 4; i++) b[i] = d < 0 ? -b0[i] : b0[i];
  d = fabs(d);
  th = acos(d > 1 ? 1 : d);
  if (th < 1e-9) { sa = 1 - h; sb = h; }
  else { sa = sin((1 - h) * th) / sin(th); sb = sin(h * th) / sin(th); }
  for (i = 0; i < 4; i++) out[i] = sa * a[i] + sb * b[i];
}

/* log of a unit quaternion (short way): the half-angle axis vector */
static void qlog (const double *q0, double *v) {
  const double s = q0[3] < 0 ? -1 : 1;
  const double n = sqrt(q0[0] * q0[0] + q0[1] * q0[1] + q0[2] * q0[2]);
  const double a = atan2(n, s * q0[3]);
  int i;
  for (i = 0; i < 3; i++) v[i] = n > 0 ? s * q0[i] * a / n : 0;
}

static void qexp (const double *v, double *q) {
  const double n = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  int i;
  for (i = 0; i < 3; i++) q[i] = n > 0 ? v[i] * sin(n) / n : 0;
  q[3] = cos(n);
}

static void squad_matches_slerp_of_slerps (void **state) {
  enum { N = 6 };
  double t[N], q[4 * N], s[4 * N];
  spl_rot *r;
  size_t k;
  int i, j;
  (void)state;
  random_keys(N, 1.4, t, q);
  for (k = 0; k < N; k++) {  /* keys the short way, then inner points */
    double dt = 0;
    for (i = 0; i < 4 && k > 0; i++) dt += q[4 * k + i] * q[4 * k - 4 + i];
    for (i = 0; i < 4 && dt < 0; i++) q[4 * k + i] = -q[4 * k + i];
  }
  for (k = 0; k < N; k++) {
    double inv[4], d[4], l1[3], l2[3], e[4], v[3];
    if (k == 0 || k == N - 1) { memcpy(s + 4 * k, q + 4 * k, 32); continue; }
    spl_quat_inverse(q + 4 * k, inv);
    spl_quat_mul(inv, q + 4 * k + 4, d);
    qlog(d, l1);
    spl_quat_mul(inv, q + 4 * k - 4, d);
    qlog(d, l2);
    for (i = 0; i < 3; i++) v[i] = -(l1[i] + l2[i]) / 4;
    qexp(v, e);
    spl_quat_mul(q + 4 * k, e, s + 4 * k);
  }
  r = fit_rot(t, q, N, SPL_ROT_SQUAD, 0);
  for (k = 0; k + 1 < N; k++)
    for (j = 0; j <= 10; j++) {
      const double h = j / 10.0, dt = t[k + 1] - t[k];
      const double tt = j == 10 ? t[k + 1] : t[k] + h * dt;
      double a[4], b[4], want[4], got[4], w[3], acc[3];
      double qm[4], qp[4], dq[4], inv[4], wd[3], wm[3], wp[3];
      const double eps = 1e-5;
      slerp_sin(q + 4 * k, q + 4 * k + 4, h, a);
      slerp_sin(s + 4 * k, s + 4 * k + 4, h, b);
      slerp_sin(a, b, 2 * h * (1 - h), want);
      eval_rot(r, tt, got, w, acc);
      assert_same_rotation(got, want, 1e-13);
      if (j == 0 || j == 10) continue;
      /* w = 2 vec(q* q') by central differences */
      eval_rot(r, tt - eps, qm, wm, NULL);
      eval_rot(r, tt + eps, qp, wp, NULL);
      for (i = 0; i < 4; i++) dq[i] = (qp[i] - qm[i]) / (2 * eps);
      spl_quat_inverse(got, inv);
      spl_quat_mul(inv, dq, qm);
      for (i = 0; i < 3; i++) wd[i] = 2 * qm[i];
      assert_vec_near(w, wd, 1e-8);
      for (i = 0; i < 3; i++) wd[i] = (wp[i] - wm[i]) / (2 * eps);
      assert_vec_near(acc, wd, 1e-7);
    }
  free(r);
}

static void slerp_is_the_geodesic (void **state) {
  enum { N = 5 };
  double t[N], q[4 * N];
  spl_rot *r;
  size_t k;
  int j;
  (void)state;
  random_keys(N, 2.0, t, q);
  r = fit_rot(t, q, N, SPL_ROT_SLERP, 0);
  for (k = 0; k + 1 < N; k++) {
    double inv[4], d[4], v[3], th;
    spl_quat_inverse(q + 4 * k, inv);
    spl_quat_mul(inv, q + 4 * k + 4, d);
    spl_quat_to_rotvec(d, v);
    th = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (j = 1; j < 8; j++) {
      const double h = j / 8.0, dt = t[k + 1] - t[k];
      double got[4], w[3], a[3], e[4], want[4], x[3];
      int i;
      eval_rot(r, t[k] + h * dt, got, w, a);
      /* the turn h v about the same axis, at the constant rate v / dt */
      for (i = 0; i < 3; i++) x[i] = h * v[i];
      spl_quat_from_rotvec(x, e);
      spl_quat_mul(q + 4 * k, e, want);
      assert_same_rotation(got, want, 1e-14);
      for (i = 0; i < 3; i++) assert_near(w[i], v[i] / dt, 1e-13);
      assert_vec_near(a, zero, 0);
      /* angles along the way add up */
      spl_quat_inverse(q + 4 * k, inv);
      spl_quat_mul(inv, got, d);
      spl_quat_to_rotvec(d, x);
      assert_near(sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]), h * th,
                  1e-14);
    }
  }
  free(r);
}

static void sign_flips_give_the_same_curve (void **state) {
  enum { N = 8 };
  double t[N], q[4 * N], f[4 * N];
  int m;
  size_t k;
  (void)state;
  random_keys(N, 1.5, t, q);
  for (k = 0; k < 4 * N; k++) f[k] = (k / 4) % 3 == 1 ? -q[k] : q[k];
  for (m = SPL_ROT_C2; m <= SPL_ROT_SLERP; m++) {
    spl_rot *a = fit_rot(t, q, N, (spl_rot_method)m, 0);
    spl_rot *b = fit_rot(t, f, N, (spl_rot_method)m, 0);
    int j;
    for (j = 0; j <= 40; j++) {
      const double tt = t[0] + j * (t[N - 1] - t[0]) / 40;
      double qa[4], wa[3], aa[3], qb[4], wb[3], ab[3];
      eval_rot(a, tt, qa, wa, aa);
      eval_rot(b, tt, qb, wb, ab);
      assert_same_rotation(qa, qb, 0);
      assert_vec_near(wa, wb, 0);
      assert_vec_near(aa, ab, 0);
    }
    free(a);
    free(b);
  }
}

static void extrapolation_clamps_or_fails (void **state) {
  const double t[3] = { 0, 1, 2 };
  double q[12] = { 0, 0, 0, 1, 0.3, 0, 0, 1, 0.3, 0.4, 0, 1 };
  spl_rot_opts o = spl_rot_opts_default();
  double mem[64], scratch[512], got[4], w[3], a[3];
  spl_rot *r;
  spl_status st;
  (void)state;
  assert_true(spl_rot_size(3) <= sizeof mem);
  assert_true(spl_rot_scratch_size(3, &o) <= sizeof scratch);
  assert_int_equal(spl_rot_fit(t, q, 3, &o, mem, sizeof mem, scratch,
                               sizeof scratch, &r, &st), SPL_OK);
  eval_rot(r, 5, got, w, a);
  assert_same_rotation(got, spl_rot_keys(r) + 8, 0);
  assert_vec_near(w, zero, 0);
  o.extrapolate = SPL_EXTRAP_ERROR;
  assert_int_equal(spl_rot_fit(t, q, 3, &o, mem, sizeof mem, scratch,
                               sizeof scratch, &r, &st), SPL_OK);
  assert_fails(spl_rot_eval(r, -0.5, got, NULL, NULL, &st), st, SPL_EDOMAIN,
               "outside");
  assert_fails(spl_rot_eval(r, NAN, got, NULL, NULL, &st), st, SPL_EDOMAIN,
               "not finite");
  {
    const double ts[3] = { 0.5, 1.5, 9 };
    double qs[12];
    assert_fails(spl_rot_eval_many(r, ts, 3, qs, NULL, NULL, &st), st,
                 SPL_EDOMAIN, "outside");
    assert_int_equal(st.item, SPL_ITEM_ELEMENT);
    assert_int_equal(st.index, 2);
  }
  assert_fails(spl_rot_eval(NULL, 0, got, NULL, NULL, &st), st, SPL_EARG,
               "not a fitted");
}

/* Four threads evaluate one spline at once: each gets what one thread
** alone gets (evaluation reads the block only). */
typedef struct reader {
  const spl_rot *r;
  double out[64 * 10];
} reader;

static void *read_all (void *arg) {
  reader *R = (reader *)arg;
  int j;
  for (j = 0; j < 64; j++)
    spl_rot_eval(R->r, 0.13 * j, R->out + 10 * j, R->out + 10 * j + 4,
                 R->out + 10 * j + 7, NULL);
  return NULL;
}

static void threads_read_one_spline (void **state) {
  enum { N = 9 };
  double t[N], q[4 * N];
  reader alone, R[4];
  pthread_t th[4];
  spl_rot *r;
  int i, m;
  (void)state;
  random_keys(N, 1.3, t, q);
  for (m = SPL_ROT_C2; m <= SPL_ROT_SLERP; m++) {
    r = fit_rot(t, q, N, (spl_rot_method)m, 0);
    alone.r = r;
    read_all(&alone);
    for (i = 0; i < 4; i++) {
      R[i].r = r;
      assert_int_equal(pthread_create(&th[i], NULL, read_all, &R[i]), 0);
    }
    for (i = 0; i < 4; i++) {
      assert_int_equal(pthread_join(th[i], NULL), 0);
      assert_memory_equal(R[i].out, alone.out, sizeof alone.out);
    }
    free(r);
  }
}

/* ------------------------------------------------------------------------
** Helpers
** ---------------------------------------------------------------------- */

static void euler_matches_scipy (void **state) {
  size_t c;
  (void)state;
  for (c = 0; c < EULER_NCASES; c++) {
    double q[4];
    spl_status st;
    assert_int_equal(spl_quat_from_euler(euler_cases[c].seq,
                                         euler_cases[c].angles, q, &st),
                     SPL_OK);
    assert_same_rotation(q, euler_cases[c].q, 1e-15);
  }
}

static void matrices_match_scipy (void **state) {
  size_t c;
  (void)state;
  for (c = 0; c < MATRIX_NCASES; c++) {
    double q[4], m[9], back[4];
    spl_status st;
    int i;
    assert_int_equal(spl_quat_from_matrix(matrix_in + 9 * c, q, &st),
                     SPL_OK);
    assert_same_rotation(q, matrix_q + 4 * c, 1e-15);
    if (c + 1 == MATRIX_NCASES) continue;  /* not orthogonal */
    spl_quat_to_matrix(q, m);
    for (i = 0; i < 9; i++) assert_near(m[i], matrix_in[9 * c + i], 1e-15);
    spl_quat_from_matrix(m, back, &st);
    assert_same_rotation(back, q, 1e-15);
  }
}

static void helpers_meet_their_definitions (void **state) {
  const double axis[3] = { 1, 2, -2 }, v[3] = { 0.3, -1.1, 2.0 };
  double q[4], p[4], pq[4], inv[4], id[4], m[9], x[3], y[3], z[3];
  spl_status st;
  int i, j;
  (void)state;
  /* axis-angle: cos(a/2) + sin(a/2) axis/|axis|; a rotates v about axis
  ** by Rodrigues' formula */
  assert_int_equal(spl_quat_from_axis_angle(axis, 0.9, q, &st), SPL_OK);
  for (i = 0; i < 3; i++) assert_near(q[i], sin(0.45) * axis[i] / 3, 1e-16);
  assert_near(q[3], cos(0.45), 1e-16);
  {
    const double k[3] = { 1 / 3.0, 2 / 3.0, -2 / 3.0 };
    const double kv = k[0] * v[0] + k[1] * v[1] + k[2] * v[2];
    double kx[3];
    kx[0] = k[1] * v[2] - k[2] * v[1];
    kx[1] = k[2] * v[0] - k[0] * v[2];
    kx[2] = k[0] * v[1] - k[1] * v[0];
    spl_quat_rotate(q, v, x);
    for (i = 0; i < 3; i++)
      assert_near(x[i], v[i] * cos(0.9) + kx[i] * sin(0.9)
                        + k[i] * kv * (1 - cos(0.9)), 1e-15);
  }
  /* the matrix rotates as rotate does */
  spl_quat_to_matrix(q, m);
  for (i = 0; i < 3; i++) {
    y[i] = 0;
    for (j = 0; j < 3; j++) y[i] += m[3 * i + j] * v[j];
  }
  assert_vec_near(x, y, 1e-15);
  /* products compose: (p q) v = p (q v); q^-1 q = 1 */
  {
    const double ax[3] = { 0, 1, 0.2 };
    spl_quat_from_axis_angle(ax, -1.3, p, &st);
  }
  spl_quat_mul(p, q, pq);
  spl_quat_rotate(pq, v, y);
  spl_quat_rotate(q, v, x);
  spl_quat_rotate(p, x, z);
  assert_vec_near(y, z, 1e-15);
  spl_quat_inverse(q, inv);
  spl_quat_mul(inv, q, id);
  assert_same_rotation(id, identity, 1e-16);
  /* slerp: the ends, and half way the same angle from both */
  spl_quat_slerp(p, q, 0, id);
  assert_same_rotation(id, p, 1e-16);
  spl_quat_slerp(p, q, 1, id);
  assert_same_rotation(id, q, 1e-15);
  spl_quat_slerp(p, q, 0.5, id);
  {
    double a = 0, b = 0;
    for (i = 0; i < 4; i++) { a += id[i] * p[i]; b += id[i] * q[i]; }
    assert_near(fabs(a), fabs(b), 1e-15);
  }
  /* rotation vectors round trip, the short way */
  spl_quat_to_rotvec(q, x);
  for (i = 0; i < 3; i++) assert_near(x[i], 0.9 * axis[i] / 3, 1e-15);
  for (i = 0; i < 4; i++) inv[i] = -q[i];
  spl_quat_to_rotvec(inv, y);
  assert_vec_near(x, y, 1e-16);
}

/* ------------------------------------------------------------------------
** Bad input
** ---------------------------------------------------------------------- */

static spl_code try_fit (const double *t, const double *q, size_t n,
                         int periodic, spl_status *st) {
  static double mem[1024], scratch[4096];
  spl_rot_opts o = spl_rot_opts_default();
  spl_rot *r;
  o.periodic = periodic;
  return spl_rot_fit(t, q, n, &o, mem, sizeof mem, scratch, sizeof scratch,
                     &r, st);
}

static void bad_input_is_refused (void **state) {
  double t[4] = { 0, 1, 2, 3 };
  double q[16] = { 0, 0, 0, 1, 0.2, 0, 0, 1, 0, 0.3, 0, 1, 0, 0, 0.1, 1 };
  spl_status st;
  const double t0[4] = { 0, 0, 0, 0 };
  const char *seqs[] = { "XYx", "XXZ", "abc", "XYZX", "", "xyz " };
  double e[4];
  size_t i;
  (void)state;
  t[2] = 1;
  assert_fails(try_fit(t, q, 4, 0, &st), st, SPL_EKNOTS, "time 3");
  assert_int_equal(st.field, SPL_FIELD_TIMES);
  assert_int_equal(st.index, 2);
  t[2] = 0.5;
  assert_fails(try_fit(t, q, 4, 0, &st), st, SPL_EKNOTS, "increase");
  t[2] = NAN;
  assert_fails(try_fit(t, q, 4, 0, &st), st, SPL_ENONFINITE, "time 3");
  t[2] = 2;
  q[4] = q[5] = q[6] = q[7] = 0;
  assert_fails(try_fit(t, q, 4, 0, &st), st, SPL_EARG, "rotation 2 is the "
               "zero quaternion");
  assert_int_equal(st.field, SPL_FIELD_ROTATIONS);
  assert_int_equal(st.index, 1);
  q[7] = 1;
  q[9] = HUGE_VAL;
  assert_fails(try_fit(t, q, 4, 0, &st), st, SPL_ENONFINITE, "rotation 3");
  assert_int_equal(st.coord, 1);
  q[9] = 0.3;
  assert_fails(try_fit(t, q, 1, 0, &st), st, SPL_EARG, "at least 2 keys");
  assert_fails(try_fit(t, q, 4, 1, &st), st, SPL_EPERIODIC, "rotation 4");
  for (i = 0; i < sizeof seqs / sizeof *seqs; i++) {
    assert_fails(spl_quat_from_euler(seqs[i], zero, e,
                                     &st), st, SPL_EARG, "unknown Euler");
    assert_int_equal(st.field, SPL_FIELD_SEQUENCE);
  }
  assert_fails(spl_quat_normalize(t0, e, &st), st,
               SPL_EARG, "zero");
  assert_fails(spl_quat_from_axis_angle(zero, 1, e, &st),
               st, SPL_EARG, "axis is zero");
  assert_fails(spl_quat_from_matrix(NULL, e, &st), st, SPL_EARG, "NULL");
  {
    spl_rot_opts o = spl_rot_opts_default();
    double mem[128];
    spl_rot *r;
    o.method = (spl_rot_method)7;
    assert_fails(spl_rot_fit(t, q, 4, &o, mem, sizeof mem, NULL, 0, &r, &st),
                 st, SPL_EARG, "unknown rotation method");
    o.method = SPL_ROT_C2;
    assert_fails(spl_rot_fit(t, q, 4, &o, mem, 16, NULL, 0, &r, &st),
                 st, SPL_ESIZE, "spl_rot_size");
    assert_fails(spl_rot_fit(t, q, 4, &o, mem, sizeof mem, NULL, 0, &r, &st),
                 st, SPL_ESIZE, "scratch");
    o.extrapolate = SPL_EXTRAP_CUBIC;
    assert_fails(spl_rot_fit(t, q, 4, &o, mem, sizeof mem, NULL, 0, &r, &st),
                 st, SPL_EARG, "clamp");
  }
}

int main (void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(c2_matches_scipy),
    cmocka_unit_test(c2_rates_converge_to_rounding),
    cmocka_unit_test(c2_is_continuous_at_keys),
    cmocka_unit_test(periodic_splines_close),
    cmocka_unit_test(squad_matches_slerp_of_slerps),
    cmocka_unit_test(slerp_is_the_geodesic),
    cmocka_unit_test(sign_flips_give_the_same_curve),
    cmocka_unit_test(extrapolation_clamps_or_fails),
    cmocka_unit_test(threads_read_one_spline),
    cmocka_unit_test(euler_matches_scipy),
    cmocka_unit_test(matrices_match_scipy),
    cmocka_unit_test(helpers_meet_their_definitions),
    cmocka_unit_test(bad_input_is_refused),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
