/*
** lua_geom.c -- the geometry methods of a spline object: length, the
** inverse, sampling in t or in arc length, bounds, the nearest point (one
** or many), plane crossings, curvature, flattening, y(x) roots and
** integrals, the bending energy and the largest curvature. The length
** table, the bounding-volume hierarchy and the frame table the queries need are built on first use and kept as the block's
** own user values (userdata, so the GC owns them): they go with the
** block, so an edit that makes a new block starts without them, and a
** set, which changes the block in place, drops them.
**
** Every method that allocates holds the block on the stack (lspl_hold)
** and its caches too, so that Lua code run meanwhile (a finalizer, during
** a collection an allocation starts) cannot free what the method reads.
*/
#include <math.h>
#include <string.h>

#include "lua_binding.h"

void lspl_forget_caches (lua_State *L, int obj) {
  int slot;
  lua_getiuservalue(L, obj, LSPL_UV_BLOCK);
  for (slot = 1; slot <= LSPL_BLOCK_NUV; slot++) {
    lua_pushnil(L);
    lua_setiuservalue(L, -2, slot);
  }
  lua_pop(L, 1);
}


/* The cached array in user value slot of the block at stack index blk (the
** held block of s), made by fill on first use, left on the stack so that
** it lives as long as the call. */
const double *lspl_cached (lua_State *L, int blk, const spl_spline *s,
                           int slot, size_t count, lspl_fill_fn fill,
                           const char *fname) {
  double *v;
  spl_status st;
  if (lua_getiuservalue(L, blk, slot) == LUA_TUSERDATA)
    return (const double *)lua_touserdata(L, -1);
  lua_pop(L, 1);
  v = lspl_scratch(L, count);
  if (fill(s, v, &st) != SPL_OK) lspl_status_fail(L, 1, fname, &st, NULL, NULL);
  lua_pushvalue(L, -1);
  lua_setiuservalue(L, blk, slot);
  return v;
}


/* The cumulative length at each knot (n doubles) of the held block. */
const double *lspl_length_table (lua_State *L, int blk, const spl_spline *s,
                                 const char *fname) {
  return lspl_cached(L, blk, s, LSPL_CACHE_CUM, spl_count(s),
                     spl_length_table, fname);
}

static const double *length_table (lua_State *L, int blk,
                                   const spl_spline *s) {
  return lspl_length_table(L, blk, s, "length");
}


/* The bounding-volume hierarchy over the segments. */
static const double *hierarchy (lua_State *L, int blk, const spl_spline *s,
                                const char *fname) {
  if (lua_getiuservalue(L, blk, LSPL_CACHE_BVH) == LUA_TUSERDATA)
    return (const double *)lua_touserdata(L, -1);  /* made: no size */
  lua_pop(L, 1);
  return lspl_cached(L, blk, s, LSPL_CACHE_BVH,
                     spl_bvh_size(spl_count(s), spl_dim(s)), spl_bvh_build,
                     fname);
}


/* The rotation-minimising frames' table from the Frenet normal: the
** block's cache LSPL_CACHE_FRAMES (s:frame in lua_rail.c, ffi_cache). */
spl_code lspl_fill_frame_table (const spl_spline *s, double *out,
                                spl_status *st) {
  return spl_frame_table(s, NULL, out, st);
}


/* core.ffi_cache(s, "length" | "hierarchy" | "frames") -> the cached
** array itself (a userdata of doubles), made now if need be: the FFI path
** (lua/spline/ffi.lua) reads the very caches the C methods use (frames:
** s:frame's table of the rotation-minimising frames, d = 3). */
static int l_ffi_cache (lua_State *L) {
  static const char *const kinds[] = {"length", "hierarchy", "frames", NULL};
  const int kind = luaL_checkoption(L, 2, NULL, kinds);
  const spl_spline *s;
  lua_settop(L, 1);
  s = lspl_hold(L);
  if (kind == 0) length_table(L, 2, s);
  else if (kind == 1) hierarchy(L, 2, s, "closest");
  else if (spl_dim(s) != 3)
    return lspl_argfail(L, 1, "ffi_cache", "frames: d = 3 only");
  else
    lspl_cached(L, 2, s, LSPL_CACHE_FRAMES, spl_frame_table_size(spl_count(s)),
                lspl_fill_frame_table, "frame");
  return 1;
}


