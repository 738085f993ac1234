/* ro_status.h - the status vocabulary of the plugin (railode.h includes it, and so do the
 * headers railode.h gathers: ro_strip.h, ro_stats.h). */
#ifndef RO_STATUS_H
#define RO_STATUS_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#define RO_ERR_MAX 256 /* recommended size of the caller's error buffer */

/* Status of a fallible call: the whole vocabulary of CONTRIBUTING.md, the same values as
 * ancfStatus and wrStatus, so a status of either library passes through unchanged. */
typedef enum roStatus {
    RO_OK = 0,
    RO_EINVAL = 1,     /* an invalid definition, argument or input value (the message names it) */
    RO_ESTATE = 2,     /* a call out of order */
    RO_ENOMEM = 3,     /* allocation failed */
    RO_EIO = 4,        /* a file cannot be opened or read */
    RO_EFORMAT = 5,    /* a file's content is malformed or implausible (file and line named) */
    RO_ENOCONV = 6,    /* an iterative solve did not converge in its allowed iterations */
    RO_ESINGULAR = 7,  /* a matrix is singular or not positive definite */
    RO_ENAN = 8,       /* a NaN or infinity appeared in a state or result */
    RO_ENOCONTACT = 9, /* no contact where one was required */
    RO_EUNSTABLE = 10  /* the motion left its valid range: a contact penetration running away,
                          a car body rolled over (the message names the body and the likely
                          cause) */
} roStatus;

/* The enum's name as text, e.g. "RO_EINVAL" ("RO_UNKNOWN" for a value outside the enum). */
const char *roStatusName(roStatus s);

/* Library version, "major.minor.patch". */
const char *roVersion(void);

#ifdef __cplusplus
}
#endif
#endif
