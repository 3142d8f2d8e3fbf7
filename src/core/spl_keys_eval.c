/*
** spl_keys_eval.c -- evaluating a keyframe curve: the segment that holds
** t, the Bezier parameter u with x(u) = t, the value and derivatives of
** that segment, extrapolation, and the exact range. Reads the block only.
**
** A segment with both weights 1/3 has x(u) linear: it is the Hermite
** segment with its two slopes, evaluated as spl_eval evaluates one (the
** u-form of spl_segment.h), with no solve. Any other segment solves x(u) =
** t (spl__keys_u_of) and evaluates the Bezier's value in power form.
*/
#include <float.h>
#include <math.h>

#include "spl_keys.h"
#include "spl_poly.h"
#include "spl_segment.h"


#define MAX_ITER 100
#define CUBIC_ITER 8  /* then bisection alone */
#define STEP_DONE 1e-6  /* a Chebyshev step this small leaves rounding */
/* How far in s a cursor's anchor solve serves as the first guess: its
** Taylor polynomial of degree 2 is then off by |u(3)| ANCHOR_REACH^3 / 6,
** about 1e-7 for moderate weights, so that one step finishes. */
#define ANCHOR_REACH 0.01


spl_code spl__keys_check (const spl_keys *c, spl_status *st) {
  if (c == NULL || c->magic != SPL__KEYS_MAGIC || !c->solved)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_SPLINE, SPL_ITEM_NONE, 0),
                     NULL, "keys must be a built curve");
  return SPL_OK;
}


/* x(u) = u (c1 + u (c2 + u c3)) in units of the segment's duration, from
** the weights a (leaving) and b (arriving). */
typedef struct spl__xcubic {
  double c1, c2, c3;
} spl__xcubic;

static ON_PATH spl__xcubic xcubic_of (double a, double b) {
  spl__xcubic x;
  x.c1 = 3.0 * a;
  x.c2 = 3.0 - 6.0 * a - 3.0 * b;
  x.c3 = 3.0 * a + 3.0 * b - 2.0;
  return x;
}


/* One Chebyshev step at u towards x(u) = s: u - f/x' - x'' f^2 / (2 x'^3),
** cubic like Halley's, with the reciprocal alone. Sets *f to x(u) - s and
** *r to 1 / x'(u) (the one division of a step). */
static ON_PATH double chebyshev_step (const spl__xcubic *x, double u,
                                      double s, double *f, double *r) {
  const double d1 = x->c1 + u * (2.0 * x->c2 + 3.0 * u * x->c3);
  const double d2 = 2.0 * x->c2 + 6.0 * u * x->c3;
  double newton;
  *f = u * (x->c1 + u * (x->c2 + u * x->c3)) - s;
  *r = 1.0 / d1;
  newton = *f * *r;
  return -newton * (1.0 + 0.5 * newton * d2 * *r);
}


double spl__keys_u_of (double a, double b, double s, double guess,
                       double *duds) {
  const spl__xcubic x = xcubic_of(a, b);
  const double tol = 4.0 * DBL_EPSILON * s;  /* x's own rounding, at u ~ s */
  double lo = 0.0, hi = 1.0, u = guess;
  int i;
  if (duds != NULL) *duds = 0.0;
  if (!(s > 0.0)) return 0.0;
  if (!(s < 1.0)) return 1.0;
  if (!(u > 0.0 && u < 1.0)) {
    /* the cubic through the inverse's ends with its end slopes 1 / x'(0)
    ** = 1 / (3a) and 1 / x'(1) = 1 / (3b) */
    const double m0 = 1.0 / x.c1 - 1.0, m1 = 1.0 / (3.0 * b) - 1.0;
    const double r = 1.0 - s;
    u = s + s * r * (r * m0 - s * m1);
    if (!(u > 0.0 && u < 1.0)) u = s;
  }
  for (i = 0; i < MAX_ITER; i++) {
    double f, r;
    const double step = chebyshev_step(&x, u, s, &f, &r);
    if (duds != NULL) *duds = r > 0.0 ? r : 0.0;
    if (fabs(f) <= tol) return u;  /* x(u) = s to rounding */
    if (f < 0.0) lo = u;
    else hi = u;
    if (i < CUBIC_ITER) {
      const double next = u + step;
      if (next > lo && next < hi) {
        /* the error cubes: after a step of 1e-6 the next one (in u, whose
        ** range is [0, 1]), and x's residual, would be below rounding */
        u = next;
        if (fabs(step) <= STEP_DONE) return u;
        continue;
      }
    }
    /* outside the bracket, or too slow (x' near 0: both weights near 1) */
    u = 0.5 * (lo + hi);
    if (hi - lo <= DBL_EPSILON * hi) return u;
  }
  return u;
}


