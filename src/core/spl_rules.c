/*
** spl_rules.c -- the tangent rules: one function per rule (two where the
** ends need their own formula) and one row per rule in the table at the
** end, which is all the core knows of a rule.
**
** docs/math.md, "Local rules". A local rule's tangent at a point
** depends only on its neighbours (two on each side for Akima), so an edit
** recomputes a window of tangents; the C2
** rule solves the whole system (spl_c2.c). Writing D_k = (P_{k+1} - P_k) /
** h_k for segment k:
**   Catmull-Rom   P'_k = (h_k D_{k-1} + h_{k-1} D_k) / (h_{k-1} + h_k)
**   finite diff.  P'_k = (D_{k-1} + D_k) / 2
**   cardinal      (1 - tension) times that
**   KB            leaving  (1-T)((1+B)(1+C) w_L D_{k-1} + (1-B)(1-C) w_R D_k)
**                 arriving (1-T)((1+B)(1-C) w_L D_{k-1} + (1-B)(1+C) w_R D_k)
**                 with w_L = h_k / (h_{k-1} + h_k), w_R = h_{k-1} / (..)
**   PCHIP, Akima, modified Akima: per coordinate, as SciPy defines them.
*/
#include <math.h>
#include <string.h>

#include "spl_c2.h"
#include "spl_rules.h"


/* Segment k's length and its divided difference in coordinate j. */
static double seg_h (const spl_spline *s, size_t k) {
  return SPL__KNOTS(s)[k + 1] - SPL__KNOTS(s)[k];
}

static double seg_D (const spl_spline *s, size_t k, size_t j) {
  const double *P = SPL__POINTS(s);
  return (P[(k + 1) * s->d + j] - P[k * s->d + j]) / seg_h(s, k);
}


/* The segments before and after point i: wrapped on a periodic curve. */
static size_t seg_before (const spl_spline *s, size_t i) {
  return i > 0 ? i - 1 : s->n - 2;
}

static size_t seg_after (const spl_spline *s, size_t i) {
  return i < s->n - 1 ? i : 0;
}


/*
** {======================================================
** Catmull-Rom, cardinal, Kochanek-Bartels, finite differences
** =======================================================
*/

/* Interior (or wrapped) point i. Catmull-Rom and cardinal are KB with
** continuity = bias = 0. */
static void kb_at (spl_spline *s, size_t i) {
  const size_t d = s->d, a = seg_before(s, i), b = seg_after(s, i);
  const double ha = seg_h(s, a), hb = seg_h(s, b);
  const double wL = hb / (ha + hb), wR = ha / (ha + hb);
  const double T = s->rule == SPL_RULE_CATMULLROM ? 0.0 : s->tension;
  const double C = s->rule == SPL_RULE_KB ? s->continuity : 0.0;
  const double B = s->rule == SPL_RULE_KB ? s->bias : 0.0;
  double *out = SPL__TOUT(s) + i * d, *in = SPL__TIN(s) + i * d;
  size_t j;
  for (j = 0; j < d; j++) {
    const double L = wL * seg_D(s, a, j), R = wR * seg_D(s, b, j);
    out[j] = (1 - T) * ((1 + B) * (1 + C) * L + (1 - B) * (1 - C) * R);
    in[j] = (1 - T) * ((1 + B) * (1 - C) * L + (1 - B) * (1 + C) * R);
  }
}


