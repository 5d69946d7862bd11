/*
 * contact.c - collision detection and the Goyal soft contact (docs/spec.md 6).
 *
 * Faces: 0 is the ground plane z = 0 (normal up, -z); then each obstacle.
 * Each vertex touching a face carries 8 states (s1n, s2n, s1t[3], s2t[3])
 * after the body states in the RK4 vector.  Sign convention: u is the
 * velocity of the body point, u_n = -(u . n) its speed into the face, u_t
 * its tangential part; the tangential deflections grow along u_t, so the
 * tangential force on the body is -F_t (it opposes the deflection), and the
 * normal force on the body is +F_n n.
 */
#include <math.h>
#include <string.h>

#include "model.h"

/* Signed distance of p from face (negative = penetrating) and the face's
 * outward normal at the closest point. */
double rc_face_distance(const rc_model *m, int face, const double p[3], double n[3])
{
    if (face == 0) {
        n[0] = 0;
        n[1] = 0;
        n[2] = -1;
        return -p[2];
    }
    const rc_obstacle *o = &m->p->obstacles[face - 1];
    const double *q = o->p;
    switch (o->kind) {
    case RC_OBS_PLANE: {
        memcpy(n, q + 3, 3 * sizeof(double));
        double d[3] = {p[0] - q[0], p[1] - q[1], p[2] - q[2]};
        double dist = rc_dot(d, n);
        if (q[6] > 0) { /* finite face: outside its extent counts as clear */
            double lat[3] = {d[0] - dist * n[0], d[1] - dist * n[1], d[2] - dist * n[2]};
            if (rc_dot(lat, lat) > q[6] * q[6])
                return fabs(dist) + 1.0;
        }
        return dist;
    }
    case RC_OBS_BOX: {
        double d[3], out = 0, best = -INFINITY;
        int axis = 0;
        for (int i = 0; i < 3; i++) {
            d[i] = p[i] - q[i];
            double e = fabs(d[i]) - q[3 + i]; /* >0 outside along i */
            if (e > 0)
                out += e * e;
            if (e > best) {
                best = e;
                axis = i;
            }
        }
        n[0] = n[1] = n[2] = 0;
        n[axis] = d[axis] >= 0 ? 1 : -1;
        return out > 0 ? sqrt(out) : best;
    }
    case RC_OBS_CYLINDER: {
        double dx = p[0] - q[0], dy = p[1] - q[1];
        double rho = sqrt(dx * dx + dy * dy);
        double ztop = q[4] - q[3]; /* z is down: the top is at base - height */
        double e_side = rho - q[2];
        double e_top = ztop - p[2]; /* >0 above the top */
        double e_bot = p[2] - q[4]; /* >0 below the base (under ground) */
        double e_v = fmax(e_top, e_bot);
        if (e_side > 0 && e_v > 0) {
            double nn = sqrt(e_side * e_side + e_v * e_v);
            n[0] = dx / rho * e_side / nn;
            n[1] = dy / rho * e_side / nn;
            n[2] = (e_top > e_bot ? -1 : 1) * e_v / nn;
            return nn;
        }
        if (e_side >= e_v) {
            if (rho > 1e-12) {
                n[0] = dx / rho;
                n[1] = dy / rho;
            } else {
                n[0] = 1;
                n[1] = 0;
            }
            n[2] = 0;
            return e_side;
        }
        n[0] = n[1] = 0;
        n[2] = e_top > e_bot ? -1 : 1;
        return e_v;
    }
    }
    n[0] = n[1] = 0;
    n[2] = -1;
    return INFINITY;
}

/* Cheap reject: can any vertex of a hull of radius rad about c touch face? */
static RC_INLINE int broad_phase(const rc_model *m, int face, const double c[3], double rad)
{
    if (face == 0)
        return -c[2] < rad;
    double n[3];
    return rc_face_distance(m, face, c, n) < rad;
}

/* The vertices that may be below the ground plane (z down) at position x,
 * attitude T, without a ground contact yet, with a margin (the exact test
 * is new_contact_depth's): a branch-free scan the compiler vectorises, which
 * also counts them, so that the list is made only when there are some (in
 * the rocking after landing most steps have none) and only up to the last.
 * Returns their number, in list (ascending). */
static RC_INLINE int ground_candidates(const rc_model *m, const rc_data *d, const double *x,
                                       const double T[9], const double cg[3], int *list)
{
    const double a = T[6], b = T[7], c = T[8];
    const double z0 = x[2] - a * cg[0] - b * cg[1] - c * cg[2];
    const double *X = m->vert_soa[0], *Y = m->vert_soa[1], *Z = m->vert_soa[2];
    const double *busy = d->vground;
    double z[RC_MAX_VERTICES];
    const int nv = m->nv;
    long count = 0; /* as wide as a double: one lane each */
    for (int i = 0; i < nv; i++) {
        z[i] = z0 + a * X[i] + b * Y[i] + c * Z[i];
        count += (z[i] > -1e-9) & (busy[i] == 0);
    }
    int n = 0;
    for (int i = 0; n < count; i++)
        if (z[i] > -1e-9 && busy[i] == 0)
            list[n++] = i;
    return n;
}

