/*
 * snapshot_fields.h - the field tables of the snapshot stream: the one list
 * from which the writer, the reader (snapshot/snapshot.c) and the field tables
 * of docs/formats.md ("Snapshot stream", checked by test snapshot_docs with
 * tests/engine/snap_doc.c) all come.
 *
 * Each table lists its record's fields in file order as
 *   X(TYPE, member, count, "meaning")   a member of the C struct, or
 *   Z(TYPE, name, count, "meaning")     padding: written as zeros, skipped on reading,
 * with TYPE one of MAGIC (8 bytes), NAME (RC_SNAP_NAME_LEN bytes, NUL-padded),
 * U32 or F64 (little-endian). snapshot.c checks at compile time that each X
 * entry has the size of its struct member, and, where it copies a record
 * whole, that the struct lays the fields out as the file does.
 * Adding, removing or reordering a field changes the format: bump
 * RC_SNAP_VERSION and run `snap_doc --write docs/formats.md`.
 */
#ifndef RC_SNAPSHOT_FIELDS_H
#define RC_SNAPSHOT_FIELDS_H

#include "snapshot.h"

/* The fixed start of the header (a struct of its own: only the version is
 * kept in rc_snap_header; the sizes are the reader's check of the layout). */
typedef struct rc_snap_preamble {
    char magic[8];
    uint32_t version;
    uint32_t header_bytes;
    uint32_t frame_bytes;
    uint32_t contact_bytes;
} rc_snap_preamble;

#define RC_SNAP_PREAMBLE_FIELDS(X, Z)                                                \
    X(MAGIC, magic, 1, "`52 43 53 4E 41 50 0D 0A` (\"RCSNAP\\r\\n\")")               \
    X(U32, version, 1, "format version")                                             \
    X(U32, header_bytes, 1, "header size in bytes, magic included, without the CRC") \
    X(U32, frame_bytes, 1, "frame record size without its contacts")                 \
    X(U32, contact_bytes, 1, "contact record size")

#define RC_SNAP_HEADER_FIELDS(X, Z)                                   \
    X(NAME, scene_name, 1, "scene name, NUL-padded")                  \
    X(F64, rate_hz, 1, "snapshot rate (Hz)")                          \
    X(F64, dt_s, 1, "integrator step (s)")                            \
    X(F64, vehicle_height_m, 1, "F to cushion bottom (m)")            \
    X(F64, cage_diameter_m, 1, "cage diameter (m)")                   \
    X(F64, rotor_radius_m, 1, "rotor radius (m)")                     \
    X(F64, rotor_hub_F_m, 3, "rotor hub from F, body axes (m)")       \
    X(F64, im_pivot_F_m, 3, "IM pivot S from F, body axes (m)")       \
    X(F64, wind_mps, 3, "inertial wind vector, blowing toward (m/s)") \
    X(F64, gravity_mps2, 1, "gravity (m/s^2)")                        \
    X(U32, n_obstacles, 1, "obstacles that follow (the ground plane z = 0 is implicit)")

#define RC_SNAP_OBSTACLE_FIELDS(X, Z)                      \
    X(U32, kind, 1, "1 plane, 2 box, 3 vertical cylinder") \
    Z(U32, reserved, 1, "0")                               \
    X(F64, p, 10, "parameters by kind (`snapshot.h`, inertial frame, m)")

