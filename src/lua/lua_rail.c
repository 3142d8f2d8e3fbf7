/*
** lua_rail.c -- what an object on a rail needs: frames along the curve
** (s:frames, s:frame) with roll, up and closing, ribbons for road and rail
** meshes (s:ribbon), and a spline cut in two (s:split).
**
** A roll given as a table of angles becomes a 1-D spline over the curve's
** knots (C2, periodic on a closed curve) placed in a scratch userdata; a
** roll function is called at each frame's t before the frames are made,
** on a copy of the block taken first, so that the frames are those of the
** spline as it was when the method was called whatever the function does.
*/
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lua_binding.h"

static int is_closed (const spl_spline *s) {
  return spl_end_of(s, 0) == SPL_END_PERIODIC;
}


typedef lspl_rail rail;


/* A value as a message shows it: numbers and strings as themselves (NaN
** as nan), anything else by its type. */
static const char *shown (lua_State *L, int i) {
  if (lua_type(L, i) == LUA_TNUMBER) {
    const double x = (double)lua_tonumber(L, i);
    char buf[32];
    if (x != x) return "nan";
    snprintf(buf, sizeof buf, "%.14g", x);
    lua_pushstring(L, buf);  /* (void in Lua 5.1) */
    return lua_tostring(L, -1);
  }
  if (lua_type(L, i) == LUA_TSTRING) return lua_tostring(L, i);
  if (lua_type(L, i) == LUA_TBOOLEAN) return lua_toboolean(L, i) ? "true"
                                                                 : "false";
  return luaL_typename(L, i);
}


/* The direction at stack index v (3 finite numbers, not all zero) into
** out; errors named `name`, about input field, against argument arg. */
static void read_vec3 (lua_State *L, int v, double *out, int arg,
                       const char *fname, const char *field,
                       const char *name) {
  lspl_at at = {SPL_EARG, NULL, NULL, NULL, 0, 0, 0};
  double n = 0.0;
  int j;
  at.value = v = lua_absindex(L, v);
  at.field = field;
  at.subject = name;
  if (!lua_istable(L, v))
    lspl_fail_at(L, arg, fname, &at, "%s: a table of 3 numbers expected, got "
                 "%s", name, luaL_typename(L, v));
  if (lua_rawlen(L, v) != 3)
    lspl_fail_at(L, arg, fname, &at, "%s: 3 coordinates expected, got %d",
                 name, (int)lua_rawlen(L, v));
  for (j = 0; j < 3; j++) {  /* (few calls: read on every s:frame) */
    const int type = lua_rawgeti(L, v, j + 1);
    out[j] = (double)lua_tonumber(L, -1);
    if (type != LUA_TNUMBER || !isfinite(out[j])) {
      at.coordinate = j + 1;
      at.value = lua_gettop(L);
      lspl_fail_at(L, arg, fname, &at, "%s: coordinate %d is not a finite "
                   "number (%s)", name, j + 1, shown(L, -1));
    }
    n += fabs(out[j]);
  }
  lua_pop(L, 3);
  if (n == 0.0)
    lspl_fail_at(L, arg, fname, &at, "%s: the zero vector has no direction",
                 name);
}


/* The roll angles' own fit failed: its status's fields, about opts.roll. */
static void roll_fail (lua_State *L, int arg, const char *fname,
                       const spl_status *st) {
  const lspl_at at = lspl_at_status(st, "roll", "opts.roll");
  lspl_fail_at(L, arg, fname, &at, "opts.roll: %s", st->message);
}


