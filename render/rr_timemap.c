/* rr_timemap.c - the video's time map (see rr_timemap.h). */
#include "rr_timemap.h"
#include "rc_base.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rc_render.h"

/* sim seconds of the ramps into and out of a contact window, and of the
 * ramps to fast-forward */
#define RAMP_SLOW_S 0.20
#define RAMP_FAST_S 0.50
/* real time kept before the motor starts and after rest begins */
#define KEEP_BEFORE_POWER_S 0.5
#define KEEP_REST_S 1.0
/* slip-to-stick counts within this long after a landing */
#define STICK_AFTER_LANDING_S 0.5

void rr_tm_params_default(rr_tm_params *p, int fps, double rate_hz)
{
    memset(p, 0, sizeof *p);
    p->fps = fps;
    p->speed = 1.0;
    p->automatic = 1;
    p->slow = 0.125;
    p->fast = 8.0;
    p->rate_hz = rate_hz;
}

static int grounded(const rr_tm_sample *s)
{
    return !(s->flags & RC_SNAP_AIRBORNE);
}

static void add_event(rr_tm_events *e, int kind, double t)
{
    if (e->n < RR_TM_MAX_EVENTS) {
        e->ev[e->n].kind = kind;
        e->ev[e->n].t = t;
        e->n++;
    }
}

void rr_tm_find_events(const rr_tm_sample *s, size_t n, rr_tm_events *e)
{
    memset(e, 0, sizeof *e);
    e->t_power = e->t_launch = e->t_touchdown = e->t_rest = -1;
    size_t k0 = 0; /* where the hop starts: the first powered snapshot, else 0 */
    for (size_t k = 0; k < n; k++)
        if (s[k].flags & RC_SNAP_POWERED) {
            e->t_power = s[k].t;
            k0 = k;
            break;
        }
    /* landings: ground after an airborne stretch of at least RR_TM_MIN_AIR_S
     * (with a motor: after it first powered; without: not the stretch that
     * starts the stream) */
    size_t air_from = (size_t)-1;
    int n_land = 0;
    for (size_t k = k0; k < n; k++) {
        if (!grounded(&s[k])) {
            if (air_from == (size_t)-1)
                air_from = k;
            if (e->t_launch < 0 && e->t_power >= 0)
                e->t_launch = s[k].t;
            continue;
        }
        if (air_from == (size_t)-1)
            continue;
        int from_start = air_from == 0 && e->t_power < 0;
        double air = s[k].t - s[air_from].t;
        air_from = (size_t)-1;
        if (from_start || air < RR_TM_MIN_AIR_S)
            continue;
        if (n_land == 0)
            e->t_touchdown = s[k].t;
        add_event(e, n_land == 0 ? RR_EV_TOUCHDOWN : RR_EV_BOUNCE, s[k].t);
        n_land++;
        /* slip-to-stick: the first snapshot after this landing whose
         * contacts all stick, after one with some slipping, before the next
         * airborne snapshot */
        for (size_t j = k + 1; j < n && s[j].t <= s[k].t + STICK_AFTER_LANDING_S; j++) {
            if (!grounded(&s[j]))
                break;
            if (s[j].n_contacts > 0 && s[j].n_slip == 0 && s[j - 1].n_slip > 0) {
                add_event(e, RR_EV_STICK, s[j].t);
                break;
            }
        }
    }
}

static double smooth01(double x)
{
    x = x < 0 ? 0 : x > 1 ? 1 : x;
    return x * x * (3 - 2 * x);
}

/* The contact windows: [t - 0.3 L, t + 0.7 L] with L sim seconds, at least
 * 1.1 s of video at the slow factor. */
static double window_len(const rr_timemap *tm)
{
    return fmax(0.15, 1.1 * tm->slow_eff);
}

void rr_timemap_window(const rr_timemap *tm, int k, double *a, double *b)
{
    double L = window_len(tm);
    *a = tm->e.ev[k].t - 0.3 * L;
    *b = tm->e.ev[k].t + 0.7 * L;
}

double rr_timemap_factor(const rr_timemap *tm, double t)
{
    if (!tm->p.automatic)
        return tm->p.speed;
    const rr_tm_events *e = &tm->e;
    double lf = log(tm->p.fast), ls = log(tm->slow_eff);
    double base = 0;
    if (e->t_power >= 0)
        base = lf * smooth01((e->t_power - KEEP_BEFORE_POWER_S - t) / RAMP_FAST_S);
    if (e->t_rest >= 0)
        base = fmax(base, lf * smooth01((t - (e->t_rest + KEEP_REST_S)) / RAMP_FAST_S));
    double m = 0;
    for (int k = 0; k < e->n; k++) {
        if (e->ev[k].kind == RR_EV_REST)
            continue;
        double a, b;
        rr_timemap_window(tm, k, &a, &b);
        double w = t < a   ? 1 - smooth01((a - t) / RAMP_SLOW_S)
                   : t > b ? 1 - smooth01((t - b) / RAMP_SLOW_S)
                           : 1;
        m = fmin(m, w * ls);
    }
    double f = exp(base + m);
    return f < tm->slow_eff ? tm->slow_eff : f;
}

