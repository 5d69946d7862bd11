/* rr_encoder.c - send-frame / receive-packet loop into an MP4 muxer. */
#include "rr_encoder.h"
#include "rc_base.h"

#include <errno.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/cpu.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>

enum { RR_SLOTS = 3 };

struct rr_encoder {
    /* the caller converts each frame to Y'CbCr into a slot (on its own
     * thread: the renderer's workers do it in parallel); the worker thread
     * encodes while the callers render the next frames */
    pthread_t th;
    int th_started;
    pthread_mutex_t mu;
    pthread_cond_t cv;
    uint8_t *slot[RR_SLOTS]; /* 4:2:0 planes, tightly packed */
    int w, h;
    uint64_t submitted, done;
    int stop, failed, sync_init;
    char werr[512];
    rc_out *out;      /* the MP4 being written (rc_base.h) */
    const char *part; /* its temporary, which libavformat opens by name */
    AVFormatContext *oc;
    AVCodecContext *cc;
    AVStream *st;
    AVFrame *frame;
    AVPacket *pkt;
    int64_t next_pts;
    int header_written;
};

static void av_err(char *err, size_t errlen, const char *what, int e)
{
    char buf[AV_ERROR_MAX_STRING_SIZE] = "";
    av_strerror(e, buf, sizeof buf);
    snprintf(err, errlen, "%s: %s", what, buf);
}

static void stop_worker(rr_encoder *e)
{
    if (!e->th_started)
        return;
    pthread_mutex_lock(&e->mu);
    e->stop = 1;
    pthread_cond_broadcast(&e->cv);
    pthread_mutex_unlock(&e->mu);
    pthread_join(e->th, NULL);
    e->th_started = 0;
}

static void free_encoder(rr_encoder *e)
{
    if (!e)
        return;
    stop_worker(e);
    if (e->sync_init) {
        pthread_mutex_destroy(&e->mu);
        pthread_cond_destroy(&e->cv);
    }
    for (int k = 0; k < RR_SLOTS; k++)
        free(e->slot[k]);
    av_frame_free(&e->frame);
    av_packet_free(&e->pkt);
    avcodec_free_context(&e->cc);
    if (e->oc) {
        if (e->oc->pb)
            avio_closep(&e->oc->pb);
        avformat_free_context(e->oc);
    }
    rc_out_abort(e->out); /* NULL once committed */
    free(e);
}

static void *worker(void *arg);

/* x264 (core 164, Debian 12) AVX-512 code reads uninitialised memory in its
 * macroblock-tree pass: the output bytes then change from run to run
 * (reproduced with MALLOC_PERTURB_ and with the ffmpeg CLI).  We therefore
 * hand x264 the CPU's features without AVX-512.  Returns 0 if not x86. */
static int x264_asm_flags(char *out, size_t n)
{
#if defined(__x86_64__) || defined(__i386__)
    int f = av_get_cpu_flags();
    out[0] = 0;
    struct {
        int flag;
        const char *name;
    } const map[] = {
        {AV_CPU_FLAG_MMXEXT, "MMX2"}, {AV_CPU_FLAG_SSE3, "SSE3"},    {AV_CPU_FLAG_SSSE3, "SSSE3"},
        {AV_CPU_FLAG_SSE4, "SSE4.1"}, {AV_CPU_FLAG_SSE42, "SSE4.2"}, {AV_CPU_FLAG_AVX, "AVX"},
        {AV_CPU_FLAG_XOP, "XOP"},     {AV_CPU_FLAG_FMA4, "FMA4"},    {AV_CPU_FLAG_FMA3, "FMA3"},
        {AV_CPU_FLAG_BMI2, "BMI2"},   {AV_CPU_FLAG_AVX2, "AVX2"}};
    if (f & AV_CPU_FLAG_SSE2)
        snprintf(out, n, "%s", (f & AV_CPU_FLAG_SSE2SLOW) ? "SSE2Slow" : "SSE2Fast");
    for (size_t i = 0; i < sizeof map / sizeof map[0]; i++)
        if (f & map[i].flag) {
            size_t l = strlen(out);
            snprintf(out + l, n - l, "%s%s", l ? "," : "", map[i].name);
        }
    return out[0] != 0;
#else
    (void)out;
    (void)n;
    return 0;
#endif
}

