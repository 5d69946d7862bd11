/*
 * sweep_mpi.c - a sweep over MPI ranks (mpirun -np N rotochute sweep ...).
 *
 * Each rank runs the cases i with i % size == rank; the ranks then send
 * their results to rank 0, which writes the files. Without mpirun (the
 * caller says: rc_sweep_options.mpi) or in a build without MPI the process
 * is rank 0 of 1 and nothing here runs.
 */
#include "sweep_internal.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#ifdef RC_HAVE_MPI
#include <mpi.h>
#endif

void rc_sweep_mpi_setup(int use, int *rank, int *size)
{
    *rank = 0;
    *size = 1;
#ifndef RC_HAVE_MPI
    (void)use;
#else
    if (!use)
        return;
    int init = 0;
    MPI_Initialized(&init);
    if (!init)
        MPI_Init(NULL, NULL);
    MPI_Comm_rank(MPI_COMM_WORLD, rank);
    MPI_Comm_size(MPI_COMM_WORLD, size);
#endif
}

void rc_studies_finalize(void)
{
#ifdef RC_HAVE_MPI
    int init = 0, fin = 0;
    MPI_Initialized(&init);
    MPI_Finalized(&fin);
    if (init && !fin)
        MPI_Finalize();
#endif
}

int rc_sweep_mpi_any(int stopped, int size)
{
    int all = stopped;
#ifdef RC_HAVE_MPI
    if (size > 1)
        MPI_Allreduce(&stopped, &all, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
#else
    (void)size;
#endif
    return all;
}

#ifdef RC_HAVE_MPI
/* This rank's results packed: per case u64 index, i32 code, f64 vals or u32
 * length + message. NULL when memory is short. */
static unsigned char *pack(const rc_case_result *res, size_t n_cases, int rank, int size,
                           long long *n)
{
    size_t nc = rc_result_n_columns(), cap = 0;
    for (size_t c = (size_t)rank; c < n_cases; c += (size_t)size)
        cap += 16 + nc * 8 + (res[c].error ? strlen(res[c].error) : 0) + 8;
    unsigned char *buf = malloc(cap + 8), *q = buf;
    if (!buf)
        return NULL;
    for (size_t c = (size_t)rank; c < n_cases; c += (size_t)size) {
        uint64_t idx = c;
        int32_t code = res[c].code;
        memcpy(q, &idx, 8), q += 8;
        memcpy(q, &code, 4), q += 4;
        if (code == RC_OK && res[c].vals) {
            memcpy(q, res[c].vals, nc * 8), q += nc * 8;
        } else {
            uint32_t len = res[c].error ? (uint32_t)strlen(res[c].error) : 0;
            memcpy(q, &len, 4), q += 4;
            if (len)
                memcpy(q, res[c].error, len), q += len;
        }
    }
    *n = (long long)(q - buf);
    return buf;
}

/* One rank's packed results into res; -1 when memory is short. */
static int unpack(const unsigned char *q, const unsigned char *end, rc_case_result *res)
{
    size_t nc = rc_result_n_columns();
    while (q < end) {
        uint64_t idx;
        int32_t code;
        memcpy(&idx, q, 8), q += 8;
        memcpy(&code, q, 4), q += 4;
        rc_case_result *r = &res[idx];
        rc_case_result_clear(r);
        r->done = 1;
        r->code = code;
        if (code == RC_OK) {
            if (!(r->vals = malloc(nc * 8)))
                return -1;
            memcpy(r->vals, q, nc * 8), q += nc * 8;
        } else {
            uint32_t len;
            memcpy(&len, q, 4), q += 4;
            if (!(r->error = malloc(len + 1)))
                return -1;
            memcpy(r->error, q, len), q += len;
            r->error[len] = '\0';
        }
    }
    return 0;
}
#endif

#ifdef RC_HAVE_MPI
/* The packed results go in chunks of at most CHUNK bytes, so that a rank 0
 * short of memory for the whole can still take them (into a scratch chunk)
 * and no sender is left blocked. */
#define CHUNK 65536
#endif

int rc_sweep_mpi_gather(rc_case_result *res, size_t n_cases, int rank, int size, rc_error *err)
{
#ifdef RC_HAVE_MPI
    if (rank != 0) {
        long long n = -1; /* -1: out of memory here */
        unsigned char *buf = pack(res, n_cases, rank, size, &n);
        MPI_Send(&n, 1, MPI_LONG_LONG, 0, 1, MPI_COMM_WORLD);
        for (long long at = 0; buf && at < n; at += CHUNK)
            MPI_Send(buf + at, (int)(n - at < CHUNK ? n - at : CHUNK), MPI_BYTE, 0, 2,
                     MPI_COMM_WORLD);
        free(buf);
        return buf ? RC_OK : rc_sweep_nomem(err, "the results to send to rank 0");
    }
    int ok = 1;
    static unsigned char scratch[CHUNK]; /* rank 0's main thread only */
    for (int src = 1; src < size; src++) {
        long long n = 0;
        MPI_Recv(&n, 1, MPI_LONG_LONG, src, 1, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        unsigned char *buf = n >= 0 ? malloc((size_t)n + 1) : NULL;
        for (long long at = 0; at < n; at += CHUNK)
            MPI_Recv(buf ? buf + at : scratch, (int)(n - at < CHUNK ? n - at : CHUNK), MPI_BYTE,
                     src, 2, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        ok = ok && buf && unpack(buf, buf + n, res) == 0;
        free(buf);
    }
    return ok ? RC_OK : rc_sweep_nomem(err, "the results of the other ranks");
#else
    (void)res, (void)n_cases, (void)rank, (void)size, (void)err;
    return RC_OK;
#endif
}
