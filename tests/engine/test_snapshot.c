/* The snapshot stream: round trip, interpolation, and rejection of bad files. */
#include <unistd.h>
#include <zlib.h>

#include "common.h"
#include "rc_base.h"

/* A header within the stream's bounds: the system-1 vehicle. */
static void unit_header(rc_snap_header *h)
{
    memset(h, 0, sizeof *h);
    strcpy(h->scene_name, "unit");
    h->rate_hz = 100;
    h->dt_s = 1e-3;
    h->vehicle_height_m = 0.254;
    h->cage_diameter_m = 0.248;
    h->rotor_radius_m = 0.106;
    h->gravity_mps2 = 9.81;
    h->n_obstacles = 1;
    h->obstacles[0].kind = RC_OBS_CYLINDER;
    h->obstacles[0].p[2] = 5;
    h->obstacles[0].p[3] = 2;
}

/* N frames of N_CONTACTS contacts each; from frame SAME_FROM on (-1:
 * never) the contacts stay as they are, as a body asleep keeps them. */
static void make_stream_same(const char *path, int n, int n_contacts, int same_from)
{
    rc_snap_header h;
    unit_header(&h);
    char err[256];
    rc_snap_writer *w = rc_snap_writer_open(path, &h, err, sizeof err);
    assert_non_null(w);
    rc_snap_contact c[4];
    memset(c, 0, sizeof c);
    for (int i = 0; i < n; i++) {
        rc_snap_frame f;
        memset(&f, 0, sizeof f);
        f.t_s = i * 0.01;
        f.cg_m[0] = i * 0.1;
        double a = 0.5 * i * 0.1; /* yaw 0.1 rad per frame */
        f.quat[0] = cos(a);
        f.quat[3] = sin(a);
        f.rotor_speed_rpm = 100.0 * i;
        f.n_contacts = (uint32_t)n_contacts;
        for (int k = 0; k < n_contacts; k++) {
            c[k].point_m[0] = k;
            c[k].point_m[1] = same_from >= 0 && i >= same_from ? same_from : i; /* moves */
            c[k].normal_N[2] = -0.3 * k;
            c[k].state = (uint32_t)(k & 1);
        }
        f.contacts = c;
        assert_int_equal(rc_snap_writer_frame(w, &f), 0);
    }
    assert_int_equal(rc_snap_writer_close(w, 1, err, sizeof err), 0);
}

/* contacts that move every frame: every frame carries its own */
static void make_stream(const char *path, int n, int n_contacts)
{
    make_stream_same(path, n, n_contacts, -1);
}

static void test_round_trip_and_sample(void **state)
{
    (void)state;
    const char *path = test_path("snap.rcs");
    make_stream(path, 10, 3);
    char err[256];
    rc_snap_reader *r = rc_snap_reader_open(path, err, sizeof err);
    if (!r)
        fail_msg("%s", err);
    assert_int_equal(rc_snap_reader_count(r), 10);
    assert_string_equal(rc_snap_reader_header(r)->scene_name, "unit");
    assert_int_equal(rc_snap_reader_header(r)->obstacles[0].kind, RC_OBS_CYLINDER);
    rc_snap_frame f;
    assert_int_equal(rc_snap_reader_frame(r, 7, &f, err, sizeof err), 0);
    assert_near(f.cg_m[0], 0.7, 1e-15);
    assert_int_equal(f.n_contacts, 3);
    assert_int_equal(f.contacts[1].state, 1);
    /* halfway between frames 2 and 3: lerp and slerp */
    assert_int_equal(rc_snap_reader_sample(r, 0.025, &f, err, sizeof err), 0);
    assert_near(f.cg_m[0], 0.25, 1e-12);
    assert_near(f.rotor_speed_rpm, 250, 1e-9);
    assert_near(f.quat[0], cos(0.125), 1e-12);
    assert_near(f.quat[3], sin(0.125), 1e-12);
    rc_snap_reader_close(r);
    remove(path);
}

static void expect_reject(const char *path, const char *needle)
{
    char err[512] = "";
    rc_snap_reader *r = rc_snap_reader_open(path, err, sizeof err);
    if (r)
        fail_msg("%s was accepted; expected '%s'", path, needle);
    if (!strstr(err, needle) || !strstr(err, path))
        fail_msg("message '%s' lacks '%s' or the file name", err, needle);
}

static void patch(const char *path, long off, const void *bytes, size_t n)
{
    FILE *fp = fopen(path, "r+b");
    assert_non_null(fp);
    fseek(fp, off, SEEK_SET);
    fwrite(bytes, 1, n, fp);
    fclose(fp);
}

