/* hull.c - the contact vertices (assets/hull_contact.csv, from assets/hullgen). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "model.h"
#include "rc_csv.h"
#include "yaml_doc.h"

/* The header names the columns (any order, other columns such as `part`
 * ignored); '#' lines are comments (hullgen's provenance). */
int rc_hull_load(rc_model *m, const char *path, rc_error *err)
{
    FILE *fp = rc_input_open(path, "hull vertex", 16L << 20, err);
    if (!fp)
        return -1;
    rc_csv t;
    int rc = rc_csv_read(&t, fp, path, RC_CSV_COMMENTS, err->msg, sizeof err->msg);
    fclose(fp);
    static const char *const cols[3] = {"sl_m", "bl_m", "wl_m"};
    if (!rc && rc_csv_require(&t, cols, 3, err->msg, sizeof err->msg) < 0)
        rc = RC_CSV_BAD;
    m->nv = 0;
    m->hull_radius = 0;
    int c[3] = {rc_csv_col(&t, cols[0]), rc_csv_col(&t, cols[1]), rc_csv_col(&t, cols[2])};
    for (size_t r = 0; !rc && r < t.nrows; r++) {
        double v[3];
        for (int i = 0; i < 3 && !rc; i++) {
            v[i] = rc_csv_num(&t, r, c[i]);
            if (!isfinite(v[i]) || fabs(v[i]) > 10) {
                snprintf(err->msg, sizeof err->msg,
                         "%s:%zu: %s '%.40s'; expected three numbers sl_m,bl_m,wl_m within 10 m",
                         path, t.line[r], cols[i], rc_csv_str(&t, r, c[i]));
                rc = RC_CSV_BAD;
            }
        }
        if (!rc && m->nv >= RC_MAX_VERTICES) {
            snprintf(err->msg, sizeof err->msg,
                     "%s:%zu: more than %d vertices; expected at most %d", path, t.line[r],
                     RC_MAX_VERTICES, RC_MAX_VERTICES);
            rc = RC_CSV_BAD;
        }
        if (!rc)
            memcpy(m->vert_F[m->nv++], v, sizeof v);
    }
    rc_csv_free(&t);
    if (!rc && m->nv < 3) {
        snprintf(err->msg, sizeof err->msg, "%s: %d vertices; expected at least 3", path, m->nv);
        rc = RC_CSV_BAD;
    }
    if (rc) {
        rc_text_one_line(err->msg);
        err->code = rc == RC_CSV_NOREAD ? RC_ERR_RUNTIME : RC_ERR_INPUT;
        return -1;
    }
    return 0;
}
