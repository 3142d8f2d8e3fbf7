/*
** spl_rot.c -- rotation splines: checking the keys, laying out the block,
** and evaluation (docs/math.md, "Rotation splines"). The block holds the
** times, the quaternions as given and as interpolated (normalised, each
** the short way from the one before), and the method's data: the c2
** rotation-vector cubics or squad's inner points. Evaluation reads it
** only.
*/
#include <float.h>
#include <math.h>
#include <string.h>

#include "spl_quat.h"
#include "spl_rot.h"
#include "spl_status.h"

#define ROT_MAGIC 0x526f5431u  /* "RoT1" */
#define PERIODIC_TOL 1e-9      /* radians between a loop's ends */

struct spl_rot {
  unsigned magic;
  spl_rot_opts opts;
  size_t n;
  size_t iterations;
  size_t nbuckets;      /* the time index: n - 1 equal buckets of the keys' */
  double bucket_scale;  /* span, nbuckets / (T_n - T_1); 0: no index     */
  double data[1];  /* times[n], given[4n], keys[4n], method[9n], then the
                      index: n 32-bit first segments of the buckets */
};

#define HEADER (offsetof(spl_rot, data))
#define PER_KEY (1 + 4 + 4 + 9)
#define INDEX_PER_KEY 4  /* bytes */
#define INDEX_MAX 0xffffffffu

static const double *times_of (const spl_rot *r) { return r->data; }
static const double *given_of (const spl_rot *r) { return r->data + r->n; }
static const double *keys_of (const spl_rot *r) { return r->data + 5 * r->n; }
static const double *extra_of (const spl_rot *r) {
  return r->data + 9 * r->n;
}
static unsigned *index_of (spl_rot *r) {
  return (unsigned *)(void *)(r->data + PER_KEY * r->n);
}
static const unsigned *cindex_of (const spl_rot *r) {
  return (const unsigned *)(const void *)(r->data + PER_KEY * r->n);
}


spl_rot_opts spl_rot_opts_default (void) {
  spl_rot_opts o;
  o.method = SPL_ROT_C2;
  o.periodic = 0;
  o.extrapolate = SPL_EXTRAP_CLAMP;
  return o;
}


const char *spl_rot_method_name (spl_rot_method m) {
  switch (m) {
    case SPL_ROT_C2: return "c2";
    case SPL_ROT_SQUAD: return "squad";
    case SPL_ROT_SLERP: return "slerp";
  }
  return NULL;
}


size_t spl_rot_size (size_t n) {
  const size_t per = PER_KEY * sizeof(double) + INDEX_PER_KEY;
  if (n < 2 || n > ((size_t)-1 - HEADER) / per) return 0;
  return HEADER + per * n;
}


/* Bucket b of the time index starts in segment index[b]: a lookup
** searches the few segments of one bucket (spl_index.c's scheme for the
** knots). None when the span overflows or the keys are too many. */
static void build_index (spl_rot *r) {
  const double *T = times_of(r);
  const size_t n = r->n, nb = n - 1;
  const double span = T[n - 1] - T[0];
  unsigned *idx = index_of(r);
  size_t b, k = 0;
  r->nbuckets = 0;
  r->bucket_scale = 0;
  if (!(span > 0) || !isfinite((double)nb / span) || n - 2 > INDEX_MAX)
    return;
  r->nbuckets = nb;
  r->bucket_scale = (double)nb / span;
  for (b = 0; b < nb; b++) {
    const double tb = T[0] + (double)b / r->bucket_scale;
    while (k + 2 < n && T[k + 1] <= tb) k++;
    idx[b] = (unsigned)k;
  }
}


size_t spl_rot_scratch_size (size_t n, const spl_rot_opts *o) {
  const spl_rot_opts d = spl_rot_opts_default();
  const size_t per = spl__rot_c2_scratch(n);
  if (o == NULL) o = &d;
  if (o->method != SPL_ROT_C2 || n < 2 || per == 0) return 0;
  return per > (size_t)-1 / sizeof(double) ? 0 : per * sizeof(double);
}


