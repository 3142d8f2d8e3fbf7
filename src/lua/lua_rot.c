/*
** lua_rot.c -- rotation splines in Lua: core.rotations(times, quats
** [, opts]) fits spl_rot_* into a userdata that is the block itself, and
** its methods evaluate one t or an array of them. Quaternions are tables
** {x, y, z, w}, vectors {x, y, z}. The Lua layer (lua/spline/rotations.lua)
** adds the recipe text and the frames on a rail.
*/
#include <string.h>

#include "lua_binding.h"

#define ROTATIONS_T "spline.rotations"

static const char *const rot_keys[] = { "method", "periodic", "extrapolate",
                                        NULL };

static const spl_rot *check_rot (lua_State *L, int i) {
  return (const spl_rot *)luaL_checkudata(L, i, ROTATIONS_T);
}


/* The method, periodic and extrapolate options of the table at index o. */
static spl_rot_opts read_opts (lua_State *L, int o, const char *fname) {
  spl_rot_opts ro = spl_rot_opts_default();
  if (lua_isnoneornil(L, o)) return ro;
  if (!lua_istable(L, o))
    lspl_argfail(L, o, fname, "table of options expected, got %s",
                 luaL_typename(L, o));
  lspl_check_keys(L, o, rot_keys, o, fname, "unknown option");
  lua_getfield(L, o, "method");
  if (!lua_isnil(L, -1)) {
    const char *m = lua_tostring(L, -1);
    int i;
    for (i = 0; spl_rot_method_name((spl_rot_method)i) != NULL; i++)
      if (m != NULL && lua_type(L, -1) == LUA_TSTRING
          && strcmp(m, spl_rot_method_name((spl_rot_method)i)) == 0)
        break;
    if (spl_rot_method_name((spl_rot_method)i) == NULL)
      lspl_argfail(L, o, fname, "opts.method: unknown method '%s' (c2, "
                   "squad or slerp)", m ? m : luaL_typename(L, -1));
    ro.method = (spl_rot_method)i;
  }
  lua_getfield(L, o, "periodic");
  if (!lua_isnil(L, -1) && !lua_isboolean(L, -1))
    lspl_argfail(L, o, fname, "opts.periodic: boolean expected, got %s",
                 luaL_typename(L, -1));
  ro.periodic = lua_toboolean(L, -1);
  lua_getfield(L, o, "extrapolate");
  if (!lua_isnil(L, -1)) {
    const char *e = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1)
                                                    : NULL;
    if (e != NULL && strcmp(e, "clamp") == 0) ro.extrapolate = SPL_EXTRAP_CLAMP;
    else if (e != NULL && strcmp(e, "error") == 0)
      ro.extrapolate = SPL_EXTRAP_ERROR;
    else
      lspl_argfail(L, o, fname, "opts.extrapolate: '%s' is not clamp or "
                   "error", e ? e : luaL_typename(L, -1));
  }
  lua_pop(L, 3);
  return ro;
}


/* The argument a fit's status is about: times #1, quats #2, options #3. */
static int status_arg (const spl_status *st) {
  switch (st->field) {
    case SPL_FIELD_ROTATIONS: return 2;
    case SPL_FIELD_METHOD: case SPL_FIELD_EXTRAPOLATE: return 3;
    default: return 1;
  }
}


