/* fuzz_csv.c - the one CSV reader (base/rc_csv.c): history.csv,
 * results.csv and the study tables. */
#include <stdlib.h>

#include "fuzz_util.h"
#include "rc_csv.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    rc_csv t;
    char err[1024];
    if (rc_csv_parse(&t, (const char *)data, size, "fuzz.csv", 0, err, sizeof err) != 0)
        return 0;
    static const char *const want[] = {"t_s", "x_m", "status"};
    (void)rc_csv_require(&t, want, 3, err, sizeof err);
    (void)rc_csv_require_numeric(&t, want, 2, err, sizeof err);
    for (size_t r = 0; r < t.nrows; r++) {
        (void)rc_csv_row_ok(&t, r);
        for (size_t c = 0; c < t.ncols; c++) {
            (void)rc_csv_num(&t, r, (int)c);
            (void)rc_csv_str(&t, r, (int)c);
        }
    }
    double u[16];
    if (t.ncols)
        (void)rc_csv_unique(&t, 0, u, 16);
    rc_csv_free(&t);
    return 0;
}
