/*
** floor.c -- the references of `make bench-lua` that live in C, built by
** it as build/benchlua/floor.so for Lua 5.4:
**
**   floor.new() -> an object whose f:eval(t) is the least a C method can
**     do: check its userdata and one number, return three numbers. What
**     s:eval(t) costs beyond it is the binding's and the evaluation's.
**     Its f:closest(q, opts) is the least a nearest-point method can do
**     under Lua 5.4's C API: read a point of 3 numbers, walk the options
**     table once (its keys checked by their first byte only), return two
**     numbers; its f:frame(t, opts, out) the least a frame method can
**     do: f:closest's work on opts, then out.t and the 12 numbers of
**     out.point, out.tangent, out.normal, out.binormal stored into the
**     tables there. They measure what the C API itself costs a call of
**     that shape, whatever the binding does.
**   floor.eval_many_ns(path, s, ts, out, runs) -> ns per point of the C
**     call spl_eval_many on the spline behind s (spline_lua_tospline),
**     from the spline.array ts into the spline.array out, best of runs:
**     what s:eval(ts, out) costs beyond it is the binding's. Both are
**     taken from the module's own shared object at path (already loaded),
**     so that the very code s:eval runs is timed, not a copy of it.
**   floor.sweep_ns(path, s, profile, tol, runs) -> ns per vertex of the C
**     calls spl_sweep_size and spl_sweep on the spline behind s, the
**     profile a spline.array of 2-D points, into doubles (positions,
**     normals, uvs) and 32-bit indices made once, the length table made
**     before: what s:sweep(profile, tol, {into = arrays}) costs beyond it
**     is the binding's.
**   floor.closest_ns(path, s, qs, hinted, runs) -> ns per query of the C
**     call spl_closest_opts on the spline behind s with its hierarchy
**     (spl_bvh_build, made once here), over the m queries of the
**     spline.array qs (m by 3), each hinted with the answer before it when
**     hinted is true, the first with none, no point wanted; best of runs.
**     Then the t of the last query, to check that both paths agree.
**   floor.frame_ns(path, s, ts, roll, runs) -> ns per call of spl_frame
**     at each t of the spline.array ts: with up = {0, 0, 1} when roll is
**     nil, else with the 1-D spline behind roll as the roll; best of runs.
*/
#define _POSIX_C_SOURCE 199309L
#include <dlfcn.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "lua.h"
#include "lauxlib.h"

#include "spline_lua.h"

#define FLOOR_T "bench.floor"


static int f_eval (lua_State *L) {
  lua_Number t;
  luaL_checkudata(L, 1, FLOOR_T);
  t = luaL_checknumber(L, 2);
  lua_pushnumber(L, t);
  lua_pushnumber(L, t);
  lua_pushnumber(L, t);
  return 3;
}


/* Walk the options table at index o (if a table): each key's first
** byte looked at, the value read if it is a number; their sum. */
static double walk_options (lua_State *L, int o) {
  double sum = 0.0;
  if (!lua_istable(L, o)) return sum;
  lua_pushnil(L);
  while (lua_next(L, o)) {
    const char *k = lua_type(L, -2) == LUA_TSTRING ? lua_tostring(L, -2)
                                                   : "";
    if (k[0] != '\0' && lua_type(L, -1) == LUA_TNUMBER)
      sum += lua_tonumber(L, -1);
    lua_pop(L, 1);
  }
  return sum;
}


static int f_closest (lua_State *L) {
  double q[3], h;
  int j;
  luaL_checkudata(L, 1, FLOOR_T);
  lua_settop(L, 3);
  for (j = 0; j < 3; j++) {
    if (lua_rawgeti(L, 2, j + 1) != LUA_TNUMBER)
      return luaL_argerror(L, 2, "point expected");
    q[j] = lua_tonumber(L, -1);
  }
  lua_pop(L, 3);
  h = walk_options(L, 3);
  lua_pushnumber(L, q[0] + h);
  lua_pushnumber(L, q[1]);
  return 2;
}


/* out[k] (a table: refilled; else a new one) with d numbers from x. */
static void store_vec (lua_State *L, int out, const char *k, double x,
                       int d) {
  int j;
  if (lua_getfield(L, out, k) != LUA_TTABLE) {
    lua_pop(L, 1);
    lua_createtable(L, d, 0);
    lua_pushvalue(L, -1);
    lua_setfield(L, out, k);
  }
  for (j = 0; j < d; j++) {
    lua_pushnumber(L, x + j);
    lua_rawseti(L, -2, j + 1);
  }
  lua_pop(L, 1);
}