/* The not-a-knot end of a local rule: P''' continuous at the second knot
** (the second-to-last for the last end), the neighbour segment's cubic
** being fixed by the rule. From B_4 = (P'_k + P'_{k+1} - 2 D) / h^2 on
** either side:
**     P'_end = 2 D_A - P'_nb + (h_A / h_B)^2 (P'_nb' + P'_far - 2 D_B),
** A the end segment, B its neighbour, P'_nb the neighbour point's tangent
** on A, P'_nb' its tangent on B, P'_far the tangent at B's far end. With 3
** points B's far end is the other end: when that end is not-a-knot too,
** both ends ask the same thing, and each end segment is made a parabola
** (P''' = 0 on both sides), which for Catmull-Rom is the parabola through
** the three points, as the C2 rule gives. */
static void notaknot_end (spl_spline *s, int last) {
  const size_t n = s->n, d = s->d, i = last ? n - 1 : 0;
  const size_t A = last ? n - 2 : 0, B = last ? n - 3 : 1;
  const size_t nb = last ? n - 2 : 1, far = last ? n - 3 : 2;
  const double *on_A = (last ? SPL__TOUT(s) : SPL__TIN(s)) + nb * d;
  const double *on_B = (last ? SPL__TIN(s) : SPL__TOUT(s)) + nb * d;
  const double *at_far = (last ? SPL__TOUT(s) : SPL__TIN(s)) + far * d;
  const int parabola = n == 3 && s->end_kind[!last] == SPL_END_NOTAKNOT;
  const double r = seg_h(s, A) / seg_h(s, B);
  double *out = SPL__TOUT(s) + i * d;
  size_t j;
  for (j = 0; j < d; j++)
    out[j] = 2.0 * seg_D(s, A, j) - on_A[j]
           + (parabola ? 0.0
                       : r * r * (on_B[j] + at_far[j] - 2.0 * seg_D(s, B, j)));
  memcpy(SPL__TIN(s) + i * d, out, d * sizeof(double));
}


/* An open end under a rule whose ends come from the end conditions: the
** end row a P'_end + b P'_nb = r with the neighbour's tangent (the one on
** the end segment) already known gives P'_end = (r - b P'_nb) / a; but
** not-a-knot means what it says on this end's two segments (above). */
static spl_code kb_end (spl_spline *s, int last, spl_status *st) {
  const size_t n = s->n, d = s->d, i = last ? n - 1 : 0;
  const double *nb = last ? SPL__TOUT(s) + (n - 2) * d : SPL__TIN(s) + d;
  double *out = SPL__TOUT(s) + i * d;
  spl_end ends[2];
  double a, b;
  size_t j;
  if (s->end_kind[last] == SPL_END_NOTAKNOT && n >= 3) {
    notaknot_end(s, last);
    return SPL_OK;
  }
  spl__ends_of(s, ends);
  spl__end_row(&ends[last], last, SPL__KNOTS(s), SPL__POINTS(s), n, d, &a,
               &b, out);
  if (!(fabs(a) > 0.0))
    return spl__fail(st, SPL_ESINGULAR,
                     spl__at(SPL_FIELD_ENDS, SPL_ITEM_END, (size_t)last),
                     spl__end_subject(last), ": a = 0 leaves P'_%zu "
                     "undetermined under a local tangent rule", i + 1);
  for (j = 0; j < d; j++) out[j] = (out[j] - b * nb[j]) / a;
  memcpy(SPL__TIN(s) + i * d, out, d * sizeof(double));
  return SPL_OK;
}


/* Interior (or wrapped) point i: the mean of the two slopes, whatever the
** lengths (so uneven lengths do not weight it, unlike Catmull-Rom). */
static void finitediff_at (spl_spline *s, size_t i) {
  const size_t d = s->d, a = seg_before(s, i), b = seg_after(s, i);
  double *out = SPL__TOUT(s) + i * d;
  size_t j;
  for (j = 0; j < d; j++) out[j] = 0.5 * (seg_D(s, a, j) + seg_D(s, b, j));
  memcpy(SPL__TIN(s) + i * d, out, d * sizeof(double));
}

/* }====================================================== */


/*
** {======================================================
** PCHIP (Fritsch-Butland; SciPy's PchipInterpolator)
** =======================================================
*/

static double sgn (double x) { return (x > 0.0) - (x < 0.0); }


