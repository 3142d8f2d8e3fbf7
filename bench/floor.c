/*
** floor.c -- the references of `make bench-lua` that live in C, built by
** it as build/benchlua/floor.so for Lua 5.4:
**
**   floor.new() -> an object whose f:eval(t) is the least a C method can
**     do: check its userdata and one number, return three numbers. What
**     s:eval(t) costs beyond it is the binding's and the evaluation's.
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


int luaopen_floor (lua_State *L);

int luaopen_floor (lua_State *L) {
  static const luaL_Reg methods[] = {{"eval", f_eval}, {NULL, NULL}};
  static const luaL_Reg funcs[] = {{"new", f_new},
                                   {"eval_many_ns", f_eval_many_ns},
                                   {"sweep_ns", f_sweep_ns},
                                   {NULL, NULL}};
  luaL_newmetatable(L, FLOOR_T);
  luaL_newlib(L, methods);
  lua_setfield(L, -2, "__index");
  lua_pop(L, 1);
  luaL_newlib(L, funcs);
  return 1;
}