static int f_frame (lua_State *L) {
  double t;
  luaL_checkudata(L, 1, FLOOR_T);
  t = luaL_checknumber(L, 2) + walk_options(L, 3);
  luaL_checktype(L, 4, LUA_TTABLE);
  lua_settop(L, 4);
  lua_pushnumber(L, t);
  lua_setfield(L, 4, "t");
  store_vec(L, 4, "point", t, 3);
  store_vec(L, 4, "tangent", t, 3);
  store_vec(L, 4, "normal", t, 3);
  store_vec(L, 4, "binormal", t, 3);
  return 1;
}


static int f_new (lua_State *L) {
  lua_newuserdatauv(L, sizeof(double), 0);
  luaL_setmetatable(L, FLOOR_T);
  return 1;
}


static double cpu_now (void) {
  struct timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}


/* The m doubles of the spline.array at idx (its a:ptr() and #a). */
static const double *array_of (lua_State *L, int idx, size_t *m) {
  const double *v;
  lua_getfield(L, idx, "ptr");
  lua_pushvalue(L, idx);
  lua_call(L, 1, 1);
  v = (const double *)lua_touserdata(L, -1);
  lua_pop(L, 1);
  *m = (size_t)luaL_len(L, idx);
  return v;
}


typedef const spl_spline *(*tospline_fn) (lua_State *L, int idx);
typedef spl_code (*many_fn) (const spl_spline *s, const double *ts, size_t m,
                             int order, double *out, spl_status *st);

static int f_eval_many_ns (lua_State *L) {
  const char *path = luaL_checkstring(L, 1);
  const int runs = (int)luaL_optinteger(L, 5, 3);
  void *lib = dlopen(path, RTLD_NOW | RTLD_NOLOAD);
  tospline_fn tospline;
  many_fn many;
  const spl_spline *s;
  size_t m, mo;
  const double *ts = array_of(L, 3, &m);
  double *out = (double *)array_of(L, 4, &mo), best = 1e30;
  int r;
  if (lib == NULL) return luaL_error(L, "%s is not loaded", path);
  *(void **)&tospline = dlsym(lib, "spline_lua_tospline");
  *(void **)&many = dlsym(lib, "spl_eval_many");
  dlclose(lib);  /* (the module keeps it loaded) */
  if (tospline == NULL || many == NULL)
    return luaL_error(L, "%s lacks the functions", path);
  s = tospline(L, 2);
  luaL_argcheck(L, s != NULL, 2, "spline expected");
  luaL_argcheck(L, ts != NULL && out != NULL && mo == m && m > 0, 4,
                "arrays of the same length expected");
  for (r = 0; r < runs; r++) {
    const double t0 = cpu_now();
    double dt;
    if (many(s, ts, m, 0, out, NULL) != SPL_OK)
      return luaL_error(L, "spl_eval_many failed");
    dt = cpu_now() - t0;
    if (dt < best) best = dt;
  }
  lua_pushnumber(L, best * 1e9 / (double)m);
  return 1;
}


typedef spl_code (*cum_fn) (const spl_spline *s, double *cum, spl_status *st);
typedef size_t (*count_fn) (const spl_spline *s);
typedef spl_code (*size_fn) (const spl_spline *s, const double *cum,
                             const double *profile, size_t np, double tol,
                             const spl_sweep_opts *o, spl_sweep_sizes *z,
                             spl_status *st);
typedef spl_code (*sweep_fn) (const spl_spline *s, const double *cum,
                              const double *profile, size_t np, double tol,
                              const spl_sweep_opts *o,
                              const spl_sweep_sizes *room,
                              const spl_mesh *out, spl_status *st);

/* One sized sweep into doubles, in buf and idx (room for z's mesh): its
** CPU time, or -1 on failure. */
static double sweep_once (size_fn size, sweep_fn sweep, const spl_spline *s,
                          const double *cum, const double *profile,
                          size_t np, double tol, double *buf,
                          unsigned int *idx) {
  spl_sweep_sizes z;
  spl_mesh out;
  const double t0 = cpu_now();
  if (size(s, cum, profile, np, tol, NULL, &z, NULL) != SPL_OK) return -1.0;
  memset(&out, 0, sizeof out);
  out.positions = buf;
  out.normals = buf + 3 * z.vertices;
  out.uvs = buf + 6 * z.vertices;
  out.ring_t = buf + 8 * z.vertices;
  out.ring_l = out.ring_t + z.rings;
  out.indices = idx;
  if (sweep(s, cum, profile, np, tol, NULL, &z, &out, NULL) != SPL_OK)
    return -1.0;
  return cpu_now() - t0;
}

