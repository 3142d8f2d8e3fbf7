/*
** spl_quat.h -- layer 1: quaternion kernels of the rotation splines
** (docs/math.md, "Rotation splines"). Quaternions are {x, y, z, w},
** scalar last; a rotation vector v is the axis times the angle, the
** rotation exp(v/2) as a quaternion. Not installed.
*/
#ifndef SPL_QUAT_H
#define SPL_QUAT_H

#include "spl_fp.h"  /* no contracted multiply-adds (see there) */

#include "spline.h"

/* out = a b (out may alias neither). */
void spl__qmul (const double *a, const double *b, double *out);
/* out = conj(a) b: the rotation from a to b in a's frame. */
void spl__qmul_conj (const double *a, const double *b, double *out);

/* The quaternion exp(v/2) of a rotation vector, and back (the short way:
** the angle in [0, pi]). */
void spl__q_from_rotvec (const double *v, double *q);
void spl__q_to_rotvec (const double *q, double *v);

/* The coefficients that turn derivatives of a rotation vector r of norm
** th into angular rates (SciPy's names, docs/math.md):
**   rate:  w = r' - k1 (r x r') + k2 r x (r x r')
**   accel: w' = rate of r'' + (r.r') (n1 (r x r') + n2 r x (r x r'))
**              + k2 r' x (r x r')
**   back:  r' = w + (r x w) / 2 + k r x (r x w)
** k1 = (1 - cos th) / th^2, k2 = (th - sin th) / th^3,
** n1 = (2 (1 - cos th) - th sin th) / th^4,
** n2 = (3 sin th - th cos th - 2 th) / th^5, k = (1 - (th/2) cot(th/2)) /
** th^2, each by its series where the closed form cancels. */
typedef struct spl__rvk {
  double k1, k2, n1, n2;
} spl__rvk;

void spl__rotvec_coeffs (double th, spl__rvk *c);
double spl__rotvec_back (double th);

/* The angular rate of r' at r (into w), and the angular acceleration of
** r', r'' at r (into a; a may be NULL). */
void spl__rotvec_rate (const double *r, const double *rd, const double *rdd,
                       double *w, double *a);

/* cross product c = a x b (c aliases neither) */
void spl__cross (const double *a, const double *b, double *c);

#endif
