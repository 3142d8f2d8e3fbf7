/*
** spl_keys.c -- building a keyframe curve: its block, the checks of its
** keys, the slopes each side's mode makes (docs/math.md, "Keyframe
** curves"), and the exact split of a segment that adds a key.
*/
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "spl_keys.h"


const char *spl_key_mode_name (spl_key_mode mode) {
  static const char *const names[] = {"auto", "clamped", "linear", "flat",
                                      "free", "constant"};
  return (int)mode >= 0 && (int)mode < 6 ? names[mode] : NULL;
}


const char *spl_key_extrap_name (spl_key_extrap extrap) {
  static const char *const names[] = {"constant", "linear", "cycle",
                                      "cycle_offset", "pingpong"};
  return (int)extrap >= 0 && (int)extrap < 5 ? names[extrap] : NULL;
}


size_t spl_keys_size (size_t n, size_t d) {
  size_t doubles;
  if (n < 2 || d < 1) return 0;
  if (d > ((size_t)-1 / sizeof(double) - 8) / 3 / n - 3) return 0;
  /* times, values, two slopes, two weights; then the ints of the two
  ** modes and the kinds, 3n of them */
  doubles = n * (3 * d + 3) + (3 * n * sizeof(int) + sizeof(double) - 1)
                              / sizeof(double);
  if (doubles > ((size_t)-1 - sizeof(spl_keys)) / sizeof(double)) return 0;
  return sizeof(spl_keys) + doubles * sizeof(double);
}


spl_code spl__keys_place (void *mem, size_t memsize, size_t n, size_t d,
                       spl_keys **out, spl_status *st) {
  const size_t bytes = spl_keys_size(n, d);
  spl_keys *c = (spl_keys *)mem;
  if (out == NULL) return spl__need(out, SPL_FIELD_OUTPUT, "out", st);
  *out = NULL;
  if (bytes == 0)
    return spl__fail(st, n < 2 || d < 1 ? SPL_EARG : SPL_ESIZE,
                     spl__at(SPL_FIELD_SHAPE, SPL_ITEM_NONE, 0), NULL,
                     n < 2 ? "a curve needs at least 2 keys (got %lu)"
                           : "bad dimension or too many keys (%lu keys)",
                     (unsigned long)n);
  if (mem == NULL || memsize < bytes || (size_t)mem % sizeof(double) != 0)
    return spl__fail(st, SPL_ESIZE, spl__at(SPL_FIELD_MEMORY, SPL_ITEM_NONE, 0),
                     NULL, "the curve's memory must be %lu bytes aligned "
                     "for double", (unsigned long)bytes);
  memset(c, 0, sizeof *c);
  c->magic = SPL__KEYS_MAGIC;
  c->n = n;
  c->d = d;
  c->bytes = bytes;
  *out = c;
  return SPL_OK;
}


/* Times strictly increasing and finite, values finite and bounded. */
static spl_code check_points (const spl_keys *c, spl_status *st) {
  const double *T = SPL__KT(c), *V = SPL__KV(c);
  size_t k, j;
  for (k = 0; k < c->n; k++) {
    const spl__where at = spl__at_value(SPL_FIELD_KEY_T, SPL_ITEM_KEY, k,
                                        SPL_NO_COORD, T[k]);
    if (!isfinite(T[k]))
      return spl__fail(st, SPL_ENONFINITE, at, NULL, "key %lu: t is not "
                       "finite (%g)", (unsigned long)k + 1, T[k]);
    if (k > 0 && !(T[k] > T[k - 1]))
      return spl__fail(st, SPL_EKNOTS, at, NULL, "key %lu: t must be after "
                       "the previous key's: times not increasing (%.17g "
                       "after %.17g)", (unsigned long)k + 1, T[k], T[k - 1]);
    if (k > 0 && !(T[k] - T[k - 1] <= DBL_MAX))
      return spl__fail(st, SPL_ENONFINITE, at, NULL, "key %lu: t is too far "
                       "from the previous key's (%g)", (unsigned long)k + 1,
                       T[k]);
    for (j = 0; j < c->d; j++) {
      const double v = V[k * c->d + j];
      if (!(fabs(v) <= DBL_MAX / 16.0))
        return spl__fail(st, SPL_ENONFINITE,
                         spl__at_value(SPL_FIELD_KEY_V, SPL_ITEM_KEY, k, j, v),
                         NULL, "key %lu: v, coordinate %lu, is not finite or "
                         "too large (%g)", (unsigned long)k + 1,
                         (unsigned long)j + 1, v);
    }
  }
  return SPL_OK;
}


