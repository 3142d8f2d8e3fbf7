/*
** spl_tridiag.h -- layer 1: O(m) banded solvers for the tangent systems. Each
** factorisation is done once and then applied to all d coordinate columns
** of a row-major right-hand side b[m*d].
*/
#ifndef SPL_TRIDIAG_H
#define SPL_TRIDIAG_H

#include "spl_fp.h"

#include <stddef.h>

/* LU with partial pivoting of the tridiagonal matrix with sub-diagonal
** dl[0..m-2], diagonal dg[0..m-1] and super-diagonal du[0..m-2], in place;
** du2[0..m-3] receives the fill-in and piv[0..m-2] the row interchanges
** (LAPACK's dgttrf). Returns the 0-based row of the first pivot whose size
** is below tol, or m when every pivot is sound. */
size_t spl__tri_factor (size_t m, double *dl, double *dg, double *du,
                        double *du2, unsigned char *piv, double tol);

/* Solve with the factors from spl__tri_factor, b overwritten by x. */
void spl__tri_solve (size_t m, size_t d, const double *dl, const double *dg,
                     const double *du, const double *du2,
                     const unsigned char *piv, double *b);

/* Solve the cyclic tridiagonal system, m >= 3, whose row i is
**   sub[i] x_{i-1} + dg[i] x_i + sup[i] x_{i+1} = b_i   (indices mod m),
** so sub[0] and sup[m-1] are the corners. Sherman-Morrison over the Thomas
** algorithm, which needs no pivoting because the matrix is diagonally
** dominant. sub, dg, sup are destroyed; z is scratch of m doubles. Returns
** the 0-based row of a pivot below tol, or m on success. */
size_t spl__cyclic_solve (size_t m, size_t d, double *sub, double *dg,
                          double *sup, double *z, double *b, double tol);

#endif