rr_encoder *rr_encoder_open(const char *path, const rr_encoder_opts *o, char *err, size_t errlen)
{
    AVDictionary *opts = NULL;
    int r;
    rr_encoder *e = calloc(1, sizeof *e);
    if (!e) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    if (o->width <= 0 || o->height <= 0 || (o->width & 1) || (o->height & 1)) {
        snprintf(err, errlen, "video size %dx%d: H.264 yuv420p needs even width and height",
                 o->width, o->height);
        goto fail;
    }
    e->out = rc_out_open(path, 0, err, errlen);
    if (!e->out)
        goto fail;
    e->part = rc_out_tmp(e->out);

    const AVCodec *codec = avcodec_find_encoder_by_name("libx264");
    if (!codec) {
        snprintf(err, errlen, "libavcodec has no libx264 encoder (Debian: libavcodec59 with x264)");
        goto fail;
    }
    r = avformat_alloc_output_context2(&e->oc, NULL, "mp4", e->part);
    if (r < 0 || !e->oc) {
        av_err(err, errlen, "cannot create the MP4 muxer", r);
        goto fail;
    }
    e->oc->flags |= AVFMT_FLAG_BITEXACT;
    e->st = avformat_new_stream(e->oc, NULL);
    e->cc = avcodec_alloc_context3(codec);
    e->frame = av_frame_alloc();
    e->pkt = av_packet_alloc();
    if (!e->st || !e->cc || !e->frame || !e->pkt) {
        snprintf(err, errlen, "out of memory");
        goto fail;
    }
    AVCodecContext *c = e->cc;
    c->width = o->width;
    c->height = o->height;
    c->time_base = (AVRational){1, o->fps};
    c->framerate = (AVRational){o->fps, 1};
    c->pix_fmt = AV_PIX_FMT_YUV420P;
    c->gop_size = 2 * o->fps;
    c->color_primaries = AVCOL_PRI_BT709;
    c->color_trc = AVCOL_TRC_BT709;
    c->colorspace = AVCOL_SPC_BT709;
    c->color_range = AVCOL_RANGE_MPEG;
    c->thread_count = o->threads > 0 ? o->threads : 1;
    c->max_b_frames = o->bframes; /* -1: libx264's default, the preset's */
    c->flags |= AV_CODEC_FLAG_BITEXACT;
    if (e->oc->oformat->flags & AVFMT_GLOBALHEADER)
        c->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    if (av_opt_set(c->priv_data, "preset", o->preset, 0) < 0) {
        snprintf(err, errlen, "unknown x264 preset '%s'", o->preset);
        goto fail;
    }
    av_opt_set_double(c->priv_data, "crf", (double)o->crf, 0);
    av_opt_set(c->priv_data, "profile", "high", 0);
    char asm_flags[160];
    if (x264_asm_flags(asm_flags, sizeof asm_flags)) {
        char xp[200];
        snprintf(xp, sizeof xp, "asm=%s", asm_flags);
        av_opt_set(c->priv_data, "x264-params", xp, 0);
    }
    r = avcodec_open2(c, codec, NULL);
    if (r < 0) {
        av_err(err, errlen, "cannot open the libx264 encoder", r);
        goto fail;
    }
    r = avcodec_parameters_from_context(e->st->codecpar, c);
    if (r < 0) {
        av_err(err, errlen, "codec parameters", r);
        goto fail;
    }
    e->st->time_base = c->time_base;
    e->st->avg_frame_rate = c->framerate;

    e->frame->format = c->pix_fmt;
    e->frame->width = c->width;
    e->frame->height = c->height;
    e->frame->color_primaries = c->color_primaries;
    e->frame->color_trc = c->color_trc;
    e->frame->colorspace = c->colorspace;
    e->frame->color_range = c->color_range;
    r = av_frame_get_buffer(e->frame, 0);
    if (r < 0) {
        av_err(err, errlen, "frame buffer", r);
        goto fail;
    }
    /* zero the planes, padding included: nothing uninitialised reaches x264 */
    for (int pl = 0; pl < 3; pl++)
        memset(e->frame->data[pl], 0,
               (size_t)e->frame->linesize[pl] * (size_t)(pl ? (c->height + 1) / 2 : c->height));
    r = avio_open(&e->oc->pb, e->part, AVIO_FLAG_WRITE);
    if (r < 0) {
        av_err(err, errlen, e->part, r);
        goto fail;
    }
    av_dict_set(&opts, "movflags", "+faststart", 0);
    r = avformat_write_header(e->oc, &opts);
    av_dict_free(&opts);
    if (r < 0) {
        av_err(err, errlen, "cannot write the MP4 header", r);
        goto fail;
    }
    e->header_written = 1;
    e->w = o->width;
    e->h = o->height;
    for (int k = 0; k < RR_SLOTS; k++) {
        e->slot[k] = malloc((size_t)o->width * (size_t)o->height * 3 / 2);
        if (!e->slot[k]) {
            snprintf(err, errlen, "out of memory");
            goto fail;
        }
    }
    pthread_mutex_init(&e->mu, NULL);
    pthread_cond_init(&e->cv, NULL);
    e->sync_init = 1;
    if (pthread_create(&e->th, NULL, worker, e) != 0) {
        snprintf(err, errlen, "cannot start the encoder thread");
        goto fail;
    }
    e->th_started = 1;
    return e;
fail:
    av_dict_free(&opts);
    free_encoder(e); /* closes the MP4 and removes its temporary */
    return NULL;
}

