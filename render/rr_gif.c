/* rr_gif.c - buffer source -> split -> palettegen / paletteuse -> buffer
 * sink -> GIF encoder -> GIF muxer, in the send-frame / receive-packet style
 * of rr_encoder.c (FFmpeg's filtering_video.c and encode_video.c examples). */
#include "rr_gif.h"
#include "rc_base.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libavcodec/avcodec.h>
#include <libavfilter/buffersink.h>
#include <libavfilter/buffersrc.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>

struct rr_gif {
    rc_out *out;      /* the GIF being written (rc_base.h) */
    const char *part; /* its temporary, which libavformat opens by name */
    int w, h;
    int64_t next_pts;
    AVFilterGraph *graph;
    AVFilterContext *src, *sink;
    AVFormatContext *oc;
    AVCodecContext *cc;
    AVStream *st;
    AVFrame *frame, *filt;
    AVPacket *pkt;
    int header_written;
};

static void av_err(char *err, size_t errlen, const char *what, int e)
{
    char buf[AV_ERROR_MAX_STRING_SIZE] = "";
    av_strerror(e, buf, sizeof buf);
    snprintf(err, errlen, "%s: %s", what, buf);
}

static void free_gif(rr_gif *g)
{
    if (!g)
        return;
    avfilter_graph_free(&g->graph);
    av_frame_free(&g->frame);
    av_frame_free(&g->filt);
    av_packet_free(&g->pkt);
    avcodec_free_context(&g->cc);
    if (g->oc) {
        if (g->oc->pb)
            avio_closep(&g->oc->pb);
        avformat_free_context(g->oc);
    }
    rc_out_abort(g->out); /* NULL once committed */
    free(g);
}

/* The filter graph: one palette of 64 colours from every frame (palettegen
 * waits for the end of the stream; 64 rather than 256 keeps the system-1
 * preview at 1.4 MB instead of 2.1), ordered dithering (steady from frame to
 * frame), only the changed rectangle of each frame re-dithered. */
static int open_graph(rr_gif *g, int fps, char *err, size_t errlen)
{
    char args[256];
    AVFilterInOut *in = avfilter_inout_alloc(), *out = avfilter_inout_alloc();
    g->graph = avfilter_graph_alloc();
    int r = -1;
    if (!in || !out || !g->graph) {
        snprintf(err, errlen, "out of memory");
        goto done;
    }
    g->graph->nb_threads = 1;
    snprintf(args, sizeof args, "video_size=%dx%d:pix_fmt=%d:time_base=1/%d:pixel_aspect=1/1", g->w,
             g->h, AV_PIX_FMT_BGRA, fps);
    r = avfilter_graph_create_filter(&g->src, avfilter_get_by_name("buffer"), "in", args, NULL,
                                     g->graph);
    if (r < 0) {
        av_err(err, errlen, "GIF preview: buffer source", r);
        goto done;
    }
    r = avfilter_graph_create_filter(&g->sink, avfilter_get_by_name("buffersink"), "out", NULL,
                                     NULL, g->graph);
    if (r < 0) {
        av_err(err, errlen, "GIF preview: buffer sink", r);
        goto done;
    }
    const enum AVPixelFormat pal8 = AV_PIX_FMT_PAL8;
    r = av_opt_set_bin(g->sink, "pix_fmts", (const uint8_t *)&pal8, (int)sizeof pal8,
                       AV_OPT_SEARCH_CHILDREN);
    if (r < 0) {
        av_err(err, errlen, "GIF preview: sink format", r);
        goto done;
    }
    out->name = av_strdup("in");
    out->filter_ctx = g->src;
    out->pad_idx = 0;
    out->next = NULL;
    in->name = av_strdup("out");
    in->filter_ctx = g->sink;
    in->pad_idx = 0;
    in->next = NULL;
    r = avfilter_graph_parse_ptr(g->graph,
                                 "split[a][b];[a]palettegen=max_colors=64:stats_mode=full[p];"
                                 "[b][p]paletteuse=dither=bayer:bayer_scale=5:diff_mode=rectangle",
                                 &in, &out, NULL);
    if (r < 0) {
        av_err(err, errlen, "GIF preview: filter graph", r);
        goto done;
    }
    r = avfilter_graph_config(g->graph, NULL);
    if (r < 0)
        av_err(err, errlen, "GIF preview: filter graph", r);
done:
    avfilter_inout_free(&in);
    avfilter_inout_free(&out);
    return r < 0 ? -1 : 0;
}