/* The header's CRC made to match its bytes again after a patch. */
static void fix_header_crc(const char *path)
{
    FILE *fp = fopen(path, "rb");
    unsigned char hb[212 + 88];
    assert_int_equal(fread(hb, 1, sizeof hb, fp), sizeof hb);
    fclose(fp);
    uint32_t c = (uint32_t)crc32(0, hb, sizeof hb);
    unsigned char cb[4] = {(unsigned char)c, (unsigned char)(c >> 8), (unsigned char)(c >> 16),
                           (unsigned char)(c >> 24)};
    patch(path, sizeof hb, cb, 4);
}

static void test_rejects_bad_streams(void **state)
{
    (void)state;
    const char *path = test_path("snap_bad.rcs");
    make_stream(path, 5, 2);
    patch(path, 0, "XXSNAP", 6);
    expect_reject(path, "bad magic");

    make_stream(path, 5, 2);
    unsigned char v9[4] = {9, 0, 0, 0};
    patch(path, 8, v9, 4);
    expect_reject(path, "version 9");

    make_stream(path, 5, 2);
    FILE *fp = fopen(path, "rb");
    fseek(fp, 0, SEEK_END);
    long size = ftell(fp);
    fclose(fp);
    assert_int_equal(truncate(path, size - 100), 0); /* cut into the last frame */
    expect_reject(path, "truncated");

    make_stream(path, 5, 2);
    assert_int_equal(truncate(path, 10), 0);
    expect_reject(path, "truncated");

    /* a writer that is not committed leaves no file under the final name */
    rc_snap_header h;
    unit_header(&h);
    char err[256];
    remove(path);
    rc_snap_writer *w = rc_snap_writer_open(path, &h, err, sizeof err);
    assert_non_null(w);
    rc_snap_writer_close(w, 0, err, sizeof err);
    assert_null(fopen(path, "rb"));
    remove(path);
}

static long file_size(const char *path)
{
    FILE *fp = fopen(path, "rb");
    assert_non_null(fp);
    fseek(fp, 0, SEEK_END);
    long n = ftell(fp);
    fclose(fp);
    return n;
}

/* Every single-byte change anywhere in the stream at PATH (the first 400
 * bytes each, then every STEP-th) is caught, never read as data. */
static void flip_each_byte(const char *path, long step)
{
    long n = file_size(path);
    assert_true(n > 3 * 65536); /* several blocks */
    FILE *fp = fopen(path, "rb");
    unsigned char *orig = malloc((size_t)n);
    assert_int_equal(fread(orig, 1, (size_t)n, fp), (size_t)n);
    fclose(fp);
    int tried = 0;
    for (long off = 0; off < n; off += off < 400 ? 1 : step) {
        unsigned char b = (unsigned char)(orig[off] ^ (1u << (off % 8)));
        patch(path, off, &b, 1);
        char err[512] = "";
        rc_snap_reader *r = rc_snap_reader_open(path, err, sizeof err);
        if (r)
            fail_msg("a flipped bit at offset %ld was not detected", off);
        assert_non_null(strstr(err, path));
        patch(path, off, &orig[off], 1);
        tried++;
    }
    assert_true(tried > 500);
    free(orig);
    remove(path);
}

/* (CRC32 per block, on the header and on the trailer) */
static void test_rejects_any_flipped_byte(void **state)
{
    (void)state;
    const char *path = test_path("snap_flip.rcs");
    make_stream(path, 600, 3);
    flip_each_byte(path, 997);
}

/* ... also in a stream whose frames repeat their contacts */
static void test_rejects_any_flipped_byte_same(void **state)
{
    (void)state;
    const char *path = test_path("snap_flip_same.rcs");
    make_stream_same(path, 3000, 3, 1000);
    flip_each_byte(path, 499);
}

/* Contacts that repeat the previous frame's are stored once per block
 * (RC_SNAP_SAME_CONTACTS, version 3): every frame reads back as written, in
 * any order; each block's first frame carries its own; the stream is
 * smaller by the records left out; a version-2 stream (which cannot say
 * it) is still read, and one that says it is refused. */
