/*
** host.c -- how a game engine embeds the spline module and shares splines
** with its scripts (spline_lua.h, pkg-config spline-lua5.4). Lua and the
** binding are linked in statically; luaL_requiref preloads spline.core,
** so nothing is searched for on disk but the module's Lua half and the
** level script.
**
** The level script fits a path with its own parameterisation and end
** condition. The engine takes the core spline behind it once
** (spline_lua_tospline: no copy) and moves an object along it at constant
** speed in a fixed-timestep loop driven by uneven frame times, in C alone:
** arc length to t, the point, the heading -- no Lua call per frame. At the
** end it asks the script for the same quantities at the distances it
** logged, and checks that they are the same bits.
**
**   make embed       (builds build/embed_host and runs it)
*/
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lua.h"
#include "lauxlib.h"
#include "lualib.h"

#include "spline_lua.h"

#define TICK (1.0 / 60.0)  /* the simulation's fixed step, seconds */
#define LOGGED 64          /* ticks whose values are checked against Lua */

typedef struct sample {
  double distance, v[5];  /* t, x, y, dx/dt, dy/dt */
} sample;


static int fail (lua_State *L, const char *what) {
  fprintf(stderr, "embed: %s: %s\n", what, lua_tostring(L, -1));
  lua_close(L);
  return 1;
}


/* The engine's update of one object: distance along the path to t (the
** length table was made once), then the point and the velocity. */
static int place (const spl_spline *path, const double *cum, double distance,
                  spl_cursor *cur, double v[5]) {
  return spl_at_length(path, cum, distance, &v[0], NULL) != SPL_OK
         || spl_eval(path, v[0], 0, v + 1, cur, NULL) != SPL_OK
         || spl_eval(path, v[0], 1, v + 3, cur, NULL) != SPL_OK;
}


int main (int argc, char **argv) {
  const char *script = argc > 1 ? argv[1] : "examples/embed/level.lua";
  const char *luadir = argc > 2 ? argv[2] : "lua";
  /* uneven frame times, as a real renderer has them */
  static const double frames[] = {1.0 / 30, 1.0 / 144, 1.0 / 60, 1.0 / 90,
                                  1.0 / 45};
  static sample logged[LOGGED];
  double clock = 0.0, pending = 0.0, distance = 0.0, speed, length, *cum;
  long ticks = 0, frame;
  int nlogged = 0, i, j, level, same = 0;
  const spl_spline *path;
  spl_cursor cur = SPL_CURSOR_INIT;
  lua_State *L = luaL_newstate();
  if (L == NULL) return 1;
  luaL_openlibs(L);
  luaL_requiref(L, "spline.core", luaopen_spline_core, 0);  /* preloaded */
  lua_pop(L, 1);
  lua_pushfstring(L, "%s/?.lua;%s/?/init.lua", luadir, luadir);
  lua_setglobal(L, "SPLINE_LUA_PATH");
  if (luaL_dostring(L, "package.path = SPLINE_LUA_PATH") != LUA_OK)
    return fail(L, "setup");
  /* the level script returns {path = spline, speed = , at = f(distance)} */
  if (luaL_dofile(L, script) != LUA_OK) return fail(L, script);
  if (!lua_istable(L, -1)) {
    lua_pushliteral(L, "no table");
    return fail(L, script);
  }
  level = lua_gettop(L);  /* kept on the stack: it keeps the path alive */
  lua_getfield(L, level, "speed");
  speed = lua_tonumber(L, -1);
  lua_getfield(L, level, "path");
  path = spline_lua_tospline(L, -1);  /* the script's own block, no copy */
  if (path == NULL) {
    lua_pushliteral(L, "path is not a spline");
    return fail(L, script);
  }
  lua_pop(L, 2);
  /* no Lua code runs from here to the check, so path stays valid */
  cum = (double *)malloc(spl_count(path) * sizeof(double));
  if (cum == NULL || spl_length_table(path, cum, NULL) != SPL_OK) return 1;
  length = cum[spl_count(path) - 1];
  printf("embed: path of %d points, length %.3f, moving at %.2f units/s\n",
         (int)spl_count(path), length, speed);
  for (frame = 0; distance < length; frame++) {
    const double dt = frames[frame % 5];
    clock += dt;
    pending += dt;
    while (pending >= TICK && distance < length) {  /* fixed steps */
      double v[5];
      pending -= TICK;
      distance += speed * TICK;
      if (distance > length) distance = length;
      if (place(path, cum, distance, &cur, v)) { free(cum); return 1; }
      ticks++;
      if ((ticks % 8 == 0 || distance >= length) && nlogged < LOGGED) {
        logged[nlogged].distance = distance;
        memcpy(logged[nlogged].v, v, sizeof v);
        nlogged++;
      }
      if (ticks % 120 == 0 || distance >= length)
        printf("embed: tick %4ld  t = %6.3f s  at (%7.3f, %7.3f), heading "
               "%7.2f deg\n", ticks, ticks * TICK, v[1], v[2],
               atan2(v[4], v[3]) * 180.0 / 3.14159265358979323846);
    }
  }
  printf("embed: %ld fixed ticks over %ld frames (%.3f s of frame time)\n",
         ticks, frame, clock);
  /* the check: the script's own values at the logged distances */
  for (i = 0; i < nlogged; i++) {
    int equal = 1;
    lua_getfield(L, level, "at");
    lua_pushnumber(L, logged[i].distance);
    if (lua_pcall(L, 1, 5, 0) != LUA_OK) { free(cum); return fail(L, "at"); }
    for (j = 0; j < 5; j++) {
      const double lv = lua_tonumber(L, -5 + j);
      equal = equal && memcmp(&lv, &logged[i].v[j], sizeof lv) == 0;
    }
    lua_pop(L, 5);
    if (!equal)
      printf("embed: at distance %.17g the C and Lua values differ\n",
             logged[i].distance);
    same += equal;
  }
  printf("embed: %d of %d logged ticks equal to the script's values bit for "
         "bit\n", same, nlogged);
  free(cum);
  lua_close(L);
  return same == nlogged && nlogged > 0 ? 0 : 1;
}
