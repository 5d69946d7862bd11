/* rr_gl.h - the off-screen OpenGL context (OSMesa / llvmpipe) and GL helpers. */
#ifndef RR_GL_H
#define RR_GL_H

#include <stddef.h>

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

typedef struct rr_gl rr_gl;

/* Creates an OSMesa context of at least GL 3.3 (core profile first, then
 * compatibility) with a small default buffer; rendering goes to FBOs.  On
 * failure returns NULL with a message in err. */
rr_gl *rr_gl_create(char *err, size_t errlen);
void rr_gl_destroy(rr_gl *g);
/* "3.3 core (llvmpipe ...)" */
const char *rr_gl_describe(const rr_gl *g);

/* Compiles and links a program; returns 0 with a message on failure. */
GLuint rr_gl_program(const char *vs, const char *fs, char *err, size_t errlen);

#endif
