/*
** lua_object.c -- the spline object: fitting one (core.fit, core.knots),
** evaluating it, reading it, and spline.blend.
**
** Thin by design: it turns Lua tables into arrays, calls the core, and
** turns results back into numbers and tables. Scripted parameterisations
** and end conditions are resolved into plain data by lua/spline/init.lua
** before they get here, so no user code ever runs inside a core call.
**
** Memory: a spline object is a small userdata (lspline) whose user value is
** the spline block itself, another userdata of spl_size bytes placed with
** spl_place. Both are created before any fallible step and points are
** read straight into the block; every temporary is a userdata too. There
** is no malloc in the binding, so an error raised anywhere leaks nothing,
** and there is no __gc.
*/
#if defined(__linux__) || defined(__APPLE__)
#define _GNU_SOURCE  /* dladdr: where this module was loaded from */
#include <dlfcn.h>
#define LSPL_DLADDR 1
#endif
#include <math.h>
#include <string.h>

#include "lua_binding.h"


/* Whom the errors of core.fit(points, opts [, fname, arg]) blame: 'fit'
** and its arguments, or every error as argument arg of fname (the Lua
** layer's scripted edits). Leaves the stack at 4 values. */
static lspl_who who_of (lua_State *L) {
  lspl_who w;
  lua_settop(L, 4);
  w.fname = "fit";
  w.points = 1;
  w.opts = 2;
  if (lua_type(L, 3) == LUA_TSTRING) {  /* kept alive at index 3 */
    w.fname = lua_tostring(L, 3);
    w.points = w.opts = (int)luaL_checkinteger(L, 4);
  }
  return w;
}


/* core.fit(points [, opts [, fname, arg]]) -> spline */
static int l_fit (lua_State *L) {
  const lspl_who who = who_of(L);
  spl_fit_opts fo;
  spl_status st;
  spl_spline *s;
  size_t n, d;
  int obj;
  d = lspl_points_dim(L, &who, &n);
  s = lspl_new_spline(L, &who, n, d);
  obj = lua_gettop(L);
  lspl_read_points(L, &who, n, d, spl_points_buffer(s));
  /* its temporaries stay on the stack */
  lspl_read_opts(L, &who, n, d, &fo, lspl_fit_keys);
  if (spl_solve(s, &fo, &st) != SPL_OK) return lspl_fit_error(L, &who, &st);
  lspl_set_label(L, obj, &fo);
  lua_settop(L, obj);
  luaL_setmetatable(L, SPLINE_T);
  return 1;
}


/* core.knots(points [, opts [, fname, arg]]) -> the knots a fit would
** use. For scripted end conditions, which are given the segment lengths. */
static int l_knots_for (lua_State *L) {
  const lspl_who who = who_of(L);
  spl_fit_opts fo;
  spl_status st;
  size_t n, d;
  double *p, *k;
  d = lspl_points_dim(L, &who, &n);
  p = lspl_scratch(L, n * d);
  k = lspl_scratch(L, n);
  lspl_read_points(L, &who, n, d, p);
  lspl_read_opts(L, &who, n, d, &fo, lspl_fit_keys);
  if (spl_knots_for(p, n, d, &fo, k, &st) != SPL_OK)
    return lspl_fit_error(L, &who, &st);
  lspl_push_points(L, k, n, 1);
  return 1;
}


/* core.check_options(opts, fname, arg [, "smooth"]): a user's fit (or
** smoothing) options hold only known keys, or an error against argument
** arg of fname. */
static int l_check_options (lua_State *L) {
  static const char *const kinds[] = {"fit", "smooth", NULL};
  const char *fname = luaL_checkstring(L, 2);
  const int arg = (int)luaL_checkinteger(L, 3);
  const int kind = luaL_checkoption(L, 4, "fit", kinds);
  if (lua_istable(L, 1))
    lspl_check_keys(L, 1, (kind ? lspl_smooth_keys : lspl_fit_keys) + 1, arg,
                    fname, "unknown option");
  return 0;
}


