/*
** spl_smooth.c -- smoothing splines (docs/math.md, "Smoothing splines"):
** the cubic spline S with knots T_i minimising
**     sum_i w_i |P_i - S(T_i)|^2 + lambda integral |S''|^2,
** natural on an open curve, periodic on a closed one, with lambda given,
** chosen by generalised cross-validation, or chosen to meet a residual.
**
** S is found as the coefficients c of a weighted least-squares problem:
** one row B(T_i)^T c = P_i of weight a w_i per point, and the penalty
** integral S''^2 as rows of weight b (each_row), a = 1/(1+lambda),
** b = lambda/(1+lambda); solved by square-root-free Givens rotations
** (spl_band.c): O(n d) per lambda, with a row-wise small backward error,
** so that neither widely varying knot spacing nor a large lambda costs
** accuracy (Reinsch's second-derivative system loses digits as h_max /
** h_min and lambda grow; the math file has the numbers). The basis is the
** cubic B-splines on the knots but two (one on a closed curve), plus the
** penalty's null space given explicitly: the straight line a + b u (the
** constant), whose columns no penalty row touches. Left implicit, that
** null space would be found from the difference of penalty rows, and for
** large lambda the data rows, lighter by a / b, would drown in its
** rounding. The degrees of freedom, tr A, are the sum of the data rows'
** leverages, from the band of (U^T D U)^{-1}.
**
** The block then becomes the natural (periodic) C2 spline through S(T_i):
** that is S, and an ordinary spline in every other respect.
**
** Everything is scaled first by powers of two (exact): the knots to a
** domain of length in [1/2, 1), the weights to at most 1, the coordinates
** (less the middle of their range) to at most 1; lambda scales with them
** as lambda / (W L^3). Residuals and GCV are compared in those units, so
** the same data at any scale, subnormal included, choose the same lambda
** (docs/math.md, "Smoothing splines").
*/
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "spl_band.h"
#include "spl_knots.h"
#include "spl_minimize.h"
#include "spl_pool.h"
#include "spl_solve.h"


#define LN10 2.302585092994046

/* lambda (scaled) beyond which the fit is the straight line to working
** precision. (Below S->lam0, 1e-12 w h^3 for the smallest weight and
** segment, it interpolates to working precision.) */
#define LAMBDA_INF 1e100

/* The smallest nonzero weight, relative to the largest. Lighter points
** would fix some direction alone while heavier ones lean on it, and the
** heavier ones' leverages, hence tr A, would be the difference of terms
** larger by the ratio: rounding, at ratios near 1 / DBL_EPSILON. */
#define MIN_WEIGHT 1e-16


spl_smooth_opts spl_smooth_opts_default (void) {
  spl_smooth_opts o;
  memset(&o, 0, sizeof o);
  o.mode = SPL_SMOOTH_GCV;
  return o;
}


/*
** {======================================================
** Memory: the block's tangents, slack and index, then the caller's
** =======================================================
*/

/* The unknowns: open, the n + 2 B-splines but the first and the last,
** then the line; closed, the n - 1 periodic B-splines but one, then the
** constant. */
static size_t columns (size_t n, int per) { return per ? n - 1 : n + 2; }
static size_t border (int per) { return per ? 3 : 2; }

/* The doubles of a block that a smoothing may use before the final
** solve writes them: both tangent arrays, the slack and the index. */
static size_t block_spare (size_t n, size_t d) {
  return 2 * n * d + spl__slack(n, d) + spl__index_doubles(n);
}

/* The pooled observations' arrays (repeated knots): knots, weights and
** first observations of at most n runs, then their points. */
static size_t pool_doubles (size_t n, size_t d) { return (d + 3) * n + 1; }

/* Each of the arrays (right-hand sides d N, band 4 N, border nb N, and
** when pooled the runs') goes in the block's spare doubles if it still
** fits there, else in the caller's scratch; N is that of the n points
** placed, which bounds that of their distinct knots. off[k] is its offset
** in the one or the other, inblock[k] which. Returns the caller's doubles
** needed. */
static size_t lay_out (size_t n, size_t d, int per, int pooled,
                       size_t off[4], int inblock[4]) {
  const size_t N = columns(n, per);
  const size_t len[4] = {d * N, 4 * N, border(per) * N,
                         pooled ? pool_doubles(n, d) : 0};
  const size_t room = block_spare(n, d);
  size_t used = 0, outside = 0, k;
  for (k = 0; k < 4; k++) {
    inblock[k] = len[k] <= room - used;
    if (inblock[k]) { off[k] = used; used += len[k]; }
    else { off[k] = outside; outside += len[k]; }
  }
  return outside;
}


static int closes (const spl_fit_opts *o) {
  return o != NULL && o->first.kind == SPL_END_PERIODIC;
}


static size_t scratch_bytes (size_t n, size_t d, const spl_fit_opts *opts,
                             int pooled) {
  size_t off[4];
  int inblock[4];
  if (spl_size(n, d) == 0) return 0;
  return lay_out(n, d, closes(opts), pooled, off, inblock) * sizeof(double);
}

size_t spl_smooth_scratch_size (size_t n, size_t d,
                                const spl_fit_opts *opts) {
  return scratch_bytes(n, d, opts, 0);
}

/* Whether knots may repeat: a tolerance, given knots not increasing, a
** length of 0, or a parameterisation by the points' distances (two that
** coincide share a parameter value; the points are not known here).
** Uniform never repeats. */
static int may_pool (size_t n, const spl_fit_opts *fo,
                     const spl_smooth_opts *so) {
  size_t i;
  if (so != NULL && so->tie_tolerance > 0.0) return 1;
  if (fo == NULL) return 1;  /* the default: chord lengths */
  switch (fo->param) {
    case SPL_PARAM_KNOTS:
      for (i = 1; fo->knots != NULL && i < n; i++)
        if (!(fo->knots[i] > fo->knots[i - 1])) return 1;
      return 0;
    case SPL_PARAM_LENGTHS:
      for (i = 0; fo->lengths != NULL && i + 1 < n; i++)
        if (fo->lengths[i] == 0.0) return 1;
      return 0;
    case SPL_PARAM_UNIFORM: return 0;
    case SPL_PARAM_POWER: return fo->alpha != 0.0;
    default: return 1;
  }
}

size_t spl_smooth_scratch_size_for (size_t n, size_t d,
                                    const spl_fit_opts *opts,
                                    const spl_smooth_opts *sopts) {
  return scratch_bytes(n, d, opts, may_pool(n, opts, sopts));
}

/* The same knowing the points, for spl_smooth's own scratch: a
** parameterisation by distances repeats a knot only where two consecutive
** points coincide, so data without such a pair need no room for pooling
** (for 1e6 points of d = 2, 40 MB that would go unused). */
static size_t scratch_bytes_of (const double *points, size_t n, size_t d,
                                const spl_fit_opts *fo,
                                const spl_smooth_opts *so) {
  int pooled = may_pool(n, fo, so);
  const int by_distance = fo == NULL || fo->param == SPL_PARAM_CHORD
                          || fo->param == SPL_PARAM_CENTRIPETAL
                          || fo->param == SPL_PARAM_POWER;
  if (pooled && by_distance && !(so != NULL && so->tie_tolerance > 0.0))
    pooled = spl__points_coincide(points, n, d);
  return scratch_bytes(n, d, fo, pooled);
}


