/* wr_internal.h - helpers shared by the files of contact/ (not part of the public API). */
#ifndef WR_INTERNAL_H
#define WR_INTERNAL_H

#include "wr_common.h"
#include "wr_creep.h"
#include "wr_profile.h"

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include <gsl/gsl_interp.h>

/* Writes a printf-style message of at most errSize - 1 characters into err (nothing when
 * err is NULL or errSize is 0). */
void wr_set_error(char *err, size_t errSize, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* Text files (profile_io.c, irregularity.c), one way to open them.  wr_open_text opens path
 * for reading and checks that it is a text file with content; what names the file's kind
 * ("a profile file"), form what its lines should hold (for the empty-file message).
 * WR_EIO: "PATH: is a directory, expected WHAT", "PATH: cannot open (REASON)";
 * WR_EFORMAT: "PATH:LINE: not WHAT: it holds binary data (byte 0xNN), expected text" (a
 * control character other than tab, line feed, carriage return, vertical tab and form
 * feed; NUL included), "PATH: empty file, expected FORM" (no byte at all: a zero-byte file,
 * /dev/null).  On WR_OK *f is open at its start (the caller closes it); else *f is NULL. */
wrStatus wr_open_text(const char *path, const char *what, const char *form, FILE **f, char *err,
                      size_t errSize);

/* The length units of the text files (a SIMPACK units.len, a "# units:" line): mm, cm, dm,
 * m and in.  wr_length_unit: 1 and *perMetre (file units per metre) for a known name, else
 * 0.  WR_LENGTH_UNITS is the list for messages. */
#define WR_LENGTH_UNITS "mm, cm, dm, m or in"
int wr_length_unit(const char *name, double *perMetre);

/* A comment's text (from its first mark on, e.g. "# units: mm"): the marks '#' and '!' and
 * blanks are skipped, then "units", blanks, ':' or '=' and the unit's name.  1 and
 * *perMetre for a known unit; 0 for an ordinary comment (nothing written); -1 for a units
 * line naming no or an unknown unit, with the message
 *     "PATH:LINE: unknown length unit 'NAME' in the units line, expected mm, cm, dm, m or in". */
int wr_units_comment(const char *comment, const char *path, int line, double *perMetre, char *err,
                     size_t errSize);

/* Ends of a range for wr_check_range. */
#define WR_CLOSED 0
#define WR_OPEN 1

/* 1 when v is finite and inside the range; else 0 and one of the messages
 *   "NAME = V is out of range, expected [LO, HI]"   (brackets: closed/open ends)
 *   "NAME = nan is not a finite number".
 * name is `TypeName.field` or `function: argument`. */
int wr_range_error(const char *name, double v, double lo, int loEnd, double hi, int hiEnd,
                   char *err, size_t errSize);
/* Inline: the time loop checks every pose and contact this way, and the test of a value
 * inside its range is two comparisons (a NaN fails both; an infinity fails one end unless
 * that end is infinite and open, where the out-of-line part says it is not finite); the
 * message is written out of line. */
static inline int wr_check_range(const char *name, double v, double lo, int loEnd, double hi,
                                 int hiEnd, char *err, size_t errSize) {
    int okLo = loEnd == WR_OPEN ? v > lo : v >= lo;
    int okHi = hiEnd == WR_OPEN ? v < hi : v <= hi;
    if (okLo && okHi && v - v == 0.0) return 1;
    return wr_range_error(name, v, lo, loEnd, hi, hiEnd, err, errSize);
}
/* The same for an int, closed ends. */
int wr_check_int(const char *name, int v, int lo, int hi, char *err, size_t errSize);

/* 1 when the def's cookie (NULL: the def pointer is NULL) equals magic; else 0 and
 * "TypeName was not made by DefaultName()" (or "TypeName is NULL, ..."). */
int wr_check_cookie(const int *cookie, int magic, const char *typeName, const char *defaultName,
                    char *err, size_t errSize);

/* The cookie of wrCreepDef (creep.c, fastsim.c, polach.c). */
#define WR_CREEP_DEF_MAGIC 0x43524550 /* "CREP" */

/* Creep kernels shared by creep.c, polach.c and fastsim.c.  Unchecked: the caller has run
 * wrCreepDefValidate / wrCreepageValidate on def and c with the kernel's method, checked r
 * (and slipMap's size), and looked up k = wrKalkerCoefficients(a/b, nu) once.  Forces in
 * the rolling frame. */
void wr_creep_linear_kernel(const wrCreepDef *def, const wrCreepage *c, const wrKalkerCoeffs *k,
                            wrCreepResult *r);
void wr_creep_she_kernel(const wrCreepDef *def, const wrCreepage *c, const wrKalkerCoeffs *k,
                         wrCreepResult *r);
wrStatus wr_creep_polach_kernel(const wrCreepDef *def, const wrCreepage *c, const wrKalkerCoeffs *k,
                                wrCreepResult *r, char *err, size_t errSize);
wrStatus wr_creep_fastsim_kernel(const wrCreepDef *def, const wrCreepage *c,
                                 const wrKalkerCoeffs *k, wrCreepResult *r, unsigned char *slipMap,
                                 char *err, size_t errSize);
/* The checks every per-method public function (wrCreepLinear, _Fastsim, _Polach, _She)
 * starts with: the def's cookie, the def with method m's fields (whatever def->method says),
 * the creepage, r non-NULL ("FN: the result pointer is NULL"), then the one table look-up
 * into *k. */
wrStatus wr_creep_prepare(const char *fn, wrCreepMethod m, const wrCreepDef *d, const wrCreepage *c,
                          wrCreepResult *r, wrKalkerCoeffs *k, char *err, size_t errSize);
/* WR_EINVAL with the message "FN: slipMapSize = ... is out of range, expected [nx*ny = ..,
 * inf)" unless slipMapSize >= nx*ny of def (slipMap non-NULL); fn is the public function. */
wrStatus wr_fastsim_check_map(const char *fn, const wrCreepDef *def, size_t slipMapSize, char *err,
                              size_t errSize);

/* profile.c, for profile_io.c.  wr_profile_set_name names a loaded profile after its file.
 * wr_profile_spline_def_check: 1 when d is made by wrDefaultProfileSplineDef with minSpacing
 * in range; else 0 and the message names typeName ("wrProfileSplineDef" or
 * "wrProfileFileDef.spline") and the field.  wr_profile_from_points: wrProfileCreateFromPoints
 * on a checked def, its messages starting with who (the function, or the file); WR_EINVAL
 * for bad points (kind, n, non-finite, non-monotonic, too few left after the minSpacing
 * thinning, a spline that cannot be built), WR_ENOMEM. */
#define WR_PROFILE_DEF_MAGIC 0x5052464c /* "PRFL", the cookie of wrProfileSplineDef */
void wr_profile_set_name(wrProfile *p, const char *name);
void wr_profile_add_warning(wrProfile *p, wrWarning w); /* sets its bit of wrProfileGetWarnings */
/* z, dz and d2z (may be NULL) of wrProfileEval at y, bit-identical, without its curvature
 * (where the fast contact needs no curvature: it saves the pow of 1/(1 + z'^2)^1.5). */
void wr_profile_eval_z(const wrProfile *p, double y, double *z, double *dz, double *d2z);
int wr_profile_spline_def_check(const wrProfileSplineDef *d, const char *typeName, char *err,
                                size_t errSize);
wrStatus wr_profile_from_points(const char *who, const wrProfileSplineDef *def, wrProfileKind kind,
                                const double *y, const double *z, size_t n, wrProfile **out,
                                char *err, size_t errSize);

/* profile.c, for profile.c and geometry.c: the interpolation of a function z(y) through n >= 4
 * points (y strictly increasing), the one rule of wr_profile.h ("Point profiles"): a natural
 * cubic spline, unless on some interval it leaves the band [min, max] of that interval's two
 * end values by more than h^2 / (8 WR_INTERP_RADIUS_MIN) (h the interval's length: what a
 * circle of that radius bulges over its chord), in which case Steffen's monotone
 * interpolation of the same points.  *out receives the gsl_interp (free with
 * gsl_interp_free); *steffen (may be NULL) is 1 when the fallback was taken.  Returns a GSL
 * status (GSL_SUCCESS, GSL_ENOMEM, GSL_EINVAL). */
#define WR_INTERP_RADIUS_MIN 1e-3 /* m */
int wr_interp_build(const double *y, const double *z, size_t n, gsl_interp **out, int *steffen);

/* The section of a tilted rail (track.c; used by geometry.c and wrTrackRailGaugeOffset): the rail
 * profile sampled at u = u0 + k step (the last sample at u1), each point turned by the signed
 * inclination side * inclination toward the track centre,
 *     y = side u cos(b) + w sin(b),  z = side u sin(b) - w cos(b)   (w the profile's depth),
 * and stored ascending in y (the right rail's samples reversed, so that it is the left one's
 * exact mirror).  Then the top (the highest sample, refined by golden section on the exact
 * profile), the longest run [lo, hi] of strictly increasing y through it (steep ends may
 * fold), and the gauge point: from the top toward the track centre to the first sample
 * gaugeDepth below the top, refined by bisection.  At least 8 samples are needed.  Errors,
 * prefixed by fn: WR_EINVAL (too short a profile, no gauge point), WR_ENOMEM. */
typedef struct wrRailSection {
    size_t n;           /* samples */
    double *u, *y, *z;  /* n each (malloc; wr_rail_section_free), ascending in y */
    size_t top, lo, hi; /* highest sample, the monotonic run */
    double yTop, zTop;  /* the refined top */
    double yGauge;      /* the refined gauge point's y (its z is zTop - gaugeDepth) */
} wrRailSection;

wrStatus wr_rail_section(const char *fn, const wrProfile *rail, wrSide side, double inclination,
                         double step, double gaugeDepth, wrRailSection *out, char *err,
                         size_t errSize);
void wr_rail_section_free(wrRailSection *sec);

/* Test-only (tests include this header).  Read-only view of Kalker's embedded table E.3
 * (kalker.c): *rows = 19, each row of 14 doubles in the column order of
 * kalker_coefficients.csv without the case column: g, a/b, C11 (nu = 0, 0.25, 0.5), C22 (..),
 * C23 (..), C33 (..).  Rows run from a/b = 0.1 to 10. */
const double *wr_kalker_table(int *rows);
/* The irregularity generator's random numbers: splitmix64 (Steele, Lea & Flood, OOPSLA
 * 2014), pure 64-bit integer arithmetic, so the stream is the same on every machine.
 * Advances *state and returns the next output; 0 for a NULL state.  Channel c of a track
 * with seed S uses the stream started at S ^ (0xD1B54A32D192ED03 * (c + 1)), one uniform
 * phase 2 pi u per harmonic, u = (output >> 11) * 2^-53, harmonics in increasing
 * wavenumber. */
uint64_t wr_irregularity_random(uint64_t *state);

#endif