/* One side's mode, weight and given slope (side 0 arriving, 1 leaving). */
static spl_code check_side (const spl_keys *c, size_t k, int side,
                            spl_status *st) {
  static const spl_field mode_f[2] = {SPL_FIELD_KEY_IN_MODE,
                                      SPL_FIELD_KEY_OUT_MODE};
  static const spl_field weight_f[2] = {SPL_FIELD_KEY_IN_WEIGHT,
                                        SPL_FIELD_KEY_OUT_WEIGHT};
  static const spl_field slope_f[2] = {SPL_FIELD_KEY_IN_SLOPE,
                                       SPL_FIELD_KEY_OUT_SLOPE};
  static const char *const pre[2] = {"in_", "out_"};
  const int mode = (side ? SPL__KMOUT(c) : SPL__KMIN(c))[k];
  const double w = (side ? SPL__KWOUT(c) : SPL__KWIN(c))[k];
  const double *m = (side ? SPL__KSOUT(c) : SPL__KSIN(c)) + k * c->d;
  size_t j;
  const spl__where at_mode = spl__at_value(mode_f[side], SPL_ITEM_KEY, k,
                                           SPL_NO_COORD, mode);
  if (spl_key_mode_name((spl_key_mode)mode) == NULL)
    return spl__fail(st, SPL_EARG, at_mode, NULL, "key %lu: unknown %smode "
                     "%d", (unsigned long)k + 1, pre[side], mode);
  if (mode == SPL_KEY_CONSTANT && side == 0)
    return spl__fail(st, SPL_EARG, at_mode, NULL, "key %lu: in_mode cannot "
                     "be constant (only a leaving side holds its value)",
                     (unsigned long)k + 1);
  if (!(w > 0.0 && w <= 1.0))
    return spl__fail(st, SPL_EARG,
                     spl__at_value(weight_f[side], SPL_ITEM_KEY, k,
                                   SPL_NO_COORD, w), NULL,
                     "key %lu: %sweight must be in (0, 1] (got %.17g)",
                     (unsigned long)k + 1, pre[side], w);
  for (j = 0; j < c->d; j++) {
    const spl__where at = spl__at_value(slope_f[side], SPL_ITEM_KEY, k, j,
                                        m[j]);
    if (mode == SPL_KEY_CONSTANT && !isnan(m[j]))
      return spl__fail(st, SPL_EARG, at, NULL, "key %lu: %sslope given on a "
                       "constant side", (unsigned long)k + 1, pre[side]);
    if (mode == SPL_KEY_FREE && isnan(m[j]))
      return spl__fail(st, SPL_EARG, at, NULL, "key %lu: %smode is free but "
                       "no %sslope is given", (unsigned long)k + 1, pre[side],
                       pre[side]);
    if (mode == SPL_KEY_FREE && !isfinite(m[j]))
      return spl__fail(st, SPL_ENONFINITE, at, NULL, "key %lu: %sslope, "
                       "coordinate %lu is not finite (%g)",
                       (unsigned long)k + 1, pre[side], (unsigned long)j + 1,
                       m[j]);
  }
  return SPL_OK;
}


/* The secant of segment k (0 <= k <= n-2), coordinate j. */
static double secant (const spl_keys *c, size_t k, size_t j) {
  const double *V = SPL__KV(c);
  return (V[(k + 1) * c->d + j] - V[k * c->d + j])
         / (SPL__KT(c)[k + 1] - SPL__KT(c)[k]);
}