/* }====================================================== */


/*
** {======================================================
** The problem
** =======================================================
*/

typedef struct smoother {
  spl_spline *s;
  size_t n, d;           /* the points smoothed: the block's, or the runs' */
  size_t m;              /* distinct points: n, or n - 1 closed */
  size_t neff;           /* those of nonzero weight */
  int per;
  int cv;                /* the criterion minimised: CV, else GCV */
  const double *T;       /* the knots smoothed */
  double *P;             /* their points, the smoothed ones once written */
  const double *w;       /* their weights: the user's, the runs', or NULL */
  /* Repeated knots: the observations, which the residuals and CV sum
  ** over: run j's are start[j] .. start[j+1] - 1. NULL: none. */
  const double *start;
  const double *obs;     /* their points (the block's) */
  const double *obs_w;   /* their weights (the user's), or NULL */
  size_t nobs;           /* the observations of nonzero weight */
  /* The solve sees weights, knots and coordinates times powers of 2 (as
  ** factors: scale_by): 1 / W, W the power of 2 just above the weights;
  ** 1 / L, L that above the domain; the one that takes coordinates to
  ** <= 1. Residuals and GCV stay in these units until reported. */
  double ws[2], ts[2], ys[2];
  int ew, et;            /* W = 2^ew, L = 2^et */
  double *off;           /* d offsets: the middle of each coordinate */
  double *row;           /* d doubles: a row's right-hand side */
  double lam0;           /* below it the spline interpolates: 1e-12 w h^3 */
  spl__lsq A;
} smoother;

/* What one lambda gives, in the solve's units (user_rss converts). */
typedef struct outcome {
  double rss_w, rss_u;   /* weighted and unweighted residual sums */
  double dof, rdof;      /* tr A, and n - tr A summed from each 1 - A_ii */
  double cv;             /* sum w_i (e_i / (1 - A_ii))^2 (with the dof) */
} outcome;


/* 2^k as two finite factors, the second 1 unless 2^k is out of range (k
** < -1022 when the weights, the domain or the coordinates are subnormal):
** then x 2^k is exact where x 2^k in one factor would overflow. */
static void set_factors (double f[2], int k) {
  const int half = k < -1022 || k > 1023 ? k / 2 : k;
  f[0] = ldexp(1.0, half);
  f[1] = ldexp(1.0, k - half);
}

static double scale_by (double x, const double f[2]) {
  return x * f[0] * f[1];
}

static double unscale_by (double x, const double f[2]) {
  return x / f[0] / f[1];
}

/* A residual sum in the caller's units (weighted: the weights' too). */
static double user_rss (const smoother *S, double r, int weighted) {
  r = unscale_by(unscale_by(r, S->ys), S->ys);
  return weighted ? unscale_by(r, S->ws) : r;
}


/* The scaled length of segment j (from T_j), cyclic when closed, 0 past
** the ends of an open curve. */
static double seg (const smoother *S, ptrdiff_t j) {
  const double *T = S->T;
  const ptrdiff_t m = (ptrdiff_t)S->m;
  if (S->per) j = ((j % m) + m) % m;
  else if (j < 0 || j >= m - 1) return 0.0;
  return scale_by(T[j + 1] - T[j], S->ts);
}

static double weight (const smoother *S, size_t j) {
  return S->w ? S->w[j] : 1.0;
}

/* Point j's weight, and its knot's offset T_j - T_1, in the solve's units
** (what every sum over the points uses once the scales are set). */
static double scaled_weight (const smoother *S, size_t j) {
  return scale_by(weight(S, j), S->ws);
}

static double scaled_offset (const smoother *S, size_t j) {
  const double *T = S->T;
  return scale_by(T[j] - T[0], S->ts);
}


/* The lengths around knot j: h[0..4] = h_{j-2} .. h_{j+2}. */
typedef struct window {
  double h[5];
} window;

static void window_at (const smoother *S, size_t j, window *W) {
  int i;
  for (i = 0; i < 5; i++) W->h[i] = seg(S, (ptrdiff_t)j + i - 2);
}

static void window_next (const smoother *S, size_t j, window *W) {
  memmove(W->h, W->h + 1, 4 * sizeof(double));
  W->h[4] = seg(S, (ptrdiff_t)j + 3);  /* the window of knot j + 1 */
}


/* What knot T_j gives the rows: the three B-splines that do not vanish
** there, B_j, B_{j+1}, B_{j+2} (their values sum to 1), and S''(T_j) as a
** combination of the same three coefficients; h = h_{j-2} .. h_{j+1}.
** Three divisions, shared. */
typedef struct knot {
  double v[3], d2[3];
} knot;

static void knot_at (const double h[4], knot *k) {
  const double r2 = 1.0 / (h[1] + h[2]);
  const double rA = 1.0 / (h[1] + h[2] + h[3]), rB = 1.0 / (h[0] + h[1] + h[2]);
  k->v[0] = h[2] * h[2] * rB * r2;
  k->v[2] = h[1] * h[1] * rA * r2;
  k->v[1] = 1.0 - k->v[0] - k->v[2];
  k->d2[0] = 6.0 * r2 * rB;
  k->d2[1] = -6.0 * r2 * (rA + rB);
  k->d2[2] = 6.0 * r2 * rA;
}


#define DROPPED ((size_t)-1)

/* The column of B-spline o (B_o is the first of the four that are not 0
** on segment o). Open: o - 1, the first and the last being dropped.
** Closed (o mod m): B_0 is dropped, B_3 .. B_{m-1} are the band, and B_1,
** B_2, which wrap, are the first two border columns. */
static size_t column (const smoother *S, size_t o) {
  if (!S->per) return o == 0 || o == S->m + 1 ? DROPPED : o - 1;
  o %= S->m;
  if (o == 0) return DROPPED;
  return o < 3 ? S->A.p + o - 1 : o - 3;
}

/* Add the row of weight delta with values v[0..k-1] on B-splines
** o..o+k-1, border values bv (NULL: none) and right-hand sides r (all
** zero when r is NULL). */
static void add_row (smoother *S, size_t o, double delta, const double *v,
                     size_t k, const double *bv, double *r) {
  double w[4] = {0.0, 0.0, 0.0, 0.0}, b[3] = {0.0, 0.0, 0.0};
  size_t cols[4], q = S->A.N, i;
  if (r == NULL) {
    r = S->row;
    for (i = 0; i < S->d; i++) r[i] = 0.0;
  }
  if (bv != NULL) memcpy(b, bv, S->A.nb * sizeof(double));
  for (i = 0; i < k; i++) {
    cols[i] = column(S, o + i);
    if (cols[i] < S->A.p && cols[i] < q) q = cols[i];
  }
  for (i = 0; i < k; i++) {
    if (cols[i] == DROPPED) continue;
    if (cols[i] >= S->A.p) b[cols[i] - S->A.p] += v[i];
    else w[cols[i] - q] += v[i];
  }
  spl__lsq_add(&S->A, q < S->A.p ? q : S->A.p, delta, w, b, r);
}


