/*
** spl_pool.h -- layer 1: observations at repeated knots pooled into one
** per distinct knot, with the summed weight and the weighted mean
** (docs/math.md, "Repeated knots"). Not installed.
**
** A run is the knots T_i within tol of its first knot (knots
** nondecreasing); its knot is that first one.
*/
#ifndef SPL_POOL_H
#define SPL_POOL_H

#include "spl_fp.h"  /* no contracted multiply-adds (see there) */

#include <stddef.h>

/* The number of runs in T[0..n-1]. */
size_t spl__pool_count (const double *T, size_t n, double tol);

/* Run j of the n observations (points P, n x d, weights w or NULL: 1):
** its knot Tp[j], weight Wp[j] = sum w_i, point Pp[j] = sum w_i P_i / W_j
** (the plain mean when W_j is 0) and its first observation start[j];
** start[m] = n for the m runs. start holds counts as doubles (exact below
** 2^53). */
void spl__pool (const double *T, const double *P, const double *w, size_t n,
                size_t d, double tol, double *Tp, double *Pp, double *Wp,
                double *start);

#endif
