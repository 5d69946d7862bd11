/* rr_mesh.c - mesh building and the OBJ visual hull. */
#include "rr_mesh.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rr_math.h"

/* Grows *p to hold need elements; returns 0, or -1 (p untouched) when out of memory. */
static int grow(void **p, size_t *cap, size_t need, size_t elem)
{
    if (need <= *cap)
        return 0;
    size_t c = *cap ? *cap : 256;
    while (c < need)
        c *= 2;
    void *q = realloc(*p, c * elem);
    if (!q)
        return -1;
    *p = q;
    *cap = c;
    return 0;
}

void rr_cpu_free(rr_cpu_mesh *m)
{
    free(m->v);
    free(m->idx);
    memset(m, 0, sizeof *m);
}

uint32_t rr_cpu_vertex(rr_cpu_mesh *m, const double p[3], const double n[3])
{
    if (m->oom || grow((void **)&m->v, &m->capv, m->nv + 1, 6 * sizeof(float)) != 0) {
        m->oom = 1;
        return 0;
    }
    float *o = m->v + 6 * m->nv;
    for (int i = 0; i < 3; i++) {
        o[i] = (float)p[i];
        o[3 + i] = (float)(n ? n[i] : 0.0);
    }
    return (uint32_t)m->nv++;
}

void rr_cpu_tri(rr_cpu_mesh *m, uint32_t a, uint32_t b, uint32_t c)
{
    if (m->oom || grow((void **)&m->idx, &m->capi, m->ni + 3, sizeof(uint32_t)) != 0) {
        m->oom = 1;
        return;
    }
    m->idx[m->ni++] = a;
    m->idx[m->ni++] = b;
    m->idx[m->ni++] = c;
}

void rr_cpu_smooth_normals(rr_cpu_mesh *m)
{
    double *acc = calloc(m->nv * 3 + 1, sizeof *acc);
    if (!acc) {
        m->oom = 1;
        return;
    }
    for (size_t t = 0; t + 2 < m->ni; t += 3) {
        const float *a = m->v + 6 * m->idx[t], *b = m->v + 6 * m->idx[t + 1],
                    *c = m->v + 6 * m->idx[t + 2];
        double e1[3], e2[3], n[3];
        for (int i = 0; i < 3; i++) {
            e1[i] = (double)b[i] - (double)a[i];
            e2[i] = (double)c[i] - (double)a[i];
        }
        rc_cross(e1, e2, n);
        for (int k = 0; k < 3; k++)
            for (int i = 0; i < 3; i++)
                acc[3 * m->idx[t + (size_t)k] + (size_t)i] += n[i];
    }
    for (size_t v = 0; v < m->nv; v++) {
        rr_v3_normalize(acc + 3 * v);
        for (int i = 0; i < 3; i++)
            m->v[6 * v + 3 + (size_t)i] = (float)acc[3 * v + (size_t)i];
    }
    free(acc);
}

void rr_prim_cylinder(rr_cpu_mesh *m, int seg, int caps)
{
    uint32_t base = (uint32_t)m->nv;
    for (int i = 0; i <= seg; i++) {
        double a = 2 * M_PI * i / seg, c = cos(a), s = sin(a);
        double n[3] = {c, s, 0};
        double p0[3] = {c, s, 0}, p1[3] = {c, s, 1};
        rr_cpu_vertex(m, p0, n);
        rr_cpu_vertex(m, p1, n);
    }
    for (uint32_t i = 0; i < (uint32_t)seg; i++) {
        uint32_t a = base + 2 * i;
        rr_cpu_tri(m, a, a + 2, a + 1);
        rr_cpu_tri(m, a + 1, a + 2, a + 3);
    }
    if (!caps)
        return;
    for (int z = 0; z <= 1; z++) {
        double n[3] = {0, 0, z ? 1.0 : -1.0};
        double c0[3] = {0, 0, (double)z};
        uint32_t cen = rr_cpu_vertex(m, c0, n);
        uint32_t first = (uint32_t)m->nv;
        for (int i = 0; i <= seg; i++) {
            double a = 2 * M_PI * i / seg;
            double p[3] = {cos(a), sin(a), (double)z};
            rr_cpu_vertex(m, p, n);
        }
        for (uint32_t i = 0; i < (uint32_t)seg; i++) {
            if (z)
                rr_cpu_tri(m, cen, first + i, first + i + 1);
            else
                rr_cpu_tri(m, cen, first + i + 1, first + i);
        }
    }
}

