/*
** spl_blend.c -- the Hermite blending functions (docs/math.md, "Blending
** functions"): P(u) = F1 P_k + F2 P'_k + F3 P_{k+1} + F4 P'_{k+1}.
*/
#include <math.h>

#include "spl_fp.h"
#include "spline.h"


spl_code spl_blend (double u, double h, int order, double F[4]) {
  if (F == NULL || order < 0 || order > 3)
    return SPL_EARG;
  if (!isfinite(u) || !isfinite(h))
    return SPL_ENONFINITE;
  switch (order) {  /* derivatives with respect to u */
    case 0:
      F[0] = (2.0 * u - 3.0) * u * u + 1.0;        /*  2u^3 - 3u^2 + 1   */
      F[1] = ((u - 2.0) * u + 1.0) * u * h;         /* (u^3 - 2u^2 + u) h */
      F[2] = (3.0 - 2.0 * u) * u * u;               /* -2u^3 + 3u^2       */
      F[3] = (u - 1.0) * u * u * h;                 /* (u^3 - u^2) h      */
      break;
    case 1:
      F[0] = 6.0 * u * (u - 1.0);
      F[1] = ((3.0 * u - 4.0) * u + 1.0) * h;
      F[2] = 6.0 * u * (1.0 - u);
      F[3] = (3.0 * u - 2.0) * u * h;
      break;
    case 2:
      F[0] = 12.0 * u - 6.0;
      F[1] = (6.0 * u - 4.0) * h;
      F[2] = 6.0 - 12.0 * u;
      F[3] = (6.0 * u - 2.0) * h;
      break;
    default:
      F[0] = 12.0;
      F[1] = 6.0 * h;
      F[2] = -12.0;
      F[3] = 6.0 * h;
      break;
  }
  return SPL_OK;
}
