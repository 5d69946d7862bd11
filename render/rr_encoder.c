/* rr_encoder.c - send-frame / receive-packet loop into an MP4 muxer. */
#include "rr_encoder.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>

struct rr_encoder {
    char *path, *part;
    AVFormatContext *oc;
    AVCodecContext *cc;
    AVStream *st;
    AVFrame *frame;
    AVPacket *pkt;
    struct SwsContext *sws;
    int64_t next_pts;
    int header_written;
};

static void av_err(char *err, size_t errlen, const char *what, int e)
{
    char buf[AV_ERROR_MAX_STRING_SIZE] = "";
    av_strerror(e, buf, sizeof buf);
    snprintf(err, errlen, "%s: %s", what, buf);
}

static void free_encoder(rr_encoder *e)
{
    if (!e)
        return;
    sws_freeContext(e->sws);
    av_frame_free(&e->frame);
    av_packet_free(&e->pkt);
    avcodec_free_context(&e->cc);
    if (e->oc) {
        if (e->oc->pb)
            avio_closep(&e->oc->pb);
        avformat_free_context(e->oc);
    }
    free(e->path);
    free(e->part);
    free(e);
}

rr_encoder *rr_encoder_open(const char *path, const rr_encoder_opts *o, char *err,
                            size_t errlen)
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
    e->path = strdup(path);
    size_t plen = strlen(path) + 6;
    e->part = malloc(plen);
    if (!e->path || !e->part) {
        snprintf(err, errlen, "out of memory");
        goto fail;
    }
    snprintf(e->part, plen, "%s.part", path);

    if (av_log_get_level() > AV_LOG_ERROR && !getenv("ROTOCHUTE_AV_VERBOSE"))
        av_log_set_level(AV_LOG_ERROR);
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
    c->flags |= AV_CODEC_FLAG_BITEXACT;
    if (e->oc->oformat->flags & AVFMT_GLOBALHEADER)
        c->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    if (av_opt_set(c->priv_data, "preset", o->preset, 0) < 0) {
        snprintf(err, errlen, "unknown x264 preset '%s'", o->preset);
        goto fail;
    }
    av_opt_set_double(c->priv_data, "crf", (double)o->crf, 0);
    av_opt_set(c->priv_data, "profile", "high", 0);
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
    e->sws = sws_getContext(o->width, o->height, AV_PIX_FMT_BGRA, o->width, o->height,
                            AV_PIX_FMT_YUV420P, SWS_BILINEAR | SWS_ACCURATE_RND |
                            SWS_BITEXACT, NULL, NULL, NULL);
    if (!e->sws) {
        snprintf(err, errlen, "cannot create the BGRA -> yuv420p converter");
        goto fail;
    }
    /* full-range RGB in, BT.709 limited-range YUV out */
    sws_setColorspaceDetails(e->sws, sws_getCoefficients(SWS_CS_ITU709), 1,
                             sws_getCoefficients(SWS_CS_ITU709), 0, 0, 1 << 16, 1 << 16);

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
    return e;
fail:
    av_dict_free(&opts);
    if (e && e->oc && e->oc->pb) {
        avio_closep(&e->oc->pb);
        remove(e->part);
    }
    free_encoder(e);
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

int rr_encoder_frame(rr_encoder *e, const uint8_t *bgra, int stride, char *err, size_t errlen)
{
    int r = av_frame_make_writable(e->frame);
    if (r < 0) {
        av_err(err, errlen, "frame not writable", r);
        return -1;
    }
    const uint8_t *src[1] = {bgra};
    const int ss[1] = {stride};
    sws_scale(e->sws, src, ss, 0, e->cc->height, e->frame->data, e->frame->linesize);
    e->frame->pts = e->next_pts++;
    return encode(e, e->frame, err, errlen);
}

int rr_encoder_close(rr_encoder *e, int commit, char *err, size_t errlen)
{
    if (!e)
        return 0;
    int rc = 0;
    if (commit) {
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
        if (avio_closep(&e->oc->pb) < 0 && rc == 0 && commit) {
            snprintf(err, errlen, "%s: write failed", e->part);
            rc = -1;
        }
    }
    if (commit && rc == 0) {
        if (rename(e->part, e->path) != 0) {
            snprintf(err, errlen, "%s: cannot rename into place: %s", e->path, strerror(errno));
            rc = -1;
        }
    }
    if (!commit || rc != 0)
        remove(e->part);
    free_encoder(e);
    return rc;
}