/* Penetration of vertex iv into face (> 0) when it has no contact with it
 * yet, else 0; also the face normal.  rb: the vertex from the CG, body axes. */
static RC_INLINE double new_contact_depth(const rc_model *m, const rc_data *d, const double T[9],
                                          int face, int iv, const double rb[3], double n[3])
{
    const double *x = d->x;
    if (face == 0) {
        double z = x[2] + T[6] * rb[0] + T[7] * rb[1] + T[8] * rb[2];
        if (z <= 0 || d->cidx[iv * m->n_faces] >= 0)
            return 0;
        n[0] = n[1] = 0;
        n[2] = -1;
        return z;
    }
    if (d->cidx[iv * m->n_faces + face] >= 0)
        return 0;
    double ri[3], p[3];
    rc_mv(T, rb, ri);
    for (int k = 0; k < 3; k++)
        p[k] = x[k] + ri[k];
    double pen = -rc_face_distance(m, face, p, n);
    return pen > 0 ? pen : 0;
}

/* The vertices inside face that have no contact with it yet, at d->x
 * (attitude T): index, offset from the CG, penetration and face normal.
 * Returns how many, in e. */
typedef struct entering {
    int iv;
    double rb[3], pen, n[3];
} entering;

static RC_INLINE int find_entering(const rc_model *m, const rc_data *d, const double T[9], int face,
                                   entering *e)
{
    const double *x = d->x, *cg = d->mass.cg_F;
    double cgi[3] = {x[0], x[1], x[2]};
    if (!broad_phase(m, face, cgi, m->hull_radius + 0.01))
        return 0;
    int list[RC_MAX_VERTICES];
    int nl = face == 0 ? ground_candidates(m, d, x, T, cg, list) : m->nv, n = 0;
    for (int j = 0; j < nl; j++) {
        entering *q = &e[n];
        q->iv = face == 0 ? list[j] : j;
        for (int k = 0; k < 3; k++)
            q->rb[k] = m->vert_F[q->iv][k] - cg[k];
        q->pen = new_contact_depth(m, d, T, face, q->iv, q->rb, q->n);
        n += q->pen > 0;
    }
    return n;
}

/* Makes room for contact nc in the states of v (arrays of fields, nc ->
 * nc + 1 contacts): each field's array moves up by the fields before it,
 * the last field first. */
static void grow_states(double *v, int nc)
{
    for (int f = RC_NX_CONTACT - 1; f > 0; f--)
        memmove(v + rc_cstate(nc + 1, f, 0), v + rc_cstate(nc, f, 0), (size_t)nc * sizeof *v);
}

/* Keeps the w contacts keep[0..w-1] (ascending) of the nc in the states of
 * v, in place: every value moves down, to before any value still to read. */
static void compact_states(double *v, int nc, const int *keep, int w)
{
    for (int f = 0; f < RC_NX_CONTACT; f++)
        for (int j = 0; j < w; j++)
            v[rc_cstate(w, f, j)] = v[rc_cstate(nc, f, keep[j])];
}

/* Adds a contact of vertex iv (rb: from the CG, body axes) with face, normal
 * n, starting with penetration pen >= 0.  Returns 1 when the table is full. */
static int add_contact(const rc_model *m, rc_data *d, const double T[9], int face, int iv,
                       const double rb[3], const double n[3], double pen)
{
    int nc = d->nc;
    if (nc >= RC_MAX_CONTACTS)
        return 1;
    const double *x = d->x;
    rc_contact *c = &d->contact[nc];
    memset(c, 0, sizeof *c);
    c->iv = iv;
    c->face = face;
    c->last = -1;
    for (int k = 0; k < 3; k++)
        d->cvert[k][nc] = m->vert_F[iv][k];
    d->csep[nc] = 0;
    /* Steps end where a vertex crosses a face (advance() in integrate.c), so pen
     * is nearly zero; what is left of it, up to the root-finder's tolerance
     * or a crossing at a step's very end, is taken up by compressed springs,
     * shared in the series ratio (k1 s1 = k2 s2). */
    double s[RC_NX_CONTACT] = {0};
    const rc_params *pp = m->p;
    s[0] = pen * pp->k2n / (pp->k1n + pp->k2n);
    s[1] = pen * pp->k1n / (pp->k1n + pp->k2n);
    /* likewise the tangential springs: the point slid u_t for the
     * pen / u_n seconds since it crossed (zero if it did not move in) */
    double wr[3], vb[3], u[3];
    rc_cross(x + RC_X_RATE, rb, wr);
    for (int k = 0; k < 3; k++)
        vb[k] = x[RC_X_VEL + k] + wr[k];
    rc_mv(T, vb, u);
    double un = -rc_dot(u, n);
    if (un > 1e-9 && pen > 0) {
        double tau = pen / un, kt = pp->k1t + pp->k2t;
        for (int k = 0; k < 3; k++) {
            double ut = u[k] + un * n[k];
            s[2 + k] = ut * tau * pp->k2t / kt;
            s[5 + k] = ut * tau * pp->k1t / kt;
        }
    }
    grow_states(d->x, nc);
    for (int f = 0; f < RC_NX_CONTACT; f++)
        d->x[rc_cstate(nc + 1, f, nc)] = s[f];
    d->cidx[iv * m->n_faces + face] = nc;
    if (face == 0)
        d->vground[iv] = 1;
    d->nc++;
    return 0;
}

