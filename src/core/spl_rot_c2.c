/*
** spl_rot_c2.c -- the c2 rotation spline, SciPy 1.10's RotationSpline
** construction (docs/math.md, "The c2 rotation spline"). Segment k is
** Q_k exp(r(tau)), r cubic with r(0) = 0, r(dt_k) = r_k the rotation
** vector of Q_k^-1 Q_{k+1}, r'(0) = w_k and r'(dt_k) = A(r_k) w_{k+1}.
** Continuity of the angular acceleration at key i is
**
**   2/dt_p Ainv(r_p) w_{i-1} + 4 (1/dt_p + 1/dt_s) w_i + 2/dt_s A(r_s) w_{i+1}
**     = 6 (r_p / dt_p^2 + r_s / dt_s^2) - nl(r_p, A(r_p) w_i)
**
** (p = i-1, s = i the segments either side): block tridiagonal in the
** rates but for nl, which is iterated to a fixed point with the matrix
** factored once. Open: w_1 = r_1/dt_1 and w_n = r_{n-1}/dt_{n-1} as SciPy
** sets them; periodic: every key's rate, the blocks wrapping round.
*/
#include <float.h>
#include <math.h>
#include <string.h>

#include "spl_quat.h"
#include "spl_rot.h"
#include "spl_status.h"

#define MAX_ITERATIONS 100

/* ------------------------------------------------------------------------
** 3x3 blocks, row-major
** ---------------------------------------------------------------------- */

static void mv (const double *A, const double *v, double *out) {
  int i;
  for (i = 0; i < 3; i++)
    out[i] = A[3 * i] * v[0] + A[3 * i + 1] * v[1] + A[3 * i + 2] * v[2];
}

/* out -= A v */
static void mv_sub (const double *A, const double *v, double *out) {
  double t[3];
  int i;
  mv(A, v, t);
  for (i = 0; i < 3; i++) out[i] -= t[i];
}

static void mm (const double *A, const double *B, double *out) {
  int i, j;
  for (i = 0; i < 3; i++)
    for (j = 0; j < 3; j++)
      out[3 * i + j] = A[3 * i] * B[j] + A[3 * i + 1] * B[3 + j]
                     + A[3 * i + 2] * B[6 + j];
}

/* out -= A B */
static void mm_sub (const double *A, const double *B, double *out) {
  double t[9];
  int i;
  mm(A, B, t);
  for (i = 0; i < 9; i++) out[i] -= t[i];
}

/* The inverse by cofactors; 0 when the determinant is below rounding of
** the rows' norms (or not finite). */
static int inverse (const double *A, double *out) {
  const double c0 = A[4] * A[8] - A[5] * A[7];
  const double c1 = A[5] * A[6] - A[3] * A[8];
  const double c2 = A[3] * A[7] - A[4] * A[6];
  const double det = A[0] * c0 + A[1] * c1 + A[2] * c2;
  double scale = 1;
  int i;
  for (i = 0; i < 3; i++)
    scale *= fabs(A[3 * i]) + fabs(A[3 * i + 1]) + fabs(A[3 * i + 2]);
  if (!(fabs(det) > 8 * DBL_EPSILON * scale) || !isfinite(det)) return 0;
  out[0] = c0 / det;
  out[1] = (A[2] * A[7] - A[1] * A[8]) / det;
  out[2] = (A[1] * A[5] - A[2] * A[4]) / det;
  out[3] = c1 / det;
  out[4] = (A[0] * A[8] - A[2] * A[6]) / det;
  out[5] = (A[2] * A[3] - A[0] * A[5]) / det;
  out[6] = c2 / det;
  out[7] = (A[1] * A[6] - A[0] * A[7]) / det;
  out[8] = (A[0] * A[4] - A[1] * A[3]) / det;
  return 1;
}

/* s (I + a [r]x + b [r]x^2), [r]x^2 = r r^T - |r|^2 I */
static void rotvec_matrix (const double *r, double a, double b, double s,
                           double *out) {
  const double r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
  int i, j;
  for (i = 0; i < 3; i++)
    for (j = 0; j < 3; j++)
      out[3 * i + j] = s * (b * r[i] * r[j] + (i == j ? 1 - b * r2 : 0));
  out[1] -= s * a * r[2]; out[2] += s * a * r[1];
  out[3] += s * a * r[2]; out[5] -= s * a * r[0];
  out[6] -= s * a * r[1]; out[7] += s * a * r[0];
}

/* ------------------------------------------------------------------------
** The fit
** ---------------------------------------------------------------------- */

