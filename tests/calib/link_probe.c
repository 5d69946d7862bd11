/* link_probe.c - a program that references every entry point of librc_calib
 * and links nothing else, for test calib_links_no_sweep: what it pulls in
 * is what calibration and validation need. Never run for its output. */
#include <stdio.h>

#include "calib.h"

int main(int argc, char **argv)
{
    if (argc < 99) /* never taken: only the references matter */
        return 0;
    rc_calib_fit_options o = {0};
    rc_calib_params p;
    rc_calib_table t = {0};
    rc_calib_base b;
    rc_error err = {0};
    double c[7];
    o.scene_dir = argv[1];
    rc_calib_base_from_table2(&b);
    rc_calib_compose(&b, 1, 1, 1, c);
    int rc = rc_calib_fit(&o, &p, &err) || rc_calib_write(argv[2], &p, "", &err) ||
             rc_calib_validate(argv[1], NULL, argv[2], &t, &err) ||
             rc_calib_table_write_csv(&t, argv[3], &err) ||
             rc_calib_sensitivity(argv[1], NULL, argv[2], stdout, &err);
    rc_calib_table_print(&t, stdout);
    rc_calib_table_free(&t);
    return rc;
}