size_t spl__keys_find (const spl_keys *c, double t, spl_keys_cursor *cur) {
  const double *T = SPL__KT(c);
  const size_t last = c->n - 2;
  size_t lo = 0, hi = last + 1;
  if (cur != NULL) {
    const size_t k = cur->seg;
    if (k <= last && T[k] <= t) {
      if (t < T[k + 1]) return k;
      if (k < last && t < T[k + 2]) {
        cur->du = 0.0;  /* the solve it remembers is another segment's */
        return cur->seg = k + 1;
      }
    }
  }
  if (t >= T[last + 1]) lo = last;
  else
    while (hi - lo > 1) {  /* T[lo] <= t < T[hi] */
      const size_t mid = lo + (hi - lo) / 2;
      if (T[mid] <= t) lo = mid;
      else hi = mid;
    }
  if (cur != NULL && cur->seg != lo) {
    cur->seg = lo;
    cur->du = 0.0;
  }
  return lo;
}


/* The four Bezier values of coordinate j of segment k: y0 .. y3. */
static ON_PATH void bezier_of (const spl_keys *c, size_t k, size_t j,
                               double dt, double y[4]) {
  const size_t d = c->d;
  const double *V = SPL__KV(c);
  y[0] = V[k * d + j];
  y[3] = V[(k + 1) * d + j];
  y[1] = y[0] + SPL__KWOUT(c)[k] * dt * SPL__KSOUT(c)[k * d + j];
  y[2] = y[3] - SPL__KWIN(c)[k + 1] * dt * SPL__KSIN(c)[(k + 1) * d + j];
}


/* The power form of a Bezier's values y0..y3 in u: p[0] + u (p[1] + ...). */
static void power_of (const double y[4], double p[4]) {
  p[0] = y[0];
  p[1] = 3.0 * (y[1] - y[0]);
  p[2] = 3.0 * (y[2] - 2.0 * y[1] + y[0]);
  p[3] = y[3] - y[0] + 3.0 * (y[1] - y[2]);
}


/* The order-th derivative with respect to t, from those of y and x with
** respect to u (x in units of dt): the chain rule, dv/dt = y' / (dt x'),
** d2v/dt2 = (y'' x' - y' x'') / (dt^2 x'^3). Where x' = 0 (both weights 1,
** at u = 1/2) the slope is vertical: infinite with y's sign, 0 where y'
** vanishes too. */
static double by_t (int order, double y1, double y2, double x1, double x2,
                    double dt) {
  if (x1 == 0.0) return y1 == 0.0 ? 0.0 : copysign(HUGE_VAL, y1);
  if (order == 1) return y1 / (dt * x1);
  return (y2 * x1 - y1 * x2) / (dt * dt * x1 * x1 * x1);
}


/* The Bezier parameter of a weighted segment k at s, from the cursor's
** anchor: a solve in the same segment within ANCHOR_REACH of s, whose
** Taylor polynomial of degree 2 for the inverse is the first guess. One
** Chebyshev step from it, with no bracket, when that step is small enough
** to have reached rounding (spl__keys_u_of's test); else that function's
** loop from the guess, whose answer becomes the anchor. The anchor stays
** put while it serves, so that consecutive calls do not wait for each
** other's answers (each guess depends on the anchor alone). */
static ON_PATH double u_at (const spl_keys *c, size_t k, double s,
                            spl_keys_cursor *cur) {
  const double a = SPL__KWOUT(c)[k], b = SPL__KWIN(c)[k + 1];
  double du, u, ds, guess = -1.0;
  if (cur == NULL) return spl__keys_u_of(a, b, s, -1.0, NULL);
  ds = s - cur->s;
  if (cur->du > 0.0) {
    guess = cur->u + ds * (cur->du + 0.5 * ds * cur->d2u);
    if (fabs(ds) <= ANCHOR_REACH && s > 0.0 && guess > 0.0 && guess < 1.0) {
      const spl__xcubic x = xcubic_of(a, b);
      double f, r;
      const double step = chebyshev_step(&x, guess, s, &f, &r);
      const double next = guess + step;
      if (fabs(f) <= 4.0 * DBL_EPSILON * s) return guess;
      if (r > 0.0 && fabs(step) <= STEP_DONE && next > 0.0 && next < 1.0)
        return next;
    }
  }
  u = spl__keys_u_of(a, b, s, guess, &du);
  cur->s = s;
  cur->u = u;
  cur->du = du;  /* u'(s) = 1 / x'(u), u''(s) = -x''(u) u'(s)^3 */
  cur->d2u = -(6.0 - 12.0 * a - 6.0 * b + 6.0 * u * (3.0 * a + 3.0 * b - 2.0))
             * du * du * du;
  return u;
}