/* The auto slope of key k, coordinate j: the parabola's through it and its
** neighbours; the end secant at an end key. */
static double auto_slope (const spl_keys *c, size_t k, size_t j) {
  const double *T = SPL__KT(c);
  double h0, h1;
  if (k == 0) return secant(c, 0, j);
  if (k == c->n - 1) return secant(c, k - 1, j);
  h0 = T[k] - T[k - 1];
  h1 = T[k + 1] - T[k];
  return (h1 * secant(c, k - 1, j) + h0 * secant(c, k, j)) / (h0 + h1);
}


/* The clamped slope of key k, coordinate j, limited on the arriving side
** (lim_in), the leaving side (lim_out) or both: 0 at the ends and at an
** extremum, else auto with |m| w dt <= |v_nb - v_k| on each limited side,
** so that the handles' values stay between the keys'. */
static double clamped_slope (const spl_keys *c, size_t k, size_t j,
                             int lim_in, int lim_out) {
  const size_t d = c->d;
  const double *T = SPL__KT(c), *V = SPL__KV(c);
  double m, v, dl, dr, cap;
  if (k == 0 || k == c->n - 1) return 0.0;
  v = V[k * d + j];
  dl = v - V[(k - 1) * d + j];
  dr = V[(k + 1) * d + j] - v;
  if (!(dl * dr > 0.0)) return 0.0;  /* an extremum, or a neighbour equal */
  m = auto_slope(c, k, j);
  if (lim_in) {
    cap = fabs(dl) / (SPL__KWIN(c)[k] * (T[k] - T[k - 1]));
    if (fabs(m) > cap) m = copysign(cap, m);
  }
  if (lim_out) {
    cap = fabs(dr) / (SPL__KWOUT(c)[k] * (T[k + 1] - T[k]));
    if (fabs(m) > cap) m = copysign(cap, m);
  }
  return m;
}


/* The slope of key k's side (0 arriving, 1 leaving), coordinate j, as its
** mode makes it. */
static double side_slope (const spl_keys *c, size_t k, int side, size_t j) {
  const int mode = (side ? SPL__KMOUT(c) : SPL__KMIN(c))[k];
  const int other = (side ? SPL__KMIN(c) : SPL__KMOUT(c))[k];
  const double given = (side ? SPL__KSOUT(c) : SPL__KSIN(c))[k * c->d + j];
  switch (mode) {
    case SPL_KEY_AUTO: return auto_slope(c, k, j);
    case SPL_KEY_CLAMPED: {
      const int both = other == SPL_KEY_CLAMPED;  /* one slope, both limits */
      return clamped_slope(c, k, j, side == 0 || both, side == 1 || both);
    }
    case SPL_KEY_LINEAR:  /* the outer side of an end key: its segment's */
      if (side == 0) return secant(c, k > 0 ? k - 1 : 0, j);
      return secant(c, k < c->n - 1 ? k : k - 1, j);
    case SPL_KEY_FLAT: return 0.0;
    case SPL_KEY_FREE: return given;
    default: return NAN;  /* constant: no slope */
  }
}


/* The handles' values of segment k stay finite and bounded (as a spline's
** u-form coefficients must): dt m w for both ends, coordinate j. */
static spl_code check_handles (const spl_keys *c, size_t k, size_t j,
                               spl_status *st) {
  const size_t d = c->d;
  const double dt = SPL__KT(c)[k + 1] - SPL__KT(c)[k];
  const double out = SPL__KSOUT(c)[k * d + j] * dt;
  const double in = SPL__KSIN(c)[(k + 1) * d + j] * dt;
  const int constant = SPL__KMOUT(c)[k] == SPL_KEY_CONSTANT;
  if (!constant && !(fabs(out) <= DBL_MAX / 16.0))
    return spl__fail(st, SPL_ENONFINITE,
                     spl__at_value(SPL_FIELD_KEY_OUT_SLOPE, SPL_ITEM_KEY, k, j,
                                   SPL__KSOUT(c)[k * d + j]), NULL,
                     "key %lu: out_slope, coordinate %lu, is too large for "
                     "its segment (%g)", (unsigned long)k + 1,
                     (unsigned long)j + 1, SPL__KSOUT(c)[k * d + j]);
  if (!constant && !(fabs(in) <= DBL_MAX / 16.0))
    return spl__fail(st, SPL_ENONFINITE,
                     spl__at_value(SPL_FIELD_KEY_IN_SLOPE, SPL_ITEM_KEY, k + 1,
                                   j, SPL__KSIN(c)[(k + 1) * d + j]), NULL,
                     "key %lu: in_slope, coordinate %lu, is too large for "
                     "its segment (%g)", (unsigned long)k + 2,
                     (unsigned long)j + 1, SPL__KSIN(c)[(k + 1) * d + j]);
  return SPL_OK;
}