/* core.rotations(times, quats [, opts]) */
static int l_rotations (lua_State *L) {
  const char *fname = "rotations";
  spl_rot_opts ro;
  spl_status st;
  spl_rot *r;
  size_t n, i, ss;
  double *T, *Q;
  void *mem, *scratch;
  if (!lua_istable(L, 1))
    lspl_argfail(L, 1, fname, "table of times expected, got %s",
                 luaL_typename(L, 1));
  if (!lua_istable(L, 2))
    lspl_argfail(L, 2, fname, "table of quaternions expected, got %s",
                 luaL_typename(L, 2));
  ro = read_opts(L, 3, fname);
  lua_settop(L, 3);
  n = lua_rawlen(L, 1);
  if (lua_rawlen(L, 2) != n)
    lspl_argfail(L, 2, fname, "%d quaternions for %d times, expected one "
                 "per time", (int)lua_rawlen(L, 2), (int)n);
  if (n < 2)
    lspl_argfail(L, 1, fname, "a rotation spline needs at least 2 keys, got "
                 "%d", (int)n);
  T = lspl_scratch(L, 5 * n);
  Q = T + n;
  for (i = 0; i < n; i++) {
    T[i] = lspl_number_at(L, 1, (lua_Integer)i + 1, 1, fname, "times");
    lua_rawgeti(L, 2, (lua_Integer)i + 1);
    lspl_read_point(L, -1, 4, Q + 4 * i, 2, fname, "quats[%d]", (int)i + 1);
    lua_pop(L, 1);
  }
  ss = spl_rot_scratch_size(n, &ro);
  scratch = ss ? lua_newuserdatauv(L, ss, 0) : NULL;
  if (spl_rot_size(n) == 0 || (ss == 0 && ro.method == SPL_ROT_C2))
    lspl_argfail(L, 1, fname, "too many keys (%d)", (int)n);
  mem = lua_newuserdatauv(L, spl_rot_size(n), 0);
  if (spl_rot_fit(T, Q, n, &ro, mem, spl_rot_size(n), scratch, ss, &r, &st)
      != SPL_OK)
    return lspl_status_fail(L, status_arg(&st), fname, &st, NULL, NULL);
  luaL_setmetatable(L, ROTATIONS_T);
  return 1;
}


/* ------------------------------------------------------------------------
** Evaluation
** ---------------------------------------------------------------------- */

static void push_vec (lua_State *L, const double *v, int d) {
  lspl_push_point(L, v, (size_t)d);
}


/* A 3x3 matrix: three rows, or nine numbers in one table when flat. */
void lspl_push_matrix (lua_State *L, const double *m, int flat) {
  int i;
  if (flat) { lspl_push_point(L, m, 9); return; }
  lua_createtable(L, 3, 0);
  for (i = 0; i < 3; i++) {
    lspl_push_point(L, m + 3 * i, 3);
    lua_rawseti(L, -2, i + 1);
  }
}


/* 1 if the argument at idx (argument #arg) is "flat", 0 if none; else an
** error. */
int lspl_want_flat (lua_State *L, int idx, int arg, const char *fname) {
  const char *s;
  if (lua_isnoneornil(L, idx)) return 0;
  s = lua_tostring(L, idx);
  if (lua_type(L, idx) != LUA_TSTRING || strcmp(s, "flat") != 0)
    lspl_argfail(L, arg, fname, "\"flat\" or nothing expected, got %s",
                 lua_type(L, idx) == LUA_TSTRING ? s : luaL_typename(L, idx));
  return 1;
}


enum what { W_QUAT, W_RATE, W_ACCEL, W_MATRIX, W_ROTATE };

typedef struct ask {
  enum what what;
  int flat;
  double v[3];  /* W_ROTATE's vector */
} ask;


/* The answer at t pushed; an error naming t, or ts[i] when i > 0. */
static void push_at (lua_State *L, const spl_rot *r, double t, const ask *k,
                     const char *fname, int i) {
  double q[4], x[9];
  spl_status st;
  spl_code rc = spl_rot_eval(r, t, k->what == W_RATE || k->what == W_ACCEL
                                   ? NULL : q,
                             k->what == W_RATE ? x : NULL,
                             k->what == W_ACCEL ? x : NULL, &st);
  if (rc != SPL_OK) {
    if (i > 0) lspl_argfail(L, 1, fname, "ts[%d]: %s", i, st.message);
    lspl_status_fail(L, 1, fname, &st, NULL, NULL);
  }
  switch (k->what) {
    case W_QUAT: push_vec(L, q, 4); break;
    case W_RATE: case W_ACCEL: push_vec(L, x, 3); break;
    case W_MATRIX:
      spl_quat_to_matrix(q, x);
      lspl_push_matrix(L, x, k->flat);
      break;
    case W_ROTATE: spl_quat_rotate(q, k->v, x); push_vec(L, x, 3); break;
  }
}