/* A weighted segment k at t, order 0..2, into out[d]: out of line, so
** that the Hermite segments' straight path saves no registers for it. */
static OFF_PATH void weighted_at (const spl_keys *c, size_t k, double t,
                                  int order, double *out,
                                  spl_keys_cursor *cur) {
  const size_t d = c->d;
  const double *T = SPL__KT(c);
  const double dt = T[k + 1] - T[k];
  const double a = SPL__KWOUT(c)[k], b = SPL__KWIN(c)[k + 1];
  const double u = u_at(c, k, (t - T[k]) / dt, cur);
  const double c1 = 3.0 * a, c2 = 3.0 - 6.0 * a - 3.0 * b;
  const double c3 = 3.0 * a + 3.0 * b - 2.0;
  size_t j;
  for (j = 0; j < d; j++) {
    double y[4], p[4];
    bezier_of(c, k, j, dt, y);
    power_of(y, p);
    if (order == 0) out[j] = p[0] + u * (p[1] + u * (p[2] + u * p[3]));
    else
      out[j] = by_t(order, p[1] + u * (2.0 * p[2] + 3.0 * u * p[3]),
                    2.0 * p[2] + 6.0 * u * p[3],
                    c1 + u * (2.0 * c2 + 3.0 * u * c3),
                    2.0 * c2 + 6.0 * u * c3, dt);
  }
}


/* Segment k at t (t_k <= t <= t_{k+1}), order 0..2, into out[d]. */
static ON_PATH void segment_at (const spl_keys *c, size_t k, double t,
                                int order, double *out,
                                spl_keys_cursor *cur) {
  const size_t d = c->d;
  const double *T = SPL__KT(c), *V = SPL__KV(c);
  const int kind = SPL__KKIND(c)[k];
  size_t j;
  if (kind == SPL__SEG_HERMITE) {  /* spl_eval's arithmetic */
    const double dt = T[k + 1] - T[k], ih = 1.0 / dt;
    const double u = ih <= DBL_MAX ? (t - T[k]) * ih : (t - T[k]) / dt;
    const double *m0 = SPL__KSOUT(c) + k * d;
    const double *m1 = SPL__KSIN(c) + (k + 1) * d;
    for (j = 0; j < d; j++) {
      double C[4], v;
      int r;
      spl__ucoeffs1(V[k * d + j], V[(k + 1) * d + j], m0[j], m1[j], dt, C, 1);
      v = spl__ucubic(C, 1, order, u);
      for (r = 0; r < order; r++) v /= dt;
      out[j] = v;
    }
  }
  else if (kind == SPL__SEG_CONSTANT)
    for (j = 0; j < d; j++) out[j] = order == 0 ? V[k * d + j] : 0.0;
  else weighted_at(c, k, t, order, out, cur);
}


/* Inside the keys: t in [t_1, t_n]. */
static void inside (const spl_keys *c, double t, int order, double *out,
                    spl_keys_cursor *cur) {
  const size_t n = c->n, d = c->d;
  const size_t k = spl__keys_find(c, t, cur);
  size_t j;
  segment_at(c, k, t, order, out, cur);
  if (order == 0 && t == SPL__KT(c)[n - 1])  /* the last key, exactly */
    for (j = 0; j < d; j++) out[j] = SPL__KV(c)[(n - 1) * d + j];
}


/* Where a time outside the keys goes under a periodic extrapolation: the
** time inside, the cycle it is in (j, 0 the keys' own), and whether it
** runs backwards (pingpong's odd cycles). */
typedef struct spl__wrap {
  double t;
  double j;
  int back;
} spl__wrap;

