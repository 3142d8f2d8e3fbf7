/*
** spl_keys_eval.c -- evaluating a keyframe curve: the segment that holds
** t, the Bezier parameter u with x(u) = t, the value and derivatives of
** that segment, extrapolation, and the exact range. Reads the block only.
**
** A segment with both weights 1/3 has x(u) linear: it is the Hermite
** segment with its two slopes, evaluated as spl_eval evaluates one (the
** u-form of spl_segment.h), with no solve. Any other segment solves x(u) =
** t from a first guess that depends on the segment and t alone (a series
** about the middle of the eighth of the segment that holds t, which a
** cursor keeps: part_of), with spl__keys_u_of's bracketed loop behind it,
** and evaluates the Bezier's value in power form.
*/
#include <float.h>
#include <math.h>

#include "spl_keys.h"
#include "spl_poly.h"
#include "spl_segment.h"


#define MAX_ITER 100
#define CUBIC_ITER 8  /* then bisection alone */
#define STEP_DONE 1e-6  /* a Chebyshev step this small leaves rounding */
/* A weighted segment is cut into PARTS parts of equal length in u; the
** first guess of a solve is the inverse's Taylor polynomial of degree
** GUESS_DEG about the middle of the part that holds s, off by about
** |u^(7)| h^7 / 7! for the part's half-width h in s: one step finishes
** nearly always (in make bench's sweep of weights 0.1 .. 0.9, all but 1
** call in 30). Fewer, longer parts leave worse guesses (the inverse's
** series converges slowly where x' changes fast); more cost more changes
** of part in a sweep, each a reversion below. */
#define PARTS 8
#define GUESS_DEG 6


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
** cubic like Halley's, with the reciprocal alone, written so that few
** products wait for the division. Sets *f to x(u) - s and *r to 1 / x'(u)
** (the one division of a step). */
static ON_PATH double chebyshev_step (const spl__xcubic *x, double u,
                                      double s, double *f, double *r) {
  const double d1 = (x->c1 + u * (2.0 * x->c2)) + (u * u) * (3.0 * x->c3);
  const double q = 0.5 * (2.0 * x->c2 + 6.0 * u * x->c3);  /* x'' / 2 */
  double newton;
  *f = u * (x->c1 + u * (x->c2 + u * x->c3)) - s;
  *r = 1.0 / d1;
  newton = *f * *r;
  return -newton * (1.0 + newton * (q * *r));
}


/* The cubic through the inverse's ends with its end slopes 1 / x'(0) = 1
** / (3a) and 1 / x'(1) = 1 / (3b), for s in (0, 1): inside (0, 1). */
static double cold_guess (const spl__xcubic *x, double b, double s) {
  const double m0 = 1.0 / x->c1 - 1.0, m1 = 1.0 / (3.0 * b) - 1.0;
  const double r = 1.0 - s;
  const double u = s + s * r * (r * m0 - s * m1);
  return u > 0.0 && u < 1.0 ? u : s;
}


double spl__keys_u_of (double a, double b, double s, double guess) {
  const spl__xcubic x = xcubic_of(a, b);
  const double tol = 4.0 * DBL_EPSILON * s;  /* x's own rounding, at u ~ s */
  double lo = 0.0, hi = 1.0, u = guess;
  int i;
  if (!(s > 0.0)) return 0.0;
  if (!(s < 1.0)) return 1.0;
  if (!(u > 0.0 && u < 1.0)) u = cold_guess(&x, b, s);
  for (i = 0; i < MAX_ITER; i++) {
    double f, r;
    const double step = chebyshev_step(&x, u, s, &f, &r);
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
      if (k < last && t < T[k + 2]) return cur->seg = k + 1;
    }
  }
  if (t >= T[last + 1]) lo = last;
  else
    while (hi - lo > 1) {  /* T[lo] <= t < T[hi] */
      const size_t mid = lo + (hi - lo) / 2;
      if (T[mid] <= t) lo = mid;
      else hi = mid;
    }
  if (cur != NULL) cur->seg = lo;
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


/* A solve's answer u0 + du: where the last step started, and that step
** (0 when u0 is the answer). */
typedef struct spl__at_u {
  double u0, du;
} spl__at_u;


static ON_PATH double x_at (const spl__xcubic *x, double u) {
  return u * (x->c1 + u * (x->c2 + u * x->c3));
}


