/* wr_profile.h - wheel and rail profiles: the analytic S1002 wheel (EN 13715) and 60E1
 * rail head (EN 13674-1), profiles read from SIMPACK .prw/.prr or plain two-column files,
 * and profiles made from points.  A profile gives its height, slope and curvature anywhere
 * in its range.
 *
 * Profile section coordinates (one convention for wheels and rails, SIMPACK's):
 *   y  lateral, m, positive toward the FIELD side (away from the track centre), so that one
 *      profile serves the left and the right wheel or rail.  The flange of a wheel and the
 *      gauge face of a rail are at negative y.
 *        wheel: y = 0 at the taping line (S1002: 70 mm from the flange back, at y = -0.070)
 *        rail:  y = 0 on the head's centre line (60E1: the crown's R300 axis)
 *   z  vertical, m, positive DOWNWARD (toward the rail foot, away from the wheel's axle):
 *        wheel: z = radius increment, so the wheel radius at y is r0 + z(y)
 *               (S1002: z = F(S), 0 at the taping line, +28 mm at the flange tip)
 *        rail:  z = depth below the top of the untilted rail (0 at the crown, > 0 below)
 * Curvature (wrProfilePoint.curvature) is the profile's curvature in this plane seen from
 * the other body: convex positive, concave negative (a rail crown of radius 300 mm gives
 * +3.33 1/m; a flange root is concave, negative).  It follows from z'' as
 *   wheel: kappa = -z'' / (1 + z'^2)^1.5,   rail: kappa = +z'' / (1 + z'^2)^1.5.
 *
 * Analytic profiles are evaluated from their closed forms (exact slope and curvature).
 * Point profiles (files, wrProfileCreateFromPoints) interpolate the points after removing
 * points closer than minSpacing to the previous kept point: a natural cubic spline (GSL
 * cspline) when on every interval it stays within the band of the interval's two end values
 * but for the bulge of a curve of radius 1 mm (h^2/8 mm for an interval of h), else, for the
 * whole profile, Steffen's monotone interpolation (GSL steffen: no value between two points
 * beyond theirs, extrema only at points), which is C1 only; a Steffen profile reports as
 * d2z (and curvature) the points' second divided differences interpolated linearly, which are
 * continuous and as accurate as the spline's, rather than Steffen's own z'', which jumps at
 * the points (accuracy of each in profile.c).  So no interpolated
 * spike is possible, whatever the later inclination (the contact search's resampled inclined
 * rail follows the same rule, wr_geometry.h).  No further smoothing is applied, so noise in
 * the last digit of a file shows in the curvature (about 0.1 1/m for 1e-6 mm noise at 0.1 mm
 * spacing).
 *
 * A profile is immutable after creation; evaluation does not allocate and may be called
 * from several threads at once. */
#ifndef WR_PROFILE_H
#define WR_PROFILE_H

#include <stddef.h>

#include "wr_common.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum wrProfileKind {
    WR_PROFILE_WHEEL = 0,
    WR_PROFILE_RAIL = 1,
    WR_PROFILE_KIND_FROM_FILE = 2 /* only for wrProfileFileDef.kind: take it from the header */
} wrProfileKind;

typedef struct wrProfile wrProfile;

/* The value of a profile at one lateral position. */
typedef struct wrProfilePoint {
    double z;         /* vertical coordinate, m, positive down (see above) */
    double dz;        /* slope dz/dy, - */
    double d2z;       /* second derivative d2z/dy2, 1/m */
    double curvature; /* curvature, 1/m, convex positive (see above) */
    int inside;       /* 1 when y is inside the profile's range, 0 outside (then the other
                         fields hold the nearest end's value continued linearly, d2z = 0) */
} wrProfilePoint;

/* The analytic S1002 wheel of EN 13715 (sections A to H of wheel_rail.md, S in mm from
 * the taping line), y in [-0.070, 0.060] m.  At y = -0.070 (the flange back, section H)
 * the slope is infinite; the evaluation caps |dz| at 1e6 there. */
wrStatus wrProfileCreateS1002(wrProfile **out, char *err, size_t errSize);

/* The analytic 60E1 rail head of EN 13674-1, untilted: crown R300 (centre 300 mm below the
 * top) up to |y| = 10.228 mm, R80 up to |y| = 26.0265 mm, R13 down to the tangent with the
 * 1:20 head side, the side continued down to 35 mm below the top (|y| <= 37.04 mm).
 * Head width 72 mm at the R13-side tangent.  Symmetric about y = 0. */
