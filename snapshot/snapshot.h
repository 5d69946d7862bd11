/*
 * snapshot.h - the one interface between the engine and its consumers.
 *
 * A snapshot stream is a versioned little-endian binary file that holds
 * everything a renderer or report needs to redraw a hop, sampled at a fixed
 * rate.  The engine writes it; render/ and reports/ read it.  This module
 * depends on nothing but the C library, so that both sides can link it
 * without linking each other.  The byte layout is documented in
 * docs/formats.md ("Snapshot stream"); bump RC_SNAP_VERSION on any change.
 */
#ifndef RC_SNAPSHOT_H
#define RC_SNAPSHOT_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#define RC_SNAP_MAGIC "RCSNAP\r\n" /* 8 bytes; the CR LF catches text-mode mangling */
#define RC_SNAP_VERSION 3u
/* the oldest version the reader reads (2: no RC_SNAP_SAME_CONTACTS) */
#define RC_SNAP_MIN_VERSION 2u
#define RC_SNAP_END_MAGIC "RCSNEND\n" /* trailer: a stream without it is truncated */
#define RC_SNAP_NAME_LEN 64
#define RC_SNAP_MAX_OBSTACLES 64

/* Bounds every header and frame must keep (writer and reader; the reader
 * refuses a stream beyond them with a message naming the field). */
#define RC_SNAP_MIN_RATE_HZ 1.0
#define RC_SNAP_MAX_RATE_HZ 1e5    /* as the scene key sim.snapshot_hz */
#define RC_SNAP_MAX_TIME_S 1e7     /* |t| of any frame */
#define RC_SNAP_MAX_POS_M 1e7      /* |coordinate| of CG, contacts and obstacles */
#define RC_SNAP_MAX_BODY_M 100.0   /* vehicle sizes and body-axis offsets from F */
#define RC_SNAP_MAX_CONTACTS 65536 /* per frame */
#define RC_SNAP_MAX_HOPS 1000000
#define RC_SNAP_MAX_BLOCK_BYTES (64u << 20)

/* Obstacle kinds, as declared by the scene (all inertial frame, z down). */
enum rc_snap_obstacle_kind {
    RC_OBS_PLANE = 1,   /* p[0..2] point on the face, p[3..5] outward unit normal,
                            p[6] half-extent (m) for drawing, 0 = infinite */
    RC_OBS_BOX = 2,     /* p[0..2] centre, p[3..5] half sizes along x, y, z */
    RC_OBS_CYLINDER = 3 /* vertical: p[0..1] axis x, y; p[2] radius; p[3] height;
                            p[4] z of its base (usually 0) */
};

typedef struct rc_snap_obstacle {
    uint32_t kind;
    double p[10];
} rc_snap_obstacle;

/* Stream header: constant for the whole run. Lengths in metres, body points
 * as (SL, BL, WL) from point F along (I_B, J_B, K_B). */
typedef struct rc_snap_header {
    uint32_t version;
    char scene_name[RC_SNAP_NAME_LEN]; /* NUL-terminated */
    double rate_hz;                    /* snapshot rate */
    double dt_s;                       /* integrator step */
    double vehicle_height_m;           /* F to cushion bottom, 0.254 */
    double cage_diameter_m;            /* 0.248 */
    double rotor_radius_m;             /* 0.106 */
    double rotor_hub_F_m[3];           /* hub position from F, body */
    double im_pivot_F_m[3];            /* IM pivot S from F, body */
    double wind_mps[3];                /* inertial wind vector (blowing toward) */
    double gravity_mps2;
    uint32_t n_obstacles; /* <= RC_SNAP_MAX_OBSTACLES; the ground
                                          plane z = 0 is implicit, not listed */
    rc_snap_obstacle obstacles[RC_SNAP_MAX_OBSTACLES];
} rc_snap_header;

enum rc_snap_contact_state { RC_CONTACT_STICK = 0, RC_CONTACT_SLIP = 1, RC_CONTACT_SEPARATING = 2 };

typedef struct rc_snap_contact {
    double point_m[3];    /* inertial position of the contact point (on the face) */
    double normal_N[3];   /* normal force on the body, inertial vector */
    double friction_N[3]; /* friction force on the body, inertial vector */
    uint32_t state;       /* enum rc_snap_contact_state */
    uint32_t face;        /* 0 = ground plane, k = obstacle k-1 */
} rc_snap_contact;

/* Frame flags */
#define RC_SNAP_POWERED 1u  /* motor powered */
#define RC_SNAP_AIRBORNE 2u /* no contact point carries load */
/* In the file only (version 3 on; the writer sets it, the reader clears it):
 * the frame's contacts are the previous frame's, byte for byte, and no
 * records follow it; never on the first frame of a block. */
#define RC_SNAP_SAME_CONTACTS 4u

