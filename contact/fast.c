/* fast.c - the fast contact evaluation of one wheel on one rail (wr_fast.h).
 *
 * The method is the full search of geometry.c (wrWheelRailContact) step by step, with
 * every expensive evaluation replaced by a table lookup or removed:
 *  1. Wheel: the grid s_i = sMin + i searchStep is that of the full search (same
 *     expression), and the wheel profile (z, z') is evaluated there once, at creation, so
 *     that a grid gap costs a few multiplications for the pose (roll, second-order yaw
 *     form, both as geometry.c's wheelPoint) instead of a profile evaluation.  The grid
 *     gaps' wheel part is then bit-identical to the full search's.
 *  2. Rail: the inclined rail of the inner wrWheelRail (a cubic spline or Steffen's
 *     interpolation of its 50 um resampling, evaluated by GSL with a search of its interval)
 *     has its knots recomputed here by the same wr_rail_section and the same shift into the
 *     rail frame (bit-identical knots and range), and each knot interval gets the cubic
 *     Hermite polynomial of the values and slopes at its ends (wrWheelRailRailHeight): that
 *     IS the interpolation there (a C1 piecewise cubic with these knots), to rounding.  A
 *     uniform bucket grid (railTableStep) gives a Y its interval in O(1).  The deviation,
 *     measured at creation at every interval's quarter points (wrFastContactRailTableError),
 *     is 3.5e-18 m on 60E1 and on MBench_UIC60 (test_fast_contact).
 *  3. The coarse-to-fine rule, the band level T, the zones (runs of g < T) and their
 *     centroids are those of geometry.c, and so is every grid gap below T, but fewer points
 *     are evaluated:
 *   a. a coarse cell that geometry.c would fill (its lower end within coarseMargin of T_c)
 *     is filled only when a local bound on the dip of the gap inside it, from the wheel's
 *     max |z'|, |z''| over the cell and the rail's max |slope|, |z''| under it (cellDip), also
 *     lets it reach T_c; inside it the points are found by bisection: the midpoint is
 *     evaluated and a half is bisected in turn only when its gap may dip below T_c, the
 *     dip bound scaling with the square of the length (and linearly for its yaw-kink part).
 *     So every point below T_c is evaluated, as in geometry.c (whose coarseMargin, 2e-4 m
 *     for |g''| <= 2500 1/m, is the flange's bound: on the tread the local bound is ~1e-6 m
 *     and the 40 mm of cells geometry.c fills around a loaded tread contact shrink to the
 *     zone); a cell whose ends lie below T_c by more than its dip bound is filled directly;
 *     the cells' bounds are computed once per reference pose (b), over the rail span widened
 *     by the largest move the reference allows; the zones' bounding neighbours are
 *     evaluated on demand;
 *   b. the coarse pass is warm-started: the coarse gaps g_ref at a reference pose (the last
 *     full coarse pass) bound the new ones, |dg| <= |dZ| + S |dY|, with |dY|, |dZ| bounded
 *     from the pose change by the lever arms of wheelPoint (|a| + |b| for roll, the yaw
 *     terms) and S the largest |slope| of the rail over [Y_ref - |dY|, Y_ref + |dY|]
 *     (per 0.5 mm block, from the cubics' exact derivative extrema).  A coarse point whose
 *     bound keeps it above T_c(upper bound) + coarseMargin is not evaluated: it cannot be
 *     the coarse minimum nor make a cell needed, so T_c and the fine cells are geometry.c's.
 *     The reference is refreshed when the pose has moved by WARM_MAX_MOVE (0.5 mm).  At
 *     the refresh the coarse points that no warm pass of that reference can need (their
 *     bound clears the largest threshold the reference allows) are dropped from a check
 *     list, the points whose gap is HUGE_VAL throughout (non-candidates, candidates off
 *     the rail by more than 2 WARM_MAX_MOVE) go to a list stored without evaluation, and
 *     the fine pass walks only the cells that can be needed; a warm pass whose threshold
 *     exceeds that bound runs over every point, as before (coarsePass);
 *   b'. in a pass that uses the lists, a point's threshold is T_c(upper bound) plus the
 *     larger dip bound of its two cells (a, both at the reference, <= coarseMargin and
 *     ~1e-6 m on the tread) rather than plus coarseMargin: a point it skips lies at least
 *     that dip above T_c, so neither of its cells is needed through it (a's rule: a cell is
 *     needed when its lower end dips below T_c by the cell's bound), and a cell with one such
 *     end is needed exactly when its other end dips below T_c or is a non-candidate (then the
 *     skipped end is evaluated, as before).  The same cells, zones and values: the results
 *     are bit-identical; the coarse points evaluated per evaluation fell from 45.8 to 34.0
 *     (bench_vehicle, 250 km/h on irregular track), the rest being within the reference's
 *     move bound of the threshold;
 *   c. a coarse cell whose gap lies wholly below Tlo <= T (Tlo = contactBand, or T_c when
 *     the coarse minimum overlaps; by its dip bound, as in a) is inside the zone whatever
 *     the final T: its interior values only enter the centroid's sums, the fine-grid
 *     trapezoid sums of f = T - g and of s f.  It is evaluated at its midpoint, and where
 *     the gap is not quadratic at that spacing (|4th difference| of the midpoints and ends
 *     of it and its neighbours > STRIDE_D4 = 1e-8 m) also at every SAMPLE_STRIDE-th point
 *     (3 of its 7 interior points); those sums are estimated: Simpson's rule I on the
 *     samples of stride q, the Richardson step to the fine trapezoid T_h = I + (T_qh - I)/q^2,
 *     and M_h = Trap_h(s f) + h^2 (f_a - f_b)/6 (an identity of the linear pieces): exact
 *     for a quadratic gap.  Simpson's error on a cell is about (H/90) |4th difference|
 *     (H = 0.4 mm at the midpoint alone): below 5e-14 m^2 at STRIDE_D4, a relative 5e-7 of a
 *     light zone's area (~1e-7 m^2), a few nm of its centroid.  The grid minimum inside
 *     such a cell is found by a descent from its smallest sample (descend, which evaluates
 *     the points it steps on; a no-op where no cell is sampled).  This is the only step
 *     whose result is not the full search's to rounding: the centroids move by up to
 *     1.4e-7 m (the midpoint alone everywhere, without the 4th-difference test: 1.1e-6 m).
 *   Grid values are never taken from an earlier pose, so the result depends on the pose
 *   alone.  No pass touches the whole grid (1300 points on S1002).
 *  4. Each zone's minimum: geometry.c refines it by 48 golden-section steps of the exact
 *     gap in [s_k - h, s_k + h] (96 profile evaluations); here by the vertex of the
 *     parabola through the grid minimum and its two neighbours, whose exact gap is then
 *     evaluated once (one profile evaluation) and kept when below the grid value, as
 *     geometry.c keeps the lower of the golden result and the grid point.  The gap is a
 *     true gap at a point within O(h^2 g'''/g'') of the true minimum, so its error is
 *     O(g'' (h^2 g'''/g'')^2): far below 1 nm on the tread and the flange (measured below).
 *  5. The contact points are made from the exact profiles as geometry.c's makePoint does
 *     (wheel at the centroid and at the minimum, rail curvature there), with the same
 *     formulas, so the only differences to the full search are those of 2, 3c and 4.
 *
 * Fallback: the full search answers (and is counted) when step 3 finds more than
 * WR_MAX_CONTACTS zones (its dropping rule is not repeated here), when a zone's minimum
 * has a non-candidate neighbour (the parabola needs both) and when no point is a
 * candidate (its WR_ENOCONTACT message).  None of these occurs in the sweeps of
 * test_fast_contact.
 *
 * Measured (test_fast_contact, shift -8 .. 8 mm every 0.1 mm, rolls 0 and +-4 mrad, yaws 0,
 * +-2 and +-10 mrad, lowered 10, 50 and 150 um below touching, left and right wheels, on
 * S1002/60E1 1:40 and MBench_S1002/MBench_UIC60 turned back by its detected cant, 7245
 * poses per wheel): the same zones everywhere (717 flange contacts found by both), normal
 * force within 4.6e-5 of the wheel's total (S1002) and 1.4e-5 (MBench), minimum gap within
 * 4.3e-11 m, contact positions (wheelS, railY) within 1.4e-7 m (S1002) and 4.8e-8 m (MBench),
 * contact angle within 3.0e-6 rad, rolling radius within 2.4e-8 m, penetration within
 * 2.2e-10 m.  The force difference is the parabolic refinement's (its minimum gap against
 * 48 golden steps); the position, angle and radius differences are the sampled cells'
 * centroid sums (3c).
 * Cost: bench_contact prints both, timed in one run; test_fast_contact prints both on a
 * time-loop trajectory.  Machine instructions per evaluation (valgrind, S1002/60E1 left
 * wheel): the wheelset hunting +-3 mm, 1 mrad roll, 2 mrad yaw at 1 Hz in 0.1 ms sub-steps
 * around the centre, pressed 100 um below touching (~100 kN; the first 2000 steps): 34 k
 * (fast) vs 342 k (full), 10.0 x (before 3b's lists, 3c and the loops' register-held
 * fields: 71.7 k, 4.8 x); the wheelset centred with 1 um of that motion, 70 um: 29 k vs
 * 309 k, 10.6 x (before: 61.3 k, 5.0 x).  Timed on the hunting trajectory
 * (test_fast_contact, 2-core machine shared with other jobs; the ratio grows with the load,
 * which slows the full search more): S1002/60E1 10.2 .. 10.3 x with the full search at
 * 27 .. 31 us, where the code before 3b's lists and 3c gave 5.9 .. 6.1 x in the same minute
 * at 26 .. 27 us; MBench 17 x at 52 .. 57 us (before: 8.4 .. 9.2 x at 41 us; its spline
 * wheel makes the full search dearer).  bench_contact, fixed poses timed in one run: tread
 * 11.1 .. 13.8 x, flange 10.2 .. 12.3 x (before: 7.2 .. 8.2 x and 8.2 .. 8.5 x).  What
 * remains is about 50 instructions per evaluated grid point (the gap: wheel point and rail
 * cubic) over the ~100 .. 250 points near a contact, and the bookkeeping of the cells and
 * scans.

 * Determinism: an evaluation reads only the pose and the tables (the stamp only selects
 * which workspace values are current), so repeated calls are bit-identical. */
