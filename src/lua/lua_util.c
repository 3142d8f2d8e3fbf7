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

/* The spline object at index i, or NULL: either metatable. */
lspline *lspl_testspline (lua_State *L, int i) {
  lspline *ls = (lspline *)luaL_testudata(L, i, SPLINE_T);
  return ls ? ls : (lspline *)luaL_testudata(L, i, SPLINE_SCRIPTED_T);
}


/* The spline object at index i, or lauxlib's error for the wrong type. */
lspline *lspl_checkspline (lua_State *L, int i) {
  lspline *ls = lspl_testspline(L, i);
  if (ls == NULL)
    luaL_argerror(L, i, lua_pushfstring(L, "spline expected, got %s",
                                        luaL_typename(L, i)));
  return ls;
}


/* The spline of the object at index 1, its block pushed on the stack: so
** anchored, the block outlives any edit that Lua code run during this call
** makes (a finalizer in a collection an allocation starts, say), and the
** call reads one consistent spline. */
const spl_spline *lspl_hold (lua_State *L) {
  const lspline *ls = tolspline(L, 1);
  lua_getiuservalue(L, 1, LSPL_UV_BLOCK);
  return ls->s;
}


/* 1 if the running function has a spline object or an array as its first
** argument: a method, whose arguments lauxlib counts after self. */
static int has_self (lua_State *L) {
  return lspl_testspline(L, 1) != NULL
         || luaL_testudata(L, 1, SPLINE_ARRAY_T) != NULL;
}


/* 1 if a method was called as a plain function, s.set(s, k, p): lauxlib
** then counts self among the arguments. A call Lua cannot name (a tail
** call under LuaJIT, a pcall) counts as s:set(k, p), the usual form. */
static int plain_call (lua_State *L) {
  lua_Debug ar;
  if (!has_self(L) || !lua_getstack(L, 0, &ar) || !lua_getinfo(L, "n", &ar))
    return 0;
  return ar.namewhat != NULL && ar.namewhat[0] != '\0'
         && strcmp(ar.namewhat, "method") != 0;
}


/* "file:line: bad argument #arg to 'fname' (message)", the shape of every
** error the binding raises, so that a message names argument and index and
** points at the caller's line, as luaL_argerror's do. arg counts as in
** s:method(...): the first argument after self is #1 (one more when the
** method was called as s.method(s, ...)). */
int lspl_argfail (lua_State *L, int arg, const char *fname,
                    const char *fmt, ...) {
  va_list ap;
  if (plain_call(L)) arg++;
  luaL_where(L, 1);
  va_start(ap, fmt);
  lua_pushfstring(L, "bad argument #%d to '%s' (", arg, fname);
  lua_pushvfstring(L, fmt, ap);
  lua_pushliteral(L, ")");
  lua_concat(L, 4);
  va_end(ap);
  return lua_error(L);
}


/* The argument at stack index idx as lspl_argfail counts it. */
static int arg_at (lua_State *L, int idx) {
  return has_self(L) ? idx - 1 : idx;
}


/* The number at idx, or what luaL_checknumber accepts (a numeric string),
** or an error naming the argument. */
double lspl_checknumber (lua_State *L, int idx, const char *fname) {
  if (!lua_isnumber(L, idx))
    lspl_argfail(L, arg_at(L, idx), fname, "number expected, got %s",
                 luaL_typename(L, idx));
  return (double)lua_tonumber(L, idx);
}


double lspl_optnumber (lua_State *L, int idx, double def, const char *fname) {
  return lua_isnoneornil(L, idx) ? def : lspl_checknumber(L, idx, fname);
}


/* An integer argument, as luaL_checkinteger takes it: an integral float
** (2.0) or numeric string counts. */
lua_Integer lspl_checkinteger (lua_State *L, int idx, const char *fname) {
  double v;
  if (!lua_isnumber(L, idx))
    lspl_argfail(L, arg_at(L, idx), fname, "integer expected, got %s",
                 luaL_typename(L, idx));
#if LUA_VERSION_NUM >= 503
  if (lua_isinteger(L, idx)) return lua_tointeger(L, idx);
#endif
  v = (double)lua_tonumber(L, idx);
  if (!(v == floor(v)) || !(fabs(v) < 9.2e18))
    lspl_argfail(L, arg_at(L, idx), fname, "integer expected, got "
                 "non-integer number");
  return (lua_Integer)v;
}


