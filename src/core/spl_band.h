/*
** spl_band.h -- layer 1: banded weighted least squares by square-root-free
** Givens rotations, and the band of the inverse of its normal matrix
** (docs/math.md, "Smoothing splines"). The smoothing spline's coefficients are such a
** problem. Not installed.
**
** The factor is kept as R = D^(1/2) U, U unit upper triangular: row k
** holds its weight d_k (0 until the row exists) and U[k][k+1..k+3] (the
** band), U[k][p..N-1] (the nb <= 3 dense border columns, p = N - nb:
** columns that every row may touch, such as the wrap of a cyclic problem
** or a null space given explicitly); a band entry whose column is >= p
** lives in the border. The right-hand sides (d per row) are rotated
** along, so that U c = rhs is the least-squares solution once every row
** is in.
*/
#ifndef SPL_BAND_H
#define SPL_BAND_H

#include "spl_fp.h"

#include <stddef.h>

typedef struct spl__lsq {
  size_t N;        /* columns */
  size_t nb;       /* border columns, 0 to 3 */
  size_t p;        /* the first border column, N - nb */
  size_t d;        /* right-hand sides */
  double *band;    /* 4 N doubles: d_k, then U[k][k+1..k+3] */
  double *bor;     /* nb N doubles (unused when nb = 0) */
  double *rhs;     /* d N doubles; the solution after spl__lsq_solve */
} spl__lsq;

/* An empty problem: no row of the factor exists. */
void spl__lsq_clear (spl__lsq *A);

/* Rotate one row of weight delta >= 0 into the factor (the row of the
** unweighted problem is sqrt(delta) times it): band values w[0..3] for
** columns q..q+3 (those >= p must be 0: give them in b), border values
** b[0..nb-1] for columns p..N-1, right-hand sides r[0..d-1]. w, b and r
** are used as scratch. Rotations are row-wise backward stable in any
** order of the rows (Gentleman 1973), which keeps rows of widely
** different weights accurate; rows cost O(1) rotations when they come in
** the order of their first column. */
void spl__lsq_add (spl__lsq *A, size_t q, double delta, double w[4],
                   double b[3], double *r);

/* The first column whose row does not exist or has a weight that is not
** a positive finite number (the problem is rank-deficient there), or N. */
size_t spl__lsq_rank (const spl__lsq *A);

/* Back substitution: rhs becomes the solution c of U c = rhs. */
void spl__lsq_solve (spl__lsq *A);

/* The entries of S = (R^T R)^{-1} = (U^T D U)^{-1} on the pattern of U
** (the band and the border), in place of the factor: the recurrence of
** Hutchinson and de Hoog (1985), read from the last row up. */
void spl__lsq_inverse (spl__lsq *A);

/* x^T S x over the k entries x[i] at columns col[i] (within 3 columns of
** each other, or in the border), after spl__lsq_inverse; the sum of the
** absolute values of its terms into *mag (a bound on its rounding). */
double spl__lsq_quad (const spl__lsq *A, const size_t *col, const double *x,
                      size_t k, double *mag);

#endif
