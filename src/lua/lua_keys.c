/*
** lua_keys.c -- keyframe curves (spl_keys_*) for the Lua module: building
** one from the columns lua/spline/keys.lua makes of the user's keys,
** evaluating it (a number, a table or a spline.array of times), its
** range, its keys, and the exact insert_at. The edits that rebuild are
** the Lua layer's (keys.lua): core.keys_replace gives an object its new
** block.
**
** An object is a small userdata (lspl_keys) whose user value 1 is the
** block, a userdata of spl_keys_size bytes: no malloc, so an error raised
** anywhere leaks nothing. Every call that allocates holds the block on
** the stack first, as lspl_hold does for splines.
*/
#include <math.h>
#include <string.h>

#include "lua_binding.h"

#define KEYS_UV_BLOCK 1


static lspl_keys *check_keys (lua_State *L, int i) {
  return (lspl_keys *)luaL_checkudata(L, i, SPLINE_KEYS_T);
}


/* The curve of the object at index 1, its block pushed on the stack. */
static const spl_keys *hold (lua_State *L) {
  const lspl_keys *k = check_keys(L, 1);
  lua_getiuservalue(L, 1, KEYS_UV_BLOCK);
  return k->c;
}


/* cols[name] (a table) pushed, or an error. */
static void column (lua_State *L, int cols, const char *name) {
  if (lspl_rawfield(L, cols, name) != LUA_TTABLE)
    luaL_error(L, "keys: column %s missing", name);
}


/* The slopes column name into out[n*d]: a point per key, or false (NaN:
** not given). */
static void read_slopes (lua_State *L, int cols, const char *name, size_t n,
                         size_t d, double *out, int arg, const char *fname) {
  size_t k, j;
  column(L, cols, name);
  for (k = 0; k < n; k++) {
    if (lua_rawgeti(L, -1, (lua_Integer)k + 1) == LUA_TBOOLEAN
        || lua_isnil(L, -1))
      for (j = 0; j < d; j++) out[k * d + j] = NAN;
    else {
      const char *what = lua_pushfstring(L, "key %%d: %s", name);
      lspl_read_point(L, -2, d, out + k * d, arg, fname, what, (int)k + 1);
      lua_pop(L, 1);
    }
    lua_pop(L, 1);
  }
  lua_pop(L, 1);
}


static void read_numbers (lua_State *L, int cols, const char *name, size_t n,
                          double *out, int arg, const char *fname) {
  size_t k;
  column(L, cols, name);
  for (k = 0; k < n; k++)
    out[k] = lspl_number_at(L, lua_gettop(L), (lua_Integer)k + 1, arg, fname,
                            name);
  lua_pop(L, 1);
}


static void read_modes (lua_State *L, int cols, const char *name, size_t n,
                        int *out) {
  size_t k;
  column(L, cols, name);
  for (k = 0; k < n; k++) {
    lua_rawgeti(L, -1, (lua_Integer)k + 1);
    out[k] = (int)lua_tointeger(L, -1);
    lua_pop(L, 1);
  }
  lua_pop(L, 1);
}


/* A new object for a curve of n keys of dimension d, left on the stack
** with its metatable; returns its block's memory. */
static void *new_object (lua_State *L, size_t bytes) {
  lspl_keys *k = (lspl_keys *)lua_newuserdatauv(L, sizeof *k, 1);
  void *mem;
  memset(k, 0, sizeof *k);
  luaL_setmetatable(L, SPLINE_KEYS_T);
  mem = lua_newuserdatauv(L, bytes, 0);
  lua_setiuservalue(L, -2, KEYS_UV_BLOCK);
  return mem;
}


