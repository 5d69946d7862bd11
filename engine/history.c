/*
 * history.c - history.csv (docs/formats.md): its header and one row per
 * sample, without a printf per field.
 *
 * Every number is written as printf's "%.9g" would write it (9 significant
 * digits, the same bytes): rc_fmt_g9 takes the decimal exponent from the
 * binary one (no log10), finds the 9 digits with one multiplication by a
 * power of ten and a rounding, writes zeros itself, and hands the rare value
 * whose tenth digit lies too close to a rounding tie to tell (or a value
 * outside the range the fast path covers) to snprintf. About 20x faster than
 * snprintf "%.9g" (bench/engine/bench_outputs: 0.5 against 10-13 ms); test
 * engine_history compares it with snprintf over millions of values.
 */
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "model.h"

#define DEG (180.0 / M_PI)

/* The columns of history.csv, in order: the fields of rc_sample. */
#define F(name, is_int)                          \
    {                                            \
#name, offsetof(rc_sample, name), is_int \
    }
static const struct {
    const char *name;
    size_t offset;
    int is_int; /* an int; else a double written as %.9g */
} cols[] = {F(t_s, 0),
            F(hop, 1),
            F(x_m, 0),
            F(y_m, 0),
            F(z_m, 0),
            F(altitude_m, 0),
            F(phi_deg, 0),
            F(theta_deg, 0),
            F(psi_deg, 0),
            F(u_mps, 0),
            F(v_mps, 0),
            F(w_mps, 0),
            F(vx_mps, 0),
            F(vy_mps, 0),
            F(vz_mps, 0),
            F(p_dps, 0),
            F(q_dps, 0),
            F(r_dps, 0),
            F(rotor_speed_rpm, 0),
            F(thrust_N, 0),
            F(power_W, 0),
            F(current_A, 0),
            F(charge_mAh, 0),
            F(ground_effect, 0),
            F(rotor_phi_deg, 0),
            F(rotor_theta_deg, 0),
            F(im_azimuth_deg, 0),
            F(im_pitch_deg, 0),
            F(im_offset_cm, 0),
            F(im_mass_g, 0),
            F(cg_sl_cm, 0),
            F(cg_wl_cm, 0),
            F(n_contacts, 1),
            F(n_slip, 1),
            F(contact_force_N, 0),
            F(powered, 1)};
#undef F
enum { NCOL = sizeof cols / sizeof cols[0] };