/* The part of segment (a, b: x; t0, dt) that holds s in (0, 1), found
** from part j (any; -1: none) by walking, into the cursor with its first
** guess: the inverse's Taylor polynomial of degree GUESS_DEG about the
** part's middle u0, s0 = x(u0). With x(u0 + e) = s0 + X1 e + X2 e^2 + X3
** e^3 (exactly: x is a cubic), its coefficients are series reversion's
** (Abramowitz and Stegun 3.6.25, with X4.. = 0), in powers of t - tm, tm
** = t0 + s0 dt, so that a call neither divides by dt nor waits for t_k
** before it. All a function of a, b, t0, dt and the part alone: the same
** whichever call makes it. */
static OFF_PATH void part_of (spl_keys_cursor *cur, const spl__xcubic *x,
                              double a, double b, double t0, double dt,
                              double s, int j) {
  double lo, hi;
  if (j < 0 || j >= PARTS) j = (int)(cold_guess(x, b, s) * PARTS);
  if (j >= PARTS) j = PARTS - 1;
  lo = j == 0 ? 0.0 : x_at(x, (double)j / PARTS);
  hi = j == PARTS - 1 ? 1.0 : x_at(x, (double)(j + 1) / PARTS);
  while (s < lo) {  /* x is increasing: the walks end */
    hi = lo;
    lo = --j == 0 ? 0.0 : x_at(x, (double)j / PARTS);
  }
  while (s >= hi) {
    lo = hi;
    hi = ++j == PARTS - 1 ? 1.0 : x_at(x, (double)(j + 1) / PARTS);
  }
  {
    const double u0 = (j + 0.5) / PARTS;
    const double X1 = x->c1 + u0 * (2.0 * x->c2 + 3.0 * u0 * x->c3);
    const double X2 = x->c2 + 3.0 * u0 * x->c3, X3 = x->c3;
    const double r = 1.0 / X1, idt = 1.0 / dt;
    const double q = r * idt, q2 = q * q, q4 = q2 * q2;  /* per unit of t */
    const double r2 = r * r, X22 = X2 * X2;
    double *g = cur->guess;
    g[0] = u0;
    g[1] = q;
    g[2] = -X2 * (r * q2);
    g[3] = (2.0 * X22 - X1 * X3) * (r2 * (q2 * q));
    g[4] = 5.0 * X2 * (X1 * X3 - X22) * ((r2 * r) * q4);
    g[5] = (3.0 * X1 * X1 * X3 * X3 + 14.0 * X22 * X22
            - 21.0 * X1 * X22 * X3) * ((r2 * r2) * (q4 * q));
    g[6] = 14.0 * X2 * (6.0 * X1 * X22 * X3 - 2.0 * X1 * X1 * X3 * X3
                        - 3.0 * X22 * X22) * ((r2 * r2 * r) * (q4 * q2));
    cur->tm = t0 + x_at(x, u0) * dt;
  }
  cur->part = j;
  cur->a = a;
  cur->b = b;
  cur->t0 = t0;
  cur->dt = dt;
  cur->lo = lo;
  cur->hi = hi;
}


/* The Bezier parameter at s = (t - t_k) / dt, from the first guess g (in
** powers of e = t - tm) of the part that holds s: one Chebyshev step with
** no bracket, when that step is small enough to have reached rounding
** (spl__keys_u_of's test), else a second from there. 1 and the answer in
** at (the step apart: the value's Taylor polynomial in it is shorter to
** wait for than u); else 0 and in at->u0 where spl__keys_u_of is to start.
** The guess waits for t alone, not for the division by dt, and depends on
** no earlier call's answer, so that consecutive calls overlap. */
static ON_PATH int part_steps (const spl__xcubic *x, const double *g,
                               double e, double s, spl__at_u *at) {
  const double e2 = e * e;  /* Estrin's grouping: few products wait */
  double guess = ((g[0] + e * g[1]) + e2 * (g[2] + e * g[3]))
                 + (e2 * e2) * ((g[4] + e * g[5]) + e2 * g[6]);
  int i;
  for (i = 0; i < 2; i++) {
    double f, r;
    const double step = chebyshev_step(x, guess, s, &f, &r);
    const double next = guess + step;
    if (!(r > 0.0 && next > 0.0 && next < 1.0)) break;
    if (fabs(step) <= STEP_DONE) {
      at->u0 = guess;
      at->du = step;
      return 1;
    }
    guess = next;  /* the guess was off by more: a second step */
  }
  at->u0 = guess;
  return 0;
}


/* The value of the power form p at u0 + du, |du| <= STEP_DONE: its
** Taylor polynomial about u0, of which only the last two products wait
** for du (the cubic term is below rounding). */
static ON_PATH double value_at (const double p[4], const spl__at_u *at) {
  const double u0 = at->u0, du = at->du;
  const double y0 = (p[0] + u0 * p[1]) + (u0 * u0) * (p[2] + u0 * p[3]);
  const double y1 = p[1] + u0 * (2.0 * p[2] + 3.0 * u0 * p[3]);
  const double y2 = p[2] + 3.0 * u0 * p[3];  /* y'' / 2 */
  return y0 + du * (y1 + du * y2);
}


/* Weighted segment k (x, dt) at at, order 0..2, into out[d]. */
static ON_PATH void weighted_out (const spl_keys *c, size_t k,
                                  const spl__xcubic *x, double dt,
                                  int order, const spl__at_u *at,
                                  double *out) {
  const double u = at->u0 + at->du;
  size_t j;
  for (j = 0; j < c->d; j++) {
    double y[4], p[4];
    bezier_of(c, k, j, dt, y);
    power_of(y, p);
    if (order == 0) out[j] = value_at(p, at);
    else
      out[j] = by_t(order, p[1] + u * (2.0 * p[2] + 3.0 * u * p[3]),
                    2.0 * p[2] + 6.0 * u * p[3],
                    x->c1 + u * (2.0 * x->c2 + 3.0 * u * x->c3),
                    2.0 * x->c2 + 6.0 * u * x->c3, dt);
  }
}


