/* rtest.h - the tiny test harness shared by every test program.
 *
 * A test file defines functions `static void test_xxx(void)` and a main:
 *
 *     int main(int argc, char **argv) {
 *         RT_RUN(test_xxx);            // runs when no filter is given or the name contains it
 *         return rtFinish();
 *     }
 *
 * Checks never abort: each failure prints file:line, the expression, the values and the
 * tolerance, and the program exits non-zero at the end.  Run one test of a program with
 * `./ancf_test_element cantilever` (substring filter on the function name). */
#ifndef RTEST_H
#define RTEST_H

#include <math.h>
#include <stdio.h>
#include <string.h>

static int rt_failures_ = 0;
static int rt_checks_ = 0;
static int rt_tests_ = 0;
static const char *rt_filter_ = NULL;
static int rt_argc_ = 0;
static char **rt_argv_ = NULL;

/* Fails when cond is false. */
#define RT_CHECK(cond)                                                                             \
    do {                                                                                           \
        rt_checks_++;                                                                              \
        if (!(cond)) {                                                                             \
            rt_failures_++;                                                                        \
            fprintf(stderr, "%s:%d: FAILED: %s\n", __FILE__, __LINE__, #cond);                     \
        }                                                                                          \
    } while (0)

/* Fails when |got - want| > tol (absolute); prints both values. */
#define RT_NEAR(got, want, tol)                                                                    \
    do {                                                                                           \
        double rt_g_ = (double)(got), rt_w_ = (double)(want), rt_t_ = (double)(tol);               \
        rt_checks_++;                                                                              \
        if (!(fabs(rt_g_ - rt_w_) <= rt_t_)) {                                                     \
            rt_failures_++;                                                                        \
            fprintf(stderr, "%s:%d: FAILED: %s = %.12g, want %.12g +- %.3g (off by %.3g)\n",       \
                    __FILE__, __LINE__, #got, rt_g_, rt_w_, rt_t_, rt_g_ - rt_w_);                 \
        }                                                                                          \
    } while (0)

/* Fails when |got - want| > rel * |want| (relative). */
#define RT_REL(got, want, rel)                                                                     \
    do {                                                                                           \
        double rt_g_ = (double)(got), rt_w_ = (double)(want), rt_r_ = (double)(rel);               \
        rt_checks_++;                                                                              \
        if (!(fabs(rt_g_ - rt_w_) <= rt_r_ * fabs(rt_w_))) {                                       \
            rt_failures_++;                                                                        \
            fprintf(stderr,                                                                        \
                    "%s:%d: FAILED: %s = %.12g, want %.12g within %.3g relative (is %.3g)\n",      \
                    __FILE__, __LINE__, #got, rt_g_, rt_w_, rt_r_,                                 \
                    rt_w_ != 0.0 ? (rt_g_ - rt_w_) / fabs(rt_w_) : rt_g_);                         \
        }                                                                                          \
    } while (0)

/* Runs a test function unless a filter was given on the command line that it does not match. */
#define RT_RUN(fn)                                                                                 \
    do {                                                                                           \
        if (rt_argc_ == 0) {                                                                       \
            rt_argc_ = argc;                                                                       \
            rt_argv_ = argv;                                                                       \
            rt_filter_ = argc > 1 ? argv[1] : NULL;                                                \
        }                                                                                          \
        if (!rt_filter_ || strstr(#fn, rt_filter_)) {                                              \
            int rt_before_ = rt_failures_;                                                         \
            rt_tests_++;                                                                           \
            fn();                                                                                  \
            printf("%-48s %s\n", #fn, rt_failures_ == rt_before_ ? "ok" : "FAILED");               \
            fflush(stdout);                                                                        \
        }                                                                                          \
    } while (0)

/* FNV-1a (64 bit) of n bytes, continuing from h (start with RT_HASH_START): the hash of the
 * determinism tests, bit for bit over the state they claim to cover. */
#define RT_HASH_START 0xcbf29ce484222325ULL
static inline unsigned long long rtHash(unsigned long long h, const void *data, size_t n) {
    const unsigned char *p = data;
    for (size_t i = 0; i < n; i++) {
        h ^= p[i];
        h *= 0x100000001b3ULL;
    }
    return h;
}

static inline int rtFinish(void) {
    (void)rt_argv_;
    printf("%d tests, %d checks: %d passed, %d failed\n", rt_tests_, rt_checks_,
           rt_checks_ - rt_failures_, rt_failures_);
    if (rt_tests_ == 0) {
        fprintf(stderr, "no test matched the filter '%s'\n", rt_filter_ ? rt_filter_ : "");
        return 1;
    }
    return rt_failures_ ? 1 : 0;
}

#endif
