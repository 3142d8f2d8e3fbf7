/*
** lua_sweep.c -- s:sweep(profile, tol [, opts]): a 2-D profile swept
** along the curve into a triangle mesh (src/core/spl_sweep.c), returned as
** Lua tables (positions, normals, uvs, 1-based indices), as spline.arrays
** (opts.output = "array"), or as float32 bytes for vertex buffers
** (opts.output = "float": one interleaved string of position, normal and
** uv per vertex, one of 0-based uint32 indices, and the vertex count), or
** into a first call's arrays (opts.into): a mesh made again each frame
** allocates nothing then.
**
** The frame options are the ribbon's (lua_rail.c). A roll function is
** called at each ring's t and a scale function at each ring's arc length
** before the mesh is made, on a copy of the block taken first, as frames
** do.
*/
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lua_binding.h"

#define FNAME "sweep"

enum { OUT_TABLE, OUT_ARRAY, OUT_FLOAT };

static const char *const KEYS[] = {"normal", "roll", "up", "closed",
                                   "closed_profile", "caps", "range", "scale",
                                   "twist", "hard", "uv", "output", "into",
                                   NULL};

typedef struct sweep_args {
  spl_sweep_opts o;
  lspl_rail R;
  double range[2];
  int scale_fn;  /* the stack index of a scale function, or 0 */
  int output;
  int into;      /* the stack index of opts.into, or 0 */
} sweep_args;


/* opts.key (the table at t) as a boolean into *v; 0 when absent. */
static int opt_bool (lua_State *L, int t, const char *key, int *v) {
  const int type = lspl_rawfield(L, t, key);
  if (type != LUA_TNIL && type != LUA_TBOOLEAN)
    lspl_argfail(L, 3, FNAME, "opts.%s: boolean expected, got %s", key,
                 luaL_typename(L, -1));
  *v = lua_toboolean(L, -1);
  lua_pop(L, 1);
  return type != LUA_TNIL;
}

/* opts.key as one of names (NULL-terminated): its index, or def. */
static int opt_name (lua_State *L, int t, const char *key,
                     const char *const names[], int def, const char *list) {
  int i = def;
  if (lspl_rawfield(L, t, key) != LUA_TNIL) {
    i = lua_type(L, -1) == LUA_TSTRING
        ? lspl_find_name(lua_tostring(L, -1), names) : -1;
    if (i < 0)
      lspl_argfail(L, 3, FNAME, "opts.%s: %s expected, got %s", key, list,
                   lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1)
                                                  : luaL_typename(L, -1));
  }
  lua_pop(L, 1);
  return i;
}

static double opt_finite (lua_State *L, const char *what) {
  const double x = (double)lua_tonumber(L, -1);
  if (lua_type(L, -1) != LUA_TNUMBER)
    lspl_argfail(L, 3, FNAME, "%s: number expected, got %s", what,
                 luaL_typename(L, -1));
  return x;
}

/* The sweep's own options from the table at t into A (values that must
** live, the scale's spline or function, stay on the stack). */
static void read_own (lua_State *L, int t, sweep_args *A) {
  static const char *const uv[] = {"length", "normalised", NULL};
  static const char *const out[] = {"table", "array", "float", NULL};
  int b;
  if (opt_bool(L, t, "closed_profile", &b))
    A->o.closed_profile = b ? SPL_PROFILE_CLOSED : SPL_PROFILE_OPEN;
  if (opt_bool(L, t, "caps", &b)) A->o.caps = b ? SPL_CAPS_YES : SPL_CAPS_NO;
  opt_bool(L, t, "hard", &A->o.hard);
  A->o.uv_normalised = opt_name(L, t, "uv", uv, 0, "'length' or "
                                "'normalised'");
  A->output = opt_name(L, t, "output", out, OUT_TABLE, "'table', 'array' or "
                       "'float'");
  if (lspl_rawfield(L, t, "into") != LUA_TNIL) {
    if (!lua_istable(L, -1) || lua_rawlen(L, -1) != 4)
      lspl_argfail(L, 3, FNAME, "opts.into: {positions, normals, uvs, "
                   "indices} (spline.arrays) expected, got %s",
                   luaL_typename(L, -1));
    A->into = lua_gettop(L);  /* kept */
    A->output = OUT_ARRAY;
  }
  else lua_pop(L, 1);
  if (lspl_rawfield(L, t, "twist") != LUA_TNIL)
    A->o.twist = opt_finite(L, "opts.twist");
  lua_pop(L, 1);
  if (lspl_rawfield(L, t, "range") != LUA_TNIL) {
    int j;
    if (!lua_istable(L, -1) || lua_rawlen(L, -1) != 2)
      lspl_argfail(L, 3, FNAME, "opts.range: {l0, l1} expected, got %s",
                   luaL_typename(L, -1));
    for (j = 0; j < 2; j++) {
      lua_rawgeti(L, -1, j + 1);
      A->range[j] = opt_finite(L, "opts.range");
      lua_pop(L, 1);
    }
    A->o.range = A->range;
  }
  lua_pop(L, 1);
  switch (lspl_rawfield(L, t, "scale")) {
    case LUA_TNIL: lua_pop(L, 1); break;
    case LUA_TNUMBER:
      A->o.scale = (double)lua_tonumber(L, -1);
      if (!(A->o.scale > 0.0) || !(A->o.scale < HUGE_VAL))
        lspl_argfail(L, 3, FNAME, "opts.scale must be a positive number, "
                     "got %s", lua_tostring(L, -1));
      lua_pop(L, 1);
      break;
    case LUA_TFUNCTION: A->scale_fn = lua_gettop(L); break;  /* kept */
    default: {
      const lspline *ls = lspl_testspline(L, -1);
      if (ls == NULL)
        lspl_argfail(L, 3, FNAME, "opts.scale: a number, a function of the "
                     "arc length or a 1-D spline expected, got %s",
                     luaL_typename(L, -1));
      A->o.scale_by = ls->s;  /* the object stays on the stack */
    }
  }
}

