/*
** test_sweep.c -- meshes swept along a path: a torus's volume (by the
** divergence theorem over the triangles) and area against 2 pi^2 R r^2
** and 4 pi^2 R r as tol falls; every edge of a closed or capped tube
** shared by two triangles, once each way; outward normals; the seam of a
** closed path; u the arc length; a clipped range; scale and twist against
** their closed forms; the ribbon as the sweep of a segment; hard normals;
** float output; threads sweeping one spline at once; every bad input.
*/
#include <pthread.h>
#include <stdlib.h>

#include "helpers.h"

#define PI 3.141592653589793

typedef struct mesh {
  spl_sweep_sizes z;
  double *pos, *nrm, *uv, *rt, *rl;
  unsigned int *idx;
} mesh;

static void mesh_free (mesh *m) {
  free(m->pos); free(m->nrm); free(m->uv); free(m->rt); free(m->rl);
  free(m->idx);
}

/* The sweep of profile along s, into m (doubles), or fail the test. */
static void sweep_ok (const spl_spline *s, const double *profile, size_t np,
                      double tol, const spl_sweep_opts *o, mesh *m) {
  double *cum = (double *)malloc(spl_count(s) * sizeof(double));
  spl_mesh out;
  spl_status st;
  memset(m, 0, sizeof *m);
  assert_int_equal(spl_length_table(s, cum, NULL), SPL_OK);
  if (spl_sweep_size(s, cum, profile, np, tol, o, &m->z, &st) != SPL_OK) {
    print_error("sweep_size: %s\n", st.message);
    fail();
  }
  memset(&out, 0, sizeof out);
  out.positions = m->pos =
    (double *)malloc(m->z.vertices * 3 * sizeof(double));
  out.normals = m->nrm = (double *)malloc(m->z.vertices * 3 * sizeof(double));
  out.uvs = m->uv = (double *)malloc(m->z.vertices * 2 * sizeof(double));
  out.indices = m->idx =
    (unsigned int *)malloc((m->z.triangles * 3 + 1) * sizeof(unsigned));
  out.ring_t = m->rt = (double *)malloc(m->z.rings * sizeof(double));
  out.ring_l = m->rl = (double *)malloc(m->z.rings * sizeof(double));
  if (spl_sweep(s, cum, profile, np, tol, o, &m->z, &out, &st) != SPL_OK) {
    print_error("sweep: %s\n", st.message);
    fail();
  }
  free(cum);
}

/* A circle of radius r in m sides, counter-clockwise, the first point
** repeated at the end (m + 1 points). */
static void circle (double r, size_t m, double *p) {
  size_t i;
  for (i = 0; i < m; i++) {
    p[2 * i] = r * cos(2.0 * PI * (double)i / (double)m);
    p[2 * i + 1] = r * sin(2.0 * PI * (double)i / (double)m);
  }
  p[2 * m] = p[0];
  p[2 * m + 1] = p[1];
}

/* A periodic spline through n points of the circle of radius R in z = 0. */
static spl_spline *ring_path (double R, size_t n) {
  double *p = (double *)malloc(3 * (n + 1) * sizeof(double));
  spl_fit_opts o = spl_fit_opts_default();
  spl_spline *s;
  size_t i;
  for (i = 0; i <= n; i++) {
    const double a = 2.0 * PI * (double)(i % n) / (double)n;
    p[3 * i] = R * cos(a);
    p[3 * i + 1] = R * sin(a);
    p[3 * i + 2] = 0.0;
  }
  o.first.kind = o.last.kind = SPL_END_PERIODIC;
  s = fit_ok(p, n + 1, 3, &o);
  free(p);
  return s;
}

/* An open 3-D path: a quarter turn rising. */
static spl_spline *open_path (void) {
  static const double p[] = {0, 0, 0, 2, 0, 0.5, 4, 1, 1, 5, 3, 1.5, 5, 5, 2};
  return fit_ok(p, 5, 3, NULL);
}

static double length_of (const spl_spline *s) {
  double t0, t1, L;
  spl_domain(s, &t0, &t1);
  spl_length(s, t0, t1, &L, NULL);
  return L;
}

static void sub3 (const double *a, const double *b, double *c) {
  c[0] = a[0] - b[0]; c[1] = a[1] - b[1]; c[2] = a[2] - b[2];
}

