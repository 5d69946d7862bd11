/* rr_markers.c - the contact markers (see rr_markers.h). */
#include "rr_markers.h"

#include <math.h>
#include <string.h>

#include "rr_math.h"

int rr_markers_init(rr_markers *m)
{
    memset(m, 0, sizeof *m);
    rr_prim_sphere(&m->sphere, 10, 6);
    rr_prim_cylinder(&m->cyl, 8, 0);
    rr_prim_cone(&m->cone, 8);
    return m->sphere.oom || m->cyl.oom || m->cone.oom ? -1 : 0;
}

void rr_markers_free(rr_markers *m)
{
    for (int k = 0; k < RR_MK_COUNT; k++)
        rr_cpu_free(&m->batch[k]);
    rr_cpu_free(&m->sphere);
    rr_cpu_free(&m->cyl);
    rr_cpu_free(&m->cone);
}

/* Appends template tpl transformed by x -> R*(sc.*x) + t to batch b. */
static void batch_add(rr_cpu_mesh *b, const rr_cpu_mesh *tpl, const double R[9], const double t[3],
                      const double sc[3])
{
    uint32_t base = (uint32_t)b->nv;
    for (size_t i = 0; i < tpl->nv; i++) {
        const float *v = tpl->v + 6 * i;
        double ps[3] = {v[0] * sc[0], v[1] * sc[1], v[2] * sc[2]};
        double ns[3] = {v[3] / sc[0], v[4] / sc[1], v[5] / sc[2]}, p[3], n[3];
        rc_mv(R, ps, p);
        rc_mv(R, ns, n);
        rr_v3_normalize(n);
        for (int k = 0; k < 3; k++)
            p[k] += t[k];
        rr_cpu_vertex(b, p, n);
    }
    for (size_t i = 0; i + 2 < tpl->ni; i += 3)
        rr_cpu_tri(b, base + tpl->idx[i], base + tpl->idx[i + 1], base + tpl->idx[i + 2]);
}

static void batch_arrow(rr_markers *m, rr_cpu_mesh *b, const double a[3], const double vec[3],
                        double r)
{
    double L = rr_v3_norm(vec);
    if (L < 0.004) /* below ~0.1 N */
        return;
    double head = fmin(0.3 * L, 5 * r), R[9];
    rr_basis_from_z(vec, R);
    const double sc1[3] = {r, r, L - head}, sc2[3] = {2.2 * r, 2.2 * r, head};
    double tip[3];
    for (int i = 0; i < 3; i++)
        tip[i] = a[i] + vec[i] * (L - head) / L;
    batch_add(b, &m->cyl, R, a, sc1);
    batch_add(b, &m->cone, R, tip, sc2);
}

/* Scales v down to length L if it is longer. */
static void cap_length(double v[3], double L)
{
    double n = rr_v3_norm(v);
    if (n > L)
        for (int j = 0; j < 3; j++)
            v[j] *= L / n;
}

void rr_markers_build(rr_markers *m, const rc_snap_frame *f)
{
    for (int k = 0; k < RR_MK_COUNT; k++) {
        m->batch[k].nv = m->batch[k].ni = 0;
        m->batch[k].oom = 0;
    }
    const double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    /* per-point arrows share a length budget (a patch of 100 points stays
     * readable); the resultant normal and friction forces are drawn thick
     * from the centroid of the patch at 0.05 m per N */
    double n = (double)f->n_contacts;
    double kf = 0.05 / fmax(1.0, n / 4.0), rr = n > 8 ? 0.0012 : 0.0025;
    double cen[3] = {0, 0, 0}, sn[3] = {0, 0, 0}, sf[3] = {0, 0, 0};
    for (uint32_t i = 0; i < f->n_contacts; i++) {
        const rc_snap_contact *ct = &f->contacts[i];
        int k = ct->state == RC_CONTACT_STICK  ? RR_MK_STICK
                : ct->state == RC_CONTACT_SLIP ? RR_MK_SLIP
                                               : RR_MK_SEP;
        const double sc[3] = {0.007, 0.007, 0.007};
        batch_add(&m->batch[k], &m->sphere, I, ct->point_m, sc);
        double vn[3], vf[3];
        for (int j = 0; j < 3; j++) {
            vn[j] = ct->normal_N[j] * kf;
            vf[j] = ct->friction_N[j] * kf;
            cen[j] += ct->point_m[j] / n;
            sn[j] += ct->normal_N[j];
            sf[j] += ct->friction_N[j];
        }
        cap_length(vn, 0.5);
        cap_length(vf, 0.5);
        batch_arrow(m, &m->batch[RR_MK_NORMAL], ct->point_m, vn, rr);
        batch_arrow(m, &m->batch[RR_MK_FRICTION], ct->point_m, vf, rr);
    }
    if (f->n_contacts > 1) {
        for (int j = 0; j < 3; j++) {
            sn[j] *= 0.05;
            sf[j] *= 0.05;
        }
        cap_length(sn, 0.8);
        cap_length(sf, 0.8);
        batch_arrow(m, &m->batch[RR_MK_NORMAL], cen, sn, 0.0045);
        batch_arrow(m, &m->batch[RR_MK_FRICTION], cen, sf, 0.0045);
    }
}