/* The border values of the point at knot j (without its weight): the
** line's 1 and u (open), the constant's 1 (closed). */
static void border_at (const smoother *S, size_t j, double b[3]) {
  b[0] = b[1] = b[2] = 0.0;
  if (S->per) b[2] = 1.0;
  else {
    b[0] = 1.0;
    b[1] = scaled_offset(S, j);
  }
}


/* The row of the point at knot j. */
static void data_row (smoother *S, size_t j, const knot *k, double a) {
  const double *P = S->P + j * S->d;
  double b[3];
  size_t c;
  border_at(S, j, b);
  for (c = 0; c < S->d; c++) S->row[c] = scale_by(P[c] - S->off[c], S->ys);
  add_row(S, j, a * scaled_weight(S, j), k->v, 3, b, S->row);
}


/* The penalty's rows, each handed to row(S, o, delta, v, k, ctx) (k
** values on B-splines o..o+k-1), interleaved with the points' rows when
** a > 0, in the order of their first column. The penalty, integral S''^2
** = sum_k h_k/3 (g_k^2 + g_k g_k+1 + g_k+1^2) over the second derivatives
** g_k = S''(T_k), is g^T R g with R tridiagonal (R_kk = (h_k-1 + h_k)/3,
** R_k,k+1 = h_k/6): on an open curve one row per knot from R = L D L^T,
** D_k (g_k + L_k+1,k g_k+1)^2 (R is diagonally dominant, so this is exact
** to rounding); on a closed one, whose R is cyclic, two rows per segment
** (x = g_k, y = g_k+1): h_k/3 (x + y/2)^2 + h_k/4 y^2. */
typedef void (*row_fn) (smoother *S, size_t o, double delta,
                        const double *v, size_t k, void *ctx);

static void each_row (smoother *S, double a, double b, row_fn row,
                      void *ctx) {
  const double zero[3] = {0.0, 0.0, 0.0};
  double v[4], D = 0.0, off = 0.0;
  const double *right;
  knot k[2];
  window W;
  size_t j;
  window_at(S, 0, &W);
  knot_at(W.h, &k[0]);
  for (j = 0; j < S->m; j++) {
    const knot *kj = &k[j & 1];
    const double *left = kj->d2;
    if (a > 0.0 && weight(S, j) > 0.0 && !(S->per && j == 0))
      data_row(S, j, kj, a);
    if (S->per || j + 1 < S->m) {
      knot_at(W.h + 1, &k[(j + 1) & 1]);
      right = k[(j + 1) & 1].d2;
    }
    else right = zero;  /* past the last knot */
    if (!S->per) {  /* D_k = R_kk - R_k-1,k^2 / D_k-1; L = R_k,k+1 / D_k */
      D = (W.h[1] + W.h[2]) / 3.0 - (j > 0 ? off * off / D : 0.0);
      off = W.h[2] / 6.0;
      {
        const double L = off / D;
        v[0] = left[0];
        v[1] = left[1] + L * right[0];
        v[2] = left[2] + L * right[1];
        v[3] = L * right[2];
        row(S, j, b * D, v, j + 1 < S->m ? 4 : 3, ctx);
      }
    }
    else {
      v[0] = left[0];
      v[1] = left[1] + 0.5 * right[0];
      v[2] = left[2] + 0.5 * right[1];
      v[3] = 0.5 * right[2];
      row(S, j, b * W.h[2] / 3.0, v, 4, ctx);
      row(S, j + 1, b * W.h[2] / 4.0, right, 3, ctx);
    }
    window_next(S, j, &W);
  }
  if (a > 0.0 && S->per && weight(S, 0) > 0.0) {  /* all in the border */
    window_at(S, 0, &W);
    knot_at(W.h, &k[0]);
    data_row(S, 0, &k[0], a);
  }
}


static void penalty_row (smoother *S, size_t o, double delta,
                         const double *v, size_t k, void *ctx) {
  (void)ctx;
  add_row(S, o, delta, v, k, NULL, NULL);
}


/* The leverages of the penalty's rows, summed into ctx[0], and the sum of
** the absolute values of their terms, a bound on their rounding, into
** ctx[1]. */
static void penalty_leverage (smoother *S, size_t o, double delta,
                              const double *v, size_t k, void *ctx) {
  double *sums = (double *)ctx, x[4], mag;
  size_t col[4], i, m = 0;
  for (i = 0; i < k; i++)
    if ((col[m] = column(S, o + i)) != DROPPED) x[m++] = v[i];
  sums[0] += delta * spl__lsq_quad(&S->A, col, x, m, &mag);
  sums[1] += delta * mag;
}


/* The residuals of run j's observations from the fitted point (scaled, in
** S->row) into o, and with leverage (want) their CV terms: an
** observation's leverage is its share w_i / W_j of the run's, lev (W the
** run's scaled weight). */
static void add_run (const smoother *S, size_t j, double lev, double W,
                     int want, outcome *o) {
  const size_t d = S->d, end = (size_t)S->start[j + 1];
  size_t i, c;
  for (i = (size_t)S->start[j]; i < end; i++) {
    const double w = scale_by(S->obs_w ? S->obs_w[i] : 1.0, S->ws);
    double e2 = 0.0;
    if (!(w > 0.0)) continue;
    for (c = 0; c < d; c++) {
      const double e = scale_by(S->obs[i * d + c] - S->off[c], S->ys)
                       - S->row[c];
      e2 += e * e;
    }
    o->rss_u += e2;
    o->rss_w += w * e2;
    if (want) {
      const double r = 1.0 - lev * (w / W);
      o->cv += w * e2 / (r * r);
    }
  }
}