/* core.read_options(opts [, "smooth"]): a plain copy of a user's fit (or
** smoothing) options as Lua reads a table: its own keys (raw, so that
** check_options checks what the user wrote), and each known option that
** only its __index gives (defaults through a metatable). An error raised
** in __index reaches the caller as it was raised. */
static int l_read_options (lua_State *L) {
  static const char *const kinds[] = {"fit", "smooth", NULL};
  const char *const *key;
  luaL_checktype(L, 1, LUA_TTABLE);
  key = (luaL_checkoption(L, 2, "fit", kinds) ? lspl_smooth_keys
                                              : lspl_fit_keys) + 1;
  lua_settop(L, 2);
  lua_newtable(L);
  lua_pushnil(L);
  while (lua_next(L, 1)) {
    lua_pushvalue(L, -2);
    lua_insert(L, -2);
    lua_rawset(L, 3);
  }
  for (; *key; key++) {
    lua_pushstring(L, *key);
    lua_rawget(L, 3);
    if (lua_isnil(L, -1) && lspl_optfield(L, 1, *key) != LUA_TNIL)
      lua_setfield(L, 3, *key);
    lua_settop(L, 3);
  }
  return 1;
}


/* A field of a struct the FFI path shares with C, and where it is. */
typedef struct lspl_field_at {
  const char *name;
  size_t at;
} lspl_field_at;
#define FIELD_AT(T, f) {#f, offsetof(T, f)}

static const lspl_field_at object_fields[] = {
  FIELD_AT(lspline, s), FIELD_AT(lspline, cur), FIELD_AT(lspline, edits),
  {NULL, 0}
};
static const lspl_field_at array_fields[] = {
  FIELD_AT(lspl_array, m), FIELD_AT(lspl_array, d), FIELD_AT(lspl_array, v),
  {NULL, 0}
};
static const lspl_field_at status_fields[] = {
  FIELD_AT(spl_status, code), FIELD_AT(spl_status, field),
  FIELD_AT(spl_status, item), FIELD_AT(spl_status, index),
  FIELD_AT(spl_status, coord), FIELD_AT(spl_status, value),
  FIELD_AT(spl_status, subject), FIELD_AT(spl_status, message), {NULL, 0}
};
static const lspl_field_at frame_fields[] = {
  FIELD_AT(spl_frame_opts, normal), FIELD_AT(spl_frame_opts, up),
  FIELD_AT(spl_frame_opts, roll), FIELD_AT(spl_frame_opts, angles),
  FIELD_AT(spl_frame_opts, closed), {NULL, 0}
};
static const lspl_field_at pose_fields[] = {
  FIELD_AT(spl_pose, t), FIELD_AT(spl_pose, point), FIELD_AT(spl_pose, tangent),
  FIELD_AT(spl_pose, normal), FIELD_AT(spl_pose, binormal), {NULL, 0}
};
static const lspl_field_at near_fields[] = {
  FIELD_AT(spl_near_opts, range), FIELD_AT(spl_near_opts, hint),
  FIELD_AT(spl_near_opts, chain), {NULL, 0}
};


/* t[name] = { size = size, field = offset, ... }, t on top of the stack. */
static void set_layout (lua_State *L, const char *name, size_t size,
                        const lspl_field_at *f) {
  lua_createtable(L, 0, 8);
  lua_pushinteger(L, (lua_Integer)size);
  lua_setfield(L, -2, "size");
  for (; f->name != NULL; f++) {
    lua_pushinteger(L, (lua_Integer)f->at);
    lua_setfield(L, -2, f->name);
  }
  lua_setfield(L, -2, name);
}


/* The layout of every struct lua/spline/ffi.lua reads or fills, by the
** name it gives them. */
static void push_layouts (lua_State *L) {
  lua_createtable(L, 0, 6);
  set_layout(L, "spline_ffi_object", sizeof(lspline), object_fields);
  set_layout(L, "spline_ffi_array", sizeof(lspl_array), array_fields);
  set_layout(L, "spline_ffi_status", sizeof(spl_status), status_fields);
  set_layout(L, "spline_ffi_near", sizeof(spl_near_opts), near_fields);
  set_layout(L, "spline_ffi_frame_opts", sizeof(spl_frame_opts), frame_fields);
  set_layout(L, "spline_ffi_pose", sizeof(spl_pose), pose_fields);
}


