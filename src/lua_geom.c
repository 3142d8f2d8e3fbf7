/*
** lua_geom.c -- the geometry methods of a spline object: length, the
** inverse, sampling in t or in arc length, bounds, the nearest point,
** curvature, y(x) roots and integrals, the bending energy and the
** largest curvature. The length table and the boxes a
** query needs are built on first use and kept as the block's own user
** values (userdata, so the GC owns them): they go with the block, so an
** edit that makes a new block starts without them, and a set, which
** changes the block in place, drops them.
**
** Every method that allocates holds the block on the stack (lspl_hold)
** and its caches too, so that Lua code run meanwhile (a finalizer, during
** a collection an allocation starts) cannot free what the method reads.
*/
#include <math.h>
#include <string.h>

#include "lua_binding.h"

enum { CACHE_CUM = 1, CACHE_BOXES = 2 };  /* the block's user values */


void lspl_forget_geometry (lua_State *L, int obj) {
  int slot;
  lua_getiuservalue(L, obj, LSPL_UV_BLOCK);
  for (slot = CACHE_CUM; slot <= CACHE_BOXES; slot++) {
    lua_pushnil(L);
    lua_setiuservalue(L, -2, slot);
  }
  lua_pop(L, 1);
}


typedef spl_code (*fill_fn) (const spl_spline *s, double *out,
                             spl_status *st);


/* The cached array in user value slot of the block at stack index blk (the
** held block of s), made by fill on first use, left on the stack so that
** it lives as long as the call. */
static const double *cached (lua_State *L, int blk, const spl_spline *s,
                             int slot, size_t count, fill_fn fill,
                             const char *fname) {
  double *v;
  spl_status st;
  if (lua_getiuservalue(L, blk, slot) == LUA_TUSERDATA)
    return (const double *)lua_touserdata(L, -1);
  lua_pop(L, 1);
  v = lspl_scratch(L, count);
  if (fill(s, v, &st) != SPL_OK) lspl_argfail(L, 1, fname, "%s", st.message);
  lua_pushvalue(L, -1);
  lua_setiuservalue(L, blk, slot);
  return v;
}


/* The cumulative length at each knot (n doubles) of the held block. */
static const double *length_table (lua_State *L, int blk,
                                   const spl_spline *s) {
  return cached(L, blk, s, CACHE_CUM, spl_count(s), spl_length_table,
                "length");
}


/* Every segment's box and the group boxes spl_closest prunes with. */
static const double *boxes (lua_State *L, int blk, const spl_spline *s) {
  return cached(L, blk, s, CACHE_BOXES,
                spl_boxes_size(spl_count(s), spl_dim(s)), spl_boxes,
                "closest");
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
    return lspl_argfail(L, 1, "length", "%s", st.message);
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
    return lspl_argfail(L, 1, "at_length", "%s", st.message);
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
  if (mode == 1) cum = length_table(L, 5, s);
  v = out ? NULL : lspl_scratch(L, d);
  if (out == NULL) lua_createtable(L, (int)m, 0); else lua_pushvalue(L, 4);
  for (i = 0; i < (size_t)m; i++) {
    double *dst = out ? out->v + i * d : v;
    double t = t0 + (t1 - t0) * ((double)i / (double)(m - 1));
    if (mode == 1 && i > 0 && i + 1 < (size_t)m
        && spl_at_length(s, cum, cum[n - 1] * ((double)i / (double)(m - 1)),
                         &t, &st) != SPL_OK)
      return lspl_argfail(L, 1, "sample", "%s", st.message);
    if (i + 1 == (size_t)m)  /* exactly the last point (closing, if periodic) */
      memcpy(dst, spl_points(s) + (n - 1) * d, d * sizeof(double));
    else
      spl_eval(s, t, 0, dst, &cur, NULL);  /* t is finite and in range */
    if (out == NULL) {
      lspl_push_point(L, v, d);
      lua_rawseti(L, -2, (lua_Integer)i + 1);
    }
  }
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
    return lspl_argfail(L, 1, "bounds", "%s", st.message);
  lspl_push_point(L, lo, d);
  lspl_push_point(L, lo + d, d);
  return 2;
}


/* s:closest(p) -> t, distance */
static int m_closest (lua_State *L) {
  const spl_spline *s;
  size_t d;
  double *q, t, dist;
  spl_status st;
  lua_settop(L, 2);
  s = lspl_hold(L);  /* index 3 */
  d = spl_dim(s);
  q = lspl_scratch(L, d);
  lspl_read_point(L, 2, d, q, 1, "closest", "point", 0);
  if (spl_closest(s, q, boxes(L, 3, s), &t, &dist, &st) != SPL_OK)
    return lspl_argfail(L, 1, "closest", "%s", st.message);
  lua_pushnumber(L, t);
  lua_pushnumber(L, dist);
  return 2;
}


/* s:curvature(t) -> k [, signed k when d = 2] */
static int m_curvature (lua_State *L) {
  const spl_spline *s = tospline(L, 1);
  const double t = lspl_checknumber(L, 2, "curvature");
  double k, sk;
  spl_status st;
  if (spl_curvature(s, t, &k, &sk, &st) != SPL_OK)
    return lspl_argfail(L, 1, "curvature", "%s", st.message);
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
    return lspl_argfail(L, 1, "roots", "%s", st.message);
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
    return lspl_argfail(L, 1, fname, "%s", st.message);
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
    return lspl_argfail(L, 1, "max_curvature", "%s", st.message);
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
  {"curvature", m_curvature},
  {"roots", m_roots},
  {"integral", m_integral},
  {"energy", m_energy},
  {"max_curvature", m_max_curvature},
  {NULL, NULL}
};