/* The scratch: per segment dt, r, its coefficients and A(r); per row of
** the system the factor (Dinv, U, C, F, G), rhs0 and b, x; the rates. */
typedef struct work {
  size_t n, m, N;     /* keys, segments, rows */
  int periodic;
  double *dt, *r, *k, *A;
  double *Dinv, *U, *C, *F, *G, *rhs0, *b, *x, *w;
} work;

#define PER_SEGMENT (1 + 3 + 4 + 9)
#define PER_ROW (5 * 9 + 3 * 3)

size_t spl__rot_c2_scratch (size_t n) {
  const size_t per = PER_SEGMENT + PER_ROW + 3;
  return n > (size_t)-1 / per / sizeof(double) ? 0 : per * n;
}

static void lay_out (work *W, double *mem) {
  const size_t m = W->m, N = W->N;
  W->dt = mem;         W->r = W->dt + m;      W->k = W->r + 3 * m;
  W->A = W->k + 4 * m; W->Dinv = W->A + 9 * m;
  W->U = W->Dinv + 9 * N; W->C = W->U + 9 * N; W->F = W->C + 9 * N;
  W->G = W->F + 9 * N; W->rhs0 = W->G + 9 * N; W->b = W->rhs0 + 3 * N;
  W->x = W->b + 3 * N; W->w = W->x + 3 * N;
}

/* Row j's key, and the segments before (p) and after (s) it. */
static size_t key_of (const work *W, size_t j, size_t *p, size_t *s) {
  const size_t i = W->periodic ? j : j + 1;
  *p = (i + W->m - 1) % W->m;
  *s = i % W->m;
  return i;
}

/* Row j's blocks: L (of w_{i-1}) and U (of w_{i+1}); D is d I. */
static double blocks (const work *W, size_t j, double *L, double *U) {
  size_t p, s;
  spl__rvk c;
  key_of(W, j, &p, &s);
  memcpy(&c, W->k + 4 * p, sizeof c);
  if (L != NULL) rotvec_matrix(W->r + 3 * p, -c.k1, c.k2, 2 / W->dt[p], L);
  if (U != NULL) {
    int e;
    for (e = 0; e < 9; e++) U[e] = 2 / W->dt[s] * W->A[9 * s + e];
  }
  return 4 * (1 / W->dt[p] + 1 / W->dt[s]);
}

static void add (double *out, const double *A) {
  int e;
  for (e = 0; e < 9; e++) out[e] += A[e];
}

/* Block elimination of the (cyclic) block tridiagonal matrix, row N-1
** and column N-1 kept as a border (the wrap's fill), once for all
** iterations: row i keeps Dinv_i, U_i, C_i (its border block), F_i (the
** multiple of row i-1 taken from it) and G_i (of row i from the last). */
static spl_code factor (work *W, spl_status *st) {
  const size_t N = W->N;
  double L[9], U[9], R[9], Dl[9], T[9];
  size_t i;
  int e;
  memset(W->C, 0, 9 * N * sizeof(double));
  for (i = 0; i < N; i++) {
    const double d = blocks(W, i, NULL, W->U + 9 * i);
    for (e = 0; e < 9; e++) W->Dinv[9 * i + e] = e % 4 == 0 ? d : 0;
  }
  memcpy(Dl, W->Dinv + 9 * (N - 1), sizeof Dl);
  if (N == 1) {
    if (W->periodic) { blocks(W, 0, L, U); add(Dl, L); add(Dl, U); }
  } else {
    memset(R, 0, sizeof R);
    if (W->periodic) {
      blocks(W, 0, L, NULL);
      add(W->C, L);
      memcpy(R, W->U + 9 * (N - 1), sizeof R);
    }
    add(W->C + 9 * (N - 2), W->U + 9 * (N - 2));
    memset(W->U + 9 * (N - 2), 0, 9 * sizeof(double));
    if (N == 2) { blocks(W, 1, L, NULL); add(R, L); }
    for (i = 0; i + 1 < N; i++) {
      double *Di = W->Dinv + 9 * i;
      memcpy(T, Di, sizeof T);
      if (!inverse(T, Di)) break;
      if (i + 2 < N) {
        double *F = W->F + 9 * (i + 1);
        blocks(W, i + 1, L, NULL);
        mm(L, Di, F);
        mm_sub(F, W->U + 9 * i, W->Dinv + 9 * (i + 1));
        mm_sub(F, W->C + 9 * i, W->C + 9 * (i + 1));
      }
      mm(R, Di, W->G + 9 * i);
      mm_sub(W->G + 9 * i, W->C + 9 * i, Dl);
      if (i + 2 < N) {
        memset(R, 0, sizeof R);
        if (i + 3 == N) blocks(W, N - 1, R, NULL);  /* R_init(N-2) */
        mm_sub(W->G + 9 * i, W->U + 9 * i, R);
      }
    }
    if (i + 1 < N)
      return spl__fail(st, SPL_ESINGULAR,
                       spl__at(SPL_FIELD_ROTATIONS, SPL_ITEM_POINT, i), NULL,
                       "the c2 rates' system is singular at key %zu",
                       i + 1);
  }
  if (!inverse(Dl, W->Dinv + 9 * (N - 1)))
    return spl__fail(st, SPL_ESINGULAR,
                     spl__at(SPL_FIELD_ROTATIONS, SPL_ITEM_POINT, N - 1),
                     NULL, "the c2 rates' system is singular at key %zu", N);
  return SPL_OK;
}

