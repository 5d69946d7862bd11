/* rp_ticks.c - "nice number" axis ticks (Heckbert, Graphics Gems I, with
 * matplotlib's step set {1, 2, 2.5, 5}). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "rp_plot_priv.h"

int rp_nice_ticks(double lo, double hi, int max_intervals, double *ticks, int cap, double *step)
{
    if (!isfinite(lo) || !isfinite(hi) || cap < 2 || max_intervals < 1)
        return 0;
    if (hi < lo) {
        double t = lo;
        lo = hi;
        hi = t;
    }
    if (hi - lo < 1e-12 * (fabs(lo) + fabs(hi)) || hi == lo) {
        /* degenerate range: widen around the value */
        double d = fabs(lo) > 0 ? fabs(lo) * 0.1 : 1.0;
        lo -= d;
        hi += d;
    }
    static const double mant[] = {1.0, 2.0, 2.5, 5.0};
    double span = hi - lo;
    int e0 = (int)floor(log10(span / max_intervals)) - 1;
    double best = 0;
    for (int e = e0; e < e0 + 4 && best == 0; e++) {
        for (int m = 0; m < 4; m++) {
            double s = mant[m] * pow(10.0, e);
            double a = floor(lo / s + 1e-9), b = ceil(hi / s - 1e-9);
            if (b - a <= max_intervals && b - a + 1 <= cap) {
                best = s;
                break;
            }
        }
    }
    if (best == 0)
        return 0;
    double a = floor(lo / best + 1e-9), b = ceil(hi / best - 1e-9);
    int n = 0;
    for (double k = a; k <= b + 0.5 && n < cap; k += 1.0) {
        double v = k * best;
        if (fabs(v) < best * 1e-9)
            v = 0.0; /* no "-0" */
        ticks[n++] = v;
    }
    if (step)
        *step = best;
    return n;
}

void rp_tick_label(double v, double step, char *buf, size_t cap)
{
    if (step > 0 && fabs(v) < step * 1e-6)
        v = 0.0;
    double av = fabs(v);
    if (av != 0 && (av >= 1e6 || av < 1e-4 || step < 1e-5)) {
        snprintf(buf, cap, "%.3g", v);
        return;
    }
    int dec = 0;
    if (step > 0) {
        /* decimals that show the step exactly: 0.25 -> 2, 0.5 -> 1, 2.5 -> 1 */
        for (dec = 0; dec < 8; dec++) {
            double s = step * pow(10.0, dec);
            if (fabs(s - floor(s + 0.5)) < 1e-6 * s)
                break;
        }
    }
    if (fabs(v) < 0.5 * pow(10.0, -dec))
        v = 0.0;
    snprintf(buf, cap, "%.*f", dec, v);
    /* U+2212 minus, as matplotlib */
    if (buf[0] == '-' && strlen(buf) + 3 < cap) {
        memmove(buf + 3, buf + 1, strlen(buf));
        buf[0] = (char)0xE2;
        buf[1] = (char)0x88;
        buf[2] = (char)0x92;
    }
}

/* How many intervals fit along len_pt points at per_tick points each (2..8). */
int rpp_max_intervals(double len_pt, double per_tick)
{
    int n = (int)(len_pt / per_tick);
    return n < 2 ? 2 : n > 8 ? 8 : n;
}

/* Ticks inside fixed limits. */
int rpp_ticks_within(double lo, double hi, int maxi, double *t, int cap, double *step)
{
    /* fixed limits cut outer ticks away: allow denser steps until at least
     * three ticks fall inside (1..10 gets 2, 4, 6, 8, 10, not 5, 10) */
    int m = 0;
    for (int tries = maxi; tries <= maxi + 3 && tries <= 9; tries++) {
        double tmp[64];
        int n = rp_nice_ticks(lo, hi, tries, tmp, 64, step);
        double eps = (hi - lo) * 1e-9;
        m = 0;
        for (int i = 0; i < n && m < cap; i++)
            if (tmp[i] >= lo - eps && tmp[i] <= hi + eps)
                t[m++] = tmp[i];
        if (m >= 3)
            break;
    }
    return m;
}