/* Signed distance (> 0 clear) of contact i's vertex from its face (an
 * obstacle's; the ground's: ground_distances), attitude T. */
static RC_INLINE double contact_distance(const rc_model *m, const rc_data *d, int i,
                                         const double T[9])
{
    const rc_contact *c = &d->contact[i];
    const double *x = d->x, *cg = d->mass.cg_F;
    double rb[3] = {m->vert_F[c->iv][0] - cg[0], m->vert_F[c->iv][1] - cg[1],
                    m->vert_F[c->iv][2] - cg[2]};
    double ri[3], p[3], n[3];
    rc_mv(T, rb, ri);
    for (int k = 0; k < 3; k++)
        p[k] = x[k] + ri[k];
    return rc_face_distance(m, c->face, p, n);
}

/* The ground plane's distance (> 0 clear, z down) of each contact's vertex
 * at attitude T, whatever its face: vectorised. */
static RC_INLINE void ground_distances(const rc_data *d, const double T[9], double *dist)
{
    const double *cg = d->mass.cg_F, z = d->x[RC_X_POS + 2], T6 = T[6], T7 = T[7], T8 = T[8];
    const double *vx = d->cvert[0], *vy = d->cvert[1], *vz = d->cvert[2];
    for (int i = 0; i < d->nc; i++)
        dist[i] = -(z + T6 * (vx[i] - cg[0]) + T7 * (vy[i] - cg[1]) + T8 * (vz[i] - cg[2]));
}

/* The first contact that the pass over the contacts in rc_contact_detect
 * changes (its separated flag, or dropped), at the distances dist of their
 * vertices from their faces; nc if none. A branch-free pass that the
 * compiler vectorises: in most steps no contact changes, and the contacts
 * before the first that does are kept as they are. */
static RC_INLINE int changing_contact(const rc_data *d, const double *dist)
{
    const int nc = d->nc;
    const double *x = d->x, *sep = d->csep;
    long any = 0; /* as wide as a double: one lane each */
    for (int i = 0; i < nc; i++) {
        double mag = 0; /* the deflections' size, in the pass's order */
        for (int k = 0; k < RC_NX_CONTACT; k++)
            mag += fabs(x[rc_cstate(nc, k, i)]);
        int last_sep = d->contact[i].last == RC_CONTACT_SEPARATING;
        any |= ((sep[i] != 0) & (dist[i] <= 0)) | ((sep[i] == 0) & (dist[i] > 0) & last_sep) |
               ((dist[i] > 0) & (mag < 1e-6));
    }
    if (!any)
        return nc;
    int i = 0;
    while (i < nc) {
        double mag = 0;
        for (int k = 0; k < RC_NX_CONTACT; k++)
            mag += fabs(x[rc_cstate(nc, k, i)]);
        int last_sep = d->contact[i].last == RC_CONTACT_SEPARATING;
        if ((sep[i] != 0 && dist[i] <= 0) || (sep[i] == 0 && dist[i] > 0 && last_sep) ||
            (dist[i] > 0 && mag < 1e-6))
            break;
        i++;
    }
    return i;
}

RC_HOT int rc_contact_detect(const rc_model *m, rc_data *d)
{
    int nc0 = d->nc, forced = 0;
    const double *x = d->x;
    double q[4] = {x[3], x[4], x[5], x[6]}, T[9];
    rc_quat_to_dcm(q, T);
    /* 1. drop contacts that are clear and relaxed */
    double gdist[RC_MAX_CONTACTS];
    ground_distances(d, T, gdist);
    for (int i = 0; m->n_faces > 1 && i < nc0; i++)
        if (d->contact[i].face != 0)
            gdist[i] = contact_distance(m, d, i, T);
    int w = changing_contact(d, gdist), keep[RC_MAX_CONTACTS];
    for (int i = 0; i < w; i++)
        keep[i] = i;
    for (int i = w; i < nc0; i++) {
        rc_contact *c = &d->contact[i];
        double dist = gdist[i];
        /* Re-engagement is geometric: a contact that separated and whose
         * vertex left the face stays separated, whatever its deflections and
         * approach speed, until the vertex is back on or in the face (the
         * crossing is located like an entry, rc_contact_entry). */
        if (d->csep[i] != 0 && dist <= 0) {
            d->csep[i] = 0;
            forced = 1;
        } else if (d->csep[i] == 0 && dist > 0 && c->last == RC_CONTACT_SEPARATING) {
            d->csep[i] = 1;
            forced = 1; /* c->last may be a stage's, not this state's */
        }
        double mag = 0; /* the deflections' size, needed only when clear */
        for (int k = 0; dist > 0 && k < RC_NX_CONTACT; k++)
            mag += fabs(x[rc_cstate(nc0, k, i)]);
        if (dist > 0 && mag < 1e-6) {
            d->cidx[c->iv * m->n_faces + c->face] = -1;
            if (c->face == 0)
                d->vground[c->iv] = 0;
            /* a separating contact carried no force: the derivative of the
             * others, d->k1, stays valid once compacted alike */
            if (c->last != RC_CONTACT_SEPARATING)
                forced = 1;
            continue;
        }
        if (w != i) {
            d->contact[w] = *c;
            for (int k = 0; k < 3; k++)
                d->cvert[k][w] = d->cvert[k][i];
            d->csep[w] = d->csep[i];
            d->cidx[c->iv * m->n_faces + c->face] = w;
        }
        keep[w++] = i;
    }
    if (w < nc0) {
        compact_states(d->x, nc0, keep, w);
        compact_states(d->k1, nc0, keep, w);
    }
    d->nc = w;
    /* 2. new contacts: vertices inside a face they had no contact with
     * (none when the step's own entry check found none at this state) */
    entering e[RC_MAX_VERTICES];
    for (int face = 0; face < m->n_faces && !d->clear; face++) {
        int ne = find_entering(m, d, T, face, e);
        for (int i = 0; i < ne; i++)
            if (add_contact(m, d, T, face, e[i].iv, e[i].rb, e[i].n, e[i].pen)) {
                d->clear = 0; /* the table is full: the rest wait */
                return RC_DETECT_NEW_K1;
            }
    }
    d->clear = 0;
    return forced || d->nc > w ? RC_DETECT_NEW_K1 : d->nc != nc0 ? RC_DETECT_DROPPED : 0;
}

