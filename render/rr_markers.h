/* rr_markers.h - the contact markers of a frame as CPU meshes, one batch a
 * colour (the scene uploads each and draws it in one call): a sphere per
 * active contact point (stick, slip, separating), per-point normal and
 * friction force arrows, and thick resultant arrows from the patch centroid
 * (docs/render.md, "Picture"). */
#ifndef RR_MARKERS_H
#define RR_MARKERS_H

#include "rr_mesh.h"
#include "snapshot.h"

enum { RR_MK_STICK = 0, RR_MK_SLIP, RR_MK_SEP, RR_MK_NORMAL, RR_MK_FRICTION, RR_MK_COUNT };

typedef struct rr_markers {
    rr_cpu_mesh batch[RR_MK_COUNT];
    rr_cpu_mesh sphere, cyl, cone; /* the templates */
} rr_markers;

/* Builds the templates; -1 when out of memory (free it then too). */
int rr_markers_init(rr_markers *m);
void rr_markers_free(rr_markers *m);
/* The batches for the contacts of frame f (emptied first). */
void rr_markers_build(rr_markers *m, const rc_snap_frame *f);

#endif