/* The smoothing at scaled lambda (0 < lam < LAMBDA_INF): the outcome,
** with the degrees of freedom if want_dof, the smoothed points written
** over the data if write. */
static spl_code solve_at (smoother *S, double lam, int want_dof, int write,
                          outcome *o, spl_status *st) {
  const size_t d = S->d;
  double a, b, bv[3], g, err = 0.0;
  knot kn;
  window W;
  size_t j, c, i;
  if (lam <= 1.0) { a = 1.0 / (1.0 + lam); b = lam * a; }
  else { b = 1.0 / (1.0 + 1.0 / lam); a = b / lam; }
  spl__lsq_clear(&S->A);
  each_row(S, a, b, penalty_row, NULL);
  if (spl__lsq_rank(&S->A) < S->A.N)
    return spl__fail(st, SPL_ESINGULAR,
                     spl__at(SPL_FIELD_WEIGHTS, SPL_ITEM_NONE, 0), NULL,
                     "the smoothing problem is singular to working "
                     "precision");
  spl__lsq_solve(&S->A);
  if (want_dof) spl__lsq_inverse(&S->A);
  memset(o, 0, sizeof *o);
  window_at(S, 0, &W);
  for (j = 0; j < S->m; j++) {
    double *P = S->P + j * d, e2 = 0.0, x[5], lev = 0.0;
    const double w = scaled_weight(S, j);
    size_t col[5], k = 0;
    knot_at(W.h, &kn);
    border_at(S, j, bv);
    for (i = 0; i < 3; i++)  /* the point's row: (col[i], x[i]) */
      if ((col[k] = column(S, j + i)) != DROPPED) x[k++] = kn.v[i];
    for (i = 0; i < S->A.nb; i++)
      if (bv[i] != 0.0) { col[k] = S->A.p + i; x[k++] = bv[i]; }
    for (c = 0; c < d; c++) {
      double e;
      g = 0.0;
      for (i = 0; i < k; i++) g += x[i] * S->A.rhs[col[i] * d + c];
      e = scale_by(P[c] - S->off[c], S->ys) - g;
      S->row[c] = g;
      g = S->off[c] + unscale_by(g, S->ys);
      if (w > 0.0) e2 += e * e;
      if (write) P[c] = g;
    }
    if (w > 0.0) {
      if (want_dof) {
        double mag;
        const double f = a * w;
        lev = f * spl__lsq_quad(&S->A, col, x, k, &mag);
        o->dof += lev;
        o->rdof += 1.0 - lev;
        err += f * mag;
      }
      if (S->start != NULL) add_run(S, j, lev, w, want_dof, o);
      else {
        o->rss_u += e2;
        o->rss_w += w * e2;
        if (want_dof) o->cv += w * e2 / ((1.0 - lev) * (1.0 - lev));
      }
    }
    window_next(S, j, &W);
  }
  /* The leverages of all rows sum to N. When lambda is small the points'
  ** leverages are near 1 and their terms large (the directions only the
  ** penalty fixes have variances ~1/lambda): then N less the penalty's
  ** leverages is the better sum, and n - dof the penalty's less N - n. */
  if (want_dof && err * DBL_EPSILON > 1e-14 * (double)S->neff) {
    double pen[2] = {0.0, 0.0};
    each_row(S, 0.0, b, penalty_leverage, pen);
    if (pen[1] < err) {
      o->dof = (double)S->A.N - pen[0];
      o->rdof = pen[0] - ((double)S->A.N - (double)S->neff);
    }
  }
  if (want_dof) {  /* tr A lies in [2, n] ([1, n] closed): rounding at the
                   ** ends of the range must not take it out */
    const double lo = S->per ? 1.0 : 2.0, n = (double)S->neff;
    o->dof = fmin(fmax(o->dof, lo), n);
    o->rdof = fmin(fmax(o->rdof, 0.0), n - lo);
    /* n - tr A over the observations: the repeats are n's too */
    if (S->start != NULL) o->rdof += (double)(S->nobs - S->neff);
  }
  return SPL_OK;
}


/* lambda = infinity: the weighted least-squares line per coordinate in
** t (closed: the weighted mean), in scaled units. Uses the right-hand
** sides as scratch. */
static void line_at (smoother *S, int write, outcome *o) {
  const size_t d = S->d;
  double *mean = S->A.rhs, *slope = S->A.rhs + d;
  double sw = 0.0, su = 0.0, suu = 0.0, ubar;
  size_t j, c;
  memset(mean, 0, 2 * d * sizeof(double));
  for (j = 0; j < S->m; j++) {
    const double w = scaled_weight(S, j);
    const double *P = S->P + j * d;
    sw += w;
    su += w * scaled_offset(S, j);
    for (c = 0; c < d; c++) mean[c] += w * scale_by(P[c] - S->off[c], S->ys);
  }
  ubar = su / sw;
  for (c = 0; c < d; c++) mean[c] /= sw;
  if (!S->per) {
    for (j = 0; j < S->m; j++) {
      const double w = scaled_weight(S, j);
      const double u = scaled_offset(S, j) - ubar;
      const double *P = S->P + j * d;
      suu += w * u * u;
      for (c = 0; c < d; c++)
        slope[c] += w * u * (scale_by(P[c] - S->off[c], S->ys) - mean[c]);
    }
    for (c = 0; c < d; c++) slope[c] /= suu;
  }
  memset(o, 0, sizeof *o);
  for (j = 0; j < S->m; j++) {
    const double w = scaled_weight(S, j);
    const double u = scaled_offset(S, j) - ubar;
    double *P = S->P + j * d, e2 = 0.0;
    for (c = 0; c < d; c++) {
      const double g = mean[c] + (S->per ? 0.0 : slope[c] * u);
      const double e = scale_by(P[c] - S->off[c], S->ys) - g;
      e2 += e * e;
      S->row[c] = g;
      if (write) P[c] = S->off[c] + unscale_by(g, S->ys);
    }
    if (w > 0.0) {  /* the line's leverage: w_j (1 / W + u_j^2 / Suu) */
      const double lev = w * (1.0 / sw + (S->per ? 0.0 : u * u / suu));
      if (S->start != NULL) add_run(S, j, lev, w, 1, o);
      else {
        o->rss_u += e2;
        o->rss_w += w * e2;
        o->cv += w * e2 / ((1.0 - lev) * (1.0 - lev));
      }
    }
  }
  o->dof = S->per ? 1.0 : 2.0;
  o->rdof = (double)S->nobs - o->dof;
}


/* The outcome at scaled lambda lam in [0, infinity]. Below S->lam0 the
** spline interpolates to working precision (the residual would be
** rounding, the degrees of freedom n): the data are left as they are when
** every weight is positive; with points of weight 0 the limit is computed
** at lam0. */
static spl_code outcome_at (smoother *S, double lam, int want_dof, int write,
                            outcome *o, spl_status *st) {
  if (lam >= LAMBDA_INF) {
    line_at(S, write, o);
    return SPL_OK;
  }
  if (lam < S->lam0) {
    spl_code rc = SPL_OK;
    size_t j, c;
    if (S->neff < S->m) rc = solve_at(S, S->lam0, 0, write, o, st);
    memset(o, 0, sizeof *o);
    o->dof = (double)S->neff;
    if (S->start != NULL && rc == SPL_OK) {  /* the runs' means, leverage 1 */
      for (j = 0; j < S->m; j++) {
        const double w = scaled_weight(S, j);
        if (!(w > 0.0)) continue;
        for (c = 0; c < S->d; c++)
          S->row[c] = scale_by(S->P[j * S->d + c] - S->off[c], S->ys);
        add_run(S, j, 1.0, w, 1, o);
      }
      o->rdof = (double)(S->nobs - S->neff);
    }
    return rc;
  }
  return solve_at(S, lam, want_dof, write, o, st);
}

/* }====================================================== */


