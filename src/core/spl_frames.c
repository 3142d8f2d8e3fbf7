/*
** spl_frames.c -- frames along a curve: rotation-minimising frames by
** double reflection (W. Wang, B. Juttler, D. Zheng, Y. Liu, "Computation
** of rotation minimizing frames", ACM TOG 27(1), 2008, section 4), a roll
** angle about the tangent, an up mode, and frames that close on a
** periodic curve. docs/math.md, "Frames: roll, up and closing".
**
** A frame is (T, N, B): the unit tangent, the normal and the binormal
** T x N. For d = 2 the normal is the left normal and B is (0, 0, 1). For
** d = 3:
** - RMF: the first normal is given (or the Frenet normal there, or any
**   perpendicular) and carried from one sample to the next by two
**   reflections: in the plane bisecting the chord, then in the one that
**   takes the reflected tangent to the next tangent.
** - Closing (periodic curves, the default there): after one loop the RMF
**   normal differs from the first by an angle phi about the tangent; a
**   roll of phi s / L (s the arc length from the first sample, L the
**   loop's) is added, so the last frame is the first.
** - Up: the normal is up made perpendicular to the tangent; where that
**   leaves less than SPL__UP_MIN of up (the tangent parallel to it) the
**   frame is carried from the last good one by double reflection.
** - Roll: an angle a turns N into cos(a) N + sin(a) B (right-handed about
**   T), from a 1-D spline of angles over the curve's parameter and/or one
**   angle per frame.
*/
#include <math.h>
#include <string.h>

#include "spl_detmath.h"
#include "spl_frames.h"
#include "spl_geometry.h"
#include "spl_index.h"
#include "spl_vec.h"

#define SPL__UP_MIN 1e-6     /* |up - (up . T) T| / |up| below this: parallel */
#define TABLE_MAGIC 1179797069.0  /* the first double of a frame table */
#define TABLE_HEAD 4              /* magic, n, phi, closing */
#define STEP_TURN 0.01            /* the table's tangent turn per step */
#define MAX_STEPS 1024.0          /* the table's most steps per segment */


/*
** {======================================================
** One frame's base: point and tangent
** =======================================================
*/

/* f's t, point and unit tangent at t (padded to 3 with zeros). Where the
** curve stands still the tangent is the direction of the first nonzero
** higher derivative (the one-sided limit at a cusp), else prev (if not
** NULL), else (1, 0, 0): never NaN. */
static void base_at (const spl_spline *s, double t, const double *prev,
                     spl_pose *f, spl_cursor *cur) {
  const size_t d = s->d;
  double D[4 * 3], v[3];
  size_t j;
  int o;
  memset(f, 0, sizeof *f);
  f->t = t;
  spl_eval_upto(s, t, 3, D, cur, NULL);  /* t is finite: cannot fail */
  for (j = 0; j < d; j++) f->point[j] = D[j];
  for (o = 1; o <= 3; o++) {
    v[0] = D[o * d];
    v[1] = D[o * d + 1];
    v[2] = d == 3 ? D[o * d + 2] : 0.0;
    if (spl__unit3(v, f->tangent) > 0.0) return;
  }
  if (prev != NULL) memcpy(f->tangent, prev, sizeof f->tangent);
  else f->tangent[0] = 1.0;
}


/* The Frenet normal at the base f (t): B = unit(P' x P''), N = B x T; or,
** on a straight stretch, e made perpendicular to T (e the x axis, or the y
** axis when T is near x). */
static void default_normal (const spl_spline *s, const spl_pose *f,
                            double *r) {
  double D[3 * 3], b[3], B[3] = {0.0, 0.0, 1.0};
  spl_eval_upto(s, f->t, 2, D, NULL, NULL);
  spl__cross3(D + 3, D + 6, b);
  if (spl__unit3(D + 3, B) > 0.0 && spl__unit3(b, B) > 0.0) {
    spl__cross3(B, f->tangent, r);
    return;
  }
  {
    const double *t = f->tangent;
    double e[3] = {0.0, 0.0, 0.0};
    if (fabs(t[0]) < 0.9) e[0] = 1.0; else e[1] = 1.0;
    spl__axpy3(e, -spl__dot3(e, t), t, e);
    spl__unit3(e, r);
  }
}