/* A roll table of n angles (at index v) as a 1-D spline over s's knots,
** in a scratch block left on the stack. */
static const spl_spline *roll_spline (lua_State *L, int v,
                                      const spl_spline *s, int arg,
                                      const char *fname) {
  const size_t n = spl_count(s);
  const size_t bytes = spl_size(n, 1);
  spl_fit_opts fo;
  spl_spline *r;
  spl_status st;
  double *a, big = 0.0;
  size_t i;
  void *mem;
  v = lua_absindex(L, v);
  if (lua_rawlen(L, v) != n)
    lspl_argfail(L, arg, fname, "opts.roll: %d angles expected (one per "
                 "point), got %d", (int)n, (int)lua_rawlen(L, v));
  mem = lua_newuserdatauv(L, bytes, 0);
  if (spl_place(mem, bytes, n, 1, &r, &st) != SPL_OK)
    roll_fail(L, arg, fname, &st);
  a = spl_points_buffer(r);
  for (i = 0; i < n; i++) {
    lua_rawgeti(L, v, (lua_Integer)i + 1);
    a[i] = (double)lua_tonumber(L, -1);
    if (lua_type(L, -1) != LUA_TNUMBER)
      lspl_argfail(L, arg, fname, "opts.roll[%d]: number expected, got %s",
                   (int)i + 1, luaL_typename(L, -1));
    if (!isfinite(a[i]))
      lspl_argfail(L, arg, fname, "opts.roll[%d] is not finite (%s)",
                   (int)i + 1, shown(L, -1));
    lua_pop(L, 1);
    if (fabs(a[i]) > big) big = fabs(a[i]);
  }
  if (is_closed(s) && fabs(a[n - 1] - a[0]) > 64.0 * 2.2e-16 * big) {
    int top;
    lua_pushnumber(L, a[0]);
    lua_pushnumber(L, a[n - 1]);
    top = lua_gettop(L);
    lspl_argfail(L, arg, fname, "opts.roll: on a closed curve the last "
                 "angle equals the first (got %s and %s)", shown(L, top - 1),
                 shown(L, top));
  }
  spl_roll_opts(s, &fo);
  if (spl_solve(r, &fo, &st) != SPL_OK)
    roll_fail(L, arg, fname, &st);
  return r;
}


/* The frame options at index idx (a table, or none) into R. by: whether
** "by" is one of them (frames). */
static void read_rail (lua_State *L, int idx, const spl_spline *s, int by,
                       rail *R, const char *fname) {
  static const char *const keys[] = {"by", "normal", "roll", "up", "closed",
                                     "rotations", "rotations_at", NULL};
  const int arg = idx - 1;
  unsigned has;
  int v;
  R->arg = arg;
  if (lua_isnoneornil(L, idx)) return;
  if (!lua_istable(L, idx))
    lspl_argfail(L, arg, fname, "table of options expected, got %s",
                 luaL_typename(L, idx));
  /* bits of the options present, as in keys: by 1, normal 2, roll 4, ...;
  ** their values in the slots from v (lspl_opt_read), where they stay */
  has = lspl_opt_read(L, idx, by ? keys : keys + 1, arg, fname, &v);
  if (!by) {
    has <<= 1;
    v--;  /* slot v + i is the value of keys[i] either way */
  }
  R->has = has;
  if (has & 1u) {
    const char *m = lua_tostring(L, v);
    if (lua_type(L, v) != LUA_TSTRING
        || (strcmp(m, "t") != 0 && strcmp(m, "length") != 0))
      lspl_argfail(L, arg, fname, "opts.by: unknown mode '%s' (t or length)",
                   shown(L, v));
    R->by_t = m[0] == 't';
  }
  if (has & 2u) {
    read_vec3(L, v + 1, R->normal, arg, fname, "normal", "opts.normal");
    R->o.normal = R->normal;
  }
  if (has & 8u) {
    read_vec3(L, v + 3, R->up, arg, fname, "up", "opts.up");
    R->o.up = R->up;
  }
  if (has & 16u) {
    if (lua_type(L, v + 4) != LUA_TBOOLEAN)
      lspl_argfail(L, arg, fname, "opts.closed: boolean expected, got %s",
                   luaL_typename(L, v + 4));
    R->o.closed = lua_toboolean(L, v + 4) ? SPL_CLOSE_YES : SPL_CLOSE_NO;
  }
  if (!(has & 4u)) return;
  switch (lua_type(L, v + 2)) {  /* roll, kept in its slot */
    case LUA_TFUNCTION: R->roll_fn = v + 2; break;
    case LUA_TTABLE:
      R->o.roll = roll_spline(L, v + 2, s, arg, fname);  /* both stay */
      break;
    default: {
      const lspline *ls = lspl_testspline(L, v + 2);
      if (ls == NULL)
        lspl_argfail(L, arg, fname, "opts.roll: a table of %d angles (one "
                     "per point), a function of t or a 1-D spline expected, "
                     "got %s", (int)spl_count(s), luaL_typename(L, v + 2));
      R->o.roll = ls->s;  /* the spline object stays in its slot */
    }
  }
}