/* x = M^-1 b through the factor (b is overwritten). */
static void solve (work *W) {
  const size_t N = W->N;
  double *b = W->b, *x = W->x, t[3];
  size_t i;
  for (i = 0; i + 1 < N; i++) {
    if (i + 2 < N) mv_sub(W->F + 9 * (i + 1), b + 3 * i, b + 3 * (i + 1));
    mv_sub(W->G + 9 * i, b + 3 * i, b + 3 * (N - 1));
  }
  mv(W->Dinv + 9 * (N - 1), b + 3 * (N - 1), x + 3 * (N - 1));
  for (i = N - 1; i-- > 0;) {
    memcpy(t, b + 3 * i, sizeof t);
    mv_sub(W->U + 9 * i, x + 3 * (i + 1), t);
    mv_sub(W->C + 9 * i, x + 3 * (N - 1), t);
    mv(W->Dinv + 9 * i, t, x + 3 * i);
  }
}

/* nl(r, rd) = (r.rd) (n1 (r x rd) + n2 r x (r x rd)) + k2 rd x (r x rd) */
static void nonlinear (const double *r, const spl__rvk *c, const double *rd,
                       double *out) {
  const double dp = r[0] * rd[0] + r[1] * rd[1] + r[2] * rd[2];
  double cp[3], ccp[3], dccp[3];
  int e;
  spl__cross(r, rd, cp);
  spl__cross(r, cp, ccp);
  spl__cross(rd, cp, dccp);
  for (e = 0; e < 3; e++)
    out[e] = dp * (c->n1 * cp[e] + c->n2 * ccp[e]) + c->k2 * dccp[e];
}

static void segments (work *W, const double *T, const double *Q) {
  size_t s;
  for (s = 0; s < W->m; s++) {
    double d[4], th, *r = W->r + 3 * s;
    spl__rvk c;
    W->dt[s] = T[s + 1] - T[s];
    spl__qmul_conj(Q + 4 * s, Q + 4 * s + 4, d);
    spl__q_to_rotvec(d, r);
    th = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    spl__rotvec_coeffs(th, &c);
    memcpy(W->k + 4 * s, &c, sizeof c);
    rotvec_matrix(r, 0.5, spl__rotvec_back(th), 1, W->A + 9 * s);
  }
}

/* The right-hand sides without nl, the known end rates moved over; the
** first guess of every rate r_p / dt_p (SciPy's). */
static void right_sides (work *W) {
  const size_t N = W->N, m = W->m;
  double L[9], U[9];
  size_t j, p, s, i, e;
  for (j = 0; j < N; j++) {
    i = key_of(W, j, &p, &s);
    for (e = 0; e < 3; e++) {
      W->rhs0[3 * j + e] = 6 * (W->r[3 * p + e] / (W->dt[p] * W->dt[p])
                                + W->r[3 * s + e] / (W->dt[s] * W->dt[s]));
      W->w[3 * i + e] = W->r[3 * p + e] / W->dt[p];
    }
  }
  for (e = 0; e < 3; e++) {
    W->w[e] = W->r[e] / W->dt[0];
    W->w[3 * m + e] = W->r[3 * (m - 1) + e] / W->dt[m - 1];
  }
  if (W->periodic) return;
  blocks(W, 0, L, NULL);
  mv_sub(L, W->w, W->rhs0);
  blocks(W, N - 1, NULL, U);
  mv_sub(U, W->w + 3 * m, W->rhs0 + 3 * (N - 1));
}