/* Drain every packet the encoder has ready (frame may be NULL to flush). */
static int encode(rr_encoder *e, AVFrame *frame, char *err, size_t errlen)
{
    int r = avcodec_send_frame(e->cc, frame);
    if (r < 0) {
        av_err(err, errlen, "encoder rejected a frame", r);
        return -1;
    }
    for (;;) {
        r = avcodec_receive_packet(e->cc, e->pkt);
        if (r == AVERROR(EAGAIN) || r == AVERROR_EOF)
            return 0;
        if (r < 0) {
            av_err(err, errlen, "encoding failed", r);
            return -1;
        }
        av_packet_rescale_ts(e->pkt, e->cc->time_base, e->st->time_base);
        e->pkt->stream_index = e->st->index;
        r = av_interleaved_write_frame(e->oc, e->pkt);
        av_packet_unref(e->pkt);
        if (r < 0) {
            av_err(err, errlen, "cannot write a packet", r);
            return -1;
        }
    }
}

/* The packed planes of a slot and their line sizes. */
static void slot_planes(const rr_encoder *e, uint8_t *slot, uint8_t *pl[3], int ls[3])
{
    size_t ny = (size_t)e->w * (size_t)e->h;
    pl[0] = slot;
    pl[1] = slot + ny;
    pl[2] = slot + ny + ny / 4;
    ls[0] = e->w;
    ls[1] = ls[2] = e->w / 2;
}

static int encode_slot(rr_encoder *e, uint8_t *slot, char *err, size_t errlen)
{
    int r = av_frame_make_writable(e->frame);
    if (r < 0) {
        av_err(err, errlen, "frame not writable", r);
        return -1;
    }
    uint8_t *pl[3];
    int ls[3];
    slot_planes(e, slot, pl, ls);
    for (int k = 0; k < 3; k++) {
        int rows = k ? e->h / 2 : e->h;
        for (int y = 0; y < rows; y++)
            memcpy(e->frame->data[k] + (size_t)y * (size_t)e->frame->linesize[k],
                   pl[k] + (size_t)y * (size_t)ls[k], (size_t)ls[k]);
    }
    e->frame->pts = e->next_pts++;
    return encode(e, e->frame, err, errlen);
}

static void *worker(void *arg)
{
    rr_encoder *e = arg;
    pthread_mutex_lock(&e->mu);
    for (;;) {
        while (e->done == e->submitted && !e->stop)
            pthread_cond_wait(&e->cv, &e->mu);
        if (e->done == e->submitted || e->failed)
            break; /* stopped and drained */
        uint8_t *slot = e->slot[e->done % RR_SLOTS];
        pthread_mutex_unlock(&e->mu);
        char err[512] = "";
        int r = encode_slot(e, slot, err, sizeof err);
        pthread_mutex_lock(&e->mu);
        if (r != 0) {
            e->failed = 1;
            snprintf(e->werr, sizeof e->werr, "%s", err);
        }
        e->done++;
        pthread_cond_broadcast(&e->cv);
    }
    pthread_mutex_unlock(&e->mu);
    return NULL;
}

int rr_encoder_frame(rr_encoder *e, const uint8_t *bgra, int stride, char *err, size_t errlen)
{
    pthread_mutex_lock(&e->mu);
    while (e->submitted - e->done >= RR_SLOTS && !e->failed)
        pthread_cond_wait(&e->cv, &e->mu);
    if (e->failed) {
        snprintf(err, errlen, "%s", e->werr);
        pthread_mutex_unlock(&e->mu);
        return -1;
    }
    uint8_t *dst = e->slot[e->submitted % RR_SLOTS];
    pthread_mutex_unlock(&e->mu);
    uint8_t *pl[3];
    int ls[3];
    slot_planes(e, dst, pl, ls);
    rr_bgra_to_yuv420_bt709(bgra, stride, e->w, e->h, pl, ls);
    pthread_mutex_lock(&e->mu);
    e->submitted++;
    pthread_cond_broadcast(&e->cv);
    pthread_mutex_unlock(&e->mu);
    return 0;
}

int rr_encoder_close(rr_encoder *e, int commit, char *err, size_t errlen)
{
    if (!e)
        return 0;
    int rc = 0;
    stop_worker(e); /* encodes what was handed over */
    if (e->failed && commit) {
        snprintf(err, errlen, "%s", e->werr);
        rc = -1;
    }
    if (commit && rc == 0) {
        if (encode(e, NULL, err, errlen) != 0)
            rc = -1;
        if (rc == 0) {
            int r = av_write_trailer(e->oc);
            if (r < 0) {
                av_err(err, errlen, "cannot finish the MP4", r);
                rc = -1;
            }
        }
    }
    if (e->oc && e->oc->pb) {
        int r = avio_closep(&e->oc->pb);
        if (r < 0 && rc == 0 && commit) {
            av_err(err, errlen, e->part, r);
            rc = -1;
        }
    }
    if (commit && rc == 0) {
        rc_out *out = e->out;
        e->out = NULL;
        rc = rc_out_commit(out, err, errlen); /* fsync, rename into place */
    }
    free_encoder(e); /* removes the temporary unless committed */
    return rc;
}
