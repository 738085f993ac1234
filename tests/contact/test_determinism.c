/* test_determinism.c - a contact sweep repeated from scratch gives the same bits.
 *
 * The sweep: S1002 on 60E1 at 1:40 on an ideal straight track, the rigid-wheelset geometry
 * functions over lateral shifts of -9 .. +9 mm (step 0.25 mm), and at every contact point of
 * both wheels (wrWheelsetEquilibrium at the row's pose) the Hertz ellipse at a 60 kN load
 * (wrHertzShapeAtContact, wrHertzAtForce) and the creep forces of FASTSIM and Polach at a
 * fixed creepage.  Every field of every result is hashed bit for bit with FNV-1a 64
 * (Fowler-Noll-Vo, offset basis 0xcbf29ce484222325, prime 0x100000001b3), field by field so
 * that struct padding never enters.  ARCHITECTURE.md promises bit-identical reruns: two runs
 * made from scratch (new profiles, track, wheelset) must hash equal.  That the hash can fail
 * is shown by a run whose creepage differs by one ulp.  The sweep raises no warning (every
 * result's mask and the wheelset's counts are required to be 0: a warning would be hashed,
 * and is a change of behaviour, not of determinism).
 *
 * Golden hash: the value of the sweep is stored below (GOLDEN_HASH) and asserted on x86-64
 * with glibc only.  The sweep calls libm's transcendental functions (sin, cos, sqrt is exact,
 * pow, atan, exp) and GSL's splines; C does not require sin, pow, exp to be correctly
 * rounded, so another libm (musl, Apple's, MSVC's) or another GSL build may differ in the
 * last bit of some result, and the hash with it, without any bug.  Elsewhere the hash is
 * printed beside the stored one; the two-run check holds everywhere. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "rtest.h"
#include "wr_creep.h"
#include "wr_geometry.h"
#include "wr_hertz.h"

/* The sweep's hash on x86-64 with glibc (see above); printed by every run. */
#define GOLDEN_HASH 0xd2a3eeb5f9b103f5ull

typedef struct {
    uint64_t h;
    long bytes;
} fnv;

static void hashBytes(fnv *f, const void *p, size_t n) {
    const unsigned char *b = p;
    for (size_t i = 0; i < n; i++) {
        f->h ^= b[i];
        f->h *= 0x100000001b3ull;
    }
    f->bytes += (long)n;
}

static void hashDouble(fnv *f, double v) { hashBytes(f, &v, sizeof v); }
static void hashInt(fnv *f, long v) { hashBytes(f, &v, sizeof v); }

static void hashPoint(fnv *f, const wrContactPoint *p) {
    const double d[] = {p->railX,
                        p->railY,
                        p->railZ,
                        p->trackX,
                        p->trackY,
                        p->trackZ,
                        p->wheelS,
                        p->railU,
                        p->contactAngle,
                        p->ny,
                        p->nz,
                        p->rollingRadius,
                        p->gap,
                        p->penetration,
                        p->wheelProfileCurvature,
                        p->railProfileCurvature};
    hashInt(f, (long)p->side);
    for (size_t i = 0; i < sizeof d / sizeof d[0]; i++)
        hashDouble(f, d[i]);
}

static void hashRow(fnv *f, const wrGeometryRow *r) {
    const double d[] = {r->y,
                        r->z,
                        r->roll,
                        r->dr,
                        r->rollingRadiusL,
                        r->rollingRadiusR,
                        r->contactAngleL,
                        r->contactAngleR,
                        r->trackYL,
                        r->trackYR,
                        r->wheelSL,
                        r->wheelSR,
                        r->railUL,
                        r->railUR};
    for (size_t i = 0; i < sizeof d / sizeof d[0]; i++)
        hashDouble(f, d[i]);
    hashInt(f, r->nL);
    hashInt(f, r->nR);
    hashInt(f, r->flangeL);
    hashInt(f, r->flangeR);
}

static void hashCreep(fnv *f, const wrCreepResult *r) {
    hashDouble(f, r->Fx);
    hashDouble(f, r->Fy);
    hashDouble(f, r->Mz);
    hashDouble(f, r->slipFraction);
    hashInt(f, (long)r->warnings);
}

/* The whole sweep from scratch; the hash of its results, 0 (and a failed check) on error.
 * xi: the longitudinal creepage of every contact. */
