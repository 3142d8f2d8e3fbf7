/*
** spl_segment.c -- a segment's coefficients, from its two points, its two
** tangents and its length (spl_segment.h for the u-form).
*/
#include <math.h>

#include "spl_segment.h"


void spl__ucoeffs (const spl_spline *s, size_t k, double *C, spl__span *g) {
  const size_t d = s->d;
  const double *P = SPL__POINTS(s) + k * d;
  const double *v0 = SPL__TOUT(s) + k * d, *v1 = SPL__TIN(s) + (k + 1) * d;
  const double h = SPL__KNOTS(s)[k + 1] - SPL__KNOTS(s)[k];
  size_t j;
  for (j = 0; j < d; j++)
    spl__ucoeffs1(P[j], P[d + j], v0[j], v1[j], h, C + j, d);
  if (g != NULL) spl__span_of(s, k, g);
}


int spl__segment_bounded (const spl_spline *s, size_t k) {
  const size_t d = s->d;
  const double *P = SPL__POINTS(s) + k * d;
  const double *v0 = SPL__TOUT(s) + k * d, *v1 = SPL__TIN(s) + (k + 1) * d;
  const double h = SPL__KNOTS(s)[k + 1] - SPL__KNOTS(s)[k];
  size_t j;
  for (j = 0; j < d; j++) {
    double C[4];
    int r;
    spl__ucoeffs1(P[j], P[d + j], v0[j], v1[j], h, C, 1);
    for (r = 0; r < 4; r++)
      if (!(fabs(C[r]) <= SPL__MAX_COORD)) return 0;
  }
  return 1;
}


void spl__segment_coeffs (const spl_spline *s, size_t k, double *B) {
  const size_t d = s->d;
  spl__span g;
  size_t j;
  spl__ucoeffs(s, k, B, &g);
  for (j = 0; j < d; j++) {  /* B_k = C_k / h^(k-1) */
    B[2 * d + j] = B[2 * d + j] / g.h / g.h;
    B[3 * d + j] = B[3 * d + j] / g.h / g.h / g.h;
    B[d + j] = SPL__TOUT(s)[k * d + j];
  }
}


spl_code spl_coeffs (const spl_spline *s, size_t k, double *B) {
  if (s == NULL || B == NULL || !s->solved || k + 1 >= s->n) return SPL_EARG;
  spl__segment_coeffs(s, k, B);
  return SPL_OK;
}