/* ---- the contact law, and its evaluation over the contacts --------------- */

/* The constants of the law, with the series-element coefficients of
 * docs/spec.md 6.3, 6.4 divided out once per evaluation. */
typedef struct law_coef {
    double c1n, c2n, k1n, k2n, c1t, c2t, k1t, k2t, icn, ict;
    double bn1, bn2, bn3, bt1, bt2, bt3, rn1, rn2, rt1, rt2, mu, cser;
} law_coef;

static RC_INLINE void law_coef_init(const rc_params *p, law_coef *k)
{
    double c1n = p->c1n, c2n = p->c2n, k1n = p->k1n, k2n = p->k2n;
    double c1t = p->c1t, c2t = p->c2t, k1t = p->k1t, k2t = p->k2t;
    double cn = c1n + c2n, ct = c1t + c2t;
    double icn = 1 / cn, ict = 1 / ct;
    *k = (law_coef){c1n,
                    c2n,
                    k1n,
                    k2n,
                    c1t,
                    c2t,
                    k1t,
                    k2t,
                    icn,
                    ict,
                    c2n * k1n * icn,
                    c1n * k2n * icn,
                    c1n * c2n * icn,
                    c2t * k1t * ict,
                    c1t * k2t * ict,
                    c1t * c2t * ict,
                    k1n / c1n,
                    k2n / c2n,
                    k1t / c1t,
                    k2t / c2t,
                    p->mu,
                    c1t * c2t / ct};
}

/* The stick/slip/separate law of docs/spec.md 6 for one contact, the one
 * copy that the ground and the obstacles' faces share. In: the normal
 * deflections s1n, s2n, the approach speed un, and nt tangential components
 * (2 on the ground, in its own axes; 3 on a face, inertial) of the
 * deflections s1t, s2t and of the slide velocity ut; sep: separated (no
 * force whatever b_n). Out: b_n, the normal force Fn, the friction force Ft
 * (the body gets -Ft), the deflection rates dn[2], d1t[nt], d2t[nt]; returns
 * the RC_CONTACT_* state. Separating, no force and each spring relaxes
 * through its own damper; sticking while |b_t| <= mu b_n; else slipping in
 * the lambda form, |F_t| = mu F_n. Without branches (both sides computed,
 * one selected), so that the ground's loop over contacts runs 4 or 8 of them
 * per instruction in the AVX2 and AVX-512 clones, each lane doing these IEEE
 * operations in this order (no FMA: -ffp-contract=off): every clone gives
 * the same bytes. slip_form (a constant) 0 leaves out the slip's square
 * root and divisions: the results are then those of the law for a contact
 * that sticks or separates, and a slipping one (the state says so) must be
 * evaluated again with slip_form 1. */
static RC_INLINE double contact_law(const law_coef *k, int nt, int slip_form, double s1n,
                                    double s2n, double un, const double *s1t, const double *s2t,
                                    const double *ut, double sep, double *bn_out, double *Fn,
                                    double *Ft, double *dn, double *d1t, double *d2t)
{
    double bn = k->bn1 * s1n + k->bn2 * s2n + k->bn3 * un;
    int sepa = (bn <= 0) | (sep != 0);
    double bt[3];
    for (int j = 0; j < nt; j++)
        bt[j] = k->bt1 * s1t[j] + k->bt2 * s2t[j] + k->bt3 * ut[j];
    double btm2 = bt[0] * bt[0];
    for (int j = 1; j < nt; j++)
        btm2 += bt[j] * bt[j];
    double lim = k->mu * bn;
    int stick = btm2 <= lim * lim;
    double lam = 0, g = 1;
    if (slip_form) {
        lam = (sqrt(btm2) - lim) / (k->cser * lim);
        g = 1 / (1 + lam * k->cser);
    }
    for (int j = 0; j < nt; j++) {
        double wt = 0;
        if (slip_form) {
            double Fs = bt[j] * g;
            Ft[j] = sepa ? 0 : stick ? bt[j] : Fs;
            wt = sepa | stick ? 0 : lam * Fs;
        } else
            Ft[j] = sepa ? 0 : bt[j];
        double rel = ut[j] - wt;
        d1t[j] =
            sepa ? -k->rt1 * s1t[j] : (k->c2t * rel - k->k1t * s1t[j] + k->k2t * s2t[j]) * k->ict;
        d2t[j] =
            sepa ? -k->rt2 * s2t[j] : (k->c1t * rel + k->k1t * s1t[j] - k->k2t * s2t[j]) * k->ict;
    }
    *Fn = sepa ? 0 : bn;
    dn[0] = sepa ? -k->rn1 * s1n : (k->c2n * un - k->k1n * s1n + k->k2n * s2n) * k->icn;
    dn[1] = sepa ? -k->rn2 * s2n : (k->c1n * un + k->k1n * s1n - k->k2n * s2n) * k->icn;
    *bn_out = bn;
    return sepa ? RC_CONTACT_SEPARATING : stick ? RC_CONTACT_STICK : RC_CONTACT_SLIP;
}