/* Interior (or wrapped) point i: zero at a local extremum, else the
** weighted harmonic mean of the two slopes. */
static void pchip_at (spl_spline *s, size_t i) {
  const size_t d = s->d, a = seg_before(s, i), b = seg_after(s, i);
  const double ha = seg_h(s, a), hb = seg_h(s, b);
  const double w1 = 2.0 * hb + ha, w2 = hb + 2.0 * ha;
  double *out = SPL__TOUT(s) + i * d;
  size_t j;
  for (j = 0; j < d; j++) {
    const double ma = seg_D(s, a, j), mb = seg_D(s, b, j);
    out[j] = (ma == 0.0 || mb == 0.0 || sgn(ma) != sgn(mb)) ? 0.0
           : (w1 + w2) / (w1 / ma + w2 / mb);
  }
  memcpy(SPL__TIN(s) + i * d, out, d * sizeof(double));
}


/* An open end: the one-sided three-point estimate, kept shape-preserving
** (Moler, Numerical Computing with MATLAB, 3.6; SciPy's _edge_case). */
static spl_code pchip_end (spl_spline *s, int last, spl_status *st) {
  const size_t n = s->n, d = s->d, i = last ? n - 1 : 0;
  const size_t s0 = last ? n - 2 : 0, s1 = last ? n - 3 : 1;
  double *out = SPL__TOUT(s) + i * d;
  size_t j;
  for (j = 0; j < d; j++) {
    const double m0 = seg_D(s, s0, j);
    if (n == 2) out[j] = m0;  /* a straight line */
    else {
      const double h0 = seg_h(s, s0), h1 = seg_h(s, s1), m1 = seg_D(s, s1, j);
      double v = ((2.0 * h0 + h1) * m0 - h0 * m1) / (h0 + h1);
      if (sgn(v) != sgn(m0)) v = 0.0;
      else if (sgn(m0) != sgn(m1) && fabs(v) > 3.0 * fabs(m0)) v = 3.0 * m0;
      out[j] = v;
    }
  }
  memcpy(SPL__TIN(s) + i * d, out, d * sizeof(double));
  (void)st;
  return SPL_OK;
}

/* }====================================================== */


/*
** {======================================================
** Akima and modified Akima (SciPy's Akima1DInterpolator)
** =======================================================
*/

/* Slope of "segment" k in coordinate j for k in -2..n: beyond an open end
** the slopes continue linearly (m_{-1} = 2 m_0 - m_1, ...); on a periodic
** curve they wrap. */
static double akima_m (const spl_spline *s, long k, size_t j) {
  const long m = (long)s->n - 1;  /* real segments 0..m-1 */
  if (m == 1) return seg_D(s, 0, j);  /* two points: one slope, a line */
  if (s->wrap > 0) return seg_D(s, (size_t)(((k % m) + m) % m), j);
  if (k < 0) return 2.0 * akima_m(s, k + 1, j) - akima_m(s, k + 2, j);
  if (k >= m) return 2.0 * akima_m(s, k - 1, j) - akima_m(s, k - 2, j);
  return seg_D(s, (size_t)k, j);
}


/* Point i: t_i = (f1 m_{i-1} + f2 m_i) / (f1 + f2) with f1 = |m_{i+1} -
** m_i| and f2 = |m_{i-1} - m_{i-2}| (modified: plus |m_{i+1} + m_i| / 2
** and |m_{i-1} + m_{i-2}| / 2), computed as m_{i-1} + f2 / (f1 + f2)
** (m_i - m_{i-1}) so that slopes near sqrt(DBL_MAX) do not overflow in the
** products (SciPy's test_no_overflow). Where f1 + f2 vanishes the slope is
** SciPy's fill value. SciPy compares f1 + f2 with 1e-9 times its largest
** value over the whole curve; here the scale is that of the four slopes
** involved, so that an edit stays local (the results agree except where
** f1 + f2 is a tiny non-zero number). */
static void akima_at (spl_spline *s, size_t i) {
  const long k = (long)i;
  const int mod = s->rule == SPL_RULE_MAKIMA;
  double *out = SPL__TOUT(s) + i * s->d;
  size_t j;
  for (j = 0; j < s->d; j++) {
    const double m2 = akima_m(s, k - 2, j), m1 = akima_m(s, k - 1, j);
    const double m0 = akima_m(s, k, j), p1 = akima_m(s, k + 1, j);
    const double f1 = fabs(p1 - m0) + (mod ? 0.5 * fabs(p1 + m0) : 0.0);
    const double f2 = fabs(m1 - m2) + (mod ? 0.5 * fabs(m1 + m2) : 0.0);
    const double scale = fabs(m2) + fabs(m1) + fabs(m0) + fabs(p1);
    out[j] = (f1 + f2 > 1e-9 * scale) ? m1 + f2 / (f1 + f2) * (m0 - m1)
           : 0.5 * (p1 + m2);
  }
  memcpy(SPL__TIN(s) + i * s->d, out, s->d * sizeof(double));
}