#include "wr_fast.h"
#include "wr_internal.h"

#include <limits.h>
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define WR_FAST_CONTACT_DEF_MAGIC 0x46415354 /* "FAST" */
#define NOT_COMPUTED 1e30
#define SAMPLE_STRIDE 2   /* grid steps between the samples of a sampled cell (fast.c 3c) */
#define STRIDE_D4 1e-8    /* m: 4th difference below which a sampled cell keeps stride 4 */
#define PARABOLA_ITERS 6  /* steps of the parabolic refinement of a zone minimum (fast.c 4.) */
#define PARABOLA_TOL 1e-8 /* m: bracket width at which it stops */
#define SLOPE_BLOCK 5e-4  /* m: block of the rail's slope bound (warm start) */
#define WARM_MAX_MOVE                                                                              \
    5e-4 /* m: a pose further than this from the reference refreshes it */ /* geometry.c's mark of \
                                                                              a grid point the     \
                                                                              coarse pass skipped  \
                                                                            */

wrFastContactDef wrDefaultFastContactDef(void) {
    wrFastContactDef d;
    memset(&d, 0, sizeof d);
    d.railTableStep = 1e-5;
    d.cookie = WR_FAST_CONTACT_DEF_MAGIC;
    return d;
}

wrStatus wrFastContactDefValidate(const wrFastContactDef *d, char *err, size_t errSize) {
    if (!wr_check_cookie(d ? &d->cookie : NULL, WR_FAST_CONTACT_DEF_MAGIC, "wrFastContactDef",
                         "wrDefaultFastContactDef", err, errSize))
        return WR_EINVAL;
    if (!wr_check_range("wrFastContactDef.railTableStep", d->railTableStep, 1e-6, WR_CLOSED, 1e-4,
                        WR_CLOSED, err, errSize))
        return WR_EINVAL;
    return WR_OK;
}

/* A wheel grid point's pose-free products: s, R = r0 + z, R z', z'^2 / 2 (R = NaN: not a
 * candidate). */
typedef struct {
    double s, R, Rf1, hf1f1;
} gridPoint;

/* A point of the check list with the terms of its skip bound, each rounded as coarsePass's
 * full loop rounds it (so the same bound to the bit): its grid index, g0, S, ab, |s|,
 * R |z'| and R z'^2/2; bounded = 0 where that loop evaluates the point unconditionally. */
typedef struct checkPt {
    size_t i;
    double g0, S, ab, sAbs, rf1, rff;
    double dip; /* the larger dip bound of its two cells (cellDip) and 1e-12 m for rounding */
    int bounded;
} checkPt;

struct wrFastContact {
    wrGeometryDef def;
    wrWheelRail *wr; /* the full search: fallback and reference */
    const wrProfile *wheel, *rail;
    double sigma, gauge, beta, Yo, Zo, cosBeta, sinBeta;
    /* wheel grid (that of geometry.c) */
    size_t ng;
    double sMin, step;
    double *ws, *wz, *wdz;   /* s_i, z(s_i), z'(s_i) */
    gridPoint *gp;           /* the same, as gridGap uses them */
    unsigned char *cand;     /* |z'| <= maxWheelSlope */
    double *gg;              /* grid gaps of the current evaluation (where stamp == gen) */
    unsigned *stamp, gen;    /* generation of each gg value */
    size_t *rangeA, *rangeB; /* the fine cells of the current evaluation, merged, ascending */
    size_t nRanges;
    /* rail table: knots ky[0 .. nt], interval j holds the Hermite coefficients rc[4 j ..]
       and its 1/h at rc[4 nt + j]; bucket b (of Y in yLo + [b, b + 1) / invh) its first
       interval */
    double yLo, yHi, invh;
    size_t nt, nb;
    double *ky, *rc;
    struct railIv *iv; /* interval j's knot, 1/h, next knot and Hermite coefficients, together */
    uint32_t *bucket;  /* 4 bytes, not 8: with 8 wheels the tables compete for the caches */
    double railErr;
    /* warm start of the coarse pass (step 3b of the header comment) */
    size_t nco;               /* coarse points: grid index min(ci coarseFactor, ng - 1) */
    double *refG, *refY;      /* their gaps and lateral positions at the reference pose */
    double *refS;             /* max |rail slope| within WARM_MAX_MOVE of refY (HUGE_VAL: none) */
    double *ab;               /* per grid point: bound of |a| + |b| of wheelPoint, m */
    double abMax, sMax, fMax; /* over the candidates: ab, |s|, R (|z'| + z'^2 / 2) */
    int refValid;
    size_t refMin;              /* coarse index of the smallest gap at the reference pose */
    double thrMax;              /* the largest skip threshold while the reference holds */
    size_t *checkList, nCheck;  /* coarse indices that may be evaluated while it holds */
    struct checkPt *checkPts;   /* the same with their bound's terms (coarsePass) */
    size_t *hugeList, nHuge;    /* grid indices of coarse points whose gap is HUGE_VAL while
                                   it holds (non-candidates, far off the rail) */
    unsigned char *coarseKind;  /* per coarse point: 0 skipped, 1 HUGE_VAL, 2 checked (above) */
    size_t *cellList, nCell;    /* the coarse cells the fine pass can need while it holds */
    int listed;                 /* this evaluation's coarse pass used the lists */
    double refPose[5];          /* y, z, roll, cos(yaw), yaw^2 of the reference pose */
    double *slopeMax;           /* max |rail slope| per block of SLOPE_BLOCK */
    double *curvMax;            /* max |rail z''| per block */
    double *cellF1, *cellF2;    /* per coarse cell: max |z'|, |z''| of its candidate wheel points */
    double *cellQuad, *cellLin; /* per coarse cell: its dip bound (cellDip) at the reference */
    unsigned char *stride;      /* per grid point starting a sampled cell: its sample stride */
    size_t *sampList, nSamp;    /* this evaluation's sampled cells' starts */
    unsigned *sampled; /* per grid point: gen when it starts a cell this evaluation samples (3c);
                          the points of such a cell other than its samples are not held */
    size_t nBlocks;
    int interned; /* the read-only tables are interned (internArray): released, not freed */
    long warmPasses;
    long fallbacks;
    long warnings[WR_WARN_COUNT];
};

/* The tables that an object only reads after its creation (the wheel grid's, the rail's)
 * are the same, bit for bit, for every wheel of one profile on one rail: a vehicle's eight
 * wheels on two rails hold one copy of the wheel tables and two of the rail tables instead
 * of eight of each (some 150 kB per wheel on S1002/60E1; with eight copies the time loop's
 * evaluations evict each other's tables from the first-level cache, ~500 misses per
 * evaluation measured by cachegrind).  Each such array is interned when the object is
 * made: an identical live array (the same length and bytes) is used instead, with a count
 * of its users, and the new copy is freed.  Sharing by content, not by the arguments that
 * made it, so a shared table is exactly what the object would have made itself: the
 * results are bit-identical.  The registry is guarded by a mutex (objects may be created
 * and destroyed from several threads); evaluations only read the shared arrays. */
typedef struct internBlock {
    void *p;
    size_t bytes;
    long users;
    struct internBlock *next;
} internBlock;

static internBlock *internList;
static pthread_mutex_t internLock = PTHREAD_MUTEX_INITIALIZER;

/* p (bytes long, malloc'ed, no longer written) or an identical live array; p is then freed.
 * NULL (and p freed) when out of memory. */
static void *internArray(void *p, size_t bytes) {
    if (!p) return NULL;
    pthread_mutex_lock(&internLock);
    for (internBlock *b = internList; b; b = b->next)
        if (b->bytes == bytes && memcmp(b->p, p, bytes) == 0) {
            b->users++;
            pthread_mutex_unlock(&internLock);
            free(p);
            return b->p;
        }
    internBlock *b = malloc(sizeof *b);
    if (b) {
        b->p = p;
        b->bytes = bytes;
        b->users = 1;
        b->next = internList;
        internList = b;
    } else {
        free(p);
        p = NULL;
    }
    pthread_mutex_unlock(&internLock);
    return p;
}

/* One user of an interned array less; the array is freed with its last user.  NULL: no-op. */
static void releaseArray(const void *p) {
    if (!p) return;
    pthread_mutex_lock(&internLock);
    for (internBlock **q = &internList; *q; q = &(*q)->next)
        if ((*q)->p == p) {
            internBlock *b = *q;
            if (--b->users == 0) {
                *q = b->next;
                free(b->p);
                free(b);
            }
            break;
        }
    pthread_mutex_unlock(&internLock);
}

void wrFastContactDestroy(wrFastContact *fc) {
    if (!fc) return;
    wrWheelRailDestroy(fc->wr);
    /* the read-only tables: interned (shared) once the object was made */
    void *ro[] = {fc->ws,     fc->wz,     fc->wdz, fc->gp,     fc->cand,     fc->ab,
                  fc->cellF1, fc->cellF2, fc->iv,  fc->bucket, fc->slopeMax, fc->curvMax};
    for (size_t q = 0; q < sizeof ro / sizeof ro[0]; q++) {
        if (fc->interned)
            releaseArray(ro[q]);
        else
            free(ro[q]);
    }
    free(fc->gg);
    free(fc->stamp);
    free(fc->rangeA);
    free(fc->rangeB);
    free(fc->rc);
    free(fc->ky);
    free(fc->refG);
    free(fc->refY);
    free(fc->refS);
    free(fc->checkList);
    free(fc->checkPts);
    free(fc->hugeList);
    free(fc->coarseKind);
    free(fc->cellList);
    free(fc->cellQuad);
    free(fc->cellLin);
    free(fc->sampled);
    free(fc->stride);
    free(fc->sampList);
    free(fc);
}