static spl_code check_opts (const spl_rot_opts *o, spl_status *st) {
  if (spl_rot_method_name(o->method) == NULL)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_METHOD, SPL_ITEM_NONE,
                                           0),
                     NULL, "unknown rotation method %d", (int)o->method);
  if (o->extrapolate != SPL_EXTRAP_CLAMP && o->extrapolate != SPL_EXTRAP_ERROR)
    return spl__fail(st, SPL_EARG,
                     spl__at(SPL_FIELD_EXTRAPOLATE, SPL_ITEM_NONE, 0), NULL,
                     "a rotation spline extrapolates by \"clamp\" or "
                     "\"error\" only");
  return SPL_OK;
}


static spl_code check_times (const double *T, size_t n, spl_status *st) {
  size_t k;
  for (k = 0; k < n; k++) {
    if (!isfinite(T[k]))
      return spl__fail(st, SPL_ENONFINITE,
                       spl__at_value(SPL_FIELD_TIMES, SPL_ITEM_KNOT, k,
                                     SPL_NO_COORD, T[k]),
                       NULL, "time %zu is not finite (%g)", k + 1, T[k]);
    if (k > 0 && !(T[k] > T[k - 1]))
      return spl__fail(st, SPL_EKNOTS,
                       spl__at_value(SPL_FIELD_TIMES, SPL_ITEM_KNOT, k,
                                     SPL_NO_COORD, T[k]),
                       NULL, "times must increase: time %zu (%.17g) is not "
                       "after time %zu (%.17g)", k + 1, T[k], k, T[k - 1]);
  }
  if (!isfinite(T[n - 1] - T[0]))
    return spl__fail(st, SPL_ENONFINITE,
                     spl__at_value(SPL_FIELD_TIMES, SPL_ITEM_KNOT, n - 1,
                                   SPL_NO_COORD, T[n - 1]),
                     NULL, "the times span more than the largest double");
  return SPL_OK;
}


/* Normalise each key and take it the short way from the one before. */
static spl_code check_keys (const double *Q, size_t n, double *K,
                            spl_status *st) {
  size_t k;
  int i;
  for (k = 0; k < n; k++) {
    spl_status ks;
    double *q = K + 4 * k;
    if (spl_quat_normalize(Q + 4 * k, q, &ks) != SPL_OK) {
      if (ks.code == SPL_EARG)
        return spl__fail(st, SPL_EARG,
                         spl__at(SPL_FIELD_ROTATIONS, SPL_ITEM_POINT, k),
                         NULL, "rotation %zu is the zero quaternion", k + 1);
      return spl__fail(st, ks.code,
                       spl__at_value(SPL_FIELD_ROTATIONS, SPL_ITEM_POINT, k,
                                     ks.coord, ks.value),
                       NULL, "rotation %zu: component %zu is not finite "
                       "(%g)", k + 1, ks.coord + 1, ks.value);
    }
    if (k > 0 && q[0] * q[-4] + q[1] * q[-3] + q[2] * q[-2] + q[3] * q[-1]
                 < 0)
      for (i = 0; i < 4; i++) q[i] = -q[i];
  }
  return SPL_OK;
}


static spl_code check_loop (const double *K, size_t n, spl_status *st) {
  double d[4], v[3], angle;
  spl__qmul_conj(K, K + 4 * (n - 1), d);
  spl__q_to_rotvec(d, v);
  angle = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (angle > PERIODIC_TOL)
    return spl__fail(st, SPL_EPERIODIC,
                     spl__at_value(SPL_FIELD_ROTATIONS, SPL_ITEM_POINT, n - 1,
                                   SPL_NO_COORD, angle),
                     NULL, "a periodic rotation spline's last key must be "
                     "its first: rotation %zu is %.3g radians from rotation "
                     "1", n, angle);
  return SPL_OK;
}