/* A failed frame call's error, with the names of the options. */
static int rail_error (lua_State *L, const rail *R, const char *fname,
                       const spl_status *st) {
  switch (st->field) {
    case SPL_FIELD_NORMAL:
      if (R->positional) return lspl_status_fail(L, 3, fname, st, NULL, NULL);
      return lspl_option_fail(L, R->arg, fname, st, "normal");
    case SPL_FIELD_UP: return lspl_option_fail(L, R->arg, fname, st, "up");
    case SPL_FIELD_ROLL: return lspl_option_fail(L, R->arg, fname, st, "roll");
    case SPL_FIELD_FRAMES:  /* a message that does not name opts.closed */
      return lspl_status_fail(L, R->arg, fname, st, "closed", "opts.closed");
    case SPL_FIELD_TOLERANCE:
      return lspl_status_fail(L, 2, fname, st, NULL, NULL);
    default: return lspl_status_fail(L, 1, fname, st, NULL, NULL);
  }
}


/* The roll function's angle at t (the function at stack index fn). */
static double call_roll (lua_State *L, int fn, double t, const char *fname,
                         int arg) {
  double a;
  lua_pushvalue(L, fn);
  lua_pushnumber(L, t);
  lua_call(L, 1, 1);
  a = (double)lua_tonumber(L, -1);
  if (lua_type(L, -1) != LUA_TNUMBER || !isfinite(a)) {
    const int top = lua_gettop(L) + 1;
    lua_pushnumber(L, t);
    lspl_argfail(L, arg, fname, "opts.roll function returned %s at t = %s, "
                 "expected a finite number", shown(L, top - 1), shown(L, top));
  }
  lua_pop(L, 1);
  return a;
}


/* A copy of the block of s, left on the stack: what the method reads
** while a roll function runs. */
static const spl_spline *snapshot (lua_State *L, const spl_spline *s) {
  const size_t bytes = spl_size(spl_count(s), spl_dim(s));
  void *mem = lua_newuserdatauv(L, bytes, 0);
  spl_spline *c;
  spl_copy(s, mem, bytes, &c, NULL);  /* a solved spline, room enough */
  return c;
}


/* 1 if frames of s with R close, so that they need the length table. */
static int need_lengths (const spl_spline *s, const rail *R) {
  return spl_dim(s) == 3 && is_closed(s) && R->o.up == NULL
         && R->o.closed != SPL_CLOSE_NO;
}


static void set_vec (lua_State *L, const char *k, const double *v, size_t d) {
  lspl_push_point(L, v, d);
  lua_setfield(L, -2, k);
}


/* The vector field k of the frame table at index t: the table already
** there, refilled, or a new one. */
static void fill_vec (lua_State *L, int t, const char *k, const double *v,
                      size_t d) {
  size_t j;
  if (lua_getfield(L, t, k) != LUA_TTABLE) {
    lua_pop(L, 1);
    set_vec(L, k, v, d);
    return;
  }
  for (j = 0; j < d; j++) {
    lua_pushnumber(L, v[j]);
    lua_rawseti(L, -2, (lua_Integer)j + 1);
  }
  lua_pop(L, 1);
}


/* The frame into the caller's table at index t: its t, and its vectors
** into the tables already there (new ones where there are none). */
static void fill_frame (lua_State *L, int t, const spl_pose *f, size_t d) {
  lua_pushvalue(L, t);
  lua_pushnumber(L, f->t);
  lua_setfield(L, -2, "t");
  fill_vec(L, -1, "point", f->point, d);
  fill_vec(L, -1, "tangent", f->tangent, d);
  fill_vec(L, -1, "normal", f->normal, d);
  if (d == 3) fill_vec(L, -1, "binormal", f->binormal, 3);
}