/*
** {======================================================
** Choosing lambda: GCV, or the residual target, over x = log(lambda)
** =======================================================
*/

/* GCV in the solve's units: the caller's times a power of 2, so the same
** minimiser, with no underflow for coordinates near 1e-160. */
static double gcv_of (const smoother *S, const outcome *o) {
  return (double)S->nobs * o->rss_u / (o->rdof * o->rdof);
}

/* The criterion minimised: GCV, or CV (weighted, in the same units). */
static double criterion_of (const smoother *S, const outcome *o) {
  return S->cv ? o->cv : gcv_of(S, o);
}


/* The criterion at lambda e^x: not defined (HUGE_VAL) where the spline
** interpolates to working precision. */
static spl_code criterion_at (void *ctx, double x, double *f,
                              spl_status *st) {
  smoother *S = (smoother *)ctx;
  outcome o;
  spl_code rc;
  *f = HUGE_VAL;
  if (exp(x) < S->lam0) return SPL_OK;
  rc = solve_at(S, exp(x), 1, 0, &o, st);
  *f = criterion_of(S, &o);
  if (!(*f == *f)) *f = HUGE_VAL;
  return rc;
}


/* The grid's ends: from far below the scale at which a typical point is
** smoothed at all (w h^3 for the mean spacing h) to far above that at
** which the curve is straight (the sum of the weights). */
static void grid_ends (const smoother *S, double *lo, double *hi) {
  const size_t nseg = S->per ? S->m : S->m - 1;
  const double h = scaled_offset(S, S->n - 1) / (double)nseg;
  double sw = 0.0;
  size_t j;
  for (j = 0; j < S->m; j++) sw += scaled_weight(S, j);
  *lo = log(sw / (double)S->neff * h * h * h) - 2.0 * LN10;
  *hi = log(sw) + LN10;
}


/* The scaled lambda minimising GCV (or CV): a grid of one point per two
** decades over the range where it can lie (extended while it keeps
** falling at an end), then Brent's method between the best point's
** neighbours (spl_minimize.h); the straight line (HUGE_VAL) when its
** value, the limit, is no larger. Towards interpolation the grid stops
** four decades below its start: GCV is at its limit there, and n - tr A,
** a difference of numbers near n, would soon be rounding. */
static spl_code choose_criterion (smoother *S, double *lam,
                                  spl_status *st) {
  const double step = 2.0 * LN10;
  double lo, hi, x, best;
  outcome o;
  spl_code rc;
  grid_ends(S, &lo, &hi);
  if ((rc = spl__grid_min(criterion_at, S, lo, hi, step,
                          fmax(log(S->lam0), lo - 2.0 * step),
                          log(LAMBDA_INF), &x, &best, st)) != SPL_OK)
    return rc;
  line_at(S, 0, &o);
  *lam = criterion_of(S, &o) <= best ? HUGE_VAL : exp(x);
  return SPL_OK;
}


/* A target that a root finder over x = log(lambda) meets: the residual
** (rss_w(e^x) / target - 1) or the dof (1 - tr A(e^x) / target), both
** growing with lambda. */
typedef struct goal {
  smoother *S;
  double target;
} goal;

static spl_code residual_at (void *ctx, double x, double *f, spl_status *st) {
  const goal *g = (const goal *)ctx;
  outcome o;
  const spl_code rc = outcome_at(g->S, exp(x), 0, 0, &o, st);
  *f = o.rss_w / g->target - 1.0;
  return rc;
}

static spl_code dof_at (void *ctx, double x, double *f, spl_status *st) {
  const goal *g = (const goal *)ctx;
  outcome o;
  const spl_code rc = outcome_at(g->S, exp(x), 1, 0, &o, st);
  *f = 1.0 - o.dof / g->target;
  return rc;
}


/* The scaled lambda at which f meets target (the residual in the solve's
** units, 0 < target < that of the line; the dof, lo < target < n): from
** the middle of the grid in steps of two decades. */
static spl_code choose_root (smoother *S, spl__fn f, double target,
                             double *lam, spl_status *st) {
  goal g;
  double lo, hi, x;
  int beyond;
  spl_code rc;
  g.S = S;
  g.target = target;
  grid_ends(S, &lo, &hi);
  if ((rc = spl__root_up(f, &g, 0.5 * (lo + hi), 2.0 * LN10, log(S->lam0),
                         log(LAMBDA_INF), &x, &beyond, st)) != SPL_OK)
    return rc;
  *lam = beyond > 0 ? HUGE_VAL : exp(x);
  return SPL_OK;
}

/* }====================================================== */


/*
** {======================================================
** Checks, and the call
** =======================================================
*/

static spl_code check_fit_opts (const spl_fit_opts *o, spl_status *st) {
  const spl_end_kind k[2] = {o->first.kind, o->last.kind};
  int i;
  for (i = 0; i < 2; i++)
    if (k[i] != SPL_END_NATURAL && k[i] != SPL_END_PERIODIC) {
      const spl_end_info *e = spl_end_info_of(k[i]);
      return spl__fail(st, SPL_EARG,
                       spl__at(SPL_FIELD_ENDS, SPL_ITEM_END, (size_t)i),
                       spl__end_subject(i), ": smoothing takes natural or "
                       "periodic ends only (got %s)", e ? e->name : "an "
                       "unknown end condition");
    }
  if (k[0] != k[1])
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_ENDS, SPL_ITEM_NONE, 0),
                     NULL, "periodic ends must be set at both ends");
  if (o->rule != SPL_RULE_C2) {
    const spl_rule_info *r = spl_rule_info_of(o->rule);
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_RULE, SPL_ITEM_NONE, 0),
                     NULL, "smoothing makes the c2 spline (got the %s "
                     "rule)", r ? r->name : "unknown");
  }
  if (spl_extrap_name(o->extrapolate) == NULL)
    return spl__fail(st, SPL_EARG,
                     spl__at(SPL_FIELD_EXTRAPOLATE, SPL_ITEM_NONE, 0), NULL,
                     "unknown extrapolation %d", (int)o->extrapolate);
  return SPL_OK;
}


/* lambda or the residual target: a finite number >= 0. */
static spl_code check_number (double v, spl_field field, const char *name,
                              spl_status *st) {
  const spl__where at = spl__at_value(field, SPL_ITEM_NONE, 0, SPL_NO_COORD,
                                      v);
  if (isfinite(v) && v >= 0.0) return SPL_OK;
  return spl__fail(st, isfinite(v) ? SPL_EARG : SPL_ENONFINITE, at, name,
                   " must be a finite number >= 0 (got %g)", v);
}