/* s:length([t0, t1]) -> the arc length (default: the whole domain) */
static int m_length (lua_State *L) {
  const spl_spline *s = tospline(L, 1);
  double t0, t1, len;
  spl_status st;
  spl_domain(s, &t0, &t1);
  if (lua_isnoneornil(L, 2)) {
    lua_settop(L, 1);
    s = lspl_hold(L);
    lua_pushnumber(L, length_table(L, 2, s)[spl_count(s) - 1]);
    return 1;
  }
  t0 = lspl_checknumber(L, 2, "length");
  t1 = lspl_optnumber(L, 3, t1, "length");
  if (spl_length(s, t0, t1, &len, &st) != SPL_OK)
    return lspl_status_fail(L, 1, "length", &st, NULL, NULL);
  lua_pushnumber(L, len);
  return 1;
}


/* s:at_length(L) -> t */
static int m_at_length (lua_State *L) {
  const double d = lspl_checknumber(L, 2, "at_length");
  const spl_spline *s;
  double t;
  spl_status st;
  lua_settop(L, 2);
  s = lspl_hold(L);
  if (spl_at_length(s, length_table(L, 3, s), d, &t, &st) != SPL_OK)
    return lspl_status_fail(L, 1, "at_length", &st, NULL, NULL);
  lua_pushnumber(L, t);
  return 1;
}


/* s:sample(m [, mode [, out]]): m points evenly spaced in t ("t", the
** default) or in arc length ("length"), the first and the last at the two
** ends of the domain (also when periodic); out a spline.array (m by d) to
** fill. */
static int m_sample (lua_State *L) {
  static const char *const modes[] = {"t", "length", NULL};
  const spl_spline *s = tospline(L, 1);
  const lua_Integer m = lspl_checkinteger(L, 2, "sample");
  const size_t d = spl_dim(s), n = spl_count(s);
  const int mode = lua_isnoneornil(L, 3) ? 0
                 : lua_type(L, 3) == LUA_TSTRING
                   ? lspl_find_name(lua_tostring(L, 3), modes) : -1;
  const double *cum = NULL;
  lspl_array *out;
  double t0, t1, *v;
  spl_cursor cur = SPL_CURSOR_INIT;
  spl_status st;
  size_t i;
  if (m < 2) return lspl_argfail(L, 1, "sample", "m must be >= 2, got %d", (int)m);
  if ((size_t)m > ((size_t)-1 / sizeof(double)) / (d + 1))
    return lspl_argfail(L, 1, "sample", "m is too large (%d)", (int)m);
  if (mode < 0)
    return lspl_argfail(L, 2, "sample", "unknown mode '%s' (t or length)",
                        lua_type(L, 3) == LUA_TSTRING ? lua_tostring(L, 3)
                                                       : luaL_typename(L, 3));
  spl_domain(s, &t0, &t1);
  out = lspl_test_array(L, 4);
  if (out != NULL && (out->m != (size_t)m || out->d != d))
    return lspl_argfail(L, 3, "sample", "out is %d by %d, expected %d by %d",
                        (int)out->m, (int)out->d, (int)m, (int)d);
  if (out == NULL && !lua_isnoneornil(L, 4))
    return lspl_argfail(L, 3, "sample", "out: spline.array expected, got %s",
                        luaL_typename(L, 4));
  lua_settop(L, 4);
  s = lspl_hold(L);  /* index 5 */
  v = out ? NULL : lspl_scratch(L, (size_t)m * d);
  if (mode == 1) {
    cum = length_table(L, 5, s);
    if (spl_sample_length(s, cum, (size_t)m, NULL, out ? out->v : v, &st)
        != SPL_OK)
      return lspl_status_fail(L, 1, "sample", &st, NULL, NULL);
  }
  else
    for (i = 0; i < (size_t)m; i++) {
      double *dst = (out ? out->v : v) + i * d;
      const double t = t0 + (t1 - t0) * ((double)i / (double)(m - 1));
      if (i + 1 == (size_t)m)  /* exactly the last point (closing, if periodic) */
        memcpy(dst, spl_points(s) + (n - 1) * d, d * sizeof(double));
      else
        spl_eval(s, t, 0, dst, &cur, NULL);  /* t is finite and in range */
    }
  if (out != NULL) { lua_pushvalue(L, 4); return 1; }
  lspl_push_points(L, v, (size_t)m, d);
  return 1;
}