void rr_prim_cone(rr_cpu_mesh *m, int seg)
{
    for (int i = 0; i < seg; i++) {
        double a0 = 2 * M_PI * i / seg, a1 = 2 * M_PI * (i + 1) / seg, am = (a0 + a1) / 2;
        double k = 1 / sqrt(2.0);
        double n0[3] = {cos(a0) * k, sin(a0) * k, k}, n1[3] = {cos(a1) * k, sin(a1) * k, k},
               nm[3] = {cos(am) * k, sin(am) * k, k};
        double p0[3] = {cos(a0), sin(a0), 0}, p1[3] = {cos(a1), sin(a1), 0}, tip[3] = {0, 0, 1};
        uint32_t A = rr_cpu_vertex(m, p0, n0), B = rr_cpu_vertex(m, p1, n1),
                 T = rr_cpu_vertex(m, tip, nm);
        rr_cpu_tri(m, A, B, T);
        double nd[3] = {0, 0, -1}, c[3] = {0, 0, 0};
        uint32_t C = rr_cpu_vertex(m, c, nd), A2 = rr_cpu_vertex(m, p0, nd),
                 B2 = rr_cpu_vertex(m, p1, nd);
        rr_cpu_tri(m, C, B2, A2);
    }
}

void rr_prim_sphere(rr_cpu_mesh *m, int seg, int rings)
{
    uint32_t base = (uint32_t)m->nv;
    for (int r = 0; r <= rings; r++) {
        double th = M_PI * r / rings;
        for (int i = 0; i <= seg; i++) {
            double ph = 2 * M_PI * i / seg;
            double p[3] = {sin(th) * cos(ph), sin(th) * sin(ph), cos(th)};
            rr_cpu_vertex(m, p, p);
        }
    }
    uint32_t w = (uint32_t)seg + 1;
    for (uint32_t r = 0; r < (uint32_t)rings; r++)
        for (uint32_t i = 0; i < (uint32_t)seg; i++) {
            uint32_t a = base + r * w + i, b = a + w;
            rr_cpu_tri(m, a, b, a + 1);
            rr_cpu_tri(m, a + 1, b, b + 1);
        }
}

void rr_prim_box(rr_cpu_mesh *m)
{
    for (int ax = 0; ax < 3; ax++)
        for (int sg = -1; sg <= 1; sg += 2) {
            double n[3] = {0, 0, 0};
            n[ax] = sg;
            int u = (ax + 1) % 3, v = (ax + 2) % 3;
            uint32_t q[4];
            const double cu[4] = {-1, 1, 1, -1}, cv[4] = {-1, -1, 1, 1};
            for (int k = 0; k < 4; k++) {
                double p[3];
                p[ax] = sg;
                p[u] = cu[k];
                p[v] = cv[k];
                q[k] = rr_cpu_vertex(m, p, n);
            }
            if (sg > 0) {
                rr_cpu_tri(m, q[0], q[1], q[2]);
                rr_cpu_tri(m, q[0], q[2], q[3]);
            } else {
                rr_cpu_tri(m, q[0], q[2], q[1]);
                rr_cpu_tri(m, q[0], q[3], q[2]);
            }
        }
}

void rr_prim_disc(rr_cpu_mesh *m, int seg)
{
    for (int side = 0; side < 2; side++) {
        double n[3] = {0, 0, side ? -1.0 : 1.0}, c[3] = {0, 0, 0};
        uint32_t cen = rr_cpu_vertex(m, c, n), first = (uint32_t)m->nv;
        for (int i = 0; i <= seg; i++) {
            double a = 2 * M_PI * i / seg;
            double p[3] = {cos(a), sin(a), 0};
            rr_cpu_vertex(m, p, n);
        }
        for (uint32_t i = 0; i < (uint32_t)seg; i++) {
            if (side)
                rr_cpu_tri(m, cen, first + i + 1, first + i);
            else
                rr_cpu_tri(m, cen, first + i, first + i + 1);
        }
    }
}