static spl_code check_smooth_opts (const spl_smooth_opts *o,
                                   spl_status *st) {
  spl_code rc = check_number(o->tie_tolerance, SPL_FIELD_TIE_TOLERANCE,
                             "tie_tolerance", st);
  if (rc != SPL_OK) return rc;
  switch (o->mode) {
    case SPL_SMOOTH_GCV: case SPL_SMOOTH_CV: return SPL_OK;
    case SPL_SMOOTH_DOF:  /* its range once the knots are known: check_dof */
      return check_number(o->dof, SPL_FIELD_DOF, "dof", st);
    case SPL_SMOOTH_LAMBDA:
      return check_number(o->lambda, SPL_FIELD_LAMBDA, "lambda", st);
    case SPL_SMOOTH_RESIDUAL:
      return check_number(o->residual, SPL_FIELD_RESIDUAL, "residual", st);
  }
  return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_LAMBDA, SPL_ITEM_NONE, 0),
                   NULL, "unknown smoothing mode %d", (int)o->mode);
}


/* The dof target: above that of the line (periodic: the mean), at most
** the distinct knots of nonzero weight. */
static spl_code check_dof (const smoother *S, double k, spl_status *st) {
  const double lo = S->per ? 1.0 : 2.0;
  if (k > lo && k <= (double)S->neff) return SPL_OK;
  return spl__fail(st, SPL_EARG,
                   spl__at_value(SPL_FIELD_DOF, SPL_ITEM_NONE, 0,
                                 SPL_NO_COORD, k), "dof",
                   " must be above %g and at most %zu, the distinct knots "
                   "of nonzero weight (got %g)", lo, S->neff, k);
}


/* Finite, >= 0, at least 3 distinct points not 0, none but 0 below
** MIN_WEIGHT of the largest; the closing point of a closed curve weighs
** what point 1 weighs. Counts them into S->neff. */
static spl_code check_weights (smoother *S, spl_status *st) {
  const double *w = S->w;
  double wmax = 0.0;
  size_t i;
  char name[48];
  S->neff = S->m;
  if (w != NULL) {
    S->neff = 0;
    for (i = 0; i < S->n; i++) {
      if (!isfinite(w[i]) || w[i] < 0.0) {  /* named only when refused */
        const spl__where at = spl__at_value(SPL_FIELD_WEIGHTS,
                                            SPL_ITEM_POINT, i, SPL_NO_COORD,
                                            w[i]);
        snprintf(name, sizeof name, "weight %zu", i + 1);
        if (!isfinite(w[i]))
          return spl__fail(st, SPL_ENONFINITE, at, name,
                           " is not finite (%g)", w[i]);
        return spl__fail(st, SPL_EARG, at, name, " is negative (%g)", w[i]);
      }
      if (i < S->m && w[i] > 0.0) S->neff++;
    }
    if (S->per && w[S->n - 1] != w[0])
      return spl__fail(st, SPL_EPERIODIC,
                       spl__at_value(SPL_FIELD_WEIGHTS, SPL_ITEM_POINT,
                                     S->n - 1, SPL_NO_COORD, w[S->n - 1]),
                       NULL, "periodic ends need the last weight equal to "
                       "the first: weight %zu is %g, weight 1 is %g", S->n,
                       w[S->n - 1], w[0]);
    if (S->neff == 0)
      return spl__fail(st, SPL_EARG,
                       spl__at(SPL_FIELD_WEIGHTS, SPL_ITEM_NONE, 0), NULL,
                       "all weights are 0");
    for (i = 0; i < S->m; i++)
      if (w[i] > wmax) wmax = w[i];
    for (i = 0; i < S->m; i++)
      if (w[i] > 0.0 && w[i] < MIN_WEIGHT * wmax) {
        snprintf(name, sizeof name, "weight %zu", i + 1);
        return spl__fail(st, SPL_EARG,
                         spl__at_value(SPL_FIELD_WEIGHTS, SPL_ITEM_POINT, i,
                                       SPL_NO_COORD, w[i]),
                         name, " (%g) is below %g times the largest (%g): "
                         "give 0 to leave a point out", w[i], MIN_WEIGHT,
                         wmax);
      }
  }
  if (S->neff < 3)
    return spl__fail(st, SPL_EARG,
                     spl__at(w ? SPL_FIELD_WEIGHTS : SPL_FIELD_SHAPE,
                             SPL_ITEM_NONE, 0), NULL,
                     "smoothing needs at least 3 %spoints with a nonzero "
                     "weight (got %zu)", S->per ? "distinct " : "", S->neff);
  return SPL_OK;
}


/* The powers of 2 that scale weights, knots and coordinates (the
** observations' range), and the coordinates' offsets. */
static void set_scales (smoother *S) {
  const double *T = S->T;
  const double *P = S->start ? S->obs : S->P;
  const size_t d = S->d, np = S->start ? (size_t)S->start[S->m] : S->m;
  double wmax = 0.0, ymax = 0.0, *lo = S->off, *hi = S->row;
  size_t j, c;
  int e;
  for (j = 0; j < S->m; j++)
    if (weight(S, j) > wmax) wmax = weight(S, j);
  (void)frexp(wmax, &S->ew);
  set_factors(S->ws, -S->ew);
  (void)frexp(T[S->n - 1] - T[0], &S->et);
  set_factors(S->ts, -S->et);
  for (c = 0; c < d; c++) lo[c] = hi[c] = P[c];
  for (j = 0; j < np; j++)
    for (c = 0; c < d; c++) {
      if (P[j * d + c] < lo[c]) lo[c] = P[j * d + c];
      if (P[j * d + c] > hi[c]) hi[c] = P[j * d + c];
    }
  for (c = 0; c < d; c++) {
    const double half = 0.5 * hi[c] - 0.5 * lo[c];
    S->off[c] = 0.5 * lo[c] + 0.5 * hi[c];
    if (half > ymax) ymax = half;
  }
  (void)frexp(ymax, &e);
  set_factors(S->ys, ymax > 0.0 ? -e : 0);
  {
    double hmin = HUGE_VAL, wmin = HUGE_VAL;
    for (j = 0; j < S->m; j++) {
      const double w = scaled_weight(S, j);
      if (w > 0.0 && w < wmin) wmin = w;
      if ((S->per || j + 1 < S->m) && seg(S, (ptrdiff_t)j) < hmin)
        hmin = seg(S, (ptrdiff_t)j);
    }
    S->lam0 = fmax(1e-12 * wmin * hmin * hmin * hmin, 1e-280);
  }
}


