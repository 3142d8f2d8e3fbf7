/*
** lua_quat.c -- spline.quat: the quaternion helpers of the core
** (spl_quat_*) on tables, quaternions {x, y, z, w} (scalar last),
** vectors {x, y, z}, matrices as three rows or nine numbers (row-major).
** The rotation helpers (rotate, slerp, to_matrix) normalise the
** quaternions they read, as rotation keys are; mul and inverse are the
** algebra's, on any quaternion.
*/
#include <math.h>
#include <string.h>

#include "lua_binding.h"


/* A quaternion argument, normalised: errors name it. */
static void read_quat (lua_State *L, int idx, double *q, const char *fname,
                       const char *name) {
  spl_status st;
  lspl_read_point(L, idx, 4, q, idx, fname, name, 0);
  if (spl_quat_normalize(q, q, &st) != SPL_OK)
    lspl_argfail(L, idx, fname, "%s: %s", name, st.message);
}


/* Four finite numbers, not all zero, as they are; *norm their norm. */
static void read_plain (lua_State *L, int idx, double *q, double *norm,
                        const char *fname, const char *name) {
  double u[4], big = 0, s = 0;
  int i;
  read_quat(L, idx, u, fname, name);  /* checks finite and nonzero */
  lspl_read_point(L, idx, 4, q, idx, fname, name, 0);
  for (i = 0; i < 4; i++) big = fmax(big, fabs(q[i]));
  for (i = 0; i < 4; i++) s += (q[i] / big) * (q[i] / big);
  *norm = big * sqrt(s);
}


static int q_mul (lua_State *L) {
  double a[4], b[4], c[4], na, nb;
  read_plain(L, 1, a, &na, "mul", "a");
  read_plain(L, 2, b, &nb, "mul", "b");
  spl_quat_mul(a, b, c);
  lspl_push_point(L, c, 4);
  return 1;
}


/* conj(q) / |q|^2, as conj(q / |q|) / |q| (no overflow in |q|^2) */
static int q_inverse (lua_State *L) {
  double q[4], r[4], n;
  int i;
  read_plain(L, 1, q, &n, "inverse", "q");
  for (i = 0; i < 4; i++) q[i] /= n;
  spl_quat_inverse(q, r);
  for (i = 0; i < 4; i++) r[i] /= n;
  lspl_push_point(L, r, 4);
  return 1;
}


static int q_normalize (lua_State *L) {
  double q[4];
  read_quat(L, 1, q, "normalize", "q");
  lspl_push_point(L, q, 4);
  return 1;
}


static int q_rotate (lua_State *L) {
  double q[4], v[3], r[3];
  read_quat(L, 1, q, "rotate", "q");
  lspl_read_point(L, 2, 3, v, 2, "rotate", "v", 0);
  spl_quat_rotate(q, v, r);
  lspl_push_point(L, r, 3);
  return 1;
}


static int q_slerp (lua_State *L) {
  double a[4], b[4], c[4];
  double h;
  read_quat(L, 1, a, "slerp", "a");
  read_quat(L, 2, b, "slerp", "b");
  h = lspl_checknumber(L, 3, "slerp");
  spl_quat_slerp(a, b, h, c);
  lspl_push_point(L, c, 4);
  return 1;
}


/* quat.to_matrix(q [, "flat"]) */
static int q_to_matrix (lua_State *L) {
  double q[4], m[9];
  read_quat(L, 1, q, "to_matrix", "q");
  spl_quat_to_matrix(q, m);
  lspl_push_matrix(L, m, lspl_want_flat(L, 2, 2, "to_matrix"));
  return 1;
}


/* quat.from_matrix(m): three rows of three numbers, or nine numbers */
static int q_from_matrix (lua_State *L) {
  double m[9], q[4];
  spl_status st;
  int i;
  if (lua_istable(L, 1) && lua_rawlen(L, 1) == 3) {
    for (i = 0; i < 3; i++) {
      lua_rawgeti(L, 1, i + 1);
      lspl_read_point(L, -1, 3, m + 3 * i, 1, "from_matrix", "row %d", i + 1);
      lua_pop(L, 1);
    }
  } else {
    lspl_read_point(L, 1, 9, m, 1, "from_matrix", "the matrix (3 rows, or "
                    "9 numbers)", 0);
  }
  if (spl_quat_from_matrix(m, q, &st) != SPL_OK)
    lspl_status_fail(L, 1, "from_matrix", &st, NULL, NULL);
  lspl_push_point(L, q, 4);
  return 1;
}


static int q_from_axis_angle (lua_State *L) {
  double axis[3], q[4], angle;
  spl_status st;
  lspl_read_point(L, 1, 3, axis, 1, "from_axis_angle", "axis", 0);
  angle = lspl_checknumber(L, 2, "from_axis_angle");
  if (spl_quat_from_axis_angle(axis, angle, q, &st) != SPL_OK)
    lspl_argfail(L, st.code == SPL_ENONFINITE && st.coord == SPL_NO_COORD
                 ? 2 : 1,
                 "from_axis_angle", "%s", st.message);
  lspl_push_point(L, q, 4);
  return 1;
}


/* quat.from_euler(seq, angles): angles a table of #seq numbers (or one
** number for a one-axis sequence) */
static int q_from_euler (lua_State *L) {
  const char *seq;
  double a[3] = { 0, 0, 0 }, q[4];
  spl_status st;
  size_t len;
  if (lua_type(L, 1) != LUA_TSTRING)
    lspl_argfail(L, 1, "from_euler", "sequence string expected, got %s",
                 luaL_typename(L, 1));
  seq = lua_tolstring(L, 1, &len);
  if (strlen(seq) != len)  /* a zero byte inside: no axis of any sequence */
    lspl_argfail(L, 1, "from_euler", "unknown Euler sequence (a zero byte "
                 "in it)");
  if (spl_quat_from_euler(seq, a, q, &st) != SPL_OK
      && st.field == SPL_FIELD_SEQUENCE)  /* before reading len angles */
    lspl_status_fail(L, 1, "from_euler", &st, NULL, NULL);
  if (len == 1 && lua_type(L, 2) == LUA_TNUMBER)
    a[0] = (double)lua_tonumber(L, 2);
  else
    lspl_read_point(L, 2, len, a, 2, "from_euler", "angles", 0);
  if (spl_quat_from_euler(seq, a, q, &st) != SPL_OK)
    lspl_status_fail(L, 2, "from_euler", &st, NULL, NULL);
  lspl_push_point(L, q, 4);
  return 1;
}


static const luaL_Reg quat_functions[] = {
  {"mul", q_mul},
  {"inverse", q_inverse},
  {"normalize", q_normalize},
  {"rotate", q_rotate},
  {"slerp", q_slerp},
  {"to_matrix", q_to_matrix},
  {"from_matrix", q_from_matrix},
  {"from_axis_angle", q_from_axis_angle},
  {"from_euler", q_from_euler},
  {NULL, NULL}
};


/* core.quat, into the module table on top. */
void lspl_open_quat (lua_State *L) {
  lua_newtable(L);
  luaL_setfuncs(L, quat_functions, 0);
  lua_setfield(L, -2, "quat");
}
