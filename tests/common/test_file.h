/* test_file.h - file helpers shared by the tests of every module (header
 * only, plain stdio: include it as "../common/test_file.h"). */
#ifndef RC_TEST_FILE_H
#define RC_TEST_FILE_H

#include <stdio.h>
#include <stdlib.h>

/* The whole of file p, NUL-terminated (its length in *n when n is not
 * NULL); NULL when it cannot be opened or read into memory. The caller
 * frees it. */
static inline char *test_slurp(const char *p, size_t *n)
{
    if (n)
        *n = 0;
    FILE *fp = fopen(p, "rb");
    if (!fp)
        return NULL;
    fseek(fp, 0, SEEK_END);
    long len = ftell(fp);
    fseek(fp, 0, SEEK_SET);
    char *b = len >= 0 ? malloc((size_t)len + 1) : NULL;
    if (b) {
        size_t got = fread(b, 1, (size_t)len, fp);
        b[got] = 0;
        if (n)
            *n = got;
    }
    fclose(fp);
    return b;
}

#endif