/* The double reflection: the normal r at frame a carried to frame b. */
static void reflect (const spl_pose *a, const spl_pose *b, double *r) {
  double v1[3], rL[3], tL[3], v2[3], c1, c2;
  spl__axpy3(b->point, -1.0, a->point, v1);
  c1 = spl__dot3(v1, v1);
  memcpy(rL, r, sizeof rL);
  memcpy(tL, a->tangent, sizeof tL);
  if (c1 > 0.0) {
    spl__axpy3(r, -2.0 / c1 * spl__dot3(v1, r), v1, rL);
    spl__axpy3(a->tangent, -2.0 / c1 * spl__dot3(v1, a->tangent), v1, tL);
  }
  spl__axpy3(b->tangent, -1.0, tL, v2);
  c2 = spl__dot3(v2, v2);
  if (c2 > 0.0) spl__axpy3(rL, -2.0 / c2 * spl__dot3(v2, rL), v2, r);
  else memcpy(r, rL, sizeof rL);
}


/* The normal up made perpendicular to T, into r; 0 where T is parallel to
** up (nothing usable left). */
static int up_normal (const double *up, const double *T, double *r) {
  double p[3];
  spl__axpy3(up, -spl__dot3(up, T), T, p);
  if (!(sqrt(spl__dot3(p, p)) >= SPL__UP_MIN * sqrt(spl__dot3(up, up))))
    return 0;
  spl__unit3(p, r);
  return 1;
}


/* f's normal r turned by a about its tangent; then its binormal. */
static void finish (spl_pose *f, const double *r, double a) {
  double B[3];
  spl__cross3(f->tangent, r, B);
  if (a != 0.0) {
    const double c = spl__cos(a), sn = spl__sin(a);
    f->normal[0] = c * r[0] + sn * B[0];
    f->normal[1] = c * r[1] + sn * B[1];
    f->normal[2] = c * r[2] + sn * B[2];
    spl__cross3(f->tangent, f->normal, f->binormal);
  }
  else {
    memcpy(f->normal, r, sizeof f->normal);
    memcpy(f->binormal, B, sizeof f->binormal);
  }
}


/* The signed angle about T0 that takes n (a normal of tangent T1, first
** turned the shortest way from T1 to T0) to n0. */
static double mismatch (const double *n, const double *T1, const double *n0,
                        const double *T0) {
  double m[3], c[3], w[3];
  const double k = 1.0 + spl__dot3(T1, T0);
  memcpy(m, n, sizeof m);
  if (k > 1e-12) {  /* Rodrigues' minimal rotation from T1 to T0 */
    spl__axpy3(T1, 1.0, T0, w);
    spl__axpy3(m, -spl__dot3(n, T0) / k, w, m);
  }
  spl__cross3(m, n0, c);
  return spl__atan2(spl__dot3(T0, c), spl__dot3(m, n0));
}

/* }====================================================== */


/*
** {======================================================
** Options and arc length
** =======================================================
*/

/* closing asked for and possible: d = 3, RMF, a periodic curve. */
static int closes (const spl_spline *s, const spl_frame_opts *o) {
  return s->d == 3 && o->up == NULL && s->wrap > 0
         && o->closed != SPL_CLOSE_NO;
}


static spl_code check_vec (const double *v, const char *what, spl_field f,
                           spl_status *st) {
  size_t j;
  double n = 0.0;
  for (j = 0; j < 3; j++) {
    if (!isfinite(v[j]))
      return spl__fail(st, SPL_ENONFINITE,
                       spl__at_value(f, SPL_ITEM_NONE, 0, j, v[j]), NULL,
                       "%s: coordinate %zu is not a finite number (%g)", what,
                       j + 1, spl__shown(v[j]));
    n += fabs(v[j]);
  }
  if (n == 0.0)
    return spl__fail(st, SPL_EARG, spl__at(f, SPL_ITEM_NONE, 0), NULL,
                     "%s: the zero vector has no direction", what);
  return SPL_OK;
}


