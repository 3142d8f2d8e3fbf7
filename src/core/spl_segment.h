/*
** spl_segment.h -- layer 3: one segment's cubic, from the block's points,
** tangents and knots. Not installed.
**
** A segment is evaluated in its normalised parameter u = tau / h in [0, 1]:
**     P(u) = C_1 + u (C_2 + u (C_3 + u C_4)),   C_k = B_k h^(k-1),
** so C_1 = P_k, C_2 = h P'_k, C_3 = 3 dP - 2 h P'_k - h P'_{k+1},
** C_4 = h P'_k + h P'_{k+1} - 2 dP (docs/math.md, "One segment", times
** powers of h), with the leaving tangent of P_k and the arriving tangent of
** P_{k+1}. Every C_k is a difference of points, so it stays finite whatever
** the scale, where B_4 ~ dP / h^3 overflows for h = 1e-300. Derivatives
** with respect to t are those in u divided by h once per order.
*/
#ifndef SPL_SEGMENT_H
#define SPL_SEGMENT_H

#include <stddef.h>

#include "spl_block.h"

/* Where segment k lies: its start T_k, its length h and 1/h (0 when 1/h
** overflows: then divide instead). */
typedef struct spl__span {
  double lo, h, ih;
} spl__span;

/* Segment k's span. */
static inline void spl__span_of (const spl_spline *s, size_t k,
                                 spl__span *g) {
  g->lo = SPL__KNOTS(s)[k];
  g->h = SPL__KNOTS(s)[k + 1] - g->lo;
  g->ih = 1.0 / g->h;
  if (!(g->ih <= DBL_MAX)) g->ih = 0.0;  /* a subnormal h: divide instead */
}

/* Segment k's u-form coefficients C_1[d] C_2[d] C_3[d] C_4[d] into C, and
** (if g is not NULL) its span. */
void spl__ucoeffs (const spl_spline *s, size_t k, double *C, spl__span *g);

/* One coordinate's four u-form coefficients, C[0], C[stride], ...
** (inline: evaluation computes them per call, for one segment) */
static inline void spl__ucoeffs1 (double p0, double p1, double v0, double v1,
                                  double h, double *C, size_t stride) {
  const double dP = p1 - p0, a = h * v0, b = h * v1;
  C[0] = p0;
  C[stride] = a;
  C[2 * stride] = 3.0 * dP - 2.0 * a - b;
  C[3 * stride] = a + b - 2.0 * dP;
}

/* 1 if segment k's u-form coefficients are all within SPL__MAX_COORD: then
** its values stay finite over the segment. */
int spl__segment_bounded (const spl_spline *s, size_t k);

/* Segment k's coefficients B_1[d] B_2[d] B_3[d] B_4[d] in tau = t - T_k. */
void spl__segment_coeffs (const spl_spline *s, size_t k, double *B);

/* u in [0, 1] of an offset tau into the span. */
static inline double spl__u_of (const spl__span *g, double tau) {
  return g->ih != 0.0 ? tau * g->ih : tau / g->h;
}

/* The kernel every evaluation of the u-form goes through: the order-th
** derivative with respect to u (order 0..3) at u of the cubic whose
** coefficients are c[0], c[stride], c[2 stride], c[3 stride]. */
static inline double spl__ucubic (const double *c, size_t stride, int order,
                                  double u) {
  const double c1 = c[0], c2 = c[stride], c3 = c[2 * stride];
  const double c4 = c[3 * stride];
  switch (order) {
    case 0: return c1 + u * (c2 + u * (c3 + u * c4));
    case 1: return c2 + u * (2.0 * c3 + u * 3.0 * c4);
    case 2: return 2.0 * c3 + 6.0 * u * c4;
    default: return 6.0 * c4;
  }
}

/* The evaluators' paths off the straight one stay out of line, so that it
** saves no registers for them (spl_eval.c, spl_keys_eval.c). */
#if defined(__GNUC__)
#define OFF_PATH __attribute__((noinline))
#define ON_PATH __attribute__((always_inline)) inline
#else
#define OFF_PATH
#define ON_PATH inline
#endif

/* The order-th derivative with respect to t: spl__ucubic divided by h once
** per order, as every evaluator does (so every path gives the same bits). */
static inline double spl__tcubic (const double *c, size_t stride, int order,
                                  double u, double h) {
  double v = spl__ucubic(c, stride, order, u);
  int r;
  for (r = 0; r < order; r++) v /= h;
  return v;
}

/* Coordinates j0..j1-1 of the order-th derivative (0..3) of segment k at
** tau = t - T_k into out[0..j1-j0-1]: each coordinate's coefficients, then
** spl__tcubic. */
static ON_PATH void spl__segment_deriv (const spl_spline *s, size_t k,
                                        double tau, int order, size_t j0,
                                        size_t j1, double *out) {
  const size_t d = s->d;
  const double *P = SPL__POINTS(s) + k * d;
  const double *v0 = SPL__TOUT(s) + k * d, *v1 = SPL__TIN(s) + (k + 1) * d;
  spl__span g;
  double u;
  size_t j;
  spl__span_of(s, k, &g);
  u = spl__u_of(&g, tau);
  for (j = j0; j < j1; j++) {
    double C[4];
    spl__ucoeffs1(P[j], P[d + j], v0[j], v1[j], g.h, C, 1);
    out[j - j0] = spl__tcubic(C, 1, order, u, g.h);
  }
}

#endif
