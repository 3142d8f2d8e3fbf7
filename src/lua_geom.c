/*
** lua_geom.c -- the geometry methods of a spline object: length, the
** inverse, sampling in t or in arc length, bounds, the nearest point,
** curvature. The length table and the boxes a query needs are built on
** first use and kept as the object's user value 4 (userdata, so the GC
** owns them); every edit drops them.
*/
#include <math.h>
#include <string.h>

#include "lua_spline_int.h"


void lspl_forget_geometry (lua_State *L, int obj) {
  lua_pushnil(L);
  lua_setiuservalue(L, obj, 4);
}


/* The cache table of the object at index 1, left on the stack. */
static void cache (lua_State *L) {
  if (lua_getiuservalue(L, 1, 4) != LUA_TTABLE) {
    lua_pop(L, 1);
    lua_newtable(L);
    lua_pushvalue(L, -1);
    lua_setiuservalue(L, 1, 4);
  }
}


typedef spl_code (*fill_fn) (const spl_spline *s, double *out,
                             spl_status *st);


/* The cached array `key` of `count` doubles, made by fill on first use. */
static const double *cached (lua_State *L, const spl_spline *s,
                             const char *key, size_t count, fill_fn fill,
                             const char *fname) {
  double *v;
  spl_status st;
  cache(L);
  if (lua_getfield(L, -1, key) == LUA_TUSERDATA) {
    v = (double *)lua_touserdata(L, -1);
    lua_pop(L, 2);
    return v;
  }
  lua_pop(L, 1);
  v = lspl_scratch(L, count);
  if (fill(s, v, &st) != SPL_OK) lspl_argfail(L, 1, fname, "%s", st.message);
  lua_setfield(L, -2, key);
  lua_pop(L, 1);
  return v;
}


/* The cumulative length at each knot (n doubles). */
static const double *length_table (lua_State *L, const spl_spline *s) {
  return cached(L, s, "cum", spl_count(s), spl_length_table, "length");
}


/* Every segment's box and the group boxes spl_closest prunes with. */
static const double *boxes (lua_State *L, const spl_spline *s) {
  return cached(L, s, "boxes", spl_boxes_size(spl_count(s), spl_dim(s)),
                spl_boxes, "closest");
}


/* s:length([t0, t1]) -> the arc length (default: the whole domain) */
static int m_length (lua_State *L) {
  const spl_spline *s = tospline(L, 1);
  double t0, t1, len;
  spl_status st;
  spl_domain(s, &t0, &t1);
  if (lua_isnoneornil(L, 2)) {
    lua_pushnumber(L, length_table(L, s)[spl_count(s) - 1]);
    return 1;
  }
  t0 = (double)luaL_checknumber(L, 2);
  t1 = (double)luaL_optnumber(L, 3, t1);
  if (spl_length(s, t0, t1, &len, &st) != SPL_OK)
    return lspl_argfail(L, 1, "length", "%s", st.message);
  lua_pushnumber(L, len);
  return 1;
}