spl_code spl__check_frame_opts (const spl_spline *s, const spl_frame_opts *o,
                                const double *cum, int need_cum,
                                spl_status *st) {
  spl_code rc;
  if ((rc = spl__check_geometry(s, st)) != SPL_OK) return rc;
  if (s->d != 2 && s->d != 3)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_SHAPE, SPL_ITEM_NONE, 0),
                     NULL, "a curve of dimension %zu has no rotation-minimising "
                     "frame (d = 2 or 3)", s->d);
  if (o == NULL) return SPL_OK;
  if (o->closed != SPL_CLOSE_AUTO && o->closed != SPL_CLOSE_NO
      && o->closed != SPL_CLOSE_YES)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_FRAMES, SPL_ITEM_NONE, 0),
                     NULL, "unknown closing %d", (int)o->closed);
  if (s->d == 2 && (o->up || o->roll || o->angles))
    return spl__fail(st, SPL_EARG, spl__at(o->up ? SPL_FIELD_UP
                                           : SPL_FIELD_ROLL, SPL_ITEM_NONE, 0),
                     NULL, "%s needs a 3-D curve (the frames of a 2-D curve "
                     "stay in its plane)", o->up ? "up" : "roll");
  if (o->closed == SPL_CLOSE_YES && s->wrap <= 0)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_FRAMES, SPL_ITEM_NONE, 0),
                     NULL, "closed frames need a closed (periodic) curve");
  if (o->normal && o->up)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_UP, SPL_ITEM_NONE, 0),
                     NULL, "up and normal exclude each other: up makes every "
                     "normal");
  if (s->d == 3 && o->normal
      && (rc = check_vec(o->normal, "normal", SPL_FIELD_NORMAL, st)) != SPL_OK)
    return rc;
  if (o->up && (rc = check_vec(o->up, "up", SPL_FIELD_UP, st)) != SPL_OK)
    return rc;
  if (o->roll) {
    double a, b;
    if ((rc = spl__check_solved(o->roll, st)) != SPL_OK) {
      if (st) st->field = SPL_FIELD_ROLL;
      return rc;
    }
    spl_domain(o->roll, &a, &b);
    if (spl_dim(o->roll) != 1 || a > SPL__KNOTS(s)[0]
        || b < SPL__KNOTS(s)[s->n - 1])
      return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_ROLL, SPL_ITEM_NONE, 0),
                       NULL, "roll: a 1-D spline over the curve's domain [%g, "
                       "%g] expected (got d = %zu over [%g, %g])",
                       SPL__KNOTS(s)[0], SPL__KNOTS(s)[s->n - 1],
                       spl_dim(o->roll), a, b);
  }
  if (need_cum && closes(s, o) && cum == NULL)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_DISTANCE, SPL_ITEM_NONE, 0),
                     NULL, "closed frames need the length table (cum, from "
                     "spl_length_table)");
  return SPL_OK;
}


/* The arc length from T_1 to t (in the domain). */
static double length_to (const spl_spline *s, const double *cum, double t) {
  const double *T = SPL__KNOTS(s);
  size_t k;
  double part = 0.0;
  if (t >= T[s->n - 1]) return cum[s->n - 1];
  if (t <= T[0]) return 0.0;
  k = spl__find_segment(s, t, NULL);
  if (t > T[k]) spl_length(s, T[k], t, &part, NULL);
  return cum[k] + part;
}


/* The roll at t: the spline's and the frame's own angle. */
static double roll_at (const spl_frame_opts *o, double t, size_t i) {
  double a = 0.0;
  if (o->roll) spl_eval(o->roll, t, 0, &a, NULL, NULL);
  if (o->angles) a += o->angles[i];
  return a;
}

/* }====================================================== */


void spl_roll_opts (const spl_spline *s, spl_fit_opts *o) {
  if (o == NULL) return;
  *o = spl_fit_opts_default();
  if (s == NULL) return;
  o->param = SPL_PARAM_KNOTS;
  o->knots = SPL__KNOTS(s);
  if (s->wrap > 0) o->first.kind = o->last.kind = SPL_END_PERIODIC;
}


/*
** {======================================================
** Frames at given parameters
** =======================================================
*/

/* The first normal of the RMF: the given one or the default, made
** perpendicular to the first tangent. */
static spl_code first_normal (const spl_spline *s, const spl_frame_opts *o,
                              const spl_pose *f, double *r,
                              spl_status *st) {
  double ref;
  if (o->normal) memcpy(r, o->normal, 3 * sizeof(double));
  else default_normal(s, f, r);
  ref = spl__dot3(r, r);
  spl__axpy3(r, -spl__dot3(r, f->tangent), f->tangent, r);
  if (spl__dot3(r, r) <= 1e-24 * ref)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_NORMAL, SPL_ITEM_NONE, 0),
                     NULL, "normal: parallel to the tangent at the start: no "
                     "normal direction left");
  spl__unit3(r, r);
  return SPL_OK;
}