spl_code spl__keys_solve (spl_keys *c, spl_status *st) {
  const size_t n = c->n, d = c->d;
  spl_code rc;
  size_t k, j;
  int side;
  c->solved = 0;
  if (spl_key_extrap_name(c->pre) == NULL
      || spl_key_extrap_name(c->post) == NULL)
    return spl__fail(st, SPL_EARG,
                     spl__at(SPL_FIELD_EXTRAPOLATE, SPL_ITEM_END,
                             spl_key_extrap_name(c->pre) == NULL ? 0 : 1),
                     NULL, "unknown %s extrapolation %d",
                     spl_key_extrap_name(c->pre) == NULL ? "pre" : "post",
                     spl_key_extrap_name(c->pre) == NULL ? (int)c->pre
                                                         : (int)c->post);
  if ((rc = check_points(c, st)) != SPL_OK) return rc;
  for (k = 0; k < n; k++)
    for (side = 0; side < 2; side++)
      if ((rc = check_side(c, k, side, st)) != SPL_OK) return rc;
  /* every side's slope from the given ones and the values: a clamped or
  ** auto slope reads no other slope, so the order does not matter */
  for (k = 0; k < n; k++)
    for (j = 0; j < d; j++) {
      const double in = side_slope(c, k, 0, j), out = side_slope(c, k, 1, j);
      SPL__KSIN(c)[k * d + j] = in;
      SPL__KSOUT(c)[k * d + j] = out;
    }
  for (k = 0; k + 1 < n; k++)
    for (j = 0; j < d; j++)
      if ((rc = check_handles(c, k, j, st)) != SPL_OK) return rc;
  for (k = 0; k < n; k++)
    SPL__KKIND(c)[k] = SPL__KMOUT(c)[k] == SPL_KEY_CONSTANT
                       ? SPL__SEG_CONSTANT
                       : k + 1 < n && SPL__KWOUT(c)[k] == SPL__KEYS_THIRD
                         && SPL__KWIN(c)[k + 1] == SPL__KEYS_THIRD
                       ? SPL__SEG_HERMITE : SPL__SEG_WEIGHTED;
  c->solved = 1;
  return SPL_OK;
}


/* def's arrays into the placed block c. */
static void fill (spl_keys *c, const spl_keys_def *def) {
  const size_t n = c->n, nd = c->n * c->d;
  size_t k;
  memcpy(SPL__KT(c), def->t, n * sizeof(double));
  memcpy(SPL__KV(c), def->v, nd * sizeof(double));
  for (k = 0; k < nd; k++) {
    SPL__KSIN(c)[k] = def->in_slope ? def->in_slope[k] : NAN;
    SPL__KSOUT(c)[k] = def->out_slope ? def->out_slope[k] : NAN;
  }
  for (k = 0; k < n; k++) {
    SPL__KWIN(c)[k] = def->in_weight ? def->in_weight[k] : SPL__KEYS_THIRD;
    SPL__KWOUT(c)[k] = def->out_weight ? def->out_weight[k] : SPL__KEYS_THIRD;
    SPL__KMIN(c)[k] = def->in_mode ? def->in_mode[k] : SPL_KEY_AUTO;
    SPL__KMOUT(c)[k] = def->out_mode ? def->out_mode[k] : SPL_KEY_AUTO;
  }
  c->pre = def->pre;
  c->post = def->post;
}