/* core.keys_new(cols, fname, arg) -> curve. cols: n, d, and the columns t,
** v, in_mode, out_mode (the core's numbers), in_slope, out_slope (points
** or false), in_weight, out_weight, and pre, post; errors blame argument
** arg of fname. */
static int l_keys_new (lua_State *L) {
  const char *fname = luaL_checkstring(L, 2);
  const int arg = (int)luaL_checkinteger(L, 3);
  spl_keys_def def;
  spl_status st;
  size_t n, d, bytes, k;
  double *t, *v, *sin_, *sout, *win, *wout;
  int *modes;
  void *mem;
  luaL_checktype(L, 1, LUA_TTABLE);
  lua_settop(L, 3);
  lspl_rawfield(L, 1, "n");
  lspl_rawfield(L, 1, "d");
  n = (size_t)lua_tointeger(L, -2);
  d = (size_t)lua_tointeger(L, -1);
  lua_pop(L, 2);
  bytes = spl_keys_size(n, d);
  if (bytes == 0)
    return lspl_argfail(L, arg, fname, n < 2 ? "need at least 2 keys, got %d"
                        : "too many keys (%d)", (int)n);
  t = lspl_scratch(L, n);
  v = lspl_scratch(L, n * d);
  sin_ = lspl_scratch(L, n * d);
  sout = lspl_scratch(L, n * d);
  win = lspl_scratch(L, n);
  wout = lspl_scratch(L, n);
  modes = (int *)lua_newuserdatauv(L, 2 * n * sizeof(int), 0);
  read_numbers(L, 1, "t", n, t, arg, fname);
  column(L, 1, "v");
  for (k = 0; k < n; k++) {
    lua_rawgeti(L, -1, (lua_Integer)k + 1);
    lspl_read_point(L, -1, d, v + k * d, arg, fname, "key %d: v", (int)k + 1);
    lua_pop(L, 1);
  }
  lua_pop(L, 1);
  read_slopes(L, 1, "in_slope", n, d, sin_, arg, fname);
  read_slopes(L, 1, "out_slope", n, d, sout, arg, fname);
  read_numbers(L, 1, "in_weight", n, win, arg, fname);
  read_numbers(L, 1, "out_weight", n, wout, arg, fname);
  read_modes(L, 1, "in_mode", n, modes);
  read_modes(L, 1, "out_mode", n, modes + n);
  memset(&def, 0, sizeof def);
  def.n = n;
  def.d = d;
  def.t = t;
  def.v = v;
  def.in_slope = sin_;
  def.out_slope = sout;
  def.in_weight = win;
  def.out_weight = wout;
  def.in_mode = modes;
  def.out_mode = modes + n;
  lspl_rawfield(L, 1, "pre");
  lspl_rawfield(L, 1, "post");
  def.pre = (spl_key_extrap)lua_tointeger(L, -2);
  def.post = (spl_key_extrap)lua_tointeger(L, -1);
  lua_pop(L, 2);
  mem = new_object(L, bytes);
  if (spl_keys_build(&def, mem, bytes,
                     &((lspl_keys *)lua_touserdata(L, -1))->c, &st) != SPL_OK)
    return lspl_status_fail(L, arg, fname, &st, NULL, NULL);
  return 1;
}


/* core.keys_replace(c, other): c takes other's block (an edit). */
static int l_keys_replace (lua_State *L) {
  lspl_keys *k = check_keys(L, 1);
  const lspl_keys *o = check_keys(L, 2);
  lua_getiuservalue(L, 2, KEYS_UV_BLOCK);
  lua_setiuservalue(L, 1, KEYS_UV_BLOCK);
  k->c = o->c;
  memset(&k->cur, 0, sizeof k->cur);
  k->edits++;
  return 0;
}


