/*
 * run.c - one simulation: model set-up, the hop state machine (settle, pulse,
 * flight, landing, rest; repeated per pulse), figures of merit and outputs.
 */
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "events.h"
#include "model.h"
#include "rc_base.h"

#define DEG (180.0 / M_PI)

char *rc_scene_params_json(const rc_scene *s, const char *indent);
void rc_im_position(const rc_model *m, double offset_m, double az, double pitch, double r[3]);

static int set_error(rc_error *e, int code, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static int set_error(rc_error *e, int code, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(e->msg, sizeof e->msg, fmt, ap);
    va_end(ap);
    e->code = code;
    return code;
}

/* ---- model set-up ------------------------------------------------------- */
int rc_model_setup(rc_model *m, const rc_params *p, const char *scene_file, rc_error *err)
{
    memset(m, 0, sizeof *m);
    m->p = p;
    char path[2048];
    const char *env = getenv("ROTOCHUTE_ASSETS");
    if (p->hull[0]) {
        if (p->hull[0] == '/' || !scene_file)
            snprintf(path, sizeof path, "%s", p->hull);
        else {
            const char *slash = strrchr(scene_file, '/');
            if (slash)
                snprintf(path, sizeof path, "%.*s/%s", (int)(slash - scene_file), scene_file,
                         p->hull);
            else
                snprintf(path, sizeof path, "%s", p->hull);
        }
    } else
        snprintf(path, sizeof path, "%s/hull_contact.csv", env && *env ? env : RC_ASSET_DIR);
    if (rc_hull_load(m, path, err))
        return RC_ERR_INPUT;
    for (int i = 0; i < m->nv; i++)
        for (int k = 0; k < 3; k++)
            m->vert_soa[k][i] = m->vert_F[i][k];
    /* broad-phase radius about the CG: the CG lies inside the hull, so twice
     * the largest distance from the vertex centroid bounds every vertex */
    double c[3] = {0, 0, 0}, r2 = 0;
    for (int i = 0; i < m->nv; i++)
        for (int k = 0; k < 3; k++)
            c[k] += m->vert_F[i][k] / m->nv;
    for (int i = 0; i < m->nv; i++) {
        double dv[3] = {m->vert_F[i][0] - c[0], m->vert_F[i][1] - c[1], m->vert_F[i][2] - c[2]};
        r2 = fmax(r2, rc_dot(dv, dv));
    }
    m->hull_radius = 2 * sqrt(r2);
    m->hub_F[2] = p->hub_wl_cm * 0.01;
    m->pivot_F[2] = p->pivot_wl_cm * 0.01;
    m->D = p->ref_diameter_cm * 0.01;
    m->S = M_PI * m->D * m->D / 4;
    m->R = p->rotor_radius_cm * 0.01;
    double az = p->wind_azimuth_deg / DEG;
    m->wind[0] = p->wind_speed_mps * cos(az);
    m->wind[1] = p->wind_speed_mps * sin(az);
    m->wind[2] = p->wind_down_mps;
    m->n_faces = 1 + p->n_obstacles;
    if (p->pulses.n > 0) {
        m->n_hops = p->pulses.n;
        for (int i = 0; i < p->pulses.n; i++) {
            m->hop_speed_rpm[i] = p->pulses.t[i];
            m->hop_pulse_s[i] = p->pulses.v[i];
        }
    } else {
        m->n_hops = 1;
        m->hop_speed_rpm[0] = p->speed_rpm;
        m->hop_pulse_s[0] = p->pulse_s;
    }
    err->code = 0;
    rc_mass_setup(m, p, err);
    if (err->code)
        return err->code;
    if (!(m->base_m > 0))
        return set_error(err, RC_ERR_INPUT, "vehicle: the base vehicle mass is %g g; expected > 0",
                         m->base_m * 1e3);
    return 0;
}

void rc_data_init(rc_data *d, const rc_model *m)
{
    memset(d, 0, sizeof *d);
    int nmax = RC_NX_BODY + RC_NX_CONTACT * RC_MAX_CONTACTS;
    double *buf = calloc((size_t)nmax * 8, sizeof(double));
    d->x = buf;
    d->k1 = buf + nmax;
    d->k2 = buf + 2 * nmax;
    d->k3 = buf + 3 * nmax;
    d->k4 = buf + 4 * nmax;
    d->xt = buf + 5 * nmax;
    d->xgood = buf + 6 * nmax;
    d->xsave = buf + 7 * nmax;
    d->contact = calloc(RC_MAX_CONTACTS, sizeof *d->contact);
    d->cidx = malloc((size_t)m->nv * (size_t)m->n_faces * sizeof *d->cidx);
    for (int i = 0; i < m->nv * m->n_faces; i++)
        d->cidx[i] = -1;
    d->t_on = INFINITY;
    d->x[3] = 1;
    d->x[15] = 1;
}

void rc_data_free(rc_data *d)
{
    free(d->x);
    free(d->contact);
    free(d->cidx);
    memset(d, 0, sizeof *d);
}

void rc_compose_at(const rc_model *m, rc_data *d, double t)
{
    const rc_params *p = m->p;
    double tau = t - d->t_on;
    if (!(tau > 0))
        tau = 0;
    double az = rc_series_eval(&p->im_azimuth_deg, tau) / DEG;
    double pitch = rc_series_eval(&p->im_pitch_deg, tau) / DEG;
    rc_mass_compose(m, p->im_mass_g * 1e-3 * p->mass_scale, p->im_offset_cm * 0.01, az, pitch,
                    &d->mass);
    d->clear = 0; /* the vertices moved about the CG */
}

/* ---- outputs ------------------------------------------------------------- */
typedef struct outputs {
    char dir[1024];
    FILE *hist;
    rc_out *hist_out;
    rc_snap_writer *snap;
    double next_snap_t;
    double snap_dt;
    long hist_every;
    int samples; /* history rows or on_sample: the sample's forces are needed */
    void (*on_sample)(const rc_sample *, void *);
    void *user;
    rc_snap_contact *sc; /* scratch */
    char hist_buf[1 << 16];
} outputs;

/* The sample at d->t, to on_sample and history.csv. */
static void emit_sample(const outputs *o, const rc_model *m, const rc_data *d)
{
    rc_sample s;
    rc_history_sample(m, d, &s);
    if (o->on_sample)
        o->on_sample(&s, o->user);
    if (o->hist)
        rc_history_row(o->hist, &s);
}

/* Evaluates forces and contact states at the current state, and with
 * outputs also what only the files need (contact points, rotor tilt). */
static void evaluate(const rc_model *m, rc_data *d, int want_out)
{
    /* into k1: the next step reuses it when neither contacts nor mass change */
    rc_derivative(m, d, d->t, d->x, d->k1, want_out ? d->contact : NULL);
}

/* sc NULL: the frame without its contacts (only a sample's own frame needs
 * them: the one before it lends only its kinematics to the interpolation) */
static void make_frame(const rc_data *d, rc_snap_frame *f, rc_snap_contact *sc)
{
    const double *x = d->x;
    memset(f, 0, sizeof *f);
    f->t_s = d->t;
    memcpy(f->cg_m, x, 3 * sizeof(double));
    memcpy(f->quat, x + 3, 4 * sizeof(double));
    memcpy(f->cg_F_m, d->mass.cg_F, 3 * sizeof(double));
    double T[9];
    rc_quat_to_dcm(f->quat, T);
    rc_mv(T, x + 7, f->vel_mps);
    memcpy(f->omega_rps, x + 10, 3 * sizeof(double));
    f->rotor_tilt_rad[0] = d->f.rotor_tilt[0];
    f->rotor_tilt_rad[1] = d->f.rotor_tilt[1];
    f->blade_angle_rad[0] = fmod(d->blade_angle, 2 * M_PI);
    f->blade_angle_rad[1] = fmod(-d->blade_angle, 2 * M_PI);
    f->rotor_speed_rpm = d->omega_rpm;
    f->thrust_N = d->f.thrust;
    f->power_W = d->f.power;
    f->charge_mAh = x[16];
    memcpy(f->im_F_m, d->mass.im_F, 3 * sizeof(double));
    f->flags = (d->powered ? RC_SNAP_POWERED : 0) | (d->f.n_loaded == 0 ? RC_SNAP_AIRBORNE : 0);
    f->hop = (uint32_t)d->hop;
    uint32_t n = 0;
    for (int i = 0; sc && i < d->nc; i++) {
        const rc_contact *c = &d->contact[i];
        if (c->state == RC_CONTACT_SEPARATING)
            continue;
        memcpy(sc[n].point_m, c->point, sizeof c->point);
        memcpy(sc[n].normal_N, c->Fn, sizeof c->Fn);
        memcpy(sc[n].friction_N, c->Ft, sizeof c->Ft);
        sc[n].state = (uint32_t)c->state;
        sc[n].face = (uint32_t)c->face;
        n++;
    }
    f->n_contacts = n;
    f->contacts = sc;
}

static void lerp_frame(const rc_snap_frame *a, rc_snap_frame *b, double t)
{
    /* b := frame at time t between a and b (contacts stay those of b) */
    double u = (t - a->t_s) / (b->t_s - a->t_s);
    if (!(u >= 0))
        u = 0;
    if (u > 1)
        u = 1;
#define L(f) b->f = a->f + (b->f - a->f) * u
    for (int k = 0; k < 3; k++) {
        L(cg_m[k]);
        L(cg_F_m[k]);
        L(vel_mps[k]);
        L(omega_rps[k]);
        L(im_F_m[k]);
    }
    for (int k = 0; k < 2; k++) {
        L(rotor_tilt_rad[k]);
        double dd = remainder(b->blade_angle_rad[k] - a->blade_angle_rad[k], 2 * M_PI);
        b->blade_angle_rad[k] = fmod(a->blade_angle_rad[k] + dd * u, 2 * M_PI);
    }
    L(rotor_speed_rpm);
    L(thrust_N);
    L(power_W);
    L(charge_mAh);
#undef L
    double q[4];
    rc_quat_slerp(a->quat, b->quat, u, q);
    memcpy(b->quat, q, sizeof q);
    b->t_s = t;
}

static int outputs_open(outputs *o, const rc_model *m, const rc_params *p, const rc_run_options *opt,
                        rc_error *err)
{
    memset(o, 0, sizeof *o);
    if (!opt)
        return 0;
    double hz = opt->history_hz > 0 ? opt->history_hz : p->history_hz;
    o->hist_every = lround(1.0 / (hz * p->dt_s));
    if (o->hist_every < 1)
        o->hist_every = 1;
    o->on_sample = opt->on_sample;
    o->user = opt->user;
    o->samples = o->on_sample != NULL;
    if (!opt->out_dir)
        return 0;
    snprintf(o->dir, sizeof o->dir, "%s", opt->out_dir);
    char e2[1024];
    if (rc_mkdir_p(o->dir, e2, sizeof e2) != 0)
        return set_error(err, RC_ERR_RUNTIME, "%s", e2);
    /* summary.json marks a complete folder (docs/formats.md): withdrawn
     * before any file of the new set replaces one of the old */
    char marker[1100];
    snprintf(marker, sizeof marker, "%s/summary.json", o->dir);
    if (unlink(marker) != 0 && errno != ENOENT)
        return set_error(err, RC_ERR_RUNTIME, "%s: cannot replace: %s", marker, strerror(errno));
    if (opt->write_history) {
        char path[1100];
        snprintf(path, sizeof path, "%s/history.csv", o->dir);
        o->hist_out = rc_out_open(path, 0, e2, sizeof e2);
        if (!o->hist_out)
            return set_error(err, RC_ERR_RUNTIME, "%s", e2);
        o->hist = rc_out_fp(o->hist_out);
        setvbuf(o->hist, o->hist_buf, _IOFBF, sizeof o->hist_buf); /* few, large writes */
        rc_history_header(o->hist);
        o->samples = 1;
    }
    if (opt->write_snapshots) {
        rc_snap_header h;
        memset(&h, 0, sizeof h);
        snprintf(h.scene_name, sizeof h.scene_name, "%.*s", RC_SNAP_NAME_LEN - 1, p->name);
        h.rate_hz = opt->snapshot_hz > 0 ? opt->snapshot_hz : p->snapshot_hz;
        h.dt_s = p->dt_s;
        h.vehicle_height_m = p->height_cm * 0.01;
        h.cage_diameter_m = p->cage_diameter_cm * 0.01;
        h.rotor_radius_m = p->rotor_radius_cm * 0.01;
        memcpy(h.rotor_hub_F_m, m->hub_F, sizeof m->hub_F);
        memcpy(h.im_pivot_F_m, m->pivot_F, sizeof m->pivot_F);
        memcpy(h.wind_mps, m->wind, sizeof m->wind);
        h.gravity_mps2 = p->gravity;
        h.n_obstacles = (uint32_t)p->n_obstacles;
        for (int i = 0; i < p->n_obstacles; i++) {
            h.obstacles[i].kind = (uint32_t)p->obstacles[i].kind;
            memcpy(h.obstacles[i].p, p->obstacles[i].p, sizeof h.obstacles[i].p);
        }
        char path[1100];
        snprintf(path, sizeof path, "%s/snapshots.rcs", o->dir);
        o->snap = rc_snap_writer_open(path, &h, e2, sizeof e2);
        if (!o->snap)
            return set_error(err, RC_ERR_RUNTIME, "%s", e2);
        o->snap_dt = 1.0 / h.rate_hz;
        o->next_snap_t = 0;
        o->sc = malloc(RC_MAX_CONTACTS * sizeof *o->sc);
    }
    return 0;
}

static void outputs_abort(outputs *o)
{
    rc_out_abort(o->hist_out);
    o->hist_out = NULL;
    o->hist = NULL;
    if (o->snap) {
        rc_snap_writer_close(o->snap, 0, NULL, 0);
        o->snap = NULL;
    }
    free(o->sc);
    o->sc = NULL;
}

/* ---- rest attitude ----------------------------------------------------------
 * Where the vehicle comes to rest on flat ground: the minimum of the
 * potential of gravity plus the series contact springs (frictionless
 * statics, docs/spec.md 6.3 and 8.1) over roll, pitch and sink.  The dynamic settle that
 * follows starts from it; friction in the stuck contact patch would
 * otherwise freeze the settle anywhere in a band of a degree or more. */
static void euler_quat(double phi, double th, double psi, double q[4])
{
    double c0 = cos(phi / 2), s0 = sin(phi / 2), c1 = cos(th / 2), s1 = sin(th / 2),
           c2 = cos(psi / 2), s2 = sin(psi / 2);
    q[0] = c0 * c1 * c2 + s0 * s1 * s2;
    q[1] = s0 * c1 * c2 - c0 * s1 * s2;
    q[2] = c0 * s1 * c2 + s0 * c1 * s2;
    q[3] = c0 * c1 * s2 - s0 * s1 * c2;
}

static double rest_energy(const rc_model *m, const rc_mass *ms, double phi, double th,
                          double *zc_out)
{
    const rc_params *p = m->p;
    double q[4], T[9];
    euler_quat(phi, th, 0, q);
    rc_quat_to_dcm(q, T);
    double k = p->k1n * p->k2n / (p->k1n + p->k2n), W = ms->m * p->gravity;
    double zr[RC_MAX_VERTICES], zmax = -INFINITY;
    for (int i = 0; i < m->nv; i++) {
        double rb[3] = {m->vert_F[i][0] - ms->cg_F[0], m->vert_F[i][1] - ms->cg_F[1],
                        m->vert_F[i][2] - ms->cg_F[2]};
        zr[i] = T[6] * rb[0] + T[7] * rb[1] + T[8] * rb[2];
        zmax = fmax(zmax, zr[i]);
    }
    /* CG z (down) where the springs carry the weight. The spring force is
     * convex and piecewise linear in the sink, so Newton's method started
     * where the lowest vertex alone carries W converges from above. */
    double zc = -zmax + W / k;
    for (int it = 0; it < 50; it++) {
        double F = 0, dF = 0;
        for (int i = 0; i < m->nv; i++)
            if (zc + zr[i] > 0) {
                F += k * (zc + zr[i]);
                dF += k;
            }
        double step = (F - W) / dF;
        zc -= step;
        if (step < 1e-13)
            break;
    }
    double U = -W * zc;
    for (int i = 0; i < m->nv; i++) {
        double pen = fmax(0, zc + zr[i]);
        U += 0.5 * k * pen * pen;
    }
    if (zc_out)
        *zc_out = zc;
    return U;
}

static double golden(const rc_model *m, const rc_mass *ms, double a, double b, double other,
                     int which)
{
    const double g = 0.5 * (sqrt(5.0) - 1);
    double c = b - g * (b - a), d = a + g * (b - a);
#define E(v) (which ? rest_energy(m, ms, other, v, NULL) : rest_energy(m, ms, v, other, NULL))
    double fc = E(c), fd = E(d);
    for (int it = 0; it < 32; it++) {
        if (fc < fd) {
            b = d;
            d = c;
            fd = fc;
            c = b - g * (b - a);
            fc = E(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + g * (b - a);
            fd = E(d);
        }
    }
#undef E
    return 0.5 * (a + b);
}

static void rest_attitude(const rc_model *m, const rc_mass *ms, double *phi, double *th,
                          double *zc)
{
    const double lim = 30 / DEG;
    *phi = 0;
    *th = 0;
    for (int round = 0; round < 3; round++) {
        *th = golden(m, ms, -lim, lim, *phi, 1);
        *phi = golden(m, ms, -lim, lim, *th, 0);
    }
    rest_energy(m, ms, *phi, *th, zc);
}

/* ---- the run --------------------------------------------------------------- */
static const char *state_name(int i)
{
    static const char *names[RC_NX_BODY] = {"x",  "y",  "z",  "q0", "q1", "q2",
                                            "q3", "u",  "v",  "w",  "p",  "q",
                                            "r",  "disc_x", "disc_y", "disc_z", "charge"};
    if (i < RC_NX_BODY)
        return names[i];
    static const char *cn[RC_NX_CONTACT] = {"s1n", "s2n", "s1t_x", "s1t_y", "s1t_z",
                                             "s2t_x", "s2t_y", "s2t_z"};
    return cn[(i - RC_NX_BODY) % RC_NX_CONTACT];
}

static double obstacle_clearance(const rc_model *m, const rc_data *d)
{
    double best = INFINITY;
    if (m->n_faces <= 1)
        return best;
    double q[4] = {d->x[3], d->x[4], d->x[5], d->x[6]}, T[9];
    rc_quat_to_dcm(q, T);
    for (int face = 1; face < m->n_faces; face++) {
        double n[3];
        double cdist = rc_face_distance(m, face, d->x, n);
        if (cdist > m->hull_radius + best && isfinite(best))
            continue;
        if (cdist - m->hull_radius > 0.5) { /* far: the centre bound is enough */
            best = fmin(best, cdist - m->hull_radius);
            continue;
        }
        for (int iv = 0; iv < m->nv; iv++) {
            double rb[3] = {m->vert_F[iv][0] - d->mass.cg_F[0], m->vert_F[iv][1] - d->mass.cg_F[1],
                            m->vert_F[iv][2] - d->mass.cg_F[2]};
            double ri[3], pt[3];
            rc_mv(T, rb, ri);
            for (int k = 0; k < 3; k++)
                pt[k] = d->x[k] + ri[k];
            best = fmin(best, rc_face_distance(m, face, pt, n));
        }
    }
    return best;
}

/* The first entry of the grid step and the state there (the touchdown figures). */
static void note_entry(rc_data *d, double t)
{
    if (isnan(d->entry_t)) {
        d->entry_t = t;
        memcpy(d->entry_x, d->x, sizeof d->entry_x);
    }
}

/* Advances the state by h from t0.  Contact makes the right-hand side
 * non-smooth in one place only: a vertex entering a face, where its damper
 * force jumps from zero to c u_n (stick, slip and separation switches are
 * continuous in the forces, docs/model.md).  A step across an entry is cut
 * at the crossing time, found on a cubic Hermite of the vertex's gap: the
 * state there comes from the step's own stages (RK4's third-order dense
 * output, no new evaluations), the contact is added, and the rest of the
 * step is taken from it; so the error of an entry is O(h^4), as for RK4's
 * global error, instead of the O(h) of stepping across it. */
static void advance(const rc_model *m, rc_data *d, double t0, double h, int k1_ready)
{
    double t = t0, t1 = t0 + h, tiny = 1e-9 * h;
    double *save = d->xsave;
    for (int split = 0;; split++) {
        int n = RC_NX_BODY + RC_NX_CONTACT * d->nc, face, iv;
        double hs = t1 - t;
        memcpy(save, d->x, (size_t)n * sizeof(double));
        d->t = t;
        rc_step(m, d, hs, k1_ready);
        d->clear = 0;
        if (split >= RC_MAX_ENTRIES)
            break;
        double s = rc_contact_entry(m, d, save, hs, &face, &iv);
        d->clear = s == INFINITY;
        if (s == INFINITY)
            break;
        if (!(s * hs < hs - tiny)) { /* at the very end: the next detection adds it */
            note_entry(d, t1);
            break;
        }
        if (s * hs > tiny) {
            rc_step_dense(d, n, save, hs, s); /* the state at the crossing, from the stages */
            t += s * hs;
        } else
            memcpy(d->x, save, (size_t)n * sizeof(double));
        note_entry(d, t);
        rc_contact_detect(m, d);
        rc_contact_enter(m, d, face, iv); /* if the detection left it just outside */
        k1_ready = 0;
    }
}

/* Asleep: the state is held while the step count goes on to `until`; the
 * samples the wait covers are written (history rows, snapshot frames). */
static void hold(outputs *o, const rc_model *m, rc_data *d, long *step, long until,
                 rc_snap_frame *fcur, rc_snap_contact *sc_cur)
{
    double dt = m->p->dt_s;
    evaluate(m, d, o->samples || o->snap);
    if (o->snap)
        make_frame(d, fcur, sc_cur);
    while (*step < until) {
        ++*step;
        d->t = (double)*step * dt;
        if (o->samples && *step % o->hist_every == 0)
            emit_sample(o, m, d);
        if (o->snap) {
            while (d->t >= o->next_snap_t - 1e-12) {
                rc_snap_frame fi = *fcur;
                fi.t_s = o->next_snap_t;
                rc_snap_writer_frame(o->snap, &fi);
                o->next_snap_t += o->snap_dt;
            }
            fcur->t_s = d->t;
        }
    }
}

int rc_run(const rc_scene *s, const rc_run_options *opt, rc_summary *sum, rc_error *err)
{
    const rc_params *p = &s->p;
    rc_model *m = malloc(sizeof *m);
    rc_data d;
    memset(&d, 0, sizeof d);
    memset(sum, 0, sizeof *sum);
    err->code = 0;
    err->msg[0] = 0;
    struct timespec w0, w1;
    clock_gettime(CLOCK_MONOTONIC, &w0);
    outputs o;
    memset(&o, 0, sizeof o);
    int rc = rc_model_setup(m, p, rc_scene_path(s), err);
    if (rc) {
        free(m);
        return rc;
    }
    rc_data_init(&d, m);
    double *xgood = d.xgood;

    /* initial state: at rest, given attitude, lowest vertex settle_height above ground */
    double *x = d.x;
    rc_compose_at(m, &d, 0);
    double phi0 = p->initial_roll_deg / DEG, th0 = p->initial_pitch_deg / DEG;
    double z_rest = NAN;
    if (isnan(phi0) && isnan(th0)) {
        /* placed at the elastic rest state, springs already carrying the
         * weight (each new contact starts with its penetration): no drop, so
         * the settle and the launch attitude do not depend on dt */
        rest_attitude(m, &d.mass, &phi0, &th0, &z_rest);
    } else if (isnan(phi0) || isnan(th0)) {
        double rp, rt, zr;
        rest_attitude(m, &d.mass, &rp, &rt, &zr);
        if (isnan(phi0))
            phi0 = rp;
        if (isnan(th0))
            th0 = rt;
    }
    euler_quat(phi0, th0, p->initial_yaw_deg / DEG, x + 3);
    double T[9];
    rc_quat_to_dcm(x + 3, T);
    double zmax = -INFINITY;
    for (int iv = 0; iv < m->nv; iv++) {
        double rb[3] = {m->vert_F[iv][0] - d.mass.cg_F[0], m->vert_F[iv][1] - d.mass.cg_F[1],
                        m->vert_F[iv][2] - d.mass.cg_F[2]};
        zmax = fmax(zmax, T[6] * rb[0] + T[7] * rb[1] + T[8] * rb[2]);
    }
    x[0] = p->initial_x_m;
    x[1] = p->initial_y_m;
    if (!isnan(p->initial_z_m))
        x[2] = p->initial_z_m;
    else if (!isnan(z_rest))
        x[2] = z_rest;
    else
        x[2] = -zmax - p->settle_height_cm * 0.01;
    x[13] = T[2];
    x[14] = T[5];
    x[15] = T[8];
    double v0[3] = {p->initial_vx_mps, p->initial_vy_mps, p->initial_vz_mps};
    rc_mtv(T, v0, x + 7); /* body axes (u, v, w) of the initial inertial velocity */

    rc = outputs_open(&o, m, p, opt, err);
    if (rc)
        goto fail;

    rc_snap_frame fprev, fcur;
    rc_snap_contact *sc_cur = o.sc;
    long step = 0;
    double dt = p->dt_s;
    d.t = 0;
    rc_contact_log *clog = opt ? opt->contact_log : NULL; /* events.c */
    evaluate(m, &d, o.samples || o.snap || clog);
    if (clog)
        rc_contact_log_step(clog, m, &d);
    if (o.samples)
        emit_sample(&o, m, &d);
    if (o.snap) {
        make_frame(&d, &fcur, sc_cur);
        rc_snap_writer_frame(o.snap, &fcur);
        o.next_snap_t = o.snap_dt;
    }
    enum { SETTLE, HOP, DONE } phase = SETTLE;
    double rest_since = -1, last_lively = 0;
    rc_hop_track track;
    memset(&track, 0, sizeof track);
    double charge0 = 0;
    double last_good_t = 0;
    double min_clear = INFINITY;
    int obstacle_contact = 0;

    int force_k1 = 1; /* the state machine changed the schedule: recompute k1 */
    /* a sweep's shared settle (settle.c): start at the first hop, or keep it */
    int no_files = !o.dir[0] && !o.on_sample; /* nor samples */
    rc_settled **settle_out = opt ? opt->settle_out : NULL;
    if (settle_out)
        *settle_out = NULL;
    if (!no_files)
        settle_out = NULL;
    if (no_files && opt && rc_settle_fits(opt->settled, m)) {
        rc_settle_loop sl;
        rc_settle_restore(opt->settled, &d, &sl);
        step = sl.step;
        last_lively = sl.last_lively;
        last_good_t = sl.last_good_t;
        min_clear = sl.min_clear;
        charge0 = sl.charge0;
        obstacle_contact = sl.obstacle_contact;
        sum->max_contacts = sl.max_contacts;
        sum->hop[0] = sl.hop0;
        track = sl.track;
        phase = HOP; /* as the settle left it: rest_since = -1 */
    }
    while (phase != DONE) {
        if (d.t >= p->t_end_s - 1e-12) {
            if (phase == HOP && sum->n_hops < RC_MAX_HOPS) {
                rc_hop_end(&sum->hop[sum->n_hops], &track, &d, p, charge0, 0);
                sum->n_hops++;
            }
            break;
        }
        int k1_ready = !force_k1;
        force_k1 = 0;
        if (p->im_azimuth_deg.n || p->im_pitch_deg.n) {
            rc_compose_at(m, &d, d.t);
            k1_ready = 0;
        }
        if (rc_contact_detect(m, &d) == RC_DETECT_NEW_K1)
            k1_ready = 0;
        if (d.nc > sum->max_contacts)
            sum->max_contacts = d.nc;
        int n = RC_NX_BODY + RC_NX_CONTACT * d.nc;
        memcpy(xgood, d.x, (size_t)n * sizeof(double));
        if (o.snap) {
            fprev = fcur; /* lerp_frame keeps the contacts of the later frame */
            fprev.n_contacts = 0;
            fprev.contacts = NULL;
        }
        d.entry_t = NAN;
        double bn_prev = d.f.bn_max;
        double t_ev = rc_rotor_next_event(m, &d, d.t);
        if (t_ev < d.t + dt - 1e-12) {
            /* a schedule event inside the step: end a substep exactly there */
            double t0 = d.t;
            d.t_event = t_ev;
            d.event_side = -1;
            advance(m, &d, t0, t_ev - t0, k1_ready);
            d.event_side = +1;
            rc_contact_detect(m, &d);
            advance(m, &d, t_ev, t0 + dt - t_ev, 0);
            d.event_side = 0;
        } else {
            /* an event at the end of the step: its last stage sees the state before */
            if (t_ev <= d.t + dt + 1e-12) {
                d.t_event = t_ev;
                d.event_side = -1;
            }
            advance(m, &d, d.t, dt, k1_ready);
            d.event_side = 0;
        }
        if (d.nc > sum->max_contacts)
            sum->max_contacts = d.nc;
        n = RC_NX_BODY + RC_NX_CONTACT * d.nc;
        step++;
        d.t = (double)step * dt;
        /* divergence checks */
        /* one branch-free pass (it vectorises); the loop below only names
         * the culprit */
        double lim = p->height_cm * 0.01;
        int any = 0;
        for (int i = 0; i < RC_NX_BODY; i++)
            any |= !(fabs(d.x[i]) <= DBL_MAX);
        for (int i = RC_NX_BODY; i < n; i++)
            any |= !(fabs(d.x[i]) <= lim);
        for (int i = 0; any && i < n; i++) { /* i: contact-major (rc_state_slot) */
            double xi = d.x[rc_state_slot(i, d.nc)];
            int bad = !isfinite(xi);
            if (!bad && i >= RC_NX_BODY && fabs(xi) > lim)
                bad = 2;
            if (bad) {
                char st[600];
                snprintf(st, sizeof st, "pos (%.6g, %.6g, %.6g) m, vel (%.6g, %.6g, %.6g) m/s, rates (%.6g, %.6g, %.6g) rad/s",
                                 xgood[0], xgood[1], xgood[2], xgood[7], xgood[8], xgood[9],
                                 xgood[10], xgood[11], xgood[12]);
                rc = set_error(err, RC_ERR_DIVERGED,
                               "%s: simulation diverged at t = %.6f s: state %s%s%d%s is %s "
                               "(%.6g); last good state at t = %.6f s: %s; try a smaller sim.dt_s",
                               p->name, d.t, state_name(i), i >= RC_NX_BODY ? " of contact " : "",
                               i >= RC_NX_BODY ? (i - RC_NX_BODY) / RC_NX_CONTACT : 0,
                               "", bad == 2 ? "a deflection beyond the hull's size" : "not finite",
                               xi, last_good_t, st);
                goto fail;
            }
        }
        last_good_t = d.t;
        d.blade_angle += d.omega_rpm * (2 * M_PI / 60) * dt;
        /* outputs at the new state */
        evaluate(m, &d, o.samples || o.snap || clog);
        if (clog)
            rc_contact_log_step(clog, m, &d);
        if (m->n_faces > 1) {
            for (int i = 0; i < d.nc; i++)
                if (d.contact[i].face > 0 && d.contact[i].last != RC_CONTACT_SEPARATING)
                    obstacle_contact = 1;
            if (step % 10 == 0)
                min_clear = fmin(min_clear, obstacle_clearance(m, &d));
        }
        if (o.samples && step % o.hist_every == 0)
            emit_sample(&o, m, &d);
        if (o.snap && d.t >= o.next_snap_t - 1e-12) {
            make_frame(&d, &fcur, sc_cur);
            while (d.t >= o.next_snap_t - 1e-12) {
                rc_snap_frame fi = fcur;
                lerp_frame(&fprev, &fi, o.next_snap_t);
                rc_snap_writer_frame(o.snap, &fi);
                o.next_snap_t += o.snap_dt;
            }
        } else if (o.snap) {
            make_frame(&d, &fcur, NULL);
        }

        /* state machine */
        double vi[3];
        rc_quat_to_dcm(d.x + 3, T);
        rc_mv(T, d.x + 7, vi);
        double speed = sqrt(rc_dot(vi, vi));
        double rate = sqrt(rc_dot(d.x + 10, d.x + 10)) * DEG;
        int still = speed < p->rest_speed_mps && rate < p->rest_rate_dps && d.omega_rpm == 0 &&
                    !d.powered && d.f.n_loaded > 0;
        if (still) {
            if (rest_since < 0)
                rest_since = d.t;
        } else
            rest_since = -1;
        int at_rest = rest_since >= 0 && d.t - rest_since >= p->rest_time_s - 1e-12;
        /* A hop ends when the rocking has died down: the kinetic energy stayed
         * below sim.rest_kinetic_J for sim.rest_window_s (longer than a rocking
         * period, so it bounds the energy left in the rocking). */
        double Iw[3];
        rc_mv(d.mass.I, d.x + 10, Iw);
        double ke = 0.5 * d.mass.m * speed * speed + 0.5 * rc_dot(d.x + 10, Iw);
        if (ke >= p->rest_kinetic_J || d.omega_rpm > 0 || d.f.n_loaded == 0)
            last_lively = d.t;
        int hop_over = d.t - last_lively >= p->rest_window_s - 1e-12;
        if (phase == HOP && p->sleep_at_rest && !hop_over && !at_rest && d.t > d.t_on + 0.05 &&
            rc_body_can_sleep(m, &d, d.t - last_lively)) {
            /* the body sleeps (sleep.c): held until the hop would end */
            double t_wake = last_lively + p->rest_window_s;
            if (still)
                t_wake = fmin(t_wake, rest_since + p->rest_time_s);
            long wake = (long)ceil(fmin(t_wake, p->t_end_s) / dt - 1e-9);
            hold(&o, m, &d, &step, wake, &fcur, sc_cur);
            at_rest = still && d.t - rest_since >= p->rest_time_s - 1e-12;
            hop_over = d.t - last_lively >= p->rest_window_s - 1e-12;
        }

        if (phase == HOP) {
            rc_hop_update(&sum->hop[sum->n_hops], &track, m, &d, bn_prev, dt);
            if ((at_rest || hop_over) && d.t > d.t_on + 0.05) {
                rc_hop_end(&sum->hop[sum->n_hops], &track, &d, p, charge0, 1);
                sum->n_hops++;
                if (d.hop + 1 >= m->n_hops || sum->n_hops >= RC_MAX_HOPS) {
                    phase = DONE;
                    break;
                }
                d.hop++;
                force_k1 = 1;
                phase = SETTLE;
                d.t_on = INFINITY;
                rest_since = d.t - p->rest_time_s; /* stays at rest */
            }
        }
        if (phase == SETTLE && at_rest) {
            double earliest = d.hop == 0 ? p->t_on_s : d.t + p->hop_wait_s;
            long on_step = (long)ceil(fmax(earliest, d.t) / dt - 1e-9);
            if (p->sleep_at_rest && on_step > step) {
                hold(&o, m, &d, &step, on_step, &fcur, sc_cur); /* asleep */
            }
            if (step >= on_step) {
                d.t_on = (double)on_step * dt;
                force_k1 = 1;
                charge0 = d.x[16];
                rc_hop_begin(&sum->hop[sum->n_hops], &track, &d);
                phase = HOP;
                rest_since = -1;
                if (settle_out && d.hop == 0) {
                    rc_settle_loop sl = {step, last_lively, last_good_t, min_clear, charge0,
                                         obstacle_contact, sum->max_contacts, sum->hop[0],
                                         track};
                    *settle_out = rc_settle_capture(m, &d, &sl);
                }
            }
        }
    }
    sum->sim_time_s = d.t;
    sum->steps = step;
    sum->min_obstacle_clearance_m = min_clear;
    sum->obstacle_contact = obstacle_contact;
    if (sum->n_hops == 0) {
        rc = set_error(err, RC_ERR_RUNTIME,
                       "%s: the vehicle never came to rest before sim.t_end_s = %g s, so no hop "
                       "started; expected a larger sim.t_end_s or a stable initial attitude",
                       p->name, p->t_end_s);
        goto fail;
    }
    clock_gettime(CLOCK_MONOTONIC, &w1);
    sum->wall_time_s = (double)(w1.tv_sec - w0.tv_sec) + 1e-9 * (double)(w1.tv_nsec - w0.tv_nsec);

    /* commit outputs */
    if (o.dir[0]) {
        char e2[1200];
        if (o.hist_out) {
            rc_out *h = o.hist_out;
            o.hist_out = NULL;
            o.hist = NULL;
            if (rc_out_commit(h, e2, sizeof e2)) {
                rc = set_error(err, RC_ERR_RUNTIME, "%s", e2);
                goto fail;
            }
        }
        if (o.snap) {
            rc_snap_writer *sw = o.snap;
            o.snap = NULL;
            if (rc_snap_writer_close(sw, 1, e2, sizeof e2)) {
                rc = set_error(err, RC_ERR_RUNTIME, "%s", e2);
                goto fail;
            }
        }
        /* the marker last: the set is complete once it carries its name */
        char *json = rc_summary_json(s, sum);
        char path[1100];
        snprintf(path, sizeof path, "%s/summary.json", o.dir);
        if (!json)
            snprintf(e2, sizeof e2, "%s: out of memory", path);
        int bad = !json || rc_out_write_file(path, json, strlen(json), 0, e2, sizeof e2);
        free(json);
        if (bad) {
            rc = set_error(err, RC_ERR_RUNTIME, "%s", e2);
            goto fail;
        }
    }
    free(o.sc);
    rc_data_free(&d);
    free(m);
    return RC_OK;
fail:
    /* a failed run leaves nothing that looks complete: its temporaries go,
     * and the folder has no summary.json (withdrawn in outputs_open) */
    outputs_abort(&o);
    rc_data_free(&d);
    free(m);
    return rc ? rc : RC_ERR_RUNTIME;
}
