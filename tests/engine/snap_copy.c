/*
 * snap_copy IN OUT - reads the snapshot stream IN frame by frame and writes
 * it again as OUT: test snapshot_copy_* compares the two byte for byte, once
 * with the default build of the codec (records copied whole on this
 * little-endian host) and once with the portable one (field by field
 * through the tables, as a big-endian host would), so both paths write and
 * read the format alike.
 */
#include <stdio.h>

#include "snapshot.h"

int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: snap_copy IN OUT\n");
        return 2;
    }
    char err[1024];
    rc_snap_reader *r = rc_snap_reader_open(argv[1], err, sizeof err);
    if (!r) {
        fprintf(stderr, "snap_copy: %s\n", err);
        return 1;
    }
    rc_snap_writer *w = rc_snap_writer_open(argv[2], rc_snap_reader_header(r), err, sizeof err);
    if (!w) {
        fprintf(stderr, "snap_copy: %s\n", err);
        rc_snap_reader_close(r);
        return 1;
    }
    int bad = 0;
    for (uint64_t i = 0; i < rc_snap_reader_count(r) && !bad; i++) {
        rc_snap_frame f;
        bad = rc_snap_reader_frame(r, i, &f, err, sizeof err) != 0 ||
              rc_snap_writer_frame(w, &f) != 0;
    }
    if (rc_snap_writer_close(w, !bad, err, sizeof err) != 0 || bad) {
        fprintf(stderr, "snap_copy: %s\n", err);
        bad = 1;
    }
    rc_snap_reader_close(r);
    return bad;
}
