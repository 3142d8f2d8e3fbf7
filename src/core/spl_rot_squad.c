/*
** spl_rot_squad.c -- Shoemake's squad (docs/math.md, "Squad"):
**
**   squad(h) = slerp(slerp(q_k, q_{k+1}, h), slerp(s_k, s_{k+1}, h),
**                    2h (1 - h)),
**   s_k = q_k exp(-(log(q_k^-1 q_{k+1}) + log(q_k^-1 q_{k-1})) / 4).
**
** The rate and acceleration come from the curve's first two derivatives
** in h, carried through every product, log and exp as a jet (value,
** d/dh, d^2/dh^2): w = 2 vec(q* q') / dt, w' = 2 vec(q* q'') / dt^2
** (q* q' is pure for a unit q, and q*' q' is real). The log and exp of
** the inner slerp are functions of squared norms, smooth where the two
** slerps meet (at the ends, where s_k = q_k).
*/
#include "spl_fp.h"  /* no contracted multiply-adds, whatever the build */

#include <float.h>
#include <math.h>
#include <string.h>

#include "spl_quat.h"
#include "spl_rot.h"


void spl__squad_inner (const double *Q, size_t n, int periodic, double *S) {
  size_t k;
  for (k = 0; k < n; k++) {
    const double *q = Q + 4 * k;
    double d[4], a[3], b[3], v[3], e[4];
    size_t prev = k - 1, next = k + 1;
    int i;
    if (!periodic && (k == 0 || k == n - 1)) {
      memcpy(S + 4 * k, q, 4 * sizeof *q);
      continue;
    }
    if (k == 0) prev = n - 2;
    if (k == n - 1) next = 1;
    spl__qmul_conj(q, Q + 4 * next, d);
    spl__q_to_rotvec(d, a);
    spl__qmul_conj(q, Q + 4 * prev, d);
    spl__q_to_rotvec(d, b);
    /* log is half the rotation vector: -(log + log) / 4 as a rotation
    ** vector is -(a + b) / 4 */
    for (i = 0; i < 3; i++) v[i] = -(a[i] + b[i]) / 4;
    spl__q_from_rotvec(v, e);
    spl__qmul(q, e, S + 4 * k);
  }
}

/* A quaternion and its first two derivatives. */
typedef struct jet {
  double q[3][4];
} jet;

static void jmul (const jet *a, const jet *b, jet *out) {
  double t[4];
  int i;
  spl__qmul(a->q[0], b->q[0], out->q[0]);
  spl__qmul(a->q[1], b->q[0], out->q[1]);
  spl__qmul(a->q[0], b->q[1], t);
  for (i = 0; i < 4; i++) out->q[1][i] += t[i];
  spl__qmul(a->q[2], b->q[0], out->q[2]);
  spl__qmul(a->q[1], b->q[1], t);
  for (i = 0; i < 4; i++) out->q[2][i] += 2 * t[i];
  spl__qmul(a->q[0], b->q[2], t);
  for (i = 0; i < 4; i++) out->q[2][i] += t[i];
}

/* x exp(h u) for the pure quaternion u = log(x^-1 y): the slerp from x
** to y (the short way), with derivatives x exp(h u) u and ... u u. */
static void slerp_jet (const double *x, const double *y, double h, jet *j) {
  double d[4], v[3], e[4], u[4];
  int i;
  spl__qmul_conj(x, y, d);
  spl__q_to_rotvec(d, v);
  for (i = 0; i < 3; i++) { u[i] = v[i] / 2; v[i] *= h; }
  u[3] = 0;
  spl__q_from_rotvec(v, e);
  spl__qmul(x, e, j->q[0]);
  spl__qmul(j->q[0], u, j->q[1]);
  spl__qmul(j->q[1], u, j->q[2]);
}

/* f, f', f'' at x of sum_k c_k x^k, c_{k+1} = c_k ratio(k), m terms. */
static void series (double x, double c, double (*ratio) (int), int m,
                    double *f) {
  double p = 1, pm1 = 0, pm2 = 0;
  int k;
  f[0] = f[1] = f[2] = 0;
  for (k = 0; k < m; k++) {
    f[0] += c * p;
    f[1] += k * c * pm1;
    f[2] += k * (k - 1.0) * c * pm2;
    c *= ratio(k);
    pm2 = pm1;
    pm1 = p;
    p *= x;
  }
}