/* The ground plane, by far the most common face, in its own axes: n = -z,
 * so u_n = u_z and the tangential deflections keep zero z components
 * (add_contact starts them so; their rates are zero). ground_kernel
 * evaluates a block of contacts as the ground's, reading and writing the
 * states' arrays of fields directly; an obstacle's contact in the block is
 * then evaluated again by face_contact, over the kernel's results. */
#define GROUND_BLOCK 64
typedef struct ground_out { /* per contact of a block: force and moment (inertial), ... */
    double F0[GROUND_BLOCK], F1[GROUND_BLOCK], F2[GROUND_BLOCK];
    double M0[GROUND_BLOCK], M1[GROUND_BLOCK], M2[GROUND_BLOCK];
    double rix[GROUND_BLOCK], riy[GROUND_BLOCK], riz[GROUND_BLOCK]; /* vertex from the CG */
    double bn[GROUND_BLOCK], state[GROUND_BLOCK];
} ground_out;
typedef struct ground_coef {
    double T[9];         /* body to inertial */
    double vI[3], wI[3]; /* CG velocity, body rate (inertial) */
    double cg[3];        /* CG from F, body */
    law_coef law;
} ground_coef;

/* contact_law over n ground contacts (vectorised, see contact_law; slip_form
 * as there): their deflections s0..s6 (fields 0-3, 5, 6 of rc_cstate; 4 and
 * 7, the z components, stay zero), separated flags sep and vertices vx, vy,
 * vz (rc_data.csep, cvert); the rates into ds0..ds7, the rest into o from
 * o0. Every array is its own parameter, restrict: the compiler may then take
 * 4 or 8 contacts at a time without checking them for overlap. */
static RC_INLINE void
ground_kernel(const ground_coef *restrict k, int slip_form, int n, const double *restrict s0,
              const double *restrict s1, const double *restrict s2, const double *restrict s3,
              const double *restrict s5, const double *restrict s6, const double *restrict sep,
              const double *restrict vx, const double *restrict vy, const double *restrict vz,
              double *restrict ds0, double *restrict ds1, double *restrict ds2,
              double *restrict ds3, double *restrict ds4, double *restrict ds5,
              double *restrict ds6, double *restrict ds7, ground_out *restrict o, int o0)
{
    const double T0 = k->T[0], T1 = k->T[1], T2 = k->T[2], T3 = k->T[3], T4 = k->T[4], T5 = k->T[5],
                 T6 = k->T[6], T7 = k->T[7], T8 = k->T[8];
    const double v0 = k->vI[0], v1 = k->vI[1], v2 = k->vI[2], w0 = k->wI[0], w1 = k->wI[1],
                 w2 = k->wI[2], cg0 = k->cg[0], cg1 = k->cg[1], cg2 = k->cg[2];
    const law_coef *law = &k->law;
    for (int i = 0; i < n; i++) {
        double bx = vx[i] - cg0, by = vy[i] - cg1, bz = vz[i] - cg2;
        double rix = T0 * bx + T1 * by + T2 * bz;
        double riy = T3 * bx + T4 * by + T5 * bz;
        double riz = T6 * bx + T7 * by + T8 * bz;
        double u0 = (w1 * riz - w2 * riy) + v0;
        double u1 = (w2 * rix - w0 * riz) + v1;
        double u2 = (w0 * riy - w1 * rix) + v2;
        double s1t[2] = {s2[i], s3[i]}, s2t[2] = {s5[i], s6[i]}, ut[2] = {u0, u1};
        double bn, Fn, Ft[2], dn[2], d1t[2], d2t[2];
        double state = contact_law(law, 2, slip_form, s0[i], s1[i], u2, s1t, s2t, ut, sep[i], &bn,
                                   &Fn, Ft, dn, d1t, d2t);
        ds0[i] = dn[0];
        ds1[i] = dn[1];
        ds2[i] = d1t[0];
        ds3[i] = d1t[1];
        ds4[i] = 0;
        ds5[i] = d2t[0];
        ds6[i] = d2t[1];
        ds7[i] = 0;
        /* force -Ft + Fn n on the body, n = (0, 0, -1); moment ri x F */
        double F0 = -Ft[0], F1 = -Ft[1], F2 = -Fn;
        o->F0[o0 + i] = F0;
        o->F1[o0 + i] = F1;
        o->F2[o0 + i] = F2;
        o->M0[o0 + i] = riy * F2 - riz * F1;
        o->M1[o0 + i] = riz * F0 - rix * F2;
        o->M2[o0 + i] = rix * F1 - riy * F0;
        o->rix[o0 + i] = rix;
        o->riy[o0 + i] = riy;
        o->riz[o0 + i] = riz;
        o->bn[o0 + i] = bn;
        o->state[o0 + i] = state;
    }
}