/* The options at index 4: the frame keys read as frames read them (from a
** table of those alone, put in the options' place), the rest here. */
static void read_args (lua_State *L, const spl_spline *s, sweep_args *A) {
  static const char *const frame_keys[] = {"normal", "roll", "up", "closed",
                                           NULL};
  int own, i;
  memset(A, 0, sizeof *A);
  A->o = spl_sweep_opts_default();
  A->R.arg = 3;
  if (lua_isnil(L, 4)) return;
  if (!lua_istable(L, 4))
    lspl_argfail(L, 3, FNAME, "table of options expected, got %s",
                 luaL_typename(L, 4));
  lspl_check_keys(L, 4, KEYS, 3, FNAME, "unknown option");
  lua_pushvalue(L, 4);
  own = lua_gettop(L);
  lua_createtable(L, 0, 4);
  for (i = 0; frame_keys[i]; i++) {
    lspl_rawfield(L, own, frame_keys[i]);
    lua_setfield(L, -2, frame_keys[i]);
  }
  lua_replace(L, 4);
  lspl_read_rail(L, 4, s, &A->R, FNAME);
  read_own(L, own, A);
  A->o.frames = A->R.o;
}


/* The profile at index 2 (a table of {x, y}, or a spline.array of d = 2)
** as 2 np doubles. */
static const double *read_profile (lua_State *L, size_t *np) {
  const lspl_array *a = lspl_test_array(L, 2);
  double *p;
  size_t i;
  if (a != NULL) {
    if (a->d != 2)
      lspl_argfail(L, 1, FNAME, "profile: an array of 2-D points expected, "
                   "got d = %d", (int)a->d);
    *np = a->m;
    return a->v;
  }
  if (!lua_istable(L, 2))
    lspl_argfail(L, 1, FNAME, "profile: a table of {x, y} points expected, "
                 "got %s", luaL_typename(L, 2));
  *np = lua_rawlen(L, 2);
  p = lspl_scratch(L, 2 * (*np > 0 ? *np : 1));
  for (i = 0; i < *np; i++) {
    lua_rawgeti(L, 2, (lua_Integer)i + 1);
    lspl_read_point(L, -1, 2, p + 2 * i, 1, FNAME, "profile point %d",
                    (int)i + 1);
    lua_pop(L, 1);
  }
  return p;
}


/* A failed sweep's message, against the argument it is about. */
static int sweep_error (lua_State *L, const lspl_rail *R,
                        const spl_status *st) {
  static const char *const names[] = {"range", "scale", "twist", "caps"};
  const char *name;
  switch (st->field) {
    case SPL_FIELD_PROFILE:
      return lspl_status_fail(L, 1, FNAME, st, NULL, NULL);
    case SPL_FIELD_RANGE: name = names[0]; break;
    case SPL_FIELD_SCALE: name = names[1]; break;
    case SPL_FIELD_TWIST: name = names[2]; break;
    case SPL_FIELD_CAPS: name = names[3]; break;
    default: return lspl_rail_error(L, R, FNAME, st);
  }
  /* the core's message begins with the option's name where st->subject
  ** says so: "opts.scale must be ...", else "opts.caps: ..." */
  return lspl_status_fail(L, 3, FNAME, st, name,
                          lua_pushfstring(L, "opts.%s", name));
}