spl_code spl_rot_fit (const double *times, const double *quats, size_t n,
                      const spl_rot_opts *o, void *mem, size_t memsize,
                      void *scratch, size_t scratch_size, spl_rot **out,
                      spl_status *st) {
  const spl_rot_opts d = spl_rot_opts_default();
  spl_rot *r = (spl_rot *)mem;
  double *data;
  spl_code rc = spl__need(out, SPL_FIELD_OUTPUT, "out", st);
  if (rc != SPL_OK) return rc;
  *out = NULL;
  if (o == NULL) o = &d;
  if (n < 2)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_SHAPE, SPL_ITEM_NONE, 0),
                     NULL, "a rotation spline needs at least 2 keys, got %zu",
                     n);
  rc = spl__need(times, SPL_FIELD_TIMES, "the times", st);
  if (rc == SPL_OK) rc = spl__need(quats, SPL_FIELD_ROTATIONS,
                                   "the quaternions", st);
  if (rc == SPL_OK) rc = check_opts(o, st);
  if (rc != SPL_OK) return rc;
  if (mem == NULL || ((size_t)mem % sizeof(double)) != 0
      || memsize < spl_rot_size(n))
    return spl__fail(st, SPL_ESIZE, spl__at(SPL_FIELD_MEMORY, SPL_ITEM_NONE,
                                            0),
                     NULL, "the block must hold spl_rot_size(%zu) = %zu "
                     "bytes aligned for double", n, spl_rot_size(n));
  if (o->method == SPL_ROT_C2
      && (scratch == NULL || ((size_t)scratch % sizeof(double)) != 0
          || scratch_size < spl_rot_scratch_size(n, o)))
    return spl__fail(st, SPL_ESIZE, spl__at(SPL_FIELD_MEMORY, SPL_ITEM_NONE,
                                            0),
                     NULL, "the scratch must hold spl_rot_scratch_size = %zu "
                     "bytes aligned for double", spl_rot_scratch_size(n, o));
  rc = check_times(times, n, st);
  r->magic = 0;
  r->n = n;
  r->opts = *o;
  r->iterations = 0;
  data = r->data;
  if (rc == SPL_OK) rc = check_keys(quats, n, data + 5 * n, st);
  if (rc == SPL_OK && o->periodic) rc = check_loop(data + 5 * n, n, st);
  if (rc != SPL_OK) return rc;
  memcpy(data, times, n * sizeof *times);
  memcpy(data + n, quats, 4 * n * sizeof *quats);
  if (o->method == SPL_ROT_C2)
    rc = spl__rot_c2_fit(times, data + 5 * n, n, o->periodic != 0,
                         data + 9 * n, (double *)scratch, &r->iterations,
                         st);
  else if (o->method == SPL_ROT_SQUAD)
    spl__squad_inner(data + 5 * n, n, o->periodic != 0, data + 9 * n);
  if (rc != SPL_OK) return rc;
  build_index(r);
  r->opts.periodic = o->periodic != 0;
  r->magic = ROT_MAGIC;
  *out = r;
  return SPL_OK;
}


static spl_code check_rot (const spl_rot *r, spl_status *st) {
  if (r == NULL || r->magic != ROT_MAGIC)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_SPLINE, SPL_ITEM_NONE,
                                           0),
                     NULL, "not a fitted rotation spline");
  return SPL_OK;
}


/* The segment k with T_k <= t < T_{k+1} (the last for t = T_n) of t
** inside the keys: its bucket's segments, by bisection between them (all
** of them when rounding put t in the bucket next door). */
static size_t segment_of (const spl_rot *r, double t) {
  const double *T = times_of(r);
  const size_t last = r->n - 2;
  size_t lo = 0, hi = last + 1;
  if (r->nbuckets) {
    const unsigned *idx = cindex_of(r);
    const double x = (t - T[0]) * r->bucket_scale;
    const size_t b = x < (double)r->nbuckets ? (size_t)x : r->nbuckets - 1;
    lo = idx[b];
    hi = (b + 1 < r->nbuckets ? idx[b + 1] : last) + 1;
    if (T[lo] > t || (hi <= last && t >= T[hi])) { lo = 0; hi = last + 1; }
  }
  while (hi - lo > 1) {  /* T[lo] <= t < T[hi], or hi past the last */
    const size_t mid = lo + (hi - lo) / 2;
    if (T[mid] <= t) lo = mid;
    else hi = mid;
  }
  return lo;
}


static void zero3 (double *v) {
  if (v != NULL) v[0] = v[1] = v[2] = 0;
}