static spl__wrap wrap_of (const spl_keys *c, double t, spl_key_extrap e) {
  const double t0 = SPL__KT(c)[0], P = SPL__KT(c)[c->n - 1] - t0;
  spl__wrap w;
  double r = fmod(t - t0, P);
  if (r < 0.0) r += P;
  if (!(r < P)) r = 0.0;  /* rounding up to a whole period */
  w.j = floor((t - t0 - r) / P + 0.5);
  w.back = e == SPL_KEYS_PINGPONG && fmod(w.j, 2.0) != 0.0;
  w.t = w.back ? SPL__KT(c)[c->n - 1] - r : t0 + r;
  return w;
}


static OFF_PATH void outside (const spl_keys *c, double t, int order,
                              double *out, spl_keys_cursor *cur) {
  const size_t n = c->n, d = c->d;
  const int last = t > SPL__KT(c)[n - 1];
  const spl_key_extrap e = last ? c->post : c->pre;
  const size_t i = last ? n - 1 : 0;
  const double *v = SPL__KV(c) + i * d;
  size_t j;
  if (e == SPL_KEYS_CONSTANT || e == SPL_KEYS_LINEAR) {
    const double *m = (last ? SPL__KSIN(c) : SPL__KSOUT(c)) + i * d;
    const int flat = e == SPL_KEYS_CONSTANT
                     || (!last && SPL__KMOUT(c)[0] == SPL_KEY_CONSTANT);
    for (j = 0; j < d; j++) {
      if (order == 0) out[j] = v[j] + (flat ? 0.0 : m[j] * (t - SPL__KT(c)[i]));
      else out[j] = order == 1 && !flat ? m[j] : 0.0;
    }
    return;
  }
  {
    const spl__wrap w = wrap_of(c, t, e);
    inside(c, w.t, order, out, cur);
    if (w.back && order == 1)
      for (j = 0; j < d; j++) out[j] = -out[j];
    if (e == SPL_KEYS_CYCLE_OFFSET && order == 0)
      for (j = 0; j < d; j++)
        out[j] += w.j * (SPL__KV(c)[(n - 1) * d + j] - SPL__KV(c)[j]);
  }
}


static void eval_at (const spl_keys *c, double t, int order, double *out,
                     spl_keys_cursor *cur) {
  if (t >= SPL__KT(c)[0] && t <= SPL__KT(c)[c->n - 1])
    inside(c, t, order, out, cur);
  else
    outside(c, t, order, out, cur);
}


static OFF_PATH spl_code check_call (const spl_keys *c, int order,
                                     const void *out, spl_status *st) {
  spl_code rc = spl__keys_check(c, st);
  if (rc != SPL_OK) return rc;
  if (order < 0 || order > 2)
    return spl__fail(st, SPL_EARG,
                     spl__at_value(SPL_FIELD_ORDER, SPL_ITEM_NONE, 0,
                                   SPL_NO_COORD, order), NULL,
                     "derivative order must be 0..2 (got %d)", order);
  return spl__need(out, SPL_FIELD_OUTPUT, "out", st);
}


static spl_code check_t (double t, spl_status *st) {
  if (isfinite(t)) return SPL_OK;
  return spl__fail(st, SPL_EDOMAIN,
                   spl__at_value(SPL_FIELD_T, SPL_ITEM_NONE, 0, SPL_NO_COORD,
                                 t), NULL, "t is not finite (%g)", t);
}


/* spl_keys_eval off its straight path: every check, then any t. */
static OFF_PATH spl_code eval_checked (const spl_keys *c, double t,
                                       int order, double *out,
                                       spl_keys_cursor *cur, spl_status *st) {
  spl_code rc = check_call(c, order, out, st);
  if (rc == SPL_OK) rc = check_t(t, st);
  if (rc != SPL_OK) return rc;
  eval_at(c, t, order, out, cur);
  return SPL_OK;
}


spl_code spl_keys_eval (const spl_keys *c, double t, int order, double *out,
                        spl_keys_cursor *cur, spl_status *st) {
  /* the common call, a value in the cursor's segment, straight through */
  if (c != NULL && c->magic == SPL__KEYS_MAGIC && c->solved && order == 0
      && out != NULL && cur != NULL && cur->seg + 1 < c->n) {
    const double *T = SPL__KT(c);
    if (T[cur->seg] <= t && t < T[cur->seg + 1]) {
      segment_at(c, cur->seg, t, 0, out, cur);
      return SPL_OK;
    }
  }
  return eval_checked(c, t, order, out, cur, st);
}