/* The rail table's height at Y (yLo <= Y <= yHi): the knot interval from the bucket of Y,
 * then at most a few steps forward (where the steep rail packs its knots closer than a
 * bucket), and its Hermite cubic. */
/* One knot interval of the rail table in one cache line: its knot y0, 1/h, the next knot
 * (+inf for the last interval: the walk's end) and the Hermite coefficients in t. */
typedef struct railIv {
    double y0, ih, yNext, c[4], pad;
} railIv;

typedef struct {
    double yLo, yHi, invh;
    size_t nb;
    const uint32_t *bucket;
    const railIv *iv;
} railTab;

/* The table's fields as values: a loop that stores gaps keeps them in registers (a store
 * through a double pointer could otherwise alias them and force a reload per point). */
static inline railTab railTabOf(const wrFastContact *fc) {
    railTab t = {fc->yLo, fc->yHi, fc->invh, fc->nb, fc->bucket, fc->iv};
    return t;
}

static inline double railZAt(railTab r, double Y) {
    size_t b = (size_t)((Y - r.yLo) * r.invh);
    if (b >= r.nb) b = r.nb - 1;
    const railIv *v = r.iv + r.bucket[b];
    while (Y >= v->yNext) /* the last interval's +inf ends the walk */
        v++;
    double t = (Y - v->y0) * v->ih;
    return v->c[0] + t * (v->c[1] + t * (v->c[2] + t * v->c[3]));
}

static inline double railZ(const wrFastContact *fc, double Y) { return railZAt(railTabOf(fc), Y); }

/* The rail table: the knots of the inner wrWheelRail's rail (the same wr_rail_section and
 * the same shift into the rail frame as geometry.c, so bit-identical knots and range), on
 * every knot interval the Hermite cubic of the values and slopes at its ends read through
 * wrWheelRailRailHeight (the interpolation itself, a C1 piecewise cubic with these knots),
 * and the uniform buckets of step `step` that give each Y its interval in O(1). */
static wrStatus buildRailTable(wrFastContact *fc, const wrGeometryDef *def, const wrTrack *track,
                               wrSide side, double step, char *err, size_t errSize) {
    const char *fn = "wrFastContactCreate";
    wrRailSection sec;
    wrStatus st =
        wr_rail_section(fn, fc->rail, side, wrTrackRailInclination(track), def->railSampleStep,
                        wrTrackGaugeDepth(track), &sec, err, errSize);
    if (st != WR_OK) return st;
    size_t nk = sec.hi - sec.lo + 1;
    double Yo = -sec.yGauge;
    fc->ky = malloc(nk * sizeof *fc->ky);
    fc->rc = malloc(5 * (nk - 1) * sizeof *fc->rc);
    if (!fc->ky || !fc->rc) {
        wr_rail_section_free(&sec);
        wr_set_error(err, errSize, "%s: out of memory", fn);
        return WR_ENOMEM;
    }
    for (size_t k = 0; k < nk; k++)
        fc->ky[k] = sec.y[sec.lo + k] + Yo;
    wr_rail_section_free(&sec);
    fc->nt = nk - 1;
    fc->yLo = fc->ky[0];
    fc->yHi = fc->ky[nk - 1];
    wrRailHeight a = wrWheelRailRailHeight(fc->wr, fc->ky[0]);
    for (size_t j = 0; j < fc->nt; j++) {
        double h = fc->ky[j + 1] - fc->ky[j];
        wrRailHeight b = wrWheelRailRailHeight(fc->wr, fc->ky[j + 1]);
        /* Hermite cubic in t = (Y - Y_j)/h */
        double *c = fc->rc + 4 * j, d0 = a.slope * h, d1 = b.slope * h;
        c[0] = a.railZ;
        c[1] = d0;
        c[2] = 3.0 * (b.railZ - a.railZ) - 2.0 * d0 - d1;
        c[3] = 2.0 * (a.railZ - b.railZ) + d0 + d1;
        fc->rc[4 * fc->nt + j] = 1.0 / h; /* after all the coefficients */
        a = b;
    }
    fc->iv = malloc(fc->nt * sizeof *fc->iv);
    if (!fc->iv) {
        wr_set_error(err, errSize, "%s: out of memory", fn);
        return WR_ENOMEM;
    }
    for (size_t j = 0; j < fc->nt; j++) {
        railIv *v = fc->iv + j;
        v->y0 = fc->ky[j];
        v->ih = fc->rc[4 * fc->nt + j];
        v->yNext = j + 1 < fc->nt ? fc->ky[j + 1] : INFINITY;
        for (int q = 0; q < 4; q++)
            v->c[q] = fc->rc[4 * j + q];
        v->pad = 0.0;
    }
    fc->nb = (size_t)ceil((fc->yHi - fc->yLo) / step) + 1;
    fc->invh = 1.0 / step;
    fc->bucket = malloc(fc->nb * sizeof *fc->bucket);
    if (!fc->bucket) {
        wr_set_error(err, errSize, "%s: out of memory", fn);
        return WR_ENOMEM;
    }
    for (size_t b = 0, j = 0; b < fc->nb; b++) {
        double y = fc->yLo + (double)b * step;
        while (j + 1 < fc->nt && fc->ky[j + 1] <= y)
            j++;
        fc->bucket[b] = (uint32_t)j;
    }
    /* the largest |slope| of every block of SLOPE_BLOCK: on each interval the derivative of
       the cubic is a quadratic in t, extreme at the ends or its vertex */
    fc->nBlocks = (size_t)floor((fc->yHi - fc->yLo) / SLOPE_BLOCK) + 1;
    fc->slopeMax = calloc(fc->nBlocks, sizeof *fc->slopeMax);
    fc->curvMax = calloc(fc->nBlocks, sizeof *fc->curvMax);
    if (!fc->slopeMax || !fc->curvMax) {
        wr_set_error(err, errSize, "%s: out of memory", fn);
        return WR_ENOMEM;
    }
    for (size_t j = 0; j < fc->nt; j++) {
        const double *c = fc->rc + 4 * j;
        double ih = fc->rc[4 * fc->nt + j], m = fmax(fabs(c[1]), fabs(c[1] + 2 * c[2] + 3 * c[3]));
        if (c[3] != 0.0) {
            double tv = -c[2] / (3.0 * c[3]);
            if (tv > 0.0 && tv < 1.0) m = fmax(m, fabs(c[1] + tv * (2 * c[2] + 3 * c[3] * tv)));
        }
        m *= ih * (1.0 + 1e-12);
        size_t b0 = (size_t)((fc->ky[j] - fc->yLo) / SLOPE_BLOCK);
        size_t b1 = (size_t)((fc->ky[j + 1] - fc->yLo) / SLOPE_BLOCK);
        /* z'' = (2 c2 + 6 c3 t) / h^2, linear in t: extreme at the ends */
        double m2 = fmax(fabs(2 * c[2]), fabs(2 * c[2] + 6 * c[3])) * ih * ih * (1.0 + 1e-12);
        for (size_t b = b0; b <= b1 && b < fc->nBlocks; b++) {
            if (m > fc->slopeMax[b]) fc->slopeMax[b] = m;
            if (m2 > fc->curvMax[b]) fc->curvMax[b] = m2;
        }
    }
    /* its deviation from the rail's interpolation at every interval's quarter points */
    fc->railErr = 0.0;
    for (size_t j = 0; j < fc->nt; j++)
        for (int q = 1; q < 4; q++) {
            double y = fc->ky[j] + 0.25 * q * (fc->ky[j + 1] - fc->ky[j]);
            double e = fabs(railZ(fc, y) - wrWheelRailRailHeight(fc->wr, y).railZ);
            if (e > fc->railErr) fc->railErr = e;
        }
    return WR_OK;
}

