/*
** spl_poly.c -- every real root of a polynomial of degree <= 5 in an
** interval, by derivative isolation: between consecutive roots of p' (and
** the interval's ends) p is monotone, so each such piece holds at most one
** root, found by bisection safeguarding Newton's method. The recursion
** ends at degree 1. Used for nearest points (a quintic), bounds (a
** quadratic) and y(x) inversion (a cubic).
*/
#include <float.h>
#include <math.h>

#include "spl_poly.h"


double spl__poly_at (const double *c, int deg, double x) {
  double v = c[deg];
  int i;
  for (i = deg - 1; i >= 0; i--) v = v * x + c[i];
  return v;
}


/* The root of monotone p in [a, b], where p(a) and p(b) differ in sign. */
static double monotone_root (const double *c, const double *dc, int deg,
                             double a, double b) {
  double fa = spl__poly_at(c, deg, a), x = 0.5 * (a + b);
  int it;
  for (it = 0; it < 200; it++) {
    const double fx = spl__poly_at(c, deg, x);
    const double dfx = spl__poly_at(dc, deg - 1, x);
    double nx;
    if (fx == 0.0) return x;
    if ((fx < 0.0) == (fa < 0.0)) { a = x; fa = fx; } else b = x;
    nx = dfx != 0.0 ? x - fx / dfx : 0.5 * (a + b);
    if (!(nx > a && nx < b)) nx = 0.5 * (a + b);  /* Newton left the bracket */
    if (fabs(nx - x) <= 4.0 * DBL_EPSILON * fabs(x) || b - a <= 0.0)
      return nx;
    x = nx;
  }
  return x;
}


int spl__poly_roots (const double *c, int deg, double lo, double hi,
                     double *roots) {
  double dc[5], crit[6], ends[8];
  int i, m = 0, nc, nr = 0;
  while (deg > 0 && c[deg] == 0.0) deg--;  /* the true degree */
  if (deg <= 0) return 0;  /* a constant: no isolated roots */
  if (deg == 1) {
    const double x = -c[0] / c[1];
    if (x >= lo && x <= hi) roots[nr++] = x;
    return nr;
  }
  for (i = 1; i <= deg; i++) dc[i - 1] = c[i] * (double)i;
  nc = spl__poly_roots(dc, deg - 1, lo, hi, crit);
  ends[m++] = lo;
  for (i = 0; i < nc; i++) ends[m++] = crit[i];
  ends[m++] = hi;
  for (i = 0; i + 1 < m; i++) {
    const double a = ends[i], b = ends[i + 1];
    const double fa = spl__poly_at(c, deg, a), fb = spl__poly_at(c, deg, b);
    if (fa == 0.0) {
      if (nr == 0 || roots[nr - 1] != a) roots[nr++] = a;
    }
    else if (fb != 0.0 && (fa < 0.0) != (fb < 0.0))
      roots[nr++] = monotone_root(c, dc, deg, a, b);
    if (i + 2 == m && fb == 0.0 && (nr == 0 || roots[nr - 1] != b))
      roots[nr++] = b;
  }
  return nr;
}
