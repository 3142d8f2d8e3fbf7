/*
** spl_knots.h -- layer 3: parameterisations, the knots T_1 < ... < T_n
** (docs/math.md, "Parameterisations"). Not installed.
*/
#ifndef SPL_KNOTS_H
#define SPL_KNOTS_H

#include "spl_block.h"

/* The points checked (finite, within SPL__MAX_COORD), then the knots that
** o's parameterisation gives them, into knots[n]. */
spl_code spl__make_knots (const double *points, size_t n, size_t d,
                          const spl_fit_opts *o, double *knots,
                          spl_status *st);

/* Whether two consecutive points of n coincide as the distance-based
** parameterisations see them (the test behind "segment k has zero length"):
** only then can chord, centripetal or power knots repeat. */
int spl__points_coincide (const double *points, size_t n, size_t d);

/* spl__make_knots for smoothing, where parameter values may repeat: a segment of
** zero length (two points that coincide, a length of 0) gives a repeated
** knot instead of an error; all knots equal is SPL_EZEROLEN. Given knots
** are checked as spl__make_knots checks them. */
spl_code spl__make_tied_knots (const double *points, size_t n, size_t d,
                               const spl_fit_opts *o, double *knots,
                               spl_status *st);

/* The knots again from the block's own points under its stored
** parameterisation (not for the user's knots or lengths, which stay), and
** changed[0..1], the first and last segment whose length changed in any
** bit (changed[0] > changed[1]: none). */
spl_code spl__knots_again (spl_spline *s, size_t changed[2],
                           spl_status *st);

/* 1 if the block's knots are those its points and stored parameterisation
** give (always, for the user's knots): what an edit's refit relies on. */
int spl__knots_agree (const spl_spline *s);

#endif