static uint64_t sweep(double xi, long *bytes, int *points) {
    fnv f = {0xcbf29ce484222325ull, 0};
    char err[WR_ERR_MAX] = "";
    wrProfile *wheel = NULL, *rail = NULL;
    wrTrack *track = NULL;
    wrWheelset *ws = NULL;
    wrTrackDef td = wrDefaultTrackDef();
    wrGeometryDef gd = wrDefaultGeometryDef();
    int ok = wrProfileCreateS1002(&wheel, err, sizeof err) == WR_OK &&
             wrProfileCreate60E1(&rail, err, sizeof err) == WR_OK &&
             wrTrackCreate(&td, &track, err, sizeof err) == WR_OK &&
             wrWheelsetCreate(&gd, track, wheel, wheel, rail, rail, &ws, err, sizeof err) == WR_OK;
    double Estar = 0.0;
    ok = ok && wrHertzModulus(210e9, 0.28, 210e9, 0.28, &Estar, err, sizeof err) == WR_OK;
    enum { NY = 73 };
    double y[NY];
    wrGeometryRow rows[NY];
    for (int i = 0; i < NY; i++)
        y[i] = -0.009 + 0.00025 * i;
    ok = ok && wrWheelsetGeometryFunctions(ws, y, NY, rows, err, sizeof err) == WR_OK;
    *points = 0;
    for (int i = 0; ok && i < NY; i++) {
        hashRow(&f, &rows[i]);
        wrWheelsetPose pose = {rows[i].y, rows[i].z, rows[i].roll, 0.0};
        wrContactSet set[2];
        ok = wrWheelsetEquilibrium(ws, &pose, &set[0], &set[1], err, sizeof err) == WR_OK;
        for (int s = 0; ok && s < 2; s++) {
            RT_CHECK(set[s].warnings == 0); /* none expected in this sweep */
            hashInt(&f, set[s].n);
            hashInt(&f, set[s].main);
            hashDouble(&f, set[s].minGap);
            for (int k = 0; ok && k < set[s].n; k++) {
                const wrContactPoint *p = &set[s].pt[k];
                hashPoint(&f, p);
                wrHertzShape shape;
                wrHertzContact hc;
                /* a conformal point has no Hertz ellipse: its refusal is part of the result */
                wrStatus st = wrHertzShapeAtContact(p, 0.0, Estar, &shape, err, sizeof err);
                hashInt(&f, (long)st);
                if (st != WR_OK) continue;
                ok = wrHertzAtForce(&shape, 6e4, &hc, err, sizeof err) == WR_OK;
                hashDouble(&f, hc.a);
                hashDouble(&f, hc.b);
                hashDouble(&f, hc.penetration);
                wrCreepDef cd = wrDefaultCreepDef();
                cd.a = hc.a;
                cd.b = hc.b;
                cd.N = hc.N;
                wrCreepage c = wrDefaultCreepage();
                c.xi = xi;
                c.eta = -5e-4;
                c.phi = sin(p->contactAngle) / p->rollingRadius; /* the spin of a coned wheel */
                const wrCreepMethod m[2] = {WR_CREEP_FASTSIM, WR_CREEP_POLACH};
                for (int q = 0; ok && q < 2; q++) {
                    cd.method = m[q];
                    wrCreepResult r;
                    /* Kalker's table ends at a/b = 10: beyond, the refusal is the result */
                    st = wrCreepForces(&cd, &c, &r, NULL, 0, err, sizeof err);
                    hashInt(&f, (long)st);
                    if (st != WR_OK) continue;
                    RT_CHECK(r.warnings == 0); /* the saturating methods never warn */
                    hashCreep(&f, &r);
                }
                (*points)++;
            }
        }
    }
    if (!ok) fprintf(stderr, "  sweep: %s\n", err);
    RT_CHECK(ok);
    for (int w = 0; ok && w < WR_WARN_COUNT; w++) /* the geometry functions' searches too */
        RT_CHECK(wrWheelsetWarningCount(ws, (wrWarning)w) == 0);
    wrWheelsetDestroy(ws);
    wrTrackDestroy(track);
    wrProfileDestroy(wheel);
    wrProfileDestroy(rail);
    *bytes = f.bytes;
    return ok ? f.h : 0;
}

static void test_contact_sweep_is_deterministic(void) {
    long bytesA = 0, bytesB = 0, bytesC = 0;
    int pointsA = 0, pointsB = 0, pointsC = 0;
    uint64_t a = sweep(1e-3, &bytesA, &pointsA);
    uint64_t b = sweep(1e-3, &bytesB, &pointsB);
    uint64_t c = sweep(nextafter(1e-3, 1.0), &bytesC, &pointsC);
    printf("  sweep: %d contact points, %ld bytes hashed; FNV-1a 64: %016llx, rerun %016llx\n",
           pointsA, bytesA, (unsigned long long)a, (unsigned long long)b);
    printf("  the same sweep with xi one ulp larger: %016llx\n", (unsigned long long)c);
    RT_CHECK(pointsA > 100 && bytesA > 10000);
    RT_CHECK(a == b && bytesA == bytesB);
    RT_CHECK(c != a); /* the hash sees a change in the last bit of an input */
#if defined(__x86_64__) && defined(__GLIBC__)
    /* the arithmetic is known to match here (x86-64, glibc's libm): the stored value */
    RT_CHECK(a == GOLDEN_HASH);
    if (a != GOLDEN_HASH)
        fprintf(stderr, "  hash %016llx differs from the stored %016llx\n", (unsigned long long)a,
                GOLDEN_HASH);
#else
    printf("  stored hash (x86-64, glibc) %016llx: %s here (not asserted: another libm may "
           "round a last bit differently)\n",
           GOLDEN_HASH, a == GOLDEN_HASH ? "equal" : "different");
#endif
}

int main(int argc, char **argv) {
    RT_RUN(test_contact_sweep_is_deterministic);
    return rtFinish();
}