wrStatus wrFastContactCreate(const wrFastContactDef *fastDef, const wrGeometryDef *def,
                             const wrTrack *track, const wrProfile *wheel, const wrProfile *rail,
                             wrSide side, wrFastContact **out, char *err, size_t errSize) {
    const char *fn = "wrFastContactCreate";
    if (!out) {
        wr_set_error(err, errSize, "%s: out is NULL", fn);
        return WR_EINVAL;
    }
    *out = NULL;
    wrStatus st = wrFastContactDefValidate(fastDef, err, errSize);
    if (st != WR_OK) return st;
    wrFastContact *fc = calloc(1, sizeof *fc);
    if (!fc) {
        wr_set_error(err, errSize, "%s: out of memory", fn);
        return WR_ENOMEM;
    }
    st = wrWheelRailCreate(def, track, wheel, rail, side, &fc->wr, err, errSize);
    if (st != WR_OK) {
        free(fc);
        return st;
    }
    fc->def = *def;
    fc->wheel = wheel;
    fc->rail = rail;
    fc->sigma = side;
    fc->gauge = wrTrackGauge(track);
    wrWheelRailRailPlacement(fc->wr, &fc->Yo, &fc->Zo, &fc->beta);
    fc->cosBeta = cos(fc->beta);
    fc->sinBeta = sin(fc->beta);
    /* the wheel grid of geometry.c */
    double w0, w1;
    wrProfileGetRange(wheel, &w0, &w1);
    size_t ng = (size_t)floor((w1 - w0) / def->searchStep) + 1;
    fc->ng = ng;
    fc->sMin = w0;
    fc->step = def->searchStep;
    size_t nc = ng / (size_t)def->coarseFactor + 2; /* coarse cells, hence fine ranges */
    fc->ws = malloc(ng * sizeof *fc->ws);
    fc->wz = malloc(ng * sizeof *fc->wz);
    fc->wdz = malloc(ng * sizeof *fc->wdz);
    fc->gp = malloc(ng * sizeof *fc->gp);
    fc->cand = malloc(ng);
    fc->gg = malloc(ng * sizeof *fc->gg);
    fc->stamp = calloc(ng, sizeof *fc->stamp);
    fc->rangeA = malloc(nc * sizeof *fc->rangeA);
    fc->rangeB = malloc(nc * sizeof *fc->rangeB);
    if (!fc->ws || !fc->wz || !fc->wdz || !fc->gp || !fc->cand || !fc->gg || !fc->stamp ||
        !fc->rangeA || !fc->rangeB) {
        wrFastContactDestroy(fc);
        wr_set_error(err, errSize, "%s: out of memory", fn);
        return WR_ENOMEM;
    }
    fc->cellF1 = calloc(fc->ng / (size_t)def->coarseFactor + 2, sizeof *fc->cellF1);
    fc->cellF2 = calloc(fc->ng / (size_t)def->coarseFactor + 2, sizeof *fc->cellF2);
    fc->cellQuad = calloc(fc->ng / (size_t)def->coarseFactor + 2, sizeof *fc->cellQuad);
    fc->cellLin = calloc(fc->ng / (size_t)def->coarseFactor + 2, sizeof *fc->cellLin);
    fc->sampled = calloc(fc->ng, sizeof *fc->sampled);
    fc->stride = calloc(fc->ng, 1);
    fc->sampList = malloc((fc->ng / (size_t)def->coarseFactor + 2) * sizeof *fc->sampList);
    if (!fc->stride || !fc->sampList) {
        wrFastContactDestroy(fc);
        wr_set_error(err, errSize, "%s: out of memory", fn);
        return WR_ENOMEM;
    }
    if (!fc->cellF1 || !fc->cellF2 || !fc->cellQuad || !fc->cellLin || !fc->sampled) {
        wrFastContactDestroy(fc);
        wr_set_error(err, errSize, "%s: out of memory", fn);
        return WR_ENOMEM;
    }
    for (size_t i = 0; i < ng; i++) {
        wrProfilePoint wp;
        double s = fc->sMin + (double)i * fc->step;
        wrProfileEval(wheel, s, &wp);
        fc->ws[i] = s;
        fc->wz[i] = wp.z;
        fc->wdz[i] = wp.dz;
        fc->cand[i] = !(fabs(wp.dz) > def->maxWheelSlope);
        double R = def->wheelRadius + wp.z;
        fc->gp[i].s = s;
        fc->gp[i].R = fc->cand[i] ? R : NAN;
        fc->gp[i].Rf1 = R * wp.dz;
        fc->gp[i].hf1f1 = 0.5 * wp.dz * wp.dz;
        if (!fc->cand[i]) continue;
        /* the coarse cells that hold i or have it as an outer neighbour */
        size_t k = (size_t)def->coarseFactor, q0 = i > 0 ? (i - 1) / k : 0, q1 = (i + 1) / k;
        for (size_t q = q0; q <= q1 && q < ng / k + 2; q++) {
            fc->cellF1[q] = fmax(fc->cellF1[q], fabs(wp.dz));
            fc->cellF2[q] = fmax(fc->cellF2[q], fabs(wp.d2z));
        }
    }
    fc->nco = (ng - 1 + (size_t)def->coarseFactor - 1) / (size_t)def->coarseFactor + 1;
    fc->refG = malloc(fc->nco * sizeof *fc->refG);
    fc->refY = malloc(fc->nco * sizeof *fc->refY);
    fc->refS = malloc(fc->nco * sizeof *fc->refS);
    fc->checkList = malloc(fc->nco * sizeof *fc->checkList);
    fc->checkPts = malloc(fc->nco * sizeof *fc->checkPts);
    fc->hugeList = malloc(fc->nco * sizeof *fc->hugeList);
    fc->coarseKind = malloc(fc->nco);
    fc->cellList = malloc(fc->nco * sizeof *fc->cellList);
    fc->ab = malloc(ng * sizeof *fc->ab);
    if (!fc->refG || !fc->refY || !fc->refS || !fc->checkList || !fc->checkPts || !fc->hugeList ||
        !fc->coarseKind || !fc->cellList || !fc->ab) {
        wrFastContactDestroy(fc);
        wr_set_error(err, errSize, "%s: out of memory", fn);
        return WR_ENOMEM;
    }
    for (size_t i = 0; i < ng; i++) {
        /* |a| <= |s| + R |z'| psi^2, |b| <= R (1 + z'^2 psi^2 / 2), |psi| <= 0.1 */
        double R = def->wheelRadius + fc->wz[i], f1 = fabs(fc->wdz[i]);
        fc->ab[i] = fabs(fc->ws[i]) + R * f1 * 0.01 + R * (1.0 + 0.005 * f1 * f1);
        if (!fc->cand[i]) continue;
        fc->abMax = fmax(fc->abMax, fc->ab[i]);
        fc->sMax = fmax(fc->sMax, fabs(fc->ws[i]));
        fc->fMax = fmax(fc->fMax, R * (f1 + 0.5 * f1 * f1));
    }
    fc->gen = 0;
    st = buildRailTable(fc, def, track, side, fastDef->railTableStep, err, errSize);
    if (st != WR_OK) {
        wrFastContactDestroy(fc);
        return st;
    }
    /* the tables are made: the knots and coefficients are in iv now, and the read-only
       arrays are shared with every object that made the same (internArray) */
    free(fc->rc);
    free(fc->ky);
    fc->rc = fc->ky = NULL;
    size_t nq = ng / (size_t)def->coarseFactor + 2;
    fc->ws = internArray(fc->ws, ng * sizeof *fc->ws);
    fc->wz = internArray(fc->wz, ng * sizeof *fc->wz);
    fc->wdz = internArray(fc->wdz, ng * sizeof *fc->wdz);
    fc->gp = internArray(fc->gp, ng * sizeof *fc->gp);
    fc->cand = internArray(fc->cand, ng);
    fc->ab = internArray(fc->ab, ng * sizeof *fc->ab);
    fc->cellF1 = internArray(fc->cellF1, nq * sizeof *fc->cellF1);
    fc->cellF2 = internArray(fc->cellF2, nq * sizeof *fc->cellF2);
    fc->iv = internArray(fc->iv, fc->nt * sizeof *fc->iv);
    fc->bucket = internArray(fc->bucket, fc->nb * sizeof *fc->bucket);
    fc->slopeMax = internArray(fc->slopeMax, fc->nBlocks * sizeof *fc->slopeMax);
    fc->curvMax = internArray(fc->curvMax, fc->nBlocks * sizeof *fc->curvMax);
    fc->interned = 1;
    if (!fc->ws || !fc->wz || !fc->wdz || !fc->gp || !fc->cand || !fc->ab || !fc->cellF1 ||
        !fc->cellF2 || !fc->iv || !fc->bucket || !fc->slopeMax || !fc->curvMax) {
        wrFastContactDestroy(fc);
        wr_set_error(err, errSize, "%s: out of memory", fn);
        return WR_ENOMEM;
    }
    *out = fc;
    return WR_OK;
}

wrWheelRail *wrFastContactWheelRail(wrFastContact *fc) { return fc ? fc->wr : NULL; }

long wrFastContactFallbackCount(const wrFastContact *fc) { return fc ? fc->fallbacks : -1; }

long wrFastContactWarningCount(const wrFastContact *fc, wrWarning w) {
    if (!fc || (int)w < 0 || (int)w >= (int)WR_WARN_COUNT) return -1;
    return fc->warnings[w];
}

double wrFastContactRailTableError(const wrFastContact *fc) { return fc ? fc->railErr : NAN; }

/* The pose's trigonometry (geometry.c's poseCache). */
typedef struct {
    double y, z, cphi, sphi, cpsi, psi2, r0, sigma, roll;
} fastPose;

/* Rail-frame wheel point of profile point (s, z, z', z'') and its tangent (geometry.c's
 * wheelPoint, the same expressions: second-order yaw form of wr_geometry.h). */
static void wheelPoint(const fastPose *c, double s, double wz, double f1, double f2, double *Y,
                       double *Z, double *dY, double *dZ) {
    double R = c->r0 + wz;
    double lift = 1.0 - 0.5 * f1 * f1 * c->psi2;
    double a = c->sigma * (s * c->cpsi - R * f1 * c->psi2), b = -R * lift;
    *Y = c->y + c->cphi * a - c->sphi * b;
    *Z = c->z + c->sphi * a + c->cphi * b;
    if (dY) {
        double da = c->sigma * (c->cpsi - (f1 * f1 + R * f2) * c->psi2);
        double db = -(f1 * lift - R * f1 * f2 * c->psi2);
        *dY = c->cphi * da - c->sphi * db;
        *dZ = c->sphi * da + c->cphi * db;
    }
}

/* The gap of grid point g at pose c on rail r, all by value (see railTab); HUGE_VAL when no
 * candidate.  wheelPoint with the pose-free products precomputed in the same order (so the
 * same values); R is NaN for a non-candidate, which the range test then rejects. */
static inline double gapOf(railTab r, fastPose c, const gridPoint *g) {
    double lift = 1.0 - g->hf1f1 * c.psi2;
    double a = c.sigma * (g->s * c.cpsi - g->Rf1 * c.psi2), b = -g->R * lift;
    double Y = c.y + c.cphi * a - c.sphi * b;
    double Z = c.z + c.sphi * a + c.cphi * b;
    if (!(Y >= r.yLo && Y <= r.yHi)) return HUGE_VAL;
    return Z - railZAt(r, Y);
}

