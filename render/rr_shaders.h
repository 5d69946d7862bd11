/* rr_shaders.h - the GLSL sources of the scene (rr_scene.c), OpenGL 3.3
 * core.  The lit and ground fragment shaders carry no #version line: they
 * are compiled with SHADOWS and MATTE defined in front (rr_scene.c). */
#ifndef RR_SHADERS_H
#define RR_SHADERS_H

/* u_mode of the lit shader */
enum { RR_M_LIT = 0, RR_M_UNLIT = 1, RR_M_GROUND = 2, RR_M_PATH = 3 };

extern const char *const RR_VS_LIT;
extern const char *const RR_FS_LIT;
extern const char *const RR_VS_GROUND;
extern const char *const RR_FS_GROUND;
extern const char *const RR_VS_DEPTH;
extern const char *const RR_FS_DEPTH;
extern const char *const RR_VS_SKYPOLY;
extern const char *const RR_FS_SKY;

#endif
