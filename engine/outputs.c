/*
 * outputs.c - the outputs of a run: the samples (rc_run_options.on_sample and
 * history.csv), the snapshot frames at their own rate, interpolated between
 * the grid steps (snapshots.rcs), and summary.json, the marker of a complete
 * folder (docs/formats.md).
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "rc_base.h"
#include "rc_rows.h"
#include "run.h"

/* The sample at d->t, to on_sample and history.csv: its row is formatted
 * on the rows' own thread (rc_rows), here only without one. */
static void emit_sample(rc_outputs *o, const rc_model *m, const rc_data *d)
{
    rc_sample here, *s = o->rows ? rc_rows_next(o->rows) : &here;
    rc_history_sample(m, d, s);
    if (o->on_sample)
        o->on_sample(s, o->user);
    if (o->rows)
        rc_rows_push(o->rows);
    else if (o->hist)
        rc_history_row(o->hist, s);
}

static void history_row(FILE *fp, const void *sample, void *ctx)
{
    (void)ctx;
    rc_history_row(fp, sample);
}

/* fmod(a, 2 pi), remembered: once the rotor stops the angle stays, and
 * fmod is a long division (about 70 instructions, twice a frame). */
static double blade_mod(rc_outputs *o, double a)
{
    if (!o->blade_known || memcmp(&a, &o->blade_in, sizeof a) != 0) { /* bits: -0 is not 0 */
        o->blade_in = a;
        o->blade_out = fmod(a, 2 * M_PI);
        o->blade_known = 1;
    }
    return o->blade_out;
}

/* sc NULL: the frame without its contacts (only a sample's own frame needs
 * them: the one before it lends only its kinematics to the interpolation) */