/* Grid gap at i from the tables; HUGE_VAL when no candidate. */
static inline double gridGap(const wrFastContact *fc, const fastPose *c, size_t i) {
    return gapOf(railTabOf(fc), *c, fc->gp + i);
}

/* gridAt for i = i0, i0 + stride, .. <= i1, in one loop whose pose and table stay in registers. */
static void gridRun(wrFastContact *fc, const fastPose *c, size_t i0, size_t i1, size_t stride) {
    const railTab r = railTabOf(fc);
    const fastPose cc = *c;
    const gridPoint *gp = fc->gp;
    double *gg = fc->gg;
    unsigned *stamp = fc->stamp, gen = fc->gen;
    for (size_t i = i0; i <= i1; i += stride) {
        if (stamp[i] == gen && gg[i] != NOT_COMPUTED) continue;
        gg[i] = gapOf(r, cc, gp + i);
        stamp[i] = gen;
    }
}

/* gridAt on the fields held as values by the caller (coarsePass's loops): the gap of grid
 * point i, computed once per pose generation. */
static inline double cachedGap(railTab r, fastPose c, const gridPoint *gp, double *gg,
                               unsigned *stamp, unsigned gen, size_t i) {
    if (stamp[i] == gen && gg[i] != NOT_COMPUTED) return gg[i];
    double g = gapOf(r, c, gp + i);
    gg[i] = g;
    stamp[i] = gen;
    return g;
}

/* The grid gap at i of this evaluation, computed and held on demand. */
static inline double gridAt(wrFastContact *fc, const fastPose *c, size_t i) {
    if (fc->stamp[i] != fc->gen || fc->gg[i] == NOT_COMPUTED) {
        fc->gg[i] = gridGap(fc, c, i);
        fc->stamp[i] = fc->gen;
    }
    return fc->gg[i];
}

/* The grid gap at i, computed when not held but not held then: the zones must see the grid
 * of geometry.c's coarse-to-fine pass, not the neighbours a refinement looked at. */
static double gridPeek(const wrFastContact *fc, const fastPose *c, size_t i) {
    return fc->stamp[i] == fc->gen && fc->gg[i] != NOT_COMPUTED ? fc->gg[i] : gridGap(fc, c, i);
}

/* Exact gap at an off-grid s (wheel profile evaluated, rail from the table). */
static double exactGap(const wrFastContact *fc, const fastPose *c, double s) {
    double wz, wdz;
    wr_profile_eval_z(fc->wheel, s, &wz, &wdz, NULL);
    if (fabs(wdz) > fc->def.maxWheelSlope) return HUGE_VAL;
    double Y, Z;
    wheelPoint(c, s, wz, wdz, 0.0, &Y, &Z, NULL, NULL);
    if (!(Y >= fc->yLo && Y <= fc->yHi)) return HUGE_VAL;
    return Z - railZ(fc, Y);
}

/* The refined minimum around grid index k (step 4 of the header comment); 0 when k has no
 * candidate neighbour on both sides (the caller falls back). */
static int refineAround(const wrFastContact *fc, const fastPose *c, size_t k, double *g,
                        double *sAt) {
    if (k == 0 || k + 1 >= fc->ng) return 0;
    double gm = gridPeek(fc, c, k - 1), g0 = gridPeek(fc, c, k), gp = gridPeek(fc, c, k + 1);
    if (gm == HUGE_VAL || gp == HUGE_VAL) return 0;
    double s = fc->ws[k], h = fc->step;
    *sAt = s;
    *g = g0;
    /* successive parabolic interpolation on the bracket x1 < x2 < x3, f2 <= f1, f3 */
    double x1 = s - h, x2 = s, x3 = s + h, f1 = gm, f2 = g0, f3 = gp;
    for (int it = 0; it < PARABOLA_ITERS; it++) {
        double d1 = (x2 - x1) * (f2 - f3), d3 = (x2 - x3) * (f2 - f1);
        double den = d1 - d3;
        if (!(den != 0.0)) break;
        double xv = x2 - 0.5 * ((x2 - x1) * d1 - (x2 - x3) * d3) / den;
        if (!(xv > x1 && xv < x3) || xv == x2) break;
        double fv = exactGap(fc, c, xv);
        if (fv == HUGE_VAL) break;
        if (fv <= f2) { /* the vertex is the new middle */
            if (xv < x2) {
                x3 = x2;
                f3 = f2;
            } else {
                x1 = x2;
                f1 = f2;
            }
            x2 = xv;
            f2 = fv;
        } else if (xv < x2) {
            x1 = xv;
            f1 = fv;
        } else {
            x3 = xv;
            f3 = fv;
        }
        if (fabs(x3 - x1) < PARABOLA_TOL) break;
    }
    if (f2 < g0) {
        *sAt = x2;
        *g = f2;
    }
    return 1;
}

/* Records the fine cell [from, to], merging it with the previous one when they touch. */
static void addRange(wrFastContact *fc, size_t from, size_t to) {
    if (fc->nRanges > 0 && from <= fc->rangeB[fc->nRanges - 1] + 1) {
        if (to > fc->rangeB[fc->nRanges - 1]) fc->rangeB[fc->nRanges - 1] = to;
        return;
    }
    fc->rangeA[fc->nRanges] = from;
    fc->rangeB[fc->nRanges] = to;
    fc->nRanges++;
}

/* The fine pass inside a coarse cell [lo, hi] whose gap may dip below Tc, by bisection
 * (step 3 of the header comment): the midpoint is evaluated and each half is bisected in
 * turn when its gap may dip below Tc, the bound on the dip scaling with the square of the
 * length (coarseMargin bounds H^2 |g''| / 8 over a coarse cell of length H, so a cell of
 * length L dips by at most coarseMargin (L / H)^2).  A half with one non-candidate end is
 * always bisected, as geometry.c fills such a coarse cell.  So every grid point whose gap
 * lies below Tc is evaluated, as in geometry.c, but the points of the cell that cannot be
 * are not. */
static void bisectCell(wrFastContact *fc, const fastPose *c, size_t lo, size_t hi, double quad,
                       double lin, double Tc) {
    if (hi - lo < 2) return;
    double gl0 = fc->gg[lo], gh0 = fc->gg[hi];
    if (gl0 < HUGE_VAL && gh0 < HUGE_VAL && (gl0 > gh0 ? gl0 : gh0) + quad + lin < Tc) {
        /* the whole cell lies below T_c (the bound holds above the chord too): the bisection
           would evaluate every point; do so directly */
        gridRun(fc, c, lo + 1, hi - 1, 1);
        return;
    }
    size_t mid = lo + (hi - lo) / 2;
    double gl = fc->gg[lo], gm = gridAt(fc, c, mid), gh = fc->gg[hi];
    for (int half = 0; half < 2; half++) {
        size_t a = half ? mid : lo, b = half ? hi : mid;
        double ga = half ? gm : gl, gb = half ? gh : gm;
        double r = (double)(b - a) / (double)(hi - lo), q = quad * r * r, l = lin * r;
        int need = (ga == HUGE_VAL || gb == HUGE_VAL) ? (ga != HUGE_VAL || gb != HUGE_VAL)
                                                      : (ga < gb ? ga : gb) - (q + l) < Tc;
        if (need) bisectCell(fc, c, a, b, q, l, Tc);
    }
}

static double slopeBound(const wrFastContact *fc, double y0, double y1);

/* The largest |rail z''| over [y0, y1]; HUGE_VAL beyond the rail. */
static double curvBound(const wrFastContact *fc, double y0, double y1) {
    if (!(y0 >= fc->yLo && y1 <= fc->yHi)) return HUGE_VAL;
    size_t b0 = (size_t)((y0 - fc->yLo) * (1.0 / SLOPE_BLOCK)),
           b1 = (size_t)((y1 - fc->yLo) * (1.0 / SLOPE_BLOCK));
    double m = 0.0;
    for (size_t b = b0; b <= b1 && b < fc->nBlocks; b++)
        if (fc->curvMax[b] > m) m = fc->curvMax[b];
    return m;
}

/* The bound on how far the gap dips below the lower end value inside the coarse cell q =
 * [a, b], both ends candidates: the smaller of geometry.c's coarseMargin and a local bound
 * (step 3a of the header comment) split into its part quadratic in the length (*quad, the
 * curvature bound |g''| L^2 / 8) and its part linear in it (*lin, the kinks of the yaw form).
 * From g = Z - r(Y): g'' = Z'' - r'' Y'^2 - r' Y'' with |Z''|, |Y''| <= |z''| (1 + ...),
 * |Y'| <= 1 + |sin roll| |z'|, over the cell's wheel (F1, F2: max |z'|, |z''|) and the rail
 * under it (S, R2: max |r'|, |r''| over its lateral span), times 2 for the neglected yaw
 * terms of order psi^2 and the sampling of the wheel's z'' at the grid points; and the
 * slope jump R dz'' psi^2 (S + 1) of the yaw form where the wheel's z'' jumps (a profile
 * section's end), which dips by at most a quarter of it times the length. */