#define RC_SNAP_FRAME_FIELDS(X, Z)                                                                \
    X(F64, t_s, 1, "time (s)")                                                                    \
    X(F64, cg_m, 3, "CG position, inertial (m)")                                                  \
    X(F64, quat, 4, "attitude quaternion body->inertial (w, x, y, z)")                            \
    X(F64, cg_F_m, 3, "CG from F, body axes (m)")                                                 \
    X(F64, vel_mps, 3, "inertial CG velocity (m/s)")                                              \
    X(F64, omega_rps, 3, "body rates p, q, r (rad/s)")                                            \
    X(F64, rotor_tilt_rad, 2, "rotor tilt phi_R, theta_R relative to the body (rad)")             \
    X(F64, blade_angle_rad, 2, "blade azimuth, upper and lower rotor (rad)")                      \
    X(F64, rotor_speed_rpm, 1, "rotor speed (r/min)")                                             \
    X(F64, thrust_N, 1, "thrust (N)")                                                             \
    X(F64, power_W, 1, "power (W)")                                                               \
    X(F64, charge_mAh, 1, "charge drawn so far (mAh)")                                            \
    X(F64, im_F_m, 3, "IM position from F, body axes (m)")                                        \
    X(U32, flags, 1, "1 powered, 2 airborne (no contact loaded), 4 contacts as the last frame's") \
    X(U32, hop, 1, "0-based hop index")                                                           \
    X(U32, n_contacts, 1, "its contacts (records that follow it, unless flag 4)")                 \
    Z(U32, reserved, 1, "0")

#define RC_SNAP_CONTACT_FIELDS(X, Z)                                  \
    X(F64, point_m, 3, "contact point, inertial (m)")                 \
    X(F64, normal_N, 3, "normal force on the body, inertial (N)")     \
    X(F64, friction_N, 3, "friction force on the body, inertial (N)") \
    X(U32, state, 1, "0 stick, 1 slip, 2 separating")                 \
    X(U32, face, 1, "0 ground, k obstacle k-1")

/* The C type and size of one element of each TYPE */
#define RC_SNAP_CTYPE_MAGIC char
#define RC_SNAP_CTYPE_NAME char
#define RC_SNAP_CTYPE_U32 uint32_t
#define RC_SNAP_CTYPE_F64 double
#define RC_SNAP_COUNT_MAGIC(n) (8 * (n))
#define RC_SNAP_COUNT_NAME(n) (RC_SNAP_NAME_LEN * (n))
#define RC_SNAP_COUNT_U32(n) (n)
#define RC_SNAP_COUNT_F64(n) (n)

/* The records as they lie in the file (packed: no padding), from the
 * tables; their sizes are the record sizes of the format. */
#define RC_SNAP_WIRE_MEMBER(T, m, n, doc) RC_SNAP_CTYPE_##T m[RC_SNAP_COUNT_##T(n)];
struct __attribute__((packed)) rc_snap_preamble_wire {
    RC_SNAP_PREAMBLE_FIELDS(RC_SNAP_WIRE_MEMBER, RC_SNAP_WIRE_MEMBER)
};
struct __attribute__((packed)) rc_snap_header_wire {
    RC_SNAP_HEADER_FIELDS(RC_SNAP_WIRE_MEMBER, RC_SNAP_WIRE_MEMBER)
};
struct __attribute__((packed)) rc_snap_obstacle_wire {
    RC_SNAP_OBSTACLE_FIELDS(RC_SNAP_WIRE_MEMBER, RC_SNAP_WIRE_MEMBER)
};
struct __attribute__((packed)) rc_snap_frame_wire {
    RC_SNAP_FRAME_FIELDS(RC_SNAP_WIRE_MEMBER, RC_SNAP_WIRE_MEMBER)
};
struct __attribute__((packed)) rc_snap_contact_wire {
    RC_SNAP_CONTACT_FIELDS(RC_SNAP_WIRE_MEMBER, RC_SNAP_WIRE_MEMBER)
};

/* Header bytes before the obstacles (magic included, CRC excluded) */
#define RC_SNAP_HEADER_FIXED_BYTES \
    (sizeof(struct rc_snap_preamble_wire) + sizeof(struct rc_snap_header_wire))
#define RC_SNAP_OBSTACLE_BYTES sizeof(struct rc_snap_obstacle_wire)
#define RC_SNAP_FRAME_BYTES sizeof(struct rc_snap_frame_wire)
#define RC_SNAP_CONTACT_BYTES sizeof(struct rc_snap_contact_wire)

#endif