/* ground_kernel for the n contacts i0.. of nc in state x, rates dx, results
 * into r from r0. */
static RC_INLINE void ground_block(const ground_coef *k, int slip_form, const rc_data *d,
                                   const double *x, double *dx, int i0, int n, ground_out *r,
                                   int r0)
{
    int nc = d->nc;
    const double *xs = x + rc_cstate(nc, 0, i0);
    double *dxs = dx + rc_cstate(nc, 0, i0);
    ground_kernel(k, slip_form, n, xs, xs + nc, xs + 2 * nc, xs + 3 * nc, xs + 5 * nc, xs + 6 * nc,
                  d->csep + i0, d->cvert[0] + i0, d->cvert[1] + i0, d->cvert[2] + i0, dxs, dxs + nc,
                  dxs + 2 * nc, dxs + 3 * nc, dxs + 4 * nc, dxs + 5 * nc, dxs + 6 * nc,
                  dxs + 7 * nc, r, r0);
}

/* A ground contact's point and forces, from the kernel's results r[g]. */
static void ground_contact_out(const ground_out *r, int g, const double *x, rc_contact *o)
{
    double z = x[2] + r->riz[g]; /* below the ground when > 0 */
    o->point[0] = x[0] + r->rix[g];
    o->point[1] = x[1] + r->riy[g];
    o->point[2] = z > 0 ? 0 : z;
    o->n[0] = o->n[1] = 0;
    o->n[2] = -1;
    o->Fn[0] = o->Fn[1] = 0;
    o->Fn[2] = r->F2[g];
    o->Ft[0] = r->F0[g];
    o->Ft[1] = r->F1[g];
    o->Ft[2] = 0;
    o->state = (int)r->state[g];
}

/* Contact i (of nc) with an obstacle's face: the law in inertial axes, with
 * the deflections projected into the face plane at its present normal. Its
 * rates go into dx, its force on the body and moment about the CG
 * (inertial), b_n and state into r[g], its point and forces into o (when
 * given). */
static RC_INLINE void face_contact(const rc_model *m, const rc_data *d, const law_coef *k, int i,
                                   const double *x, double *dx, const double T[9],
                                   const double cg_F[3], ground_out *r, int g, rc_contact *o)
{
    const rc_contact *c = &d->contact[i];
    const double *v = x + RC_X_VEL, *w = x + RC_X_RATE;
    double s[RC_NX_CONTACT], ds[RC_NX_CONTACT];
    for (int f = 0; f < RC_NX_CONTACT; f++)
        s[f] = x[rc_cstate(d->nc, f, i)];
    double rb[3] = {m->vert_F[c->iv][0] - cg_F[0], m->vert_F[c->iv][1] - cg_F[1],
                    m->vert_F[c->iv][2] - cg_F[2]};
    double ri[3], pt[3], n[3], wr[3], vb[3], u[3];
    rc_mv(T, rb, ri);
    for (int j = 0; j < 3; j++)
        pt[j] = x[j] + ri[j];
    double dist = rc_face_distance(m, c->face, pt, n);
    rc_cross(w, rb, wr);
    for (int j = 0; j < 3; j++)
        vb[j] = v[j] + wr[j];
    rc_mv(T, vb, u);
    double un = -rc_dot(u, n);
    double ut[3] = {u[0] + un * n[0], u[1] + un * n[1], u[2] + un * n[2]};
    double s1t[3], s2t[3];
    double a1 = rc_dot(s + 2, n), a2 = rc_dot(s + 5, n);
    for (int j = 0; j < 3; j++) {
        s1t[j] = s[2 + j] - a1 * n[j];
        s2t[j] = s[5 + j] - a2 * n[j];
    }
    double Fn, Ft[3], F[3], M[3];
    double state = contact_law(k, 3, 1, s[0], s[1], un, s1t, s2t, ut, d->csep[i], &r->bn[g], &Fn,
                               Ft, ds, ds + 2, ds + 5);
    for (int f = 0; f < RC_NX_CONTACT; f++)
        dx[rc_cstate(d->nc, f, i)] = ds[f];
    for (int j = 0; j < 3; j++)
        F[j] = Fn * n[j] - Ft[j];
    rc_cross(ri, F, M);
    r->F0[g] = F[0];
    r->F1[g] = F[1];
    r->F2[g] = F[2];
    r->M0[g] = M[0];
    r->M1[g] = M[1];
    r->M2[g] = M[2];
    r->state[g] = state;
    if (o) {
        for (int j = 0; j < 3; j++) {
            o->point[j] = pt[j] - (dist < 0 ? dist : 0) * n[j];
            o->n[j] = n[j];
            o->Fn[j] = Fn * n[j];
            o->Ft[j] = -Ft[j];
        }
        o->state = (int)state;
    }
}