const char *rr_timemap_phase(const rr_timemap *tm, double t, uint32_t flags)
{
    const rr_tm_events *e = &tm->e;
    if (flags & RC_SNAP_POWERED)
        return "powered";
    if (e->t_power < 0 || t < e->t_power)
        return "settling";
    if (flags & RC_SNAP_AIRBORNE)
        return "coasting";
    if (e->t_rest >= 0 && t >= e->t_rest)
        return "rest";
    if (e->t_touchdown >= 0 && t >= e->t_touchdown)
        return "contact";
    return "settling";
}

static int push(double **v, size_t *n, size_t *cap, double t)
{
    if (*n == *cap) {
        size_t c = *cap ? 2 * *cap : 1024;
        double *p = realloc(*v, c * sizeof *p);
        if (!p)
            return -1;
        *v = p;
        *cap = c;
    }
    (*v)[(*n)++] = t;
    return 0;
}

int rr_timemap_build(const rr_tm_sample *s, size_t n, const rr_tm_params *p, rr_timemap *tm)
{
    memset(tm, 0, sizeof *tm);
    if (n == 0 || p->fps < 1)
        return -1;
    tm->p = *p;
    tm->t0 = s[0].t;
    tm->t1 = s[n - 1].t;
    double floor_f = p->rate_hz > 0 ? 1.001 * p->fps / p->rate_hz : 0;
    tm->slow_eff = fmax(p->slow > 0 ? p->slow : 0.125, floor_f);
    rr_tm_find_events(s, n, &tm->e);
    if (p->automatic && tm->e.n > 0) {
        /* rest: after the last landing's window (the later of its own and
         * those of its slip-to-stick events) */
        double end = -1;
        for (int k = 0; k < tm->e.n; k++) {
            double a, b;
            rr_timemap_window(tm, k, &a, &b);
            end = fmax(end, b);
        }
        tm->e.t_rest = end;
        add_event(&tm->e, RR_EV_REST, end);
    }
    double *t = NULL;
    size_t nt = 0, cap = 0;
    if (!p->automatic) {
        uint64_t nf = rc_render_frame_count(tm->t1 - tm->t0, p->fps, p->speed);
        for (uint64_t i = 0; i < nf; i++)
            if (push(&t, &nt, &cap, tm->t0 + (double)i * p->speed / p->fps) != 0)
                goto oom;
    } else {
        /* from the touchdown snapshot backwards, then forwards (midpoint
         * steps of f / fps); each step is at least slow_eff / fps */
        double ta = tm->e.t_touchdown >= 0 ? tm->e.t_touchdown : tm->t0, eps = 1e-9;
        double x = ta;
        for (;;) {
            double h = rr_timemap_factor(tm, x) / p->fps;
            x -= rr_timemap_factor(tm, x - 0.5 * h) / p->fps;
            if (x < tm->t0 - eps)
                break;
            if (push(&t, &nt, &cap, x) != 0)
                goto oom;
        }
        for (size_t i = 0; i < nt / 2; i++) {
            double tmp = t[i];
            t[i] = t[nt - 1 - i];
            t[nt - 1 - i] = tmp;
        }
        for (x = ta; x <= tm->t1 + eps;) {
            if (push(&t, &nt, &cap, x) != 0)
                goto oom;
            double h = rr_timemap_factor(tm, x) / p->fps;
            x += rr_timemap_factor(tm, x + 0.5 * h) / p->fps;
        }
    }
    tm->n = nt;
    tm->t = t;
    tm->factor = malloc((nt ? nt : 1) * sizeof *tm->factor);
    if (!tm->factor)
        goto oom;
    for (size_t i = 0; i < nt; i++)
        tm->factor[i] = rr_timemap_factor(tm, t[i]);
    return 0;
oom:
    free(t);
    tm->t = NULL;
    rr_timemap_free(tm);
    return -1;
}

void rr_timemap_free(rr_timemap *tm)
{
    free(tm->t);
    free(tm->factor);
    tm->t = tm->factor = NULL;
    tm->n = 0;
}

rr_tm_sample *rr_tm_scan(rc_snap_reader *r, size_t *n, char *err, size_t errlen)
{
    uint64_t nf = rc_snap_reader_count(r);
    *n = 0;
    rr_tm_sample *s = malloc((nf ? nf : 1) * sizeof *s);
    if (!s) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    rc_snap_frame f;
    for (uint64_t i = 0; i < nf; i++) {
        if (rc_snap_reader_frame(r, i, &f, err, errlen) != 0) {
            free(s);
            return NULL;
        }
        s[i].t = f.t_s;
        s[i].flags = f.flags;
        s[i].n_contacts = f.n_contacts;
        s[i].n_slip = 0;
        for (uint32_t k = 0; k < f.n_contacts; k++)
            s[i].n_slip += f.contacts[k].state == RC_CONTACT_SLIP;
    }
    *n = (size_t)nf;
    return s;
}

int rr_timemap_write_csv(const rr_timemap *tm, const char *path, char *err, size_t errlen)
{
    rc_out *out = rc_out_open(path, 0, err, errlen);
    if (!out)
        return -1;
    FILE *fp = rc_out_fp(out);
    fprintf(fp, "frame,t_s,playback\n");
    for (size_t i = 0; i < tm->n; i++)
        fprintf(fp, "%zu,%.6f,%.6g\n", i, tm->t[i], tm->factor[i]);
    return rc_out_commit(out, err, errlen); /* every write checked, renamed into place */
}
