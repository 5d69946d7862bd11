/* summary.c - figures of merit by name, and summary.json (docs/formats.md). */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model.h"
#include "rc_sb.h"

char *rc_scene_params_json(const rc_scene *s, const char *indent);

#define F(name)                                  \
    {                                            \
#name, offsetof(rc_hop_summary, name), 0 \
    }
#define FI(name)                                 \
    {                                            \
#name, offsetof(rc_hop_summary, name), 1 \
    }
static const rc_summary_field fields[] = {
    F(max_altitude_m),
    F(t_max_altitude_s),
    F(range_m),
    F(cross_range_m),
    F(distance_m),
    F(touchdown_x_m),
    F(touchdown_y_m),
    F(touchdown_t_s),
    F(touchdown_speed_mps),
    F(touchdown_vertical_mps),
    F(touchdown_horizontal_mps),
    F(touchdown_body_u_mps),
    F(launch_pitch_deg),
    F(launch_tilt_deg),
    F(launch_tilt_azimuth_deg),
    F(t_liftoff_s),
    F(flight_time_s),
    F(peak_thrust_N),
    F(t_peak_thrust_s),
    F(peak_power_W),
    F(charge_mAh),
    F(hops_per_battery),
    F(total_range_m),
    F(min_pitch_deg),
    F(max_pitch_deg),
    F(min_pitch_powered_deg),
    F(max_pitch_powered_deg),
    F(min_body_u_mps),
    F(max_body_u_mps),
    F(min_body_u_powered_mps),
    F(max_body_u_powered_mps),
    F(min_heading_speed_mps),
    F(max_heading_speed_mps),
    F(max_horizontal_speed_mps),
    F(max_climb_rate_mps),
    F(max_climb_rate_powered_mps),
    F(climb_rate_at_power_off_mps),
    F(yaw_change_deg),
    FI(landed_upright),
    FI(rested),
    F(touchdown_tilt_deg),
    F(max_landing_tilt_deg),
    F(max_tilt_spinning_deg),
    {"class", offsetof(rc_hop_summary, class_), RC_FIELD_CLASS},
    F(t_on_s),
    F(t_rest_s),
    F(launch_x_m),
    F(launch_y_m),
    F(launch_alt_m),
};

const rc_summary_field *rc_summary_fields(size_t *n)
{
    *n = sizeof fields / sizeof fields[0];
    return fields;
}

/* Length of the valid UTF-8 sequence at p (1-4), or 0 if it is not one
 * (overlong forms, surrogates and code points past U+10FFFF are invalid). */
static int utf8_len(const unsigned char *p)
{
    if (p[0] < 0x80)
        return 1;
    int n = p[0] >= 0xF0 ? 4 : p[0] >= 0xE0 ? 3 : p[0] >= 0xC2 ? 2 : 0;
    if (n == 0 || p[0] > 0xF4)
        return 0;
    unsigned cp = p[0] & (0x3Fu >> (n - 1));
    for (int i = 1; i < n; i++) {
        if ((p[i] & 0xC0) != 0x80)
            return 0;
        cp = cp << 6 | (p[i] & 0x3Fu);
    }
    static const unsigned min_cp[5] = {0, 0, 0x80, 0x800, 0x10000};
    if (cp < min_cp[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF))
        return 0;
    return n;
}

char *rc_json_quote(const char *s)
{
    size_t len = strlen(s);
    char *out = malloc(6 * len + 3), *o = out; /* worst case: every byte as \u00XX */
    if (!out)
        return NULL;
    *o++ = '"';
    for (const unsigned char *p = (const unsigned char *)s; *p;) {
        int n = utf8_len(p);
        if (*p == '"' || *p == '\\') {
            *o++ = '\\';
            *o++ = (char)*p++;
        } else if (*p < 0x20) {
            static const char short_esc[] = "btnvfr"; /* \b \t \n (\v is not JSON) \f \r */
            if (*p >= 8 && *p <= 13 && *p != 11) {
                *o++ = '\\';
                *o++ = short_esc[*p - 8];
            } else {
                o += sprintf(o, "\\u%04x", *p);
            }
            p++;
        } else if (n == 0) {
            memcpy(o, "\xEF\xBF\xBD", 3); /* U+FFFD for a byte that is not UTF-8 */
            o += 3;
            p++;
        } else {
            memcpy(o, p, (size_t)n);
            o += n;
            p += n;
        }
    }
    *o++ = '"';
    *o = '\0';
    return out;
}

/* Appends the strings of a NULL-terminated list. summary.json's text grows in
 * an rc_sb: once an allocation failed rc_summary_json returns NULL (no
 * partial file). */
static void put(rc_sb *j, ...)
{
    va_list ap;
    va_start(ap, j);
    for (const char *t; (t = va_arg(ap, const char *));)
        rc_sb_puts(j, t);
    va_end(ap);
}