/* The scratch arrays: in the block's spare doubles or the caller's; with
** pooled (repeated knots) the runs' too, into *pool. */
static spl_code set_memory (smoother *S, int pooled, void *scratch,
                            size_t bytes, double **pool, spl_status *st) {
  double *base[2], *arr[4];
  size_t off[4], need;
  int inblock[4], k;
  need = lay_out(S->s->n, S->d, S->per, pooled, off, inblock);
  if (need > 0 && (scratch == NULL || bytes / sizeof(double) < need))
    return spl__fail(st, SPL_ESIZE,
                     spl__at(SPL_FIELD_MEMORY, SPL_ITEM_NONE, 0), NULL,
                     "smoothing %zu points of dimension %zu needs %zu bytes "
                     "of scratch (spl_smooth_scratch_size%s), got %zu",
                     S->s->n, S->d, need * sizeof(double),
                     pooled ? "_for" : "", scratch ? bytes : 0);
  if (need > 0 && (uintptr_t)scratch % sizeof(double) != 0)
    return spl__fail(st, SPL_ESIZE,
                     spl__at(SPL_FIELD_MEMORY, SPL_ITEM_NONE, 0), NULL,
                     "the scratch is not aligned for double");
  base[0] = (double *)scratch;
  base[1] = SPL__TOUT(S->s);
  for (k = 0; k < 4; k++) arr[k] = base[inblock[k]] + off[k];
  if (pool != NULL) *pool = arr[3];
  S->A.N = columns(S->n, S->per);
  S->A.nb = border(S->per);
  S->A.p = S->A.N - S->A.nb;
  S->A.d = S->d;
  S->A.rhs = arr[0];
  S->A.band = arr[1];
  S->A.bor = arr[2];
  return SPL_OK;
}


static spl_code smooth (smoother *S, const spl_smooth_opts *so,
                        spl_smooth_info *info, spl_status *st) {
  double lam, target;
  outcome o;
  spl_code rc;
  int interpolates;
  switch (so->mode) {
    case SPL_SMOOTH_LAMBDA:
      lam = ldexp(so->lambda, -(S->ew + 3 * S->et));
      break;
    case SPL_SMOOTH_RESIDUAL:
      line_at(S, 0, &o);
      target = scale_by(scale_by(scale_by(so->residual, S->ws), S->ys),
                        S->ys);
      if (target > o.rss_w * (1.0 + 64.0 * DBL_EPSILON))
        return spl__fail(st, SPL_EARG,
                         spl__at_value(SPL_FIELD_RESIDUAL, SPL_ITEM_NONE, 0,
                                       SPL_NO_COORD, so->residual),
                         "residual", " %g is above %g, that of the weighted "
                         "%s (the most any lambda leaves)", so->residual,
                         user_rss(S, o.rss_w, 1),
                         S->per ? "mean" : "straight line");
      if (target == 0.0) lam = 0.0;  /* 0, or below the solve's range */
      else if (target >= o.rss_w * (1.0 - 64.0 * DBL_EPSILON))
        lam = HUGE_VAL;  /* the line, to rounding */
      else if ((rc = choose_root(S, residual_at, target, &lam, st)) != SPL_OK)
        return rc;
      break;
    case SPL_SMOOTH_DOF:
      if ((rc = check_dof(S, so->dof, st)) != SPL_OK) return rc;
      if (so->dof >= (double)S->neff) lam = 0.0;  /* the interpolant */
      else if ((rc = choose_root(S, dof_at, so->dof, &lam, st)) != SPL_OK)
        return rc;
      break;
    default:
      S->cv = so->mode == SPL_SMOOTH_CV;
      if ((rc = choose_criterion(S, &lam, st)) != SPL_OK) return rc;
      break;
  }
  if ((rc = outcome_at(S, lam, 1, 1, &o, st)) != SPL_OK) return rc;
  if (info != NULL) {
    info->lambda = so->mode == SPL_SMOOTH_LAMBDA ? so->lambda
                 : lam >= LAMBDA_INF ? HUGE_VAL
                 : lam < S->lam0 ? 0.0 : ldexp(lam, S->ew + 3 * S->et);
    info->dof = o.dof;
    info->residual = user_rss(S, o.rss_w, 1);
    /* 0 / 0 where the spline interpolates, unless knots repeat */
    interpolates = lam < S->lam0 && S->start == NULL;
    info->gcv = interpolates ? NAN : user_rss(S, gcv_of(S, &o), 0);
    info->cv = interpolates ? NAN : user_rss(S, o.cv, 1);
  }
  return SPL_OK;
}


/* Given knots that repeat, which the fit's check refuses: finite,
** nondecreasing, spanning a finite domain. */
static spl_code repeated_knots (const double *k, size_t n, double *T,
                                spl_status *st) {
  size_t i;
  for (i = 0; i < n; i++) {
    const spl__where at = spl__at_value(SPL_FIELD_KNOTS, SPL_ITEM_KNOT, i,
                                        SPL_NO_COORD, k[i]);
    if (!isfinite(k[i]))
      return spl__fail(st, SPL_ENONFINITE, at, NULL,
                       "knot %zu is not finite (%g)", i + 1, k[i]);
    if (i > 0 && k[i] < k[i - 1])
      return spl__fail(st, SPL_EKNOTS, at, NULL,
                       "knots must be nondecreasing: knot %zu (%g) < knot "
                       "%zu (%g)", i + 1, k[i], i, k[i - 1]);
    T[i] = k[i];
  }
  if (isfinite(T[n - 1] - T[0])) return SPL_OK;
  return spl__fail(st, SPL_ENONFINITE,
                   spl__at(SPL_FIELD_KNOTS, SPL_ITEM_NONE, 0), NULL,
                   "the knots span more than the largest double (%g to %g)",
                   T[0], T[n - 1]);
}




/* Repeated knots: the S->m observations' runs (spl_pool.h) pooled into
** the arrays at pool, and S made to smooth them, the observations kept
** for the residuals and CV (closed: the closing point appended as run 1's,
** at the closing knot). */
static spl_code pool_runs (smoother *S, double tol, double *pool,
                           size_t runs, spl_status *st) {
  const size_t nb = S->s->n, d = S->d;
  const double *T = SPL__KNOTS(S->s);
  double *Tp = pool, *Wp = pool + nb, *start = pool + 2 * nb;
  double *Pp = pool + 3 * nb + 1;
  size_t j;
  spl__pool(T, SPL__POINTS(S->s), S->w, S->m, d, tol, Tp, Pp, Wp, start);
  if (S->per) {
    Tp[runs] = T[nb - 1];
    Wp[runs] = Wp[0];
    memcpy(Pp + runs * d, Pp, d * sizeof(double));
    if (!(Tp[runs] > Tp[runs - 1]))
      return spl__fail(st, SPL_EKNOTS,
                       spl__at_value(SPL_FIELD_KNOTS, SPL_ITEM_KNOT, nb - 1,
                                     SPL_NO_COORD, T[nb - 1]), NULL,
                       "the closing knot %zu (%g) must be above the last "
                       "distinct knot (%g)", nb, T[nb - 1], Tp[runs - 1]);
  }
  S->obs = SPL__POINTS(S->s);
  S->obs_w = S->w;
  S->start = start;
  S->nobs = S->neff;
  S->T = Tp;
  S->P = Pp;
  S->w = Wp;
  S->m = runs;
  S->n = runs + (S->per ? 1 : 0);
  S->A.N = columns(S->n, S->per);  /* the solve's, within set_memory's */
  S->A.p = S->A.N - S->A.nb;
  S->neff = 0;
  for (j = 0; j < runs; j++)
    if (Wp[j] > 0.0) S->neff++;
  if (S->neff < 3)
    return spl__fail(st, SPL_EARG,
                     spl__at(S->obs_w ? SPL_FIELD_WEIGHTS : SPL_FIELD_KNOTS,
                             SPL_ITEM_NONE, 0), NULL,
                     "smoothing needs at least 3 distinct knots with a "
                     "nonzero weight (got %zu)", S->neff);
  return SPL_OK;
}