static void test_same_contacts(void **state)
{
    (void)state;
    const char *path = test_path("snap_same.rcs"), *moving = test_path("snap_moving.rcs");
    enum { N = 900, NC = 3, FROM = 300 };
    make_stream_same(path, N, NC, FROM);
    make_stream(moving, N, NC);
    char err[512];
    rc_snap_reader *r = rc_snap_reader_open(path, err, sizeof err);
    if (!r)
        fail_msg("%s", err);
    static const int order[] = {899, 300, 301, 0, 450, 299, 898, 600, 302};
    for (size_t j = 0; j < sizeof order / sizeof *order; j++) {
        int i = order[j];
        rc_snap_frame f;
        assert_int_equal(rc_snap_reader_frame(r, (uint64_t)i, &f, err, sizeof err), 0);
        assert_int_equal(f.n_contacts, NC);
        assert_int_equal(f.flags & ~(RC_SNAP_POWERED | RC_SNAP_AIRBORNE), 0);
        for (int k = 0; k < NC; k++) {
            assert_true(f.contacts[k].point_m[0] == k);
            assert_true(f.contacts[k].point_m[1] == (i >= FROM ? FROM : i));
            assert_true(f.contacts[k].normal_N[2] == -0.3 * k);
            assert_int_equal(f.contacts[k].state, (uint32_t)(k & 1));
        }
    }
    rc_snap_reader_close(r);
    /* 599 frames repeat, less one per block that begins among them */
    long saved = file_size(moving) - file_size(path);
    assert_true(saved > (N - FROM - 1 - 8) * NC * 80);
    assert_true(saved <= (N - FROM - 1) * NC * 80);
    /* each block's first frame holds its contacts (flags at byte 224 of a frame) */
    FILE *fp = fopen(path, "rb");
    long n = file_size(path);
    unsigned char *b = malloc((size_t)n);
    assert_int_equal(fread(b, 1, (size_t)n, fp), (size_t)n);
    fclose(fp);
    int blocks = 0;
    for (long off = 212 + 88 + 4; off + 12 <= n && !memcmp(b + off, "RCSB", 4); blocks++) {
        uint32_t len = (uint32_t)b[off + 8] | (uint32_t)b[off + 9] << 8 |
                       (uint32_t)b[off + 10] << 16 | (uint32_t)b[off + 11] << 24;
        assert_int_equal(b[off + 12 + 224] & RC_SNAP_SAME_CONTACTS, 0);
        off += 12 + len + 4;
    }
    assert_true(blocks >= 2);
    free(b);
    /* version 2: read when it does not use the flag ... */
    unsigned char v2[4] = {2, 0, 0, 0};
    patch(moving, 8, v2, 4);
    fix_header_crc(moving);
    r = rc_snap_reader_open(moving, err, sizeof err);
    if (!r)
        fail_msg("%s", err);
    rc_snap_reader_close(r);
    /* ... and refused when a frame says it */
    patch(path, 8, v2, 4);
    fix_header_crc(path);
    expect_reject(path, "flags 0x4");
    remove(path);
    remove(moving);
}

/* Frames out of bounds (the writer does not check them) are refused by
 * name; so are headers, by the writer and, with a valid CRC, the reader. */
static void test_rejects_out_of_bounds_fields(void **state)
{
    (void)state;
    const char *path = test_path("snap_bounds.rcs");
    static const struct {
        int field;
        double value;
        const char *needle;
    } cases[] = {
        {0, NAN, "time"},
        {0, 1e300, "time"},
        {1, INFINITY, "CG position"},
        {1, 1e9, "CG position"},
        {2, 2.0, "quaternion"},
        {3, NAN, "rotor speed"},
        {4, 0.5, "expected 0.03 s"}, /* frame 4 not at t0 + 3 / rate */
    };
    rc_snap_header h;
    char err[512];
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        unit_header(&h);
        rc_snap_writer *w = rc_snap_writer_open(path, &h, err, sizeof err);
        assert_non_null(w);
        for (int i = 0; i < 5; i++) {
            rc_snap_frame f;
            memset(&f, 0, sizeof f);
            f.t_s = i * 0.01;
            f.quat[0] = 1;
            if (i == 3) {
                switch (cases[c].field) {
                case 0:
                    f.t_s = cases[c].value;
                    break;
                case 1:
                    f.cg_m[1] = cases[c].value;
                    break;
                case 2:
                    f.quat[2] = cases[c].value;
                    break;
                case 3:
                    f.rotor_speed_rpm = cases[c].value;
                    break;
                default:
                    f.t_s = cases[c].value;
                    break;
                }
            }
            rc_snap_writer_frame(w, &f);
        }
        assert_int_equal(rc_snap_writer_close(w, 1, err, sizeof err), 0);
        expect_reject(path, "frame 4 out of bounds");
        expect_reject(path, cases[c].needle);
    }
    /* the writer refuses headers out of bounds */
    double bad_rates[] = {0, -1, NAN, INFINITY, 1e7};
    for (size_t i = 0; i < sizeof bad_rates / sizeof bad_rates[0]; i++) {
        unit_header(&h);
        h.rate_hz = bad_rates[i];
        assert_null(rc_snap_writer_open(path, &h, err, sizeof err));
        assert_non_null(strstr(err, "rate_hz"));
    }
    unit_header(&h);
    h.vehicle_height_m = 0;
    assert_null(rc_snap_writer_open(path, &h, err, sizeof err));
    assert_non_null(strstr(err, "vehicle_height_m"));
    /* the reader too, when the header's CRC is made to match */
    make_stream(path, 5, 0);
    double inf = INFINITY;
    patch(path, 8 + 16 + RC_SNAP_NAME_LEN, &inf, 8); /* rate_hz (little-endian host) */
    fix_header_crc(path);
    expect_reject(path, "rate_hz inf");
    /* and junk after the trailer */
    make_stream(path, 5, 0);
    FILE *fp = fopen(path, "ab");
    fputs("junk", fp);
    fclose(fp);
    expect_reject(path, "after the snapshot trailer");
    remove(path);
}