/* { t =, point =, tangent =, normal = [, binormal =] } */
static void push_frame (lua_State *L, const spl_pose *f, size_t d) {
  lua_createtable(L, 0, 5);
  lua_pushnumber(L, f->t);
  lua_setfield(L, -2, "t");
  set_vec(L, "point", f->point, d);
  set_vec(L, "tangent", f->tangent, d);
  set_vec(L, "normal", f->normal, d);
  if (d == 3) set_vec(L, "binormal", f->binormal, 3);
}


static void check_frame_dim (lua_State *L, const spl_spline *s,
                             const char *fname) {
  const size_t d = spl_dim(s);
  if (d != 2 && d != 3)
    lspl_argfail(L, 1, fname, "a curve of dimension %d has no "
                 "rotation-minimising frame (d = 2 or 3)", (int)d);
}


/* s:frames(m [, mode [, normal]]) or s:frames(m, opts) -> an array of m
** frames evenly spaced in arc length (or t) */
static int m_frames (lua_State *L) {
  const spl_spline *s = tospline(L, 1);
  const double *cum = NULL;
  double mm, *ts, *angles = NULL, t0, t1;
  const double *rq;
  spl_pose *out;
  spl_status st;
  size_t m, i, d;
  rail R;
  memset(&R, 0, sizeof R);
  lua_settop(L, 4);
  check_frame_dim(L, s, "frames");
  mm = (double)lua_tonumber(L, 2);
  if (!lua_isnumber(L, 2) || !(mm >= 2.0) || mm != floor(mm))
    return lspl_argfail(L, 1, "frames", "m must be >= 2, got %s",
                        lua_isnone(L, 2) ? "nil" : shown(L, 2));
  if (mm > 1e9) return lspl_argfail(L, 1, "frames", "m is too large (%s)",
                                    shown(L, 2));
  m = (size_t)mm;
  s = lspl_hold(L);  /* index 5 */
  d = spl_dim(s);
  if (lua_istable(L, 3)) read_rail(L, 3, s, 1, &R, "frames");
  else {
    if (!lua_isnil(L, 4)) {
      read_vec3(L, 4, R.normal, 3, "frames", "normal", "normal");
      R.o.normal = R.normal;
      R.positional = 1;
    }
    if (!lua_isnil(L, 3)) {
      const char *mode = lua_tostring(L, 3);
      if (lua_type(L, 3) != LUA_TSTRING
          || (strcmp(mode, "t") != 0 && strcmp(mode, "length") != 0))
        return lspl_argfail(L, 2, "frames", "unknown mode '%s' (t or length)",
                            shown(L, 3));
      R.by_t = mode[0] == 't';
    }
    R.arg = 2;
  }
  ts = lspl_scratch(L, m);
  if (!R.by_t || need_lengths(s, &R)) cum = lspl_length_table(L, 5, s, "frames");
  spl_domain(s, &t0, &t1);
  if (R.by_t)
    for (i = 0; i < m; i++)
      ts[i] = i + 1 == m ? t1 : t0 + (t1 - t0) * (double)i / (double)(m - 1);
  else if (spl_sample_length(s, cum, m, ts, NULL, &st) != SPL_OK)
    return lspl_status_fail(L, 1, "frames", &st, NULL, NULL);
  if (R.roll_fn) {  /* the user's code runs: on a copy from here on */
    s = snapshot(L, s);
    angles = lspl_scratch(L, m);
    for (i = 0; i < m; i++)
      angles[i] = call_roll(L, R.roll_fn, ts[i], "frames", R.arg);
    R.o.angles = angles;
  }
  out = (spl_pose *)lua_newuserdatauv(L, m * sizeof(spl_pose), 0);
  if (spl_frames(s, cum, ts, m, &R.o, out, &st) != SPL_OK)
    return rail_error(L, &R, "frames", &st);
  rq = lspl_rail_rotations(L, lua_istable(L, 3) ? 3 : 0, s, out, m, &R,
                           "frames");
  lua_createtable(L, (int)m, 0);
  for (i = 0; i < m; i++) {
    push_frame(L, out + i, d);
    if (rq) {  /* opts.rotations: the rotation too */
      lspl_push_point(L, rq + 4 * i, 4);
      lua_setfield(L, -2, "rotation");
    }
    lua_rawseti(L, -2, (lua_Integer)i + 1);
  }
  return 1;
}