void rr_prim_tube(rr_cpu_mesh *m, const double *pts, size_t n, double r, int seg)
{
    if (n < 2)
        return;
    uint32_t base = (uint32_t)m->nv;
    double prev_x[3] = {0, 0, 0};
    for (size_t k = 0; k < n; k++) {
        double t[3];
        const double *a = pts + 3 * (k > 0 ? k - 1 : 0), *b = pts + 3 * (k + 1 < n ? k + 1 : n - 1);
        rr_v3_sub(b, a, t);
        rr_v3_normalize(t);
        double R[9];
        rr_basis_from_z(t, R);
        double x[3] = {R[0], R[3], R[6]};
        if (k > 0) { /* parallel transport: keep the frame from twisting */
            double d = rc_dot(prev_x, t);
            for (int i = 0; i < 3; i++)
                x[i] = prev_x[i] - d * t[i];
            if (rr_v3_norm(x) < 1e-6) {
                x[0] = R[0];
                x[1] = R[3];
                x[2] = R[6];
            }
            rr_v3_normalize(x);
        }
        double y[3];
        rc_cross(t, x, y);
        memcpy(prev_x, x, sizeof x);
        for (int i = 0; i <= seg; i++) {
            double a2 = 2 * M_PI * i / seg, c = cos(a2), s = sin(a2);
            double nn[3], p[3];
            for (int j = 0; j < 3; j++) {
                nn[j] = c * x[j] + s * y[j];
                p[j] = pts[3 * k + (size_t)j] + r * nn[j];
            }
            rr_cpu_vertex(m, p, nn);
        }
    }
    uint32_t w = (uint32_t)seg + 1;
    for (uint32_t k = 0; k + 1 < (uint32_t)n; k++)
        for (uint32_t i = 0; i < (uint32_t)seg; i++) {
            uint32_t a = base + k * w + i, b = a + w;
            rr_cpu_tri(m, a, a + 1, b);
            rr_cpu_tri(m, a + 1, b + 1, b);
        }
}

/* Parses "12", "12/3", "12//4", "12/3/4": the vertex index, 1-based (or negative). */
static long obj_index(const char **s)
{
    char *end;
    long v = strtol(*s, &end, 10);
    if (end == *s)
        return 0;
    while (*end && *end != ' ' && *end != '\t' && *end != '\n' && *end != '\r')
        end++;
    *s = end;
    return v;
}

/* The next vertex index of an f or l record, resolved against np vertices
 * (negative = relative): 1 and *k in 1..np, 0 at the end of the record,
 * -1 for a bad index. */
static int obj_next_index(const char **s, size_t np, long *k)
{
    while (**s == ' ' || **s == '\t')
        (*s)++;
    if (!**s || **s == '\n' || **s == '\r')
        return 0;
    long v = obj_index(s);
    if (v < 0)
        v = (long)np + 1 + v;
    if (v < 1 || (size_t)v > np)
        return -1;
    *k = v;
    return 1;
}

