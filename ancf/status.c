/* status.c - names of the status codes and warnings, and the one error-text helper and
 * range checks every file of ancf/ uses (ancf_internal.h). */
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "ancf_internal.h"

const char *ancfStatusName(ancfStatus s) {
    switch (s) {
    case ANCF_OK:
        return "ANCF_OK";
    case ANCF_EINVAL:
        return "ANCF_EINVAL";
    case ANCF_ESTATE:
        return "ANCF_ESTATE";
    case ANCF_ENOMEM:
        return "ANCF_ENOMEM";
    case ANCF_ENOCONV:
        return "ANCF_ENOCONV";
    case ANCF_ESINGULAR:
        return "ANCF_ESINGULAR";
    case ANCF_ENAN:
        return "ANCF_ENAN";
    }
    return "ANCF_UNKNOWN";
}

const char *ancfWarningName(ancfWarning w) {
    switch (w) {
    case ANCF_WARN_NEWTON_SLOW:
        return "ANCF_WARN_NEWTON_SLOW";
    case ANCF_WARN_NEWTON_STAGNATED:
        return "ANCF_WARN_NEWTON_STAGNATED";
    case ANCF_WARN_ACTIVE_SET:
        return "ANCF_WARN_ACTIVE_SET";
    case ANCF_WARN_COUNT:
        break;
    }
    return "ANCF_WARN_UNKNOWN";
}

void ancf_set_error(char *err, size_t errSize, const char *fmt, ...) {
    if (!err || errSize == 0) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, errSize, fmt, ap);
    va_end(ap);
}

void ancf_prefix_error(char *err, size_t errSize, const char *prefix) {
    if (!err || errSize == 0) return;
    /* in place, whatever errSize: the callee's message moves right by the prefix's length
     * (cut at the buffer's end), then the prefix goes in front */
    size_t p = strlen(prefix), len = strnlen(err, errSize - 1);
    if (p >= errSize - 1) {
        ancf_set_error(err, errSize, "%s", prefix);
        return;
    }
    if (len > errSize - 1 - p) len = errSize - 1 - p;
    memmove(err + p, err, len);
    memcpy(err, prefix, p);
    err[p + len] = '\0';
}

/* "ctx: field" or "field" at the start of a message. */
static void subject(char *buf, size_t n, const char *ctx, const char *field) {
    if (ctx && ctx[0])
        snprintf(buf, n, "%s: %s", ctx, field);
    else
        snprintf(buf, n, "%s", field);
}

ancfStatus ancf_check_range(const char *ctx, const char *field, double v, double lo, int loOpen,
                            double hi, int hiOpen, char *err, size_t errSize) {
    char who[160];
    if (!isfinite(v)) {
        subject(who, sizeof who, ctx, field);
        ancf_set_error(err, errSize, "%s = %g is not a finite number", who, v);
        return ANCF_EINVAL;
    }
    int below = loOpen ? !(v > lo) : !(v >= lo);
    int above = hiOpen ? !(v < hi) : !(v <= hi);
    if (below || above) {
        subject(who, sizeof who, ctx, field);
        ancf_set_error(err, errSize, "%s = %g is out of range, expected %c%g, %g%c", who, v,
                       loOpen ? '(' : '[', lo, hi, hiOpen ? ')' : ']');
        return ANCF_EINVAL;
    }
    return ANCF_OK;
}

ancfStatus ancf_check_int(const char *ctx, const char *field, long v, long lo, long hi, char *err,
                          size_t errSize) {
    if (v < lo || v > hi) {
        char who[160];
        subject(who, sizeof who, ctx, field);
        if (hi == LONG_MAX)
            ancf_set_error(err, errSize, "%s = %ld is out of range, expected [%ld, inf)", who, v,
                           lo);
        else
            ancf_set_error(err, errSize, "%s = %ld is out of range, expected [%ld, %ld]", who, v,
                           lo, hi);
        return ANCF_EINVAL;
    }
    return ANCF_OK;
}

ancfStatus ancf_check_def(const void *def, int cookie, const char *fn, const char *type, char *err,
                          size_t errSize) {
    /* the Default function's name: "ancfWireDef" -> "ancfDefaultWireDef()" */
    const char *rest = strncmp(type, "ancf", 4) == 0 ? type + 4 : type;
    if (!def) {
        ancf_set_error(err, errSize, "%s: the %s is NULL (make one with ancfDefault%s())", fn, type,
                       rest);
        return ANCF_EINVAL;
    }
    if (cookie != ANCF_DEF_COOKIE) {
        ancf_set_error(err, errSize, "%s: the %s was not made by ancfDefault%s()", fn, type, rest);
        return ANCF_EINVAL;
    }
    return ANCF_OK;
}
