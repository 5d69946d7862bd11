/* rt_synth_main.c - `rr_synth OUT.rcs [duration_s] [rate_hz]`: a test stream. */
#include <stdio.h>
#include <stdlib.h>

#include "rt_synth.h"

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: rr_synth OUT.rcs [duration_s] [rate_hz]\n");
        return 2;
    }
    double d = argc > 2 ? atof(argv[2]) : 3.0, r = argc > 3 ? atof(argv[3]) : 200.0;
    return rt_synth_write(argv[1], d, r) ? 1 : 0;
}