/* asin(sqrt y) / sqrt y = sum (2k)! / (4^k k!^2 (2k+1)) y^k */
static double r_asin (int k) {
  return (2.0 * k + 1) * (2.0 * k + 1) / ((2.0 * k + 2) * (2.0 * k + 3));
}
/* sin(sqrt z) / sqrt z and cos(sqrt z) */
static double r_sin (int k) { return -1.0 / ((2.0 * k + 2) * (2.0 * k + 3)); }
static double r_cos (int k) { return -1.0 / ((2.0 * k + 1) * (2.0 * k + 2)); }

/* K(y) = asin(sqrt y) / sqrt y and its two derivatives: the log of a
** unit quaternion (v, w), w >= 0, is K(|v|^2) v. */
static void log_factor (double y, double *f) {
  if (y < 0.1) {
    series(y, 1.0, r_asin, 30, f);
  } else {
    const double yy = fmin(y, 1 - DBL_EPSILON), s = sqrt(yy);
    const double c = 1 / sqrt(1 - yy);
    f[0] = asin(s) / s;
    f[1] = (c - f[0]) / (2 * yy);
    f[2] = (0.5 * c * c * c - 3 * f[1]) / (2 * yy);
  }
}

/* The jet of f(y) given y's jet and f, f', f'' at y0. */
static void chain (const double *y, const double *f, double *out) {
  out[0] = f[0];
  out[1] = f[1] * y[1];
  out[2] = f[2] * y[1] * y[1] + f[1] * y[2];
}

/* out[o][i] = (s v)^(o) for a scalar jet s and vector jets v[o][i]. */
static void scale (const double *s, double v[3][4], double out[3][4]) {
  int i;
  for (i = 0; i < 3; i++) {
    out[0][i] = s[0] * v[0][i];
    out[1][i] = s[1] * v[0][i] + s[0] * v[1][i];
    out[2][i] = s[2] * v[0][i] + 2 * s[1] * v[1][i] + s[0] * v[2][i];
  }
}

/* |v|^2 as a jet */
static void norm2 (double v[3][4], double *y) {
  int i;
  y[0] = y[1] = y[2] = 0;
  for (i = 0; i < 3; i++) {
    y[0] += v[0][i] * v[0][i];
    y[1] += 2 * v[0][i] * v[1][i];
    y[2] += 2 * (v[1][i] * v[1][i] + v[0][i] * v[2][i]);
  }
}


void spl__squad_eval (const double *q0, const double *q1, const double *s0,
                      const double *s1, double h, double dt, double *q,
                      double *w, double *a) {
  const double g[3] = { 2 * h * (1 - h), 2 - 4 * h, -4 };
  jet A, B, C, E, R;
  double y[3], f[3], K[3], L[3][4], phi[3][4], S[3], Cz[3];
  int o, i;
  if (w == NULL && a == NULL) {  /* the rotation alone: three slerps */
    double x[4], z[4];
    if (q == NULL) return;
    spl_quat_slerp(q0, q1, h, x);
    spl_quat_slerp(s0, s1, h, z);
    spl_quat_slerp(x, z, g[0], q);
    return;
  }
  slerp_jet(q0, q1, h, &A);
  slerp_jet(s0, s1, h, &B);
  for (o = 0; o < 3; o++) {  /* conj(A) */
    for (i = 0; i < 3; i++) A.q[o][i] = -A.q[o][i];
  }
  jmul(&A, &B, &C);
  for (o = 0; o < 3; o++) {
    for (i = 0; i < 3; i++) A.q[o][i] = -A.q[o][i];
  }
  if (C.q[0][3] < 0) {  /* the inner slerp the short way round */
    for (o = 0; o < 3; o++)
      for (i = 0; i < 4; i++) C.q[o][i] = -C.q[o][i];
  }
  norm2(C.q, y);
  log_factor(y[0], f);
  chain(y, f, K);
  scale(K, C.q, L);
  scale(g, L, phi);
  norm2(phi, y);
  series(y[0], 1.0, r_sin, 20, f);
  chain(y, f, S);
  series(y[0], 1.0, r_cos, 20, f);
  chain(y, f, Cz);
  scale(S, phi, E.q);
  for (o = 0; o < 3; o++) E.q[o][3] = Cz[o];
  jmul(&A, &E, &R);
  if (q != NULL) memcpy(q, R.q[0], sizeof R.q[0]);
  for (o = 1; o <= 2; o++) {
    double *out = o == 1 ? w : a, d[4];
    const double unit = o == 1 ? dt : dt * dt;
    if (out == NULL) continue;
    spl__qmul_conj(R.q[0], R.q[o], d);
    for (i = 0; i < 3; i++) out[i] = 2 * d[i] / unit;
  }
}
