/* osmesa_fail_shim.c - LD_PRELOAD for render_osmesa_fail: OSMesa gives no
 * context, as on a machine whose Mesa has no usable driver, so the test
 * sees the renderer's real failure path (exit 1, one message, no output)
 * without a test hook in the renderer.  Never sanitized itself, so that it
 * can sit in front of a sanitized program (as tests/faults/faultshim.c). */
#include <GL/osmesa.h>
#include <stddef.h>

OSMesaContext OSMesaCreateContextAttribs(const int *attribList, OSMesaContext sharelist)
{
    (void)attribList;
    (void)sharelist;
    return NULL;
}