typedef struct rc_snap_frame {
    double t_s;
    double cg_m[3];            /* inertial CG position (z down) */
    double quat[4];            /* body-to-inertial attitude, (w, x, y, z), unit */
    double cg_F_m[3];          /* CG from F in body axes (moves with the IM) */
    double vel_mps[3];         /* inertial CG velocity */
    double omega_rps[3];       /* body rates p, q, r (rad/s) */
    double rotor_tilt_rad[2];  /* phi_R, theta_R: tip-path plane relative to body */
    double blade_angle_rad[2]; /* upper, lower rotor blade azimuths (counter-rotating) */
    double rotor_speed_rpm;
    double thrust_N;
    double power_W;
    double charge_mAh; /* drawn so far */
    double im_F_m[3];  /* IM position from F, body axes */
    uint32_t flags;    /* RC_SNAP_* */
    uint32_t hop;      /* 0-based hop index in the scene's pulse list */
    uint32_t n_contacts;
    rc_snap_contact *contacts; /* n_contacts entries (reader-owned) */
} rc_snap_frame;

/* ---- writer -------------------------------------------------------------
 * Writes to PATH.part and renames to PATH in rc_snap_writer_close(), so an
 * incomplete stream never carries the final name.  Frames are collected in
 * blocks of about 64 kB, each written with one fwrite and its CRC32; the
 * writer refuses a header beyond the bounds above. A frame it cannot take
 * (out of memory, more than RC_SNAP_MAX_CONTACTS contacts) makes
 * rc_snap_writer_frame return -1 and rc_snap_writer_close refuse the stream
 * with that message (no file): a stream is never written with a frame
 * missing. */
typedef struct rc_snap_writer rc_snap_writer;

rc_snap_writer *rc_snap_writer_open(const char *path, const rc_snap_header *h, char *err,
                                    size_t errlen);
int rc_snap_writer_frame(rc_snap_writer *w, const rc_snap_frame *f);
/* commit != 0: write the trailer and rename into place; 0: delete the part file. */
int rc_snap_writer_close(rc_snap_writer *w, int commit, char *err, size_t errlen);
/* rc_snap_writer_close's commit in two halves, for a caller that commits
 * several files as a set (rc_base.h's rc_out_commit_set):
 * rc_snap_writer_finish hands the last block, the trailer and the start of
 * the write-back (rc_out_writeback) to the writer's thread and returns at
 * once; rc_snap_writer_take waits for them and returns the temporary,
 * still under its temporary name and not yet synced (rc_out_commit_set
 * syncs it, and fails with a write's error), or NULL with err set and the
 * temporary removed when a frame was refused. Take frees W (and finishes
 * it first when it was not). */
typedef struct rc_out rc_out;
void rc_snap_writer_finish(rc_snap_writer *w);
rc_out *rc_snap_writer_take(rc_snap_writer *w, char *err, size_t errlen);

/* ---- reader ------------------------------------------------------------- */
typedef struct rc_snap_reader rc_snap_reader;

/* Validates magic, version, sizes, every block's CRC32, every header and
 * frame field against the bounds above and the trailer (so a truncated or
 * corrupt file is rejected up front); returns NULL and fills err otherwise.
 * Frames read later are checked again (CRC and bounds), so a file changed
 * after opening gives an error, never unchecked values. */
rc_snap_reader *rc_snap_reader_open(const char *path, char *err, size_t errlen);
const rc_snap_header *rc_snap_reader_header(const rc_snap_reader *r);
uint64_t rc_snap_reader_count(const rc_snap_reader *r);
/* Reads frame i (random access via an index built at open) into *f; the
 * contact array stays valid until the next call. Returns 0 or -1 with err. */
int rc_snap_reader_frame(rc_snap_reader *r, uint64_t i, rc_snap_frame *f, char *err, size_t errlen);
void rc_snap_reader_close(rc_snap_reader *r);

/* Interpolated pose at time t (clamped to the stream): lerp of positions and
 * scalars, slerp of the attitude; contacts are those of the nearest earlier
 * frame. */
int rc_snap_reader_sample(rc_snap_reader *r, double t_s, rc_snap_frame *f, char *err,
                          size_t errlen);

/* Helpers shared by both sides. */
/* zlib's crc32 (the stream's checksum), by carry-less multiplication where
 * the CPU has it. */
uint32_t rc_snap_crc32(uint32_t crc, const void *p, size_t n);
/* Replaces every control character of s (a newline or tab from a file name
 * or a YAML scalar echoed in a message) by '?', so that a message stays one
 * line. */
void rc_text_one_line(char *s);
void rc_quat_slerp(const double a[4], const double b[4], double u, double out[4]);
void rc_quat_to_dcm(const double q[4], double T_IB[9]); /* row-major, body->inertial */
void rc_quat_to_euler321(const double q[4], double *phi, double *theta, double *psi);
double rc_dcm_pitch321(const double T_IB[9]); /* the 3-2-1 pitch of a DCM, rad */

#endif
