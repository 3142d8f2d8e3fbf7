/*
** spl_c2.h -- layer 4: the end condition rows and the tangents of the
** global C2 spline (docs/math.md, "Interior equations", "End conditions"),
** on plain arrays. Not installed.
*/
#ifndef SPL_C2_H
#define SPL_C2_H

#include "spl_fp.h"

#include <float.h>
#include <stddef.h>

#include "spline.h"

/* A relative pivot below this (rows are normalised to a largest coefficient
** of 1) means the system is singular to working precision. */
#define SPL__PIVOT_TOL (64.0 * DBL_EPSILON)

/* The row a P'_end + b P'_nb = r of end e (0 first, 1 last) over knots T
** and points P (n, d), r into r[d]. Not-a-knot is the C2 spline's row. */
void spl__end_row (const spl_end *e, int last, const double *T,
                   const double *P, size_t n, size_t d, double *a, double *b,
                   double *r);

/* The tangents P'_1..P'_n of the C2 spline into tan (n*d), with scratch of
** SPL__SCRATCH_NEED(n) doubles. */
spl_code spl__c2_tangents (const double *knots, const double *points,
                           size_t n, size_t d, const spl_end ends[2],
                           double *tan, double *scratch, spl_status *st);

#endif