spl_code spl_keys_build (const spl_keys_def *def, void *mem, size_t memsize,
                         spl_keys **out, spl_status *st) {
  spl_code rc;
  spl_keys *c;
  if (out == NULL) return spl__need(out, SPL_FIELD_OUTPUT, "out", st);
  *out = NULL;
  if ((rc = spl__need(def, SPL_FIELD_POINTS, "def", st)) != SPL_OK) return rc;
  rc = spl__keys_place(mem, memsize, def->n, def->d, &c, st);
  if (rc != SPL_OK) return rc;
  if ((rc = spl__need(def->t, SPL_FIELD_KEY_T, "def->t", st)) != SPL_OK
      || (rc = spl__need(def->v, SPL_FIELD_KEY_V, "def->v", st)) != SPL_OK)
    return rc;
  fill(c, def);
  if ((rc = spl__keys_solve(c, st)) != SPL_OK) return rc;
  *out = c;
  return SPL_OK;
}


static void *alloc_with (spl_alloc_fn alloc, void *ud, void *p, size_t o,
                         size_t nsize) {
  if (alloc != NULL) return alloc(ud, p, o, nsize);
  if (nsize == 0) {
    free(p);
    return NULL;
  }
  return realloc(p, nsize);
}


spl_code spl_keys_new (const spl_keys_def *def, spl_alloc_fn alloc, void *ud,
                       spl_keys **out, spl_status *st) {
  size_t bytes;
  void *mem;
  spl_code rc;
  if (out == NULL) return spl__need(out, SPL_FIELD_OUTPUT, "out", st);
  *out = NULL;
  if ((rc = spl__need(def, SPL_FIELD_POINTS, "def", st)) != SPL_OK) return rc;
  bytes = spl_keys_size(def->n, def->d);
  if (bytes == 0) return spl__keys_place(NULL, 0, def->n, def->d, out, st);
  mem = alloc_with(alloc, ud, NULL, 0, bytes);
  if (mem == NULL)
    return spl__fail(st, SPL_ENOMEM, spl__at(SPL_FIELD_NONE, SPL_ITEM_NONE, 0),
                     NULL, "out of memory (%lu bytes)", (unsigned long)bytes);
  rc = spl_keys_build(def, mem, bytes, out, st);
  if (rc != SPL_OK) {
    alloc_with(alloc, ud, mem, bytes, 0);
    return rc;
  }
  (*out)->owned = 1;  /* spl_keys_free frees it */
  (*out)->alloc = alloc;
  (*out)->ud = ud;
  return SPL_OK;
}


void spl_keys_free (spl_keys *c) {
  if (c == NULL || c->magic != SPL__KEYS_MAGIC || !c->owned) return;
  c->magic = 0;
  alloc_with(c->alloc, c->ud, c, c->bytes, 0);
}


void spl_keys_def_of (const spl_keys *c, spl_keys_def *def) {
  if (def == NULL) return;
  memset(def, 0, sizeof *def);
  if (spl__keys_check(c, NULL) != SPL_OK) return;
  def->n = c->n;
  def->d = c->d;
  def->t = SPL__KT(c);
  def->v = SPL__KV(c);
  def->in_mode = SPL__KMIN(c);
  def->out_mode = SPL__KMOUT(c);
  def->in_slope = SPL__KSIN(c);
  def->out_slope = SPL__KSOUT(c);
  def->in_weight = SPL__KWIN(c);
  def->out_weight = SPL__KWOUT(c);
  def->pre = c->pre;
  def->post = c->post;
}


size_t spl_keys_count (const spl_keys *c) {
  return spl__keys_check(c, NULL) == SPL_OK ? c->n : 0;
}


size_t spl_keys_dim (const spl_keys *c) {
  return spl__keys_check(c, NULL) == SPL_OK ? c->d : 0;
}


void spl_keys_domain (const spl_keys *c, double *t_first, double *t_last) {
  const int ok = spl__keys_check(c, NULL) == SPL_OK;
  if (t_first != NULL) *t_first = ok ? SPL__KT(c)[0] : 0.0;
  if (t_last != NULL) *t_last = ok ? SPL__KT(c)[c->n - 1] : 0.0;
}
