/*
** lua_edit.c -- edits of a spline object: s:set(k, p), s:insert(k, p [,
** extra]), s:remove(k), s:append(p [, extra]), each returning s; extra =
** {knot = t, tangent = v} where the spline uses the user's knots or
** tangents. The positions an edit takes are the core's (spl_edit_range).
** An edit that changes n builds a new block and swaps it in only on
** success.
**
** Edits of scripted fits belong to the Lua layer (lua/spline/edit.lua):
** it checks the arguments with core.check_edit (the same checks, raising
** the same errors), refits in Lua and hands the fresh spline to
** core.adopt. Nothing here calls Lua.
*/
#include <math.h>
#include <string.h>

#include "lua_binding.h"


/* An edit's arguments, read and checked. Stack: 1 the spline, then k (but
** for append), the point, extra; temporaries above them. */
typedef struct edit_args {
  const char *fname;   /* "set", "insert", "remove", "append" */
  spl_edit_op op;
  int karg, parg;      /* stack indices of k and p (0: none) */
  lua_Integer k;       /* 1-based */
  double *p;
  double knot;         /* NaN when not given */
  const double *tangent;
} edit_args;


/* The 1-based range of positions of op on s, or the core's refusal (too
** few points to remove one) raised against argument arg of fname. */
static void edit_range (lua_State *L, const spl_spline *s, spl_edit_op op,
                        int arg, const char *fname, lua_Integer *lo,
                        lua_Integer *hi) {
  size_t a, b;
  spl_status st;
  if (spl_edit_range(s, op, &a, &b, &st) != SPL_OK)
    lspl_status_fail(L, arg, fname, &st, NULL, NULL);
  *lo = (lua_Integer)a + 1;
  *hi = (lua_Integer)b + 1;
}


static lua_Integer check_position (lua_State *L, const spl_spline *s,
                                   const edit_args *a) {
  const int arg = a->karg;
  const lua_Integer k = lspl_checkinteger(L, arg, a->fname);
  lua_Integer lo, hi;
  edit_range(L, s, a->op, arg - 1, a->fname, &lo, &hi);
  if (k < lo || k > hi)
    lspl_argfail(L, arg - 1, a->fname, "position %d out of range %d..%d",
                 (int)k, (int)lo, (int)hi);
  return k;
}


/* extra.knot and extra.tangent of an insert (NaN and NULL when absent). */
static void read_extra (lua_State *L, int extra, const char *fname, size_t d,
                        double *knot, const double **tangent) {
  *knot = NAN;
  *tangent = NULL;
  if (lua_isnoneornil(L, extra)) return;
  static const char *const keys[] = {"knot", "tangent", NULL};
  if (!lua_istable(L, extra))
    lspl_argfail(L, extra - 1, fname, "table {knot = t, tangent = v} "
                 "expected, got %s", luaL_typename(L, extra));
  lspl_check_keys(L, extra, keys, extra - 1, fname, "unknown key");
  if (lspl_rawfield(L, extra, "knot") != LUA_TNIL) {
    if (lua_type(L, -1) != LUA_TNUMBER)
      lspl_argfail(L, extra - 1, fname, "knot: number expected, got %s",
              luaL_typename(L, -1));
    *knot = (double)lua_tonumber(L, -1);
  }
  lua_pop(L, 1);
  if (lspl_rawfield(L, extra, "tangent") != LUA_TNIL) {
    double *v = lspl_scratch(L, d);
    lua_insert(L, -2);
    lspl_read_point(L, -1, d, v, extra - 1, fname, "tangent", 0);
    *tangent = v;
  }
  lua_pop(L, 1);
}


/* The arguments of edit fname of the spline at index 1, checked as the
** core will not: their Lua types, the position's range. */
static void read_edit (lua_State *L, const char *fname, edit_args *a) {
  const spl_spline *s = tospline(L, 1);
  const size_t d = spl_dim(s);
  a->fname = fname;
  a->op = fname[0] == 's' ? SPL_EDIT_SET
        : fname[0] == 'r' ? SPL_EDIT_REMOVE : SPL_EDIT_INSERT;
  a->karg = fname[0] == 'a' ? 0 : 2;  /* append: the last position */
  a->parg = a->op == SPL_EDIT_REMOVE ? 0 : a->karg ? a->karg + 1 : 2;
  a->p = NULL;
  a->knot = NAN;
  a->tangent = NULL;
  lua_settop(L, a->op == SPL_EDIT_INSERT ? a->parg + 1 : a->parg ? a->parg : 2);
  if (a->op == SPL_EDIT_REMOVE && spl_size(spl_count(s) - 1, d) == 0)
    lspl_argfail(L, 1, fname, "a spline needs at least 2 points");
  if (a->karg) a->k = check_position(L, s, a);
  else {
    lua_Integer lo;
    edit_range(L, s, SPL_EDIT_INSERT, 1, fname, &lo, &a->k);
  }
  if (a->parg) {
    a->p = lspl_scratch(L, d);
    lspl_read_point(L, a->parg, d, a->p, a->parg - 1, fname, "point", 0);
  }
  if (a->op == SPL_EDIT_INSERT)
    read_extra(L, a->parg + 1, fname, d, &a->knot, &a->tangent);
}


/* A failed edit: the core's message against the argument it is about. */
static int edit_error (lua_State *L, const edit_args *a,
                       const spl_status *st) {
  int arg = a->parg ? a->parg - 1 : 1;  /* what the new point caused */
  if (st->field == SPL_FIELD_POSITION) arg = a->karg ? a->karg - 1 : 1;
  else if (st->field == SPL_FIELD_KNOT || st->field == SPL_FIELD_TANGENT)
    arg = a->parg;  /* extra */
  return lspl_status_fail(L, arg, a->fname, st, NULL, NULL);
}


