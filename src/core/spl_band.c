/*
** spl_band.c -- banded weighted least squares: rows rotated into a unit
** upper triangular band factor with weights (and a dense border of up to
** 3 columns) by square-root-free Givens rotations (Gentleman 1973), back
** substitution, and the band of (U^T D U)^{-1} by the recurrence of
** Hutchinson and de Hoog.
**
** One rotation of a row (weight delta, entries x) into row k of the
** factor (weight d, entries u, u_k = 1) that annihilates x_k:
**     d' = d + delta x_k^2,   c = d / d',   s = delta x_k / d',
**     u_j' = c u_j + s x_j,   x_j' = x_j - x_k u_j,   delta' = c delta.
** One division and no square root; the next pivot x_{k+1}' does not wait
** for the division, which is what bounds a chain of rotations.
** A row of the factor whose weight is 0 does not exist yet: a rotated row
** that reaches such a column becomes that row.
*/
#include <math.h>
#include <string.h>

#include "spl_band.h"


void spl__lsq_clear (spl__lsq *A) {
  size_t k;
  for (k = 0; k < A->N; k++) A->band[4 * k] = 0.0;
}


/* x_j' = x_j - xk u_j, u_j' = c u_j + s x_j for j < m. */
static void rotate (double *u, double *x, size_t m, double xk, double c,
                    double s) {
  size_t j;
  for (j = 0; j < m; j++) {
    const double t = x[j];
    x[j] = t - xk * u[j];
    u[j] = c * u[j] + s * t;
  }
}

/* The same for the three band entries after the pivot, unrolled. */
static void rotate3 (double *u, double *x, double xk, double c, double s) {
  const double t0 = x[0], t1 = x[1], t2 = x[2];
  x[0] = t0 - xk * u[0];
  x[1] = t1 - xk * u[1];
  x[2] = t2 - xk * u[2];
  u[0] = c * u[0] + s * t0;
  u[1] = c * u[1] + s * t1;
  u[2] = c * u[2] + s * t2;
}


/* A new row of the factor from the row (delta, x_k = xk, x[0..m-1] after
** it): weight delta xk^2, entries x / xk. */
static void scale (double *u, const double *x, size_t m, double inv) {
  size_t j;
  for (j = 0; j < m; j++) u[j] = x[j] * inv;
}


void spl__lsq_add (spl__lsq *A, size_t q, double delta, double w[4],
                   double b[3], double *r) {
  const size_t N = A->N, p = A->p, d = A->d, nb = A->nb;
  while (q < p) {
    double *U = A->band + 4 * q;
    const double xk = w[0];
    if (xk == 0.0 && w[1] == 0.0 && w[2] == 0.0 && w[3] == 0.0) {
      q = p;  /* only border entries are left */
      break;
    }
    if (xk != 0.0) {
      const double dk = U[0], dn = dk + delta * xk * xk;
      U[0] = dn;
      if (dk == 0.0) {  /* a new row of the factor */
        const double inv = 1.0 / xk;
        U[1] = w[1] * inv;
        U[2] = w[2] * inv;
        U[3] = w[3] * inv;
        scale(A->bor + nb * q, b, nb, inv);
        if (d == 1) A->rhs[q] = r[0] * inv;
        else scale(A->rhs + d * q, r, d, inv);
        return;
      }
      else {
        const double inv = 1.0 / dn, c = dk * inv, s = delta * xk * inv;
        rotate3(U + 1, w + 1, xk, c, s);
        rotate(A->bor + nb * q, b, nb, xk, c, s);
        if (d == 1) {
          const double t = r[0], u = A->rhs[q];
          r[0] = t - xk * u;
          A->rhs[q] = c * u + s * t;
        }
        else rotate(A->rhs + d * q, r, d, xk, c, s);
        delta *= c;
      }
    }
    w[0] = w[1];
    w[1] = w[2];
    w[2] = w[3];
    w[3] = 0.0;
    q++;
  }
  for (; q < N; q++) {  /* the border's own rows */
    const size_t k = q - p;
    double *U = A->bor + nb * q;
    const double xk = b[k], dk = A->band[4 * q];
    double dn;
    if (xk == 0.0) continue;
    dn = dk + delta * xk * xk;
    A->band[4 * q] = dn;
    if (dk == 0.0) {
      const double inv = 1.0 / xk;
      scale(U + k + 1, b + k + 1, nb - 1 - k, inv);
      scale(A->rhs + d * q, r, d, inv);
      return;
    }
    else {
      const double inv = 1.0 / dn, c = dk * inv, s = delta * xk * inv;
      rotate(U + k + 1, b + k + 1, nb - 1 - k, xk, c, s);
      rotate(A->rhs + d * q, r, d, xk, c, s);
      delta *= c;
    }
  }
}


size_t spl__lsq_rank (const spl__lsq *A) {
  size_t k;
  for (k = 0; k < A->N; k++) {
    const double dk = A->band[4 * k];
    if (!(dk > 0.0) || !isfinite(dk)) return k;
  }
  return A->N;
}