/* s:bounds([k]) -> lo, hi (points; numbers when d = 1): of the whole curve,
** or of segment k */
static int m_bounds (lua_State *L) {
  const spl_spline *s = tospline(L, 1);
  const size_t d = spl_dim(s);
  const lua_Integer k = lspl_optinteger(L, 2, -1, "bounds");  /* -1: all */
  double *lo;
  spl_status st;
  if (!lua_isnoneornil(L, 2) && (k < 1 || (size_t)k >= spl_count(s)))
    return lspl_argfail(L, 1, "bounds", "segment %d out of range 1..%d",
                        (int)k, (int)spl_count(s) - 1);
  lua_settop(L, 2);
  s = lspl_hold(L);
  lo = lspl_scratch(L, 2 * d);
  if (spl_bounds(s, k < 1 ? (size_t)-1 : (size_t)k - 1, lo, lo + d, &st)
      != SPL_OK)
    return lspl_status_fail(L, 1, "bounds", &st, NULL, NULL);
  lspl_push_point(L, lo, d);
  lspl_push_point(L, lo + d, d);
  return 2;
}


/* Queries of at most this dimension keep their doubles on the C stack:
** a scratch userdata costs an allocation per call. */
#define LOCAL_D 4

/* Where closest's point goes: a new table, nowhere (point = false), or
** into the caller's table (point = out) at stack index `into`. */
typedef struct near_out {
  int none, into, positional;
} near_out;


/* The point's destination at index v (opts.point, or the positional
** third argument: what names it in errors) into w: nil, false or a
** table. */
static void read_point_out (lua_State *L, int v, near_out *w, int arg,
                            const char *fname, const char *what) {
  switch (lua_type(L, v)) {
    case LUA_TNONE: case LUA_TNIL: return;
    case LUA_TTABLE: w->into = v; return;
    case LUA_TBOOLEAN: if (!lua_toboolean(L, v)) { w->none = 1; return; }
    /* FALLTHROUGH */
    default:
      lspl_argfail(L, arg, fname, "%s: a table to fill or false expected, "
                   "got %s", what, lua_type(L, v) == LUA_TBOOLEAN ? "true"
                   : luaL_typename(L, v));
  }
}


/* The options of closest: at index idx a table (range = {t0, t1}, hint =
** t, point = false | out; range points into r), or the positional form
** s:closest(q, hint, point) with the hint a number or nil at idx and the
** point's destination at idx + 1 (the per-frame form without a table:
** docs/lua.md, "Per-frame calls"). The options' values stay on the stack
** (lspl_opt_read's slots): point's table is filled from there. */
static void read_near (lua_State *L, int idx, spl_near_opts *o, double *r,
                       double *hint, near_out *w, const char *fname) {
  static const char *const keys[] = {"range", "hint", "point", NULL};
  const int type = lua_type(L, idx);
  unsigned present;
  int v;
  memset(o, 0, sizeof *o);
  memset(w, 0, sizeof *w);
  if (type != LUA_TTABLE) {
    if (type == LUA_TNUMBER) {
      *hint = (double)lua_tonumber(L, idx);
      o->hint = hint;
      w->positional = 1;
    }
    else if (type != LUA_TNONE && type != LUA_TNIL)
      lspl_argfail(L, idx - 1, fname, "a hint (number) or a table of "
                   "options expected, got %s", luaL_typename(L, idx));
    read_point_out(L, idx + 1, w, idx, fname, "point");
    return;
  }
  if (!lua_isnoneornil(L, idx + 1))
    lspl_argfail(L, idx, fname, "with a table of options the point's "
                 "destination is opts.point, got a third argument (%s)",
                 luaL_typename(L, idx + 1));
  present = lspl_opt_read(L, idx, keys, idx - 1, fname, &v);
  if (present & 1u) {  /* range */
    if (!lua_istable(L, v) || lua_rawlen(L, v) != 2)
      lspl_argfail(L, idx - 1, fname, "opts.range: a table of 2 numbers {t0, "
                   "t1} expected, got %s", lua_istable(L, v)
                   ? lua_pushfstring(L, "%d values", (int)lua_rawlen(L, v))
                   : luaL_typename(L, v));
    r[0] = lspl_number_at(L, v, 1, idx - 1, fname, "opts.range");
    r[1] = lspl_number_at(L, v, 2, idx - 1, fname, "opts.range");
    o->range = r;
  }
  if (present & 2u) {  /* hint */
    if (lua_type(L, v + 1) != LUA_TNUMBER)
      lspl_argfail(L, idx - 1, fname, "opts.hint: number expected, got %s",
                   luaL_typename(L, v + 1));
    *hint = (double)lua_tonumber(L, v + 1);
    o->hint = hint;
  }
  if (present & 4u)  /* point */
    read_point_out(L, v + 2, w, idx - 1, fname, "opts.point");
}