rr_gif *rr_gif_open(const char *path, int width, int height, int fps, char *err, size_t errlen)
{
    rr_gif *g = calloc(1, sizeof *g);
    if (!g) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    g->w = width;
    g->h = height;
    g->out = rc_out_open(path, 0, err, errlen);
    if (!g->out)
        goto fail;
    g->part = rc_out_tmp(g->out);
    g->frame = av_frame_alloc();
    g->filt = av_frame_alloc();
    g->pkt = av_packet_alloc();
    if (!g->frame || !g->filt || !g->pkt) {
        snprintf(err, errlen, "out of memory");
        goto fail;
    }
    if (open_graph(g, fps, err, errlen) != 0)
        goto fail;
    const AVCodec *codec = avcodec_find_encoder(AV_CODEC_ID_GIF);
    if (!codec) {
        snprintf(err, errlen, "libavcodec has no GIF encoder");
        goto fail;
    }
    int r = avformat_alloc_output_context2(&g->oc, NULL, "gif", g->part);
    if (r < 0 || !g->oc) {
        av_err(err, errlen, "cannot create the GIF muxer", r);
        goto fail;
    }
    g->oc->flags |= AVFMT_FLAG_BITEXACT;
    g->st = avformat_new_stream(g->oc, NULL);
    g->cc = avcodec_alloc_context3(codec);
    if (!g->st || !g->cc) {
        snprintf(err, errlen, "out of memory");
        goto fail;
    }
    g->cc->width = width;
    g->cc->height = height;
    g->cc->time_base = (AVRational){1, fps};
    g->cc->framerate = (AVRational){fps, 1};
    g->cc->pix_fmt = AV_PIX_FMT_PAL8;
    g->cc->flags |= AV_CODEC_FLAG_BITEXACT;
    r = avcodec_open2(g->cc, codec, NULL);
    if (r < 0) {
        av_err(err, errlen, "cannot open the GIF encoder", r);
        goto fail;
    }
    r = avcodec_parameters_from_context(g->st->codecpar, g->cc);
    if (r < 0) {
        av_err(err, errlen, "codec parameters", r);
        goto fail;
    }
    g->st->time_base = g->cc->time_base;
    r = avio_open(&g->oc->pb, g->part, AVIO_FLAG_WRITE);
    if (r < 0) {
        av_err(err, errlen, g->part, r);
        goto fail;
    }
    AVDictionary *opts = NULL;
    av_dict_set(&opts, "loop", "0", 0); /* 0 = for ever */
    r = avformat_write_header(g->oc, &opts);
    av_dict_free(&opts);
    if (r < 0) {
        av_err(err, errlen, "cannot write the GIF header", r);
        goto fail;
    }
    g->header_written = 1;
    g->frame->format = AV_PIX_FMT_BGRA;
    g->frame->width = width;
    g->frame->height = height;
    r = av_frame_get_buffer(g->frame, 0);
    if (r < 0) {
        av_err(err, errlen, "frame buffer", r);
        goto fail;
    }
    return g;
fail:
    free_gif(g); /* closes the GIF and removes its temporary */
    return NULL;
}

/* Drain every packet the encoder has ready (frame may be NULL to flush). */
static int encode(rr_gif *g, AVFrame *frame, char *err, size_t errlen)
{
    int r = avcodec_send_frame(g->cc, frame);
    if (r < 0) {
        av_err(err, errlen, "GIF encoder rejected a frame", r);
        return -1;
    }
    for (;;) {
        r = avcodec_receive_packet(g->cc, g->pkt);
        if (r == AVERROR(EAGAIN) || r == AVERROR_EOF)
            return 0;
        if (r < 0) {
            av_err(err, errlen, "GIF encoding failed", r);
            return -1;
        }
        av_packet_rescale_ts(g->pkt, g->cc->time_base, g->st->time_base);
        g->pkt->stream_index = g->st->index;
        r = av_interleaved_write_frame(g->oc, g->pkt);
        av_packet_unref(g->pkt);
        if (r < 0) {
            av_err(err, errlen, "cannot write a GIF packet", r);
            return -1;
        }
    }
}

/* Encode whatever the filter graph has ready. */
static int drain(rr_gif *g, char *err, size_t errlen)
{
    for (;;) {
        int r = av_buffersink_get_frame(g->sink, g->filt);
        if (r == AVERROR(EAGAIN) || r == AVERROR_EOF)
            return 0;
        if (r < 0) {
            av_err(err, errlen, "GIF palette filter", r);
            return -1;
        }
        g->filt->pict_type = AV_PICTURE_TYPE_NONE;
        r = encode(g, g->filt, err, errlen);
        av_frame_unref(g->filt);
        if (r != 0)
            return -1;
    }
}

int rr_gif_frame(rr_gif *g, const uint8_t *bgra, int stride, char *err, size_t errlen)
{
    int r = av_frame_make_writable(g->frame);
    if (r < 0) {
        av_err(err, errlen, "frame not writable", r);
        return -1;
    }
    for (int y = 0; y < g->h; y++)
        memcpy(g->frame->data[0] + (size_t)y * (size_t)g->frame->linesize[0],
               bgra + (size_t)y * (size_t)stride, 4 * (size_t)g->w);
    g->frame->pts = g->next_pts++;
    r = av_buffersrc_add_frame_flags(g->src, g->frame, AV_BUFFERSRC_FLAG_KEEP_REF);
    if (r < 0) {
        av_err(err, errlen, "GIF palette filter", r);
        return -1;
    }
    return drain(g, err, errlen);
}

int rr_gif_close(rr_gif *g, int commit, char *err, size_t errlen)
{
    if (!g)
        return 0;
    int rc = 0;
    if (commit) {
        int r = av_buffersrc_add_frame_flags(g->src, NULL, 0);
        if (r < 0) {
            av_err(err, errlen, "GIF palette filter", r);
            rc = -1;
        }
        if (rc == 0)
            rc = drain(g, err, errlen);
        if (rc == 0)
            rc = encode(g, NULL, err, errlen);
        if (rc == 0 && g->header_written) {
            r = av_write_trailer(g->oc);
            if (r < 0) {
                av_err(err, errlen, "cannot finish the GIF", r);
                rc = -1;
            }
        }
    }
    if (g->oc && g->oc->pb) {
        int r = avio_closep(&g->oc->pb);
        if (r < 0 && rc == 0 && commit) {
            av_err(err, errlen, g->part, r);
            rc = -1;
        }
    }
    if (commit && rc == 0) {
        rc_out *out = g->out;
        g->out = NULL;
        rc = rc_out_commit(out, err, errlen); /* fsync, rename into place */
    }
    free_gif(g); /* removes the temporary unless committed */
    return rc;
}
