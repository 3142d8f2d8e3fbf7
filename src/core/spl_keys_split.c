/*
** spl_keys_split.c -- a key added on a keyframe curve without changing it:
** the segment that holds t is cut as de Casteljau cuts a Bezier at the u
** with x(u) = t, and the two halves' handles become the slopes and
** weights of free keys (docs/math.md, "Keyframe curves").
*/
#include <float.h>
#include <math.h>
#include <string.h>

#include "spl_keys.h"


/* The four weights of the halves' handles: the left half's leaving and
** arriving ones, then the right half's. */
typedef struct spl__halves {
  double w_left_out, w_left_in, w_right_out, w_right_in;
} spl__halves;

static double lerp (double p, double q, double u) {
  return p + u * (q - p);
}


/* The x part of de Casteljau's construction at u: the weights of the two
** halves, each handle's extent over its half's duration (sl, sr: the
** halves' durations in units of dt). x_0123 is the new key's own time. */
static spl__halves split_x (double a, double b, double u, double sl,
                            double sr) {
  const double x1 = a, x2 = 1.0 - b;
  const double x01 = lerp(0.0, x1, u), x12 = lerp(x1, x2, u);
  const double x23 = lerp(x2, 1.0, u);
  const double x012 = lerp(x01, x12, u), x123 = lerp(x12, x23, u);
  const double x0123 = lerp(x012, x123, u);
  spl__halves h;
  h.w_left_out = x01 / sl;
  h.w_left_in = (x0123 - x012) / sl;
  h.w_right_out = (x123 - x0123) / sr;
  h.w_right_in = (1.0 - x23) / sr;
  return h;
}


/* Coordinate j of segment k split at u: the new key's value and its
** arriving and leaving slopes (the halves' inner handles). */
static void split_y (const spl_keys *c, size_t k, size_t j, double u,
                     double a, double b, double *v, double *m_in,
                     double *m_out) {
  const size_t d = c->d;
  const double dt = SPL__KT(c)[k + 1] - SPL__KT(c)[k];
  const double y0 = SPL__KV(c)[k * d + j], y3 = SPL__KV(c)[(k + 1) * d + j];
  const double y1 = y0 + a * dt * SPL__KSOUT(c)[k * d + j];
  const double y2 = y3 - b * dt * SPL__KSIN(c)[(k + 1) * d + j];
  const double x1 = a, x2 = 1.0 - b;
  const double y01 = lerp(y0, y1, u), y12 = lerp(y1, y2, u);
  const double y23 = lerp(y2, y3, u);
  const double y012 = lerp(y01, y12, u), y123 = lerp(y12, y23, u);
  const double x012 = lerp(lerp(0.0, x1, u), lerp(x1, x2, u), u);
  const double x123 = lerp(lerp(x1, x2, u), lerp(x2, 1.0, u), u);
  const double x0123 = lerp(x012, x123, u);
  *v = lerp(y012, y123, u);
  *m_in = (*v - y012) / ((x0123 - x012) * dt);
  *m_out = (y123 - *v) / ((x123 - x0123) * dt);
}


/* src's keys into c with a gap at index g (c has one key more). */
static void copy_with_gap (const spl_keys *src, spl_keys *c, size_t g) {
  const size_t n = src->n, d = src->d;
  double *dst[6];
  const double *from[6];
  size_t per[6], i;
  dst[0] = SPL__KT(c), from[0] = SPL__KT(src), per[0] = 1;
  dst[1] = SPL__KV(c), from[1] = SPL__KV(src), per[1] = d;
  dst[2] = SPL__KSIN(c), from[2] = SPL__KSIN(src), per[2] = d;
  dst[3] = SPL__KSOUT(c), from[3] = SPL__KSOUT(src), per[3] = d;
  dst[4] = SPL__KWIN(c), from[4] = SPL__KWIN(src), per[4] = 1;
  dst[5] = SPL__KWOUT(c), from[5] = SPL__KWOUT(src), per[5] = 1;
  for (i = 0; i < 6; i++) {
    memcpy(dst[i], from[i], g * per[i] * sizeof(double));
    memcpy(dst[i] + (g + 1) * per[i], from[i] + g * per[i],
           (n - g) * per[i] * sizeof(double));
  }
  memcpy(SPL__KMIN(c), SPL__KMIN(src), g * sizeof(int));
  memcpy(SPL__KMIN(c) + g + 1, SPL__KMIN(src) + g, (n - g) * sizeof(int));
  memcpy(SPL__KMOUT(c), SPL__KMOUT(src), g * sizeof(int));
  memcpy(SPL__KMOUT(c) + g + 1, SPL__KMOUT(src) + g, (n - g) * sizeof(int));
  c->pre = src->pre;
  c->post = src->post;
}


/* Key i of c becomes free on every side that has a slope (its resolved
** ones, already in place): a constant side stays constant. */
static void make_free (spl_keys *c, size_t i) {
  SPL__KMIN(c)[i] = SPL_KEY_FREE;
  if (SPL__KMOUT(c)[i] != SPL_KEY_CONSTANT) SPL__KMOUT(c)[i] = SPL_KEY_FREE;
}