/* }====================================================== */


/*
** {======================================================
** The table: one row per rule, at its value of spl_rule
** =======================================================
*/

static const spl__rule rule_table[] = {
  [SPL_RULE_C2] = {
    .info = {.name = "c2", .local = 0, .reach = 0, .min_points = 2,
             .own_ends = 0, .anticyclic = 1, .split = 0},
    .at = NULL, .end = NULL},
  [SPL_RULE_CATMULLROM] = {
    .info = {.name = "catmullrom", .local = 1, .reach = 1, .min_points = 2,
             .own_ends = 0, .anticyclic = 0, .split = 0},
    .at = kb_at, .end = kb_end},
  [SPL_RULE_CARDINAL] = {
    .info = {.name = "cardinal", .local = 1, .reach = 1, .min_points = 2,
             .own_ends = 0, .anticyclic = 0, .split = 0},
    .at = kb_at, .end = kb_end},
  [SPL_RULE_KB] = {
    .info = {.name = "kb", .local = 1, .reach = 1, .min_points = 2,
             .own_ends = 0, .anticyclic = 0, .split = 1},
    .at = kb_at, .end = kb_end},
  [SPL_RULE_AKIMA] = {
    .info = {.name = "akima", .local = 1, .reach = 2, .min_points = 2,
             .own_ends = 1, .anticyclic = 0, .split = 0},
    .at = akima_at, .end = NULL},
  [SPL_RULE_MAKIMA] = {
    .info = {.name = "makima", .local = 1, .reach = 2, .min_points = 2,
             .own_ends = 1, .anticyclic = 0, .split = 0},
    .at = akima_at, .end = NULL},
  [SPL_RULE_PCHIP] = {
    .info = {.name = "pchip", .local = 1, .reach = 1, .min_points = 2,
             .own_ends = 1, .anticyclic = 0, .split = 0},
    .at = pchip_at, .end = pchip_end},
  [SPL_RULE_GIVEN] = {
    .info = {.name = "given", .local = 1, .reach = 0, .min_points = 2,
             .own_ends = 1, .anticyclic = 0, .split = 1},
    .at = NULL, .end = NULL},
  [SPL_RULE_FINITEDIFF] = {
    .info = {.name = "finitediff", .local = 1, .reach = 1, .min_points = 2,
             .own_ends = 0, .anticyclic = 0, .split = 0},
    .at = finitediff_at, .end = kb_end}
};


const spl__rule *spl__rule_of (spl_rule r) {
  return (unsigned)r < sizeof rule_table / sizeof rule_table[0]
         ? &rule_table[r] : NULL;
}


const spl_rule_info *spl_rule_info_of (spl_rule rule) {
  const spl__rule *r = spl__rule_of(rule);
  return r ? &r->info : NULL;
}

/* }====================================================== */


/* The local rule's tangent at point i (0-based), interior or end. */
static spl_code local_tangent (spl_spline *s, const spl__rule *r, size_t i,
                               spl_status *st) {
  const int end = s->wrap == 0 && (i == 0 || i == s->n - 1);
  if (end && r->end != NULL) return r->end(s, i != 0, st);
  r->at(s, i);
  return SPL_OK;
}