/* Forces of all active contacts at state x; fills the deflection rates in dx
 * and adds the body-axis force and moment about the CG. With out != NULL,
 * also stores each contact's point, forces and stick/slip state. A block of
 * contacts at a time goes through ground_kernel (and the obstacles' through
 * face_contact); the sums over contacts are then taken in contact order. */
RC_HOT void rc_contact_forces(const rc_model *m, rc_data *d, const double *x, double *dx,
                              const double T_in[9], const double cg_in[3], double F_body[3],
                              double M_body[3], rc_forces *f, rc_contact *out)
{
    /* local copies: the stores into dx could otherwise alias every input the
     * loop reads, and the compiler would reload them per contact */
    double T[9], cg_F[3];
    memcpy(T, T_in, sizeof T);
    memcpy(cg_F, cg_in, sizeof cg_F);
    ground_coef gc;
    memcpy(gc.T, T, sizeof T);
    memcpy(gc.cg, cg_F, sizeof cg_F);
    rc_mv(T, x + RC_X_VEL, gc.vI);
    rc_mv(T, x + RC_X_RATE, gc.wI);
    law_coef_init(m->p, &gc.law);
    double Fi[3] = {0, 0, 0}, Mi[3] = {0, 0, 0}, bn_max = -INFINITY;
    int loaded = 0, slip = 0, nc = d->nc, faces = m->n_faces > 1;
    ground_out r;
    for (int i0 = 0; i0 < nc; i0 += GROUND_BLOCK) {
        int n = nc - i0 < GROUND_BLOCK ? nc - i0 : GROUND_BLOCK;
        /* the law without the slip's square root and divisions, then again
         * with them for the few that slip (no branches in the block's loop) */
        ground_block(&gc, 0, d, x, dx, i0, n, &r, 0);
        long nsl = 0;
        for (int g = 0; g < n; g++)
            nsl += r.state[g] == RC_CONTACT_SLIP;
        for (int g = 0; nsl > 0 && g < n; g++)
            if (r.state[g] == RC_CONTACT_SLIP)
                ground_block(&gc, 1, d, x, dx, i0 + g, 1, &r, g);
        for (int g = 0; faces && g < n; g++)
            if (d->contact[i0 + g].face != 0)
                face_contact(m, d, &gc.law, i0 + g, x, dx, T, cg_F, &r, g,
                             out ? &out[i0 + g] : NULL);
            else if (out)
                ground_contact_out(&r, g, x, &out[i0 + g]);
        for (int g = 0; !faces && out && g < n; g++)
            ground_contact_out(&r, g, x, &out[i0 + g]);
        long nl = 0, ns = 0; /* as wide as a double: the counts vectorise */
        for (int g = 0; g < n; g++) {
            nl += r.state[g] != RC_CONTACT_SEPARATING;
            ns += r.state[g] == RC_CONTACT_SLIP;
        }
        loaded += (int)nl;
        slip += (int)ns;
        for (int g = 0; g < n; g++) {
            double bn = r.bn[g];
            d->contact[i0 + g].last = (int)r.state[g];
            bn_max = bn > bn_max ? bn : bn_max;
            Fi[0] += r.F0[g];
            Fi[1] += r.F1[g];
            Fi[2] += r.F2[g];
            Mi[0] += r.M0[g];
            Mi[1] += r.M1[g];
            Mi[2] += r.M2[g];
        }
    }
    double Fb[3], Mb[3];
    rc_mtv(T, Fi, Fb);
    rc_mtv(T, Mi, Mb);
    for (int k = 0; k < 3; k++) {
        F_body[k] += Fb[k];
        M_body[k] += Mb[k];
    }
    if (f) {
        f->n_contacts = d->nc;
        f->n_loaded = loaded;
        f->n_slip = slip;
        f->bn_max = bn_max;
        memcpy(f->Fc_inertial, Fi, sizeof Fi);
    }
}

/* Gap (> 0 clear) of vertex iv from face at state x, and its rate of change. */
static RC_INLINE double vertex_gap(const rc_model *m, const rc_data *d, const double *x,
                                   const double T[9], int face, int iv, double *rate)
{
    const double *cg = d->mass.cg_F;
    double rb[3] = {m->vert_F[iv][0] - cg[0], m->vert_F[iv][1] - cg[1], m->vert_F[iv][2] - cg[2]};
    double ri[3], p[3], n[3], wr[3], vb[3], u[3];
    rc_mv(T, rb, ri);
    for (int k = 0; k < 3; k++)
        p[k] = x[k] + ri[k];
    double g = rc_face_distance(m, face, p, n);
    rc_cross(x + RC_X_RATE, rb, wr);
    for (int k = 0; k < 3; k++)
        vb[k] = x[RC_X_VEL + k] + wr[k];
    rc_mv(T, vb, u);
    *rate = rc_dot(u, n);
    return g;
}

/* Root in (0, 1] of the cubic Hermite through (0, g0, h r0) and (1, g1, h r1),
 * g0 > 0 >= g1: Newton's method kept inside the shrinking bracket (bisection
 * when a Newton step would leave it), from the secant's root, to 1e-12. */
