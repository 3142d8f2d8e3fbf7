/*
** spl_poly.h -- layer 1: polynomials in the monomial basis c[0] + c[1] x +
** ... + c[deg] x^deg. Not installed.
*/
#ifndef SPL_POLY_H
#define SPL_POLY_H

#include "spl_fp.h"

/* c at x by Horner's rule. */
double spl__poly_at (const double *c, int deg, double x);

/* The real roots of c in [lo, hi], deg <= 5, ascending, into roots[]
** (room for deg); returns how many. */
int spl__poly_roots (const double *c, int deg, double lo, double hi,
                     double *roots);

#endif