/* The scale function's factor at arc length l (the function at fn). */
static double call_scale (lua_State *L, int fn, double l) {
  double k;
  lua_pushvalue(L, fn);
  lua_pushnumber(L, l);
  lua_call(L, 1, 1);
  k = (double)lua_tonumber(L, -1);
  if (lua_type(L, -1) != LUA_TNUMBER || !(k >= 0.0) || !(k < HUGE_VAL)) {
    char buf[32];
    snprintf(buf, sizeof buf, "%.14g", l);
    lspl_argfail(L, 3, FNAME, "opts.scale function returned %s at l = %s, "
                 "expected a finite number >= 0",
                 lua_type(L, -1) == LUA_TNUMBER ? lua_tostring(L, -1)
                                                : luaL_typename(L, -1), buf);
  }
  lua_pop(L, 1);
  return k;
}


/* The functions' values at the rings: roll at t, scale at l. Returns the
** spline to sweep from here on (a copy, when user code ran). */
static const spl_spline *call_functions (lua_State *L, const spl_spline *s,
                                         const double *cum,
                                         const double *profile, size_t np,
                                         double tol, sweep_args *A) {
  spl_status st;
  size_t count, i;
  double *ts, *ls;
  if (!A->R.roll_fn && !A->scale_fn) return s;
  A->o.frames = A->R.o;
  if (spl_sweep_rings(s, cum, profile, np, tol, &A->o, NULL, NULL, 0, &count,
                      &st) != SPL_OK)
    sweep_error(L, &A->R, &st);
  ts = lspl_scratch(L, 2 * count);
  ls = ts + count;
  spl_sweep_rings(s, cum, profile, np, tol, &A->o, ts, ls, count, &count,
                  NULL);
  s = lspl_snapshot(L, s);
  if (A->R.roll_fn) {
    double *angles = lspl_scratch(L, count);
    for (i = 0; i < count; i++)
      angles[i] = lspl_call_roll(L, A->R.roll_fn, ts[i], FNAME, A->R.arg);
    A->R.o.angles = angles;
  }
  if (A->scale_fn) {
    double *k = lspl_scratch(L, count);
    for (i = 0; i < count; i++) k[i] = call_scale(L, A->scale_fn, ls[i]);
    A->o.scales = k;
  }
  A->o.frames = A->R.o;
  return s;
}


/* A spline.array of m by d for the core to fill: not zeroed first, as
** lspl_new_array zeroes it (every double is written before it is seen:
** a failed sweep raises and drops the array). */
static double *filled_array (lua_State *L, size_t m, size_t d) {
  lspl_array *a;
  if (m > ((size_t)-1 - sizeof *a) / sizeof(double) / d)
    lspl_argfail(L, 1, FNAME, "the mesh is too large (%d by %d)", (int)m,
                 (int)d);
  a = (lspl_array *)lua_newuserdatauv(L, sizeof *a + m * d * sizeof(double),
                                      0);
  a->m = m;
  a->d = d;
  luaL_setmetatable(L, SPLINE_ARRAY_T);
  return a->v;
}

/* opts.into's k-th array (at stack index into), m by d, on the stack. */
static double *given_array (lua_State *L, int into, int k, size_t m,
                            size_t d) {
  static const char *const names[] = {"positions", "normals", "uvs",
                                       "indices"};
  lspl_array *a;
  lua_rawgeti(L, into, k + 1);
  a = lspl_test_array(L, -1);
  if (a == NULL || a->m != m || a->d != d)
    lspl_argfail(L, 3, FNAME, "opts.into[%d] (%s): a spline.array of %d by "
                 "%d expected, got %s", k + 1, names[k], (int)m, (int)d,
                 a ? "another size" : luaL_typename(L, -1));
  return a->v;
}

/* The arrays to fill: opts.into's, or new ones; all four on the stack. */
static double *mesh_arrays (lua_State *L, int into, const spl_sweep_sizes *z,
                            size_t d, spl_mesh *out) {
  const size_t m[4] = {z->vertices, z->vertices, z->vertices, z->triangles};
  const size_t w[4] = {d, 3, 2, 3};
  double *v[4];
  int k;
  for (k = 0; k < 4; k++)
    v[k] = into ? given_array(L, into, k, m[k], w[k])
                : filled_array(L, m[k], w[k]);
  out->positions = v[0];
  out->normals = v[1];
  out->uvs = v[2];
  out->indices = (unsigned int *)(void *)(v[3] + 3 * z->triangles / 2);
  return v[3];
}

