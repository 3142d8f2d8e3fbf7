/*
** test_lua_oom.c -- the Lua module under a failing allocator. A host runs
** each case in its own lua_newstate whose allocator fails at the k-th
** allocation, for every k the case makes: the case ends with a Lua error
** or succeeds, never crashes, and lua_close gives back every byte (the
** binding has no malloc of its own and keeps everything in userdata).
*/
#include <stdio.h>
#include <stdlib.h>

#include "helpers.h"

#include "lua.h"
#include "lauxlib.h"
#include "lualib.h"

#include "spline_lua.h"

typedef struct budget {
  size_t live;
  long count, fail_at;  /* fail_at <= 0: never */
} budget;


static void *budget_alloc (void *ud, void *ptr, size_t osize, size_t nsize) {
  budget *b = (budget *)ud;
  const size_t old = ptr != NULL ? osize : 0;  /* osize is a type tag else */
  void *np;
  if (nsize == 0) {
    b->live -= old;
    free(ptr);
    return NULL;
  }
  if (b->fail_at > 0 && ++b->count >= b->fail_at && nsize > old)
    return NULL;  /* growing fails from the k-th allocation on */
  np = realloc(ptr, nsize);
  if (np != NULL) b->live = b->live - old + nsize;
  return np;
}


static const char *const cases[] = {
  /* fit, evaluate, batch, describe */
  "local s = spline.fit({{0,0},{1,2},{3,3},{4,1}}, {param = 'centripetal'})\n"
  "local x, y = s:eval(1.5); local r = s:eval({0.5, 1, 2}); return tostring(s)",
  /* scripted parameterisation and ends, presets */
  "local s = spline.fit({{0,0},{1,2},{3,3},{4,1}}, {param = function(p, q) "
  "return 1 + q[1] - p[1] end, ends = {'bessel', function() return 1, 0, "
  "{0, 1} end}}) return s:knots()",
  /* a tangent rule and every edit */
  "local s = spline.fit({0, 1, 0, 2, 1}, {tangents = 'pchip'})\n"
  "s:set(2, 0.5):insert(3, 0.7):append(3):remove(1) return #s",
  /* a scripted rule's edit redoes the fit in Lua */
  "local s = spline.fit({0, 1, 0, 2}, {ends = {'parabolic', 'natural'}})\n"
  "s:set(2, 0.25):insert(2, 0.5) return #s",
  /* arrays and sampling */
  "local s = spline.fit({{0,0,0},{1,1,0},{2,0,1}})\n"
  "local a = s:eval(spline.linspace(0, 1, 10)) local b = s:sample(7)\n"
  "return a:get(3)",
  /* a host's copy of a script's spline (spline_lua.h), then edited */
  "local s = spline.fit({{0,0},{1,2},{3,1}}, {tangents = 'kb', continuity = "
  "0.3}) local c = host_copy(s) c:insert(2, {0.5, 1}) return tostring(c)",
  /* errors on the way */
  "return pcall(spline.fit, {{0,0},{0,0}})",
  /* engine geometry: the hierarchy, frames and their table, ribbons, split */
  "local s = spline.fit({{0,0,0},{4,0,1},{4,3,0},{0,3,-1},{0,0,0}}, "
  "{ends = 'periodic'})\n"
  "local t, d, p = s:closest({1, 1, 1}, {hint = 1, range = {0, 5}})\n"
  "local ts = s:closest_many({{1, 1, 1}, {2, 2, 2}})\n"
  "local c = s:crossings({0, 0, 1}, 0)\n"
  "local f = s:frames(6, {roll = {0, 0.2, 0, -0.2, 0}})\n"
  "local g = s:frames(4, {roll = function(x) return x end, by = 't'})\n"
  "local h = s:frame(1.5) local l, r = s:ribbon(1, 0.1, {up = {0, 0, 1}})\n"
  "local a, b = s:split(2) local fl = s:flatten(0.1)\n"
  "return #f + #l + #fl + #s:sample(5, 'length') + #c + #ts",
  /* smoothing: GCV on a closed curve (scratch), a report, an edit */
  "local s = spline.smooth({{0,0},{2,0.1},{2.1,2},{0.1,2.2},{0,0}}, "
  "{ends = 'periodic', weights = {1, 2, 1, 1, 1}})\n"
  "local r = s:smoothing() s:set(2, {2, 0}) return r.dof, s:smoothing()",
};
#define CASES (sizeof cases / sizeof cases[0])


/* host_copy(s): the host API's round trip, a new object holding a copy
** of s's block. */
static int host_copy (lua_State *L) {
  spline_lua_pushspline(L, spline_lua_tospline(L, 1));
  return 1;
}


/* A state with the module loaded; the case's allocations come after. */
static lua_State *new_state (budget *b) {
  lua_State *L = lua_newstate(budget_alloc, b);
  if (L == NULL) return NULL;
  luaL_openlibs(L);
  luaL_requiref(L, "spline.core", luaopen_spline_core, 0);
  lua_pop(L, 1);
  lua_register(L, "host_copy", host_copy);
  if (luaL_dostring(L, "package.path = './lua/?.lua;./lua/?/init.lua;' .. "
                       "package.path; spline = require 'spline'") != LUA_OK) {
    fprintf(stderr, "setup: %s\n", lua_tostring(L, -1));
    lua_close(L);
    return NULL;
  }
  return L;
}


/* Run case c; returns the status, and the allocations it made in *used. */
static int run_case (size_t c, long fail_after, long *used, size_t *leaked) {
  budget b = {0, 0, 0};
  lua_State *L = new_state(&b);
  int rc;
  if (L == NULL) return -1;
  b.count = 0;
  b.fail_at = fail_after;  /* counted from here */
  rc = luaL_loadstring(L, cases[c]);
  if (rc == LUA_OK) rc = lua_pcall(L, 0, 0, 0);
  *used = b.count;
  b.fail_at = 0;
  lua_close(L);
  *leaked = b.live;
  return rc;
}


static void every_allocation_of_every_case (void **state) {
  size_t c, leaked = 0;
  long k, total;
  int failures = 0;
  (void)state;
  for (c = 0; c < CASES; c++) {
    budget probe = {0, 0, 0};
    lua_State *L = new_state(&probe);
    long n;
    int rc;
    assert_non_null(L);
    probe.count = 0;
    probe.fail_at = 1L << 40;  /* count, never fail */
    rc = luaL_dostring(L, cases[c]);
    if (rc != LUA_OK) fprintf(stderr, "case %zu: %s\n", c, lua_tostring(L, -1));
    assert_int_equal(rc, LUA_OK);
    n = probe.count;
    probe.fail_at = 0;
    lua_close(L);
    assert_int_equal(probe.live, 0);
    for (k = 1; k <= n + 1; k++) {
      rc = run_case(c, k, &total, &leaked);
      if (leaked != 0) {
        print_error("case %zu failing at allocation %ld leaked %zu bytes\n",
                    c, k, leaked);
        failures++;
      }
      if (k == n + 1 && rc != LUA_OK) {
        print_error("case %zu did not succeed with room to spare\n", c);
        failures++;
      }
    }
    print_message("  case %zu: %ld allocations, each failed in turn\n", c, n);
  }
  assert_int_equal(failures, 0);
}


int main (void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(every_allocation_of_every_case),
  };
  return cmocka_run_group_tests_name("lua_oom", tests, NULL, NULL);
}
