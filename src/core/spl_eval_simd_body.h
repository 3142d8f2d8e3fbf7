/*
** spl_eval_simd_body.h -- the body of one vector kernel of spl_eval_simd.c,
** included once per instruction set with these defined: KNAME(x) (its
** functions' names), ATTR (its target attribute), VEC (the vector of W
** doubles), W, SET1, LOADU, STOREU, ADD, SUB, MUL, DIV, and INSIDE(lo, t,
** hi) (a bit
** per lane with lo < t < hi), all of which it undefines at its end. Not
** installed.
*/

/* A lane's value of the order-th derivative at u, as spl__ucubic and then
** the divisions by h of run_scalar: the same operations in the same
** order. */
static ATTR VEC KNAME(cubic) (const double *C, size_t d, int order, VEC u,
                                VEC h) {
  VEC v;
  int r;
  switch (order) {
    case 0:
      return ADD(SET1(C[0]),
                 MUL(u, ADD(SET1(C[d]),
                            MUL(u, ADD(SET1(C[2 * d]),
                                       MUL(u, SET1(C[3 * d])))))));
    case 1:  /* c2 + u * (2 c3 + (u * 3) * c4) */
      v = ADD(SET1(C[d]), MUL(u, ADD(SET1(2.0 * C[2 * d]),
                                     MUL(MUL(u, SET1(3.0)),
                                         SET1(C[3 * d])))));
      break;
    case 2:  /* 2 c3 + (6 * u) * c4 */
      v = ADD(SET1(2.0 * C[2 * d]), MUL(MUL(SET1(6.0), u), SET1(C[3 * d])));
      break;
    default: v = SET1(6.0 * C[3 * d]);
  }
  for (r = 0; r < order; r++) v = DIV(v, h);
  return v;
}


/* Lanes 0..c-1 of v, coordinate j of points i.., into the run's sink. */
static ATTR void KNAME(put) (const spl__run *r, size_t i, size_t j, VEC v,
                               size_t c) {
  double lane[W];
  size_t l;
  if (r->od != NULL && r->stride == 1 && c == W) {
    STOREU(r->od + i, v);
    return;
  }
  STOREU(lane, v);
  if (r->od != NULL)
    for (l = 0; l < c; l++) r->od[(i + l) * r->stride + j] = lane[l];
  else
    for (l = 0; l < c; l++) r->of[(i + l) * r->stride + j] = (float)lane[l];
}


/* W t at a time while every lane is inside the segment; the lanes up to
** the first outside one of the last block; the tail (under W) the scalar
** way. */
static ATTR size_t KNAME(run) (const spl__run *r, const double *ts, size_t m) {
  const VEC lo = SET1(r->g.lo), hi = SET1(r->hi), h = SET1(r->g.h);
  const VEC ih = SET1(r->g.ih);
  const int by_ih = r->g.ih != 0.0;  /* as spl__u_of */
  size_t i, j;
  for (i = 0; i + W <= m; i += W) {
    const VEC t = LOADU(ts + i), tau = SUB(t, lo);
    const VEC u = by_ih ? MUL(tau, ih) : DIV(tau, h);
    const unsigned in = INSIDE(lo, t, hi);
    size_t c = 0;
    while (c < W && (in >> c & 1u)) c++;
    for (j = 0; j < r->d; j++)
      KNAME(put)(r, i, j, KNAME(cubic)(r->C + j, r->d, r->order, u, h),
                   c);
    if (c < W) return i + c;
  }
  return i + run_scalar(r, ts, i, m);
}

#undef KNAME
#undef ATTR
#undef VEC
#undef W
#undef SET1
#undef LOADU
#undef STOREU
#undef ADD
#undef SUB
#undef MUL
#undef DIV
#undef INSIDE
