/* status.c - names of the plugin's status codes, its error text and range check. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>

#include "ro_internal.h"

const char *roStatusName(roStatus s) {
    switch (s) {
    case RO_OK:
        return "RO_OK";
    case RO_EINVAL:
        return "RO_EINVAL";
    case RO_ESTATE:
        return "RO_ESTATE";
    case RO_ENOMEM:
        return "RO_ENOMEM";
    case RO_EIO:
        return "RO_EIO";
    case RO_EFORMAT:
        return "RO_EFORMAT";
    case RO_ENOCONV:
        return "RO_ENOCONV";
    case RO_ESINGULAR:
        return "RO_ESINGULAR";
    case RO_ENAN:
        return "RO_ENAN";
    case RO_ENOCONTACT:
        return "RO_ENOCONTACT";
    case RO_EUNSTABLE:
        return "RO_EUNSTABLE";
    }
    return "RO_UNKNOWN";
}

void ro_set_error(char *err, size_t errSize, const char *fmt, ...) {
    if (!err || errSize == 0) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, errSize, fmt, ap);
    va_end(ap);
}

roStatus ro_check_range(const char *fn, const char *name, double v, double lo, int loOpen,
                        double hi, int hiOpen, char *err, size_t errSize) {
    const char *sep = fn ? ": " : "";
    if (!fn) fn = "";
    if (!isfinite(v)) {
        ro_set_error(err, errSize, "%s%s%s = %g is not a finite number", fn, sep, name, v);
        return RO_EINVAL;
    }
    int below = loOpen ? !(v > lo) : !(v >= lo);
    int above = hiOpen ? !(v < hi) : !(v <= hi);
    if (below || above) {
        ro_set_error(err, errSize, "%s%s%s = %g is out of range, expected %c%g, %g%c", fn, sep,
                     name, v, loOpen ? '(' : '[', lo, hi, hiOpen ? ')' : ']');
        return RO_EINVAL;
    }
    return RO_OK;
}

const char *roWarningName(roWarning w) {
    switch (w) {
    case RO_WARN_NEAR_WAVE_SPEED:
        return "RO_WARN_NEAR_WAVE_SPEED";
    case RO_WARN_CATENARY_SOLVER:
        return "RO_WARN_CATENARY_SOLVER";
    case RO_WARN_OFF_WIRE:
        return "RO_WARN_OFF_WIRE";
    case RO_WARN_OUTSIDE_WORKING_WIDTH:
        return "RO_WARN_OUTSIDE_WORKING_WIDTH";
    case RO_WARN_CONTACT_SEARCH:
        return "RO_WARN_CONTACT_SEARCH";
    case RO_WARN_CREEP_BEYOND_FRICTION:
        return "RO_WARN_CREEP_BEYOND_FRICTION";
    case RO_WARN_CONTACT_RANGE:
        return "RO_WARN_CONTACT_RANGE";
    case RO_WARN_COUNT:
        break;
    }
    return "RO_WARN_UNKNOWN";
}