static void make_frame(rc_outputs *o, const rc_data *d, rc_snap_frame *f, rc_snap_contact *sc)
{
    const double *x = d->x;
    memset(f, 0, sizeof *f);
    f->t_s = d->t;
    memcpy(f->cg_m, x + RC_X_POS, 3 * sizeof(double));
    memcpy(f->quat, x + RC_X_QUAT, 4 * sizeof(double));
    memcpy(f->cg_F_m, d->mass.cg_F, 3 * sizeof(double));
    double T[9];
    rc_quat_to_dcm(f->quat, T);
    rc_mv(T, x + RC_X_VEL, f->vel_mps);
    memcpy(f->omega_rps, x + RC_X_RATE, 3 * sizeof(double));
    f->rotor_tilt_rad[0] = d->f.rotor_tilt[0];
    f->rotor_tilt_rad[1] = d->f.rotor_tilt[1];
    /* fmod(-a, y) is -fmod(a, y) exactly (fmod is exact and odd in a) */
    f->blade_angle_rad[0] = blade_mod(o, d->blade_angle);
    f->blade_angle_rad[1] = -f->blade_angle_rad[0];
    f->rotor_speed_rpm = d->omega_rpm;
    f->thrust_N = d->f.thrust;
    f->power_W = d->f.power;
    f->charge_mAh = x[RC_X_CHARGE];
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

int rc_outputs_open(rc_outputs *o, const rc_model *m, const rc_run_options *opt, rc_error *err)
{
    const rc_params *p = m->p;
    memset(o, 0, sizeof *o);
    o->fcur = &o->frame[0];
    o->fprev = &o->frame[1];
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
        return rc_set_error(err, RC_ERR_RUNTIME, "%s", e2);
    /* summary.json marks a complete folder (docs/formats.md): withdrawn
     * before any file of the new set replaces one of the old */
    char marker[1100];
    snprintf(marker, sizeof marker, "%s/summary.json", o->dir);
    if (unlink(marker) != 0 && errno != ENOENT)
        return rc_set_error(err, RC_ERR_RUNTIME, "%s: cannot replace: %s", marker, strerror(errno));
    /* and the old set's files this run does not write, which the new
     * summary.json would otherwise seem to vouch for (the ones it writes
     * leave their names as their temporaries are made: RC_OUT_RECYCLE) */
    static const char *const set_files[2] = {"history.csv", "snapshots.rcs"};
    const int writes[2] = {opt->write_history, opt->write_snapshots};
    for (int k = 0; k < 2; k++) {
        char path[1100];
        snprintf(path, sizeof path, "%s/%s", o->dir, set_files[k]);
        struct stat st;
        if (!writes[k] && lstat(path, &st) == 0 && !S_ISDIR(st.st_mode) && unlink(path) != 0)
            return rc_set_error(err, RC_ERR_RUNTIME, "%s: cannot withdraw: %s", path,
                                strerror(errno));
    }
    if (opt->write_history) {
        char path[1100];
        snprintf(path, sizeof path, "%s/history.csv", o->dir);
        o->hist_out = rc_out_open(path, RC_OUT_RECYCLE, e2, sizeof e2);
        if (!o->hist_out)
            return rc_set_error(err, RC_ERR_RUNTIME, "%s", e2);
        o->hist = rc_out_fp(o->hist_out);
        setvbuf(o->hist, o->hist_buf, _IOFBF, sizeof o->hist_buf); /* few, large writes */
        rc_history_header(o->hist);
        o->rows = rc_rows_open(o->hist, sizeof(rc_sample), history_row, NULL);
        o->samples = 1;
    }
    if (opt->write_snapshots) {
        rc_snap_header h;
        memset(&h, 0, sizeof h);
        snprintf(h.scene_name, sizeof h.scene_name, "%.*s", RC_SNAP_NAME_LEN - 1, p->name);
        h.rate_hz = opt->snapshot_hz > 0 ? opt->snapshot_hz : p->snapshot_hz;
        h.dt_s = p->dt_s;
        h.vehicle_height_m = m->height;
        h.cage_diameter_m = m->cage_diameter;
        h.rotor_radius_m = m->R;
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
            return rc_set_error(err, RC_ERR_RUNTIME, "%s", e2);
        o->snap_dt = 1.0 / h.rate_hz;
        o->next_snap_t = 0;
        o->sc = malloc(RC_MAX_CONTACTS * sizeof *o->sc);
        if (!o->sc)
            return rc_set_error(err, RC_ERR_RUNTIME, "%s: out of memory", path);
    }
    return 0;
}

void rc_outputs_abort(rc_outputs *o)
{
    rc_rows_close(o->rows);
    o->rows = NULL;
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

/* A frame the writer cannot take makes rc_snap_writer_close refuse the
 * stream with the reason (snapshot.h), so the run need not stop here. */
static void snap_frame(rc_outputs *o, const rc_snap_frame *f)
{
    (void)rc_snap_writer_frame(o->snap, f);
}

void rc_outputs_start(rc_outputs *o, const rc_model *m, const rc_data *d)
{
    if (o->samples)
        emit_sample(o, m, d);
    if (o->snap) {
        make_frame(o, d, o->fcur, o->sc);
        snap_frame(o, o->fcur);
        o->next_snap_t = o->snap_dt;
    }
}

void rc_outputs_keep_frame(rc_outputs *o)
{
    /* the two swap places (lerp_frame keeps the contacts of the later
     * frame, so the earlier one's are never read); a step that builds no
     * frame leaves the later one stale, and no frame falls due in the step
     * after it (rc_outputs_step) */
    rc_snap_frame *t = o->fprev;
    o->fprev = o->fcur;
    o->fcur = t;
}

void rc_outputs_step(rc_outputs *o, const rc_model *m, const rc_data *d, long step)
{
    if (rc_outputs_sample_due(o, step))
        emit_sample(o, m, d);
    if (rc_outputs_frame_due(o, d->t)) {
        make_frame(o, d, o->fcur, o->sc);
        while (rc_outputs_frame_due(o, d->t)) {
            rc_snap_frame fi = *o->fcur;
            lerp_frame(o->fprev, &fi, o->next_snap_t);
            snap_frame(o, &fi);
            o->next_snap_t += o->snap_dt;
        }
    } else if (rc_outputs_frame_lent(o, step, m->p->dt_s)) {
        /* a step with no frame due has no use for the frame it starts from */
        make_frame(o, d, o->fcur, NULL);
    }
}

void rc_outputs_hold_begin(rc_outputs *o, const rc_data *d)
{
    if (o->snap)
        make_frame(o, d, o->fcur, o->sc);
}

void rc_outputs_hold_step(rc_outputs *o, const rc_model *m, const rc_data *d, long step)
{
    if (rc_outputs_sample_due(o, step))
        emit_sample(o, m, d);
    if (o->snap) {
        while (rc_outputs_frame_due(o, d->t)) {
            rc_snap_frame fi = *o->fcur;
            fi.t_s = o->next_snap_t;
            snap_frame(o, &fi);
            o->next_snap_t += o->snap_dt;
        }
        o->fcur->t_s = d->t;
    }
}

/* summary.json's temporary, written (to be synced and renamed by the set). */
static rc_out *summary_written(const rc_outputs *o, const rc_scene *s, const rc_summary *sum,
                               char *e2, size_t n)
{
    char path[1100];
    snprintf(path, sizeof path, "%s/summary.json", o->dir);
    char *json = rc_summary_json(s, sum);
    rc_out *out = json ? rc_out_open(path, 0, e2, n) : NULL;
    if (!json)
        snprintf(e2, n, "%s: out of memory", path);
    if (out)
        fwrite(json, 1, strlen(json), rc_out_fp(out)); /* its errors: at the sync */
    free(json);
    return out;
}

/* The files as a set (rc_out_commit_set): the snapshot writer's thread
 * writes the stream's end and syncs it while this thread writes
 * summary.json; then history.csv and summary.json are synced, history.csv
 * and snapshots.rcs renamed into place and the folder synced, and only then
 * the marker, summary.json, renamed (and the folder synced again): the set
 * is complete once it carries its name. */
int rc_outputs_commit(rc_outputs *o, const rc_scene *s, const rc_summary *sum, rc_error *err)
{
    if (o->dir[0]) {
        char e2[1200];
        rc_out *group[2], *marker;
        int n = 0;
        rc_snap_writer_finish(o->snap);
        rc_rows_finish(o->rows);
        /* summary.json while the rows' and the stream's threads finish */
        marker = summary_written(o, s, sum, e2, sizeof e2);
        int bad = !marker;
        rc_rows_close(o->rows); /* every row written */
        o->rows = NULL;
        o->hist = NULL;
        if (o->hist_out)
            group[n++] = o->hist_out;
        o->hist_out = NULL;
        if (n)
            rc_out_writeback(group[0]);
        rc_out_writeback(marker);
        if (o->snap) {
            char e3[1200];
            rc_out *snap = rc_snap_writer_take(o->snap, e3, sizeof e3);
            o->snap = NULL;
            if (snap)
                group[n++] = snap;
            else if (!bad) {
                bad = 1;
                memcpy(e2, e3, sizeof e2);
            }
        }
        if (bad) {
            for (int i = 0; i < n; i++)
                rc_out_abort(group[i]);
            rc_out_abort(marker);
            return rc_set_error(err, RC_ERR_RUNTIME, "%s", e2);
        }
        if (rc_out_commit_set(group, n, marker, e2, sizeof e2) != 0)
            return rc_set_error(err, RC_ERR_RUNTIME, "%s", e2);
    }
    free(o->sc);
    o->sc = NULL;
    return RC_OK;
}