/* s:at_length(L) -> t */
static int m_at_length (lua_State *L) {
  const spl_spline *s = tospline(L, 1);
  const double d = (double)luaL_checknumber(L, 2);
  double t;
  spl_status st;
  if (spl_at_length(s, length_table(L, s), d, &t, &st) != SPL_OK)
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
  const lua_Integer m = luaL_checkinteger(L, 2);
  const size_t d = spl_dim(s), n = spl_count(s);
  const int mode = lspl_find_name(luaL_optstring(L, 3, "t"), modes);
  const double *cum = NULL;
  lspl_array *out;
  double t0, t1, *v;
  spl_cursor cur = SPL_CURSOR_INIT;
  spl_status st;
  size_t i;
  if (m < 2) return lspl_argfail(L, 1, "sample", "m must be >= 2, got %d", (int)m);
  if (mode < 0)
    return lspl_argfail(L, 2, "sample", "unknown mode '%s' (t or length)",
                        lua_tostring(L, 3));
  spl_domain(s, &t0, &t1);
  out = lspl_test_array(L, 4);
  if (out != NULL && (out->m != (size_t)m || out->d != d))
    return lspl_argfail(L, 3, "sample", "out is %d by %d, expected %d by %d",
                        (int)out->m, (int)out->d, (int)m, (int)d);
  if (out == NULL && !lua_isnoneornil(L, 4))
    return lspl_argfail(L, 3, "sample", "out: spline.array expected, got %s",
                        luaL_typename(L, 4));
  lua_settop(L, 4);
  if (mode == 1) cum = length_table(L, s);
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
  const lua_Integer k = luaL_optinteger(L, 2, 0);
  double *lo;
  spl_status st;
  if (k < 0 || (size_t)k >= spl_count(s))
    return lspl_argfail(L, 1, "bounds", "segment %d out of range 1..%d",
                        (int)k, (int)spl_count(s) - 1);
  lo = lspl_scratch(L, 2 * d);
  if (spl_bounds(s, k == 0 ? (size_t)-1 : (size_t)k - 1, lo, lo + d, &st)
      != SPL_OK)
    return lspl_argfail(L, 1, "bounds", "%s", st.message);
  lspl_push_point(L, lo, d);
  lspl_push_point(L, lo + d, d);
  return 2;
}


/* s:closest(p) -> t, distance */
static int m_closest (lua_State *L) {
  const spl_spline *s = tospline(L, 1);
  const size_t d = spl_dim(s);
  double *q, t, dist;
  spl_status st;
  lua_settop(L, 2);
  q = lspl_scratch(L, d);
  lspl_read_point(L, 2, d, q, 1, "closest", "point", 0);
  if (spl_closest(s, q, boxes(L, s), &t, &dist, &st) != SPL_OK)
    return lspl_argfail(L, 1, "closest", "%s", st.message);
  lua_pushnumber(L, t);
  lua_pushnumber(L, dist);
  return 2;
}


/* s:curvature(t) -> k [, signed k when d = 2] */
static int m_curvature (lua_State *L) {
  const spl_spline *s = tospline(L, 1);
  const double t = (double)luaL_checknumber(L, 2);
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
  const spl_spline *s = tospline(L, 1);
  const double y = (double)luaL_checknumber(L, 2);
  size_t count;
  double *ts;
  spl_status st;
  if (spl_roots(s, y, NULL, 0, &count, &st) != SPL_OK)
    return lspl_argfail(L, 1, "roots", "%s", st.message);
  ts = lspl_scratch(L, count);
  spl_roots(s, y, ts, count, &count, NULL);
  lspl_push_points(L, ts, count, 1);
  return 1;
}


/* s:integral([t0, t1]) -> the integral of the 1-D spline */
static int m_integral (lua_State *L) {
  const spl_spline *s = tospline(L, 1);
  double t0, t1, I;
  spl_status st;
  spl_domain(s, &t0, &t1);
  t0 = (double)luaL_optnumber(L, 2, t0);
  t1 = (double)luaL_optnumber(L, 3, t1);
  if (spl_integral(s, t0, t1, &I, &st) != SPL_OK)
    return lspl_argfail(L, 1, "integral", "%s", st.message);
  lua_pushnumber(L, I);
  return 1;
}


static void set_point_field (lua_State *L, const char *key, const double *p,
                             size_t d) {
  lspl_push_point(L, p, d);
  lua_setfield(L, -2, key);
}


/* One end of a recipe as spline.fit takes it. */
static void push_end (lua_State *L, const spl_end *e, size_t d) {
  switch (e->kind) {
    case SPL_END_NOTAKNOT: lua_pushliteral(L, "notaknot"); return;
    case SPL_END_CLAMPED:
      lua_createtable(L, 0, 1);
      set_point_field(L, "tangent", e->value, d);
      return;
    case SPL_END_SECOND:
      lua_createtable(L, 0, 1);
      set_point_field(L, "second", e->value, d);
      return;
    case SPL_END_ROW:
      lua_createtable(L, 0, 3);
      lua_pushnumber(L, e->a);
      lua_setfield(L, -2, "a");
      lua_pushnumber(L, e->b);
      lua_setfield(L, -2, "b");
      set_point_field(L, "r", e->value, d);
      return;
    default: lua_pushliteral(L, "natural"); return;
  }
}


