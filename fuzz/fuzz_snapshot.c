/* fuzz_snapshot.c - the snapshot reader (snapshot/snapshot.c): any bytes are
 * refused with a message or give frames that can all be read and sampled,
 * at times inside, outside and not on the stream. In the fuzzing build the
 * block checksums are not enforced, so mutations reach the field checks. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_util.h"
#include "snapshot.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *path = fuzz_write("fuzz.rcs", data, size);
    char err[512] = "";
    rc_snap_reader *r = rc_snap_reader_open(path, err, sizeof err);
    if (!r) {
        if (!err[0])
            abort();
        return 0;
    }
    uint64_t n = rc_snap_reader_count(r);
    rc_snap_frame f, first, last;
    if (rc_snap_reader_frame(r, 0, &first, err, sizeof err) != 0)
        abort();
    double t0 = first.t_s;
    if (rc_snap_reader_frame(r, n - 1, &last, err, sizeof err) != 0)
        abort();
    double t1 = last.t_s;
    for (uint64_t i = 0; i < n && i < 4096; i++)
        if (rc_snap_reader_frame(r, i, &f, err, sizeof err) != 0)
            abort();
    const double ts[] = {t0, t1, 0.5 * (t0 + t1), t0 - 1, t1 + 1, NAN, INFINITY, -INFINITY, 1e300};
    for (size_t k = 0; k < sizeof ts / sizeof ts[0]; k++)
        if (rc_snap_reader_sample(r, ts[k], &f, err, sizeof err) != 0)
            abort();
    rc_snap_reader_close(r);
    return 0;
}