static int f_sweep_ns (lua_State *L) {
  const char *path = luaL_checkstring(L, 1);
  const double tol = luaL_checknumber(L, 4);
  const int runs = (int)luaL_optinteger(L, 5, 3);
  void *lib = dlopen(path, RTLD_NOW | RTLD_NOLOAD);
  tospline_fn tospline;
  cum_fn table;
  count_fn count;
  size_fn size;
  sweep_fn sweep;
  const spl_spline *s;
  size_t np;
  const double *profile = array_of(L, 3, &np);
  double *cum, *buf, best = 1e30;
  unsigned int *idx;
  spl_sweep_sizes z;
  int r;
  if (lib == NULL) return luaL_error(L, "%s is not loaded", path);
  *(void **)&tospline = dlsym(lib, "spline_lua_tospline");
  *(void **)&table = dlsym(lib, "spl_length_table");
  *(void **)&count = dlsym(lib, "spl_count");
  *(void **)&size = dlsym(lib, "spl_sweep_size");
  *(void **)&sweep = dlsym(lib, "spl_sweep");
  dlclose(lib);
  if (!tospline || !table || !count || !size || !sweep)
    return luaL_error(L, "%s lacks the functions", path);
  s = tospline(L, 2);
  luaL_argcheck(L, s != NULL, 2, "spline expected");
  cum = (double *)lua_newuserdatauv(L, count(s) * sizeof(double), 0);
  if (table(s, cum, NULL) != SPL_OK) return luaL_error(L, "no length table");
  if (size(s, cum, profile, np, tol, NULL, &z, NULL) != SPL_OK)
    return luaL_error(L, "spl_sweep_size failed");
  buf = (double *)lua_newuserdatauv(L, (8 * z.vertices + 2 * z.rings)
                                    * sizeof(double), 0);
  idx = (unsigned int *)lua_newuserdatauv(L, (3 * z.triangles + 1)
                                          * sizeof(unsigned int), 0);
  for (r = 0; r < runs; r++) {
    const double dt = sweep_once(size, sweep, s, cum, profile, np, tol, buf,
                                 idx);
    if (dt < 0.0) return luaL_error(L, "spl_sweep failed");
    if (dt < best) best = dt;
  }
  lua_pushnumber(L, best * 1e9 / (double)z.vertices);
  return 1;
}


/* The module's own function name from the shared object at path. */
static void *module_sym (lua_State *L, const char *path, const char *name) {
  void *lib = dlopen(path, RTLD_NOW | RTLD_NOLOAD), *f;
  if (lib == NULL) luaL_error(L, "%s is not loaded", path);
  f = dlsym(lib, name);
  dlclose(lib);  /* (the module keeps it loaded) */
  if (f == NULL) luaL_error(L, "%s lacks %s", path, name);
  return f;
}


typedef size_t (*bvh_size_fn) (size_t n, size_t d);
typedef spl_code (*bvh_build_fn) (const spl_spline *s, double *bvh,
                                  spl_status *st);
typedef spl_code (*closest_fn) (const spl_spline *s, const double *bvh,
                                const double *q, const spl_near_opts *o,
                                double *t, double *dist, double *point,
                                spl_status *st);

