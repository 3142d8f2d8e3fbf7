/*
** spl_tridiag.c -- the tridiagonal and cyclic tridiagonal solvers.
** General case: LU with partial pivoting as in LAPACK dgttrf/dgtts2 (one
** extra super-diagonal of fill-in), because a scripted end row such as
** "P'_2 = v" has a zero diagonal and plain Thomas would divide by it.
** Cyclic case: Sherman-Morrison (Press et al., Numerical Recipes, 2.7).
*/
#include <math.h>

#include "spl_tridiag.h"


size_t spl__tri_factor (size_t m, double *dl, double *dg, double *du,
                        double *du2, unsigned char *piv, double tol) {
  size_t i;
  for (i = 0; i + 2 < m; i++) du2[i] = 0.0;
  for (i = 0; i + 1 < m; i++) {
    if (fabs(dg[i]) >= fabs(dl[i])) {  /* no interchange */
      piv[i] = 0;
      if (fabs(dg[i]) <= tol) return i;
      dl[i] /= dg[i];
      dg[i + 1] -= dl[i] * du[i];
    }
    else {  /* interchange rows i and i+1 */
      const double fact = dg[i] / dl[i];
      const double temp = du[i];
      piv[i] = 1;
      dg[i] = dl[i];
      dl[i] = fact;
      if (fabs(dg[i]) <= tol) return i;
      du[i] = dg[i + 1];
      dg[i + 1] = temp - fact * dg[i + 1];
      if (i + 2 < m) {
        du2[i] = du[i + 1];
        du[i + 1] = -fact * du[i + 1];
      }
    }
  }
  if (fabs(dg[m - 1]) <= tol) return m - 1;
  return m;
}


void spl__tri_solve (size_t m, size_t d, const double *dl, const double *dg,
                     const double *du, const double *du2,
                     const unsigned char *piv, double *b) {
  size_t i, j;
  for (i = 0; i + 1 < m; i++) {  /* L y = b */
    double *bi = b + i * d, *bn = bi + d;
    if (!piv[i])
      for (j = 0; j < d; j++) bn[j] -= dl[i] * bi[j];
    else
      for (j = 0; j < d; j++) {
        const double temp = bi[j];
        bi[j] = bn[j];
        bn[j] = temp - dl[i] * bn[j];
      }
  }
  for (i = m; i-- > 0;) {  /* U x = y */
    double *bi = b + i * d;
    for (j = 0; j < d; j++) {
      double v = bi[j];
      if (i + 1 < m) v -= du[i] * bi[d + j];
      if (i + 2 < m) v -= du2[i] * bi[2 * d + j];
      bi[j] = v / dg[i];
    }
  }
}


/* Thomas factorisation of a diagonally dominant tridiagonal matrix: sup
** becomes c'_i and dg the reciprocal pivots. */
static size_t thomas_factor (size_t m, const double *sub, double *dg,
                             double *sup, double tol) {
  size_t i;
  for (i = 0; i < m; i++) {
    const double piv = dg[i] - (i > 0 ? sub[i] * sup[i - 1] : 0.0);
    if (fabs(piv) <= tol) return i;
    dg[i] = 1.0 / piv;
    sup[i] = (i + 1 < m) ? sup[i] * dg[i] : 0.0;
  }
  return m;
}


static void thomas_solve (size_t m, size_t d, const double *sub,
                          const double *rpiv, const double *cp, double *b) {
  size_t i, j;
  for (j = 0; j < d; j++) b[j] *= rpiv[0];
  for (i = 1; i < m; i++)
    for (j = 0; j < d; j++)
      b[i * d + j] = (b[i * d + j] - sub[i] * b[(i - 1) * d + j]) * rpiv[i];
  for (i = m - 1; i-- > 0;)
    for (j = 0; j < d; j++)
      b[i * d + j] -= cp[i] * b[(i + 1) * d + j];
}


size_t spl__cyclic_solve (size_t m, size_t d, double *sub, double *dg,
                          double *sup, double *z, double *b, double tol) {
  const double beta = sub[0];       /* A[0][m-1] */
  const double alpha = sup[m - 1];  /* A[m-1][0] */
  const double gamma = -dg[0];      /* keeps the modified matrix dominant */
  double vz, denom;
  size_t i, j, bad;
  /* A = A' + u v^T with u = (gamma, 0, .., alpha), v = (1, 0, .., beta/gamma) */
  dg[0] -= gamma;
  dg[m - 1] -= alpha * beta / gamma;
  if ((bad = thomas_factor(m, sub, dg, sup, tol)) < m) return bad;
  for (i = 0; i < m; i++) z[i] = 0.0;
  z[0] = gamma;
  z[m - 1] = alpha;
  thomas_solve(m, 1, sub, dg, sup, z);
  thomas_solve(m, d, sub, dg, sup, b);
  vz = z[0] + beta / gamma * z[m - 1];
  denom = 1.0 + vz;
  if (fabs(denom) <= tol) return 0;
  for (j = 0; j < d; j++) {
    const double f = (b[j] + beta / gamma * b[(m - 1) * d + j]) / denom;
    for (i = 0; i < m; i++) b[i * d + j] -= f * z[i];
  }
  return m;
}
