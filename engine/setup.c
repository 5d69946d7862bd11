/*
 * setup.c - what a run is built from: the model of the scene (constants, SI
 * units, docs/model.md "Mass properties", "The hull") and the run's data (the
 * state and the integrator's buffers, sized once: no allocation in the step,
 * docs/model.md "State and integration").
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "run.h"

#define DEG (180.0 / M_PI)

int rc_set_error(rc_error *e, int code, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(e->msg, sizeof e->msg, fmt, ap);
    va_end(ap);
    e->code = code;
    return code;
}

int rc_model_setup(rc_model *m, const rc_params *p, const char *scene_file, rc_error *err)
{
    return rc_model_build(m, p, scene_file, NULL, err);
}

/* The hull file of P: vehicle.hull beside the scene file (or absolute),
 * else ASSETS/hull_contact.csv, else the build's assets folder. */
static void hull_path(const rc_params *p, const char *scene_file, const char *assets_dir,
                      char *path, size_t cap)
{
    if (p->hull[0]) {
        const char *slash = p->hull[0] == '/' || !scene_file ? NULL : strrchr(scene_file, '/');
        if (slash)
            snprintf(path, cap, "%.*s/%s", (int)(slash - scene_file), scene_file, p->hull);
        else
            snprintf(path, cap, "%s", p->hull);
    } else
        snprintf(path, cap, "%s/hull_contact.csv",
                 assets_dir && *assets_dir ? assets_dir : RC_ASSET_DIR);
}

void rc_scene_hull_path(const rc_scene *s, const char *assets_dir, char *path, size_t cap)
{
    hull_path(&s->p, s->path[0] ? s->path : NULL, assets_dir, path, cap);
}

int rc_model_build(rc_model *m, const rc_params *p, const char *scene_file, const char *assets_dir,
                   rc_error *err)
{
    memset(m, 0, sizeof *m);
    m->p = p;
    char path[2048];
    hull_path(p, scene_file, assets_dir, path, sizeof path);
    if (rc_hull_load(m, path, err))
        return err->code; /* RC_ERR_INPUT, or RC_ERR_RUNTIME when out of memory */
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
    m->height = p->height_cm * 0.01;
    m->cage_diameter = p->cage_diameter_cm * 0.01;
    m->cp_powered_wl = p->cp_powered_wl_cm * 0.01;
    m->cp_unpowered_wl = p->cp_unpowered_wl_cm * 0.01;
    m->im_mass = p->im_mass_g * 1e-3 * p->mass_scale;
    m->im_offset = p->im_offset_cm * 0.01;
    m->settle_height = p->settle_height_cm * 0.01;
    m->liftoff_height = p->liftoff_height_cm * 0.01;
    m->skid_distance = p->skid_distance_cm * 0.01;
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
        return rc_set_error(err, RC_ERR_INPUT,
                            "vehicle: the base vehicle mass is %g g; expected > 0",
                            m->base_m * 1e3);
    return 0;
}

int rc_data_init(rc_data *d, const rc_model *m)
{
    memset(d, 0, sizeof *d);
    int nmax = RC_NX_BODY + RC_NX_CONTACT * RC_MAX_CONTACTS;
    double *buf = calloc((size_t)nmax * 8, sizeof(double));
    d->contact = calloc(RC_MAX_CONTACTS, sizeof *d->contact);
    d->cidx = malloc((size_t)m->nv * (size_t)m->n_faces * sizeof *d->cidx);
    if (!buf || !d->contact || !d->cidx) {
        free(buf);
        rc_data_free(d);
        return -1;
    }
    d->x = buf;
    d->k1 = buf + nmax;
    d->k2 = buf + 2 * nmax;
    d->k3 = buf + 3 * nmax;
    d->k4 = buf + 4 * nmax;
    d->xt = buf + 5 * nmax;
    d->xgood = buf + 6 * nmax;
    d->xsave = buf + 7 * nmax;
    for (int i = 0; i < m->nv * m->n_faces; i++)
        d->cidx[i] = -1;
    d->t_on = INFINITY;
    d->x[RC_X_QUAT] = 1;
    d->x[RC_X_DISC + 2] = 1;
    return 0;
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
    rc_mass_compose(m, m->im_mass, m->im_offset, az, pitch, &d->mass);
    d->clear = 0; /* the vertices moved about the CG */
}
