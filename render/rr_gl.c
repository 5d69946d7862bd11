/* rr_gl.c - OSMesa context creation (no X, no EGL, no GPU). */
#include "rr_gl.h"

#include <GL/osmesa.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct rr_gl {
    OSMesaContext ctx;
    unsigned char *buf; /* default framebuffer; we draw into FBOs */
    char desc[256];
};

/* Contexts are made and destroyed one at a time (the render workers make
 * theirs at the same moment; Mesa's screen is made by the first). */
static pthread_mutex_t ctx_mu = PTHREAD_MUTEX_INITIALIZER;

static OSMesaContext try_context(int profile, int major, int minor)
{
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           24,
                           OSMESA_STENCIL_BITS,
                           0,
                           OSMESA_ACCUM_BITS,
                           0,
                           OSMESA_PROFILE,
                           profile,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           major,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           minor,
                           0};
    pthread_mutex_lock(&ctx_mu);
    OSMesaContext c = OSMesaCreateContextAttribs(attribs, NULL);
    pthread_mutex_unlock(&ctx_mu);
    return c;
}

rr_gl *rr_gl_create(char *err, size_t errlen)
{
    rr_gl *g = calloc(1, sizeof *g);
    if (!g) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    const char *prof = "core";
    g->ctx = try_context(OSMESA_CORE_PROFILE, 3, 3);
    if (!g->ctx) {
        prof = "compatibility";
        g->ctx = try_context(OSMESA_COMPAT_PROFILE, 3, 3);
    }
    if (!g->ctx) {
        snprintf(err, errlen,
                 "cannot create an OSMesa OpenGL 3.3 context (core or compatibility): "
                 "is Mesa's OSMesa with the llvmpipe driver installed (Debian: libosmesa6)?");
        free(g);
        return NULL;
    }
    g->buf = calloc(16 * 16 * 4, 1);
    if (!g->buf || !OSMesaMakeCurrent(g->ctx, g->buf, GL_UNSIGNED_BYTE, 16, 16)) {
        snprintf(err, errlen, "OSMesaMakeCurrent failed");
        rr_gl_destroy(g);
        return NULL;
    }
    GLint maj = 0, min = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &maj);
    glGetIntegerv(GL_MINOR_VERSION, &min);
    if (maj * 10 + min < 33) {
        snprintf(err, errlen, "OSMesa gave OpenGL %d.%d; the renderer needs 3.3", maj, min);
        rr_gl_destroy(g);
        return NULL;
    }
    const char *rend = (const char *)glGetString(GL_RENDERER);
    snprintf(g->desc, sizeof g->desc, "OpenGL %d.%d %s (%s)", maj, min, prof, rend ? rend : "?");
    return g;
}

void rr_gl_destroy(rr_gl *g)
{
    if (!g)
        return;
    if (g->ctx) {
        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
        pthread_mutex_lock(&ctx_mu);
        OSMesaDestroyContext(g->ctx);
        pthread_mutex_unlock(&ctx_mu);
    }
    free(g->buf);
    free(g);
}

const char *rr_gl_describe(const rr_gl *g)
{
    return g->desc;
}

/* 0 when GL object o (a shader or a program) reports status st; otherwise
 * its info log into err after what, and o deleted. */
static int gl_failed(GLuint o, GLenum st, void (*getiv)(GLuint, GLenum, GLint *),
                     void (*getlog)(GLuint, GLsizei, GLsizei *, GLchar *), void (*del)(GLuint),
                     const char *what, char *err, size_t errlen)
{
    GLint ok = 0;
    getiv(o, st, &ok);
    if (ok)
        return 0;
    char log[1024];
    getlog(o, sizeof log, NULL, log);
    snprintf(err, errlen, "%s: %s", what, log);
    del(o);
    return 1;
}

static GLuint compile(GLenum type, const char *src, char *err, size_t errlen)
{
    GLuint s = glCreateShader(type);
    glShaderSource(s, 1, &src, NULL);
    glCompileShader(s);
    if (gl_failed(s, GL_COMPILE_STATUS, glGetShaderiv, glGetShaderInfoLog, glDeleteShader,
                  "shader compile failed", err, errlen))
        return 0;
    return s;
}

GLuint rr_gl_program(const char *vs, const char *fs, char *err, size_t errlen)
{
    GLuint v = compile(GL_VERTEX_SHADER, vs, err, errlen);
    if (!v)
        return 0;
    GLuint f = compile(GL_FRAGMENT_SHADER, fs, err, errlen);
    if (!f) {
        glDeleteShader(v);
        return 0;
    }
    GLuint p = glCreateProgram();
    glAttachShader(p, v);
    glAttachShader(p, f);
    glBindAttribLocation(p, 0, "a_pos");
    glBindAttribLocation(p, 1, "a_nrm");
    glLinkProgram(p);
    glDeleteShader(v);
    glDeleteShader(f);
    if (gl_failed(p, GL_LINK_STATUS, glGetProgramiv, glGetProgramInfoLog, glDeleteProgram,
                  "shader link failed", err, errlen))
        return 0;
    return p;
}
