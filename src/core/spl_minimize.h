/*
** spl_minimize.h -- layer 1: one-dimensional minimisation and root
** finding over a function that may fail (each evaluation is a solve):
** a coarse grid then Brent's "localmin", and a bracket then Brent's
** "zeroin" (Brent 1973). The smoothing spline chooses its lambda with
** them (docs/math.md, "Smoothing splines"). Not installed.
*/
#ifndef SPL_MINIMIZE_H
#define SPL_MINIMIZE_H

#include "spl_fp.h"  /* no contracted multiply-adds (see there) */

#include "spline.h"

/* f(ctx, x) into *f; anything but SPL_OK stops the search and is
** returned. *f may be HUGE_VAL (not defined there). */
typedef spl_code (*spl__fn) (void *ctx, double x, double *f,
                             spl_status *st);

/* Brent's minimisation (golden section with parabolic steps) of f over
** [x - h, x + h], from the point x (value fx) and its ends' values fa, fb
** (HUGE_VAL: not known), which make the first step a parabola's; to
** 1e-5 in x. */
spl_code spl__brent_min (spl__fn f, void *ctx, double x, double h, double fx,
                         double fa, double fb, double *xmin, double *fmin,
                         spl_status *st);

/* The minimum of f: a grid x = lo + i step up to hi, extended while f
** keeps falling at an end (but not beyond [xmin, xmax]), then Brent's
** method between the best point's neighbours. */
spl_code spl__grid_min (spl__fn f, void *ctx, double lo, double hi,
                        double step, double xmin, double xmax, double *x,
                        double *fx, spl_status *st);

/* The root of f, increasing over [xmin, xmax]: bracketed from x0 in steps
** of step, then Brent's root finder (to |f| <= 1e-14 or 4 ulps of x).
** When f has no sign change in the range, *x is the end it ran out at
** and *beyond says which: +1 (f < 0 up to xmax), -1 (f > 0 down to
** xmin), else 0. */
spl_code spl__root_up (spl__fn f, void *ctx, double x0, double step,
                       double xmin, double xmax, double *x, int *beyond,
                       spl_status *st);

#endif
