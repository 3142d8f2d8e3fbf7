/*
** lua_util.c -- the binding's shared helpers: errors that name argument and
** index, and reading and pushing points. No malloc: temporaries are
** userdata.
*/
#include <math.h>
#include <stdarg.h>
#include <string.h>

#include "lua_binding.h"


/*
** {======================================================
** Errors
** =======================================================
*/

/* "bad argument #arg to 'fname' (message)", with the same shape for every
** table element and option, so that a message names argument and index. */
int lspl_argfail (lua_State *L, int arg, const char *fname,
                    const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  lua_pushfstring(L, "bad argument #%d to '%s' (", arg, fname);
  lua_pushvfstring(L, fmt, ap);
  lua_pushliteral(L, ")");
  lua_concat(L, 3);
  va_end(ap);
  return lua_error(L);
}

/* }====================================================== */


/*
** {======================================================
** Reading numbers and points from tables
** =======================================================
*/

/* t[i] as a number, or an error naming what[i]. Leaves the stack as is. */
double lspl_number_at (lua_State *L, int t, lua_Integer i, int arg,
                       const char *fname, const char *what) {
  double v;
  if (lua_rawgeti(L, t, i) != LUA_TNUMBER)  /* no string coercion in data */
    lspl_argfail(L, arg, fname, "%s[%d]: number expected, got %s", what,
                 (int)i, luaL_typename(L, -1));
  v = (double)lua_tonumber(L, -1);
  lua_pop(L, 1);
  return v;
}


/* The name of an element for a message, only when one is raised: what is
** a format such as "point %d" (idx fills it) or a plain name. */
static const char *name_of (lua_State *L, const char *what, int idx) {
  return lua_pushfstring(L, what, idx);
}


/* The value at index v (a number when d = 1, else a table of d numbers)
** into out[0..d-1]; what/idx name it in errors. */
void lspl_read_point (lua_State *L, int v, size_t d, double *out, int arg,
                        const char *fname, const char *what, int idx) {
  size_t j;
  if (lua_type(L, v) == LUA_TNUMBER && d == 1) {
    out[0] = (double)lua_tonumber(L, v);
    return;
  }
  v = lua_absindex(L, v);
  if (!lua_istable(L, v))
    lspl_argfail(L, arg, fname, "%s: %s expected, got %s", name_of(L, what, idx),
            d == 1 ? "number" : "table of numbers", luaL_typename(L, v));
  if (lua_rawlen(L, v) != d)
    lspl_argfail(L, arg, fname, "%s has %d coordinates, expected %d",
            name_of(L, what, idx), (int)lua_rawlen(L, v), (int)d);
  for (j = 0; j < d; j++) {
    lua_rawgeti(L, v, (lua_Integer)j + 1);
    out[j] = (double)lua_tonumber(L, -1);
    if (lua_type(L, -1) != LUA_TNUMBER)
      lspl_argfail(L, arg, fname, "%s, coordinate %d: number expected, got %s",
              name_of(L, what, idx), (int)j + 1, luaL_typename(L, -1));
    lua_pop(L, 1);
  }
}


/* The dimension of the points in the table at index 1: 1 for numbers. */
size_t lspl_points_dim (lua_State *L, const lspl_who *who, size_t *n) {
  size_t d;
  luaL_checktype(L, 1, LUA_TTABLE);
  *n = lua_rawlen(L, 1);
  if (*n < 2)
    lspl_argfail(L, who->points, who->fname, "need at least 2 points, got %d",
                 (int)*n);
  lua_rawgeti(L, 1, 1);
  if (lua_type(L, -1) == LUA_TNUMBER) d = 1;
  else if (lua_istable(L, -1)) d = lua_rawlen(L, -1);
  else
    return (size_t)lspl_argfail(L, who->points, who->fname, "point 1: number "
                                "or table of numbers expected, got %s",
                                luaL_typename(L, -1));
  if (d < 1)
    lspl_argfail(L, who->points, who->fname, "point 1 has no coordinates");
  lua_pop(L, 1);
  return d;
}


void lspl_push_point (lua_State *L, const double *p, size_t d) {
  size_t j;
  if (d == 1) { lua_pushnumber(L, p[0]); return; }
  lua_createtable(L, (int)d, 0);
  for (j = 0; j < d; j++) {
    lua_pushnumber(L, p[j]);
    lua_rawseti(L, -2, (lua_Integer)j + 1);
  }
}


/* An array of m points of dimension d as a table. */
void lspl_push_points (lua_State *L, const double *p, size_t m, size_t d) {
  size_t i;
  lua_createtable(L, (int)m, 0);
  for (i = 0; i < m; i++) {
    lspl_push_point(L, p + i * d, d);
    lua_rawseti(L, -2, (lua_Integer)i + 1);
  }
}

/* The n points of the table at index 1 into p[0..n*d-1]. */
void lspl_read_points (lua_State *L, const lspl_who *who, size_t n, size_t d,
                       double *p) {
  size_t i;
  for (i = 0; i < n; i++) {
    lua_rawgeti(L, 1, (lua_Integer)i + 1);
    lspl_read_point(L, -1, d, p + i * d, who->points, who->fname,
                    "point %d", (int)i + 1);
    lua_pop(L, 1);
  }
}

/* }====================================================== */



/* The index of name in a NULL-terminated list, or -1. */
int lspl_find_name (const char *name, const char *const list[]) {
  int i;
  for (i = 0; list[i]; i++)
    if (strcmp(list[i], name) == 0) return i;
  return -1;
}


/* A new spline object with an empty block for n points of dimension d,
** left on the stack (without its metatable: set when it is solved);
** returns the block's spline. */
spl_spline *lspl_new_spline (lua_State *L, const lspl_who *who, size_t n,
                             size_t d) {
  const size_t bytes = spl_size(n, d);
  lspline *ls;
  spl_spline *s;
  void *mem;
  if (bytes == 0) lspl_argfail(L, who->points, who->fname, "too many points");
  ls = (lspline *)lua_newuserdatauv(L, sizeof *ls, LSPL_NUV);  /* object first */
  ls->s = NULL;
  mem = lua_newuserdatauv(L, bytes, 0);
  spl_place(mem, bytes, n, d, &s, NULL);  /* cannot fail: size and alignment */
  lua_setiuservalue(L, -2, LSPL_UV_BLOCK);
  ls->s = s;
  return s;
}


/* A temporary array of doubles in a userdata left on the stack. */
double *lspl_scratch (lua_State *L, size_t count) {
  return (double *)lua_newuserdatauv(L, (count ? count : 1) * sizeof(double),
                                     0);
}