static void cellDip(const wrFastContact *fc, const fastPose *c, size_t q, size_t a, size_t b,
                    double widen, double spB, double psi2B, double *quad, double *lin) {
    *quad = fc->def.coarseMargin;
    *lin = 0.0;
    double Ya, Yb, Z;
    wheelPoint(c, fc->ws[a], fc->wz[a], fc->wdz[a], 0.0, &Ya, &Z, NULL, NULL);
    wheelPoint(c, fc->ws[b], fc->wz[b], fc->wdz[b], 0.0, &Yb, &Z, NULL, NULL);
    double y0 = (Ya < Yb ? Ya : Yb) - 2.0 * fc->step - widen;
    double y1 = (Ya < Yb ? Yb : Ya) + 2.0 * fc->step + widen;
    double S = slopeBound(fc, y0, y1), R2 = curvBound(fc, y0, y1);
    if (!(S < HUGE_VAL && R2 < HUGE_VAL)) return;
    double sp = spB, F1 = fc->cellF1[q], F2 = fc->cellF2[q];
    double L = (double)(b - a) * fc->step, Yd = 1.0 + sp * F1;
    double G2 = 2.0 * (F2 * (1.0 + sp * S) + R2 * Yd * Yd) + 1.0;
    double R = fc->def.wheelRadius + 0.05;
    double qd = G2 * L * L / 8.0, ld = 0.25 * (S + 1.0) * R * 2.0 * F2 * psi2B * L;
    if (qd + ld < fc->def.coarseMargin) {
        *quad = qd;
        *lin = ld;
    }
}

/* The largest |rail slope| over [y0, y1]; HUGE_VAL beyond the rail. */
static double slopeBound(const wrFastContact *fc, double y0, double y1) {
    if (!(y0 >= fc->yLo && y1 <= fc->yHi)) return HUGE_VAL;
    size_t b0 = (size_t)((y0 - fc->yLo) * (1.0 / SLOPE_BLOCK)),
           b1 = (size_t)((y1 - fc->yLo) * (1.0 / SLOPE_BLOCK));
    double m = 0.0;
    for (size_t b = b0; b <= b1 && b < fc->nBlocks; b++)
        if (fc->slopeMax[b] > m) m = fc->slopeMax[b];
    return m;
}

/* The coarse pass: every coarse point's gap, or, warm-started, only those that can lie below
 * thr = T_c(upper bound) + coarseMargin; returns the smallest coarse gap (exact: a skipped
 * point lies above it).  Step 3b of the header comment. */
static double coarsePass(wrFastContact *fc, const fastPose *c) {
    size_t k = (size_t)fc->def.coarseFactor, n = fc->ng;
    double dy = fabs(c->y - fc->refPose[0]), dz = fabs(c->z - fc->refPose[1]);
    double dphi = fabs(c->roll - fc->refPose[2]), dcpsi = fabs(c->cpsi - fc->refPose[3]);
    double dpsi2 = fabs(c->psi2 - fc->refPose[4]);
    double move = fmax(dy, dz) + fc->abMax * dphi + fc->sMax * dcpsi + fc->fMax * dpsi2;
    int warm = fc->refValid && move < WARM_MAX_MOVE; /* else refresh the reference */
    double gc = HUGE_VAL;
    fc->listed = 0;
    if (!warm) {
        for (size_t ci = 0; ci < fc->nco; ci++) {
            size_t i = ci * k < n - 1 ? ci * k : n - 1;
            double g = gridAt(fc, c, i), Y = NAN;
            if (fc->cand[i]) {
                double Z;
                wheelPoint(c, fc->ws[i], fc->wz[i], fc->wdz[i], 0.0, &Y, &Z, NULL, NULL);
            }
            fc->refG[ci] = g;
            fc->refY[ci] = Y;
            /* |dY| <= the move < WARM_MAX_MOVE while the reference holds */
            fc->refS[ci] =
                g < HUGE_VAL ? slopeBound(fc, Y - WARM_MAX_MOVE, Y + WARM_MAX_MOVE) : HUGE_VAL;
            if (g < gc) {
                gc = g;
                fc->refMin = ci;
            }
        }
        fc->refPose[0] = c->y;
        fc->refPose[1] = c->z;
        fc->refPose[2] = c->roll;
        fc->refPose[3] = c->cpsi;
        fc->refPose[4] = c->psi2;
        fc->refValid = gc < HUGE_VAL;
        /* the coarse points that no warm pass of this reference can need: a warm pass skips
           point ci when g0 - mZ - S mY - 1e-12 >= thr, with mY, mZ <= move < WARM_MAX_MOVE
           (each term of mY, mZ is bounded by the same term of move) and thr = max(gub, 0) +
           contactBand + coarseMargin, gub the gap at refMin, within WARM_MAX_MOVE (1 +
           refS[refMin]) of its reference value: so thr <= thrMax below, and a point with
           g0 - WARM_MAX_MOVE (1 + S) - 1e-9 >= thrMax is skipped by every warm pass whose thr
           does not exceed thrMax (the others run the full loop); the 1e-9 m covers rounding.
           Non-candidates, and candidates off the rail by more than 2 WARM_MAX_MOVE, have the
           gap HUGE_VAL in every such pass (gridGap's NaN R, its range test): it is stored
           without the evaluation. */
        /* every cell's dip bound, valid while the reference holds: its rail span widened by
           the largest |dY| (< WARM_MAX_MOVE), |sin roll| by the largest |d roll| (move >=
           abMax |d roll|), yaw^2 by the largest change (move >= fMax |d yaw^2|) */
        double spB = fabs(c->sphi) + WARM_MAX_MOVE / fc->abMax;
        double psi2B = fc->fMax > 0 ? c->psi2 + WARM_MAX_MOVE / fc->fMax : 0.01;
        if (psi2B > 0.01) psi2B = 0.01; /* |yaw| <= 0.1 */
        for (size_t a = 0, q = 0; a < n - 1; a += k, q++) {
            size_t b = a + k < n - 1 ? a + k : n - 1;
            cellDip(fc, c, q, a, b, WARM_MAX_MOVE, spB, psi2B, &fc->cellQuad[q], &fc->cellLin[q]);
        }
        fc->nCheck = fc->nHuge = 0;
        if (fc->refValid) {
            double S0 = fc->refS[fc->refMin];
            fc->thrMax = S0 < HUGE_VAL
                             ? fmax(fc->refG[fc->refMin] + WARM_MAX_MOVE * (1.0 + S0), 0.0) +
                                   fc->def.contactBand + fc->def.coarseMargin
                             : -HUGE_VAL;
            for (size_t ci = 0; ci < fc->nco; ci++) {
                size_t i = ci * k < n - 1 ? ci * k : n - 1;
                double g0 = fc->refG[ci], S = fc->refS[ci], Y = fc->refY[ci];
                fc->coarseKind[ci] = 0;
                if (!fc->cand[i] || (g0 == HUGE_VAL && (Y + 2.0 * WARM_MAX_MOVE < fc->yLo ||
                                                        Y - 2.0 * WARM_MAX_MOVE > fc->yHi))) {
                    fc->hugeList[fc->nHuge++] = i;
                    fc->coarseKind[ci] = 1;
                } else if (!(g0 < HUGE_VAL && S < HUGE_VAL &&
                             g0 - WARM_MAX_MOVE * (1.0 + S) - 1e-9 >= fc->thrMax)) {
                    checkPt *e = fc->checkPts + fc->nCheck;
                    double R = fc->def.wheelRadius + fc->wz[i], f1 = fabs(fc->wdz[i]);
                    e->i = i;
                    e->g0 = g0;
                    e->S = S;
                    e->ab = fc->ab[i];
                    e->sAbs = fabs(fc->ws[i]);
                    e->rf1 = R * f1;
                    e->rff = 0.5 * R * f1 * f1;
                    e->bounded = g0 < HUGE_VAL && S < HUGE_VAL; /* a candidate here */
                    double dip = 0.0; /* of the cells ci - 1 = [i - k, i] and ci = [i, i + k] */
                    if (ci > 0) dip = fc->cellQuad[ci - 1] + fc->cellLin[ci - 1];
                    if (ci + 1 < fc->nco) dip = fmax(dip, fc->cellQuad[ci] + fc->cellLin[ci]);
                    e->dip = dip + 1e-12;
                    fc->checkList[fc->nCheck++] = ci;
                    fc->coarseKind[ci] = 2;
                }
            }
            /* the cells that fillGrid can need in a listed pass: not both ends skipped
               (then it passes over the cell), not both HUGE_VAL (then it needs none) */
            fc->nCell = 0;
            for (size_t a = 0, q = 0; a < n - 1; a += k, q++) {
                unsigned ka = fc->coarseKind[q], kb = fc->coarseKind[q + 1];
                if (!(ka == 0 && kb == 0) && !(ka == 1 && kb == 1)) fc->cellList[fc->nCell++] = q;
            }
        }
        return gc;
    }
    fc->warmPasses++;
    size_t im = fc->refMin * k < n - 1 ? fc->refMin * k : n - 1;
    double gub = gridAt(fc, c, im);
    double thr = (gub > 0 ? gub : 0.0) + fc->def.contactBand + fc->def.coarseMargin;
    int listed = thr <= fc->thrMax; /* the lists of the reference apply */
    fc->listed = listed;
    if (listed)
        for (size_t q = 0; q < fc->nHuge; q++) {
            size_t i = fc->hugeList[q];
            fc->gg[i] = HUGE_VAL;
            fc->stamp[i] = fc->gen;
        }
    /* the fields as values (gridRun's reason) */
    const railTab r = railTabOf(fc);
    const fastPose cc = *c;
    const gridPoint *gp = fc->gp;
    double *gg = fc->gg;
    unsigned *stamp = fc->stamp, gen = fc->gen;
    if (listed) {
        /* a point's own threshold: T_c(upper bound) plus the dip bound of its cells rather
           than coarseMargin (3b') */
        const double thrBase = (gub > 0 ? gub : 0.0) + fc->def.contactBand;
        const checkPt *e = fc->checkPts;
        for (size_t q = 0, nq = fc->nCheck; q < nq; q++, e++) {
            size_t i = e->i;
            if (e->bounded) { /* the full loop's bound, term by term */
                double dab = e->sAbs * dcpsi + e->rf1 * dpsi2 + e->rff * dpsi2;
                double mY = dy + e->ab * dphi + dab, mZ = dz + e->ab * dphi + dab;
                if (e->g0 - mZ - e->S * mY - 1e-12 >= thrBase + e->dip) continue; /* skipped */
            }
            double g = cachedGap(r, cc, gp, gg, stamp, gen, i);
            if (g < gc) gc = g;
        }
        return gc;
    }
    size_t nci = fc->nco;
    const double *refG = fc->refG, *refS = fc->refS, *ws = fc->ws, *wz = fc->wz, *wdz = fc->wdz,
                 *ab = fc->ab;
    const unsigned char *cand = fc->cand;
    const double r0 = fc->def.wheelRadius;
    for (size_t ci = 0; ci < nci; ci++) {
        size_t i = ci * k < n - 1 ? ci * k : n - 1;
        double g0 = refG[ci];
        if (g0 < HUGE_VAL && cand[i]) {
            /* |dY|, |dZ| <= d(y|z) + |d roll| (|a| + |b|) + |da| + |db| (wheelPoint's a, b) */
            double R = r0 + wz[i], f1 = fabs(wdz[i]);
            double dab = fabs(ws[i]) * dcpsi + R * f1 * dpsi2 + 0.5 * R * f1 * f1 * dpsi2;
            double mY = dy + ab[i] * dphi + dab, mZ = dz + ab[i] * dphi + dab;
            double S = refS[ci];
            if (S < HUGE_VAL && g0 - mZ - S * mY - 1e-12 >= thr) continue; /* skipped */
        }
        double g = cachedGap(r, cc, gp, gg, stamp, gen, i);
        if (g < gc) gc = g;
    }
    return gc;
}

