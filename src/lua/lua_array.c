/*
** lua_array.c -- spline.array: a compact array of m points of dimension d
** (m*d doubles in one userdata, row-major), so that large batches are
** filled and read without a table per point, and can be handed to C code
** without copying: a:ptr() is the address of the first double, valid while
** the array is alive.
*/
#include <math.h>
#include <string.h>

#include "lua_binding.h"


static lspl_array *check_array (lua_State *L, int i) {
  return (lspl_array *)luaL_checkudata(L, i, SPLINE_ARRAY_T);
}


lspl_array *lspl_test_array (lua_State *L, int i) {
  return (lspl_array *)luaL_testudata(L, i, SPLINE_ARRAY_T);
}


lspl_array *lspl_new_array (lua_State *L, size_t m, size_t d,
                            const char *fname) {
  lspl_array *a;
  if (d == 0 || (m > 0 && d > ((size_t)-1 - sizeof *a) / sizeof(double) / m))
    lspl_argfail(L, 1, fname, "an array of %d by %d is too large", (int)m,
                 (int)d);
  a = (lspl_array *)lua_newuserdatauv(L, sizeof *a + m * d * sizeof(double),
                                      0);
  a->m = m;
  a->d = d;
  memset(a->v, 0, m * d * sizeof(double));
  luaL_setmetatable(L, SPLINE_ARRAY_T);
  return a;
}


/* spline.array(m [, d]) of zeros, or spline.array(table) of its points. */
static int l_array (lua_State *L) {
  if (lua_istable(L, 1)) {
    size_t m = lua_rawlen(L, 1), d = 1, i;
    lspl_array *a;
    if (m > 0) {
      lua_rawgeti(L, 1, 1);
      d = lua_istable(L, -1) ? lua_rawlen(L, -1) : 1;
      lua_pop(L, 1);
      if (d == 0) return lspl_argfail(L, 1, "array", "point 1 is empty");
    }
    a = lspl_new_array(L, m, d, "array");
    for (i = 0; i < m; i++) {
      lua_rawgeti(L, 1, (lua_Integer)i + 1);
      lspl_read_point(L, -1, d, a->v + i * d, 1, "array", "point %d",
                      (int)i + 1);
      lua_pop(L, 1);
    }
    return 1;
  }
  else {
    const lua_Integer m = lspl_checkinteger(L, 1, "array");
    const lua_Integer d = lspl_optinteger(L, 2, 1, "array");
    if (m < 0) return lspl_argfail(L, 1, "array", "size must be >= 0");
    if (d < 1) return lspl_argfail(L, 2, "array", "dimension must be >= 1");
    lspl_new_array(L, (size_t)m, (size_t)d, "array");
    return 1;
  }
}


/* spline.linspace(a, b, m): m numbers from a to b, evenly spaced (both
** ends exact). */
static int l_linspace (lua_State *L) {
  const double a = lspl_checknumber(L, 1, "linspace");
  const double b = lspl_checknumber(L, 2, "linspace");
  const lua_Integer m = lspl_checkinteger(L, 3, "linspace");
  lspl_array *r;
  size_t i;
  if (m < 2) return lspl_argfail(L, 3, "linspace", "need at least 2 points");
  if (!isfinite(a) || !isfinite(b))
    return lspl_argfail(L, isfinite(a) ? 2 : 1, "linspace",
                        "ends must be finite");
  r = lspl_new_array(L, (size_t)m, 1, "linspace");
  for (i = 0; i < r->m; i++)
    r->v[i] = a + (b - a) * ((double)i / (double)(r->m - 1));
  r->v[r->m - 1] = b;
  return 1;
}


static size_t check_index (lua_State *L, const lspl_array *a, int arg,
                           const char *fname) {
  const lua_Integer i = lspl_checkinteger(L, arg, fname);
  if (i < 1 || (size_t)i > a->m)
    lspl_argfail(L, arg - 1, fname, "index %d out of range 1..%d", (int)i,
                 (int)a->m);
  return (size_t)i - 1;
}


/* a:get(i) -> d numbers */
static int a_get (lua_State *L) {
  const lspl_array *a = check_array(L, 1);
  const size_t i = check_index(L, a, 2, "get");
  size_t j;
  luaL_checkstack(L, (int)a->d, "too many coordinates");
  for (j = 0; j < a->d; j++) lua_pushnumber(L, a->v[i * a->d + j]);
  return (int)a->d;
}


/* a:set(i, x [, y ...]) or a:set(i, point) -> a */
static int a_set (lua_State *L) {
  lspl_array *a = check_array(L, 1);
  const size_t i = check_index(L, a, 2, "set");
  size_t j;
  if (lua_istable(L, 3))
    lspl_read_point(L, 3, a->d, a->v + i * a->d, 2, "set", "point", 0);
  else
    for (j = 0; j < a->d; j++)
      a->v[i * a->d + j] = lspl_checknumber(L, 3 + (int)j, "set");
  lua_settop(L, 1);
  return 1;
}


/* a[i]: a number when d = 1, else a new table; a.name: a method. */
static int a_index (lua_State *L) {
  const lspl_array *a = check_array(L, 1);
  if (lua_type(L, 2) == LUA_TNUMBER) {
    const size_t i = check_index(L, a, 2, "index");
    lspl_push_point(L, a->v + i * a->d, a->d);
    return 1;
  }
  lua_getmetatable(L, 1);
  lua_getfield(L, -1, "methods");
  lua_pushvalue(L, 2);
  lua_rawget(L, -2);
  return 1;
}


static int a_newindex (lua_State *L) {
  lspl_array *a = check_array(L, 1);
  const size_t i = check_index(L, a, 2, "newindex");
  lspl_read_point(L, 3, a->d, a->v + i * a->d, 2, "newindex", "value", 0);
  return 0;
}


static int a_len (lua_State *L) {
  lua_pushinteger(L, (lua_Integer)check_array(L, 1)->m);
  return 1;
}


static int a_dim (lua_State *L) {
  lua_pushinteger(L, (lua_Integer)check_array(L, 1)->d);
  return 1;
}


static int a_totable (lua_State *L) {
  const lspl_array *a = check_array(L, 1);
  lspl_push_points(L, a->v, a->m, a->d);
  return 1;
}


static int a_ptr (lua_State *L) {
  lua_pushlightuserdata(L, check_array(L, 1)->v);
  return 1;
}


static int a_tostring (lua_State *L) {
  const lspl_array *a = check_array(L, 1);
  lua_pushfstring(L, "spline.array: m=%d, d=%d", (int)a->m, (int)a->d);
  return 1;
}


static const luaL_Reg array_methods[] = {
  {"get", a_get},
  {"set", a_set},
  {"dim", a_dim},
  {"totable", a_totable},
  {"ptr", a_ptr},
  {NULL, NULL}
};

static const luaL_Reg array_meta[] = {
  {"__index", a_index},
  {"__newindex", a_newindex},
  {"__len", a_len},
  {"__tostring", a_tostring},
  {NULL, NULL}
};


void lspl_open_array (lua_State *L) {
  luaL_newmetatable(L, SPLINE_ARRAY_T);
  luaL_setfuncs(L, array_meta, 0);
  luaL_newlib(L, array_methods);
  lua_setfield(L, -2, "methods");
  lua_pop(L, 1);
  lua_pushcfunction(L, l_array);
  lua_setfield(L, -2, "array");
  lua_pushcfunction(L, l_linspace);
  lua_setfield(L, -2, "linspace");
}