spl_code spl_keys_eval_many (const spl_keys *c, const double *ts, size_t m,
                             int order, double *out, spl_keys_cursor *cur,
                             spl_status *st) {
  spl_keys_cursor own = SPL_KEYS_CURSOR_INIT;
  spl_code rc = check_call(c, order, out, st);
  size_t i;
  if (rc == SPL_OK && m > 0) rc = spl__need(ts, SPL_FIELD_T, "ts", st);
  if (rc != SPL_OK) return rc;
  if (cur == NULL) cur = &own;
  for (i = 0; i < m; i++) {
    const double t = ts[i];
    const double *T = SPL__KT(c);
    if (cur->seg + 1 < c->n && T[cur->seg] <= t && t < T[cur->seg + 1]) {
      /* the cursor's segment: no search (a stale cursor's is checked) */
      segment_at(c, cur->seg, t, order, out + i * c->d, cur);
      continue;
    }
    if (check_t(ts[i], st) != SPL_OK) {
      if (st != NULL) st->item = SPL_ITEM_ELEMENT, st->index = i;
      return SPL_EDOMAIN;
    }
    eval_at(c, ts[i], order, out + i * c->d, cur);
  }
  return SPL_OK;
}


/* ------------------------------------------------------------------ range */

static void widen (double *lo, double *hi, const double *v, size_t d,
                   double shift_by, const double *shift) {
  size_t j;
  for (j = 0; j < d; j++) {
    const double x = v[j] + (shift ? shift_by * shift[j] : 0.0);
    if (x < lo[j]) lo[j] = x;
    if (x > hi[j]) hi[j] = x;
  }
}


/* Every value of the curve over [a, b] inside the keys, shifted by j
** times shift (NULL: none), into lo/hi: the ends, and where each segment's
** derivative in u vanishes (x is monotone, so u's range is t's). */
static void range_inside (const spl_keys *c, double a, double b, double j,
                          const double *shift, double *lo, double *hi) {
  const size_t d = c->d;
  const double *T = SPL__KT(c);
  double v[64];
  size_t k, i, ka, kb;
  eval_at(c, a, 0, v, NULL);
  widen(lo, hi, v, d, j, shift);
  eval_at(c, b, 0, v, NULL);
  widen(lo, hi, v, d, j, shift);
  ka = spl__keys_find(c, a, NULL);
  kb = spl__keys_find(c, b, NULL);
  for (k = ka; k <= kb; k++) {
    const double dt = T[k + 1] - T[k];
    const double ta = a > T[k] ? a : T[k], tb = b < T[k + 1] ? b : T[k + 1];
    double ua, ub;
    if (!(ta < tb)) continue;
    if (SPL__KKIND(c)[k] == SPL__SEG_CONSTANT) {
      widen(lo, hi, SPL__KV(c) + k * d, d, j, shift);
      continue;
    }
    ua = (ta - T[k]) / dt;
    ub = (tb - T[k]) / dt;
    if (SPL__KKIND(c)[k] == SPL__SEG_WEIGHTED) {
      ua = spl__keys_u_of(SPL__KWOUT(c)[k], SPL__KWIN(c)[k + 1], ua, -1.0,
                           NULL);
      ub = spl__keys_u_of(SPL__KWOUT(c)[k], SPL__KWIN(c)[k + 1], ub, -1.0,
                           NULL);
    }
    for (i = 0; i < d; i++) {
      double y[4], p[4], dp[3], roots[2];
      int r, nr;
      bezier_of(c, k, i, dt, y);
      power_of(y, p);  /* the Hermite segment's Bezier is the same cubic */
      dp[0] = p[1];
      dp[1] = 2.0 * p[2];
      dp[2] = 3.0 * p[3];
      nr = spl__poly_roots(dp, 2, ua, ub, roots);
      for (r = 0; r < nr; r++) {
        const double x = spl__poly_at(p, 3, roots[r])
                         + (shift ? j * shift[i] : 0.0);
        if (x < lo[i]) lo[i] = x;
        if (x > hi[i]) hi[i] = x;
      }
    }
  }
}