/* s:recipe() -> the plain table spline.fit takes back for the same curve:
** points, param or knots, ends, tangents and their numbers, extrapolate.
** Scripted pieces appear as the data they made (knots, rows, tangents). */
static int m_recipe (lua_State *L) {
  static const char *const rules[] = {"c2", "catmullrom", "cardinal", "kb",
                                      "akima", "makima", "pchip"};
  static const char *const extraps[] = {"cubic", "linear", "clamp", "nan",
                                        "error"};
  const spl_spline *s = tospline(L, 1);
  const size_t n = spl_count(s), d = spl_dim(s);
  spl_fit_opts o;
  spl_recipe(s, &o);
  lua_createtable(L, 0, 10);
  lspl_push_points(L, spl_points(s), n, d);
  lua_setfield(L, -2, "points");
  switch (o.param) {
    case SPL_PARAM_KNOTS:
      lspl_push_points(L, o.knots, n, 1);
      lua_setfield(L, -2, "knots");
      break;
    case SPL_PARAM_POWER: lua_pushnumber(L, o.alpha); lua_setfield(L, -2, "param"); break;
    case SPL_PARAM_UNIFORM: lua_pushliteral(L, "uniform"); lua_setfield(L, -2, "param"); break;
    case SPL_PARAM_CENTRIPETAL: lua_pushliteral(L, "centripetal"); lua_setfield(L, -2, "param"); break;
    default: lua_pushliteral(L, "chord"); lua_setfield(L, -2, "param"); break;
  }
  if (o.first.kind == SPL_END_PERIODIC) lua_pushliteral(L, "periodic");
  else if (o.first.kind == SPL_END_ANTICYCLIC) lua_pushliteral(L, "anticyclic");
  else if (o.rule == SPL_RULE_GIVEN || o.rule == SPL_RULE_AKIMA
           || o.rule == SPL_RULE_MAKIMA || o.rule == SPL_RULE_PCHIP)
    lua_pushnil(L);  /* these rules make their own end tangents */
  else {
    lua_createtable(L, 2, 0);
    push_end(L, &o.first, d);
    lua_rawseti(L, -2, 1);
    push_end(L, &o.last, d);
    lua_rawseti(L, -2, 2);
  }
  lua_setfield(L, -2, "ends");
  if (o.rule == SPL_RULE_GIVEN) {
    lspl_push_points(L, o.tangents, n, d);
    lua_setfield(L, -2, "tangents");
    lspl_push_points(L, o.tangents_in, n, d);
    lua_setfield(L, -2, "tangents_in");
  }
  else {
    lua_pushstring(L, rules[o.rule]);
    lua_setfield(L, -2, "tangents");
  }
  lua_pushnumber(L, o.tension);
  lua_setfield(L, -2, "tension");
  lua_pushnumber(L, o.continuity);
  lua_setfield(L, -2, "continuity");
  lua_pushnumber(L, o.bias);
  lua_setfield(L, -2, "bias");
  lua_pushstring(L, extraps[o.extrapolate]);
  lua_setfield(L, -2, "extrapolate");
  return 1;
}


/* s:closed() -> true for a periodic spline */
static int m_closed (lua_State *L) {
  lua_pushboolean(L, spl_end_of(tospline(L, 1), 0) == SPL_END_PERIODIC);
  return 1;
}


const luaL_Reg lspl_geometry_methods[] = {
  {"length", m_length},
  {"at_length", m_at_length},
  {"sample", m_sample},
  {"bounds", m_bounds},
  {"closest", m_closest},
  {"curvature", m_curvature},
  {"closed", m_closed},
  {"recipe", m_recipe},
  {"roots", m_roots},
  {"integral", m_integral},
  {NULL, NULL}
};
