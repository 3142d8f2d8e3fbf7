/*
** spl_pool.c -- pooling observations at repeated knots (spl_pool.h): the
** smoothing objective summed over every observation is that of the
** distinct knots with summed weights and weighted means, plus a constant.
*/
#include "spl_fp.h"  /* no contracted multiply-adds, whatever the build */

#include <string.h>

#include "spl_pool.h"


/* The end of the run that starts at observation i. */
static size_t run_end (const double *T, size_t n, size_t i, double tol) {
  size_t e = i + 1;
  while (e < n && !(T[e] - T[i] > tol)) e++;
  return e;
}


size_t spl__pool_count (const double *T, size_t n, double tol) {
  size_t i = 0, m = 0;
  while (i < n) {
    i = run_end(T, n, i, tol);
    m++;
  }
  return m;
}


void spl__pool (const double *T, const double *P, const double *w, size_t n,
                size_t d, double tol, double *Tp, double *Pp, double *Wp,
                double *start) {
  size_t i = 0, j = 0, k, c;
  while (i < n) {
    const size_t e = run_end(T, n, i, tol);
    double W = 0.0, *mean = Pp + j * d;
    memset(mean, 0, d * sizeof(double));
    for (k = i; k < e; k++) W += w ? w[k] : 1.0;
    for (k = i; k < e; k++) {
      /* no weight at all: the plain mean, a knot only */
      const double f = W > 0.0 ? (w ? w[k] : 1.0) : 1.0;
      for (c = 0; c < d; c++) mean[c] += f * P[k * d + c];
    }
    for (c = 0; c < d; c++) mean[c] /= W > 0.0 ? W : (double)(e - i);
    Tp[j] = T[i];
    Wp[j] = W;
    start[j] = (double)i;
    j++;
    i = e;
  }
  start[j] = (double)n;
}