/* The values at t (a number) or at every t of a table or spline.array,
** order 0..2; out (a table or array to fill) at index oarg. */
static int eval_at (lua_State *L, int order, const char *fname, int oarg) {
  lspl_keys *k = check_keys(L, 1);
  const spl_keys *c = k->c;
  const size_t d = spl_keys_dim(c);
  const lspl_array *ta = lspl_test_array(L, 2);
  spl_status st;
  lua_settop(L, oarg);
  if (ta != NULL) {
    lspl_array *out = lspl_test_array(L, oarg);
    c = hold(L);
    if (ta->d != 1)
      return lspl_argfail(L, 1, fname, "ts: an array of dimension 1 "
                          "expected, got dimension %d", (int)ta->d);
    if (out == NULL) {
      if (!lua_isnoneornil(L, oarg))
        return lspl_argfail(L, oarg - 1, fname, "out: spline.array "
                            "expected, got %s", luaL_typename(L, oarg));
      out = lspl_new_array(L, ta->m, d, fname);
    }
    else if (out->m != ta->m || out->d != d)
      return lspl_argfail(L, oarg - 1, fname, "out is %d by %d, expected %d "
                          "by %d", (int)out->m, (int)out->d, (int)ta->m,
                          (int)d);
    else lua_pushvalue(L, oarg);
    if (spl_keys_eval_many(c, ta->v, ta->m, order, out->v, &k->cur, &st)
        != SPL_OK)
      return lspl_argfail(L, 1, fname, "ts[%d]: %s", (int)st.index + 1,
                          st.message);
    return 1;
  }
  if (lua_type(L, 2) == LUA_TTABLE) {
    const size_t m = lua_rawlen(L, 2);
    double *v;
    size_t i;
    c = hold(L);
    v = lspl_scratch(L, d);
    if (lua_istable(L, oarg)) lua_pushvalue(L, oarg);
    else if (!lua_isnoneornil(L, oarg))
      return lspl_argfail(L, oarg - 1, fname, "out: table expected, got %s",
                          luaL_typename(L, oarg));
    else lua_createtable(L, (int)m, 0);
    for (i = 0; i < m; i++) {
      const double t = lspl_number_at(L, 2, (lua_Integer)i + 1, 1, fname,
                                      "ts");
      if (spl_keys_eval(c, t, order, v, &k->cur, &st) != SPL_OK)
        return lspl_argfail(L, 1, fname, "ts[%d]: %s", (int)i + 1,
                            st.message);
      lspl_push_point(L, v, d);
      lua_rawseti(L, -2, (lua_Integer)i + 1);
    }
    return 1;
  }
  {
    const double t = lspl_checknumber(L, 2, fname);
    double small[16], *v = small;
    size_t j;
    luaL_checkstack(L, (int)d + 2, "too many coordinates");
    if (d > 16) {
      c = hold(L);
      v = lspl_scratch(L, d);
    }
    if (spl_keys_eval(c, t, order, v, &k->cur, &st) != SPL_OK)
      return lspl_status_fail(L, 1, fname, &st, NULL, NULL);
    for (j = 0; j < d; j++) lua_pushnumber(L, v[j]);
    return (int)d;
  }
}


/* c:eval(t) for the call a game makes per object per frame: a curve and
** a number, nothing else, through the object's cursor; anything unusual
** (an error included) goes the general way. */
static int scalar (lua_State *L) {
  lspl_keys *k;
  if (lua_gettop(L) == 2 && lua_type(L, 2) == LUA_TNUMBER
      && (k = (lspl_keys *)luaL_testudata(L, 1, SPLINE_KEYS_T)) != NULL) {
    double out[16];
    const size_t d = spl_keys_dim(k->c);
    size_t j;
    if (d <= 16 && spl_keys_eval(k->c, (double)lua_tonumber(L, 2), 0, out,
                                 &k->cur, NULL) == SPL_OK) {
      for (j = 0; j < d; j++) lua_pushnumber(L, out[j]);
      return (int)d;
    }
  }
  return 0;
}


/* c:eval(t) -> d numbers; c:eval(ts [, out]) -> the values */
static int m_eval (lua_State *L) {
  const int nres = scalar(L);
  return nres ? nres : eval_at(L, 0, "eval", 3);
}


/* c:deriv(t [, order [, out]]): order 1 (dv/dt, default) or 2 */
static int m_deriv (lua_State *L) {
  const lua_Integer order = lspl_optinteger(L, 3, 1, "deriv");
  if (order < 1 || order > 2)
    return lspl_argfail(L, 2, "deriv", "order must be 1 or 2, got %d",
                        (int)order);
  return eval_at(L, (int)order, "deriv", 4);
}