static spl_code eval_one (const spl_rot *r, double t, double *q, double *w,
                          double *a, spl__where at, spl_status *st) {
  const double *T = times_of(r), *K = keys_of(r), *X = extra_of(r);
  const size_t n = r->n;
  size_t k;
  if (!isfinite(t))
    return spl__fail(st, SPL_EDOMAIN, at, NULL, "t is not finite (%g)", t);
  if (t < T[0] || t > T[n - 1]) {
    if (r->opts.periodic) {
      const double span = T[n - 1] - T[0];
      t = T[0] + fmod(t - T[0], span);
      if (t < T[0]) t += span;
      if (!(t < T[n - 1])) t = T[0];
    } else if (r->opts.extrapolate == SPL_EXTRAP_ERROR) {
      at.value = t;
      return spl__fail(st, SPL_EDOMAIN, at, NULL,
                       "t = %.17g is outside the keys' times [%.17g, "
                       "%.17g]", t, T[0], T[n - 1]);
    } else {
      if (q != NULL) memcpy(q, K + (t < T[0] ? 0 : 4 * (n - 1)),
                            4 * sizeof *q);
      zero3(w);
      zero3(a);
      return SPL_OK;
    }
  }
  k = segment_of(r, t);
  switch (r->opts.method) {
    case SPL_ROT_C2:
      spl__rot_c2_eval(K + 4 * k, X + 9 * k, t - T[k], q, w, a);
      break;
    case SPL_ROT_SQUAD: {
      const double dt = T[k + 1] - T[k];
      spl__squad_eval(K + 4 * k, K + 4 * k + 4, X + 4 * k, X + 4 * k + 4,
                      (t - T[k]) / dt, dt, q, w, a);
      break;
    }
    default: {
      const double dt = T[k + 1] - T[k];
      double d[4], v[3];
      spl__qmul_conj(K + 4 * k, K + 4 * k + 4, d);
      spl__q_to_rotvec(d, v);
      if (q != NULL) spl_quat_slerp(K + 4 * k, K + 4 * k + 4,
                                    (t - T[k]) / dt, q);
      if (w != NULL) { w[0] = v[0] / dt; w[1] = v[1] / dt; w[2] = v[2] / dt; }
      zero3(a);
      break;
    }
  }
  return SPL_OK;
}


spl_code spl_rot_eval (const spl_rot *r, double t, double *q, double *w,
                       double *a, spl_status *st) {
  const spl_code rc = check_rot(r, st);
  if (rc != SPL_OK) return rc;
  return eval_one(r, t, q, w, a, spl__at(SPL_FIELD_T, SPL_ITEM_NONE, 0), st);
}


spl_code spl_rot_eval_many (const spl_rot *r, const double *ts, size_t m,
                            double *q, double *w, double *a,
                            spl_status *st) {
  size_t i;
  spl_code rc = check_rot(r, st);
  if (rc == SPL_OK && m > 0) rc = spl__need(ts, SPL_FIELD_T, "ts", st);
  for (i = 0; rc == SPL_OK && i < m; i++)
    rc = eval_one(r, ts[i], q ? q + 4 * i : NULL, w ? w + 3 * i : NULL,
                  a ? a + 3 * i : NULL,
                  spl__at(SPL_FIELD_T, SPL_ITEM_ELEMENT, i), st);
  return rc;
}


size_t spl_rot_count (const spl_rot *r) {
  return check_rot(r, NULL) == SPL_OK ? r->n : 0;
}


void spl_rot_domain (const spl_rot *r, double *t_first, double *t_last) {
  const int ok = check_rot(r, NULL) == SPL_OK;
  if (t_first != NULL) *t_first = ok ? times_of(r)[0] : 0;
  if (t_last != NULL) *t_last = ok ? times_of(r)[r->n - 1] : 0;
}


const double *spl_rot_times (const spl_rot *r) {
  return check_rot(r, NULL) == SPL_OK ? times_of(r) : NULL;
}


const double *spl_rot_quats (const spl_rot *r) {
  return check_rot(r, NULL) == SPL_OK ? given_of(r) : NULL;
}


const double *spl_rot_keys (const spl_rot *r) {
  return check_rot(r, NULL) == SPL_OK ? keys_of(r) : NULL;
}


spl_rot_opts spl_rot_opts_of (const spl_rot *r) {
  return check_rot(r, NULL) == SPL_OK ? r->opts : spl_rot_opts_default();
}


size_t spl_rot_iterations (const spl_rot *r) {
  return check_rot(r, NULL) == SPL_OK ? r->iterations : 0;
}
