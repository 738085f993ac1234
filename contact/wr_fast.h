/* wr_fast.h - the fast contact evaluation of one wheel on one rail for the time loop: the
 * contact points of wrWheelRailContact (wr_geometry.h) at a fraction of its cost, with the
 * full search inside as the fallback.  Method, cost and measured accuracy: fast.c.
 *
 * What is fast.  The full search evaluates the wheel profile (a closed form or a spline)
 * and the rail's interpolation (with a search of its interval) at every point it samples,
 * and refines each zone's minimum gap by 48 golden-section steps.  wrFastContact runs the
 * same search (same wheel grid, same coarse-to-fine rule, same zones and centroids) on
 * tables made at creation: the wheel profile at every grid point, and the inclined rail's
 * interpolation as one cubic per knot interval reached in O(1).  It evaluates fewer grid
 * points (a bisecting fine pass, and a coarse pass warm-started from a reference pose that
 * skips the points a bound proves far above the contact band), samples the coarse cells that
 * lie wholly inside a contact zone at every 2nd point and estimates their share of the
 * zone's centroid (Simpson and Richardson), and refines each zone's minimum by a few
 * parabolic steps instead of 48 golden-section ones.  The contact points
 * are then made from the exact profiles, as the full search makes them.  The warm start
 * only decides which points need not be evaluated, never a value: the result depends on
 * the pose alone, so repeats are bit-identical whatever was evaluated in between.
 *
 * Fallback: the full search (wrWheelRailContact of the pair held inside) answers instead,
 * and wrFastContactFallbackCount counts it, when the fast path cannot reproduce it:
 * more zones than WR_MAX_CONTACTS (the full search's dropping rule), a zone minimum at
 * the edge of the candidate points (no parabola), or no candidate point at all (then the
 * full search's WR_ENOCONTACT and message).
 *
 * Units SI, frames and the pose: those of wr_geometry.h (wrWheelPose, wrContactSet).
 * Typical use: wrFastContactCreate once per wheel with the arguments of wrWheelRailCreate,
 * then wrFastContactEvaluate every sub-step.  An object holds its workspace: one object
 * must not be evaluated from two threads at once.  Its read-only tables are shared with
 * every live object that made the same ones (the wheels of one profile on one rail; fast.c),
 * which only saves memory and cache: different objects may be evaluated concurrently. */
#ifndef WR_FAST_H
#define WR_FAST_H

#include <stddef.h>

#include "wr_common.h"
#include "wr_geometry.h"
#include "wr_profile.h"
#include "wr_track.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The tables of the fast path.  Fill with wrDefaultFastContactDef(). */
typedef struct wrFastContactDef {
    double railTableStep; /* bucket width of the O(1) lookup of the rail's knot interval, m,
                             1e-6 .. 1e-4 (1e-5: [choice] a fifth of the rail's 50 um
                             resampling, so that a lookup walks at most a knot or two; the
                             table itself is the rail's interpolation, fast.c) */
    int cookie;           /* set by wrDefaultFastContactDef; do not change */
} wrFastContactDef;

/* The default documented above, with the cookie set. */
wrFastContactDef wrDefaultFastContactDef(void);

/* Checks every field; WR_EINVAL names the first bad field and its range. */
wrStatus wrFastContactDefValidate(const wrFastContactDef *def, char *err, size_t errSize);

typedef struct wrFastContact wrFastContact;

/* Creates the fast evaluation of a wheel on a rail: the arguments after fastDef are those of
 * wrWheelRailCreate (its pair is created inside, as the fallback); the profiles are
 * borrowed and must outlive the object (only read).  Errors: WR_EINVAL for a bad fastDef
 * and every error of wrWheelRailCreate; WR_ENOMEM. */
wrStatus wrFastContactCreate(const wrFastContactDef *fastDef, const wrGeometryDef *def,
                             const wrTrack *track, const wrProfile *wheel, const wrProfile *rail,
                             wrSide side, wrFastContact **out, char *err, size_t errSize);

/* Frees the object and its inner pair (not the profiles); NULL is a no-op. */
void wrFastContactDestroy(wrFastContact *fc);

/* The contact points of the wheel at the pose, as wrWheelRailContact gives them (every
 * field of wrContactSet, every frame), to the accuracy stated in fast.c.  Errors, warnings
 * and ranges of wrWheelRailContact.  Does not allocate. */
wrStatus wrFastContactEvaluate(wrFastContact *fc, const wrWheelPose *pose, wrContactSet *out,
                               char *err, size_t errSize);

/* The full-search pair held inside (the fallback; a test's reference).  A search through
 * it counts its warnings in its own counts only. */
wrWheelRail *wrFastContactWheelRail(wrFastContact *fc);

/* How many evaluations the full search answered since creation; -1 for NULL. */
long wrFastContactFallbackCount(const wrFastContact *fc);

/* How many evaluations (fast or fallback) raised warning w since creation; -1 for a NULL
 * object or a w outside [0, WR_WARN_COUNT) (a programmer error). */
long wrFastContactWarningCount(const wrFastContact *fc, wrWarning w);

/* The largest |z| deviation (m) of the rail table from the rail's interpolation, measured at
 * creation at the midpoints and quarter points of every table interval; NaN for NULL. */
double wrFastContactRailTableError(const wrFastContact *fc);

#ifdef __cplusplus
}
#endif
#endif