/* core.ffi_layout() -> the address of spl_eval in this module, the
** layouts of the structs the FFI path shares with C (push_layouts), and
** the file the module was loaded from (nil where that cannot be known):
** what lua/spline/ffi.lua checks before it reads objects through the FFI,
** so that it only ever calls into the very module that made them, however
** it was loaded (a host's own loader, LÖVE's among them, leaves no trace
** on package.cpath), with the structs as this build lays them out. */
static int l_ffi_layout (lua_State *L) {
#ifdef LSPL_DLADDR
  Dl_info info;
#endif
  lua_pushlightuserdata(L, (void *)(size_t)&spl_eval);
  push_layouts(L);
#ifdef LSPL_DLADDR
  if (dladdr((void *)(size_t)&spl_eval, &info) != 0 && info.dli_fname != NULL)
    lua_pushstring(L, info.dli_fname);
  else
#endif
    lua_pushnil(L);
  return 3;
}


/* spline.blend(u [, h [, order]]) -> F1, F2, F3, F4 */
static int l_blend (lua_State *L) {
  const double u = lspl_checknumber(L, 1, "blend");
  const double h = lspl_optnumber(L, 2, 1.0, "blend");
  const lua_Integer order = lspl_optinteger(L, 3, 0, "blend");
  double F[4];
  int i;
  if (!isfinite(u)) return lspl_argfail(L, 1, "blend", "u is not finite");
  if (!(h > 0.0) || !isfinite(h))
    return lspl_argfail(L, 2, "blend", "h must be a positive finite number, got "
                   "%f", h);
  if (order < 0 || order > 3)
    return lspl_argfail(L, 3, "blend", "order must be 0..3, got %d", (int)order);
  spl_blend(u, h, (int)order, F);
  for (i = 0; i < 4; i++) lua_pushnumber(L, F[i]);
  return 4;
}

/* The values of s at t (number) or at every t of an array, for order 0..3.
** Shared by eval (order 0) and deriv. */
static int eval_at (lua_State *L, int order, const char *fname, int oarg) {
  const spl_spline *s = tospline(L, 1);
  const size_t d = spl_dim(s);
  const lspl_array *ta = lspl_test_array(L, 2);
  spl_status st;
  lua_settop(L, oarg);  /* temporaries go above the arguments */
  if (ta != NULL || lua_type(L, 2) == LUA_TTABLE)
    s = lspl_hold(L);  /* batches allocate: the block stays */
  if (ta != NULL) {  /* arrays in and out: one C call, no Lua value per t */
    lspl_array *out = lspl_test_array(L, oarg);
    if (ta->d != 1)
      return lspl_argfail(L, 1, fname, "ts: an array of dimension 1 "
                          "expected, got dimension %d", (int)ta->d);
    if (out == NULL) {
      if (!lua_isnoneornil(L, oarg))
        return lspl_argfail(L, oarg - 1, fname, "out: spline.array expected, got "
                            "%s", luaL_typename(L, oarg));
      out = lspl_new_array(L, ta->m, d, fname);
    }
    else if (out->m != ta->m || out->d != d)
      return lspl_argfail(L, oarg - 1, fname, "out is %d by %d, expected %d by %d",
                          (int)out->m, (int)out->d, (int)ta->m, (int)d);
    else
      lua_pushvalue(L, oarg);
    if (spl_eval_many(s, ta->v, ta->m, order, out->v, &st) != SPL_OK)
      return lspl_status_fail(L, 1, fname, &st, NULL,
                              lua_pushfstring(L, "ts[%d]", (int)st.index + 1));
    return 1;
  }
  if (lua_type(L, 2) == LUA_TTABLE) {  /* into out, or a new table */
    enum { CHUNK = 256 };  /* t values read, evaluated by the batch kernel */
    const size_t m = lua_rawlen(L, 2);
    double *tb = lspl_scratch(L, CHUNK), *vb = lspl_scratch(L, CHUNK * d);
    size_t i0, i, j;
    if (lua_istable(L, oarg)) lua_pushvalue(L, oarg);
    else if (!lua_isnoneornil(L, oarg))
      return lspl_argfail(L, oarg - 1, fname, "out: table expected, got %s",
                          luaL_typename(L, oarg));
    else lua_createtable(L, (int)m, 0);
    for (i0 = 0; i0 < m; i0 += CHUNK) {
      const size_t c = m - i0 < CHUNK ? m - i0 : CHUNK;
      for (i = 0; i < c; i++)
        tb[i] = lspl_number_at(L, 2, (lua_Integer)(i0 + i) + 1, 1, fname, "ts");
      if (spl_eval_many(s, tb, c, order, vb, &st) != SPL_OK)
        return lspl_status_fail(L, 1, fname, &st, NULL,
                                lua_pushfstring(L, "ts[%d]",
                                                (int)(i0 + st.index) + 1));
      for (i = 0; i < c; i++) {
        const double *v = vb + i * d;
        const lua_Integer at = (lua_Integer)(i0 + i) + 1;
        if (d > 1 && lua_rawgeti(L, -1, at) == LUA_TTABLE
            && lua_rawlen(L, -1) == d) {  /* the caller's point: reuse it */
          for (j = 0; j < d; j++) {
            lua_pushnumber(L, v[j]);
            lua_rawseti(L, -2, (lua_Integer)j + 1);
          }
          lua_pop(L, 1);
          continue;
        }
        if (d > 1) lua_pop(L, 1);
        lspl_push_point(L, v, d);
        lua_rawseti(L, -2, at);
      }
    }
    return 1;
  }
  else {
    const double t = lspl_checknumber(L, 2, fname);
    size_t j;
    luaL_checkstack(L, (int)d + 2, "too many coordinates");
    if (d <= 16) {  /* the common case: no temporary at all */
      double out[16];
      if (spl_eval(s, t, order, out, NULL, &st) != SPL_OK)
        return lspl_status_fail(L, 1, fname, &st, NULL, NULL);
      for (j = 0; j < d; j++) lua_pushnumber(L, out[j]);
    }
    else {
      double *out = lspl_scratch(L, d);
      if (spl_eval(s, t, order, out, NULL, &st) != SPL_OK)
        return lspl_status_fail(L, 1, fname, &st, NULL, NULL);
      for (j = 0; j < d; j++) lua_pushnumber(L, out[j]);
    }
    return (int)d;
  }
}