/* A failed query's message: the options' names for their fields (the hint
** as argument #2 when it was given as a number). */
static int near_error (lua_State *L, int arg, const char *fname,
                       const spl_status *st, const near_out *w) {
  if (st->field == SPL_FIELD_HINT && w->positional)
    return lspl_status_fail(L, arg, fname, st, "hint", "hint");
  if (st->field == SPL_FIELD_RANGE || st->field == SPL_FIELD_HINT)
    return lspl_option_fail(L, arg, fname, st,
                            st->field == SPL_FIELD_RANGE ? "range" : "hint");
  return lspl_status_fail(L, 1, fname, st, NULL, NULL);
}


/* p[0..d-1] into the table at index t, at 1..d. */
static void fill_point (lua_State *L, int t, const double *p, size_t d) {
  size_t j;
  for (j = 0; j < d; j++) {
    lua_pushnumber(L, p[j]);
    lua_rawseti(L, t, (lua_Integer)j + 1);
  }
}


/* s:closest(p [, opts]) or s:closest(p, hint [, point]) -> t, distance
** [, point] */
static int m_closest (lua_State *L) {
  const spl_spline *s;
  spl_near_opts o;
  near_out w;
  size_t d;
  double local[2 * LOCAL_D], *q, t, dist, r[2], hint;
  spl_status st;
  lua_settop(L, 4);
  s = lspl_hold(L);  /* index 5 */
  d = spl_dim(s);
  q = d <= LOCAL_D ? local : lspl_scratch(L, 2 * d);
  lspl_read_point(L, 2, d, q, 1, "closest", "point", 0);
  read_near(L, 3, &o, r, &hint, &w, "closest");
  if (spl_closest_opts(s, hierarchy(L, 5, s, "closest"), q, &o, &t, &dist,
                       q + d, &st) != SPL_OK)
    return near_error(L, 2, "closest", &st, &w);
  lua_pushnumber(L, t);
  lua_pushnumber(L, dist);
  if (w.none) return 2;
  if (w.into) {
    fill_point(L, w.into, q + d, d);
    lua_pushvalue(L, w.into);
  }
  else lspl_push_point(L, q + d, d);
  return 3;
}


