/* railode.h - the ODE glue of railode: the front door of plugin/.
 *
 * This module couples ODE's rigid bodies (vehicle, pantograph) with the ANCF catenary
 * (ancf.h) and the wheel-rail contact library (wr_*.h).  Names carry the prefix ro.
 * Units SI throughout; the world frame has x along the track, y to the left, z up.
 *
 * It follows CONTRIBUTING.md like the two libraries: a fallible call returns an roStatus and
 * ends with (char *err, size_t errSize), a caller-owned buffer (may be NULL) that receives
 * one line naming what failed; RO_ERR_MAX is the recommended size. */
#ifndef RAILODE_H
#define RAILODE_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#define RO_ERR_MAX 256 /* recommended size of the caller's error buffer */

/* Status of a fallible call: the whole vocabulary of CONTRIBUTING.md, the same values as
 * ancfStatus and wrStatus, so a status of either library passes through unchanged. */
typedef enum roStatus {
    RO_OK = 0,
    RO_EINVAL = 1,    /* an invalid definition, argument or input value (the message names it) */
    RO_ESTATE = 2,    /* a call out of order */
    RO_ENOMEM = 3,    /* allocation failed */
    RO_EIO = 4,       /* a file cannot be opened or read */
    RO_EFORMAT = 5,   /* a file's content is malformed or implausible (file and line named) */
    RO_ENOCONV = 6,   /* an iterative solve did not converge in its allowed iterations */
    RO_ESINGULAR = 7, /* a matrix is singular or not positive definite */
    RO_ENAN = 8,      /* a NaN or infinity appeared in a state or result */
    RO_ENOCONTACT = 9 /* no contact where one was required */
} roStatus;

/* The enum's name as text, e.g. "RO_EINVAL" ("RO_UNKNOWN" for a value outside the enum). */
const char *roStatusName(roStatus s);

/* Library version, "major.minor.patch". */
const char *roVersion(void);

/* Maps a spring k [N/m], [0, inf), and damper c [N s/m], [0, inf), acting over an ODE step
 * h [s], (0, inf), onto ODE's constraint softness: ERP = h k / (h k + c), CFM = 1 / (h k + c)
 * (ODE manual, "Joint error and the error reduction parameter").  erp and cfm (either may
 * be NULL) are written on success only.  RO_EINVAL names the bad argument, or says that
 * k = c = 0 (a free joint, which no softness represents). */
roStatus roSoftnessFromSpringDamper(double h, double k, double c, double *erp, double *cfm,
                                    char *err, size_t errSize);

#ifdef __cplusplus
}
#endif
#endif