/* c:slope(t [, out]): c:deriv(t, 1) */
static int m_slope (lua_State *L) {
  return eval_at(L, 1, "slope", 3);
}


static int m_domain (lua_State *L) {
  double t0, t1;
  spl_keys_domain(check_keys(L, 1)->c, &t0, &t1);
  lua_pushnumber(L, t0);
  lua_pushnumber(L, t1);
  return 2;
}


/* c:range([t0, t1]) -> lo, hi (numbers for d = 1, else points): over the
** keys' times, or over [t0, t1]. */
static int m_range (lua_State *L) {
  const spl_keys *c = check_keys(L, 1)->c;
  const size_t d = spl_keys_dim(c);
  double t0, t1, *lo;
  spl_status st;
  spl_keys_domain(c, &t0, &t1);
  if (!lua_isnoneornil(L, 2) || !lua_isnoneornil(L, 3)) {
    t0 = lspl_checknumber(L, 2, "range");
    t1 = lspl_checknumber(L, 3, "range");
  }
  lua_settop(L, 3);
  c = hold(L);
  lo = lspl_scratch(L, 2 * d);
  if (spl_keys_range(c, t0, t1, lo, lo + d, &st) != SPL_OK)
    return lspl_status_fail(L, 1, "range", &st, NULL, NULL);
  lspl_push_point(L, lo, d);
  lspl_push_point(L, lo + d, d);
  return 2;
}


static void set_number (lua_State *L, const char *key, double v) {
  lua_pushnumber(L, v);
  lua_setfield(L, -2, key);
}


static void set_string (lua_State *L, const char *key, const char *v) {
  lua_pushstring(L, v);
  lua_setfield(L, -2, key);
}


/* c:keys() -> { {t =, v =, in_mode =, out_mode =, in_slope =, out_slope
** =, in_weight =, out_weight =}, ... }, the resolved keys (no out_slope
** on a constant side); c:extrapolation() gives pre and post. */
static int m_keys (lua_State *L) {
  const spl_keys *c = hold(L);
  spl_keys_def def;
  size_t k;
  spl_keys_def_of(c, &def);
  lua_createtable(L, (int)def.n, 0);
  for (k = 0; k < def.n; k++) {
    lua_createtable(L, 0, 8);
    set_number(L, "t", def.t[k]);
    lspl_push_point(L, def.v + k * def.d, def.d);
    lua_setfield(L, -2, "v");
    set_string(L, "in_mode", spl_key_mode_name((spl_key_mode)def.in_mode[k]));
    set_string(L, "out_mode",
               spl_key_mode_name((spl_key_mode)def.out_mode[k]));
    lspl_push_point(L, def.in_slope + k * def.d, def.d);
    lua_setfield(L, -2, "in_slope");
    if (def.out_mode[k] != SPL_KEY_CONSTANT) {
      lspl_push_point(L, def.out_slope + k * def.d, def.d);
      lua_setfield(L, -2, "out_slope");
    }
    set_number(L, "in_weight", def.in_weight[k]);
    set_number(L, "out_weight", def.out_weight[k]);
    lua_rawseti(L, -2, (lua_Integer)k + 1);
  }
  return 1;
}


/* c:extrapolation() -> pre, post (names) */
static int m_extrapolation (lua_State *L) {
  spl_keys_def def;
  spl_keys_def_of(check_keys(L, 1)->c, &def);
  lua_pushstring(L, spl_key_extrap_name(def.pre));
  lua_pushstring(L, spl_key_extrap_name(def.post));
  return 2;
}