/* The 32-bit indices the core wrote from double n / 2 (rounded down) of
** the n doubles at v on, as 1-based doubles in place, front to back:
** double i overwrites bytes [8i, 8i + 8), below every index not yet read
** (index j > i starts at byte 8 (n / 2) + 4j >= 8i + 8 for i < n - 1; the
** last is read before its double is written). */
static void widen_indices (double *v, size_t n) {
  const unsigned int *I = (const unsigned int *)(void *)(v + n / 2);
  size_t i;
  for (i = 0; i < n; i++) {
    const unsigned int k = I[i];
    v[i] = (double)k + 1.0;
  }
}

static void push_indices_table (lua_State *L, const unsigned int *I,
                                size_t n) {
  size_t i;
  lua_createtable(L, (int)n, 0);
  for (i = 0; i < n; i++) {
    lua_pushinteger(L, (lua_Integer)I[i] + 1);
    lua_rawseti(L, -2, (lua_Integer)i + 1);
  }
}


/* s:sweep(profile, tol [, opts]) -> positions, normals, uvs, indices */
static int m_sweep (lua_State *L) {
  const spl_spline *s = tospline(L, 1);
  const double *cum, *profile;
  double tol;
  size_t np, d;
  spl_sweep_sizes z;
  spl_mesh out;
  spl_status st;
  sweep_args A;
  unsigned int *idx;
  lua_settop(L, 4);
  if (!lua_isnumber(L, 3)) {
    const char *got = lua_isnil(L, 3) ? "nil" : luaL_typename(L, 3);
    return lspl_argfail(L, 2, FNAME, "tolerance must be a positive number, "
                        "got %s", got);
  }
  tol = (double)lua_tonumber(L, 3);
  s = lspl_hold(L);  /* index 5 */
  d = spl_dim(s);
  read_args(L, s, &A);
  profile = read_profile(L, &np);
  if (d != 2 && d != 3)
    return lspl_argfail(L, 1, FNAME, "a curve of dimension %d has no "
                        "rotation-minimising frame (d = 2 or 3)", (int)d);
  cum = lspl_length_table(L, 5, s, FNAME);
  s = call_functions(L, s, cum, profile, np, tol, &A);
  if (spl_sweep_size(s, cum, profile, np, tol, &A.o, &z, &st) != SPL_OK)
    return sweep_error(L, &A.R, &st);
  memset(&out, 0, sizeof out);
  out.ring_t = lspl_scratch(L, 2 * z.rings);
  out.ring_l = out.ring_t + z.rings;
  if (A.output == OUT_ARRAY) {
    double *ix = mesh_arrays(L, A.into, &z, d, &out);
    if (spl_sweep(s, cum, profile, np, tol, &A.o, &z, &out, &st) != SPL_OK)
      return sweep_error(L, &A.R, &st);
    widen_indices(ix, 3 * z.triangles);
    return 4;
  }
  idx = (unsigned int *)lua_newuserdatauv(L, (3 * z.triangles + 1)
                                          * sizeof(unsigned int), 0);
  out.indices = idx;
  if (A.output == OUT_FLOAT) {
    const size_t stride = d + 5;
    float *f = (float *)lua_newuserdatauv(L, (z.vertices * stride + 1)
                                          * sizeof(float), 0);
    out.floats = f;
    out.stride = stride;
    out.position_at = 0;
    out.normal_at = d;
    out.uv_at = d + 3;
    if (spl_sweep(s, cum, profile, np, tol, &A.o, &z, &out, &st) != SPL_OK)
      return sweep_error(L, &A.R, &st);
    lua_pushlstring(L, (const char *)f, z.vertices * stride * sizeof(float));
    lua_pushlstring(L, (const char *)idx,
                    3 * z.triangles * sizeof(unsigned int));
    lua_pushinteger(L, (lua_Integer)z.vertices);
    return 3;
  }
  out.positions = lspl_scratch(L, z.vertices * (d + 5));
  out.normals = out.positions + z.vertices * d;
  out.uvs = out.normals + z.vertices * 3;
  if (spl_sweep(s, cum, profile, np, tol, &A.o, &z, &out, &st) != SPL_OK)
    return sweep_error(L, &A.R, &st);
  lspl_push_points(L, out.positions, z.vertices, d);
  lspl_push_points(L, out.normals, z.vertices, 3);
  lspl_push_points(L, out.uvs, z.vertices, 2);
  push_indices_table(L, idx, 3 * z.triangles);
  return 4;
}


const luaL_Reg lspl_sweep_methods[] = {
  {"sweep", m_sweep},
  {NULL, NULL}
};