/* A weighted segment k at t, order 0..2, into out[d], when the cursor
** holds the part of t and a step or two finish: 1; else 0 and out
** untouched. It calls nothing (the call a sweep makes nearly every time
** needs no registers saved for one). */
static ON_PATH int weighted_fast (const spl_keys *c, size_t k, double t,
                                   int order, double *out,
                                   const spl_keys_cursor *cur) {
  const double *T = SPL__KT(c);
  const double dt = T[k + 1] - T[k], s = (t - T[k]) / dt;
  const double a = SPL__KWOUT(c)[k], b = SPL__KWIN(c)[k + 1];
  const spl__xcubic x = xcubic_of(a, b);
  spl__at_u at;
  if (!(cur->a == a && cur->b == b && cur->t0 == T[k] && cur->dt == dt
        && cur->lo <= s && s < cur->hi && s > 0.0)
      || !part_steps(&x, cur->guess, t - cur->tm, s, &at))
    return 0;
  weighted_out(c, k, &x, dt, order, &at, out);
  return 1;
}


/* A weighted segment k at t, order 0..2, into out[d]: the part of s found
** (into the cursor, or one of our own), the steps from its guess, and
** spl__keys_u_of's loop where they do not finish. Each is a function of
** the segment and t alone, and weighted_fast's are the same: the same
** bits whatever the cursor held. */
static OFF_PATH void weighted_at (const spl_keys *c, size_t k, double t,
                                  int order, double *out,
                                  spl_keys_cursor *cur) {
  static const spl_keys_cursor none = SPL_KEYS_CURSOR_INIT;
  const double *T = SPL__KT(c);
  const double dt = T[k + 1] - T[k], s = (t - T[k]) / dt;
  const double a = SPL__KWOUT(c)[k], b = SPL__KWIN(c)[k + 1];
  const spl__xcubic x = xcubic_of(a, b);
  spl_keys_cursor own;
  spl__at_u at;
  at.u0 = s > 0.0 ? 1.0 : 0.0;
  at.du = 0.0;
  if (s > 0.0 && s < 1.0) {
    if (cur == NULL) {
      own = none;
      cur = &own;
    }
    if (!(cur->a == a && cur->b == b && cur->t0 == T[k] && cur->dt == dt))
      part_of(cur, &x, a, b, T[k], dt, s, -1);
    else if (!(cur->lo <= s && s < cur->hi))
      part_of(cur, &x, a, b, T[k], dt, s, cur->part);
    if (!part_steps(&x, cur->guess, t - cur->tm, s, &at)) {
      at.u0 = spl__keys_u_of(a, b, s, at.u0);
      at.du = 0.0;
    }
  }
  weighted_out(c, k, &x, dt, order, &at, out);
}


/* A weighted segment k at t, order 0..2, into out[d]. */
static ON_PATH void weighted (const spl_keys *c, size_t k, double t,
                              int order, double *out, spl_keys_cursor *cur) {
  if (cur == NULL || !weighted_fast(c, k, t, order, out, cur))
    weighted_at(c, k, t, order, out, cur);
}


/* The same out of line, so that the Hermite segments' straight path saves
** no registers for it. */
static OFF_PATH void weighted_call (const spl_keys *c, size_t k, double t,
                                    int order, double *out,
                                    spl_keys_cursor *cur) {
  weighted(c, k, t, order, out, cur);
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
  else weighted_call(c, k, t, order, out, cur);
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


/* spl_keys_eval's common call in a segment that is not Hermite's, a
** value in the cursor's segment: with spl_keys_eval's arguments, so that
** it reaches it by a jump and its Hermite segments' straight path saves
** no registers for this one. */
static OFF_PATH spl_code eval_other (const spl_keys *c, double t, int order,
                                     double *out, spl_keys_cursor *cur,
                                     spl_status *st) {
  (void)st;
  if (SPL__KKIND(c)[cur->seg] == SPL__SEG_WEIGHTED)
    weighted(c, cur->seg, t, order, out, cur);
  else segment_at(c, cur->seg, t, order, out, cur);
  return SPL_OK;
}


spl_code spl_keys_eval (const spl_keys *c, double t, int order, double *out,
                        spl_keys_cursor *cur, spl_status *st) {
  /* the common call, a value in the cursor's segment, straight through */
  if (c != NULL && c->magic == SPL__KEYS_MAGIC && c->solved && order == 0
      && out != NULL && cur != NULL && cur->seg + 1 < c->n) {
    const double *T = SPL__KT(c);
    if (T[cur->seg] <= t && t < T[cur->seg + 1]) {
      if (SPL__KKIND(c)[cur->seg] != SPL__SEG_HERMITE)
        return eval_other(c, t, order, out, cur, st);  /* a jump */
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
      ua = spl__keys_u_of(SPL__KWOUT(c)[k], SPL__KWIN(c)[k + 1], ua, -1.0);
      ub = spl__keys_u_of(SPL__KWOUT(c)[k], SPL__KWIN(c)[k + 1], ub, -1.0);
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
