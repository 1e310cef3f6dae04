/* tests/test.h - the tiny test framework every segremix test uses.
 *
 * A test program calls CHECK(cond, fmt, ...) as often as it likes and ends
 * with `return test_summary(argv[0]);`, which prints
 *     <name>: N passed, M failed
 * and returns non-zero when anything failed. Each failure prints one line
 * with file, line and the message. tests/run.sh adds the summaries up.
 * No globals are shared with the library: the counters live here only. */
#ifndef SEGREMIX_TEST_H
#define SEGREMIX_TEST_H
#include <stdio.h>
#include <stdarg.h>
#include <string.h>
#include <math.h>

static int test__passed = 0, test__failed = 0, test__verbose = 0;

static void test__report(int ok, const char *file, int line, const char *fmt, ...)
{
    va_list ap;
    if (ok) { test__passed++; if (!test__verbose) return; printf("  ok   "); }
    else { test__failed++; printf("FAIL %s:%d: ", file, line); }
    va_start(ap, fmt);
    vprintf(fmt, ap);
    va_end(ap);
    printf("\n");
}

#define CHECK(cond, ...) test__report((cond) ? 1 : 0, __FILE__, __LINE__, __VA_ARGS__)

static int test_summary(const char *argv0)
{
    const char *name = strrchr(argv0, '/');
    name = name ? name + 1 : argv0;
    printf("%s: %d passed, %d failed\n", name, test__passed, test__failed);
    return test__failed ? 1 : 0;
}

static void test_init(int argc, char **argv)
{
    int i;
    for (i = 1; i < argc; i++)
        if (strcmp(argv[i], "-v") == 0) test__verbose = 1;
}
#endif