/* s:frame(t [, opts [, out]]) -> the frame at t (t wraps on a closed
** curve): a new table, or out filled */
static int m_frame (lua_State *L) {
  const spl_spline *s;
  const double *cum = NULL, *table = NULL, *rq;
  double t, angle;
  spl_pose f;
  spl_status st;
  rail R;
  memset(&R, 0, sizeof R);
  s = tospline(L, 1);
  t = lspl_checknumber(L, 2, "frame");
  if (!lua_isnoneornil(L, 4) && !lua_istable(L, 4))
    return lspl_argfail(L, 3, "frame", "out: a table to fill expected, got "
                        "%s", luaL_typename(L, 4));
  check_frame_dim(L, s, "frame");
  lua_settop(L, 4);
  lua_getiuservalue(L, 1, LSPL_UV_BLOCK);  /* index 5: lspl_hold, whose
                                            check of self is done above */
  read_rail(L, 3, s, 0, &R, "frame");
  if (R.roll_fn) {  /* the function first; then the spline as it is */
    angle = call_roll(L, R.roll_fn, t, "frame", R.arg);
    R.o.angles = &angle;
    lua_settop(L, 4);
    s = lspl_hold(L);
    R.o.roll = NULL;  /* (a function, not a table) */
  }
  if (need_lengths(s, &R)) cum = lspl_length_table(L, 5, s, "frame");
  if (spl_dim(s) == 3 && R.o.up == NULL) {
    if (R.o.normal == NULL)
      table = lspl_cached(L, 5, s, LSPL_CACHE_FRAMES,
                          spl_frame_table_size(spl_count(s)),
                          lspl_fill_frame_table, "frame");
    else {
      double *tb = lspl_scratch(L, spl_frame_table_size(spl_count(s)));
      if (spl_frame_table(s, &R.o, tb, &st) != SPL_OK)
        return rail_error(L, &R, "frame", &st);
      table = tb;
    }
  }
  if (spl_frame(s, cum, table, t, &R.o, &f, &st) != SPL_OK)
    return rail_error(L, &R, "frame", &st);
  rq = lspl_rail_rotations(L, 3, s, &f, 1, &R, "frame");
  if (lua_isnil(L, 4)) push_frame(L, &f, spl_dim(s));
  else fill_frame(L, 4, &f, spl_dim(s));
  if (rq) {
    lspl_push_point(L, rq, 4);
    lua_setfield(L, -2, "rotation");
  }
  return 1;
}