wrStatus wrProfileCreate60E1(wrProfile **out, char *err, size_t errSize);

/* How a point profile is built. */
typedef struct wrProfileSplineDef {
    double minSpacing; /* points closer than this in y to the previous kept point are dropped,
                          m, 0 .. 1e-3 (1e-5 m = 0.01 mm: keeps every point of the usual
                          0.1-0.4 mm files, drops near-duplicates of steep ends) */
    int cookie;        /* set by wrDefaultProfileSplineDef; do not change */
} wrProfileSplineDef;

/* The defaults documented above, with the cookie set. */
wrProfileSplineDef wrDefaultProfileSplineDef(void);

/* Makes a profile of the given kind (WHEEL or RAIL) from n >= 4 points (y[i], z[i]) in
 * the section coordinates above (m).  y must be strictly monotonic (ascending or
 * descending; descending data are reversed).  def is made by wrDefaultProfileSplineDef.
 * Errors: WR_EINVAL for a bad def or kind, n < 4, a non-finite value or non-monotonic y (the
 * message names the index). */
wrStatus wrProfileCreateFromPoints(const wrProfileSplineDef *def, wrProfileKind kind,
                                   const double *y, const double *z, size_t n, wrProfile **out,
                                   char *err, size_t errSize);

/* Plausible size of a loaded profile (wrProfileLoad, after the unit conversion), m: the
 * lateral extent of a wheel or rail profile and the height range (max z - min z).  A wheel
 * tread with its flange is ~0.13 m wide and ~0.035 m high (S1002), a rail head ~0.07 m wide
 * (a whole rail section 0.15 m wide and 0.17 m high); a wrong length unit scales these by
 * 10 (cm), 25.4 (in) or 1000 (m over mm data), or by 1/1000 (mm over m data).  Every profile
 * file of tests/data lies inside (a modelling choice). */
#define WR_PROFILE_WIDTH_MIN 0.01
#define WR_PROFILE_WIDTH_MAX 0.25
#define WR_PROFILE_WHEEL_HEIGHT_MAX 0.1
#define WR_PROFILE_RAIL_HEIGHT_MAX 0.25

/* How wrProfileLoad interprets a file. */
typedef struct wrProfileFileDef {
    wrProfileKind kind;        /* WHEEL, RAIL, or KIND_FROM_FILE (default): the SIMPACK header's
                                  `type` (0 = rail, 1 = wheel); required for plain files */
    double lengthScale;        /* metres per file length unit when the file does not say, > 0
                                  (1e-3: millimetres, what practitioners' files use).  A SIMPACK
                                  units.len.f or units.len, or a plain file's "# units: mm" line,
                                  overrides it. */
    int mirrorY;               /* 1: y -> -y after the file's own transformations (0) */
    int mirrorZ;               /* 1: z -> -z after the file's own transformations (0) */
    double railCant;           /* the inclination a rail file already has, rad, [-0.1, 0.1]
                                  (0: untilted, as the convention above expects): > 0 when
                                  canted toward the track centre like a track's
                                  railInclination (1:40 = atan(1/40) = 0.025).  The points are
                                  turned back by it after the mirrors (y' = y cos c - z sin c,
                                  z' = y sin c + z cos c), so that a track cants the rail once.
                                  Must be 0 for a wheel. */
    wrProfileSplineDef spline; /* spline building (wrDefaultProfileSplineDef()) */
    int cookie;                /* set by wrDefaultProfileFileDef; do not change */
} wrProfileFileDef;

/* The defaults documented above (kind from the file, mm), with the cookie set. */
wrProfileFileDef wrDefaultProfileFileDef(void);