/* Tangents at points lo..hi by a local rule: interior ones first, because a
** Catmull-Rom end uses its neighbour's tangent. */
static spl_code local_tangents (spl_spline *s, const spl__rule *r, size_t lo,
                                size_t hi, spl_status *st) {
  const size_t n = s->n;
  spl_code rc;
  size_t i;
  for (i = lo; i <= hi; i++)
    if ((s->wrap || (i > 0 && i < n - 1))
        && (rc = local_tangent(s, r, i, st)) != SPL_OK)
      return rc;
  if (!s->wrap) {
    /* with 3 points a not-a-knot first end reads the last end's tangent */
    const int last_first = n == 3 && s->end_kind[0] == SPL_END_NOTAKNOT;
    int e;
    for (e = 0; e < 2; e++) {
      const size_t end = (e == last_first) ? 0 : n - 1;
      if ((end == 0 ? lo == 0 : hi == n - 1)
          && (rc = local_tangent(s, r, end, st)) != SPL_OK)
        return rc;
    }
  }
  return SPL_OK;
}


/* Periodic, local rule: tangents at points lo-reach..hi+reach (mod n-1);
** P_n shares P_1's tangent. */
static spl_code wrapped_window (spl_spline *s, const spl__rule *r, size_t lo,
                                size_t hi, size_t *wlo, size_t *whi,
                                spl_status *st) {
  const size_t m = s->n - 1, d = s->d, reach = r->info.reach;
  const size_t width = hi - lo + 2 * reach + 2;
  size_t j;
  spl_code rc;
  *wlo = 0;
  *whi = m;
  if (width >= m) {  /* the window covers the loop */
    if ((rc = local_tangents(s, r, 0, m - 1, st)) != SPL_OK) return rc;
  }
  else
    for (j = lo + m - reach; j <= hi + m + reach; j++)
      if ((rc = local_tangent(s, r, j % m, st)) != SPL_OK) return rc;
  memcpy(SPL__TOUT(s) + m * d, SPL__TOUT(s), d * sizeof(double));
  memcpy(SPL__TIN(s) + m * d, SPL__TIN(s), d * sizeof(double));
  return SPL_OK;
}


spl_code spl__rule_tangents (spl_spline *s, size_t lo, size_t hi,
                             size_t *wlo, size_t *whi, spl_status *st) {
  const spl__rule *r = spl__rule_of(s->rule);
  const size_t n = s->n;
  size_t reach;
  *wlo = 0;
  *whi = n - 1;
  if (r == NULL)  /* an attached block's (spl_attach does not check it) */
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_RULE, SPL_ITEM_NONE, 0),
                     NULL, "unknown tangent rule %d", (int)s->rule);
  reach = r->info.reach;
  /* the C2 solve; and with two points, a rule whose ends come from the end
  ** rows has only those rows left, which couple the two tangents as C2 */
  if (!r->info.local || (n == 2 && !r->info.own_ends)) {
    spl_end ends[2];
    spl_code rc;
    spl__ends_of(s, ends);
    rc = spl__c2_tangents(SPL__KNOTS(s), SPL__POINTS(s), n, s->d, ends,
                          SPL__TOUT(s), SPL__SCRATCH(s), st);
    if (rc != SPL_OK) return rc;
    memcpy(SPL__TIN(s), SPL__TOUT(s), n * s->d * sizeof(double));
    memset(SPL__TIN(s) + n * s->d, 0, spl__slack(n, s->d) * sizeof(double));
    return SPL_OK;
  }
  if (r->at == NULL) return SPL_OK;  /* tangents as given */
  if (s->wrap) {
    if (lo == n - 1) lo = 0;  /* P_n is P_1 */
    if (hi == n - 1) hi = n - 2;
    if (lo > hi) lo = 0;
    return wrapped_window(s, r, lo, hi, wlo, whi, st);
  }
  /* points whose tangent may change; near an end, the end too (its
  ** formula reaches further in: two segments, or the neighbour's tangent) */
  *wlo = lo > reach ? lo - reach : 0;
  *whi = hi + reach < n - 1 ? hi + reach : n - 1;
  if (*wlo <= reach + 2) *wlo = 0;
  if (*whi + reach + 2 >= n - 1) *whi = n - 1;
  return local_tangents(s, r, *wlo, *whi, st);
}