static int f_closest_ns (lua_State *L) {
  const char *path = luaL_checkstring(L, 1);
  const int hinted = lua_toboolean(L, 4);
  const int runs = (int)luaL_optinteger(L, 5, 3);
  tospline_fn tospline;
  bvh_size_fn bvh_size;
  bvh_build_fn bvh_build;
  closest_fn closest;
  count_fn count;
  const spl_spline *s;
  size_t m, i;
  const double *qs = array_of(L, 3, &m);
  double *bvh, best = 1e30, t = 0.0, dist;
  int r;
  *(void **)&tospline = module_sym(L, path, "spline_lua_tospline");
  *(void **)&bvh_size = module_sym(L, path, "spl_bvh_size");
  *(void **)&bvh_build = module_sym(L, path, "spl_bvh_build");
  *(void **)&closest = module_sym(L, path, "spl_closest_opts");
  *(void **)&count = module_sym(L, path, "spl_count");
  s = tospline(L, 2);
  luaL_argcheck(L, s != NULL, 2, "spline expected");
  luaL_argcheck(L, qs != NULL && m > 0, 3, "a spline.array expected");
  /* (#qs is its number of rows: points of 3) */
  bvh = (double *)malloc(bvh_size(count(s), 3) * sizeof(double));
  if (bvh == NULL || bvh_build(s, bvh, NULL) != SPL_OK) {
    free(bvh);
    return luaL_error(L, "no hierarchy");
  }
  for (r = 0; r < runs; r++) {
    spl_near_opts o = {NULL, NULL, 0};
    const double t0 = cpu_now();
    double dt;
    for (i = 0; i < m; i++) {
      closest(s, bvh, qs + 3 * i, &o, &t, &dist, NULL, NULL);
      if (hinted) o.hint = &t;
    }
    dt = cpu_now() - t0;
    if (dt < best) best = dt;
  }
  free(bvh);
  lua_pushnumber(L, best * 1e9 / (double)m);
  lua_pushnumber(L, t);
  return 2;
}


typedef size_t (*table_size_fn) (size_t n);
typedef spl_code (*table_fn) (const spl_spline *s, const spl_frame_opts *o,
                              double *table, spl_status *st);
typedef spl_code (*frame_fn) (const spl_spline *s, const double *cum,
                              const double *table, double t,
                              const spl_frame_opts *o, spl_pose *out,
                              spl_status *st);

static int f_frame_ns (lua_State *L) {
  static const double up[3] = {0.0, 0.0, 1.0};
  const char *path = luaL_checkstring(L, 1);
  const int runs = (int)luaL_optinteger(L, 5, 3);
  tospline_fn tospline;
  frame_fn frame;
  table_size_fn table_size;
  table_fn make_table;
  count_fn count;
  const spl_spline *s;
  spl_frame_opts o;
  spl_pose f;
  size_t m, i;
  const double *ts = array_of(L, 3, &m);
  double best = 1e30, sink = 0.0, *table = NULL;
  int r;
  *(void **)&tospline = module_sym(L, path, "spline_lua_tospline");
  *(void **)&frame = module_sym(L, path, "spl_frame");
  *(void **)&table_size = module_sym(L, path, "spl_frame_table_size");
  *(void **)&make_table = module_sym(L, path, "spl_frame_table");
  *(void **)&count = module_sym(L, path, "spl_count");
  s = tospline(L, 2);
  luaL_argcheck(L, s != NULL, 2, "spline expected");
  luaL_argcheck(L, ts != NULL && m > 0, 3, "a spline.array expected");
  memset(&o, 0, sizeof o);
  if (lua_isnil(L, 4)) o.up = up;
  else {
    o.roll = tospline(L, 4);
    luaL_argcheck(L, o.roll != NULL, 4, "a 1-D spline expected");
  }
  if (o.roll != NULL) {  /* the rotation-minimising frames' table, once */
    table = (double *)malloc(table_size(count(s)) * sizeof(double));
    if (table == NULL || make_table(s, NULL, table, NULL) != SPL_OK) {
      free(table);
      return luaL_error(L, "no frame table");
    }
  }
  for (r = 0; r < runs; r++) {
    const double t0 = cpu_now();
    double dt;
    for (i = 0; i < m; i++) {
      frame(s, NULL, table, ts[i], &o, &f, NULL);
      sink += f.normal[0];
    }
    dt = cpu_now() - t0;
    if (dt < best) best = dt;
  }
  free(table);
  lua_pushnumber(L, best * 1e9 / (double)m);
  lua_pushnumber(L, sink);
  return 2;
}


int luaopen_floor (lua_State *L);

int luaopen_floor (lua_State *L) {
  static const luaL_Reg methods[] = {{"eval", f_eval},
                                     {"closest", f_closest},
                                     {"frame", f_frame}, {NULL, NULL}};
  static const luaL_Reg funcs[] = {{"new", f_new},
                                   {"eval_many_ns", f_eval_many_ns},
                                   {"sweep_ns", f_sweep_ns},
                                   {"closest_ns", f_closest_ns},
                                   {"frame_ns", f_frame_ns},
                                   {NULL, NULL}};
  luaL_newmetatable(L, FLOOR_T);
  luaL_newlib(L, methods);
  lua_setfield(L, -2, "__index");
  lua_pop(L, 1);
  luaL_newlib(L, funcs);
  return 1;
}