/* The stream's CRC (carry-less folding where the CPU has it) is zlib's, on
 * every length and alignment around the fold's 64- and 16-byte steps, with
 * a running value carried from call to call, and on a large buffer. */
static void test_crc_is_zlibs(void **state)
{
    (void)state;
    enum { N = 1 << 20 };
    unsigned char *b = malloc(N + 64);
    assert_non_null(b);
    uint32_t x = 12345;
    for (size_t i = 0; i < N + 64; i++) {
        x = x * 1103515245u + 12345u;
        b[i] = (unsigned char)(x >> 23);
    }
    for (size_t off = 0; off < 16; off++)
        for (size_t len = 0; len <= 300; len++) {
            uint32_t want = (uint32_t)crc32(0, b + off, (uInt)len);
            assert_int_equal(rc_snap_crc32(0, b + off, len), want);
            uint32_t c0 = (uint32_t)crc32(0, b, 7);
            assert_int_equal(rc_snap_crc32(c0, b + off, len),
                             (uint32_t)crc32(c0, b + off, (uInt)len));
        }
    assert_int_equal(rc_snap_crc32(0, b + 3, N), (uint32_t)crc32(0, b + 3, N));
    memset(b, 0xff, 4096);
    assert_int_equal(rc_snap_crc32(0, b, 4096), (uint32_t)crc32(0, b, 4096));
    free(b);
}

/* A frame the writer cannot take refuses the whole stream: -1 for the frame,
 * then a message at close and no file (neither the name nor a temporary). */
static void test_writer_refuses_a_stream_with_a_frame_missing(void **state)
{
    (void)state;
    const char *path = test_path("snap_missing.rcs");
    remove(path);
    rc_snap_header h;
    unit_header(&h);
    char err[512];
    rc_snap_writer *w = rc_snap_writer_open(path, &h, err, sizeof err);
    assert_non_null(w);
    rc_snap_frame f;
    memset(&f, 0, sizeof f);
    f.quat[0] = 1;
    assert_int_equal(rc_snap_writer_frame(w, &f), 0);
    f.t_s = 0.01;
    f.n_contacts = RC_SNAP_MAX_CONTACTS + 1; /* refused before its contacts are read */
    assert_int_equal(rc_snap_writer_frame(w, &f), -1);
    f.t_s = 0.02;
    f.n_contacts = 0;
    assert_int_equal(rc_snap_writer_frame(w, &f), -1); /* and every frame after it */
    assert_int_equal(rc_snap_writer_close(w, 1, err, sizeof err), -1);
    if (!strstr(err, path) || !strstr(err, "frame 2 has 65537 contacts"))
        fail_msg("message '%s' lacks the file or the frame", err);
    assert_int_equal(access(path, F_OK), -1);
    assert_int_equal(rc_out_has_temporary(path), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_round_trip_and_sample),
        cmocka_unit_test(test_rejects_bad_streams),
        cmocka_unit_test(test_rejects_any_flipped_byte),
        cmocka_unit_test(test_same_contacts),
        cmocka_unit_test(test_rejects_any_flipped_byte_same),
        cmocka_unit_test(test_rejects_out_of_bounds_fields),
        cmocka_unit_test(test_crc_is_zlibs),
        cmocka_unit_test(test_writer_refuses_a_stream_with_a_frame_missing),
    };
    return cmocka_run_group_tests_name("snapshot", tests, NULL, NULL);
}
