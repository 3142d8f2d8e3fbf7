/*
** spl_detmath.h -- layer 1: the core's own sine, cosine and arc tangents,
** for results that are the same bits on every target (docs/c.md,
** "Determinism"). libm's differ between CPUs (glibc picks an FMA variant
** at run time), between libms and between versions in the last bit; these
** are fixed sequences of IEEE operations (no fused multiply-add:
** spl_fp.h), so they round the same everywhere. Within about 1 ulp of the
** true value (tests/c/test_detmath.c measures them against libm). Not
** installed.
*/
#ifndef SPL_DETMATH_H
#define SPL_DETMATH_H

#include "spl_fp.h"

/* sin a and cos a: within 1 ulp for |a| < 2^20 pi/2; beyond that a is
** first reduced by fmod over 2 pi as a double (still the same bits
** everywhere, less accurate). NaN for a not finite. */
double spl__sin (double a);
double spl__cos (double a);

/* atan2(y, x) in [-pi, pi], with C99's values at zeros and infinities. */
double spl__atan2 (double y, double x);

/* acos c in [0, pi] for c in [-1, 1] (NaN outside). */
double spl__acos (double c);

#endif
