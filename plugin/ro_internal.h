/* ro_internal.h - helpers shared by the files of plugin/ (not installed). */
#ifndef RO_INTERNAL_H
#define RO_INTERNAL_H

#include <stddef.h>

#include "railode.h"

/* Writes a printf-style message of at most errSize - 1 characters into err (nothing when err
 * is NULL or errSize is 0).  The one way a plugin function fills the caller's buffer. */
void ro_set_error(char *err, size_t errSize, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
/* RO_OK when v is finite and inside lo..hi (each end open or closed), else RO_EINVAL with
 * "fn: name = v is out of range, expected [lo, hi]" or "fn: name = v is not a finite
 * number". */
roStatus ro_check_range(const char *fn, const char *name, double v, double lo, int loOpen,
                        double hi, int hiOpen, char *err, size_t errSize);

#endif