static spl_code weight_fail (spl_status *st, spl_field field, size_t key,
                             double w, double t) {
  return spl__fail(st, SPL_EARG,
                   spl__at_value(field, SPL_ITEM_KEY, key, SPL_NO_COORD, w),
                   NULL, "insert_at(%.17g): the exact split needs key %lu's "
                   "%s %.17g, %s", t, (unsigned long)key + 1,
                   field == SPL_FIELD_KEY_IN_WEIGHT ? "in_weight"
                                                    : "out_weight", w,
                   w > 1.0 ? "above 1 (a heavily weighted segment)"
                           : "not in (0, 1] (x(u) is flat there)");
}


spl_code spl_keys_insert_at_into (const spl_keys *src, double t, void *mem,
                                  size_t memsize, spl_keys **out,
                                  spl_status *st) {
  spl_code rc = spl__keys_check(src, st);
  size_t k, j, d;
  spl_keys *c;
  const double *T;
  if (out != NULL) *out = NULL;
  if (rc != SPL_OK) return rc;
  T = SPL__KT(src);
  d = src->d;
  if (!(t > T[0] && t < T[src->n - 1]))
    return spl__fail(st, SPL_EDOMAIN,
                     spl__at_value(SPL_FIELD_T, SPL_ITEM_NONE, 0,
                                   SPL_NO_COORD, t), NULL,
                     "insert_at(%.17g): t must lie strictly between the first "
                     "and last keys' times (%.17g, %.17g)", t, T[0],
                     T[src->n - 1]);
  k = spl__keys_find(src, t, NULL);
  if (t == T[k])
    return spl__fail(st, SPL_EDOMAIN,
                     spl__at_value(SPL_FIELD_T, SPL_ITEM_KEY, k,
                                   SPL_NO_COORD, t), NULL,
                     "insert_at(%.17g): key %lu is already at that time", t,
                     (unsigned long)k + 1);
  rc = spl__keys_place(mem, memsize, src->n + 1, d, &c, st);
  if (rc != SPL_OK) return rc;
  copy_with_gap(src, c, k + 1);
  SPL__KT(c)[k + 1] = t;
  SPL__KWIN(c)[k + 1] = SPL__KWOUT(c)[k + 1] = SPL__KEYS_THIRD;
  make_free(c, k);
  make_free(c, k + 2);
  SPL__KMIN(c)[k + 1] = SPL_KEY_FREE;
  if (SPL__KMOUT(src)[k] == SPL_KEY_CONSTANT) {  /* the value holds on */
    SPL__KMOUT(c)[k + 1] = SPL_KEY_CONSTANT;
    for (j = 0; j < d; j++) {
      SPL__KV(c)[(k + 1) * d + j] = SPL__KV(src)[k * d + j];
      SPL__KSIN(c)[(k + 1) * d + j] = 0.0;
      SPL__KSOUT(c)[(k + 1) * d + j] = NAN;
    }
  }
  else {
    const double a = SPL__KWOUT(src)[k], b = SPL__KWIN(src)[k + 1];
    const double dt = T[k + 1] - T[k];
    const double s = (t - T[k]) / dt;
    const int hermite = a == SPL__KEYS_THIRD && b == SPL__KEYS_THIRD;
    const double u = hermite ? s : spl__keys_u_of(a, b, s, -1.0);
    SPL__KMOUT(c)[k + 1] = SPL_KEY_FREE;
    if (!hermite) {  /* the halves' weights; a Hermite segment's stay 1/3 */
      const spl__halves h = split_x(a, b, u, (t - T[k]) / dt,
                                    (T[k + 1] - t) / dt);
      const double w[4] = {h.w_left_out, h.w_left_in, h.w_right_out,
                           h.w_right_in};
      static const spl_field f[4] = {SPL_FIELD_KEY_OUT_WEIGHT,
                                     SPL_FIELD_KEY_IN_WEIGHT,
                                     SPL_FIELD_KEY_OUT_WEIGHT,
                                     SPL_FIELD_KEY_IN_WEIGHT};
      int i;
      for (i = 0; i < 4; i++)
        if (!(w[i] > 0.0 && w[i] <= 1.0)) {
          c->magic = 0;
          return weight_fail(st, f[i], k + (size_t)(i + 1) / 2, w[i], t);
        }
      SPL__KWOUT(c)[k] = h.w_left_out;
      SPL__KWIN(c)[k + 1] = h.w_left_in;
      SPL__KWOUT(c)[k + 1] = h.w_right_out;
      SPL__KWIN(c)[k + 2] = h.w_right_in;
    }
    for (j = 0; j < d; j++) {
      double *v = SPL__KV(c) + (k + 1) * d + j;
      double *m_in = SPL__KSIN(c) + (k + 1) * d + j;
      double *m_out = SPL__KSOUT(c) + (k + 1) * d + j;
      split_y(src, k, j, u, a, b, v, m_in, m_out);
    }
  }
  rc = spl__keys_solve(c, st);
  if (rc != SPL_OK) return rc;
  if (out != NULL) *out = c;
  return SPL_OK;
}