int rr_hull_load(const char *path, double cage_r, rr_hull *h, char *err, size_t errlen)
{
    memset(h, 0, sizeof *h);
    FILE *fp = fopen(path, "r");
    if (!fp) {
        snprintf(err, errlen, "%s: cannot open visual hull: %s (set ROTOCHUTE_ASSETS?)", path,
                 strerror(errno));
        return -1;
    }
    double *pos = NULL;
    size_t np = 0, capp = 0;
    uint32_t *map_b = NULL, *map_c = NULL; /* obj vertex -> mesh vertex, per group */
    size_t mapn_b = 0, mapn_c = 0;
    double *line = NULL;
    size_t capl = 0;
    int group = 0; /* 0 none, 1 base, 2 cushion, 3 cage */
    char buf[65536];
    int rc = -1;
    long lineno = 0;
    while (fgets(buf, sizeof buf, fp)) {
        lineno++;
        if (buf[0] == 'v' && buf[1] == ' ') {
            if (grow((void **)&pos, &capp, np + 1, 3 * sizeof(double)) != 0) {
                snprintf(err, errlen, "out of memory");
                goto end;
            }
            if (sscanf(buf + 2, "%lf %lf %lf", &pos[3 * np], &pos[3 * np + 1], &pos[3 * np + 2]) !=
                3) {
                snprintf(err, errlen, "%s:%ld: bad vertex", path, lineno);
                goto end;
            }
            if (pos[3 * np + 2] > h->wl_max)
                h->wl_max = pos[3 * np + 2];
            np++;
        } else if (buf[0] == 'g' && buf[1] == ' ') {
            char name[64] = "";
            sscanf(buf + 2, "%63s", name);
            group = !strcmp(name, "base")      ? 1
                    : !strcmp(name, "cushion") ? 2
                    : !strcmp(name, "cage")    ? 3
                                               : 0;
        } else if (buf[0] == 'f' && buf[1] == ' ') {
            rr_cpu_mesh *m = group == 2 ? &h->cushion : group == 3 ? &h->cage : &h->base;
            uint32_t **map = group == 2 ? &map_c : &map_b;
            size_t *mapn = group == 2 ? &mapn_c : &mapn_b;
            if (group == 3) /* faces in the cage group: treat as base material */
                m = &h->base;
            if (*mapn < np + 1) {
                uint32_t *nm = realloc(*map, (np + 1) * sizeof **map);
                if (!nm) {
                    snprintf(err, errlen, "out of memory");
                    goto end;
                }
                for (size_t i = *mapn; i <= np; i++)
                    nm[i] = UINT32_MAX;
                *map = nm;
                *mapn = np + 1;
            }
            const char *s = buf + 2;
            uint32_t vi[64];
            int nvtx = 0;
            for (;;) {
                long k;
                int got = obj_next_index(&s, np, &k);
                if (got == 0)
                    break;
                if (got < 0 || nvtx >= 64) {
                    snprintf(err, errlen, "%s:%ld: bad face index", path, lineno);
                    goto end;
                }
                uint32_t *mp = *map;
                if (mp[k] == UINT32_MAX)
                    mp[k] = rr_cpu_vertex(m, pos + 3 * (k - 1), NULL);
                vi[nvtx++] = mp[k];
            }
            for (int i = 2; i < nvtx; i++)
                rr_cpu_tri(m, vi[0], vi[i - 1], vi[i]);
        } else if (buf[0] == 'l' && buf[1] == ' ') {
            const char *s = buf + 2;
            size_t n = 0;
            for (;;) {
                long k;
                int got = obj_next_index(&s, np, &k);
                if (got == 0)
                    break;
                if (got < 0) {
                    snprintf(err, errlen, "%s:%ld: bad line index", path, lineno);
                    goto end;
                }
                if (grow((void **)&line, &capl, n + 1, 3 * sizeof(double)) != 0) {
                    snprintf(err, errlen, "out of memory");
                    goto end;
                }
                memcpy(line + 3 * n, pos + 3 * (k - 1), 3 * sizeof(double));
                n++;
            }
            rr_prim_tube(&h->cage, line, n, cage_r, 6);
        }
    }
    if (h->base.ni == 0 && h->cushion.ni == 0) {
        snprintf(err, errlen, "%s: no triangles in groups base/cushion", path);
        goto end;
    }
    rr_cpu_smooth_normals(&h->base);
    rr_cpu_smooth_normals(&h->cushion);
    if (h->base.oom || h->cushion.oom || h->cage.oom) {
        snprintf(err, errlen, "out of memory loading %s", path);
        goto end;
    }
    rc = 0;
end:
    fclose(fp);
    free(pos);
    free(map_b);
    free(map_c);
    free(line);
    if (rc != 0)
        rr_hull_free(h);
    return rc;
}

void rr_hull_free(rr_hull *h)
{
    rr_cpu_free(&h->base);
    rr_cpu_free(&h->cushion);
    rr_cpu_free(&h->cage);
}

void rr_vertex_layout(void)
{
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), (void *)0);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), (void *)(3 * sizeof(float)));
}

int rr_mesh_upload(rr_mesh *g, const rr_cpu_mesh *m)
{
    memset(g, 0, sizeof *g);
    if (m->oom)
        return -1;
    glGenVertexArrays(1, &g->vao);
    glBindVertexArray(g->vao);
    glGenBuffers(1, &g->vbo);
    glBindBuffer(GL_ARRAY_BUFFER, g->vbo);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(m->nv * 6 * sizeof(float)), m->v, GL_STATIC_DRAW);
    glGenBuffers(1, &g->ebo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g->ebo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr)(m->ni * sizeof(uint32_t)), m->idx,
                 GL_STATIC_DRAW);
    rr_vertex_layout();
    glBindVertexArray(0);
    g->count = (GLsizei)m->ni;
    return 0;
}

void rr_mesh_draw(const rr_mesh *g)
{
    glBindVertexArray(g->vao);
    glDrawElements(GL_TRIANGLES, g->count, GL_UNSIGNED_INT, (void *)0);
}

void rr_mesh_free(rr_mesh *g)
{
    if (g->ebo)
        glDeleteBuffers(1, &g->ebo);
    if (g->vbo)
        glDeleteBuffers(1, &g->vbo);
    if (g->vao)
        glDeleteVertexArrays(1, &g->vao);
    memset(g, 0, sizeof *g);
}
