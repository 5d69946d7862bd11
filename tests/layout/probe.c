/* probe.c - one #include, compiled with a library's public include folders
 * only (tests/layout/CMakeLists.txt). */
#include PROBE_HEADER
int rc_layout_probe(void);
int rc_layout_probe(void)
{
    return 0;
}