/* [a, b] beyond one end (a periodic extrapolation e): cycle by cycle,
** the partial cycles at either end and the whole ones between, whose
** ranges are the keys' own shifted by a multiple of the offset (so the
** first and last whole cycles bound them all). */
static void range_wrapped (const spl_keys *c, double a, double b,
                           spl_key_extrap e, double *lo, double *hi,
                           double *delta) {
  const size_t n = c->n, d = c->d;
  const double *T = SPL__KT(c);
  const spl__wrap wa = wrap_of(c, a, e), wb = wrap_of(c, b, e);
  const double *shift = NULL;
  size_t j;
  if (e == SPL_KEYS_CYCLE_OFFSET) {
    for (j = 0; j < d; j++) delta[j] = SPL__KV(c)[(n - 1) * d + j]
                                       - SPL__KV(c)[j];
    shift = delta;
  }
  if (wa.j == wb.j) {
    if (wa.back) range_inside(c, wb.t, wa.t, wa.j, shift, lo, hi);
    else range_inside(c, wa.t, wb.t, wa.j, shift, lo, hi);
    return;
  }
  /* the rest of a's cycle and the start of b's */
  if (wa.back) range_inside(c, T[0], wa.t, wa.j, shift, lo, hi);
  else range_inside(c, wa.t, T[n - 1], wa.j, shift, lo, hi);
  if (wb.back) range_inside(c, wb.t, T[n - 1], wb.j, shift, lo, hi);
  else range_inside(c, T[0], wb.t, wb.j, shift, lo, hi);
  if (wb.j - wa.j >= 2) {
    range_inside(c, T[0], T[n - 1], wa.j + 1, shift, lo, hi);
    range_inside(c, T[0], T[n - 1], wb.j - 1, shift, lo, hi);
  }
}


/* [a, b] beyond one end, as its extrapolation makes it. */
static void range_outside (const spl_keys *c, double a, double b, int last,
                           double *lo, double *hi, double *scratch) {
  const spl_key_extrap e = last ? c->post : c->pre;
  if (e == SPL_KEYS_CONSTANT || e == SPL_KEYS_LINEAR) {  /* the ends */
    eval_at(c, a, 0, scratch, NULL);
    widen(lo, hi, scratch, c->d, 0.0, NULL);
    eval_at(c, b, 0, scratch, NULL);
    widen(lo, hi, scratch, c->d, 0.0, NULL);
  }
  else range_wrapped(c, a, b, e, lo, hi, scratch);
}


spl_code spl_keys_range (const spl_keys *c, double t0, double t1,
                         double *lo, double *hi, spl_status *st) {
  spl_code rc = spl__keys_check(c, st);
  double scratch[64], first, last;
  size_t j;
  if (rc == SPL_OK) rc = spl__need(lo, SPL_FIELD_OUTPUT, "lo", st);
  if (rc == SPL_OK) rc = spl__need(hi, SPL_FIELD_OUTPUT, "hi", st);
  if (rc != SPL_OK) return rc;
  if (c->d > 64)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_SHAPE, SPL_ITEM_NONE, 0),
                     NULL, "range needs d <= 64 (got %lu)",
                     (unsigned long)c->d);
  if (!isfinite(t0) || !isfinite(t1) || t0 > t1)
    return spl__fail(st, SPL_EDOMAIN,
                     spl__at_value(SPL_FIELD_RANGE, SPL_ITEM_NONE, 0,
                                   SPL_NO_COORD, isfinite(t0) ? t1 : t0),
                     NULL, "the range must be finite with t0 <= t1 (got "
                     "%.17g, %.17g)", t0, t1);
  eval_at(c, t0, 0, lo, NULL);
  for (j = 0; j < c->d; j++) hi[j] = lo[j];
  first = SPL__KT(c)[0];
  last = SPL__KT(c)[c->n - 1];
  if (t0 < first)
    range_outside(c, t0, t1 < first ? t1 : first, 0, lo, hi, scratch);
  if (t1 > last)
    range_outside(c, t0 > last ? t0 : last, t1, 1, lo, hi, scratch);
  if (t0 <= last && t1 >= first)
    range_inside(c, t0 > first ? t0 : first, t1 < last ? t1 : last, 0.0,
                 NULL, lo, hi);
  return SPL_OK;
}