/* The closed curve's last point made the first (spl__close_curve), its
** knots then made again as smoothing makes them: the closing segment's
** length from the copied point, and repeated points allowed, which the
** fit's recomputation would refuse. */
static spl_code close_tied (spl_spline *s, const spl_fit_opts *fo,
                            spl_status *st) {
  const spl_param param = s->param;
  spl_code rc;
  if (SPL__FIXED_KNOTS(s)) return spl__close_curve(s, st);
  s->param = SPL_PARAM_KNOTS;  /* the copy and its check, not the knots */
  rc = spl__close_curve(s, st);
  s->param = param;
  if (rc != SPL_OK) return rc;
  return spl__make_tied_knots(SPL__POINTS(s), s->n, s->d, fo, SPL__KNOTS(s),
                              st);
}


/* The block becomes that of the distinct knots: their knots and smoothed
** points moved to where a block of S->n points keeps them, which is the
** first spl_size(S->n, d) bytes of it. A placed block is then that size
** (what spl_copy copies and spl_attach checks); one made by spl_smooth
** keeps the size it was allocated with until moved (shrink_block). */
static void keep_distinct (spl_spline *s, const smoother *S) {
  memmove(SPL__KNOTS(s), S->T, S->n * sizeof(double));
  s->n = S->n;
  memmove(SPL__POINTS(s), S->P, S->n * S->d * sizeof(double));
  if (s->alloc == NULL) s->bytes = spl_size(s->n, s->d);
}


spl_code spl_smooth_solve (spl_spline *s, const spl_fit_opts *opts,
                           const spl_smooth_opts *sopts, void *scratch,
                           size_t scratch_size, spl_smooth_info *info,
                           spl_status *st) {
  spl_fit_opts fo;
  spl_smooth_opts so;
  smoother S;
  double *pool = NULL;
  size_t runs;
  spl_code rc;
  if (s == NULL)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_SPLINE, SPL_ITEM_NONE, 0),
                     NULL, "spline is NULL");
  s->solved = 0;
  fo = opts ? *opts : spl_fit_opts_default();
  so = sopts ? *sopts : spl_smooth_opts_default();
  if ((rc = check_fit_opts(&fo, st)) != SPL_OK) return rc;
  if ((rc = check_smooth_opts(&so, st)) != SPL_OK) return rc;
  memset(&S, 0, sizeof S);
  S.s = s;
  S.n = s->n;
  S.d = s->d;
  S.per = closes(&fo);
  S.m = S.per ? s->n - 1 : s->n;
  S.w = so.weights;
  S.T = SPL__KNOTS(s);
  S.P = SPL__POINTS(s);
  rc = spl__make_tied_knots(SPL__POINTS(s), S.n, S.d, &fo, SPL__KNOTS(s),
                            st);
  if (rc == SPL_EKNOTS && fo.param == SPL_PARAM_KNOTS)
    rc = repeated_knots(fo.knots, S.n, SPL__KNOTS(s), st);
  if (rc != SPL_OK) return rc;
  spl__store_recipe(s, &fo);
  if (S.per) {
    if (S.n < 4)  /* fewer than 3 distinct points: said as for weights */
      return check_weights(&S, st);
    if ((rc = close_tied(s, &fo, st)) != SPL_OK) return rc;
  }
  if ((rc = check_weights(&S, st)) != SPL_OK) return rc;
  S.nobs = S.neff;
  runs = spl__pool_count(SPL__KNOTS(s), S.m, so.tie_tolerance);
  if ((rc = set_memory(&S, runs < S.m, scratch, scratch_size, &pool, st))
      != SPL_OK)
    return rc;
  if (runs < S.m
      && (rc = pool_runs(&S, so.tie_tolerance, pool, runs, st)) != SPL_OK)
    return rc;
  S.off = SPL__ENDVAL(s);
  S.row = SPL__ENDVAL(s) + S.d;
  set_scales(&S);
  if ((rc = smooth(&S, &so, info, st)) != SPL_OK) return rc;
  if (S.per)
    memcpy(S.P + (S.n - 1) * S.d, S.P, S.d * sizeof(double));
  if (S.start != NULL) keep_distinct(s, &S);
  /* what it is now: the C2 spline through the smoothed points at the
  ** data's knots */
  fo.param = SPL_PARAM_KNOTS;
  fo.knots = SPL__KNOTS(s);
  spl__store_recipe(s, &fo);
  if ((rc = spl__refresh(s, 0, S.n - 1, SPL__FITTED, st)) != SPL_OK)
    return rc;
  s->solved = 1;
  return SPL_OK;
}


/* A block that smoothing shrank to its distinct knots, moved into one of
** its own size through its hook, so that its size matches its shape. */
static spl_code shrink_block (spl_spline **out, spl_status *st) {
  spl_spline *s = *out, *c;
  const size_t bytes = spl_size(s->n, s->d);
  if (s->bytes == bytes) return SPL_OK;
  if ((c = (spl_spline *)s->alloc(s->ud, NULL, 0, bytes)) == NULL)
    return spl__fail(st, SPL_ENOMEM, spl__at(SPL_FIELD_NONE, SPL_ITEM_NONE, 0),
                     NULL, "out of memory: %zu bytes for the smoothing of "
                     "%zu distinct knots", bytes, s->n);
  memcpy(c, s, bytes);
  c->bytes = bytes;
  spl_free(s);
  *out = c;
  return SPL_OK;
}


spl_code spl_smooth (const double *points, size_t n, size_t d,
                     const spl_fit_opts *opts, const spl_smooth_opts *sopts,
                     spl_alloc_fn alloc, void *ud, spl_spline **out,
                     spl_smooth_info *info, spl_status *st) {
  const size_t extra = scratch_bytes_of(points, n, d, opts, sopts);
  void *scratch = NULL;
  spl_spline *s;
  spl_code rc;
  if ((rc = spl__new_block(points, n, d, alloc, ud, out, st)) != SPL_OK)
    return rc;
  s = *out;
  if (extra > 0 && (scratch = s->alloc(s->ud, NULL, 0, extra)) == NULL)
    rc = spl__fail(st, SPL_ENOMEM, spl__at(SPL_FIELD_NONE, SPL_ITEM_NONE, 0),
                   NULL, "out of memory: %zu bytes of scratch for smoothing "
                   "%zu points", extra, n);
  else
    rc = spl_smooth_solve(s, opts, sopts, scratch, extra, info, st);
  if (scratch != NULL) s->alloc(s->ud, scratch, extra, 0);
  if (rc == SPL_OK) rc = shrink_block(out, st);
  if (rc != SPL_OK) {
    spl_free(*out);
    *out = NULL;
  }
  return rc;
}

/* }====================================================== */
