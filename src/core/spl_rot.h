/*
** spl_rot.h -- the pieces of a rotation spline that spl_rot.c puts
** together: the c2 rates (spl_rot_c2.c) and squad's inner points and
** curve (spl_rot_squad.c). Keys Q[4n] are unit and each the short way
** from the one before. Not installed.
*/
#ifndef SPL_ROT_H
#define SPL_ROT_H

#include "spl_fp.h"  /* no contracted multiply-adds (see there) */

#include <stddef.h>

#include "spline.h"

/* Doubles of scratch the c2 fit of n keys needs; 0 on overflow. */
size_t spl__rot_c2_scratch (size_t n);

/* The c2 spline through T[n], Q[4n]: per segment k the rotation vector
** r(tau) = C1 tau + C2 tau^2 + C3 tau^3 into coef[9k .. 9k+8] (C1, C2,
** C3), the rotation Q_k exp(r). work: spl__rot_c2_scratch(n) doubles.
** *iters counts the fixed-point iterations.
** @return SPL_OK, SPL_ESINGULAR (a pivot, or no convergence),
** SPL_ENONFINITE (the rates overflow) */
spl_code spl__rot_c2_fit (const double *T, const double *Q, size_t n,
                          int periodic, double *coef, double *work,
                          size_t *iters, spl_status *st);

/* Segment k's rotation, rate and acceleration (any may be NULL) at
** tau = t - T_k, from its key Qk and coefficients c (9 doubles). */
void spl__rot_c2_eval (const double *Qk, const double *c, double tau,
                       double *q, double *w, double *a);

/* Squad's inner points S[4n] of the keys (the ends' the keys themselves
** unless periodic, when the neighbours wrap). */
void spl__squad_inner (const double *Q, size_t n, int periodic, double *S);

/* Squad on one segment from q0 to q1 with inner points s0, s1 at
** h = (t - T_k) / dt: the rotation, its rate and acceleration in time
** (any may be NULL). */
void spl__squad_eval (const double *q0, const double *q1, const double *s0,
                      const double *s1, double h, double dt, double *q,
                      double *w, double *a);

#endif