/* s:closest_many(qs [, out]) -> ts, dists (tables of m numbers), or out: a
** spline.array of m by 2 filled with rows (t, dist). qs is a table of
** points or a spline.array of m by d. Each query after the first is hinted
** with the answer before it. */
static int m_closest_many (lua_State *L) {
  const lspl_array *qa, *out;
  const spl_spline *s;
  spl_near_opts o;
  size_t d, m, i;
  double *qs, *ts, *ds;
  spl_status st;
  lua_settop(L, 3);
  s = lspl_hold(L);  /* index 4 */
  d = spl_dim(s);
  qa = lspl_test_array(L, 2);
  out = lspl_test_array(L, 3);
  if (qa == NULL && !lua_istable(L, 2))
    return lspl_argfail(L, 1, "closest_many", "qs: a table of points or a "
                        "spline.array expected, got %s", luaL_typename(L, 2));
  if (qa != NULL && qa->d != d)
    return lspl_argfail(L, 1, "closest_many", "qs: points of dimension %d "
                        "expected, got a spline.array of dimension %d",
                        (int)d, (int)qa->d);
  m = qa ? qa->m : lua_rawlen(L, 2);
  if (out == NULL && !lua_isnil(L, 3))
    return lspl_argfail(L, 2, "closest_many", "out: spline.array expected, "
                        "got %s", luaL_typename(L, 3));
  if (out != NULL && (out->m != m || out->d != 2))
    return lspl_argfail(L, 2, "closest_many", "out is %d by %d, expected %d "
                        "by 2", (int)out->m, (int)out->d, (int)m);
  if (m > ((size_t)-1 / sizeof(double)) / (d + 2))
    return lspl_argfail(L, 1, "closest_many", "too many points (%d)", (int)m);
  qs = qa ? NULL : lspl_scratch(L, m * d);
  ts = lspl_scratch(L, 2 * m);
  ds = ts + m;
  for (i = 0; qa == NULL && i < m; i++) {
    lua_rawgeti(L, 2, (lua_Integer)i + 1);
    lspl_read_point(L, -1, d, qs + i * d, 1, "closest_many", "qs[%d]",
                    (int)i + 1);
    lua_pop(L, 1);
  }
  memset(&o, 0, sizeof o);
  o.chain = 1;
  if (spl_closest_many(s, hierarchy(L, 4, s, "closest_many"),
                       qa ? qa->v : qs, m, &o, ts, ds, NULL, &st) != SPL_OK)
    return lspl_status_fail(L, 1, "closest_many", &st, NULL,
                            lua_pushfstring(L, "qs[%d]", (int)st.index + 1));
  if (out != NULL) {
    for (i = 0; i < m; i++) {
      ((lspl_array *)out)->v[2 * i] = ts[i];
      ((lspl_array *)out)->v[2 * i + 1] = ds[i];
    }
    lua_pushvalue(L, 3);
    return 1;
  }
  lspl_push_points(L, ts, m, 1);
  lspl_push_points(L, ds, m, 1);
  return 2;
}


/* s:crossings(normal, c) -> every t where normal . P(t) = c, ascending */
static int m_crossings (lua_State *L) {
  const spl_spline *s;
  double *nv, *ts, c;
  size_t d, count;
  spl_status st;
  lua_settop(L, 3);
  s = lspl_hold(L);  /* index 4 */
  d = spl_dim(s);
  nv = lspl_scratch(L, d);
  lspl_read_point(L, 2, d, nv, 1, "crossings", "normal", 0);
  c = lspl_checknumber(L, 3, "crossings");
  if (spl_crossings(s, hierarchy(L, 4, s, "crossings"), nv, c, NULL, 0,
                    &count, &st) != SPL_OK)
    return lspl_status_fail(L, st.field == SPL_FIELD_QUERY ? 2 : 1,
                            "crossings", &st, NULL, NULL);
  ts = lspl_scratch(L, count);
  spl_crossings(s, hierarchy(L, 4, s, "crossings"), nv, c, ts, count, &count,
                NULL);
  lspl_push_points(L, ts, count, 1);
  return 1;
}


/* s:flatten(tol) -> a polyline within tol of the curve (an array of
** points) */
static int m_flatten (lua_State *L) {
  const spl_spline *s;
  double tol, *p;
  size_t count;
  spl_status st;
  lua_settop(L, 2);
  if (!lua_isnumber(L, 2))
    return lspl_argfail(L, 1, "flatten", "tolerance must be a positive "
                        "number, got %s", lua_isnil(L, 2) ? "nil"
                        : lua_type(L, 2) == LUA_TSTRING ? lua_tostring(L, 2)
                        : luaL_typename(L, 2));
  tol = (double)lua_tonumber(L, 2);
  s = lspl_hold(L);
  if (spl_flatten(s, tol, NULL, NULL, 0, &count, &st) != SPL_OK)
    return lspl_status_fail(L, 1, "flatten", &st, NULL, NULL);
  p = lspl_scratch(L, count * spl_dim(s));
  spl_flatten(s, tol, NULL, p, count, &count, NULL);
  lspl_push_points(L, p, count, spl_dim(s));
  return 1;
}