/* s:eval(t) and s:deriv(t [, order]) for the call a game makes per
** object per frame: a spline and a number, nothing else. The object's
** cursor finds the segment (the values do not depend on how it is
** found); anything unusual, an error included, goes the general way,
** which evaluates again and raises the error. */
static int scalar (lua_State *L, int order) {
  lspline *ls;
  if (lua_gettop(L) == 2 && lua_type(L, 2) == LUA_TNUMBER
      && (ls = lspl_testspline(L, 1)) != NULL) {
    const spl_spline *s = ls->s;
    const size_t d = spl_dim(s);
    double out[16];
    size_t j;
    if (d <= 16 && spl_eval(s, (double)lua_tonumber(L, 2), order, out,
                            &ls->cur, NULL) == SPL_OK) {
      for (j = 0; j < d; j++)  /* d <= 16 < LUA_MINSTACK: room enough */
        lua_pushnumber(L, out[j]);
      return (int)d;
    }
  }
  return 0;
}


/* s:eval(t) -> d numbers; s:eval(ts) -> array of points */
static int m_eval (lua_State *L) {
  const int nres = scalar(L, 0);
  return nres ? nres : eval_at(L, 0, "eval", 3);
}


/* s:deriv(t [, order]) -> d numbers (order 1..3, default 1) */
static int m_deriv (lua_State *L) {
  const int nres = scalar(L, 1);  /* s:deriv(t) */
  lua_Integer order;
  if (nres) return nres;
  order = lspl_optinteger(L, 3, 1, "deriv");
  if (order < 1 || order > 3)
    return lspl_argfail(L, 2, "deriv", "order must be 1, 2 or 3, got %d",
                   (int)order);
  return eval_at(L, (int)order, "deriv", 4);  /* out after the order */
}


static int m_domain (lua_State *L) {
  double t0, t1;
  spl_domain(tospline(L, 1), &t0, &t1);
  lua_pushnumber(L, t0);
  lua_pushnumber(L, t1);
  return 2;
}