spl_code spl__frames_run (const spl_spline *s, const double *cum,
                          const double *ts, size_t m,
                          const spl_frame_opts *o, spl__frame_sink sink,
                          void *ud, spl_status *st) {
  spl_frame_opts none;
  spl_pose prev, f;
  spl_cursor cur = SPL_CURSOR_INIT;
  double r[3], r0[3], phi = 0.0, s0 = 0.0, span = 0.0, T0[3];
  size_t i;
  int close;
  spl_code rc;
  if (o == NULL) { memset(&none, 0, sizeof none); o = &none; }
  if ((rc = spl__check_frame_opts(s, o, cum, 1, st)) != SPL_OK) return rc;
  if (m == 0) return SPL_OK;
  if ((rc = spl__need(ts, SPL_FIELD_T, "ts", st)) != SPL_OK) return rc;
  for (i = 0; i < m; i++)
    if (!isfinite(ts[i]))
      return spl__fail(st, SPL_EDOMAIN,
                       spl__at_value(SPL_FIELD_T, SPL_ITEM_ELEMENT, i,
                                     SPL_NO_COORD, ts[i]), NULL,
                       "t %zu is not finite (%g)", i + 1,
                       spl__shown(ts[i]));
  if (s->d == 2) {  /* the left normal is rotation-minimising in the plane */
    for (i = 0; i < m; i++) {
      base_at(s, ts[i], i ? prev.tangent : NULL, &f, &cur);
      f.normal[0] = -f.tangent[1];
      f.normal[1] = f.tangent[0];
      f.binormal[2] = 1.0;
      sink(ud, i, &f);
      prev = f;
    }
    return SPL_OK;
  }
  close = closes(s, o) && m > 1;
  base_at(s, ts[0], NULL, &f, &cur);
  memcpy(T0, f.tangent, sizeof T0);
  if (o->up == NULL || !up_normal(o->up, f.tangent, r0))
    if ((rc = first_normal(s, o, &f, r0, st)) != SPL_OK) return rc;
  if (close) {  /* the loop's mismatch, and the arc length it spreads over */
    memcpy(r, r0, sizeof r);
    prev = f;
    for (i = 1; i < m; i++) {
      base_at(s, ts[i], prev.tangent, &f, &cur);
      reflect(&prev, &f, r);
      prev = f;
    }
    phi = mismatch(r, f.tangent, r0, T0);
    s0 = length_to(s, cum, ts[0]);
    span = length_to(s, cum, ts[m - 1]) - s0;
  }
  for (i = 0; i < m; i++) {
    double a = roll_at(o, ts[i], i);
    base_at(s, ts[i], i ? prev.tangent : NULL, &f, &cur);
    if (i == 0) memcpy(r, r0, sizeof r);
    else if (o->up == NULL || !up_normal(o->up, f.tangent, r))
      reflect(&prev, &f, r);  /* RMF, or up's fallback */
    if (close)
      a += phi * (span > 0.0 ? (length_to(s, cum, ts[i]) - s0) / span
                             : (double)i / (double)(m - 1));
    prev = f;  /* r, the unrolled normal, carries on */
    finish(&f, r, a);
    sink(ud, i, &f);
  }
  return SPL_OK;
}


static void to_array (void *ud, size_t i, const spl_pose *f) {
  ((spl_pose *)ud)[i] = *f;
}


spl_code spl_frames (const spl_spline *s, const double *cum, const double *ts,
                     size_t m, const spl_frame_opts *o, spl_pose *out,
                     spl_status *st) {
  spl_code rc;
  if (m > 0 && (rc = spl__need(out, SPL_FIELD_OUTPUT, "out", st)) != SPL_OK)
    return rc;
  return spl__frames_run(s, cum, ts, m, o, to_array, out, st);
}

/* }====================================================== */


/*
** {======================================================
** One frame at any t, through a table of the RMF at the knots
** =======================================================
*/

size_t spl_frame_table_size (size_t n) {
  if (n < 2 || n > ((size_t)-1 - TABLE_HEAD) / 4) return 0;
  return TABLE_HEAD + 4 * n;  /* a normal per knot, steps per segment */
}


