/* snapshot.c - writer and reader of the snapshot stream (docs/formats.md). */
#include "snapshot.h"
#include "snapshot_fields.h"

#include "rc_base.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <pthread.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#define TRAILER_BYTES (8 + 8 + 4)
#define BLOCK_HEAD_BYTES (4 + 4 + 4)
#define BLOCK_MAGIC "RCSB"
/* The writer closes a block once it holds this much (one write per block);
 * the reader refuses blocks beyond RC_SNAP_MAX_BLOCK_BYTES. */
#define BLOCK_TARGET_BYTES (64u << 10)

static void set_err(char *err, size_t errlen, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static void set_err(char *err, size_t errlen, const char *fmt, ...)
{
    if (!err || errlen == 0)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, errlen, fmt, ap);
    va_end(ap);
    rc_text_one_line(err);
}

void rc_text_one_line(char *s)
{
    for (; *s; s++)
        if ((unsigned char)*s < 0x20 || *s == 0x7f)
            *s = '?';
}

/* ---- the field tables as descriptors (snapshot_fields.h) ---------------- */
enum { T_MAGIC, T_NAME, T_U32, T_F64 };
#define T_OF(T) T_##T
#define SIZE_OF(T, n) (sizeof(RC_SNAP_CTYPE_##T) * RC_SNAP_COUNT_##T(n))
#define NO_MEMBER SIZE_MAX

typedef struct fdesc {
    int type;
    size_t n;   /* elements: f64 or u32 values, or 8- or 64-byte strings */
    size_t off; /* offset in the C struct, NO_MEMBER for padding */
} fdesc;

#define DESC(S) DESC_##S
#define MEMBER_OF(S, T, m, n) {T_OF(T), n, offsetof(S, m)},
#define PAD_OF(T, m, n) {T_OF(T), n, NO_MEMBER},
#define D_PRE(T, m, n, doc) MEMBER_OF(rc_snap_preamble, T, m, n)
#define D_HEAD(T, m, n, doc) MEMBER_OF(rc_snap_header, T, m, n)
#define D_OBS(T, m, n, doc) MEMBER_OF(rc_snap_obstacle, T, m, n)
#define D_FRAME(T, m, n, doc) MEMBER_OF(rc_snap_frame, T, m, n)
#define D_CONT(T, m, n, doc) MEMBER_OF(rc_snap_contact, T, m, n)
#define D_PAD(T, m, n, doc) PAD_OF(T, m, n)
static const fdesc pre_d[] = {RC_SNAP_PREAMBLE_FIELDS(D_PRE, D_PAD)};
static const fdesc head_d[] = {RC_SNAP_HEADER_FIELDS(D_HEAD, D_PAD)};
static const fdesc obs_d[] = {RC_SNAP_OBSTACLE_FIELDS(D_OBS, D_PAD)};
/* (frames and contacts through the tables only where they are not copied whole) */
__attribute__((unused)) static const fdesc frame_d[] = {RC_SNAP_FRAME_FIELDS(D_FRAME, D_PAD)};
__attribute__((unused)) static const fdesc cont_d[] = {RC_SNAP_CONTACT_FIELDS(D_CONT, D_PAD)};
#define NDESC(d) (sizeof d / sizeof d[0])

/* Every table entry has the size of its struct member. */
#define SIZE_CHECK(S, T, m, n)                                                                \
    _Static_assert(sizeof(((S *)0)->m) == SIZE_OF(T, n), #S "." #m ": size differs from the " \
                                                            "table");
#define C_PRE(T, m, n, doc) SIZE_CHECK(rc_snap_preamble, T, m, n)
#define C_HEAD(T, m, n, doc) SIZE_CHECK(rc_snap_header, T, m, n)
#define C_OBS(T, m, n, doc) SIZE_CHECK(rc_snap_obstacle, T, m, n)
#define C_FRAME(T, m, n, doc) SIZE_CHECK(rc_snap_frame, T, m, n)
#define C_CONT(T, m, n, doc) SIZE_CHECK(rc_snap_contact, T, m, n)
#define C_NONE(T, m, n, doc)
RC_SNAP_PREAMBLE_FIELDS(C_PRE, C_NONE)
RC_SNAP_HEADER_FIELDS(C_HEAD, C_NONE)
RC_SNAP_OBSTACLE_FIELDS(C_OBS, C_NONE)
RC_SNAP_FRAME_FIELDS(C_FRAME, C_NONE)
RC_SNAP_CONTACT_FIELDS(C_CONT, C_NONE)

#define HEADER_FIXED_BYTES RC_SNAP_HEADER_FIXED_BYTES
#define OBSTACLE_BYTES RC_SNAP_OBSTACLE_BYTES
#define FRAME_BYTES RC_SNAP_FRAME_BYTES
#define CONTACT_BYTES RC_SNAP_CONTACT_BYTES
#define HEADER_MAX_BYTES (HEADER_FIXED_BYTES + RC_SNAP_MAX_OBSTACLES * OBSTACLE_BYTES + 4)

/* ---- little-endian packing ------------------------------------------- */
static unsigned char *put_u32(unsigned char *p, uint32_t v)
{
    for (int i = 0; i < 4; i++)
        p[i] = (unsigned char)(v >> (8 * i));
    return p + 4;
}
static unsigned char *put_u64(unsigned char *p, uint64_t v)
{
    for (int i = 0; i < 8; i++)
        p[i] = (unsigned char)(v >> (8 * i));
    return p + 8;
}
static uint32_t get_u32(const unsigned char *p)
{
    uint32_t v = 0;
    for (int i = 0; i < 4; i++)
        v |= (uint32_t)p[i] << (8 * i);
    return v;
}
static uint64_t get_u64(const unsigned char *p)
{
    uint64_t v = 0;
    for (int i = 0; i < 8; i++)
        v |= (uint64_t)p[i] << (8 * i);
    return v;
}

/* The record at base (a C struct) into p, field by field as the table d
 * says; returns the end. Portable: any byte order. */
static unsigned char *put_fields(unsigned char *p, const void *base, const fdesc *d, size_t nd)
{
    for (size_t i = 0; i < nd; i++) {
        int pad = d[i].off == NO_MEMBER;
        const unsigned char *s = (const unsigned char *)base + (pad ? 0 : d[i].off);
        for (size_t k = 0; k < d[i].n; k++) {
            if (d[i].type == T_F64) {
                uint64_t v = 0;
                if (!pad)
                    memcpy(&v, s + 8 * k, 8);
                p = put_u64(p, v);
            } else if (d[i].type == T_U32) {
                uint32_t v = 0;
                if (!pad)
                    memcpy(&v, s + 4 * k, 4);
                p = put_u32(p, v);
            } else {
                size_t len = d[i].type == T_MAGIC ? 8 : RC_SNAP_NAME_LEN;
                if (pad)
                    memset(p, 0, len);
                else
                    memcpy(p, s + len * k, len);
                p += len;
            }
        }
    }
    return p;
}

/* The reverse of put_fields: padding is skipped. */
static const unsigned char *get_fields(const unsigned char *p, void *base, const fdesc *d,
                                       size_t nd)
{
    for (size_t i = 0; i < nd; i++) {
        int pad = d[i].off == NO_MEMBER;
        unsigned char *s = (unsigned char *)base + (pad ? 0 : d[i].off);
        for (size_t k = 0; k < d[i].n; k++) {
            if (d[i].type == T_F64) {
                uint64_t v = get_u64(p);
                if (!pad)
                    memcpy(s + 8 * k, &v, 8);
                p += 8;
            } else if (d[i].type == T_U32) {
                uint32_t v = get_u32(p);
                if (!pad)
                    memcpy(s + 4 * k, &v, 4);
                p += 4;
            } else {
                size_t len = d[i].type == T_MAGIC ? 8 : RC_SNAP_NAME_LEN;
                if (!pad)
                    memcpy(s + len * k, p, len);
                p += len;
            }
        }
    }
    return p;
}

