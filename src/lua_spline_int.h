/*
** lua_spline_int.h -- what the binding's files share (module spline.core).
** Nothing here is installed or API.
*/
#ifndef LUA_SPLINE_INT_H
#define LUA_SPLINE_INT_H

#include <stddef.h>

#include "lua.h"
#include "lauxlib.h"

#include "lua_compat.h"
#include "spline.h"

#define SPLINE_T "spline"  /* the metatable's name, seen in messages */

typedef struct lspline {
  spl_spline *s;  /* inside the block kept as user value 2 */
} lspline;

#define tolspline(L, i) ((lspline *)luaL_checkudata(L, i, SPLINE_T))
#define tospline(L, i) (tolspline(L, i)->s)

#define SPLINE_ARRAY_T "spline.array"

/* spline.array: m points of dimension d, row-major, in the userdata. */
typedef struct lspl_array {
  size_t m, d;
  double v[];
} lspl_array;

/* lua_util.c */
int lspl_argfail (lua_State *L, int arg, const char *fname, const char *fmt,
                  ...);
double lspl_number_at (lua_State *L, int t, lua_Integer i, int arg,
                       const char *fname, const char *what);
void lspl_read_point (lua_State *L, int v, size_t d, double *out, int arg,
                      const char *fname, const char *what, int idx);
size_t lspl_points_dim (lua_State *L, size_t *n);
void lspl_push_point (lua_State *L, const double *p, size_t d);
void lspl_push_points (lua_State *L, const double *p, size_t m, size_t d);
void lspl_read_points (lua_State *L, size_t n, size_t d, double *p);
int lspl_find_name (const char *name, const char *const list[]);
double *lspl_scratch (lua_State *L, size_t count);

/* lua_opts.c */
void lspl_read_opts (lua_State *L, size_t n, size_t d, spl_fit_opts *fo);
void lspl_set_label (lua_State *L, int obj, const spl_fit_opts *fo);
int lspl_fit_error (lua_State *L, const spl_status *st,
                    const spl_fit_opts *fo);

/* lua_geom.c: the geometry methods; the cached length table and boxes of
** the object at index obj (user value 4) dropped after an edit */
extern const luaL_Reg lspl_geometry_methods[];
void lspl_forget_geometry (lua_State *L, int obj);

/* lua_array.c */
lspl_array *lspl_new_array (lua_State *L, size_t m, size_t d,
                            const char *fname);
lspl_array *lspl_test_array (lua_State *L, int i);
void lspl_open_array (lua_State *L);  /* into the module table on top */

#endif
