/*
** spl_c2.c -- the tangents of the global C2 spline (docs/math.md,
** "Interior equations" and "End conditions").
**
** Unknowns P'_1..P'_n (one column per coordinate). Interior row at the
** joint P_{k+1} between a left segment of length a and a right one of
** length b:
**     b P'_k + 2(a+b) P'_{k+1} + a P'_{k+2} = 3 (a D_right + b D_left),
** the docs/math.md row with 3/(ab) (a^2 dP_right + b^2 dP_left) written through
** the divided differences D = dP / h, so no term can overflow. Every row is
** divided by its largest coefficient; pivots are then compared with one
** relative tolerance.
*/
#include <math.h>

#include "spl_c2.h"
#include "spl_status.h"
#include "spl_tridiag.h"


/* Divided difference (P_{i+1} - P_i)_j / h_i, 0-based segment i. */
#define DD(T, P, d, i, j) \
  (((P)[((i) + 1) * (d) + (j)] - (P)[(i) * (d) + (j)]) / ((T)[(i) + 1] - (T)[i]))

/*
** An end condition as the row  a P'_end + b P'_nb = r  (docs/math.md).
** For the last end the table is the first end's mirror image: hA, DA are
** the end segment's length and divided difference, hB, DB the neighbour's.
*/
void spl__end_row (const spl_end *e, int last, const double *T,
                   const double *P, size_t n, size_t d, double *a, double *b,
                   double *r) {
  const size_t sa = last ? n - 2 : 0;            /* end segment */
  const size_t sb = last ? n - 3 : 1;            /* neighbour segment */
  const double hA = T[sa + 1] - T[sa];
  const double hB = (n >= 3) ? T[sb + 1] - T[sb] : 0.0;
  size_t j;
  switch (e->kind) {
    case SPL_END_CLAMPED:
      *a = 1.0; *b = 0.0;
      for (j = 0; j < d; j++) r[j] = e->value[j];
      return;
    case SPL_END_ROW:
      *a = e->a; *b = e->b;
      for (j = 0; j < d; j++) r[j] = e->value[j];
      return;
    case SPL_END_SECOND:  /* P'' = c: 2P'_1 + P'_2 = 3D_1 - c h_1/2 (mirrored: + c h/2) */
      *a = 2.0; *b = 1.0;
      for (j = 0; j < d; j++)
        r[j] = 3.0 * DD(T, P, d, sa, j) + (last ? 0.5 : -0.5) * e->value[j] * hA;
      return;
    case SPL_END_NOTAKNOT:
      if (n == 2) {  /* no neighbour segment: the straight chord, as SciPy */
        *a = 1.0; *b = 0.0;
        for (j = 0; j < d; j++) r[j] = DD(T, P, d, 0, j);
        return;
      }
      *a = hB; *b = hA + hB;
      for (j = 0; j < d; j++) {
        const double DA = DD(T, P, d, sa, j), DB = DD(T, P, d, sb, j);
        r[j] = ((hA + 2.0 * (hA + hB)) * hB * DA + hA * hA * DB) / (hA + hB);
      }
      return;
    default:  /* natural: 2P'_1 + P'_2 = 3D_1 */
      *a = 2.0; *b = 1.0;
      for (j = 0; j < d; j++) r[j] = 3.0 * DD(T, P, d, sa, j);
      return;
  }
}


/* Not-a-knot at both ends of 3 points asks the same thing twice (P'''
** continuous at P_2): the answer is the parabola through the three points,
** so clamp each end to its derivative. */
static void parabola_ends (const double *T, const double *P, size_t d,
                           double *tan) {
  const double h1 = T[1] - T[0], h2 = T[2] - T[1];
  size_t j;
  for (j = 0; j < d; j++) {
    const double D1 = DD(T, P, d, 0, j), D2 = DD(T, P, d, 1, j);
    tan[j] = ((2.0 * h1 + h2) * D1 - h1 * D2) / (h1 + h2);
    tan[2 * d + j] = ((h1 + 2.0 * h2) * D2 - h2 * D1) / (h1 + h2);
  }
}


/* Interior row at joint i (0-based point, 1 <= i <= n-2), normalised by
** 2(a+b): coefficients wb/2, 1, wa/2 with wa = a/(a+b), wb = b/(a+b). */
static void interior_row (const double *T, const double *P, size_t d,
                          size_t left, size_t right, double sgn,
                          double *lo, double *up, double *r) {
  const double a = T[left + 1] - T[left], b = T[right + 1] - T[right];
  const double wa = a / (a + b), wb = b / (a + b);
  size_t j;
  *lo = 0.5 * wb;
  *up = 0.5 * wa;
  for (j = 0; j < d; j++)
    r[j] = 1.5 * (wa * DD(T, P, d, right, j) + sgn * wb * DD(T, P, d, left, j));
}


static spl_code singular (spl_status *st, size_t row) {
  return spl__fail(st, SPL_ESINGULAR,
                   spl__at(SPL_FIELD_ENDS, SPL_ITEM_POINT, row), NULL,
                   "the end conditions make the tangent system singular "
                   "(no unique tangent at point %zu)", row + 1);
}