/* Frames and contacts, the bulk of a stream, are copied whole where the
 * host is little-endian and the structs lay their fields out as the file
 * does (checked here at compile time: each field at the offset the table
 * gives it); elsewhere they go through put_fields / get_fields. */
#if defined(__FLOAT_WORD_ORDER__)
#define FLOATS_LIKE_INTS (__FLOAT_WORD_ORDER__ == __BYTE_ORDER__)
#else
#define FLOATS_LIKE_INTS 1 /* clang defines no __FLOAT_WORD_ORDER__: the same order */
#endif
#if !defined(RC_SNAP_PORTABLE) && defined(__BYTE_ORDER__) && \
    __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__ && FLOATS_LIKE_INTS
#define COPY_WHOLE 1
#define SAME_OFFSET(S, W, T, m, n)                          \
    _Static_assert(offsetof(S, m) == offsetof(struct W, m), \
                   #S "." #m ": not where the file has it");
#define O_FRAME(T, m, n, doc) SAME_OFFSET(rc_snap_frame, rc_snap_frame_wire, T, m, n)
#define O_CONT(T, m, n, doc) SAME_OFFSET(rc_snap_contact, rc_snap_contact_wire, T, m, n)
RC_SNAP_FRAME_FIELDS(O_FRAME, C_NONE)
RC_SNAP_CONTACT_FIELDS(O_CONT, C_NONE)
/* the frame's fields up to its padding, and the contact record, whole */
#define FRAME_COPY_BYTES offsetof(struct rc_snap_frame_wire, reserved)
_Static_assert(FRAME_COPY_BYTES + 4 == FRAME_BYTES, "the frame ends in 4 bytes of padding");
_Static_assert(sizeof(rc_snap_contact) == CONTACT_BYTES, "rc_snap_contact has holes");
#else
#define COPY_WHOLE 0
#endif

/* The frame's record (without its contacts) at p. */
static void put_frame_record(unsigned char *p, const rc_snap_frame *f)
{
#if COPY_WHOLE
    memcpy(p, f, FRAME_COPY_BYTES);
    memset(p + FRAME_COPY_BYTES, 0, 4);
#else
    put_fields(p, f, frame_d, NDESC(frame_d));
#endif
}

/* The frame's contact records at p unless they equal the n bytes at prev
 * (NULL: none to compare with); returns whether they did (then nothing is
 * written to keep, whatever p holds). */
static int put_contacts_or_same(unsigned char *p, const rc_snap_frame *f, const unsigned char *prev)
{
    size_t n = (size_t)f->n_contacts * CONTACT_BYTES;
#if COPY_WHOLE
    if (prev && memcmp(prev, f->contacts, n) == 0)
        return 1;
    if (n)
        memcpy(p, f->contacts, n);
    return 0;
#else
    unsigned char *q = p;
    for (uint32_t i = 0; i < f->n_contacts; i++)
        q = put_fields(q, &f->contacts[i], cont_d, NDESC(cont_d));
    return prev && memcmp(prev, p, n) == 0;
#endif
}

/* A frame's record into *f (its contacts not yet). */
static void get_frame(const unsigned char *p, rc_snap_frame *f)
{
#if COPY_WHOLE
    memcpy(f, p, FRAME_COPY_BYTES);
#else
    get_fields(p, f, frame_d, NDESC(frame_d));
#endif
}

static void get_contacts(const unsigned char *p, rc_snap_contact *c, uint32_t n)
{
#if COPY_WHOLE
    if (n)
        memcpy(c, p, (size_t)n * CONTACT_BYTES);
#else
    for (uint32_t i = 0; i < n; i++)
        p = get_fields(p, &c[i], cont_d, NDESC(cont_d));
#endif
}

/* A fuzzing build (fuzz/) accepts any checksum, so that mutated inputs reach
 * the field checks behind it instead of all stopping at the CRC. */
#ifdef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
#define CRC_MATCHES(a, b) ((void)(a), (void)(b), 1)
#else
#define CRC_MATCHES(a, b) ((a) == (b))
#endif

/* ---- CRC-32 (zlib's) ----------------------------------------------------
 * Where the CPU has carry-less multiplication (x86-64 PCLMULQDQ), whole
 * 16-byte blocks are folded 64 bytes a step (Gopal et al., "Fast CRC
 * Computation for Generic Polynomials Using PCLMULQDQ", Intel 2009, with
 * the bit-reflected constants of zlib's polynomial); the rest, and every
 * other CPU, goes to zlib's crc32. The same value either way (test
 * engine_snapshot compares them on every length and alignment to 300
 * bytes and on whole streams). About 0.1 instructions a byte against
 * zlib 1.2's 3.9. */
#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define HAVE_FOLD 1

/* st: the running CRC register (inverted); len >= 64, a multiple of 16. */
__attribute__((target("pclmul,sse4.1"))) static uint32_t crc_fold(const unsigned char *buf,
                                                                  size_t len, uint32_t st)
{
    const __m128i k1k2 = _mm_set_epi64x(0x01c6e41596LL, 0x0154442bd4LL);
    const __m128i k3k4 = _mm_set_epi64x(0x00ccaa009eLL, 0x01751997d0LL);
    const __m128i k5k0 = _mm_set_epi64x(0, 0x0163cd6124LL);
    const __m128i poly = _mm_set_epi64x(0x01f7011641LL, 0x01db710641LL);
    __m128i x[4];
    for (int i = 0; i < 4; i++)
        x[i] = _mm_loadu_si128((const __m128i *)(const void *)(buf + 16 * i));
    x[0] = _mm_xor_si128(x[0], _mm_cvtsi32_si128((int)st));
    buf += 64;
    len -= 64;
    for (; len >= 64; buf += 64, len -= 64)
        for (int i = 0; i < 4; i++) {
            __m128i lo = _mm_clmulepi64_si128(x[i], k1k2, 0x00);
            __m128i hi = _mm_clmulepi64_si128(x[i], k1k2, 0x11);
            __m128i y = _mm_loadu_si128((const __m128i *)(const void *)(buf + 16 * i));
            x[i] = _mm_xor_si128(_mm_xor_si128(lo, hi), y);
        }
    /* four lanes into one, then the 16-byte blocks left */
    __m128i a = x[0];
    for (int i = 1; i < 4; i++) {
        __m128i lo = _mm_clmulepi64_si128(a, k3k4, 0x00);
        __m128i hi = _mm_clmulepi64_si128(a, k3k4, 0x11);
        a = _mm_xor_si128(_mm_xor_si128(lo, hi), x[i]);
    }
    for (; len >= 16; buf += 16, len -= 16) {
        __m128i lo = _mm_clmulepi64_si128(a, k3k4, 0x00);
        __m128i hi = _mm_clmulepi64_si128(a, k3k4, 0x11);
        __m128i y = _mm_loadu_si128((const __m128i *)(const void *)buf);
        a = _mm_xor_si128(_mm_xor_si128(lo, hi), y);
    }
    /* 128 bits to 64, then Barrett's reduction to 32 */
    const __m128i mask = _mm_setr_epi32(~0, 0, ~0, 0);
    __m128i b = _mm_clmulepi64_si128(a, k3k4, 0x10);
    a = _mm_xor_si128(_mm_srli_si128(a, 8), b);
    b = _mm_srli_si128(a, 4);
    a = _mm_clmulepi64_si128(_mm_and_si128(a, mask), k5k0, 0x00);
    a = _mm_xor_si128(a, b);
    b = _mm_clmulepi64_si128(_mm_and_si128(a, mask), poly, 0x10);
    b = _mm_clmulepi64_si128(_mm_and_si128(b, mask), poly, 0x00);
    a = _mm_xor_si128(a, b);
    return (uint32_t)_mm_extract_epi32(a, 1);
}

static int cpu_folds(void)
{
    static int has = -1;
    int h = __atomic_load_n(&has, __ATOMIC_RELAXED);
    if (h < 0) {
        __builtin_cpu_init();
        h = __builtin_cpu_supports("pclmul") && __builtin_cpu_supports("sse4.1");
        __atomic_store_n(&has, h, __ATOMIC_RELAXED);
    }
    return h;
}
#else
#define HAVE_FOLD 0
#endif

static uint32_t crc(uint32_t c, const unsigned char *p, size_t n)
{
#if HAVE_FOLD
    if (n >= 64 && cpu_folds()) {
        size_t whole = n & ~(size_t)15;
        c = ~crc_fold(p, whole, ~c);
        p += whole;
        n -= whole;
    }
#endif
    return (uint32_t)crc32((uLong)c, p, (uInt)n);
}

uint32_t rc_snap_crc32(uint32_t c, const void *p, size_t n)
{
    return crc(c, p, n);
}

/* ---- field bounds (writer and reader) ---------------------------------- */
static int finite_within(const double *v, int n, double lim)
{
    for (int i = 0; i < n; i++)
        if (!isfinite(v[i]) || fabs(v[i]) > lim)
            return 0;
    return 1;
}

/* NULL if the header is within bounds, else what is wrong. */
static const char *check_header(const rc_snap_header *h, char *buf, size_t n)
{
#define BAD(...) (snprintf(buf, n, __VA_ARGS__), buf)
    if (!(h->rate_hz >= RC_SNAP_MIN_RATE_HZ && h->rate_hz <= RC_SNAP_MAX_RATE_HZ))
        return BAD("rate_hz %g; expected [%g, %g] Hz", h->rate_hz, RC_SNAP_MIN_RATE_HZ,
                   RC_SNAP_MAX_RATE_HZ);
    if (!(h->dt_s > 0 && h->dt_s <= 1))
        return BAD("dt_s %g; expected (0, 1] s", h->dt_s);
    const double *len[3] = {&h->vehicle_height_m, &h->cage_diameter_m, &h->rotor_radius_m};
    static const char *const len_name[3] = {"vehicle_height_m", "cage_diameter_m",
                                            "rotor_radius_m"};
    for (int i = 0; i < 3; i++)
        if (!(*len[i] > 0 && *len[i] <= RC_SNAP_MAX_BODY_M))
            return BAD("%s %g; expected (0, %g] m", len_name[i], *len[i], RC_SNAP_MAX_BODY_M);
    if (!finite_within(h->rotor_hub_F_m, 3, RC_SNAP_MAX_BODY_M) ||
        !finite_within(h->im_pivot_F_m, 3, RC_SNAP_MAX_BODY_M))
        return BAD("rotor hub or IM pivot beyond %g m of F (or not finite)", RC_SNAP_MAX_BODY_M);
    if (!finite_within(h->wind_mps, 3, 1000))
        return BAD("wind (%g, %g, %g); expected finite components within 1000 m/s", h->wind_mps[0],
                   h->wind_mps[1], h->wind_mps[2]);
    if (!(h->gravity_mps2 >= 0 && h->gravity_mps2 <= 1000))
        return BAD("gravity_mps2 %g; expected [0, 1000]", h->gravity_mps2);
    if (h->n_obstacles > RC_SNAP_MAX_OBSTACLES)
        return BAD("%u obstacles; expected at most %d", h->n_obstacles, RC_SNAP_MAX_OBSTACLES);
    for (uint32_t i = 0; i < h->n_obstacles; i++) {
        const rc_snap_obstacle *o = &h->obstacles[i];
        if (o->kind < RC_OBS_PLANE || o->kind > RC_OBS_CYLINDER)
            return BAD("obstacle %u has kind %u; expected 1 plane, 2 box or 3 cylinder", i + 1,
                       o->kind);
        if (!finite_within(o->p, 10, RC_SNAP_MAX_POS_M))
            return BAD("obstacle %u has a parameter beyond %g m (or not finite)", i + 1,
                       RC_SNAP_MAX_POS_M);
        int ok = o->kind == RC_OBS_PLANE
                     ? fabs(o->p[3] * o->p[3] + o->p[4] * o->p[4] + o->p[5] * o->p[5] - 1) < 1e-6 &&
                           o->p[6] >= 0
                 : o->kind == RC_OBS_BOX ? o->p[3] > 0 && o->p[4] > 0 && o->p[5] > 0
                                         : o->p[2] > 0 && o->p[3] > 0;
        if (!ok)
            return BAD(
                "obstacle %u has a zero or negative size (or a plane normal not of unit length)",
                i + 1);
    }
    return NULL;
}

/* NULL if frame i is within bounds (t0: time of frame 0), else what is wrong. */
static const char *check_frame(const rc_snap_header *h, const rc_snap_frame *f, uint64_t i,
                               double t0, char *buf, size_t n)
{
    if (!(fabs(f->t_s) <= RC_SNAP_MAX_TIME_S))
        return BAD("time %g s; expected a finite time within %g s", f->t_s, RC_SNAP_MAX_TIME_S);
    double want = t0 + (double)i / h->rate_hz;
    if (!(fabs(f->t_s - want) <= 0.25 / h->rate_hz))
        return BAD("time %.9g s; expected %.9g s (frames at %g Hz from %.9g s)", f->t_s, want,
                   h->rate_hz, t0);
    if (!finite_within(f->cg_m, 3, RC_SNAP_MAX_POS_M))
        return BAD("CG position beyond %g m (or not finite)", RC_SNAP_MAX_POS_M);
    double qn = f->quat[0] * f->quat[0] + f->quat[1] * f->quat[1] + f->quat[2] * f->quat[2] +
                f->quat[3] * f->quat[3];
    if (!finite_within(f->quat, 4, 1.001) || !(fabs(qn - 1) < 1e-3))
        return BAD("attitude quaternion of norm^2 %g; expected a unit quaternion", qn);
    if (!finite_within(f->cg_F_m, 3, RC_SNAP_MAX_BODY_M) ||
        !finite_within(f->im_F_m, 3, RC_SNAP_MAX_BODY_M))
        return BAD("CG or IM beyond %g m of F (or not finite)", RC_SNAP_MAX_BODY_M);
    if (!finite_within(f->vel_mps, 3, 1e4) || !finite_within(f->omega_rps, 3, 1e6))
        return BAD("velocity beyond 1e4 m/s or body rate beyond 1e6 rad/s (or not finite)");
    if (!finite_within(f->rotor_tilt_rad, 2, 10) || !finite_within(f->blade_angle_rad, 2, 1e12))
        return BAD("rotor tilt beyond 10 rad or blade angle beyond 1e12 rad (or not finite)");
    if (!(f->rotor_speed_rpm >= 0 && f->rotor_speed_rpm <= 1e6) ||
        !finite_within(&f->thrust_N, 1, 1e6) || !finite_within(&f->power_W, 1, 1e9) ||
        !finite_within(&f->charge_mAh, 1, 1e9))
        return BAD("rotor speed %g r/min, thrust %g N, power %g W or charge %g mAh out of bounds",
                   f->rotor_speed_rpm, f->thrust_N, f->power_W, f->charge_mAh);
    if (f->flags & ~(RC_SNAP_POWERED | RC_SNAP_AIRBORNE))
        return BAD("flags 0x%x; expected only 1 (powered) and 2 (airborne)", f->flags);
    if (f->hop > RC_SNAP_MAX_HOPS)
        return BAD("hop %u; expected at most %d", f->hop, RC_SNAP_MAX_HOPS);
    if (f->n_contacts > RC_SNAP_MAX_CONTACTS)
        return BAD("%u contacts; expected at most %d", f->n_contacts, RC_SNAP_MAX_CONTACTS);
    for (uint32_t k = 0; k < f->n_contacts; k++) {
        const rc_snap_contact *c = &f->contacts[k];
        if (!finite_within(c->point_m, 3, RC_SNAP_MAX_POS_M) ||
            !finite_within(c->normal_N, 3, 1e9) || !finite_within(c->friction_N, 3, 1e9))
            return BAD("contact %u: point beyond %g m or force beyond 1e9 N (or not finite)", k + 1,
                       RC_SNAP_MAX_POS_M);
        if (c->state > RC_CONTACT_SEPARATING || c->face > h->n_obstacles)
            return BAD("contact %u: state %u, face %u; expected state 0..2 and face 0..%u", k + 1,
                       c->state, c->face, h->n_obstacles);
    }
    return NULL;
#undef BAD
}

/* ---- writer ------------------------------------------------------------
 * The simulation fills blocks; a thread of the writer's own takes each full
 * block, computes its CRC and writes it while the simulation goes on.
 * Blocks are written in order by that one thread: the bytes are those of a
 * writer without it (which this one becomes when the thread cannot be
 * started). At most NSLOT blocks (512 kB) are in flight, allocated as needed;
 * a written block's buffer is reused first (the last freed: its pages are
 * in memory already). The stream's file is the old one written over where
 * it can be (RC_OUT_RECYCLE). */
#define NSLOT 8
/* Blocks handed over before the thread is woken: a wake-up costs the
 * simulation's thread microseconds on a virtual machine, so the thread takes
 * them 4 at a time (256 kB), then starts their write-back, so that the
 * commit's fsync finds the stream on its way to the disk. Few slots: each
 * new buffer costs its first touch a page fault per 4 kB (1.2 us here),
 * which at 64 slots cost a system-1 run 0.4 ms (783 faults against 542). */
#define BATCH 4

typedef struct wslot {
    unsigned char *buf; /* BLOCK_HEAD_BYTES, then frames, then room for the CRC */
    size_t len, cap;    /* bytes in buf (head included), allocated */
    uint32_t frames;
    size_t prev_off; /* where the previous frame's contact records are (frames > 0) */
    uint32_t prev_n; /* and how many */
} wslot;

struct rc_snap_writer {
    FILE *fp;
    rc_out *out;
    uint64_t n_frames;
    char why[160];     /* the first failure that is not a write's: the stream is refused */
    wslot slot[NSLOT]; /* the buffers; slot[0 .. n_used) taken so far */
    wslot *open;       /* the block being filled */
    int n_used;
    /* under mu: full blocks waiting for the thread, queue[head .. tail) mod
     * NSLOT, and the written ones' buffers for reuse */
    wslot *queue[NSLOT];
    unsigned head, tail;
    wslot *spare[NSLOT];
    int n_spare;
    int threaded, closing;
    int waiting;   /* the simulation's thread waits for a free buffer */
    int finish;    /* closing with a commit: the trailer, then the write-back */
    int write_err; /* errno of the first failed write (atomic) */
    pthread_t th;
    pthread_mutex_t mu;
    pthread_cond_t cv;
};

static size_t header_bytes(uint32_t n_obs)
{
    return HEADER_FIXED_BYTES + n_obs * OBSTACLE_BYTES;
}

/* Records the first failure; rc_snap_writer_close then refuses the stream. */
static void writer_fail(rc_snap_writer *w, const char *why)
{
    if (!w->why[0])
        snprintf(w->why, sizeof w->why, "%s", why);
}

/* The header (preamble, fields, obstacles, CRC) into buf; returns its size. */
static size_t encode_header(unsigned char *buf, const rc_snap_header *h)
{
    rc_snap_preamble pre = {.version = RC_SNAP_VERSION,
                            .header_bytes = (uint32_t)header_bytes(h->n_obstacles),
                            .frame_bytes = (uint32_t)FRAME_BYTES,
                            .contact_bytes = (uint32_t)CONTACT_BYTES};
    memcpy(pre.magic, RC_SNAP_MAGIC, 8);
    rc_snap_header hh = *h; /* the name NUL-padded, whatever follows its end */
    size_t len = strnlen(h->scene_name, RC_SNAP_NAME_LEN - 1);
    memset(hh.scene_name + len, 0, RC_SNAP_NAME_LEN - len);
    unsigned char *p = put_fields(buf, &pre, pre_d, NDESC(pre_d));
    p = put_fields(p, &hh, head_d, NDESC(head_d));
    for (uint32_t i = 0; i < h->n_obstacles; i++)
        p = put_fields(p, &h->obstacles[i], obs_d, NDESC(obs_d));
    p = put_u32(p, crc(0, buf, (size_t)(p - buf)));
    return (size_t)(p - buf);
}

/* Writes n bytes at the end of the temporary (the writing thread, or the
 * caller once it has stopped); a failure is kept for rc_snap_writer_close. */
static void write_out(rc_snap_writer *w, const void *p, size_t n)
{
    if (__atomic_load_n(&w->write_err, __ATOMIC_ACQUIRE))
        return;
    if (fwrite(p, 1, n, w->fp) != n) {
        int e = errno ? errno : EIO;
        rc_out_fail(w->out, e);
        __atomic_store_n(&w->write_err, e, __ATOMIC_RELEASE);
    }
}

/* A full block: head and CRC, then out in one write. */
static void write_block(rc_snap_writer *w, wslot *b)
{
    memcpy(b->buf, BLOCK_MAGIC, 4);
    put_u32(b->buf + 4, b->frames);
    put_u32(b->buf + 8, (uint32_t)(b->len - BLOCK_HEAD_BYTES));
    put_u32(b->buf + b->len, crc(0, b->buf + 4, b->len - 4));
    write_out(w, b->buf, b->len + 4);
}

/* The end of a committed stream: the trailer, then the temporary's
 * write-back started (on the writing thread, while the caller finishes its
 * other files; the caller's rc_out_sync or rc_out_commit_set syncs it and
 * reports a failed write). Syncing it here instead made two journal
 * commits of what is one when the syncs of a set follow the write-backs
 * of all its files. */
static void write_end(rc_snap_writer *w)
{
    unsigned char t[TRAILER_BYTES];
    memcpy(t, RC_SNAP_END_MAGIC, 8);
    put_u64(t + 8, w->n_frames);
    put_u32(t + 16, crc(0, t, 16));
    write_out(w, t, sizeof t);
    rc_out_writeback(w->out);
}

static void *writing_thread(void *arg)
{
    rc_snap_writer *w = arg;
    pthread_mutex_lock(&w->mu);
    for (;;) {
        while (w->tail - w->head < BATCH && !w->closing)
            pthread_cond_wait(&w->cv, &w->mu);
        if (w->head == w->tail)
            break;
        unsigned last = w->tail;
        while (w->head != last) {
            wslot *b = w->queue[w->head % NSLOT];
            pthread_mutex_unlock(&w->mu);
            write_block(w, b);
            pthread_mutex_lock(&w->mu);
            w->head++;
            w->spare[w->n_spare++] = b;
            if (w->waiting)
                pthread_cond_broadcast(&w->cv);
        }
        pthread_mutex_unlock(&w->mu);
        rc_out_writeback(w->out); /* the batch on its way to the disk */
        pthread_mutex_lock(&w->mu);
    }
    int finish = w->finish;
    pthread_mutex_unlock(&w->mu);
    if (finish)
        write_end(w);
    return NULL;
}

/* Hands the open block over (or writes it, without the thread) and opens
 * the next: a written block's buffer, a new one, or, with NSLOT in flight,
 * the first the thread frees. */
static void flush_block(rc_snap_writer *w)
{
    wslot *b = w->open;
    if (b->frames == 0)
        return;
    if (w->threaded) {
        pthread_mutex_lock(&w->mu);
        w->queue[w->tail++ % NSLOT] = b;
        if (w->tail - w->head == BATCH)
            pthread_cond_broadcast(&w->cv);
        while (w->n_spare == 0 && w->n_used == NSLOT) {
            w->waiting = 1;
            pthread_cond_broadcast(&w->cv);
            pthread_cond_wait(&w->cv, &w->mu);
            w->waiting = 0;
        }
        w->open = w->n_spare ? w->spare[--w->n_spare] : &w->slot[w->n_used++];
        pthread_mutex_unlock(&w->mu);
    } else
        write_block(w, b);
    w->open->len = 0;
    w->open->frames = 0;
}

/* Stops the thread once it has written every block handed over (and,
 * with w->finish, the end). */
static void stop_thread(rc_snap_writer *w)
{
    if (!w->threaded)
        return;
    pthread_mutex_lock(&w->mu);
    w->closing = 1;
    pthread_cond_broadcast(&w->cv);
    pthread_mutex_unlock(&w->mu);
    pthread_join(w->th, NULL);
    pthread_mutex_destroy(&w->mu);
    pthread_cond_destroy(&w->cv);
    w->threaded = 0;
}

static void free_writer(rc_snap_writer *w)
{
    for (int i = 0; i < NSLOT; i++)
        free(w->slot[i].buf);
    free(w);
}

rc_snap_writer *rc_snap_writer_open(const char *path, const rc_snap_header *h, char *err,
                                    size_t errlen)
{
    char why[300];
    if (h->n_obstacles > RC_SNAP_MAX_OBSTACLES) {
        set_err(err, errlen, "%s: %u obstacles, at most %d fit a snapshot stream", path,
                h->n_obstacles, RC_SNAP_MAX_OBSTACLES);
        return NULL;
    }
    if (check_header(h, why, sizeof why)) {
        set_err(err, errlen, "%s: snapshot header out of bounds: %s", path, why);
        return NULL;
    }
    rc_snap_writer *w = calloc(1, sizeof *w);
    if (!w) {
        set_err(err, errlen, "%s: cannot write: %s", path, strerror(ENOMEM));
        return NULL;
    }
    w->open = &w->slot[0];
    w->n_used = 1;
    if (!(w->out = rc_out_open(path, RC_OUT_RECYCLE, err, errlen))) {
        free_writer(w);
        return NULL;
    }
    w->fp = rc_out_fp(w->out);
    /* the writer buffers whole blocks itself: each goes out in one write() */
    setvbuf(w->fp, NULL, _IONBF, 0);
    unsigned char buf[HEADER_MAX_BYTES];
    write_out(w, buf, encode_header(buf, h));
    if (pthread_mutex_init(&w->mu, NULL) == 0) {
        if (pthread_cond_init(&w->cv, NULL) == 0) {
            w->threaded = pthread_create(&w->th, NULL, writing_thread, w) == 0;
            if (!w->threaded)
                pthread_cond_destroy(&w->cv);
        }
        if (!w->threaded)
            pthread_mutex_destroy(&w->mu);
    }
    return w;
}

/* Room for more bytes in the open block. */
static int reserve(rc_snap_writer *w, wslot *b, size_t more)
{
    if (b->len + more <= b->cap)
        return 0;
    /* room for the frame that closes a block, with a few hundred contacts:
     * under malloc's mmap threshold, so the buffer is not mapped anew */
    size_t cap = b->cap ? b->cap : BLOCK_TARGET_BYTES + (32u << 10);
    while (cap < b->len + more)
        cap *= 2;
    unsigned char *nb = realloc(b->buf, cap);
    if (!nb) {
        writer_fail(w, "cannot write: out of memory for a block");
        return -1;
    }
    b->buf = nb;
    b->cap = cap;
    return 0;
}

int rc_snap_writer_frame(rc_snap_writer *w, const rc_snap_frame *f)
{
    if (w->why[0])
        return -1;
    if (f->n_contacts > RC_SNAP_MAX_CONTACTS) {
        char why[160];
        snprintf(why, sizeof why, "frame %llu has %u contacts; at most %d fit a frame",
                 (unsigned long long)w->n_frames + 1, f->n_contacts, RC_SNAP_MAX_CONTACTS);
        writer_fail(w, why);
        return -1;
    }
    wslot *b = w->open;
    size_t cbytes = (size_t)f->n_contacts * CONTACT_BYTES;
    /* head, the frame and the CRC's 4 bytes */
    if (reserve(w, b, (b->len ? 0 : BLOCK_HEAD_BYTES) + FRAME_BYTES + cbytes + 4))
        return -1;
    if (b->len == 0)
        b->len = BLOCK_HEAD_BYTES;
    /* contacts the same as the previous frame's in this block (a body at
     * rest, asleep) are not written again: RC_SNAP_SAME_CONTACTS */
    unsigned char *rec = b->buf + b->len, *cp = rec + FRAME_BYTES;
    const unsigned char *prev = b->frames > 0 && f->n_contacts > 0 && f->n_contacts == b->prev_n
                                    ? b->buf + b->prev_off
                                    : NULL;
    int same = put_contacts_or_same(cp, f, prev);
    if (same || (f->flags & RC_SNAP_SAME_CONTACTS)) {
        rc_snap_frame g = *f;
        g.flags = same ? f->flags | RC_SNAP_SAME_CONTACTS : f->flags & ~RC_SNAP_SAME_CONTACTS;
        put_frame_record(rec, &g);
    } else
        put_frame_record(rec, f);
    if (same)
        cbytes = 0;
    else {
        b->prev_off = (size_t)(cp - b->buf);
        b->prev_n = f->n_contacts;
    }
    b->len += FRAME_BYTES + cbytes;
    b->frames++;
    w->n_frames++;
    if (b->len >= BLOCK_TARGET_BYTES)
        flush_block(w);
    return __atomic_load_n(&w->write_err, __ATOMIC_ACQUIRE) ? -1 : 0;
}

void rc_snap_writer_finish(rc_snap_writer *w)
{
    if (!w || w->finish || w->why[0])
        return;
    flush_block(w);
    if (!w->threaded) {
        w->finish = 1;
        write_end(w);
        return;
    }
    pthread_mutex_lock(&w->mu);
    w->finish = 1;
    w->closing = 1;
    pthread_cond_broadcast(&w->cv);
    pthread_mutex_unlock(&w->mu);
}

rc_out *rc_snap_writer_take(rc_snap_writer *w, char *err, size_t errlen)
{
    if (!w)
        return NULL;
    rc_snap_writer_finish(w);
    stop_thread(w);
    rc_out *out = w->out;
    if (w->why[0]) { /* never a stream that lacks a frame */
        set_err(err, errlen, "%s: %s", rc_out_path(out), w->why);
        rc_out_abort(out);
        out = NULL;
    }
    free_writer(w);
    return out;
}

int rc_snap_writer_close(rc_snap_writer *w, int commit, char *err, size_t errlen)
{
    if (!w)
        return 0;
    if (!commit) {
        stop_thread(w);
        rc_out_abort(w->out);
        free_writer(w);
        return 0;
    }
    rc_out *out = rc_snap_writer_take(w, err, errlen);
    return out ? rc_out_commit(out, err, errlen) : -1;
}

/* ---- reader ------------------------------------------------------------ */
typedef struct blk_slot {
    uint64_t id; /* block index, UINT64_MAX = empty */
    unsigned char *buf;
    size_t cap;
    unsigned long used; /* last use, for the choice of slot */
} blk_slot;

struct rc_snap_reader {
    FILE *fp;
    char *path;
    rc_snap_header h;
    uint64_t n;
    double t0;        /* time of frame 0 */
    uint32_t *fblock; /* block of each frame */
    uint32_t *foff;   /* offset of each frame inside its block's payload */
    uint32_t *coff;   /* ... and of its contact records (an earlier frame's: SAME_CONTACTS) */
    size_t fcap;      /* entries allocated in fblock, foff and coff */
    uint64_t n_blocks;
    size_t bcap;      /* entries allocated in bpos, blen and bfirst */
    long *bpos;       /* file offset of each block (its magic) */
    uint32_t *blen;   /* payload bytes of each block */
    uint64_t *bfirst; /* first frame of each block */
    blk_slot slot[2]; /* the last two blocks read (sample() reads two frames) */
    unsigned long tick;
    rc_snap_contact *contacts;
    uint32_t cap;
    rc_snap_contact *contacts2; /* scratch for sample() */
    uint32_t cap2;
};

static int read_exact(FILE *fp, void *buf, size_t n)
{
    return fread(buf, 1, n, fp) == n ? 0 : -1;
}

#define DECODE_OOM SIZE_MAX

/* Where a frame's contacts are in its block's payload: the previous
 * frame's (RC_SNAP_SAME_CONTACTS) or right after its record. */
#define ANY_COUNT UINT32_MAX
typedef struct contacts_at {
    size_t off; /* of the contact records a repeating frame takes */
    uint32_t n; /* and their count (ANY_COUNT: checked when indexed) */
    int none;   /* none to take: the block's first frame */
    int v3;     /* the stream may say RC_SNAP_SAME_CONTACTS */
} contacts_at;

/* Decodes the frame at pl + off (a payload of len bytes) into *f, its
 * contacts into *buf; at->off and at->n say where the frame before kept
 * its contacts, and become this frame's. Returns the bytes of the frame's
 * record and own contacts, 0 if it does not fit (or says it repeats
 * contacts that are not there), or DECODE_OOM. A v2 stream's flag 4 is
 * left for check_frame to refuse. */
static size_t decode_frame(const unsigned char *pl, size_t len, size_t off, contacts_at *at,
                           rc_snap_frame *f, rc_snap_contact **buf, uint32_t *cap)
{
    if (off > len || len - off < FRAME_BYTES)
        return 0;
    get_frame(pl + off, f);
    size_t own = (size_t)f->n_contacts * CONTACT_BYTES, coff = off + FRAME_BYTES;
    if (f->n_contacts > RC_SNAP_MAX_CONTACTS)
        return 0;
    if (at->v3 && (f->flags & RC_SNAP_SAME_CONTACTS)) {
        if (at->none || f->n_contacts == 0 || (at->n != ANY_COUNT && f->n_contacts != at->n) ||
            at->off > off || (size_t)f->n_contacts * CONTACT_BYTES > off - at->off)
            return 0;
        f->flags &= ~RC_SNAP_SAME_CONTACTS;
        coff = at->off;
        own = 0;
    } else if (own > len - off - FRAME_BYTES)
        return 0;
    if (f->n_contacts > *cap) {
        rc_snap_contact *nb = realloc(*buf, f->n_contacts * sizeof **buf);
        if (!nb)
            return DECODE_OOM;
        *buf = nb;
        *cap = f->n_contacts;
    }
    f->contacts = *buf;
    get_contacts(pl + coff, f->contacts, f->n_contacts);
    at->off = coff;
    at->n = f->n_contacts;
    at->none = 0;
    return FRAME_BYTES + own;
}

/* Reads block b (at file offset pos, payload len) into a slot and checks its
 * head and CRC; returns its payload or NULL with err. */
static const unsigned char *load_block(rc_snap_reader *r, uint64_t b, long pos, uint32_t len,
                                       uint32_t nframes, char *err, size_t errlen)
{
    blk_slot *s = NULL;
    for (int k = 0; k < 2; k++)
        if (r->slot[k].id == b && r->slot[k].buf)
            s = &r->slot[k];
    if (s) {
        s->used = ++r->tick;
        return s->buf + BLOCK_HEAD_BYTES;
    }
    s = r->slot[0].used <= r->slot[1].used ? &r->slot[0] : &r->slot[1];
    size_t total = BLOCK_HEAD_BYTES + (size_t)len + 4;
    if (total > s->cap) {
        unsigned char *nb = realloc(s->buf, total);
        if (!nb) {
            set_err(err, errlen, "%s: out of memory for a block of %u bytes", r->path, len);
            return NULL;
        }
        s->buf = nb;
        s->cap = total;
    }
    s->id = UINT64_MAX;
    if (fseek(r->fp, pos, SEEK_SET) != 0 || read_exact(r->fp, s->buf, total) != 0) {
        set_err(err, errlen, "%s: truncated snapshot stream in block %llu", r->path,
                (unsigned long long)b + 1);
        return NULL;
    }
    uint32_t got = crc(0, s->buf + 4, total - 8), want = get_u32(s->buf + total - 4);
    if (memcmp(s->buf, BLOCK_MAGIC, 4) || get_u32(s->buf + 4) != nframes ||
        get_u32(s->buf + 8) != len || !CRC_MATCHES(got, want)) {
        set_err(err, errlen,
                "%s: block %llu (file offset %ld) is corrupt: checksum %08x, expected %08x",
                r->path, (unsigned long long)b + 1, pos, got, want);
        return NULL;
    }
    s->id = b;
    s->used = ++r->tick;
    return s->buf + BLOCK_HEAD_BYTES;
}

static int grow(void **p, size_t n, size_t size)
{
    void *q = realloc(*p, n * size);
    if (!q)
        return -1;
    *p = q;
    return 0;
}

/* The file at path, if it is a regular file: NULL with err otherwise. */
static FILE *open_regular(const char *path, char *err, size_t errlen)
{
    FILE *fp = fopen(path, "rb");
    if (!fp) {
        set_err(err, errlen, "%s: cannot open snapshot stream: %s", path, strerror(errno));
        return NULL;
    }
    struct stat st;
    int ok = fstat(fileno(fp), &st) == 0;
    if (!ok || !S_ISREG(st.st_mode)) {
        set_err(err, errlen, "%s: cannot open snapshot stream: %s", path,
                !ok                   ? strerror(errno)
                : S_ISDIR(st.st_mode) ? "a folder"
                                      : "not a regular file");
        fclose(fp);
        return NULL;
    }
    return fp;
}

/* The header: magic, version, sizes, fields, obstacles, CRC and bounds. */
static int read_header(rc_snap_reader *r, char *err, size_t errlen)
{
    const char *path = r->path;
    unsigned char buf[HEADER_MAX_BYTES];
    rc_snap_preamble pre;
    if (read_exact(r->fp, buf, sizeof(struct rc_snap_preamble_wire)) != 0) {
        set_err(err, errlen, "%s: truncated snapshot stream: shorter than its header", path);
        return -1;
    }
    const unsigned char *p = get_fields(buf, &pre, pre_d, NDESC(pre_d));
    if (memcmp(pre.magic, RC_SNAP_MAGIC, 8) != 0) {
        set_err(err, errlen, "%s: not a rotochute snapshot stream (bad magic number)", path);
        return -1;
    }
    if (pre.version < RC_SNAP_MIN_VERSION || pre.version > RC_SNAP_VERSION) {
        set_err(err, errlen,
                "%s: snapshot stream version %u, this build reads versions %u to %u; run the "
                "scene again",
                path, pre.version, RC_SNAP_MIN_VERSION, RC_SNAP_VERSION);
        return -1;
    }
    uint32_t hbytes = pre.header_bytes;
    if (pre.frame_bytes != FRAME_BYTES || pre.contact_bytes != CONTACT_BYTES ||
        hbytes < HEADER_FIXED_BYTES || hbytes > sizeof buf - 4 ||
        (hbytes - HEADER_FIXED_BYTES) % OBSTACLE_BYTES != 0) {
        set_err(err, errlen,
                "%s: snapshot stream sizes (header %u, frame %u, contact %u) do not match "
                "version %u (frame %d, contact %d)",
                path, hbytes, pre.frame_bytes, pre.contact_bytes, pre.version, (int)FRAME_BYTES,
                (int)CONTACT_BYTES);
        return -1;
    }
    size_t have = sizeof(struct rc_snap_preamble_wire);
    if (read_exact(r->fp, buf + have, hbytes - have + 4) != 0) {
        set_err(err, errlen, "%s: truncated snapshot stream: header cut short", path);
        return -1;
    }
    uint32_t hcrc = get_u32(buf + hbytes), hwant = crc(0, buf, hbytes);
    if (!CRC_MATCHES(hcrc, hwant)) {
        set_err(err, errlen, "%s: snapshot header is corrupt: checksum %08x, expected %08x", path,
                hwant, hcrc);
        return -1;
    }
    p = get_fields(p, &r->h, head_d, NDESC(head_d));
    r->h.version = pre.version;
    r->h.scene_name[RC_SNAP_NAME_LEN - 1] = 0;
    uint32_t room = (uint32_t)((hbytes - HEADER_FIXED_BYTES) / OBSTACLE_BYTES);
    if (r->h.n_obstacles != room) {
        set_err(err, errlen, "%s: snapshot header lists %u obstacles but has room for %u", path,
                r->h.n_obstacles, room);
        return -1;
    }
    for (uint32_t i = 0; i < r->h.n_obstacles; i++)
        p = get_fields(p, &r->h.obstacles[i], obs_d, NDESC(obs_d));
    char why[300];
    if (check_header(&r->h, why, sizeof why)) {
        set_err(err, errlen, "%s: snapshot header out of bounds: %s", path, why);
        return -1;
    }
    return 0;
}

/* The trailer at file offset pos (its first 4 bytes in tag, read): the
 * frame count and its CRC, and nothing after it. */
static int read_trailer(rc_snap_reader *r, long pos, const unsigned char *tag, char *err,
                        size_t errlen)
{
    unsigned char t[TRAILER_BYTES];
    memcpy(t, tag, 4);
    if (read_exact(r->fp, t + 4, TRAILER_BYTES - 4) != 0) {
        set_err(err, errlen, "%s: truncated snapshot stream: trailer cut short", r->path);
        return -1;
    }
    uint64_t n_claimed = get_u64(t + 8);
    if (memcmp(t, RC_SNAP_END_MAGIC, 8) || !CRC_MATCHES(get_u32(t + 16), crc(0, t, 16))) {
        set_err(err, errlen, "%s: snapshot trailer is corrupt (file offset %ld)", r->path, pos);
        return -1;
    }
    if (n_claimed != r->n) {
        set_err(err, errlen, "%s: snapshot trailer claims %llu frames, stream holds %llu", r->path,
                (unsigned long long)n_claimed, (unsigned long long)r->n);
        return -1;
    }
    if (fgetc(r->fp) != EOF) {
        set_err(err, errlen,
                "%s: bytes after the snapshot trailer (file offset %ld); "
                "expected the end of the file",
                r->path, pos + TRAILER_BYTES);
        return -1;
    }
    return 0;
}

static int reader_oom(rc_snap_reader *r, char *err, size_t errlen)
{
    set_err(err, errlen, "%s: out of memory for the frame index", r->path);
    return -1;
}

/* The block at file offset pos (its 12-byte head in tag, read): its CRC,
 * then every frame against its bounds, into the index. */
static int index_block(rc_snap_reader *r, long pos, const unsigned char *tag, char *err,
                       size_t errlen)
{
    const char *path = r->path;
    uint32_t nf = get_u32(tag + 4), len = get_u32(tag + 8);
    if (nf == 0 || len > RC_SNAP_MAX_BLOCK_BYTES || len / FRAME_BYTES < nf ||
        r->n_blocks >= UINT32_MAX) {
        set_err(err, errlen,
                "%s: block %llu (file offset %ld) claims %u frames in %u bytes; "
                "expected 1 to bytes/%d frames and at most %d bytes",
                path, (unsigned long long)r->n_blocks + 1, pos, nf, len, (int)FRAME_BYTES,
                RC_SNAP_MAX_BLOCK_BYTES);
        return -1;
    }
    const unsigned char *pl = load_block(r, r->n_blocks, pos, len, nf, err, errlen);
    if (!pl)
        return -1;
    size_t b = (size_t)r->n_blocks;
    if (b == r->bcap) {
        size_t c = r->bcap ? 2 * r->bcap : 64;
        if (grow((void **)&r->bpos, c, sizeof *r->bpos) ||
            grow((void **)&r->blen, c, sizeof *r->blen) ||
            grow((void **)&r->bfirst, c, sizeof *r->bfirst))
            return reader_oom(r, err, errlen);
        r->bcap = c;
    }
    r->bpos[b] = pos;
    r->blen[b] = len;
    r->bfirst[b] = r->n;
    size_t off = 0;
    char why[300];
    contacts_at at = {0, 0, 1, r->h.version >= 3};
    for (uint32_t k = 0; k < nf; k++) {
        rc_snap_frame f;
        size_t used = decode_frame(pl, len, off, &at, &f, &r->contacts, &r->cap);
        if (used == DECODE_OOM)
            return reader_oom(r, err, errlen);
        if (!used) {
            set_err(err, errlen, "%s: frame %llu does not fit its block (%u bytes)", path,
                    (unsigned long long)r->n + 1, len);
            return -1;
        }
        if (r->n == 0)
            r->t0 = f.t_s;
        if (check_frame(&r->h, &f, r->n, r->t0, why, sizeof why)) {
            set_err(err, errlen, "%s: frame %llu out of bounds: %s", path,
                    (unsigned long long)r->n + 1, why);
            return -1;
        }
        if (r->n == r->fcap) {
            size_t c = r->fcap ? 2 * r->fcap : 1024;
            if (grow((void **)&r->fblock, c, sizeof *r->fblock) ||
                grow((void **)&r->foff, c, sizeof *r->foff) ||
                grow((void **)&r->coff, c, sizeof *r->coff))
                return reader_oom(r, err, errlen);
            r->fcap = c;
        }
        r->fblock[r->n] = (uint32_t)b;
        r->foff[r->n] = (uint32_t)off;
        r->coff[r->n] = (uint32_t)at.off;
        r->n++;
        off += used;
    }
    if (off != len) {
        set_err(err, errlen, "%s: block %llu holds %zu bytes after its %u frames", path,
                (unsigned long long)b + 1, (size_t)len - off, nf);
        return -1;
    }
    r->n_blocks++;
    return 0;
}

rc_snap_reader *rc_snap_reader_open(const char *path, char *err, size_t errlen)
{
    FILE *fp = open_regular(path, err, errlen);
    if (!fp)
        return NULL;
    rc_snap_reader *r = calloc(1, sizeof *r);
    char *name = strdup(path);
    if (!r || !name) {
        set_err(err, errlen, "%s: cannot read snapshot stream: %s", path, strerror(ENOMEM));
        fclose(fp);
        free(r);
        free(name);
        return NULL;
    }
    r->fp = fp;
    r->path = name;
    r->slot[0].id = r->slot[1].id = UINT64_MAX;
    if (read_header(r, err, errlen) != 0)
        goto fail;
    /* Every block: head, CRC, then every frame against its bounds; then the trailer. */
    for (;;) {
        long pos = ftell(fp);
        unsigned char tag[BLOCK_HEAD_BYTES];
        if (read_exact(fp, tag, 4) != 0) {
            set_err(err, errlen,
                    "%s: truncated snapshot stream: %llu complete frames and no end trailer "
                    "(was the run killed?)",
                    path, (unsigned long long)r->n);
            goto fail;
        }
        if (!memcmp(tag, RC_SNAP_END_MAGIC, 4)) {
            if (read_trailer(r, pos, tag, err, errlen) != 0)
                goto fail;
            break;
        }
        if (memcmp(tag, BLOCK_MAGIC, 4) || read_exact(fp, tag + 4, 8) != 0) {
            set_err(err, errlen,
                    "%s: corrupt or truncated snapshot stream at file offset %ld "
                    "(after %llu frames): expected a block or the end trailer",
                    path, pos, (unsigned long long)r->n);
            goto fail;
        }
        if (index_block(r, pos, tag, err, errlen) != 0)
            goto fail;
    }
    if (r->n == 0) {
        set_err(err, errlen, "%s: snapshot stream holds no frames", path);
        goto fail;
    }
    return r;
fail:
    rc_snap_reader_close(r);
    return NULL;
}

const rc_snap_header *rc_snap_reader_header(const rc_snap_reader *r)
{
    return &r->h;
}
uint64_t rc_snap_reader_count(const rc_snap_reader *r)
{
    return r->n;
}

static int read_frame(rc_snap_reader *r, uint64_t i, rc_snap_frame *f, rc_snap_contact **buf,
                      uint32_t *cap, char *err, size_t errlen)
{
    if (i >= r->n) {
        set_err(err, errlen, "%s: frame %llu out of range (%llu frames)", r->path,
                (unsigned long long)i, (unsigned long long)r->n);
        return -1;
    }
    uint32_t b = r->fblock[i];
    uint64_t end = b + 1 < r->n_blocks ? r->bfirst[b + 1] : r->n;
    uint32_t nf = (uint32_t)(end - r->bfirst[b]);
    const unsigned char *pl = load_block(r, b, r->bpos[b], r->blen[b], nf, err, errlen);
    if (!pl)
        return -1;
    char why[300];
    /* the contacts where indexing found them: a frame's own, or for one
     * that repeats them an earlier frame's (their count checked then) */
    int repeats = r->coff[i] != r->foff[i] + FRAME_BYTES;
    contacts_at at = {r->coff[i], ANY_COUNT, !repeats, r->h.version >= 3};
    size_t used = decode_frame(pl, r->blen[b], r->foff[i], &at, f, buf, cap);
    if (used == DECODE_OOM) {
        set_err(err, errlen, "%s: out of memory for the contacts of frame %llu", r->path,
                (unsigned long long)i + 1);
        return -1;
    }
    if (!used || check_frame(&r->h, f, i, r->t0, why, sizeof why)) {
        set_err(err, errlen, "%s: frame %llu changed since the stream was opened", r->path,
                (unsigned long long)i + 1);
        return -1;
    }
    return 0;
}

int rc_snap_reader_frame(rc_snap_reader *r, uint64_t i, rc_snap_frame *f, char *err, size_t errlen)
{
    return read_frame(r, i, f, &r->contacts, &r->cap, err, errlen);
}

static double lerp(double a, double b, double u)
{
    return a + (b - a) * u;
}

int rc_snap_reader_sample(rc_snap_reader *r, double t, rc_snap_frame *f, char *err, size_t errlen)
{
    /* Frames are at a fixed rate from the first frame's time. */
    rc_snap_frame a;
    if (read_frame(r, 0, &a, &r->contacts, &r->cap, err, errlen) != 0)
        return -1;
    double t0 = a.t_s;
    double x = (t - t0) * r->h.rate_hz;
    if (!(x > 0) || r->n == 1) /* before the stream, or t not a number */
        return read_frame(r, 0, f, &r->contacts, &r->cap, err, errlen);
    if (x >= (double)(r->n - 1)) /* compared as a double: no cast of a huge x */
        return read_frame(r, r->n - 1, f, &r->contacts, &r->cap, err, errlen);
    uint64_t i = (uint64_t)floor(x);
    rc_snap_frame b;
    if (read_frame(r, i + 1, &b, &r->contacts2, &r->cap2, err, errlen) != 0 ||
        read_frame(r, i, f, &r->contacts, &r->cap, err, errlen) != 0)
        return -1;
    double u = (t - f->t_s) / (b.t_s - f->t_s);
    if (!(u >= 0))
        u = 0;
    if (u > 1)
        u = 1;
    f->t_s = t;
    for (int k = 0; k < 3; k++) {
        f->cg_m[k] = lerp(f->cg_m[k], b.cg_m[k], u);
        f->cg_F_m[k] = lerp(f->cg_F_m[k], b.cg_F_m[k], u);
        f->vel_mps[k] = lerp(f->vel_mps[k], b.vel_mps[k], u);
        f->omega_rps[k] = lerp(f->omega_rps[k], b.omega_rps[k], u);
        f->im_F_m[k] = lerp(f->im_F_m[k], b.im_F_m[k], u);
    }
    double q[4];
    rc_quat_slerp(f->quat, b.quat, u, q);
    memcpy(f->quat, q, sizeof q);
    for (int k = 0; k < 2; k++) {
        f->rotor_tilt_rad[k] = lerp(f->rotor_tilt_rad[k], b.rotor_tilt_rad[k], u);
        /* blade angles wrap: interpolate along the shorter arc */
        double d = remainder(b.blade_angle_rad[k] - f->blade_angle_rad[k], 2 * M_PI);
        f->blade_angle_rad[k] = f->blade_angle_rad[k] + d * u;
    }
    f->rotor_speed_rpm = lerp(f->rotor_speed_rpm, b.rotor_speed_rpm, u);
    f->thrust_N = lerp(f->thrust_N, b.thrust_N, u);
    f->power_W = lerp(f->power_W, b.power_W, u);
    f->charge_mAh = lerp(f->charge_mAh, b.charge_mAh, u);
    return 0;
}

void rc_snap_reader_close(rc_snap_reader *r)
{
    if (!r)
        return;
    if (r->fp)
        fclose(r->fp);
    free(r->path);
    free(r->fblock);
    free(r->foff);
    free(r->coff);
    free(r->bpos);
    free(r->blen);
    free(r->bfirst);
    free(r->slot[0].buf);
    free(r->slot[1].buf);
    free(r->contacts);
    free(r->contacts2);
    free(r);
}

/* ---- quaternion helpers -------------------------------------------------- */
void rc_quat_slerp(const double a[4], const double b0[4], double u, double out[4])
{
    double b[4] = {b0[0], b0[1], b0[2], b0[3]};
    double d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
    if (d < 0) {
        d = -d;
        for (int i = 0; i < 4; i++)
            b[i] = -b[i];
    }
    double wa, wb;
    if (d > 0.9995) {
        wa = 1 - u;
        wb = u;
    } else {
        double th = acos(d);
        double s = sin(th);
        wa = sin((1 - u) * th) / s;
        wb = sin(u * th) / s;
    }
    double n = 0;
    for (int i = 0; i < 4; i++) {
        out[i] = wa * a[i] + wb * b[i];
        n += out[i] * out[i];
    }
    n = sqrt(n);
    for (int i = 0; i < 4; i++)
        out[i] /= n;
}

void rc_quat_to_dcm(const double q[4], double T[9])
{
    double w = q[0], x = q[1], y = q[2], z = q[3];
    T[0] = 1 - 2 * (y * y + z * z);
    T[1] = 2 * (x * y - w * z);
    T[2] = 2 * (x * z + w * y);
    T[3] = 2 * (x * y + w * z);
    T[4] = 1 - 2 * (x * x + z * z);
    T[5] = 2 * (y * z - w * x);
    T[6] = 2 * (x * z - w * y);
    T[7] = 2 * (y * z + w * x);
    T[8] = 1 - 2 * (x * x + y * y);
}

double rc_dcm_pitch321(const double T[9])
{
    double s = -T[6];
    if (s > 1)
        s = 1;
    if (s < -1)
        s = -1;
    return asin(s);
}

void rc_quat_to_euler321(const double q[4], double *phi, double *theta, double *psi)
{
    double T[9];
    rc_quat_to_dcm(q, T);
    *theta = rc_dcm_pitch321(T);
    *phi = atan2(T[7], T[8]);
    *psi = atan2(T[3], T[0]);
}