/* geometry.c's fillGrid on the tables; returns the index of the smallest gap or -1. */
static long fillGrid(wrFastContact *fc, const fastPose *c) {
    size_t k = (size_t)fc->def.coarseFactor, n = fc->ng;
    fc->nRanges = 0;
    fc->nSamp = 0;
    if (k <= 1 || n < 2 * k) {
        for (size_t i = 0; i < n; i++)
            gridAt(fc, c, i);
        addRange(fc, 0, n - 1);
    } else {
        double gc = coarsePass(fc, c);
        if (!(gc < HUGE_VAL)) return -1;
        double Tc = (gc > 0 ? gc : 0.0) + fc->def.contactBand;
        /* the zone level T = max(g*, 0) + contactBand is at least Tlo (3c) */
        double Tlo = gc > 0 ? fc->def.contactBand : Tc;
        /* every cell, or in a listed pass those of the reference's list (the others are
           passed over by the rules below) */
        size_t nCells = fc->listed ? fc->nCell : (n - 1 + k - 1) / k;
        for (size_t qi = 0; qi < nCells; qi++) {
            size_t q = fc->listed ? fc->cellList[qi] : qi, a = q * k;
            size_t b = a + k < n - 1 ? a + k : n - 1;
            int sa = fc->stamp[a] == fc->gen, sb = fc->stamp[b] == fc->gen;
            if (!sa && !sb) continue; /* both skipped: >= Tc + coarseMargin (coarsePass) */
            if (!sa || !sb) {
                /* one skipped end, g >= Tc + the cell's dip bound quad + lin (<= coarseMargin;
                   3b'): the cell is needed exactly when the other end is a non-candidate or
                   dips below Tc by that bound (were the skipped end the lower, it could not) */
                double go = fc->gg[sa ? a : b];
                if (!(go == HUGE_VAL || go - (fc->cellQuad[q] + fc->cellLin[q]) < Tc)) continue;
                gridAt(fc, c, sa ? b : a);
            }
            double ga = fc->gg[a], gb = fc->gg[b];
            double quad = fc->def.coarseMargin, lin = 0.0;
            int need;
            if (ga == HUGE_VAL || gb == HUGE_VAL)
                need = ga != HUGE_VAL || gb != HUGE_VAL;
            else {
                double gmin = ga < gb ? ga : gb;
                need = gmin - fc->def.coarseMargin < Tc;
                if (need) { /* geometry.c's rule needs it: does the local bound? */
                    quad = fc->cellQuad[q];
                    lin = fc->cellLin[q];
                    need = gmin - (quad + lin) < Tc;
                }
            }
            if (!need) continue;
            size_t from = a > 0 ? a - 1 : a, to = b + 1 < n ? b + 1 : b;
            if (b - a == k && k % (2 * SAMPLE_STRIDE) == 0 && ga < HUGE_VAL && gb < HUGE_VAL &&
                (ga > gb ? ga : gb) + quad + lin < Tlo) {
                /* wholly inside the zone: sampled every 2 SAMPLE_STRIDE points first (3c) */
                size_t st = k == 4 * SAMPLE_STRIDE ? 2 * SAMPLE_STRIDE : SAMPLE_STRIDE;
                gridRun(fc, c, a + st, b - 1, st);
                fc->sampled[a] = fc->gen;
                fc->stride[a] = (unsigned char)st;
                fc->sampList[fc->nSamp++] = a;
            } else
                bisectCell(fc, c, a, b, quad, lin, Tc);
            addRange(fc, from, to);
        }
    }
    /* a cell sampled at its midpoint alone (k = 4 SAMPLE_STRIDE) keeps that only where the
       gap is quadratic at that spacing: |4th difference| <= STRIDE_D4 over f(a - d), f(a),
       f(a + d), f(a + 2d), f(a + 3d), d = k/2 (the neighbours' midpoints, read or computed
       without being held); else its SAMPLE_STRIDE points are evaluated too (3c) */
    for (size_t q = 0; q < fc->nSamp; q++) {
        size_t a = fc->sampList[q], d = 2 * SAMPLE_STRIDE;
        if (fc->stride[a] != d) continue;
        int ok = a >= d && a + k + d < n;
        if (ok) {
            double fm = fc->stamp[a - d] == fc->gen && fc->gg[a - d] != NOT_COMPUTED
                            ? fc->gg[a - d]
                            : gridGap(fc, c, a - d);
            double fp = fc->stamp[a + k + d] == fc->gen && fc->gg[a + k + d] != NOT_COMPUTED
                            ? fc->gg[a + k + d]
                            : gridGap(fc, c, a + k + d);
            double d4 = fm - 4.0 * fc->gg[a] + 6.0 * fc->gg[a + d] - 4.0 * fc->gg[a + k] + fp;
            ok = fm < HUGE_VAL && fp < HUGE_VAL && fabs(d4) <= STRIDE_D4;
        }
        if (!ok) {
            gridRun(fc, c, a + SAMPLE_STRIDE, a + k - 1, 2 * SAMPLE_STRIDE);
            fc->stride[a] = SAMPLE_STRIDE;
        }
    }
    /* the points of the fine cells that were not evaluated are held as NOT_COMPUTED (as in
       geometry.c's grid), so that the zone scan reads gg alone; the smallest gap lies in a
       fine cell (the coarse minimum's cell is one) */
    long best = -1;
    double gbest = HUGE_VAL, *gg = fc->gg;
    unsigned *stamp = fc->stamp, gen = fc->gen;
    const unsigned *sampled = fc->sampled;
    for (size_t r = 0; r < fc->nRanges; r++)
        for (size_t i = fc->rangeA[r], ib = fc->rangeB[r]; i <= ib; i++) {
            if (sampled[i] == gen) { /* a sampled cell [i, i + k] inside the range: its samples */
                for (size_t j = i, st = fc->stride[i]; j < i + k; j += st)
                    if (gg[j] < gbest) {
                        gbest = gg[j];
                        best = (long)j;
                    }
                i += k - 1; /* on to its end, a coarse point */
                continue;
            }
            if (stamp[i] != gen) {
                gg[i] = NOT_COMPUTED;
                stamp[i] = gen;
            } else if (gg[i] < gbest) {
                gbest = gg[i];
                best = (long)i;
            }
        }
    return best;
}

/* Area and first moment (about s_i) of the positive part of a linear h on [0, d]
 * (geometry.c's posPart). */
static void posPart(double h0, double h1, double d, double *A, double *M) {
    if (h0 >= 0 && h1 >= 0) {
        *A = 0.5 * d * (h0 + h1);
        *M = d * d * (h0 + 2.0 * h1) / 6.0;
    } else if (h0 > 0) {
        double t = d * h0 / (h0 - h1);
        *A = 0.5 * h0 * t;
        *M = h0 * t * t / 6.0;
    } else if (h1 > 0) {
        double t = d * h1 / (h1 - h0);
        *A = 0.5 * h1 * t;
        *M = *A * (d - t / 3.0);
    } else {
        *A = 0;
        *M = 0;
    }
}

static double railCoordinate(const wrFastContact *fc, double Y, double Z) {
    double up = fc->cosBeta * (Y - fc->Yo) + fc->sinBeta * (Z - fc->Zo);
    return fc->sigma * up;
}

/* geometry.c's makePoint and the yaw lead of wrWheelRailContact. */
static void makePoint(const wrFastContact *fc, const fastPose *c, double yaw, double s, double g,
                      double sMin, wrContactPoint *p) {
    wrProfilePoint wp, rp;
    double Y, Z, dY, dZ;
    wrProfileEval(fc->wheel, sMin, &wp);
    wheelPoint(c, sMin, wp.z, wp.dz, wp.d2z, &Y, &Z, NULL, NULL);
    p->wheelProfileCurvature = wp.curvature;
    wrProfileEval(fc->rail, railCoordinate(fc, Y, Z), &rp);
    p->railProfileCurvature = rp.curvature;
    wr_profile_eval_z(fc->wheel, s, &wp.z, &wp.dz, &wp.d2z); /* no curvature needed here */
    wheelPoint(c, s, wp.z, wp.dz, wp.d2z, &Y, &Z, &dY, &dZ);
    double m = dZ / dY, q = sqrt(1.0 + m * m);
    p->side = (wrSide)(int)c->sigma;
    p->wheelS = s;
    p->railY = Y;
    p->railZ = Z;
    p->trackY = Y + c->sigma * 0.5 * fc->gauge;
    p->trackZ = Z;
    p->ny = -m / q;
    p->nz = 1.0 / q;
    p->contactAngle = atan(c->sigma * m);
    p->rollingRadius = c->r0 + wp.z;
    p->gap = g;
    p->penetration = -g * cos(p->contactAngle);
    p->railU = railCoordinate(fc, Y, Z);
    p->railX = -c->sigma * s * yaw - p->rollingRadius * c->sigma * wp.dz * yaw;
    p->trackX = p->railX;
}