/* The table's steps for segment k: enough that each turns the tangent by
** at most about STEP_TURN (the turning measured over 8 pieces), at least
** 2, at most MAX_STEPS. */
static double segment_steps (const spl_spline *s, size_t k) {
  const double *T = SPL__KNOTS(s);
  spl_pose a, b;
  double turn = 0.0, st;
  int j;
  base_at(s, T[k], NULL, &a, NULL);
  for (j = 1; j <= 8; j++) {
    const double t = j == 8 ? T[k + 1] : T[k] + (double)j / 8.0 * (T[k + 1] - T[k]);
    double c;
    base_at(s, t, a.tangent, &b, NULL);
    c = spl__dot3(a.tangent, b.tangent);
    turn += spl__acos(c > 1.0 ? 1.0 : c < -1.0 ? -1.0 : c);
    a = b;
  }
  st = ceil(turn / STEP_TURN);
  return st < 2.0 ? 2.0 : st > MAX_STEPS ? MAX_STEPS : st;
}


/* Grid point j of segment k's steps (of steps in all). */
static double grid_t (const spl_spline *s, size_t k, double j, double steps) {
  const double *T = SPL__KNOTS(s);
  if (j >= steps) return T[k + 1];
  return T[k] + j / steps * (T[k + 1] - T[k]);
}


#define STEPS(table, n, k) ((table)[TABLE_HEAD + 3 * (n) + (k)])


spl_code spl_frame_table (const spl_spline *s, const spl_frame_opts *o,
                          double *table, spl_status *st) {
  spl_frame_opts none;
  spl_pose prev, f, f0;
  double r[3];
  size_t k;
  spl_code rc;
  if (o == NULL) { memset(&none, 0, sizeof none); o = &none; }
  if ((rc = spl__check_frame_opts(s, o, NULL, 0, st)) != SPL_OK
      || (rc = spl__need(table, SPL_FIELD_FRAMES, "table", st)) != SPL_OK)
    return rc;
  table[0] = TABLE_MAGIC;
  table[1] = (double)s->n;
  table[2] = 0.0;
  table[3] = 0.0;
  memset(table + TABLE_HEAD, 0, 4 * s->n * sizeof(double));
  if (s->d != 3) return SPL_OK;
  base_at(s, SPL__KNOTS(s)[0], NULL, &f0, NULL);
  if ((rc = first_normal(s, o, &f0, r, st)) != SPL_OK) return rc;
  memcpy(table + TABLE_HEAD, r, sizeof r);
  prev = f = f0;
  for (k = 0; k + 1 < s->n; k++) {
    const double steps = segment_steps(s, k);
    double j;
    STEPS(table, s->n, k) = steps;
    for (j = 1.0; j <= steps; j++) {
      base_at(s, grid_t(s, k, j, steps), prev.tangent, &f, NULL);
      reflect(&prev, &f, r);
      prev = f;
    }
    memcpy(table + TABLE_HEAD + 3 * (k + 1), r, sizeof r);
  }
  if (s->wrap > 0) {  /* the loop's mismatch, for closed frames */
    table[2] = mismatch(r, f.tangent, table + TABLE_HEAD, f0.tangent);
    table[3] = 1.0;
  }
  return SPL_OK;
}


/* The RMF normal at t (segment k) from the table: carried from knot k
** over the grid points before t, then to t. */
static void table_normal (const spl_spline *s, const double *table, size_t k,
                          double t, spl_pose *f, double *r) {
  const double steps = STEPS(table, s->n, k);
  spl_pose prev, h;
  double j;
  memcpy(r, table + TABLE_HEAD + 3 * k, 3 * sizeof(double));
  base_at(s, SPL__KNOTS(s)[k], NULL, &prev, NULL);
  for (j = 1.0; j <= steps && grid_t(s, k, j, steps) <= t; j++) {
    base_at(s, grid_t(s, k, j, steps), prev.tangent, &h, NULL);
    reflect(&prev, &h, r);
    prev = h;
  }
  base_at(s, t, prev.tangent, f, NULL);
  if (f->t != prev.t) reflect(&prev, f, r);
}


/* The steps of segment k: the table's, or the same made again. */
static double steps_of (const spl_spline *s, const double *table, size_t k) {
  return table ? STEPS(table, s->n, k) : segment_steps(s, k);
}