/* The off-diagonal pattern of row k of U: its columns into col[], the
** slots that hold them into at[]; returns how many (at most 6). */
static size_t pattern (const spl__lsq *A, size_t k, size_t col[6],
                       double *at[6]) {
  const size_t p = A->p;
  size_t m = 0, j;
  if (k < p) {
    for (j = k + 1; j < k + 4 && j < p; j++) {
      col[m] = j;
      at[m++] = A->band + 4 * k + (j - k);
    }
    j = p;
  }
  else
    j = k + 1;
  for (; j < A->N; j++) {
    col[m] = j;
    at[m++] = A->bor + A->nb * k + (j - p);
  }
  return m;
}


void spl__lsq_solve (spl__lsq *A) {
  const size_t d = A->d;
  size_t k = A->N, col[6], i, j, m;
  double *at[6];
  while (k-- > 0) {
    double *x = A->rhs + d * k;
    m = pattern(A, k, col, at);
    for (j = 0; j < d; j++) {
      double v = x[j];
      for (i = 0; i < m; i++) v -= *at[i] * A->rhs[d * col[i] + j];
      x[j] = v;
    }
  }
}


/* S[u][v] (symmetric) after spl__lsq_inverse. */
static double at (const spl__lsq *A, size_t u, size_t v) {
  if (u > v) { const size_t t = u; u = v; v = t; }
  if (u == v) return A->band[4 * u];
  if (v >= A->p) return A->bor[A->nb * u + (v - A->p)];
  return A->band[4 * u + (v - u)];
}


void spl__lsq_inverse (spl__lsq *A) {
  const size_t p = A->p, nb = A->nb;
  size_t k = A->N, col[6], i, j, m;
  double *slot[6], uk[6], sk[6];
  while (k-- > 0) {
    double v = 1.0 / A->band[4 * k];
    if (k + 3 < p) {  /* the common row: three band columns, the border */
      double *Uk = A->band + 4 * k, *Bk = A->bor + nb * k;
      const double *S1 = Uk + 4, *S2 = Uk + 8, *S3 = Uk + 12;
      const double *B1 = Bk + nb, *B2 = Bk + 2 * nb, *B3 = Bk + 3 * nb;
      const double u1 = Uk[1], u2 = Uk[2], u3 = Uk[3];
      double ub[3], s1, s2, s3, sb[3];
      for (i = 0; i < nb; i++) ub[i] = Bk[i];
      /* S[k][j] = -sum_i U[k][i] S[i][j], i and j over k+1..k+3, border */
      s1 = u1 * S1[0] + u2 * S1[1] + u3 * S1[2];
      s2 = u1 * S1[1] + u2 * S2[0] + u3 * S2[1];
      s3 = u1 * S1[2] + u2 * S2[1] + u3 * S3[0];
      for (i = 0; i < nb; i++) {
        s1 += ub[i] * B1[i];
        s2 += ub[i] * B2[i];
        s3 += ub[i] * B3[i];
      }
      for (j = 0; j < nb; j++) {
        double t = u1 * B1[j] + u2 * B2[j] + u3 * B3[j];
        for (i = 0; i < nb; i++) {
          const size_t lo = i < j ? i : j, hi = i < j ? j : i;
          t += ub[i] * (lo == hi ? A->band[4 * (p + lo)]
                                 : A->bor[nb * (p + lo) + hi]);
        }
        sb[j] = -t;
      }
      Uk[1] = -s1;
      Uk[2] = -s2;
      Uk[3] = -s3;
      v += u1 * s1 + u2 * s2 + u3 * s3;
      for (i = 0; i < nb; i++) {
        v -= ub[i] * sb[i];
        Bk[i] = sb[i];
      }
      Uk[0] = v;
      continue;
    }
    m = pattern(A, k, col, slot);
    for (i = 0; i < m; i++) uk[i] = *slot[i];
    for (j = 0; j < m; j++) {
      double t = 0.0;
      for (i = 0; i < m; i++) t += uk[i] * at(A, col[i], col[j]);
      sk[j] = -t;
    }
    for (i = 0; i < m; i++) {
      v -= uk[i] * sk[i];
      *slot[i] = sk[i];
    }
    A->band[4 * k] = v;
  }
}


double spl__lsq_quad (const spl__lsq *A, const size_t *col, const double *x,
                      size_t k, double *mag) {
  double v = 0.0, m = 0.0;
  size_t i, l;
  for (i = 0; i < k; i++) {
    double t = 0.5 * x[i] * at(A, col[i], col[i]);
    double u = fabs(t);
    for (l = i + 1; l < k; l++) {
      const double e = x[l] * at(A, col[i], col[l]);
      t += e;
      u += fabs(e);
    }
    v += 2.0 * x[i] * t;
    m += 2.0 * fabs(x[i]) * u;
  }
  *mag = m;
  return v;
}