/* Swap a new block (at index blk) into the object at index 1. */
static void adopt_block (lua_State *L, int blk, spl_spline *s) {
  lua_pushvalue(L, blk);
  lua_setiuservalue(L, 1, LSPL_UV_BLOCK);
  tolspline(L, 1)->s = s;
  tolspline(L, 1)->edits++;
  lspl_forget_caches(L, 1);
}


/* 1 when this runs inside a collection, a finalizer's code (the collector
** stops itself while one runs; a host may also have stopped it): a set
** then writes a new block, so that the call the collection interrupted,
** which holds the old block, keeps reading it unchanged. */
static int in_collection (lua_State *L) {
#if LUA_VERSION_NUM >= 502
  return !lua_gc(L, LUA_GCISRUNNING, 0);
#else
  (void)L;
  return 0;
#endif
}


/* A new block for the edit, pushed, and the spline it edits: the current
** one after the allocation (a finalizer run by it may have edited the
** spline; then the edit applies to that, and nothing is lost). */
static void *new_block (lua_State *L, const edit_args *a, spl_spline **s,
                        size_t *bytes) {
  int tries;
  for (tries = 0; tries < 8; tries++) {
    const size_t n = spl_count(*s = tospline(L, 1)), d = spl_dim(*s);
    void *mem;
    *bytes = spl_size(a->op == SPL_EDIT_INSERT ? n + 1
                      : a->op == SPL_EDIT_REMOVE ? n - 1 : n, d);
    if (*bytes == 0)  /* (read_edit has refused a remove of 2 points) */
      lspl_argfail(L, 1, a->fname, "too many points");
    mem = lua_newuserdatauv(L, *bytes, LSPL_BLOCK_NUV);
    if (tospline(L, 1) == *s) return mem;
    lua_pop(L, 1);
  }
  lspl_argfail(L, 1, a->fname, "the spline keeps changing during this edit");
  return NULL;
}


/* The edit, its arguments read: a set in place (no Lua code can run before
** it is done), anything else into a new block swapped in on success. */
static int apply_edit (lua_State *L, const edit_args *a) {
  const size_t k = (size_t)a->k - 1;
  spl_spline *s, *out;
  size_t bytes;
  spl_status st;
  spl_code rc;
  void *mem;
  if (a->op == SPL_EDIT_SET && !in_collection(L)) {
    s = tospline(L, 1);
    tolspline(L, 1)->edits++;
    lspl_forget_caches(L, 1);  /* (a failed set leaves s as it was) */
    if (spl_set_point(s, k, a->p, &st) != SPL_OK) return edit_error(L, a, &st);
    lua_settop(L, 1);
    return 1;
  }
  mem = new_block(L, a, &s, &bytes);
  if (a->op == SPL_EDIT_SET) {  /* a copy, then the set */
    rc = spl_copy(s, mem, bytes, &out, &st);
    if (rc == SPL_OK) rc = spl_set_point(out, k, a->p, &st);
  }
  else if (a->op == SPL_EDIT_INSERT)
    rc = spl_insert_into(s, k, a->p, a->knot, a->tangent, mem, bytes, &out,
                         &st);
  else
    rc = spl_remove_into(s, k, mem, bytes, &out, &st);
  if (rc != SPL_OK) return edit_error(L, a, &st);
  adopt_block(L, lua_gettop(L), out);
  lua_settop(L, 1);
  return 1;
}


static int edit (lua_State *L, const char *fname) {
  edit_args a;
  read_edit(L, fname, &a);
  return apply_edit(L, &a);
}

static int m_set (lua_State *L) { return edit(L, "set"); }
static int m_insert (lua_State *L) { return edit(L, "insert"); }
static int m_remove (lua_State *L) { return edit(L, "remove"); }
static int m_append (lua_State *L) { return edit(L, "append"); }


/* core.check_edit(fname, s, ...): the checks s:fname(...) makes of its
** arguments, raising the same errors; returns the 1-based position. For
** the Lua layer's scripted edits. */
static int l_check_edit (lua_State *L) {
  static const char *const names[] = {"set", "insert", "remove", "append",
                                      NULL};
  const char *fname = names[luaL_checkoption(L, 1, NULL, names)];
  edit_args a;
  lua_remove(L, 1);
  read_edit(L, fname, &a);
  lua_pushinteger(L, a.k);
  return 1;
}


/* core.adopt(s, other): s takes other's block and description (the fresh
** fit of a scripted edit, made by the Lua layer), keeping its identity. */
static int l_adopt (lua_State *L) {
  lspline *dst = tolspline(L, 1), *src = tolspline(L, 2);
  lua_getiuservalue(L, 2, LSPL_UV_LABEL);
  lua_setiuservalue(L, 1, LSPL_UV_LABEL);
  lua_getiuservalue(L, 2, LSPL_UV_BLOCK);
  lua_setiuservalue(L, 1, LSPL_UV_BLOCK);
  dst->s = src->s;
  dst->edits++;
  lspl_forget_caches(L, 1);
  return 0;
}


const luaL_Reg lspl_edit_methods[] = {
  {"set", m_set},
  {"insert", m_insert},
  {"remove", m_remove},
  {"append", m_append},
  {NULL, NULL}
};

const luaL_Reg lspl_edit_functions[] = {
  {"check_edit", l_check_edit},
  {"adopt", l_adopt},
  {NULL, NULL}
};