lua_Integer lspl_optinteger (lua_State *L, int idx, lua_Integer def,
                             const char *fname) {
  return lua_isnoneornil(L, idx) ? def : lspl_checkinteger(L, idx, fname);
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



/* The edit distance of a and b (insertions, deletions, substitutions),
** for names of up to 31 characters; 99 beyond. */
static int distance (const char *a, const char *b) {
  int row[32], i, j;
  const int la = (int)strlen(a), lb = (int)strlen(b);
  if (la > 31 || lb > 31) return 99;
  for (j = 0; j <= lb; j++) row[j] = j;
  for (i = 1; i <= la; i++) {
    int diag = row[0];
    row[0] = i;
    for (j = 1; j <= lb; j++) {
      const int up = row[j];
      int best = diag + (a[i - 1] != b[j - 1]);
      if (up + 1 < best) best = up + 1;
      if (row[j - 1] + 1 < best) best = row[j - 1] + 1;
      row[j] = best;
      diag = up;
    }
  }
  return row[lb];
}


/* The known name closest to key, if it is close enough to be a typo (or
** key begins it), else NULL. */
static const char *closest_name (const char *key, const char *const known[]) {
  const char *best = NULL;
  int i, bd = 3;
  for (i = 0; known[i]; i++) {
    const int dist = distance(key, known[i]);
    if (dist < bd || (best == NULL && strlen(key) >= 3
                      && strncmp(key, known[i], strlen(key)) == 0)) {
      best = known[i];
      if (dist < bd) bd = dist;
    }
  }
  return best;
}


/* The known names a user may give (not the Lua layer's own, which begin
** with '_'), in alphabetical order and comma-separated, pushed. */
static void push_known (lua_State *L, const char *const known[]) {
  const char *sorted[32];
  luaL_Buffer b;
  int n = 0, i, j;
  for (i = 0; known[i] && n < 32; i++) {
    if (known[i][0] == '_') continue;
    for (j = n; j > 0 && strcmp(sorted[j - 1], known[i]) > 0; j--)
      sorted[j] = sorted[j - 1];  /* insertion: a dozen names at most */
    sorted[j] = known[i];
    n++;
  }
  luaL_buffinit(L, &b);
  for (i = 0; i < n; i++) {
    if (i > 0) luaL_addstring(&b, ", ");
    luaL_addstring(&b, sorted[i]);
  }
  luaL_pushresult(&b);
}


/* Every key of the table at index t (read raw) must be one of known: an
** error names the first that is not, as "<what> 'key'" with the closest
** known name when one is near, else with the list of them, against
** argument arg of fname. */
void lspl_check_keys (lua_State *L, int t, const char *const known[],
                      int arg, const char *fname, const char *what) {
  t = lua_absindex(L, t);
  lua_pushnil(L);
  while (lua_next(L, t)) {
    lua_pop(L, 1);  /* the value */
    if (lua_type(L, -1) == LUA_TSTRING) {
      const char *key = lua_tostring(L, -1), *near;
      if (lspl_find_name(key, known) >= 0) continue;
      near = closest_name(key, known);
      if (near)
        lspl_argfail(L, arg, fname, "%s '%s' (did you mean '%s'?)", what, key,
                     near);
      push_known(L, known);
      lspl_argfail(L, arg, fname, "%s '%s' (known: %s)", what, key,
                   lua_tostring(L, -1));
    }
    {  /* a key that is not a name: shown as [1], or as its type */
      const char *shown = luaL_typename(L, -1), *names;
      if (lua_type(L, -1) == LUA_TNUMBER) {
        lua_pushvalue(L, -1);
        shown = lua_tostring(L, -1);  /* the copy, kept on the stack */
      }
      push_known(L, known);
      names = lua_tostring(L, -1);
      lspl_argfail(L, arg, fname, "%s [%s] (keys are names: %s)", what, shown,
                   names);
    }
  }
}


/* t[k] pushed, read raw (user tables are data: no __index runs), and its
** type. */
int lspl_rawfield (lua_State *L, int t, const char *k) {
  t = lua_absindex(L, t);
  lua_pushstring(L, k);
  lua_rawget(L, t);
  return lua_type(L, -1);
}


/* The index of name in a NULL-terminated list, or -1. */
int lspl_find_name (const char *name, const char *const list[]) {
  int i;
  for (i = 0; list[i]; i++)
    if (strcmp(list[i], name) == 0) return i;
  return -1;
}


/* A new spline object (no spline yet, a zeroed cursor, no edits) and its
** block of bytes in its first user value, the object left on the stack
** (no metatable yet); returns the block's memory. */
void *lspl_new_object (lua_State *L, size_t bytes) {
  lspline *ls = (lspline *)lua_newuserdatauv(L, sizeof *ls, LSPL_NUV);
  void *mem;
  ls->s = NULL;
  ls->cur.seg = 0;
  ls->edits = 0;
  mem = lua_newuserdatauv(L, bytes, LSPL_BLOCK_NUV);
  lua_setiuservalue(L, -2, LSPL_UV_BLOCK);
  return mem;
}


/* A new spline object with an empty block for n points of dimension d,
** left on the stack (no metatable yet); returns the block's spline, placed
** at the start of the block. */
spl_spline *lspl_new_spline (lua_State *L, const lspl_who *who, size_t n,
                             size_t d) {
  const size_t bytes = spl_size(n, d);
  spl_spline *s;
  void *mem;
  if (bytes == 0) lspl_argfail(L, who->points, who->fname, "too many points");
  mem = lspl_new_object(L, bytes);
  spl_place(mem, bytes, n, d, &s, NULL);  /* cannot fail: size and alignment */
  ((lspline *)lua_touserdata(L, -1))->s = s;
  return s;
}


/* A temporary array of doubles in a userdata left on the stack. */
double *lspl_scratch (lua_State *L, size_t count) {
  return (double *)lua_newuserdatauv(L, (count ? count : 1) * sizeof(double),
                                     0);
}


