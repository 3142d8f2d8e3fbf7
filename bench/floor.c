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
*/
#define _POSIX_C_SOURCE 199309L
#include <dlfcn.h>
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


int luaopen_floor (lua_State *L);

int luaopen_floor (lua_State *L) {
  static const luaL_Reg methods[] = {{"eval", f_eval}, {NULL, NULL}};
  static const luaL_Reg funcs[] = {{"new", f_new},
                                   {"eval_many_ns", f_eval_many_ns},
                                   {NULL, NULL}};
  luaL_newmetatable(L, FLOOR_T);
  luaL_newlib(L, methods);
  lua_setfield(L, -2, "__index");
  lua_pop(L, 1);
  luaL_newlib(L, funcs);
  return 1;
}