/* A neighbour's gap for descend: a sampled cell's point not evaluated is evaluated (and
 * held); a point not held (not below T_c, fast.c 3a) is HUGE_VAL, never a step. */
static double descentValue(wrFastContact *fc, const fastPose *c, size_t j) {
    if (fc->stamp[j] != fc->gen) {
        size_t K = (size_t)fc->def.coarseFactor;
        if (K < 2 || fc->sampled[j - j % K] != fc->gen) return HUGE_VAL;
        fc->gg[j] = gridGap(fc, c, j); /* inside a sampled cell: below T, now held */
        fc->stamp[j] = fc->gen;
    }
    return fc->gg[j] == NOT_COMPUTED ? HUGE_VAL : fc->gg[j];
}

/* From the held grid point k, steps to the lower neighbour until neither is lower: the grid
 * minimum that the samples of a sampled cell (fast.c 3c) only bracket; both neighbours of
 * the result are held, as refineAround needs.  Without a sampled cell nearby no neighbour is
 * lower (k is the smallest held gap of its zone) and k is returned. */
static size_t descend(wrFastContact *fc, const fastPose *c, size_t k) {
    for (;;) {
        double g0 = fc->gg[k];
        double gm = k > 0 ? descentValue(fc, c, k - 1) : HUGE_VAL;
        double gp = k + 1 < fc->ng ? descentValue(fc, c, k + 1) : HUGE_VAL;
        if (gm < g0 && gm <= gp)
            k--;
        else if (gp < g0)
            k++;
        else
            return k;
    }
}

static wrStatus fallback(wrFastContact *fc, const wrWheelPose *pose, wrContactSet *out, char *err,
                         size_t errSize) {
    fc->fallbacks++;
    wrStatus st = wrWheelRailContact(fc->wr, pose, out, err, errSize);
    if (st == WR_OK)
        for (int w = 0; w < WR_WARN_COUNT; w++)
            if (out->warnings & (1u << w)) fc->warnings[w]++;
    return st;
}

wrStatus wrFastContactEvaluate(wrFastContact *fc, const wrWheelPose *pose, wrContactSet *out,
                               char *err, size_t errSize) {
    if (!fc || !out) {
        wr_set_error(err, errSize, "wrFastContactEvaluate: fc or out is NULL");
        return WR_EINVAL;
    }
    out->n = 0;
    out->main = 0;
    out->minGap = HUGE_VAL;
    out->warnings = 0;
    if (!pose) {
        wr_set_error(err, errSize, "wrFastContactEvaluate: the pose is NULL");
        return WR_EINVAL;
    }
    if (!(wr_check_range("wrWheelPose.y", pose->y, -0.2, WR_CLOSED, 0.2, WR_CLOSED, err, errSize) &&
          wr_check_range("wrWheelPose.z (the axle height above the rail origin)", pose->z, 0.1,
                         WR_CLOSED, 1.0, WR_CLOSED, err, errSize) &&
          wr_check_range("wrWheelPose.roll", pose->roll, -0.1, WR_CLOSED, 0.1, WR_CLOSED, err,
                         errSize) &&
          wr_check_range("wrWheelPose.yaw", pose->yaw, -0.1, WR_CLOSED, 0.1, WR_CLOSED, err,
                         errSize)))
        return WR_EINVAL;
    fastPose c = {pose->y,
                  pose->z,
                  cos(pose->roll),
                  sin(pose->roll),
                  cos(pose->yaw),
                  pose->yaw * pose->yaw,
                  fc->def.wheelRadius,
                  fc->sigma,
                  pose->roll};
    if (++fc->gen == 0) { /* the stamps wrapped: clear them once */
        memset(fc->stamp, 0, fc->ng * sizeof *fc->stamp);
        memset(fc->sampled, 0, fc->ng * sizeof *fc->sampled);
        fc->gen = 1;
    }
    long kmin = fillGrid(fc, &c);
    if (kmin < 0) return fallback(fc, pose, out, err, errSize);
    kmin = (long)descend(fc, &c, (size_t)kmin);
    double gstar, sg;
    if (!refineAround(fc, &c, (size_t)kmin, &gstar, &sg))
        return fallback(fc, pose, out, err, errSize);
    out->minGap = gstar;
    double T = (gstar > 0 ? gstar : 0.0) + fc->def.contactBand;
    struct {
        double s, g, sMin;
    } zone[WR_MAX_CONTACTS];
    int nz = 0;
    const size_t ng = fc->ng;
    for (size_t r = 0; r < fc->nRanges; r++) {
        size_t i = fc->rangeA[r], rb = fc->rangeB[r];
        const double *gg = fc->gg;
        while (i <= rb) {
            if (!(gg[i] < T)) {
                i++;
                continue;
            }
            size_t i0 = i;     /* a run ends inside its range: beyond it every gap is >= T_c */
            size_t kbest = i0; /* its first smallest held gap (i0 is one) */
            const unsigned *sampled = fc->sampled, gen = fc->gen;
            const size_t K = (size_t)fc->def.coarseFactor;
            for (;;) {
                if (sampled[i] == gen) { /* a sampled cell, wholly below T: its samples */
                    for (size_t j = i + fc->stride[i], st = fc->stride[i]; j < i + K; j += st)
                        if (gg[j] < gg[kbest]) kbest = j;
                    i += K; /* its end, a coarse point below T */
                    if (gg[i] < gg[kbest]) kbest = i;
                    continue;
                }
                if (!(i + 1 <= rb && gg[i + 1] < T)) break;
                i++;
                if (gg[i] < gg[kbest]) kbest = i;
            }
            size_t i1 = i++;
            /* the neighbours that bound the zone (geometry.c has them from its fine cells) */
            if (i0 > 0) gridAt(fc, &c, i0 - 1);
            if (i1 + 1 < ng) gridAt(fc, &c, i1 + 1);
            if (nz == WR_MAX_CONTACTS) return fallback(fc, pose, out, err, errSize);
            double A = 0, M = 0, h = fc->step, sMin = fc->sMin;
            size_t from = i0 > 0 && gg[i0 - 1] < HUGE_VAL ? i0 - 1 : i0;
            size_t to = i1 + 1 < ng && gg[i1 + 1] < HUGE_VAL ? i1 + 1 : i1;
            for (size_t k = from; k < to;) { /* from .. to are held now */
                if (sampled[k] == gen && k + K <= to) {
                    /* a sampled cell: its trapezoid sums from its samples (fast.c 3c) */
                    const size_t q = fc->stride[k];
                    double H = (double)q * h, w = 1.0 / ((double)q * (double)q);
                    double f0 = T - gg[k], f2 = T - gg[k + K];
                    double s0 = sMin + (double)k * h, s2 = sMin + (double)(k + K) * h;
                    double odd = 0, even = 0, modd = 0, meven = 0; /* interior samples' sums */
                    for (size_t j = q; j < K; j += 2 * q) {
                        double f = T - gg[k + j];
                        odd += f;
                        modd += (sMin + (double)(k + j) * h) * f;
                    }
                    for (size_t j = 2 * q; j < K; j += 2 * q) {
                        double f = T - gg[k + j];
                        even += f;
                        meven += (sMin + (double)(k + j) * h) * f;
                    }
                    double ends = f0 + f2, mends = s0 * f0 + s2 * f2;
                    double S = H / 3.0 * (ends + 4.0 * odd + 2.0 * even),
                           Tr = H * (0.5 * ends + odd + even);
                    double Sm = H / 3.0 * (mends + 4.0 * modd + 2.0 * meven),
                           Tm = H * (0.5 * mends + modd + meven);
                    A += S + w * (Tr - S);
                    M += Sm + w * (Tm - Sm) + h * h * (f0 - f2) / 6.0;
                    k += K;
                    continue;
                }
                double a, m;
                posPart(T - gg[k], T - gg[k + 1], h, &a, &m);
                A += a;
                M += m + a * (sMin + (double)k * h);
                k++;
            }
            kbest = descend(fc, &c, kbest);
            double s = A > 0 ? M / A : fc->sMin + (double)kbest * h, sAt = sg, g = gstar;
            if (!((size_t)kmin >= i0 && (size_t)kmin <= i1) &&
                !refineAround(fc, &c, kbest, &g, &sAt))
                return fallback(fc, pose, out, err, errSize);
            zone[nz].s = s;
            zone[nz].g = g;
            zone[nz].sMin = sAt;
            nz++;
        }
    }
    double best = HUGE_VAL;
    for (int k = 0; k < nz; k++) {
        wrContactPoint *p = &out->pt[k];
        makePoint(fc, &c, pose->yaw, zone[k].s, zone[k].g, zone[k].sMin, p);
        if (p->gap < best) {
            best = p->gap;
            out->main = k;
        }
    }
    out->n = nz;
    if (fabs(pose->yaw) > WR_YAW_SECOND_ORDER_MAX)
        out->warnings |= 1u << WR_WARN_YAW_BEYOND_SECOND_ORDER;
    for (int w = 0; w < WR_WARN_COUNT; w++)
        if (out->warnings & (1u << w)) fc->warnings[w]++;
    return WR_OK;
}
