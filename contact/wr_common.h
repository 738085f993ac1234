/* wr_common.h - what every part of the wheel-rail contact library shares: the status
 * codes, the side of a wheel or rail, the warnings and the error-message size.
 *
 * No ODE, no printing.  A function that can fail returns a wrStatus and, when err is not
 * NULL, writes one line of at most errSize - 1 characters into it saying what failed and
 * where (the function, `TypeName.field`, or file:line) and what was expected.
 *
 * Units: SI in every API (m, rad, N, Pa); profile files in mm are converted when read.
 * Frames: the track frame has x forward along the track, y lateral (to the left looking
 * forward), z up.  A profile is given in its own y-z section plane (see wr_profile.h). */
#ifndef WR_COMMON_H
#define WR_COMMON_H

#ifdef __cplusplus
extern "C" {
#endif

#define WR_ERR_MAX 256 /* the recommended size of an error buffer */

/* The statuses the library returns (values as in CONTRIBUTING.md; ESTATE and ESINGULAR are
 * not used by this module). */
typedef enum wrStatus {
    WR_OK = 0,
    WR_EINVAL = 1,    /* an invalid definition, argument or input (the message names it) */
    WR_ENOMEM = 3,    /* allocation failed */
    WR_EIO = 4,       /* a file that cannot be opened or read */
    WR_EFORMAT = 5,   /* a file whose content is malformed or implausible (file and line) */
    WR_ENOCONV = 6,   /* an iteration did not converge in its allowed iterations */
    WR_ENAN = 8,      /* a NaN or infinity appeared in a result */
    WR_ENOCONTACT = 9 /* no contact found where one was required */
} wrStatus;

/* The enum's name as text, e.g. "WR_EFORMAT"; "WR_UNKNOWN" for another value. */
const char *wrStatusName(wrStatus s);

/* The side of a wheel or a rail, usable as the sign it stands for: the left one is at +y
 * of the track frame. */
typedef enum wrSide { WR_SIDE_LEFT = +1, WR_SIDE_RIGHT = -1 } wrSide;

/* Numerical trouble that is not an error.  A call's result carries the bit mask
 * `warnings` (1u << WR_WARN_...) of what it raised; wrWheelRailWarningCount counts them over
 * the life of a wheel-rail pair. */
typedef enum wrWarning {
    WR_WARN_ZONES_DROPPED = 0, /* more contact zones than WR_MAX_CONTACTS: the lowest gaps kept */
    WR_WARN_YAW_BEYOND_SECOND_ORDER, /* |yaw| > WR_YAW_SECOND_ORDER_MAX (0.02 rad): the yaw form of
                                        the contact search loses accuracy (wr_geometry.h) */
    WR_WARN_CREEP_BEYOND_FRICTION,   /* the linear creep theory's |F| exceeds mu N: it does not
                                        saturate, the force is beyond the friction limit */
    WR_WARN_RAIL_TILTED,             /* a loaded rail profile's head is tilted by more than
                                        WR_PROFILE_TILT_MAX: probably a file already canted, which
                                        a track would cant again (wr_profile.h) */
    WR_WARN_COUNT
} wrWarning;

/* The enum's name as text, e.g. "WR_WARN_ZONES_DROPPED"; "WR_WARN_UNKNOWN" otherwise. */
const char *wrWarningName(wrWarning w);

#ifdef __cplusplus
}
#endif
#endif