/* s:curvature(t) -> k [, signed k when d = 2] */
static int m_curvature (lua_State *L) {
  const spl_spline *s = tospline(L, 1);
  const double t = lspl_checknumber(L, 2, "curvature");
  double k, sk;
  spl_status st;
  if (spl_curvature(s, t, &k, &sk, &st) != SPL_OK)
    return lspl_status_fail(L, 1, "curvature", &st, NULL, NULL);
  lua_pushnumber(L, k);
  if (spl_dim(s) != 2) return 1;
  lua_pushnumber(L, sk);
  return 2;
}


/* s:roots(y) -> an array of every t where the 1-D spline equals y */
static int m_roots (lua_State *L) {
  const double y = lspl_checknumber(L, 2, "roots");
  const spl_spline *s;
  size_t count;
  double *ts;
  spl_status st;
  lua_settop(L, 2);
  s = lspl_hold(L);
  if (spl_roots(s, y, NULL, 0, &count, &st) != SPL_OK)
    return lspl_status_fail(L, 1, "roots", &st, NULL, NULL);
  ts = lspl_scratch(L, count);
  spl_roots(s, y, ts, count, &count, NULL);
  lspl_push_points(L, ts, count, 1);
  return 1;
}


/* The optional range [t0, t1] at arguments 2 and 3 (default: the domain). */
static void opt_range (lua_State *L, const spl_spline *s, double *t0,
                       double *t1, const char *fname) {
  spl_domain(s, t0, t1);
  *t0 = lspl_optnumber(L, 2, *t0, fname);
  *t1 = lspl_optnumber(L, 3, *t1, fname);
}


typedef spl_code (*range_fn) (const spl_spline *s, double t0, double t1,
                              double *out, spl_status *st);


/* A number over the optional range: s:integral, s:energy. */
static int range_number (lua_State *L, range_fn f, const char *fname) {
  const spl_spline *s = tospline(L, 1);
  double t0, t1, v;
  spl_status st;
  opt_range(L, s, &t0, &t1, fname);
  if (f(s, t0, t1, &v, &st) != SPL_OK)
    return lspl_status_fail(L, 1, fname, &st, NULL, NULL);
  lua_pushnumber(L, v);
  return 1;
}


/* s:integral([t0, t1]) -> the integral of the 1-D spline */
static int m_integral (lua_State *L) {
  return range_number(L, spl_integral, "integral");
}


/* s:energy([t0, t1]) -> the bending energy (default: the whole domain) */
static int m_energy (lua_State *L) {
  return range_number(L, spl_energy, "energy");
}


/* s:max_curvature([t0, t1]) -> k, t: the largest curvature and where */
static int m_max_curvature (lua_State *L) {
  const spl_spline *s = tospline(L, 1);
  double t0, t1, t, k;
  spl_status st;
  opt_range(L, s, &t0, &t1, "max_curvature");
  if (spl_max_curvature(s, t0, t1, &t, &k, &st) != SPL_OK)
    return lspl_status_fail(L, 1, "max_curvature", &st, NULL, NULL);
  lua_pushnumber(L, k);
  lua_pushnumber(L, t);
  return 2;
}


const luaL_Reg lspl_geometry_methods[] = {
  {"length", m_length},
  {"at_length", m_at_length},
  {"sample", m_sample},
  {"bounds", m_bounds},
  {"closest", m_closest},
  {"closest_many", m_closest_many},
  {"crossings", m_crossings},
  {"flatten", m_flatten},
  {"curvature", m_curvature},
  {"roots", m_roots},
  {"integral", m_integral},
  {"energy", m_energy},
  {"max_curvature", m_max_curvature},
  {NULL, NULL}
};


const luaL_Reg lspl_geometry_functions[] = {
  {"ffi_cache", l_ffi_cache},
  {NULL, NULL}
};