static int m_knots (lua_State *L) {
  const spl_spline *s = lspl_hold(L);
  lspl_push_points(L, spl_knots(s), spl_count(s), 1);
  return 1;
}


static int m_points (lua_State *L) {
  const spl_spline *s = lspl_hold(L);
  lspl_push_points(L, spl_points(s), spl_count(s), spl_dim(s));
  return 1;
}


/* s:tangents() -> leaving tangents [, arriving ones where they differ] */
static int m_tangents (lua_State *L) {
  const spl_spline *s = lspl_hold(L);
  const size_t n = spl_count(s), d = spl_dim(s);
  lspl_push_points(L, spl_tangents_out(s), n, d);
  if (memcmp(spl_tangents_out(s), spl_tangents_in(s),
             n * d * sizeof(double)) == 0)
    return 1;
  lspl_push_points(L, spl_tangents_in(s), n, d);
  return 2;
}


/* s:coefficients(k) -> B1, B2, B3, B4 of segment k, in tau = t - T_k */
static int m_coefficients (lua_State *L) {
  const lua_Integer k = lspl_checkinteger(L, 2, "coefficients");
  const spl_spline *s = lspl_hold(L);
  const size_t d = spl_dim(s);
  double *B;
  int i;
  if (k < 1 || (size_t)k >= spl_count(s))
    return lspl_argfail(L, 1, "coefficients", "segment %d out of range 1..%d",
                   (int)k, (int)spl_count(s) - 1);
  B = lspl_scratch(L, 4 * d);
  spl_coeffs(s, (size_t)k - 1, B);
  for (i = 0; i < 4; i++) lspl_push_point(L, B + (size_t)i * d, d);
  return 4;
}


/* s:segment(t) -> k, tau: the segment evaluation at t uses (1-based). */
static int m_segment (lua_State *L) {
  const spl_spline *s = tospline(L, 1);
  const double t = lspl_checknumber(L, 2, "segment");
  spl_status st;
  size_t k;
  double tau;
  if (spl_locate(s, t, &k, &tau, NULL, &st) != SPL_OK)
    return lspl_status_fail(L, 1, "segment", &st, NULL, NULL);
  lua_pushinteger(L, (lua_Integer)k + 1);
  lua_pushnumber(L, tau);
  return 2;
}


static int m_dim (lua_State *L) {
  lua_pushinteger(L, (lua_Integer)spl_dim(tospline(L, 1)));
  return 1;
}


static int m_len (lua_State *L) {
  lua_pushinteger(L, (lua_Integer)spl_count(tospline(L, 1)));
  return 1;
}


static int m_tostring (lua_State *L) {
  const spl_spline *s = tospline(L, 1);
  lua_getiuservalue(L, 1, LSPL_UV_LABEL);
  lua_pushfstring(L, "spline: n=%d, d=%d, %s", (int)spl_count(s),
                  (int)spl_dim(s), lua_tostring(L, -1));
  return 1;
}


/* s(t) is s:eval(t) */
static int m_call (lua_State *L) {
  return m_eval(L);
}

/* }====================================================== */


/* s:closed() -> true for a periodic spline */
static int m_closed (lua_State *L) {
  lua_pushboolean(L, spl_end_of(tospline(L, 1), 0) == SPL_END_PERIODIC);
  return 1;
}


const luaL_Reg lspl_object_methods[] = {
  {"eval", m_eval},
  {"deriv", m_deriv},
  {"domain", m_domain},
  {"knots", m_knots},
  {"points", m_points},
  {"tangents", m_tangents},
  {"coefficients", m_coefficients},
  {"segment", m_segment},
  {"dim", m_dim},
  {"closed", m_closed},
  {NULL, NULL}
};

const luaL_Reg lspl_object_meta[] = {
  {"__len", m_len},
  {"__tostring", m_tostring},
  {"__call", m_call},
  {NULL, NULL}
};

const luaL_Reg lspl_object_functions[] = {
  {"fit", l_fit},
  {"knots", l_knots_for},
  {"check_options", l_check_options},
  {"read_options", l_read_options},
  {"blend", l_blend},
  {"ffi_layout", l_ffi_layout},
  {NULL, NULL}
};
