/*
 * events.c - the contact event log and per-step contact traces (events.h).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "events.h"
#include "model.h"

#define DEG (180.0 / M_PI)

static const char *const ev_names[RC_EV_COUNT] = {"touchdown", "max_penetration", "stick",
                                                  "liftoff", "rest"};
static const char *const tr_names[RC_TR_COUNT] = {
    "contacts",    "stick",    "slip", "normal_N", "friction_N", "penetration_mm",
    "cg_height_m", "tilt_deg", "x_m",  "y_m",      "speed_mps",  "rate_dps"};
static const char *const tr_units[RC_TR_COUNT] = {"-", "-",   "-", "N", "N",   "mm",
                                                  "m", "deg", "m", "m", "m/s", "deg/s"};

const char *rc_event_kind_name(int kind)
{
    return kind >= 0 && kind < RC_EV_COUNT ? ev_names[kind] : "?";
}

int rc_event_kind_parse(const char *name)
{
    for (int i = 0; i < RC_EV_COUNT; i++)
        if (!strcmp(name, ev_names[i]))
            return i;
    return -1;
}

const char *rc_trace_name(int q)
{
    return q >= 0 && q < RC_TR_COUNT ? tr_names[q] : "?";
}

const char *rc_trace_unit(int q)
{
    return q >= 0 && q < RC_TR_COUNT ? tr_units[q] : "?";
}

void rc_contact_log_init(rc_contact_log *log)
{
    memset(log, 0, sizeof *log);
    log->loaded_prev = -1;
    log->pen_max = -INFINITY;
}

void rc_contact_log_free(rc_contact_log *log)
{
    free(log->rows);
    free(log->ev);
    rc_contact_log_init(log);
}

static void add_event(rc_contact_log *log, int kind, double t, double value)
{
    if (log->n_ev == log->cap_ev) {
        size_t cap = log->cap_ev ? 2 * log->cap_ev : 32;
        rc_contact_event *e = realloc(log->ev, cap * sizeof *e);
        if (!e) {
            log->oom = 1;
            return;
        }
        log->ev = e;
        log->cap_ev = cap;
    }
    log->count[kind]++;
    log->ev[log->n_ev++] = (rc_contact_event){kind, log->count[kind], t, value};
}

void rc_contact_log_step(rc_contact_log *log, const rc_model *m, const rc_data *d)
{
    if (log->n_rows == log->cap_rows) {
        size_t cap = log->cap_rows ? 2 * log->cap_rows : 4096;
        rc_trace_row *r = realloc(log->rows, cap * sizeof *r);
        if (!r) {
            log->oom = 1;
            return;
        }
        log->rows = r;
        log->cap_rows = cap;
    }
    const double *x = d->x;
    double T[9], vi[3];
    rc_quat_to_dcm(x + RC_X_QUAT, T);
    rc_mv(T, x + RC_X_VEL, vi);
    double Fn[3] = {0, 0, 0}, Ft[3] = {0, 0, 0}, pen = 0;
    int loaded = 0, slip = 0;
    for (int i = 0; i < d->nc; i++) {
        const rc_contact *c = &d->contact[i];
        if (c->state == RC_CONTACT_SEPARATING)
            continue;
        loaded++;
        slip += c->state == RC_CONTACT_SLIP;
        for (int k = 0; k < 3; k++) {
            Fn[k] += c->Fn[k];
            Ft[k] += c->Ft[k];
        }
    }
    /* penetration of every vertex in contact (loaded or not) */
    for (int i = 0; i < d->nc; i++) {
        const rc_contact *c = &d->contact[i];
        double rb[3], ri[3], p[3], n[3];
        for (int k = 0; k < 3; k++)
            rb[k] = m->vert_F[c->iv][k] - d->mass.cg_F[k];
        rc_mv(T, rb, ri);
        for (int k = 0; k < 3; k++)
            p[k] = x[RC_X_POS + k] + ri[k];
        pen = fmax(pen, -rc_face_distance(m, c->face, p, n));
    }
    rc_trace_row *r = &log->rows[log->n_rows++];
    r->t_s = d->t;
    r->v[RC_TR_CONTACTS] = loaded;
    r->v[RC_TR_STICK] = loaded - slip;
    r->v[RC_TR_SLIP] = slip;
    r->v[RC_TR_NORMAL_N] = sqrt(rc_dot(Fn, Fn));
    r->v[RC_TR_FRICTION_N] = sqrt(rc_dot(Ft, Ft));
    r->v[RC_TR_PEN_MM] = pen * 1e3;
    r->v[RC_TR_HEIGHT_M] = -x[RC_X_POS + 2];
    r->v[RC_TR_TILT_DEG] = acos(fmax(-1, fmin(1, T[8]))) * DEG;
    r->v[RC_TR_X_M] = x[RC_X_POS];
    r->v[RC_TR_Y_M] = x[RC_X_POS + 1];
    r->v[RC_TR_SPEED_MPS] = sqrt(rc_dot(vi, vi));
    r->v[RC_TR_RATE_DPS] = sqrt(rc_dot(x + RC_X_RATE, x + RC_X_RATE)) * DEG;
    memcpy(r->quat, x + RC_X_QUAT, sizeof r->quat);
    r->z_m = x[RC_X_POS + 2];
    double Iw[3];
    rc_mv(d->mass.I, x + RC_X_RATE, Iw);
    double ke = 0.5 * d->mass.m * rc_dot(vi, vi) + 0.5 * rc_dot(x + RC_X_RATE, Iw);
    const rc_params *p = m->p;
    r->still =
        loaded > 0 && (ke < p->rest_kinetic_J || (r->v[RC_TR_SPEED_MPS] < p->rest_speed_mps &&
                                                  r->v[RC_TR_RATE_DPS] < p->rest_rate_dps));
    if (log->n_rows == 1)
        return; /* the initial state: contacts are not detected yet */

    int is_loaded = loaded > 0, is_slip = slip > 0;
    if (log->loaded_prev == 0 && is_loaded) {
        /* at the step's first located entry, the instant of contact */
        double t = d->t, v = r->v[RC_TR_SPEED_MPS];
        if (!isnan(d->entry_t)) { /* |body velocity| = |inertial velocity| */
            t = d->entry_t;
            v = sqrt(rc_dot(d->entry_x + RC_X_VEL, d->entry_x + RC_X_VEL));
        }
        add_event(log, RC_EV_TOUCHDOWN, t, v);
        log->touched = 1;
    } else if (log->loaded_prev == 1 && !is_loaded && log->touched) {
        add_event(log, RC_EV_LIFTOFF, d->t, 0);
    }
    if (log->touched && is_loaded && !is_slip && log->slip_prev)
        add_event(log, RC_EV_STICK, d->t, 0);
    if (log->touched && pen > log->pen_max) {
        log->pen_max = pen;
        log->t_pen_max = d->t;
    }
    log->loaded_prev = is_loaded;
    log->slip_prev = is_slip;
}