/* c:insert_at(t) -> the new key's index: a key on the curve, its shape
** unchanged (spl_keys_insert_at_into). */
static int m_insert_at (lua_State *L) {
  lspl_keys *k = check_keys(L, 1);
  const double t = lspl_checknumber(L, 2, "insert_at");
  const spl_keys *c = hold(L);
  const size_t n = spl_keys_count(c), d = spl_keys_dim(c);
  const size_t bytes = spl_keys_size(n + 1, d);
  spl_keys *out;
  spl_status st;
  void *mem;
  size_t i;
  if (bytes == 0) return lspl_argfail(L, 1, "insert_at", "too many keys");
  mem = lua_newuserdatauv(L, bytes, 0);
  if (spl_keys_insert_at_into(c, t, mem, bytes, &out, &st) != SPL_OK)
    return lspl_status_fail(L, 1, "insert_at", &st, NULL, NULL);
  lua_setiuservalue(L, 1, KEYS_UV_BLOCK);
  k->c = out;
  memset(&k->cur, 0, sizeof k->cur);
  k->edits++;
  {
    spl_keys_def def;
    spl_keys_def_of(out, &def);
    for (i = 1; i < n && def.t[i] != t; i++) continue;
  }
  lua_pushinteger(L, (lua_Integer)i + 1);
  return 1;
}


static int m_dim (lua_State *L) {
  lua_pushinteger(L, (lua_Integer)spl_keys_dim(check_keys(L, 1)->c));
  return 1;
}


static int m_len (lua_State *L) {
  lua_pushinteger(L, (lua_Integer)spl_keys_count(check_keys(L, 1)->c));
  return 1;
}


static int m_tostring (lua_State *L) {
  const spl_keys *c = check_keys(L, 1)->c;
  double t0, t1;
  spl_keys_domain(c, &t0, &t1);
  lua_pushfstring(L, "spline.keys: n=%d, d=%d, t in [%f, %f]",
                  (int)spl_keys_count(c), (int)spl_keys_dim(c), t0, t1);
  return 1;
}


static const luaL_Reg keys_methods[] = {
  {"eval", m_eval},
  {"deriv", m_deriv},
  {"slope", m_slope},
  {"domain", m_domain},
  {"range", m_range},
  {"keys", m_keys},
  {"extrapolation", m_extrapolation},
  {"insert_at", m_insert_at},
  {"dim", m_dim},
  {NULL, NULL}
};


/* core.keys_new, core.keys_replace, core.key_modes and
** core.key_extrapolations (names, in the core's order), core.keys_ffi_layout
** (what lua/spline/keys.lua checks before it reads objects through the
** FFI), core.keys_methods
** (the C methods; the Lua layer adds its own to the same table), into
** the module table on top. */
void lspl_open_keys (lua_State *L) {
  int i;
  const char *name;
  lua_pushcfunction(L, l_keys_new);
  lua_setfield(L, -2, "keys_new");
  lua_pushcfunction(L, l_keys_replace);
  lua_setfield(L, -2, "keys_replace");
  lua_newtable(L);
  for (i = 0; (name = spl_key_mode_name((spl_key_mode)i)) != NULL; i++) {
    lua_pushstring(L, name);
    lua_rawseti(L, -2, i + 1);
  }
  lua_setfield(L, -2, "key_modes");
  lua_newtable(L);
  for (i = 0; (name = spl_key_extrap_name((spl_key_extrap)i)) != NULL; i++) {
    lua_pushstring(L, name);
    lua_rawseti(L, -2, i + 1);
  }
  lua_setfield(L, -2, "key_extrapolations");
  lua_pushfstring(L, "size=%d c=%d cur=%d", (int)sizeof(lspl_keys),
                  (int)offsetof(lspl_keys, c), (int)offsetof(lspl_keys, cur));
  lua_setfield(L, -2, "keys_ffi_layout");
  luaL_newmetatable(L, SPLINE_KEYS_T);
  lua_newtable(L);
  luaL_setfuncs(L, keys_methods, 0);
  lua_pushvalue(L, -1);
  lua_setfield(L, -3, "__index");
  lua_setfield(L, -3, "keys_methods");
  lua_pushcfunction(L, m_len);
  lua_setfield(L, -2, "__len");
  lua_pushcfunction(L, m_tostring);
  lua_setfield(L, -2, "__tostring");
  lua_pushcfunction(L, m_eval);
  lua_setfield(L, -2, "__call");
  lua_pop(L, 1);
}