/* One fixed-point step: b from the current rates, the solve, the rates
** replaced; the largest change relative to 1 + |w|. */
static double iterate (work *W) {
  double change = 0;
  size_t j, p, s, i;
  int e;
  for (j = 0; j < W->N; j++) {
    double rd[3], nl[3];
    spl__rvk c;
    i = key_of(W, j, &p, &s);
    memcpy(&c, W->k + 4 * p, sizeof c);
    mv(W->A + 9 * p, W->w + 3 * i, rd);
    nonlinear(W->r + 3 * p, &c, rd, nl);
    for (e = 0; e < 3; e++) W->b[3 * j + e] = W->rhs0[3 * j + e] - nl[e];
  }
  solve(W);
  for (j = 0; j < W->N; j++) {
    i = key_of(W, j, &p, &s);
    for (e = 0; e < 3; e++) {
      const double x = W->x[3 * j + e];
      const double d = fabs(x - W->w[3 * i + e]) / (1 + fabs(x));
      change = d > change || d != d ? d : change;
      W->w[3 * i + e] = x;
    }
  }
  if (W->periodic) memcpy(W->w + 3 * W->m, W->w, 3 * sizeof(double));
  return change;
}

static void coefficients (const work *W, double *coef) {
  size_t s;
  int e;
  for (s = 0; s < W->m; s++) {
    const double dt = W->dt[s], *r = W->r + 3 * s, *w0 = W->w + 3 * s;
    double rd[3], *c = coef + 9 * s;
    mv(W->A + 9 * s, W->w + 3 * (s + 1), rd);
    for (e = 0; e < 3; e++) {
      c[e] = w0[e];
      c[3 + e] = (3 * r[e] - 2 * dt * w0[e] - dt * rd[e]) / (dt * dt);
      c[6 + e] = (-2 * r[e] + dt * w0[e] + dt * rd[e]) / (dt * dt * dt);
    }
  }
}

/* Iterate until the update changes the rates no more: it is zero, or it
** has stopped shrinking at the level of rounding. */
static spl_code converge (work *W, size_t *iters, spl_status *st) {
  double change = 0, last = HUGE_VAL;
  size_t it;
  for (it = 1; it <= MAX_ITERATIONS; it++) {
    change = iterate(W);
    if (!isfinite(change))
      return spl__fail(st, SPL_ENONFINITE,
                       spl__at(SPL_FIELD_TIMES, SPL_ITEM_NONE, 0), NULL,
                       "the c2 angular rates overflow (keys too close in "
                       "time for their turns)");
    if (change == 0 || (change >= last && change < 1e-12)) break;
    last = change;
  }
  *iters = it > MAX_ITERATIONS ? MAX_ITERATIONS : it;
  if (it > MAX_ITERATIONS && change > 1e-9)
    return spl__fail(st, SPL_ESINGULAR,
                     spl__at_value(SPL_FIELD_ROTATIONS, SPL_ITEM_NONE, 0,
                                   SPL_NO_COORD, change),
                     NULL, "the c2 angular rates do not converge (change "
                     "%g after %d iterations): keys turn too far between "
                     "them", change, MAX_ITERATIONS);
  return SPL_OK;
}


spl_code spl__rot_c2_fit (const double *T, const double *Q, size_t n,
                          int periodic, double *coef, double *work_mem,
                          size_t *iters, spl_status *st) {
  work W;
  spl_code rc;
  W.n = n;
  W.m = n - 1;
  W.periodic = periodic;
  W.N = periodic ? n - 1 : n - 2;
  lay_out(&W, work_mem);
  segments(&W, T, Q);
  *iters = 0;
  if (W.N == 0) {
    int e;
    for (e = 0; e < 3; e++) W.w[e] = W.w[3 + e] = W.r[e] / W.dt[0];
  } else {
    right_sides(&W);
    rc = factor(&W, st);
    if (rc == SPL_OK) rc = converge(&W, iters, st);
    if (rc != SPL_OK) return rc;
  }
  coefficients(&W, coef);
  return SPL_OK;
}


void spl__rot_c2_eval (const double *Qk, const double *c, double tau,
                       double *q, double *w, double *a) {
  double r[3], rd[3], rdd[3];
  int e;
  for (e = 0; e < 3; e++)
    r[e] = tau * (c[e] + tau * (c[3 + e] + tau * c[6 + e]));
  if (q != NULL) {
    double x[4];
    spl__q_from_rotvec(r, x);
    spl__qmul(Qk, x, q);
  }
  if (w == NULL && a == NULL) return;
  for (e = 0; e < 3; e++) {
    rd[e] = c[e] + tau * (2 * c[3 + e] + 3 * tau * c[6 + e]);
    rdd[e] = 2 * c[3 + e] + 6 * tau * c[6 + e];
  }
  spl__rotvec_rate(r, rd, rdd, w, a);
}