/* Reads a profile file.  Two formats, told apart by content:
 *  - SIMPACK .prw/.prr: `header.begin ... header.end`, `spline.begin ... spline.end` with
 *    `key = value` lines and the points between `point.begin` and `point.end`, each line
 *    "y z [weight]"; `!` starts a comment.  Honoured keys, applied in SIMPACK's numbered
 *    order to the file values: shift.y, shift.z (2), rotate (3, about x, y' = y cos a -
 *    z sin a, z' = y sin a + z cos a, a in units.ang.f per rad), bound.y.min/max and
 *    bound.z.min/max (4, only when min < max), mirror.y, mirror.z (5), inversion (6: the
 *    point order), units.len.f (7: file units per metre) or units.len ('mm', 'cm', 'dm',
 *    'm', 'in'), point.dist.min (as minSpacing when larger; 0 .. 1e-3 m).  approx.smooth
 *    must be 0 (no smoothing spline is implemented: a nonzero value is an error).
 *  - plain: lines "y z" (further columns ignored), comments after `#` or `!`, blank lines
 *    skipped, an optional line "# units: mm" (or "# units = mm"; the units mm, cm, dm, m,
 *    in, as in wrIrregularityLoad); the def's kind is required.
 * After the transformations the points must follow the convention above (y toward the
 * field side, z down); use mirrorY/mirrorZ for files that differ.  Runs of equal y (the
 * vertical sides of some rail files) are collapsed to the point the other body sees (the
 * smallest z of a rail, the largest of a wheel).
 * Errors: WR_EINVAL for a bad def (def.spline included; checked before the file is
 * opened) or a nonzero railCant for a wheel (said by def.kind or by the file's header), WR_EIO
 * (cannot open, a directory, a read error), WR_EFORMAT naming the file and, where there is one, the
 * line (an empty file, binary data, no points, a non-number, NaN or infinity, fewer than two
 * columns, non-monotonic y, unknown units, bad header value, a point.dist.min out of range, a
 * header type contradicting def.kind, a SIMPACK block without its .end (a truncated file), a
 * profile whose size is implausible for its kind (WR_PROFILE_WIDTH_MIN .. _MAX, *_HEIGHT_MAX: a
 * wrong unit), fewer than 4 points left after removing those closer than minSpacing).  Warnings:
 * WR_WARN_RAIL_TILTED (below). */
wrStatus wrProfileLoad(const char *path, const wrProfileFileDef *def, wrProfile **out, char *err,
                       size_t errSize);

/* A rail file that is already canted (MBench_UIC60_v3.prr says so in its comment) would be
 * canted a second time by the track.  wrProfileLoad therefore estimates the tilt of every
 * rail it loads (wrProfileRailTilt, after def.railCant) and raises WR_WARN_RAIL_TILTED
 * (wrProfileGetWarnings) when it exceeds WR_PROFILE_TILT_MAX; it is a warning, not an error,
 * because an asymmetric (worn) head is tilted too.  A caller either turns the file back with
 * def.railCant or decides to use it as it is (conicity: --rail-cant).  The comment of a
 * file is not parsed for words such as "canted": the geometry decides.
 * WR_PROFILE_TILT_MAX: 0.01 rad, between an untilted head (60E1: 0; uic60_true.prr:
 * < 1e-3) and the smallest cant in use (1:60 = 0.0167). */
#define WR_PROFILE_TILT_MAX 0.01

/* The tilt of a rail profile's head estimated from its shape, rad, > 0 when canted toward the
 * track centre (as railInclination and railCant): minus the slope of the chord 2 mm either
 * side of the head's centre line, the centre line being the midpoint of the first points
 * 14 mm below the highest point on either side of it (an untilted symmetric head: 0; a
 * head turned by c: about c).  NaN for a wheel or a head without both points at 14 mm. */
double wrProfileRailTilt(const wrProfile *p);

/* The bit mask (1u << WR_WARN_...) of the warnings raised when the profile was made:
 * WR_WARN_RAIL_TILTED by wrProfileLoad (above); 0 for the analytic and point profiles. */
unsigned wrProfileGetWarnings(const wrProfile *p);

/* Frees a profile; NULL is a no-op. */
void wrProfileDestroy(wrProfile *p);

/* WR_PROFILE_WHEEL or WR_PROFILE_RAIL. */
wrProfileKind wrProfileGetKind(const wrProfile *p);

/* The lateral range [yMin, yMax] in m on which the profile is defined. */
void wrProfileGetRange(const wrProfile *p, double *yMin, double *yMax);

/* A short name: "S1002", "60E1", the file's base name or "points". */
const char *wrProfileGetName(const wrProfile *p);

/* Evaluates the profile at y (m) into *out; out->inside says whether y is inside the range
 * (outside: the nearest end's value continued linearly, with d2z = 0). */
void wrProfileEval(const wrProfile *p, double y, wrProfilePoint *out);

/* The vertical coordinate z(y) alone (m), the nearest end's value continued linearly
 * outside the range. */
double wrProfileZ(const wrProfile *p, double y);

#ifdef __cplusplus
}
#endif
#endif