/* The figures of one hop as "KEY": VALUE lines; numbers as %.9g writes them
 * (rc_fmt_g9: the same bytes, without a printf per figure). */
static void hop_json(rc_sb *j, const rc_hop_summary *h, const char *ind)
{
    size_t nf = sizeof fields / sizeof fields[0];
    for (size_t i = 0; i < nf; i++) {
        const char *base = (const char *)h + fields[i].offset;
        char v[40];
        int iv;
        memcpy(&iv, base, sizeof iv);
        if (fields[i].is_int == RC_FIELD_CLASS)
            snprintf(v, sizeof v, "\"%s\"", rc_hop_class_name(iv));
        else if (fields[i].is_int)
            rc_fmt_int(v, iv);
        else {
            double d;
            memcpy(&d, base, sizeof d);
            if (isfinite(d))
                rc_fmt_g9(v, d);
            else
                strcpy(v, "null");
        }
        put(j, ind, "\"", fields[i].name, "\": ", v, ",\n", (const char *)NULL);
    }
}

/* "KEY": V, with V a %.9g number or null when not finite */
static void finite_or_null(rc_sb *j, const char *key, double v)
{
    if (isfinite(v))
        rc_sb_printf(j, "  \"%s\": %.9g,\n", key, v);
    else
        rc_sb_printf(j, "  \"%s\": null,\n", key);
}

/* One log line for a number that summary.json writes as null: its key, its
 * value (nan, inf, -inf) and why, when the engine knows it. */
static void null_reason(rc_sb *b, const char *key, const char *where, double v, const char *why)
{
    if (isfinite(v))
        return;
    rc_sb_printf(b, "summary.json: %s%s is not finite (%s%s%s); written as null\n", key, where,
                 isnan(v) ? "nan"
                 : v > 0  ? "inf"
                          : "-inf",
                 why ? ": " : "", why ? why : "");
}

char *rc_summary_nulls(const rc_summary *sum)
{
    rc_sb b = {0};
    size_t nf = sizeof fields / sizeof fields[0];
    for (int i = 0; i < sum->n_hops; i++)
        for (size_t k = 0; k < nf; k++) {
            if (fields[k].is_int)
                continue;
            double d;
            memcpy(&d, (const char *)&sum->hop[i] + fields[k].offset, sizeof d);
            char where[48];
            snprintf(where, sizeof where, i == 0 ? " (top level and hops[0])" : " (hops[%d])", i);
            null_reason(&b, fields[k].name, where, d, NULL);
        }
    null_reason(&b, "sim_time_s", "", sum->sim_time_s, NULL);
    null_reason(&b, "min_obstacle_clearance_m", "", sum->min_obstacle_clearance_m,
                sum->min_obstacle_clearance_m > 0 ? "no obstacle" : NULL);
    return rc_sb_take(&b);
}

char *rc_summary_json(const rc_scene *s, const rc_summary *sum)
{
    rc_sb j = {0};
    char *qname = rc_json_quote(rc_scene_name(s));
    char *qfile = rc_json_quote(rc_scene_path(s) ? rc_scene_path(s) : "");
    char *pj = rc_scene_params_json(s, "  ");
    j.failed = !qname || !qfile || !pj;
    rc_sb_printf(&j, "{\n  \"rotochute_version\": \"%s\",\n  \"engine_version\": %d,\n",
                 RC_VERSION_STRING, RC_ENGINE_VERSION);
    rc_sb_printf(&j, "  \"scene\": %s,\n  \"scene_file\": %s,\n", qname, qfile);
    if (sum->n_hops > 0)
        hop_json(&j, &sum->hop[0], "  ");
    rc_sb_printf(&j, "  \"n_hops\": %d,\n  \"hops\": [\n", sum->n_hops);
    for (int i = 0; i < sum->n_hops; i++) {
        rc_sb_printf(&j, "    {\n");
        hop_json(&j, &sum->hop[i], "      ");
        rc_sb_printf(&j, "      \"hop\": %d\n    }%s\n", i, i + 1 < sum->n_hops ? "," : "");
    }
    rc_sb_printf(&j, "  ],\n");
    finite_or_null(&j, "sim_time_s", sum->sim_time_s);
    rc_sb_printf(&j, "  \"steps\": %ld,\n", sum->steps);
    rc_sb_printf(&j, "  \"max_contacts\": %d,\n", sum->max_contacts);
    finite_or_null(&j, "min_obstacle_clearance_m", sum->min_obstacle_clearance_m);
    rc_sb_printf(&j, "  \"obstacle_contact\": %d,\n", sum->obstacle_contact);
    rc_sb_printf(&j, "  \"parameters\": %s\n}\n", pj);
    free(qname);
    free(qfile);
    free(pj);
    return rc_sb_take(&j);
}