/* Up mode where up is parallel to the tangent at t (segment k): the frame
** carried along the grid from the last grid point before t where it is
** not (or, if there is none, from the table's first normal, or the
** default one). */
static void up_fallback (const spl_spline *s, const spl_frame_opts *o,
                         const double *table, size_t k, double t,
                         spl_pose *f, double *r) {
  size_t kk = k;
  double j = 0.0, steps = steps_of(s, table, k);
  spl_pose prev, h;
  while (j + 1.0 < steps && grid_t(s, k, j + 1.0, steps) <= t) j++;
  for (;;) {  /* back to the last good grid point */
    base_at(s, grid_t(s, kk, j, steps), NULL, &prev, NULL);
    if (up_normal(o->up, prev.tangent, r)) break;
    if (kk == 0 && j == 0.0) {
      if (table) memcpy(r, table + TABLE_HEAD, 3 * sizeof(double));
      else default_normal(s, &prev, r);
      break;
    }
    if (j > 0.0) j--;
    else { kk--; steps = steps_of(s, table, kk); j = steps - 1.0; }
  }
  for (;;) {  /* and forward again, over the grid points up to t */
    double tj;
    if (j >= steps) {  /* at T_{kk+1}: on to the next segment */
      if (kk >= k) break;
      kk++;
      j = 0.0;
      steps = steps_of(s, table, kk);
    }
    j++;
    tj = grid_t(s, kk, j, steps);
    if (tj > t) break;
    base_at(s, tj, prev.tangent, &h, NULL);
    reflect(&prev, &h, r);
    prev = h;
  }
  base_at(s, t, prev.tangent, f, NULL);
  if (f->t != prev.t) reflect(&prev, f, r);
}


spl_code spl_frame (const spl_spline *s, const double *cum,
                    const double *table, double t, const spl_frame_opts *o,
                    spl_pose *out, spl_status *st) {
  spl_frame_opts none;
  const double *T;
  double r[3], a;
  size_t k;
  spl_code rc;
  if (o == NULL) { memset(&none, 0, sizeof none); o = &none; }
  if ((rc = spl__check_frame_opts(s, o, cum, 1, st)) != SPL_OK
      || (rc = spl__need(out, SPL_FIELD_OUTPUT, "out", st)) != SPL_OK)
    return rc;
  T = SPL__KNOTS(s);
  if (!isfinite(t))
    return spl__fail(st, SPL_EDOMAIN,
                     spl__at_value(SPL_FIELD_T, SPL_ITEM_NONE, 0, SPL_NO_COORD,
                                   t), NULL, "t is not finite (%g)",
                     spl__shown(t));
  if (s->wrap > 0 && (t < T[0] || t > T[s->n - 1])) {  /* wrapped */
    const double per = T[s->n - 1] - T[0];
    t = T[0] + fmod(t - T[0], per);
    if (t < T[0]) t += per;
  }
  if (t < T[0] || t > T[s->n - 1])
    return spl__fail(st, SPL_EDOMAIN,
                     spl__at_value(SPL_FIELD_T, SPL_ITEM_NONE, 0, SPL_NO_COORD,
                                   t), NULL,
                     "t = %g is outside the domain [%g, %g]", t, T[0],
                     T[s->n - 1]);
  if (s->d == 2) return spl_frames(s, cum, &t, 1, o, out, st);
  if (o->up == NULL || table != NULL) {
    if ((rc = spl__need(table, SPL_FIELD_FRAMES, "table", st)) != SPL_OK)
      return rc;
    if (table[0] != TABLE_MAGIC || table[1] != (double)s->n)
      return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_FRAMES, SPL_ITEM_NONE,
                                             0), NULL,
                       "the frame table was not built for this spline (%zu "
                       "points): build it with spl_frame_table", s->n);
  }
  k = spl__find_segment(s, t, NULL);
  a = roll_at(o, t, 0);
  if (o->up != NULL) {
    base_at(s, t, NULL, out, NULL);
    if (!up_normal(o->up, out->tangent, r))
      up_fallback(s, o, table, k, t, out, r);
  }
  else {
    table_normal(s, table, k, t, out, r);
    if (table[3] != 0.0 && closes(s, o) && cum[s->n - 1] > 0.0)
      a += table[2] * length_to(s, cum, t) / cum[s->n - 1];
  }
  finish(out, r, a);
  return SPL_OK;
}

/* }====================================================== */