/* 10^k for 0 <= k <= 22, each exact in a double */
static const double pow10_exact[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                       1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                       1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

/* v * 10^-k with at most two roundings (relative error below 3e-16), for
 * -44 <= k <= 22; 0 if out of that range. */
static double scale10(double v, int k)
{
    if (k >= 0)
        return k <= 22 ? v / pow10_exact[k] : 0;
    int n = -k;
    if (n <= 22)
        return v * pow10_exact[n];
    if (n <= 44)
        return v * pow10_exact[22] * pow10_exact[n - 22];
    return 0;
}

/* "00" "01" ... "99" */
static const char digit_pairs[201] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

static char *put_uint(char *p, uint32_t u)
{
    char t[12];
    int n = 0;
    do {
        t[n++] = (char)('0' + u % 10);
        u /= 10;
    } while (u);
    while (n)
        *p++ = t[--n];
    return p;
}

size_t rc_fmt_int(char *buf, int v)
{
    char *p = buf;
    uint32_t u = (uint32_t)v;
    if (v < 0) {
        *p++ = '-';
        u = 0u - u;
    }
    p = put_uint(p, u);
    *p = 0;
    return (size_t)(p - buf);
}

size_t rc_fmt_g9(char *buf, double v)
{
    /* zero, subnormals, infinities, NaN and the far exponents: printf */
    double a = fabs(v);
    if (v == 0) { /* "0" or "-0", as printf */
        char *p = buf;
        if (signbit(v))
            *p++ = '-';
        *p++ = '0';
        *p = 0;
        return (size_t)(p - buf);
    }
    if (!(a >= 1e-30 && a < 1e22))
        return (size_t)snprintf(buf, 32, "%.9g", v);
    /* the decimal exponent from the binary one: floor(e2 log10 2) is
     * floor(log10 a) or one less (a = m 2^e2, 1 <= m < 2); the checks of s
     * below correct it */
    uint64_t bits;
    memcpy(&bits, &a, sizeof bits);
    int e2 = (int)(bits >> 52) - 1023; /* a = m 2^e2, 1 <= m < 2 (a is normal here) */
    int e = (e2 * 78913) >> 18;        /* floor(e2 log10 2), exact for |e2| < 2^11 */
    double s = scale10(a, e - 8);      /* ~ a / 10^(e-8), in [1e8, 1e9) if e is right */
    if (s < 1e8) {
        e--;
        s = scale10(a, e - 8);
    } else if (s >= 1e9) {
        e++;
        s = scale10(a, e - 8);
    }
    /* s carries at most ~3e-7 of error (1e9 times 3e-16). Just below 1e8
     * (the exponent may be one less) the digits are 100000000 either way;
     * but a tenth digit that near a tie could round either way, so there
     * printf decides. */
    if (!(s >= 99999999.0 && s < 1e9))
        return (size_t)snprintf(buf, 32, "%.9g", v);
    uint32_t D = (uint32_t)s; /* floor: s is positive */
    double fr = s - (double)D;
    if (fabs(fr - 0.5) < 1e-5)
        return (size_t)snprintf(buf, 32, "%.9g", v);
    D += fr > 0.5;
    if (D >= 1000000000u) { /* 999999999.6 rounds up to 1.00000000e(e+1) */
        D = 100000000u;
        e++;
    }
    char dig[9];
    dig[0] = (char)('0' + D / 100000000u);
    D %= 100000000u;
    for (int i = 7; i >= 1; i -= 2) { /* two digits at a time */
        memcpy(dig + i, digit_pairs + 2 * (D % 100), 2);
        D /= 100;
    }
    int nd = 9; /* significant digits left once trailing zeros are dropped */
    while (nd > 1 && dig[nd - 1] == '0')
        nd--;
    char *p = buf;
    if (v < 0)
        *p++ = '-';
    if (e >= -4 && e < 9) { /* %g's fixed notation */
        if (e >= 0) {
            for (int i = 0; i <= e; i++)
                *p++ = dig[i];
            if (nd > e + 1) {
                *p++ = '.';
                for (int i = e + 1; i < nd; i++)
                    *p++ = dig[i];
            }
        } else {
            *p++ = '0';
            *p++ = '.';
            for (int i = 0; i < -e - 1; i++)
                *p++ = '0';
            for (int i = 0; i < nd; i++)
                *p++ = dig[i];
        }
    } else { /* d.dddde+XX */
        *p++ = dig[0];
        if (nd > 1) {
            *p++ = '.';
            for (int i = 1; i < nd; i++)
                *p++ = dig[i];
        }
        *p++ = 'e';
        *p++ = e < 0 ? '-' : '+';
        int x = e < 0 ? -e : e;
        if (x < 10)
            *p++ = '0';
        p = put_uint(p, (uint32_t)x);
    }
    *p = 0;
    return (size_t)(p - buf);
}

void rc_history_header(FILE *fp)
{
    for (int i = 0; i < NCOL; i++) {
        if (i)
            fputc(',', fp);
        fputs(cols[i].name, fp);
    }
    fputc('\n', fp);
}

void rc_history_sample(const rc_model *m, const rc_data *d, rc_sample *s)
{
    const double *x = d->x;
    double q[4] = {x[3], x[4], x[5], x[6]}, T[9], phi, th, psi, vi[3];
    rc_quat_to_dcm(q, T);
    rc_quat_to_euler321(q, &phi, &th, &psi);
    rc_mv(T, x + 7, vi);
    const rc_params *p = m->p;
    double tau = d->t - d->t_on;
    if (!(tau > 0))
        tau = 0;
    *s = (rc_sample){
        .t_s = d->t,
        .hop = d->hop,
        .x_m = x[0],
        .y_m = x[1],
        .z_m = x[2],
        .altitude_m = -x[2],
        .phi_deg = phi * DEG,
        .theta_deg = th * DEG,
        .psi_deg = psi * DEG,
        .u_mps = x[7],
        .v_mps = x[8],
        .w_mps = x[9],
        .vx_mps = vi[0],
        .vy_mps = vi[1],
        .vz_mps = vi[2],
        .p_dps = x[10] * DEG,
        .q_dps = x[11] * DEG,
        .r_dps = x[12] * DEG,
        .rotor_speed_rpm = d->omega_rpm,
        .thrust_N = d->f.thrust,
        .power_W = d->f.power,
        .current_A = d->f.current,
        .charge_mAh = x[16],
        .ground_effect = d->f.ge,
        .rotor_phi_deg = d->f.rotor_tilt[0] * DEG,
        .rotor_theta_deg = d->f.rotor_tilt[1] * DEG,
        .im_azimuth_deg = rc_series_eval(&p->im_azimuth_deg, tau),
        .im_pitch_deg = rc_series_eval(&p->im_pitch_deg, tau),
        .im_offset_cm = p->im_offset_cm,
        .im_mass_g = p->im_mass_g * p->mass_scale,
        .cg_sl_cm = d->mass.cg_F[0] * 100,
        .cg_wl_cm = d->mass.cg_F[2] * 100,
        .n_contacts = (int)d->f.n_loaded,
        .n_slip = (int)d->f.n_slip,
        .contact_force_N = sqrt(rc_dot(d->f.Fc_inertial, d->f.Fc_inertial)),
        .powered = d->powered,
    };
}

void rc_history_row(FILE *fp, const rc_sample *s)
{
    const char *b = (const char *)s;
    char row[NCOL * 24 + 2], *w = row;
    for (int i = 0; i < NCOL; i++) {
        if (i)
            *w++ = ',';
        const char *f = b + cols[i].offset;
        if (cols[i].is_int) {
            int v;
            memcpy(&v, f, sizeof v);
            w += rc_fmt_int(w, v);
        } else {
            double v;
            memcpy(&v, f, sizeof v);
            w += rc_fmt_g9(w, v);
        }
    }
    *w++ = '\n';
    fwrite(row, 1, (size_t)(w - row), fp);
}