static spl_code open_tangents (const double *T, const double *P, size_t n,
                               size_t d, const spl_end ends[2], double *tan,
                               double *scratch, spl_status *st) {
  /* scratch: dl[n-1] dg[n] du[n-1] du2[n-2] piv[n bytes]: 4n-4 doubles and
  ** n bytes, within tan_in plus the slack (SPL__SCRATCH_NEED) */
  double *dl = scratch, *dg = dl + (n - 1), *du = dg + n, *du2 = du + (n - 1);
  unsigned char *piv = (unsigned char *)(du2 + (n - 2));
  const int parabola = n == 3 && ends[0].kind == SPL_END_NOTAKNOT
                       && ends[1].kind == SPL_END_NOTAKNOT;
  size_t i, bad;
  int e;
  for (i = 1; i + 1 < n; i++) {
    interior_row(T, P, d, i - 1, i, 1.0, &dl[i - 1], &du[i], tan + i * d);
    dg[i] = 1.0;
  }
  if (parabola) parabola_ends(T, P, d, tan);
  for (e = 0; e < 2; e++) {
    const size_t row = e ? n - 1 : 0;
    double a = 1.0, b = 0.0, s;  /* parabola: P'_end = rhs, already set */
    size_t j;
    if (!parabola) spl__end_row(&ends[e], e, T, P, n, d, &a, &b, tan + row * d);
    s = fabs(a) > fabs(b) ? fabs(a) : fabs(b);
    if (!(s > 0.0) || !isfinite(s))
      return spl__fail(st, SPL_ESINGULAR,
                       spl__at(SPL_FIELD_ENDS, SPL_ITEM_END, (size_t)e),
                       spl__end_subject(e), ": the row a P'_end + b "
                       "P'_neighbour = r has a = %g, b = %g", a, b);
    dg[row] = a / s;
    if (e == 0) du[0] = b / s; else dl[n - 2] = b / s;
    for (j = 0; j < d; j++) tan[row * d + j] /= s;
  }
  bad = spl__tri_factor(n, dl, dg, du, du2, piv, SPL__PIVOT_TOL);
  if (bad < n) return singular(st, bad);
  spl__tri_solve(n, d, dl, dg, du, du2, piv, tan);
  return SPL_OK;
}


/* Periodic (w = +1: P'_n = P'_1) or anticyclic (w = -1: P'_n = -P'_1).
** m = n-1 unknowns; the joint P_n = P_1 closes the cycle. */
static spl_code cyclic_tangents (const double *T, const double *P, size_t n,
                                 size_t d, double w, double *tan,
                                 double *scratch, spl_status *st) {
  const size_t m = n - 1;
  double *sub = scratch, *dg = sub + m, *sup = dg + m, *z = sup + m;
  size_t i, j;
  for (i = 0; i < m; i++) {
    const size_t left = (i + m - 1) % m;
    interior_row(T, P, d, left, i, i == 0 ? w : 1.0, &sub[i], &sup[i],
                 tan + i * d);
    dg[i] = 1.0;
  }
  sub[0] *= w;        /* P'_0 = w P'_n: the corner terms carry the sign */
  sup[m - 1] *= w;
  if (m == 1) {  /* anticyclic, 2 points: both corners fall on P'_1 */
    const double a11 = dg[0] + sub[0] + sup[0];
    if (fabs(a11) <= SPL__PIVOT_TOL) return singular(st, 0);
    for (j = 0; j < d; j++) tan[j] /= a11;
  }
  else if (m == 2) {  /* 3 points: each row's two off-diagonals coincide */
    const double a00 = dg[0], a01 = sub[0] + sup[0];
    const double a10 = sub[1] + sup[1], a11 = dg[1];
    const double det = a00 * a11 - a01 * a10;
    if (fabs(det) <= SPL__PIVOT_TOL) return singular(st, 0);
    for (j = 0; j < d; j++) {
      const double r0 = tan[j], r1 = tan[d + j];
      tan[j] = (a11 * r0 - a01 * r1) / det;
      tan[d + j] = (a00 * r1 - a10 * r0) / det;
    }
  }
  else {
    const size_t bad = spl__cyclic_solve(m, d, sub, dg, sup, z, tan,
                                         SPL__PIVOT_TOL);
    if (bad < m) return singular(st, bad);
  }
  for (j = 0; j < d; j++) tan[m * d + j] = w * tan[j];
  return SPL_OK;
}


spl_code spl__c2_tangents (const double *T, const double *P, size_t n,
                           size_t d, const spl_end ends[2], double *tan,
                           double *scratch, spl_status *st) {
  if (ends[0].kind == SPL_END_PERIODIC)
    return cyclic_tangents(T, P, n, d, 1.0, tan, scratch, st);
  if (ends[0].kind == SPL_END_ANTICYCLIC)
    return cyclic_tangents(T, P, n, d, -1.0, tan, scratch, st);
  return open_tangents(T, P, n, d, ends, tan, scratch, st);
}