/* r:method(t, ...) or r:method(ts, ...): one answer, or an array. */
static int answer (lua_State *L, const ask *k, const char *fname) {
  const spl_rot *r = check_rot(L, 1);
  if (lua_istable(L, 2)) {
    const size_t m = lua_rawlen(L, 2);
    size_t i;
    lua_createtable(L, (int)m, 0);
    for (i = 1; i <= m; i++) {
      push_at(L, r, lspl_number_at(L, 2, (lua_Integer)i, 1, fname, "ts"), k,
              fname, (int)i);
      lua_rawseti(L, -2, (lua_Integer)i);
    }
    return 1;
  }
  if (!lua_isnumber(L, 2))  /* argument #1 after self */
    lspl_argfail(L, 1, fname, "number or table of numbers expected, got %s",
                 luaL_typename(L, 2));
  push_at(L, r, (double)lua_tonumber(L, 2), k, fname, 0);
  return 1;
}

static int m_eval (lua_State *L) {
  ask k;
  k.what = W_QUAT;
  return answer(L, &k, "eval");
}

static int m_rate (lua_State *L) {
  ask k;
  k.what = W_RATE;
  return answer(L, &k, "rate");
}

static int m_accel (lua_State *L) {
  ask k;
  k.what = W_ACCEL;
  return answer(L, &k, "accel");
}

static int m_matrix (lua_State *L) {
  ask k;
  k.what = W_MATRIX;
  k.flat = lspl_want_flat(L, 3, 2, "matrix");
  return answer(L, &k, "matrix");
}

static int m_rotate (lua_State *L) {
  ask k;
  k.what = W_ROTATE;
  lspl_read_point(L, 3, 3, k.v, 2, "rotate", "v", 0);
  return answer(L, &k, "rotate");
}


/* ------------------------------------------------------------------------
** On a rail
** ---------------------------------------------------------------------- */

/* opts.rotations of a frame call (the options table at index o, or 0):
** the m poses p turned to the rotation spline's orientation, each at its
** t or, with opts.rotations_at = "length", at its arc length from the
** rail's first knot; tangent, normal and binormal become the columns of
** R. Returns the m quaternions (a scratch array left on the stack with
** the rotation spline), or NULL when the options carry none: R, which
** read them, says whether they do, so a per-frame call without rotations
** looks nothing up here. p NULL: the method takes no rotations (an error
** if they are given). */
const double *lspl_rail_rotations (lua_State *L, int o, const spl_spline *s,
                                   spl_pose *p, size_t m, const lspl_rail *R,
                                   const char *fname) {
  const int arg = R->arg;
  const spl_rot *r;
  int by_length = 0;
  double *q, t0, m9[9];
  spl_status st;
  size_t i;
  int j;
  if (o == 0 || !lua_istable(L, o) || !(R->has & LSPL_RAIL_ROTATIONS))
    return NULL;
  lua_getfield(L, o, "rotations_at");
  if (!lua_isnil(L, -1)) {
    const char *at = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1)
                                                     : NULL;
    if (at == NULL || (strcmp(at, "t") != 0 && strcmp(at, "length") != 0))
      lspl_argfail(L, arg, fname, "opts.rotations_at: unknown mode '%s' (t "
                   "or length)", at ? at : luaL_typename(L, -1));
    by_length = at[0] == 'l';
  }
  lua_getfield(L, o, "rotations");
  if (lua_isnil(L, -1)) {
    if (by_length)
      lspl_argfail(L, arg, fname, "opts.rotations_at without "
                   "opts.rotations");
    lua_pop(L, 2);
    return NULL;
  }
  r = (const spl_rot *)luaL_testudata(L, -1, ROTATIONS_T);
  if (r == NULL)
    lspl_argfail(L, arg, fname, "opts.rotations: a rotation spline "
                 "expected, got %s", luaL_typename(L, -1));
  if (p == NULL)
    lspl_argfail(L, arg, fname, "opts.rotations: %s takes no rotation "
                 "spline (frames and frame do)", fname);
  if (spl_dim(s) != 3)
    lspl_argfail(L, arg, fname, "opts.rotations: the rail must be 3-D (it "
                 "is %d-D)", (int)spl_dim(s));
  q = lspl_scratch(L, 4 * m);
  spl_domain(s, &t0, NULL);
  for (i = 0; i < m; i++) {
    double time = p[i].t;
    if (by_length && spl_length(s, t0, p[i].t, &time, &st) != SPL_OK)
      lspl_argfail(L, arg, fname, "opts.rotations_at: %s", st.message);
    if (spl_rot_eval(r, time, q + 4 * i, NULL, NULL, &st) != SPL_OK)
      lspl_argfail(L, arg, fname, "opts.rotations: frame %d: %s",
                   (int)i + 1, st.message);
    spl_quat_to_matrix(q + 4 * i, m9);
    for (j = 0; j < 3; j++) {
      p[i].tangent[j] = m9[3 * j];
      p[i].normal[j] = m9[3 * j + 1];
      p[i].binormal[j] = m9[3 * j + 2];
    }
  }
  return q;
}