/* s:ribbon(width, tol [, opts]) -> left, right, ts: the edges of a ribbon
** width wide along the frames, at the points of the curve flattened to
** tol */
static int m_ribbon (lua_State *L) {
  const spl_spline *s = tospline(L, 1);
  const double width = lspl_checknumber(L, 2, "ribbon");
  const double *cum = NULL;
  double tol, *ts, *left, *right;
  size_t count, d;
  spl_status st;
  rail R;
  memset(&R, 0, sizeof R);
  lua_settop(L, 4);
  check_frame_dim(L, s, "ribbon");
  if (!lua_isnumber(L, 3))
    return lspl_argfail(L, 2, "ribbon", "tolerance must be a positive "
                        "number, got %s", shown(L, 3));
  tol = (double)lua_tonumber(L, 3);
  s = lspl_hold(L);  /* index 5 */
  d = spl_dim(s);
  read_rail(L, 4, s, 0, &R, "ribbon");
  lspl_rail_rotations(L, 4, s, NULL, 0, &R, "ribbon");  /* refused */
  if (need_lengths(s, &R)) cum = lspl_length_table(L, 5, s, "ribbon");
  if (spl_ribbon(s, cum, width, tol, &R.o, NULL, NULL, NULL, 0, &count, &st)
      != SPL_OK)
    return rail_error(L, &R, "ribbon", &st);
  ts = lspl_scratch(L, count * (1 + 2 * d));
  left = ts + count;
  right = left + count * d;
  if (R.roll_fn) {  /* the user's code runs: on a copy from here on */
    double *angles = lspl_scratch(L, count);
    size_t i;
    spl_flatten(s, tol, ts, NULL, count, &count, NULL);
    s = snapshot(L, s);
    for (i = 0; i < count; i++)
      angles[i] = call_roll(L, R.roll_fn, ts[i], "ribbon", R.arg);
    R.o.angles = angles;
  }
  if (spl_ribbon(s, cum, width, tol, &R.o, ts, left, right, count, &count,
                 &st) != SPL_OK)
    return rail_error(L, &R, "ribbon", &st);
  lspl_push_points(L, left, count, d);
  lspl_push_points(L, right, count, d);
  lspl_push_points(L, ts, count, 1);
  return 3;
}


/* The object at idx adopts s (in its block), its label from the recipe. */
static void finish_object (lua_State *L, int idx, spl_spline *s) {
  spl_fit_opts fo;
  ((lspline *)lua_touserdata(L, idx))->s = s;
  spl_recipe(s, &fo);
  lspl_set_label(L, idx, &fo);
  lua_pushvalue(L, idx);
  luaL_setmetatable(L, SPLINE_T);
  lua_pop(L, 1);
}


/* s:split(t) -> left, right: two splines tracing exactly the curve before
** and after t (user knots and given tangents) */
static int m_split (lua_State *L) {
  const spl_spline *s = tospline(L, 1);
  spl_spline *l, *r;
  size_t bl, br;
  spl_status st;
  void *ml, *mr;
  double t;
  int lo;
  lua_settop(L, 2);
  if (!lua_isnumber(L, 2)) {
    double t0, t1;
    spl_domain(s, &t0, &t1);
    lua_pushnumber(L, t0);
    lua_pushnumber(L, t1);
    return lspl_argfail(L, 1, "split", "t must lie inside the domain (%s, "
                        "%s), got %s", shown(L, 3), shown(L, 4),
                        lua_isnil(L, 2) ? "nil" : shown(L, 2));
  }
  t = (double)lua_tonumber(L, 2);
  lua_pushnil(L);
  lua_replace(L, 2);  /* (the labels read no options from here) */
  s = lspl_hold(L);  /* index 3 */
  if (spl_split_size(s, t, &bl, &br, &st) != SPL_OK)
    return lspl_status_fail(L, 1, "split", &st, NULL, NULL);
  ml = lspl_new_object(L, bl);
  lo = lua_gettop(L);
  mr = lspl_new_object(L, br);
  if (spl_split(s, t, ml, bl, mr, br, &l, &r, &st) != SPL_OK)
    return lspl_status_fail(L, 1, "split", &st, NULL, NULL);
  finish_object(L, lo, l);
  finish_object(L, lo + 1, r);
  return 2;
}


/* What a sweep (lua_sweep.c) reads and raises as frames and ribbons do. */
void lspl_read_rail (lua_State *L, int idx, const spl_spline *s, rail *R,
                     const char *fname) {
  read_rail(L, idx, s, 0, R, fname);
}

int lspl_rail_error (lua_State *L, const rail *R, const char *fname,
                     const spl_status *st) {
  return rail_error(L, R, fname, st);
}

double lspl_call_roll (lua_State *L, int fn, double t, const char *fname,
                       int arg) {
  return call_roll(L, fn, t, fname, arg);
}

const spl_spline *lspl_snapshot (lua_State *L, const spl_spline *s) {
  return snapshot(L, s);
}


const luaL_Reg lspl_rail_methods[] = {
  {"frames", m_frames},
  {"frame", m_frame},
  {"ribbon", m_ribbon},
  {"split", m_split},
  {NULL, NULL}
};