static int by_time(const void *a, const void *b)
{
    const rc_contact_event *x = a, *y = b;
    if (x->t_s != y->t_s)
        return x->t_s < y->t_s ? -1 : 1;
    return x->kind - y->kind;
}

int rc_contact_log_finish(rc_contact_log *log)
{
    if (log->touched && isfinite(log->pen_max) && !log->count[RC_EV_MAX_PENETRATION])
        add_event(log, RC_EV_MAX_PENETRATION, log->t_pen_max, log->pen_max);
    if (log->touched && log->n_rows && !log->count[RC_EV_REST]) {
        /* the start of the still stretch that lasts to the end of the log */
        size_t i = log->n_rows;
        while (i > 0 && log->rows[i - 1].still)
            i--;
        if (i < log->n_rows) {
            double t = log->rows[i].t_s;
            double t_td = INFINITY;
            for (size_t k = 0; k < log->n_ev; k++)
                if (log->ev[k].kind == RC_EV_TOUCHDOWN)
                    t_td = fmin(t_td, log->ev[k].t_s);
            if (t >= t_td)
                add_event(log, RC_EV_REST, t, 0);
        }
    }
    if (log->n_ev > 1)
        qsort(log->ev, log->n_ev, sizeof *log->ev, by_time);
    return log->oom ? -1 : 0;
}