/* ------------------------------------------------------------------------
** Read access
** ---------------------------------------------------------------------- */

static int m_domain (lua_State *L) {
  double a, b;
  spl_rot_domain(check_rot(L, 1), &a, &b);
  lua_pushnumber(L, a);
  lua_pushnumber(L, b);
  return 2;
}


/* times, and the quaternions as given: spline.rotations(r:keys()) makes
** the same spline again. */
static int m_keys (lua_State *L) {
  const spl_rot *r = check_rot(L, 1);
  const size_t n = spl_rot_count(r);
  lspl_push_points(L, spl_rot_times(r), n, 1);
  lspl_push_points(L, spl_rot_quats(r), n, 4);
  return 2;
}


/* r:options() -> { method =, periodic =, extrapolate = } */
static int m_options (lua_State *L) {
  const spl_rot_opts o = spl_rot_opts_of(check_rot(L, 1));
  lua_createtable(L, 0, 3);
  lua_pushstring(L, spl_rot_method_name(o.method));
  lua_setfield(L, -2, "method");
  lua_pushboolean(L, o.periodic);
  lua_setfield(L, -2, "periodic");
  lua_pushstring(L, spl_extrap_name(o.extrapolate));
  lua_setfield(L, -2, "extrapolate");
  return 1;
}


static int m_len (lua_State *L) {
  lua_pushinteger(L, (lua_Integer)spl_rot_count(check_rot(L, 1)));
  return 1;
}


static int m_tostring (lua_State *L) {
  const spl_rot *r = check_rot(L, 1);
  const spl_rot_opts o = spl_rot_opts_of(r);
  lua_pushfstring(L, "rotations: %d keys, %s%s", (int)spl_rot_count(r),
                  spl_rot_method_name(o.method),
                  o.periodic ? ", periodic" : "");
  return 1;
}


/* core.is_rotations(x) */
static int l_is_rotations (lua_State *L) {
  lua_pushboolean(L, luaL_testudata(L, 1, ROTATIONS_T) != NULL);
  return 1;
}


static const luaL_Reg rot_methods[] = {
  {"eval", m_eval},
  {"rate", m_rate},
  {"accel", m_accel},
  {"matrix", m_matrix},
  {"rotate", m_rotate},
  {"domain", m_domain},
  {"keys", m_keys},
  {"options", m_options},
  {NULL, NULL}
};


/* Into the module table on top: core.rotations, core.is_rotations, and
** core.rotation_methods, the table the objects' metatable indexes (the
** Lua layer adds its methods to it). */
void lspl_open_rotations (lua_State *L) {
  lua_pushcfunction(L, l_rotations);
  lua_setfield(L, -2, "rotations");
  lua_pushcfunction(L, l_is_rotations);
  lua_setfield(L, -2, "is_rotations");
  luaL_newmetatable(L, ROTATIONS_T);
  lua_pushcfunction(L, m_len);
  lua_setfield(L, -2, "__len");
  lua_pushcfunction(L, m_tostring);
  lua_setfield(L, -2, "__tostring");
  lua_newtable(L);
  luaL_setfuncs(L, rot_methods, 0);
  lua_pushvalue(L, -1);
  lua_setfield(L, -3, "__index");
  lua_setfield(L, -3, "rotation_methods");
  lua_pop(L, 1);
}