static RC_INLINE double hermite_root(double g0, double r0, double g1, double r1, double h)
{
    double m0 = h * r0, m1 = h * r1;
    /* H(s) = g0 + m0 s + c2 s^2 + c3 s^3 */
    double c2 = -3 * g0 - 2 * m0 + 3 * g1 - m1, c3 = 2 * g0 + m0 - 2 * g1 + m1;
    double a = 0, b = 1, s = g0 / (g0 - g1);
    for (int it = 0; it < 50; it++) {
        double v = g0 + s * (m0 + s * (c2 + s * c3));
        double dv = m0 + s * (2 * c2 + 3 * s * c3);
        if (v > 0)
            a = s;
        else
            b = s;
        double sn = s - v / dv;
        if (!(sn > a && sn < b))
            sn = 0.5 * (a + b);
        if (fabs(sn - s) < 1e-12 || b - a < 1e-12)
            return sn;
        s = sn;
    }
    return s;
}

/* Whether hermite_root(g0, r0, g1, r1, h) is surely after best, so that the
 * entry that comes first need not find it: H(s) >= g0 - M s on [0, 1], with
 * M = |m0| + 2 |c2| + 3 |c3| >= |H'|, so the root is at least g0 / M; a
 * margin of 1e-6 covers the root-finder's tolerance and the rounding of
 * both (the roots it finds are unchanged, only fewer of them sought). */
static RC_INLINE int root_after(double g0, double r0, double g1, double r1, double h, double best)
{
    double m0 = h * r0, m1 = h * r1;
    double c2 = -3 * g0 - 2 * m0 + 3 * g1 - m1, c3 = 2 * g0 + m0 - 2 * g1 + m1;
    double M = fabs(m0) + 2 * fabs(c2) + 3 * fabs(c3);
    return g0 > (best + 1e-6) * M;
}

/* The attitude at the step's start x0, once (*have), when an entry needs it. */
static RC_INLINE void step_start_dcm(const double *x0, double T0[9], int *have)
{
    if (*have)
        return;
    double q0[4] = {x0[3], x0[4], x0[5], x0[6]};
    rc_quat_normalize(q0);
    rc_quat_to_dcm(q0, T0);
    *have = 1;
}

RC_HOT double rc_contact_entry(const rc_model *m, const rc_data *d, const double *x0, double h,
                               int *face_out, int *iv_out)
{
    const double *x = d->x;
    double T[9], T0[9];
    rc_quat_to_dcm(x + RC_X_QUAT, T);
    int have_T0 = 0;
    double best = INFINITY;
    entering e[RC_MAX_VERTICES];
    for (int face = 0; face < m->n_faces; face++) {
        int ne = find_entering(m, d, T, face, e);
        for (int i = 0; i < ne; i++) {
            int iv = e[i].iv;
            step_start_dcm(x0, T0, &have_T0);
            double r0, r1;
            double g0 = vertex_gap(m, d, x0, T0, face, iv, &r0);
            double g1 = vertex_gap(m, d, x, T, face, iv, &r1);
            if (g0 > 0 && g1 <= 0 && root_after(g0, r0, g1, r1, h, best))
                continue;
            double s = g0 > 0 && g1 <= 0 ? hermite_root(g0, r0, g1, r1, h) : 0;
            if (s < best) {
                best = s;
                *face_out = face;
                *iv_out = iv;
            }
        }
    }
    /* separated contacts whose vertex came back into the face */
    for (int i = 0; i < d->nc; i++) {
        const rc_contact *c = &d->contact[i];
        if (d->csep[i] == 0)
            continue;
        step_start_dcm(x0, T0, &have_T0);
        double r0, r1;
        double g1 = vertex_gap(m, d, x, T, c->face, c->iv, &r1);
        if (g1 > 0)
            continue;
        double g0 = vertex_gap(m, d, x0, T0, c->face, c->iv, &r0);
        if (g0 > 0 && root_after(g0, r0, g1, r1, h, best))
            continue;
        double s = g0 > 0 ? hermite_root(g0, r0, g1, r1, h) : 0;
        if (s < best) {
            best = s;
            *face_out = c->face;
            *iv_out = c->iv;
        }
    }
    return best;
}

int rc_contact_enter(const rc_model *m, rc_data *d, int face, int iv)
{
    int ci = d->cidx[iv * m->n_faces + face];
    if (ci >= 0) {
        d->csep[ci] = 0; /* back on the face: re-engages */
        return 0;
    }
    double T[9];
    rc_quat_to_dcm(d->x + RC_X_QUAT, T);
    const double *cg = d->mass.cg_F;
    double rb[3] = {m->vert_F[iv][0] - cg[0], m->vert_F[iv][1] - cg[1], m->vert_F[iv][2] - cg[2]};
    double ri[3], p[3], n[3];
    rc_mv(T, rb, ri);
    for (int k = 0; k < 3; k++)
        p[k] = d->x[k] + ri[k];
    double pen = -rc_face_distance(m, face, p, n);
    return add_contact(m, d, T, face, iv, rb, n, pen > 0 ? pen : 0);
}