static void cross (const double *a, const double *b, double *c) {
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

static double dot (const double *a, const double *b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* The enclosed volume (divergence theorem: sum of a . (b x c) / 6) and
** the area of the triangles. */
static void volume_area (const mesh *m, double *V, double *A) {
  size_t t;
  *V = *A = 0.0;
  for (t = 0; t < m->z.triangles; t++) {
    const double *a = m->pos + 3 * m->idx[3 * t];
    const double *b = m->pos + 3 * m->idx[3 * t + 1];
    const double *c = m->pos + 3 * m->idx[3 * t + 2];
    double bc[3], e1[3], e2[3], n[3];
    cross(b, c, bc);
    *V += dot(a, bc) / 6.0;
    sub3(b, a, e1);
    sub3(c, a, e2);
    cross(e1, e2, n);
    *A += 0.5 * sqrt(dot(n, n));
  }
}


static void torus_converges (void **state) {
  const double R = 1.0, r = 0.25;
  const double V0 = 2.0 * PI * PI * R * r * r, A0 = 4.0 * PI * PI * R * r;
  const double tols[3] = {1e-3, 1e-4, 1e-5};
  double last_v = 1.0, last_a = 1.0;
  spl_spline *s = ring_path(R, 64);
  const double L = length_of(s);
  int k;
  (void)state;
  for (k = 0; k < 3; k++) {
    /* the profile within tol of the circle too: r (1 - cos(pi / m)) <= tol */
    const size_t m = (size_t)ceil(PI / acos(1.0 - tols[k] / r));
    double *p = (double *)malloc(2 * (m + 1) * sizeof(double)), V, A, ev, ea;
    mesh M;
    circle(r, m, p);
    sweep_ok(s, p, m + 1, tols[k], NULL, &M);
    volume_area(&M, &V, &A);
    ev = fabs(V - V0) / V0;
    ea = fabs(A - A0) / A0;
    assert_true(V > 0.0);  /* outward: the divergence theorem's sign */
    assert_true(ev < last_v && ea < last_a);
    /* Pappus: the polygon's area times the path's length */
    assert_near(V, 0.5 * (double)m * r * r * sin(2.0 * PI / (double)m) * L,
                3.0 * tols[k]);
    last_v = ev;
    last_a = ea;
    mesh_free(&M);
    free(p);
  }
  assert_true(last_v < 1e-4);
  assert_true(last_a < 1e-4);
  spl_free(s);
}


/* Vertices welded by position (bit for bit): canonical ids. */
static const double *weld_pos;
static int by_position (const void *a, const void *b) {
  return memcmp(weld_pos + 3 * *(const size_t *)a,
                weld_pos + 3 * *(const size_t *)b, 3 * sizeof(double));
}

typedef struct dedge { size_t a, b; } dedge;
static int by_edge (const void *x, const void *y) {
  const dedge *p = (const dedge *)x, *q = (const dedge *)y;
  if (p->a != q->a) return p->a < q->a ? -1 : 1;
  if (p->b != q->b) return p->b < q->b ? -1 : 1;
  return 0;
}

static int has_edge (const dedge *E, size_t n, size_t a, size_t b) {
  dedge k;
  k.a = a;
  k.b = b;
  return bsearch(&k, E, n, sizeof k, by_edge) != NULL;
}

/* Every edge of the welded mesh in exactly two triangles, once in each
** direction (a closed surface, consistently oriented). */
static void assert_closed_surface (const mesh *m) {
  const size_t nv = m->z.vertices, nt = m->z.triangles;
  size_t *order = (size_t *)malloc(nv * sizeof(size_t));
  size_t *id = (size_t *)malloc(nv * sizeof(size_t));
  dedge *E = (dedge *)malloc(3 * nt * sizeof(dedge));
  size_t i, ne = 0, c = 0;
  for (i = 0; i < nv; i++) order[i] = i;
  weld_pos = m->pos;
  qsort(order, nv, sizeof(size_t), by_position);
  for (i = 0; i < nv; i++) {
    if (i > 0 && by_position(order + i, order + i - 1) != 0) c++;
    id[order[i]] = c;
  }
  for (i = 0; i < nt; i++) {
    int j;
    for (j = 0; j < 3; j++) {
      E[ne].a = id[m->idx[3 * i + j]];
      E[ne].b = id[m->idx[3 * i + (j + 1) % 3]];
      assert_true(E[ne].a != E[ne].b);  /* no degenerate triangle */
      ne++;
    }
  }
  qsort(E, ne, sizeof(dedge), by_edge);
  for (i = 0; i < ne; i++) {
    if (i > 0) assert_true(by_edge(E + i, E + i - 1) != 0);  /* once */
    assert_true(has_edge(E, ne, E[i].b, E[i].a));  /* and back */
  }
  free(order);
  free(id);
  free(E);
}


static void closed_tubes_are_closed (void **state) {
  /* an L: not convex, so its caps are ear-clipped */
  static const double ell[] = {0, 0, 0.4, 0, 0.4, 0.1, 0.1, 0.1, 0.1, 0.3,
                               0, 0.3, 0, 0};
  static const double box[] = {-0.2, -0.1, 0.2, -0.1, 0.2, -0.1, 0.2, 0.1,
                               0.2, 0.1, -0.2, 0.1, -0.2, 0.1, -0.2, -0.1,
                               -0.2, -0.1};
  double p[2 * 17];
  spl_spline *torus = ring_path(2.0, 12), *open = open_path();
  spl_sweep_opts o = spl_sweep_opts_default();
  mesh M;
  (void)state;
  circle(0.3, 16, p);
  sweep_ok(torus, p, 17, 1e-3, NULL, &M);
  assert_closed_surface(&M);
  mesh_free(&M);
  sweep_ok(open, p, 17, 1e-3, NULL, &M);  /* capped by default */
  assert_int_equal(M.z.vertices, M.z.rings * 17 + 2 * 16);
  assert_closed_surface(&M);
  mesh_free(&M);
  sweep_ok(open, ell, 7, 1e-3, NULL, &M);
  assert_int_equal(M.z.triangles, (M.z.rings - 1) * 12 + 2 * 4);
  assert_closed_surface(&M);
  {
    double V, A;
    volume_area(&M, &V, &A);
    assert_true(V > 0.0);
  }
  mesh_free(&M);
  o.hard = 1;
  sweep_ok(open, box, 9, 1e-3, &o, &M);  /* corners repeated: 4 faces */
  assert_int_equal(M.z.triangles, (M.z.rings - 1) * 8 + 2 * 2);
  assert_closed_surface(&M);
  mesh_free(&M);
  o.hard = 0;
  o.caps = SPL_CAPS_NO;
  sweep_ok(open, p, 17, 1e-3, &o, &M);
  assert_int_equal(M.z.vertices, M.z.rings * 17);
  mesh_free(&M);
  spl_free(torus);
  spl_free(open);
}


static void normals_point_outward (void **state) {
  double p[2 * 25];
  spl_spline *paths[2];
  int k;
  (void)state;
  paths[0] = ring_path(1.5, 16);
  paths[1] = open_path();
  circle(0.2, 24, p);
  for (k = 0; k < 2; k++) {
    mesh M;
    size_t i, j;
    sweep_ok(paths[k], p, 25, 1e-4, NULL, &M);
    for (i = 0; i < M.z.rings; i++) {
      double c[3];
      eval_ok(paths[k], M.rt[i], 0, c);
      for (j = 0; j < 25; j++) {
        const size_t v = i * 25 + j;
        double out[3];
        sub3(M.pos + 3 * v, c, out);
        assert_near(sqrt(dot(out, out)), 0.2, 1e-12);
        assert_near(dot(M.nrm + 3 * v, M.nrm + 3 * v), 1.0, 1e-12);
        assert_true(dot(M.nrm + 3 * v, out) / 0.2 > 0.999);
      }
    }
    mesh_free(&M);
    spl_free(paths[k]);
  }
}


static void closed_path_seam (void **state) {
  double p[2 * 9];
  spl_spline *s = ring_path(1.0, 8);
  const double L = length_of(s);
  mesh M;
  size_t R, nv, j;
  (void)state;
  circle(0.1, 8, p);
  sweep_ok(s, p, 9, 1e-3, NULL, &M);
  R = M.z.rings;
  nv = M.z.ring_vertices;
  assert_int_equal(nv, 9);
  assert_memory_equal(M.pos, M.pos + 3 * (R - 1) * nv, 3 * nv * sizeof(double));
  assert_memory_equal(M.nrm, M.nrm + 3 * (R - 1) * nv, 3 * nv * sizeof(double));
  for (j = 0; j < nv; j++) {
    assert_true(M.uv[2 * j] == 0.0);
    assert_near(M.uv[2 * ((R - 1) * nv + j)], L, 1e-12);
    assert_true(M.uv[2 * j + 1] == M.uv[2 * ((R - 1) * nv + j) + 1]);
  }
  /* the profile's seam: its last vertex where its first is, v the length */
  for (j = 0; j < R; j++) {
    assert_memory_equal(M.pos + 3 * j * nv, M.pos + 3 * (j * nv + 8),
                        3 * sizeof(double));
    assert_near(M.uv[2 * (j * nv + 8) + 1], 16 * 0.1 * sin(PI / 8), 1e-12);
  }
  mesh_free(&M);
  spl_free(s);
}


static void u_is_arc_length (void **state) {
  double p[2 * 9], t0, t1;
  spl_spline *s = open_path();
  spl_sweep_opts o = spl_sweep_opts_default();
  const double L = length_of(s);
  double range[2];
  mesh M;
  size_t i;
  (void)state;
  circle(0.1, 8, p);
  spl_domain(s, &t0, &t1);
  sweep_ok(s, p, 9, 1e-3, NULL, &M);
  assert_true(M.rt[0] == t0 && M.rt[M.z.rings - 1] == t1);
  for (i = 0; i < M.z.rings; i++) {
    double l;
    spl_length(s, t0, M.rt[i], &l, NULL);
    assert_near(M.rl[i], l, 1e-11 * L);
    assert_true(M.uv[2 * i * 9] == M.rl[i]);
    if (i > 0) assert_true(M.rt[i] > M.rt[i - 1]);
  }
  mesh_free(&M);
  /* normalised */
  o.uv_normalised = 1;
  sweep_ok(s, p, 9, 1e-3, &o, &M);
  assert_true(M.uv[0] == 0.0 && M.uv[1] == 0.0);
  assert_near(M.uv[2 * (M.z.rings * 9 - 1)], 1.0, 1e-12);
  assert_near(M.uv[2 * (M.z.rings * 9 - 1) + 1], 1.0, 1e-12);
  mesh_free(&M);
  /* a clipped range: rings from l0 to l1, u from 0 */
  range[0] = 0.25 * L;
  range[1] = 0.6 * L;
  o = spl_sweep_opts_default();
  o.range = range;
  sweep_ok(s, p, 9, 1e-3, &o, &M);
  assert_true(M.rl[0] == range[0] && M.rl[M.z.rings - 1] == range[1]);
  assert_true(M.uv[0] == 0.0);
  assert_near(M.uv[2 * (M.z.rings - 1) * 9], range[1] - range[0], 1e-15);
  for (i = 0; i < M.z.rings; i++) {
    double l, c[3];
    spl_length(s, t0, M.rt[i], &l, NULL);
    assert_near(M.rl[i], l, 1e-11 * L);
    eval_ok(s, M.rt[i], 0, c);
    assert_near(hypot(hypot(M.pos[27 * i] - c[0], M.pos[27 * i + 1] - c[1]),
                      M.pos[27 * i + 2] - c[2]), 0.1, 1e-12);
  }
  assert_int_equal(M.z.vertices, M.z.rings * 9 + 2 * 8);  /* capped */
  mesh_free(&M);
  spl_free(s);
}


static void scale_and_twist (void **state) {
  static const double line[] = {0, 0, 0, 10, 0, 0};
  static const double flat[] = {0, 0, 1, 0};
  static const double lin[] = {1.0, 0.5};
  double p[2 * 9], knots[2];
  spl_fit_opts fo = spl_fit_opts_default();
  spl_spline *s = open_path(), *straight = fit_ok(line, 2, 3, NULL), *taper;
  spl_sweep_opts o = spl_sweep_opts_default();
  const double L = length_of(s);
  mesh M;
  size_t i, j;
  (void)state;
  circle(0.1, 8, p);
  o.scale = 2.0;
  sweep_ok(s, p, 9, 1e-3, &o, &M);
  for (i = 0; i < M.z.rings; i++) {
    double c[3], d[3];
    eval_ok(s, M.rt[i], 0, c);
    sub3(M.pos + 27 * i + 6, c, d);
    assert_near(sqrt(dot(d, d)), 0.2, 1e-12);
  }
  mesh_free(&M);
  /* a taper: scale 1 at the start to 0.5 at the end, linear in length */
  knots[0] = 0.0;
  knots[1] = L;
  fo.param = SPL_PARAM_KNOTS;
  fo.knots = knots;
  taper = fit_ok(lin, 2, 1, &fo);
  o = spl_sweep_opts_default();
  o.scale_by = taper;
  sweep_ok(s, p, 9, 1e-3, &o, &M);
  for (i = 0; i < M.z.rings; i++) {
    double c[3], d[3];
    eval_ok(s, M.rt[i], 0, c);
    sub3(M.pos + 27 * i + 3, c, d);
    assert_near(sqrt(dot(d, d)), 0.1 * (1.0 - 0.5 * M.rl[i] / L), 1e-12);
  }
  /* the normals lean back as the tube narrows:
     n . T = slope / sqrt(1 + slope^2) */
  {
    spl_pose f;
    double cum[5], Tn;
    const double slope = 0.1 * 0.5 / L;
    spl_length_table(s, cum, NULL);
    spl_frames(s, cum, M.rt + 5, 1, NULL, &f, NULL);
    Tn = dot(M.nrm + 3 * (5 * 9 + 2), f.tangent);
    assert_near(Tn, slope / sqrt(1.0 + slope * slope), 1e-4);
  }
  mesh_free(&M);
  /* twist along a straight line: the edge x = 1 turns as B cos a - N sin a */
  o = spl_sweep_opts_default();
  o.twist = 0.3;
  sweep_ok(straight, flat, 2, 1e-3, &o, &M);
  {
    spl_pose f;
    double cum[2], t0 = 0.0;
    spl_length_table(straight, cum, NULL);
    spl_frames(straight, cum, &t0, 1, NULL, &f, NULL);
    for (i = 0; i < M.z.rings; i++) {
      const double a = 0.3 * M.rl[i];
      for (j = 0; j < 3; j++)
        assert_near(M.pos[3 * (2 * i + 1) + j],
                    f.point[j] + M.rl[i] * f.tangent[j]
                    + cos(a) * f.binormal[j] - sin(a) * f.normal[j], 1e-12);
      if (i > 0)  /* dense enough: an edge of 1 twisted by dphi, 1 dphi / 4 */
        assert_true(0.3 * (M.rl[i] - M.rl[i - 1]) / 4.0 <= 1e-3);
    }
    assert_true(M.z.rings >= (size_t)(0.3 * 10.0 / 4e-3));
  }
  mesh_free(&M);
  spl_free(taper);
  spl_free(straight);
  spl_free(s);
}


static void ribbon_is_a_swept_segment (void **state) {
  static const double p2[] = {0, 0, 3, 1, 5, -1, 8, 2};
  const double w = 0.6, seg[4] = {-0.3, 0, 0.3, 0};
  const double tiny[4] = {-1e-9, 0, 1e-9, 0};
  spl_spline *s2 = fit_ok(p2, 4, 2, NULL), *s3 = open_path();
  double cum[5], *ts, *left, *right;
  size_t count, i, k = 0;
  spl_mesh out;
  spl_sweep_sizes z;
  double *pos, *rt, *rl;
  (void)state;
  /* 2-D: the rings include the ribbon's points; there the edges agree */
  spl_length_table(s2, cum, NULL);
  spl_ribbon(s2, cum, w, 1e-3, NULL, NULL, NULL, NULL, 0, &count, NULL);
  ts = (double *)malloc(count * 5 * sizeof(double));
  left = ts + count;
  right = left + 2 * count;
  assert_int_equal(spl_ribbon(s2, cum, w, 1e-3, NULL, ts, left, right, count,
                              &count, NULL), SPL_OK);
  assert_int_equal(spl_sweep_size(s2, cum, seg, 2, 1e-3, NULL, &z, NULL),
                   SPL_OK);
  assert_true(z.rings >= count);
  memset(&out, 0, sizeof out);
  out.positions = pos = (double *)malloc(z.vertices * 2 * sizeof(double));
  out.ring_t = rt = (double *)malloc(z.rings * sizeof(double));
  out.ring_l = rl = (double *)malloc(z.rings * sizeof(double));
  assert_int_equal(spl_sweep(s2, cum, seg, 2, 1e-3, NULL, &z, &out, NULL),
                   SPL_OK);
  for (i = 0; i < z.rings && k < count; i++)
    if (rt[i] == ts[k]) {
      assert_memory_equal(pos + 4 * i, left + 2 * k, 2 * sizeof(double));
      assert_memory_equal(pos + 4 * i + 2, right + 2 * k, 2 * sizeof(double));
      k++;
    }
  assert_int_equal(k, count);
  free(ts); free(pos); free(rt); free(rl);
  /* 3-D, a profile of no reach to speak of: the same rings, the same bits */
  spl_length_table(s3, cum, NULL);
  spl_ribbon(s3, cum, 2e-9, 1e-3, NULL, NULL, NULL, NULL, 0, &count, NULL);
  ts = (double *)malloc(count * 7 * sizeof(double));
  left = ts + count;
  right = left + 3 * count;
  spl_ribbon(s3, cum, 2e-9, 1e-3, NULL, ts, left, right, count, &count, NULL);
  assert_int_equal(spl_sweep_size(s3, cum, tiny, 2, 1e-3, NULL, &z, NULL),
                   SPL_OK);
  assert_int_equal(z.rings, count);
  out.positions = pos = (double *)malloc(z.vertices * 3 * sizeof(double));
  out.ring_t = rt = (double *)malloc(z.rings * sizeof(double));
  out.ring_l = rl = (double *)malloc(z.rings * sizeof(double));
  assert_int_equal(spl_sweep(s3, cum, tiny, 2, 1e-3, NULL, &z, &out, NULL),
                   SPL_OK);
  for (i = 0; i < count; i++) {
    assert_true(rt[i] == ts[i]);
    assert_memory_equal(pos + 6 * i, left + 3 * i, 3 * sizeof(double));
    assert_memory_equal(pos + 6 * i + 3, right + 3 * i, 3 * sizeof(double));
  }
  free(ts); free(pos); free(rt); free(rl);
  spl_free(s2);
  spl_free(s3);
}


static void hard_and_float_output (void **state) {
  static const double sq[] = {-1, -1, 1, -1, 1, 1, -1, 1, -1, -1};
  spl_spline *s = open_path();
  spl_sweep_opts o = spl_sweep_opts_default();
  double cum[5];
  spl_sweep_sizes z;
  spl_mesh out;
  float *f;
  mesh M;
  size_t i, j;
  (void)state;
  o.hard = 1;
  sweep_ok(s, sq, 5, 1e-2, &o, &M);
  assert_int_equal(M.z.ring_vertices, 8);
  for (i = 0; i < M.z.rings; i++)
    for (j = 0; j < 8; j += 2) {  /* a face's two vertices: about one normal */
      const double *a = M.nrm + 3 * (i * 8 + j), *b = a + 3;
      double e[3], c[3];
      assert_true(dot(a, b) > 0.99);
      sub3(M.pos + 3 * (i * 8 + j + 1), M.pos + 3 * (i * 8 + j), e);
      assert_near(dot(a, e), 0.0, 1e-12);  /* across the face: flat */
      eval_ok(s, M.rt[i], 0, c);
      sub3(M.pos + 3 * (i * 8 + j), c, e);
      assert_true(dot(a, e) > 0.0);
    }
  /* floats: the doubles rounded, at their offsets, the rest untouched */
  spl_length_table(s, cum, NULL);
  assert_int_equal(spl_sweep_size(s, cum, sq, 5, 1e-2, &o, &z, NULL), SPL_OK);
  f = (float *)malloc(z.vertices * 10 * sizeof(float));
  for (i = 0; i < z.vertices * 10; i++) f[i] = -7.0f;
  memset(&out, 0, sizeof out);
  out.floats = f;
  out.stride = 10;
  out.position_at = 1;
  out.normal_at = 4;
  out.uv_at = 7;
  out.ring_t = M.rt;
  out.ring_l = M.rl;
  assert_int_equal(spl_sweep(s, cum, sq, 5, 1e-2, &o, &z, &out, NULL), SPL_OK);
  for (i = 0; i < z.vertices; i++) {
    assert_true(f[10 * i] == -7.0f && f[10 * i + 9] == -7.0f);
    for (j = 0; j < 3; j++) {
      assert_true(f[10 * i + 1 + j] == (float)M.pos[3 * i + j]);
      assert_true(f[10 * i + 4 + j] == (float)M.nrm[3 * i + j]);
    }
    assert_true(f[10 * i + 7] == (float)M.uv[2 * i]);
    assert_true(f[10 * i + 8] == (float)M.uv[2 * i + 1]);
  }
  out.stride = 8;  /* uv at 7 needs 9 */
  assert_int_equal(spl_sweep(s, cum, sq, 5, 1e-2, &o, &z, &out, NULL),
                   SPL_ESIZE);
  free(f);
  mesh_free(&M);
  spl_free(s);
}


/* A range is a clip: its rings' frames are the whole path's. The flat
** profile's edge x = 1 is P + B; B at the range's start against
** spl_frames over 4000 samples of the whole path (closed on a loop). */
static void range_keeps_the_frames (void **state) {
  static const double loop[] = {0, 0, 0, 4, 0, 1, 5, 4, -1, 1, 5, 2,
                                -2, 2, 0, 0, 0, 0};
  static const double flat[] = {0, 0, 1, 0};
  enum { M = 4000 };
  spl_fit_opts fo = spl_fit_opts_default();
  spl_spline *paths[2];
  int k;
  (void)state;
  fo.first.kind = fo.last.kind = SPL_END_PERIODIC;
  paths[0] = open_path();
  paths[1] = fit_ok(loop, 6, 3, &fo);
  for (k = 0; k < 2; k++) {
    const spl_spline *s = paths[k];
    const double L = length_of(s);
    double range[2], cum[6], t0, t1;
    double *ts = (double *)malloc((M + 1) * sizeof(double));
    spl_pose *f = (spl_pose *)malloc((M + 1) * sizeof(spl_pose));
    spl_sweep_opts o = spl_sweep_opts_default();
    size_t i, j, at = 0;
    mesh Mr;
    range[0] = 0.37 * L;
    range[1] = 0.8 * L;
    o.range = range;
    sweep_ok(s, flat, 2, 1e-4, &o, &Mr);
    spl_length_table(s, cum, NULL);
    spl_domain(s, &t0, &t1);
    for (i = 0; i < M; i++) {  /* the range's t among evenly spaced ones */
      ts[at++] = t0 + (t1 - t0) * (double)i / (double)(M - 1);
      if (i + 1 < M && Mr.rt[0] > ts[at - 1]
          && Mr.rt[0] < t0 + (t1 - t0) * (double)(i + 1) / (double)(M - 1))
        ts[at++] = Mr.rt[0];
    }
    ts[at - 1] = t1;
    assert_int_equal(spl_frames(s, cum, ts, at, NULL, f, NULL), SPL_OK);
    for (i = 0; i < at; i++) if (ts[i] == Mr.rt[0]) break;
    assert_true(i < at);
    for (j = 0; j < 3; j++)
      assert_near(Mr.pos[3 + j] - Mr.pos[j], f[i].binormal[j], 1e-6);
    mesh_free(&Mr);
    free(ts);
    free(f);
    spl_free(paths[k]);
  }
}


typedef struct job {
  const spl_spline *s;
  const double *profile;
  mesh m;
} job;

static void *sweep_job (void *ud) {
  job *J = (job *)ud;
  spl_sweep_opts o = spl_sweep_opts_default();
  o.twist = 0.2;
  sweep_ok(J->s, J->profile, 17, 1e-3, &o, &J->m);
  return NULL;
}

/* Four threads sweep one spline at once: each mesh the one thread's. */
static void threads_share_a_spline (void **state) {
  enum { THREADS = 4 };
  double p[2 * 17];
  spl_spline *s = open_path();
  pthread_t th[THREADS];
  job jobs[THREADS + 1];
  int k;
  (void)state;
  circle(0.2, 16, p);
  for (k = 0; k <= THREADS; k++) { jobs[k].s = s; jobs[k].profile = p; }
  sweep_job(&jobs[THREADS]);
  for (k = 0; k < THREADS; k++)
    assert_int_equal(pthread_create(&th[k], NULL, sweep_job, &jobs[k]), 0);
  for (k = 0; k < THREADS; k++) assert_int_equal(pthread_join(th[k], NULL), 0);
  for (k = 0; k < THREADS; k++) {
    const mesh *a = &jobs[k].m, *b = &jobs[THREADS].m;
    assert_int_equal(a->z.vertices, b->z.vertices);
    assert_memory_equal(a->pos, b->pos, 3 * b->z.vertices * sizeof(double));
    assert_memory_equal(a->nrm, b->nrm, 3 * b->z.vertices * sizeof(double));
    assert_memory_equal(a->idx, b->idx, 3 * b->z.triangles * sizeof(unsigned));
    mesh_free(&jobs[k].m);
  }
  mesh_free(&jobs[THREADS].m);
  spl_free(s);
}


static void bad_input (void **state) {
  static const double seg[] = {-0.5, 0, 0.5, 0};
  static const double one[] = {0, 0};
  static const double p1[] = {0, 1, 2, 3};
  static const double p4[] = {0, 0, 0, 0, 1, 0, 0, 0, 2, 1, 0, 0};
  double cum[5], range[2] = {-1.0, 1.0}, nanp[4] = {0, 0, 1, 0};
  spl_spline *s = open_path(), *s1 = fit_ok(p1, 4, 1, NULL);
  spl_spline *s4 = fit_ok(p4, 3, 4, NULL);
  spl_sweep_opts o = spl_sweep_opts_default();
  spl_sweep_sizes z;
  spl_status st;
  (void)state;
  spl_length_table(s, cum, NULL);
  assert_fails(spl_sweep_size(s, cum, one, 1, 1e-3, NULL, &z, &st), st,
               SPL_EARG, "at least 2 points");
  assert_int_equal(st.field, SPL_FIELD_PROFILE);
  assert_fails(spl_sweep_size(s, cum, NULL, 2, 1e-3, NULL, &z, &st), st,
               SPL_EARG, "profile");
  nanp[2] = NAN;
  assert_fails(spl_sweep_size(s, cum, nanp, 2, 1e-3, NULL, &z, &st), st,
               SPL_ENONFINITE, "profile point 2");
  assert_int_equal(st.index, 1);
  assert_fails(spl_sweep_size(s, cum, seg, 2, 0.0, NULL, &z, &st), st,
               SPL_EARG, "tolerance");
  assert_fails(spl_sweep_size(s, cum, seg, 2, -1.0, NULL, &z, &st), st,
               SPL_EARG, "tolerance");
  assert_int_equal(st.field, SPL_FIELD_TOLERANCE);
  o.range = range;
  assert_fails(spl_sweep_size(s, cum, seg, 2, 1e-3, &o, &z, &st), st,
               SPL_EDOMAIN, "range");
  range[0] = 1.0;
  range[1] = cum[4] + 1.0;
  assert_fails(spl_sweep_size(s, cum, seg, 2, 1e-3, &o, &z, &st), st,
               SPL_EDOMAIN, "range");
  assert_int_equal(st.field, SPL_FIELD_RANGE);
  range[1] = 0.5;
  assert_fails(spl_sweep_size(s, cum, seg, 2, 1e-3, &o, &z, &st), st,
               SPL_EDOMAIN, "l0 < l1");
  o = spl_sweep_opts_default();
  spl_length_table(s1, cum, NULL);
  assert_fails(spl_sweep_size(s1, cum, seg, 2, 1e-3, NULL, &z, &st), st,
               SPL_EARG, "dimension 1");
  spl_length_table(s4, cum, NULL);
  assert_fails(spl_sweep_size(s4, cum, seg, 2, 1e-3, NULL, &z, &st), st,
               SPL_EARG, "dimension 4");
  spl_length_table(s, cum, NULL);
  o.caps = SPL_CAPS_YES;
  assert_fails(spl_sweep_size(s, cum, seg, 2, 1e-3, &o, &z, &st), st,
               SPL_EARG, "caps need a closed profile");
  o = spl_sweep_opts_default();
  o.scale = -1.0;
  assert_fails(spl_sweep_size(s, cum, seg, 2, 1e-3, &o, &z, &st), st,
               SPL_EARG, "scale");
  o.scale = 1.0;
  o.twist = INFINITY;
  assert_fails(spl_sweep_size(s, cum, seg, 2, 1e-3, &o, &z, &st), st,
               SPL_EARG, "twist");
  assert_fails(spl_sweep_size(s, NULL, seg, 2, 1e-3, NULL, &z, &st), st,
               SPL_EARG, "cum");
  assert_fails(spl_sweep_size(NULL, cum, seg, 2, 1e-3, NULL, &z, &st), st,
               SPL_EARG, "");
  spl_free(s);
  spl_free(s1);
  spl_free(s4);
}


int main (void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(torus_converges),
    cmocka_unit_test(closed_tubes_are_closed),
    cmocka_unit_test(normals_point_outward),
    cmocka_unit_test(closed_path_seam),
    cmocka_unit_test(u_is_arc_length),
    cmocka_unit_test(scale_and_twist),
    cmocka_unit_test(ribbon_is_a_swept_segment),
    cmocka_unit_test(hard_and_float_output),
    cmocka_unit_test(range_keeps_the_frames),
    cmocka_unit_test(threads_share_a_spline),
    cmocka_unit_test(bad_input),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
