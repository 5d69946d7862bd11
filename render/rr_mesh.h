/* rr_mesh.h - triangle meshes: CPU builder, primitives, OBJ asset, GPU upload. */
#ifndef RR_MESH_H
#define RR_MESH_H

#include <stddef.h>
#include <stdint.h>

#include "rr_gl.h"

typedef struct rr_cpu_mesh {
    float *v;        /* interleaved position (3) + normal (3) */
    size_t nv, capv; /* vertices */
    uint32_t *idx;
    size_t ni, capi;
    int oom; /* an allocation failed: the mesh is incomplete (upload refuses it) */
} rr_cpu_mesh;

typedef struct rr_mesh {
    GLuint vao, vbo, ebo;
    GLsizei count; /* indices */
} rr_mesh;

void rr_cpu_free(rr_cpu_mesh *m);
uint32_t rr_cpu_vertex(rr_cpu_mesh *m, const double p[3], const double n[3]);
void rr_cpu_tri(rr_cpu_mesh *m, uint32_t a, uint32_t b, uint32_t c);
/* Recomputes smooth normals from the triangles (area weighted). */
void rr_cpu_smooth_normals(rr_cpu_mesh *m);

/* Primitives (unit size; scale with the model matrix). */
void rr_prim_cylinder(rr_cpu_mesh *m, int seg, int caps); /* r 1, z in [0,1] */
void rr_prim_cone(rr_cpu_mesh *m, int seg);               /* base r 1 at z 0, tip z 1 */
void rr_prim_sphere(rr_cpu_mesh *m, int seg, int rings);  /* r 1 */
void rr_prim_box(rr_cpu_mesh *m);                         /* [-1,1]^3 */
void rr_prim_disc(rr_cpu_mesh *m, int seg);               /* r 1 in z = 0, both faces */
/* Tube of radius r along a polyline of n points (xyz triples). */
void rr_prim_tube(rr_cpu_mesh *m, const double *pts, size_t n, double r, int seg);

/* The visual hull: groups base and cushion (triangles), cage (polylines as
 * tubes of radius cage_r).  Body axes from F, metres. */
typedef struct rr_hull {
    rr_cpu_mesh base, cushion, cage;
    double wl_max; /* lowest point (cushion bottom) */
} rr_hull;
int rr_hull_load(const char *path, double cage_r, rr_hull *h, char *err, size_t errlen);
void rr_hull_free(rr_hull *h);

/* Returns -1 (nothing uploaded) if m->oom. */
/* Attributes 0 (position) and 1 (normal) of interleaved 6-float vertices, for
 * the bound vertex array and buffer. */
void rr_vertex_layout(void);
int rr_mesh_upload(rr_mesh *g, const rr_cpu_mesh *m);
void rr_mesh_draw(const rr_mesh *g);
void rr_mesh_free(rr_mesh *g);

#endif
