/* wheelrail.c - the wheel-rail coupling of an ODE wheelset body (railode.h).
 *
 * Per wheel k (sigma = +1 left, -1 right) and sub-step:
 *   axle a = R e_y (body y in the world), axle point w = c + sigma e0 a (e0 = half the
 *   distance between the taping lines, wr_geometry.h);
 *   the rail frame (p, t1, t2, n) of that side at s = w_x - x_origin, moved once by
 *   (w - p).t1 so that the axle point lies in the frame's section plane (a vertical
 *   irregularity tilts t1);
 *   pose in the rail frame: y = (w - p).t2, z = (w - p).n, and from the axle's components
 *   (ax, ay, az) = (a.t1, a.t2, a.n) the search's angles: a = Rx(roll) Rz(yaw) e_y, i.e.
 *   roll = atan2(az, ay), yaw = atan2(-ax, sqrt(ay^2 + az^2)) (geometry.c's wheelPoint);
 *   the contact points (contactSearch, the one place a faster search will replace);
 *   for each point: world position q = p + (dx + railX) t1 + railY t2 + railZ n, normal
 *   nc = ny t2 + nz n, t2c = nz t2 - ny n (so t1 x t2c = nc, wr_creep.h);
 *   material velocity of the wheel there vq = v + omega x (q - c), the rail at rest;
 *   penetration rate -vq.nc (the wheel's material point closing on the rail);
 *   Hertz with Hunt-Crossley damping (wrHertzAtContact), creepages (wrCreepages with
 *   V = v.t1, the centre's rolling speed), creep forces (wrCreepForces), applied at q.
 *
 * Integration of the normal contact [choice]: the explicit Hertz force of each sub-step's
 * penetration (a penalty force computed from the geometry, no ODE contact joint).  Why: the
 * Hertz law is nonlinear (N = C d^1.5) with a point that moves over the profiles and may
 * split into tread and flange; an ODE contact joint would linearise it (ERP/CFM from the
 * local stiffness 1.5 C d^0.5, which vanishes at first touch) and hand the creep forces to
 * ODE's friction pyramid, losing FASTSIM, Polach and SHE.  The explicit force is stable when
 * the vertical bounce omega = sqrt(k / m) of a wheel, k = dN/dd, satisfies omega h < 2 (ODE's
 * semi-implicit Euler): for a 1.8 t wheelset at 9 kN per wheel k = 6e8 N/m, omega = 800 1/s,
 * omega h = 0.08 at h = 0.1 ms; the accuracy is shown by the sub-step convergence study of
 * tests/plugin/test_wheelrail.c (halving h).
 *
 * Measured (tests/plugin/test_wheelrail.c, S1002/60E1 at 10 m/s, 1 mm and 1 mrad off centre,
 * dropping into contact, 30 ms): the left normal force against the run at h = 6.25 us differs
 * by 55.6 / 23.5 / 10.2 / 4.2 / 1.4 N at h = 200 / 100 / 50 / 25 / 12.5 us (of 8470 N):
 * first order, 0.28 % at the default 0.1 ms; the height by 0.25 / 0.10 / 0.04 um.  Cost of
 * one wheel per sub-step (full search, Hertz, FASTSIM 20 x 20): 30-50 us on the test machine,
 * almost all in the search (the fast search of the fastcontact work replaces
 * contactSearch).
 *
 * Creep at low speed [choice]: creepages are slip velocities divided by the rolling speed V,
 * undefined at standstill.  Below creepSpeedMin the division is by creepSpeedMin (with the
 * sign of V), so the creep force becomes a viscous law of the slip velocity,
 * F = -(G a b C11 / creepSpeedMin) dv, saturated at mu N.  The explicit creep force has its
 * own step limit: the slip relaxes with rate f (1/m + r^2/I) / V (f = G a b C11 per wheel,
 * m, I the wheelset's mass and spin inertia), which must stay below 2 / h: for 9 kN per
 * wheel (f ~ 2e6 N, I = 112 kg m^2) h = 0.1 ms needs V above ~0.4 m/s, for 100 kN (f ~ 1e7
 * N) about 2 m/s: hence the default 1 m/s for the bare wheelset; a loaded axle needs a larger
 * creepSpeedMin or a shorter sub-step.
 *
 * Outside the range of the theories [choice, RO_WARN_CONTACT_RANGE]: a point whose lateral
 * relative curvature B = (wheelProfileCurvature + railProfileCurvature) / 2 is below 1 % of
 * the rolling one A = cos(contactAngle) / (2 r) (near-conformal: Hertz's ellipse degenerates)
 * is taken with B = 0.01 A; an ellipse with a/b outside Kalker's table [0.1, 10] (flange
 * contacts) enters the creep law at the nearest end with the same area a b (the traction
 * bound and the normal pressure keep their scale).
 *
 * Leaving the rail (RO_ENOCONTACT): no wheel point above the rail; the main contact beyond
 * the wheel's flange tip (the largest radius of the wheel profile, found at creation), i.e.
 * the flange has climbed over the rail head; a smallest gap above liftLimit; a roll or yaw
 * beyond the search's 0.1 rad. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "ro_internal.h"
#include "wr_fast.h"

struct roWheelset {
    roWheelsetDef def;
    char name[64];
    roStepper *st;
    dBodyID body;
    wrWheelRail *wr[2];   /* [0] left, [1] right: the full search (fastContact 0) */
    wrFastContact *fc[2]; /* the fast evaluation (fastContact 1) */
    double e0;            /* m */
    double sTip[2];       /* wheel profile coordinate of the flange tip [m] */
    double originX;       /* the track's x at s = 0 [m] */
    roWheelState state[2];
    long warningCount[RO_WARN_COUNT];
    double seconds;
    long evaluations;
};

static double nowSeconds(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

roWheelsetDef roDefaultWheelsetDef(void) {
    roWheelsetDef d;
    memset(&d, 0, sizeof d);
    d.geometry = wrDefaultGeometryDef();
    d.hertz = wrDefaultHertzContactDef();
    d.hertz.dampingAlpha = RO_WHEEL_DAMPING_ALPHA;
    d.creep = wrDefaultCreepDef();
    d.creepSpeedMin = RO_WHEEL_CREEP_SPEED_MIN;
    d.maxPenetration = 1e-3;
    d.liftLimit = 0.03;
    d.fastContact = 1;
    d.name = NULL;
    d.cookie = RO_COOKIE_WHEELSET;
    return d;
}

#define CHECK(field, lo, loOpen, hi, hiOpen)                                                       \
    do {                                                                                           \
        roStatus s_ = ro_check_range(NULL, "roWheelsetDef." #field, def->field, lo, loOpen, hi,    \
                                     hiOpen, err, errSize);                                        \
        if (s_ != RO_OK) return s_;                                                                \
    } while (0)

static roStatus checkProfile(const char *field, const wrProfile *p, wrProfileKind kind, int need,
                             char *err, size_t errSize) {
    if (!p) {
        if (!need) return RO_OK;
        ro_set_error(err, errSize, "roWheelsetDef.%s is NULL, expected a %s profile", field,
                     kind == WR_PROFILE_WHEEL ? "wheel" : "rail");
        return RO_EINVAL;
    }
    if (wrProfileGetKind(p) != kind) {
        ro_set_error(err, errSize, "roWheelsetDef.%s = '%s' is a %s profile, expected a %s one",
                     field, wrProfileGetName(p), kind == WR_PROFILE_WHEEL ? "rail" : "wheel",
                     kind == WR_PROFILE_WHEEL ? "wheel" : "rail");
        return RO_EINVAL;
    }
    return RO_OK;
}

roStatus roWheelsetDefValidate(const roWheelsetDef *def, char *err, size_t errSize) {
    if (!def || def->cookie != RO_COOKIE_WHEELSET) {
        ro_set_error(err, errSize, "roWheelsetDef was not made by roDefaultWheelsetDef()");
        return RO_EINVAL;
    }
    roStatus s;
    if ((s = checkProfile("wheel", def->wheel, WR_PROFILE_WHEEL, 1, err, errSize)) != RO_OK ||
        (s = checkProfile("rail", def->rail, WR_PROFILE_RAIL, 1, err, errSize)) != RO_OK ||
        (s = checkProfile("wheelRight", def->wheelRight, WR_PROFILE_WHEEL, 0, err, errSize)) !=
            RO_OK ||
        (s = checkProfile("railRight", def->railRight, WR_PROFILE_RAIL, 0, err, errSize)) != RO_OK)
        return s;
    if (!def->track) {
        ro_set_error(err, errSize, "roWheelsetDef.track is NULL, expected the wrTrack it runs on");
        return RO_EINVAL;
    }
    char sub[RO_ERR_MAX];
    if (wrGeometryDefValidate(&def->geometry, sub, sizeof sub) != WR_OK) {
        ro_set_error(err, errSize, "roWheelsetDef.geometry: %s", sub);
        return RO_EINVAL;
    }
    if (def->hertz.cookie != wrDefaultHertzContactDef().cookie) {
        ro_set_error(err, errSize,
                     "roWheelsetDef.hertz was not made by wrDefaultHertzContactDef()");
        return RO_EINVAL;
    }
    if (def->hertz.load != WR_HERTZ_LOAD_PENETRATION) {
        ro_set_error(err, errSize,
                     "roWheelsetDef.hertz.load = %d, expected WR_HERTZ_LOAD_PENETRATION (the "
                     "normal force follows from the penetration)",
                     (int)def->hertz.load);
        return RO_EINVAL;
    }
    CHECK(hertz.wheelE, 0, 1, INFINITY, 1);
    CHECK(hertz.wheelNu, 0, 0, 0.5, 1);
    CHECK(hertz.railE, 0, 1, INFINITY, 1);
    CHECK(hertz.railNu, 0, 0, 0.5, 1);
    if (def->hertz.railLongCurvature != 0.0) {
        ro_set_error(err, errSize,
                     "roWheelsetDef.hertz.railLongCurvature = %g 1/m, expected 0 (the track's "
                     "rail frames give it)",
                     def->hertz.railLongCurvature);
        return RO_EINVAL;
    }
    CHECK(hertz.dampingAlpha, 0, 0, 10, 0);
    double Estar;
    if (wrHertzModulus(def->hertz.wheelE, def->hertz.wheelNu, def->hertz.railE, def->hertz.railNu,
                       &Estar, sub, sizeof sub) != WR_OK ||
        !(Estar >= WR_HERTZ_ESTAR_MIN && Estar <= WR_HERTZ_ESTAR_MAX)) {
        ro_set_error(err, errSize,
                     "roWheelsetDef.hertz.wheelE = %g Pa with railE = %g Pa gives a contact "
                     "modulus outside [%g, %g] Pa",
                     def->hertz.wheelE, def->hertz.railE, WR_HERTZ_ESTAR_MIN, WR_HERTZ_ESTAR_MAX);
        return RO_EINVAL;
    }
    /* the creep def with a valid placeholder ellipse: its own fields are checked */
    wrCreepDef c = def->creep;
    wrCreepDef cd = wrDefaultCreepDef();
    c.a = cd.a;
    c.b = cd.b;
    c.N = cd.N;
    if (wrCreepDefValidate(&c, sub, sizeof sub) != WR_OK) {
        ro_set_error(err, errSize, "roWheelsetDef.creep: %s", sub);
        return RO_EINVAL;
    }
    CHECK(creepSpeedMin, 0, 1, 100, 0);
    CHECK(maxPenetration, 0, 1, 0.01, 0);
    CHECK(liftLimit, 0, 1, 0.5, 0);
    if (def->fastContact != 0 && def->fastContact != 1) {
        ro_set_error(err, errSize,
                     "roWheelsetDef.fastContact = %d is out of range, expected [0, 1]",
                     def->fastContact);
        return RO_EINVAL;
    }
    return RO_OK;
}

/* The wheel profile coordinate of the flange tip: the largest radius (z max) on a 0.1 mm
 * scan refined by golden section; the profile's end when the maximum lies there (a wheel
 * without flange: no contact can pass it). */
static double flangeTip(const wrProfile *w) {
    double y0, y1;
    wrProfileGetRange(w, &y0, &y1);
    int n = (int)ceil((y1 - y0) / 1e-4);
    int best = 0;
    double zb = -INFINITY;
    for (int i = 0; i <= n; i++) {
        double y = i == n ? y1 : y0 + i * 1e-4;
        double z = wrProfileZ(w, y);
        if (z > zb) {
            zb = z;
            best = i;
        }
    }
    if (best == 0) return y0;
    double a = y0 + (best - 1) * 1e-4, b = fmin(y1, y0 + (best + 1) * 1e-4);
    for (int it = 0; it < 40; it++) {
        double c = b - 0.6180339887498949 * (b - a), d = a + 0.6180339887498949 * (b - a);
        if (wrProfileZ(w, c) > wrProfileZ(w, d))
            b = d;
        else
            a = c;
    }
    return 0.5 * (a + b);
}

static void wheelsetDestroy(roWheelset *ws) {
    if (!ws) return;
    wrWheelRailDestroy(ws->wr[0]);
    wrWheelRailDestroy(ws->wr[1]);
    wrFastContactDestroy(ws->fc[0]);
    wrFastContactDestroy(ws->fc[1]);
    free(ws);
}

static void wheelsetDestroySelf(void *self) { wheelsetDestroy(self); }
static roStatus wheelsetBefore(void *self, roStepper *st, double t, double h, char *err,
                               size_t errSize);
static roStatus wheelsetCheck(void *self, double t, int forces, char *err, size_t errSize);

roStatus roStepperAddWheelset(roStepper *st, dBodyID wheelset, const roWheelsetDef *def,
                              roWheelset **out, char *err, size_t errSize) {
    if (out) *out = NULL;
    if (!st) {
        ro_set_error(err, errSize, "roStepperAddWheelset: stepper is NULL");
        return RO_EINVAL;
    }
    roStatus s = roWheelsetDefValidate(def, err, errSize);
    if (s != RO_OK) return s;
    if (!wheelset) {
        ro_set_error(err, errSize, "roStepperAddWheelset: the wheelset body is NULL");
        return RO_EINVAL;
    }
    if (st->started) {
        ro_set_error(err, errSize, "roStepperAddWheelset: the stepper has started");
        return RO_ESTATE;
    }
    if (dBodyGetWorld(wheelset) != st->world) {
        ro_set_error(err, errSize,
                     "roStepperAddWheelset: the wheelset body belongs to another ODE world "
                     "than the stepper's");
        return RO_EINVAL;
    }
    roWheelset *ws = calloc(1, sizeof *ws);
    if (!ws) {
        ro_set_error(err, errSize, "roStepperAddWheelset: out of memory");
        return RO_ENOMEM;
    }
    ws->def = *def;
    snprintf(ws->name, sizeof ws->name, "%s", def->name ? def->name : "wheelset");
    ws->def.name = ws->name;
    ws->st = st;
    ws->body = wheelset;
    ws->e0 = 0.5 * def->geometry.flangeBackSpacing + def->geometry.tapingOffset;
    const wrProfile *wheel[2] = {def->wheel, def->wheelRight ? def->wheelRight : def->wheel};
    const wrProfile *rail[2] = {def->rail, def->railRight ? def->railRight : def->rail};
    char sub[RO_ERR_MAX] = "";
    for (int k = 0; k < 2; k++) {
        wrSide side = k == 0 ? WR_SIDE_LEFT : WR_SIDE_RIGHT;
        wrStatus ws_;
        if (def->fastContact) {
            wrFastContactDef fd = wrDefaultFastContactDef();
            ws_ = wrFastContactCreate(&fd, &def->geometry, def->track, wheel[k], rail[k], side,
                                      &ws->fc[k], sub, sizeof sub);
        } else {
            ws_ = wrWheelRailCreate(&def->geometry, def->track, wheel[k], rail[k], side, &ws->wr[k],
                                    sub, sizeof sub);
        }
        if (ws_ != WR_OK) {
            ro_set_error(err, errSize, "roStepperAddWheelset: %s", sub);
            wheelsetDestroy(ws);
            return (roStatus)ws_;
        }
        ws->sTip[k] = flangeTip(wheel[k]);
    }
    wrRailFrame f;
    if (wrTrackRailFrames(def->track, 0.0, &f, NULL, sub, sizeof sub) != WR_OK) {
        ro_set_error(err, errSize, "roStepperAddWheelset: the track at s = 0: %s", sub);
        wheelsetDestroy(ws);
        return RO_EINVAL;
    }
    ws->originX = f.p[0];
    /* the wheelset spins fast (~60 rad/s at 100 km/h): ODE's first-order rotation update
     * turns the axle of a spinning body that any torque tilts (a held yaw of 0.2 mrad drifted
     * by 3 % in 0.4 s at 22 rad/s); full finite rotations keep it */
    ro_producer pr = {wheelsetBefore,      NULL, wheelsetCheck,
                      wheelsetDestroySelf, ws,   RO_PRODUCER_WHEEL_RAIL};
    s = ro_stepper_add_producer(st, pr, err, errSize);
    if (s != RO_OK) {
        wheelsetDestroy(ws);
        return s;
    }
    dBodySetFiniteRotationMode(wheelset, 1); /* only once the call succeeds */
    dBodySetFiniteRotationAxis(wheelset, 0, 0, 0);
    if (out) *out = ws;
    return RO_OK;
}

/* The contact points of one wheel: the fast evaluation (its own fallback is the full
 * search) or the full search itself. */
static wrStatus contactSearch(roWheelset *ws, int k, const wrWheelPose *pose, wrContactSet *set,
                              char *err, size_t errSize) {
    if (ws->fc[k]) return wrFastContactEvaluate(ws->fc[k], pose, set, err, errSize);
    return wrWheelRailContact(ws->wr[k], pose, set, err, errSize);
}

static double dot3(const double *a, const double *b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static const char *sideName(int k) { return k == 0 ? "left" : "right"; }

/* The contact of wheel k at the sub-step starting at t: fills ws->state[k], adds the forces
 * to the body. */
static roStatus wheelForces(roWheelset *ws, int k, double t, char *err, size_t errSize) {
    const roWheelsetDef *d = &ws->def;
    double sigma = k == 0 ? 1.0 : -1.0;
    roWheelState *S = &ws->state[k];
    memset(S, 0, sizeof *S);
    S->time = t;
    S->yq = NAN;
    const dReal *c = dBodyGetPosition(ws->body), *R = dBodyGetRotation(ws->body);
    const dReal *v = dBodyGetLinearVel(ws->body), *om = dBodyGetAngularVel(ws->body);
    for (int i = 0; i < 3; i++)
        if (!isfinite(c[i]) || !isfinite(v[i]) || !isfinite(om[i])) {
            ro_set_error(err, errSize,
                         "t = %.6f s: %s %s wheel: the body's position or velocity is not "
                         "finite (a contact too stiff for the sub-step, or set from outside?)",
                         t, ws->name, sideName(k));
            return RO_ENAN;
        }
    double a[3] = {R[1], R[5], R[9]};
    double w[3];
    for (int i = 0; i < 3; i++)
        w[i] = c[i] + sigma * ws->e0 * a[i];
    /* the rail frame through the axle point */
    wrRailFrame f;
    char sub[RO_ERR_MAX] = "";
    double s = w[0] - ws->originX;
    double dv[3];
    for (int pass = 0; pass < 2; pass++) {
        wrStatus st = k == 0 ? wrTrackRailFrames(d->track, s, &f, NULL, sub, sizeof sub)
                             : wrTrackRailFrames(d->track, s, NULL, &f, sub, sizeof sub);
        if (st != WR_OK) {
            ro_set_error(err, errSize, "t = %.6f s: %s %s wheel: the track at s = %.6g m: %s", t,
                         ws->name, sideName(k), s, sub);
            return st == WR_ENAN ? RO_ENAN : RO_ENOCONTACT;
        }
        for (int i = 0; i < 3; i++)
            dv[i] = w[i] - f.p[i];
        if (pass == 0) s += dot3(dv, f.t1);
    }
    double dx = dot3(dv, f.t1);
    wrWheelPose pose;
    pose.y = dot3(dv, f.t2);
    pose.z = dot3(dv, f.n);
    double ax = dot3(a, f.t1), ay = dot3(a, f.t2), az = dot3(a, f.n);
    pose.roll = atan2(az, ay);
    pose.yaw = atan2(-ax, sqrt(ay * ay + az * az));
    if (fabs(pose.y) > 0.2) { /* the searches' range of lateral positions */
        ro_set_error(err, errSize,
                     "t = %.6f s: %s %s wheel has left its rail: its axle point is %.4g m "
                     "beside the rail (derailed)",
                     t, ws->name, sideName(k), pose.y);
        return RO_ENOCONTACT;
    }
    if (fabs(pose.roll) > 0.1 || fabs(pose.yaw) > 0.1) {
        ro_set_error(err, errSize,
                     "t = %.6f s: %s %s wheel has left its rail: its axle is turned by roll %.4g "
                     "rad, yaw %.4g rad against the rail, beyond the contact search's 0.1 rad "
                     "(derailed or overturned)",
                     t, ws->name, sideName(k), pose.roll, pose.yaw);
        return RO_ENOCONTACT;
    }
    double r0 = d->geometry.wheelRadius;
    if (pose.z > 1.0) {
        ro_set_error(err, errSize,
                     "t = %.6f s: %s %s wheel has left its rail: its axle is %.4g m above the "
                     "rail (nominal %.4g m)",
                     t, ws->name, sideName(k), pose.z, r0);
        return RO_ENOCONTACT;
    }
    if (pose.z < 0.1) {
        ro_set_error(err, errSize,
                     "t = %.6f s: %s %s wheel: its axle is %.4g m above the rail, sunk into it "
                     "(penetration runaway: the contact too stiff for the sub-step?)",
                     t, ws->name, sideName(k), pose.z);
        return RO_ENAN;
    }
    wrContactSet set;
    wrStatus st = contactSearch(ws, k, &pose, &set, sub, sizeof sub);
    if (st == WR_ENOCONTACT) {
        ro_set_error(err, errSize,
                     "t = %.6f s: %s %s wheel has left its rail: no point of the wheel lies above "
                     "the rail (axle point %.4g m from the rail's gauge point, lateral)",
                     t, ws->name, sideName(k), pose.y);
        return RO_ENOCONTACT;
    }
    if (st != WR_OK) {
        ro_set_error(err, errSize, "t = %.6f s: %s %s wheel: %s", t, ws->name, sideName(k), sub);
        return (roStatus)st;
    }
    S->minGap = set.minGap;
    if (set.warnings) S->warnings |= 1u << RO_WARN_CONTACT_SEARCH;
    const wrContactPoint *mp = &set.pt[set.main];
    if (mp->wheelS < ws->sTip[k] - 1e-4) {
        ro_set_error(err, errSize,
                     "t = %.6f s: %s %s wheel has left its rail: its flange has climbed over the "
                     "rail head (contact at wheel s = %.4g m, beyond the flange tip at %.4g m; "
                     "Y/Q too high, or a lateral push too large)",
                     t, ws->name, sideName(k), mp->wheelS, ws->sTip[k]);
        return RO_ENOCONTACT;
    }
    if (set.minGap > d->liftLimit) {
        ro_set_error(err, errSize,
                     "t = %.6f s: %s %s wheel has left its rail: it is %.4g m above it "
                     "(liftLimit %.4g m)",
                     t, ws->name, sideName(k), set.minGap, d->liftLimit);
        return RO_ENOCONTACT;
    }
    double V = dot3(v, f.t1);
    double Vc = fabs(V) < d->creepSpeedMin ? (V < 0 ? -d->creepSpeedMin : d->creepSpeedMin) : V;
    S->n = set.n;
    for (int j = 0; j < set.n; j++) {
        wrContactPoint p = set.pt[j];
        roWheelContact *o = &S->pt[j];
        o->penetration = p.penetration;
        o->contactAngle = p.contactAngle;
        o->rollingRadius = p.rollingRadius;
        o->wheelS = p.wheelS;
        o->railU = p.railU;
        o->railY = p.railY;
        o->railZ = p.railZ;
        double q[3], nc[3], t2c[3], r[3], vq[3];
        for (int i = 0; i < 3; i++) {
            q[i] = f.p[i] + (dx + p.railX) * f.t1[i] + p.railY * f.t2[i] + p.railZ * f.n[i];
            nc[i] = p.ny * f.t2[i] + p.nz * f.n[i];
            t2c[i] = p.nz * f.t2[i] - p.ny * f.n[i];
            r[i] = q[i] - c[i];
            o->position[i] = q[i];
            o->t1[i] = f.t1[i];
            o->t2[i] = t2c[i];
            o->n[i] = nc[i];
        }
        if (!(p.penetration > 0.0)) continue;
        if (p.contactAngle > RO_FLANGE_CONTACT_ANGLE) S->flange = 1;
        if (p.penetration > d->maxPenetration) {
            ro_set_error(err, errSize,
                         "t = %.6f s: %s %s wheel: penetration %.4g m beyond maxPenetration "
                         "%.4g m at contact angle %.3g rad (a diverging contact: the sub-step "
                         "too long for its stiffness, or an impact too hard)",
                         t, ws->name, sideName(k), p.penetration, d->maxPenetration,
                         p.contactAngle);
            return RO_EUNSTABLE;
        }
        vq[0] = v[0] + om[1] * r[2] - om[2] * r[1];
        vq[1] = v[1] + om[2] * r[0] - om[0] * r[2];
        vq[2] = v[2] + om[0] * r[1] - om[1] * r[0];
        /* near-conformal: the lateral relative curvature raised to 1 % of the rolling one */
        double A = cos(p.contactAngle) / (2.0 * p.rollingRadius);
        double B = 0.5 * (p.wheelProfileCurvature + p.railProfileCurvature);
        if (B < 0.01 * A) {
            p.wheelProfileCurvature = 0.02 * A - p.railProfileCurvature;
            S->warnings |= 1u << RO_WARN_CONTACT_RANGE;
        }
        wrHertzContact hc;
        wrHertzContactDef hd = d->hertz;
        hd.railLongCurvature = f.longCurvature;
        st = wrHertzAtContact(&hd, &p, -dot3(vq, nc), NULL, &hc, sub, sizeof sub);
        if (st != WR_OK) {
            ro_set_error(err, errSize, "t = %.6f s: %s %s wheel, point %d: %s", t, ws->name,
                         sideName(k), j, sub);
            return st == WR_ENAN ? RO_ENAN : (roStatus)st;
        }
        o->normalForce = hc.N;
        o->a = hc.a;
        o->b = hc.b;
        double F[3], Mz = 0.0;
        for (int i = 0; i < 3; i++)
            F[i] = hc.N * nc[i];
        if (hc.N > 0.0 && hc.a >= WR_CREEP_SEMI_AXIS_MIN && hc.b >= WR_CREEP_SEMI_AXIS_MIN) {
            wrCreepKinematics kin;
            memset(&kin, 0, sizeof kin);
            for (int i = 0; i < 3; i++) {
                kin.vWheel[i] = vq[i];
                kin.wWheel[i] = om[i];
                kin.t1[i] = f.t1[i];
                kin.t2[i] = t2c[i];
                kin.n[i] = nc[i];
            }
            kin.V = Vc;
            wrCreepage cr;
            st = wrCreepages(&kin, &cr, sub, sizeof sub);
            wrCreepDef cd = d->creep;
            cd.N = hc.N;
            cd.a = hc.a;
            cd.b = hc.b;
            double ratio = hc.a / hc.b;
            if (ratio < 0.1 || ratio > 10.0) {
                /* just inside the table's ends, which the rounding of a / b may cross */
                double ab = hc.a * hc.b, rc = ratio < 0.1 ? 0.1 * (1 + 1e-12) : 10.0 * (1 - 1e-12);
                cd.a = sqrt(ab * rc);
                cd.b = sqrt(ab / rc);
                S->warnings |= 1u << RO_WARN_CONTACT_RANGE;
            }
            wrCreepResult res;
            if (st == WR_OK) st = wrCreepForces(&cd, &cr, &res, NULL, 0, sub, sizeof sub);
            if (st != WR_OK) {
                ro_set_error(err, errSize, "t = %.6f s: %s %s wheel, point %d: %s", t, ws->name,
                             sideName(k), j, sub);
                return st == WR_ENAN ? RO_ENAN : (roStatus)st;
            }
            if (res.warnings & (1u << WR_WARN_CREEP_BEYOND_FRICTION))
                S->warnings |= 1u << RO_WARN_CREEP_BEYOND_FRICTION;
            o->xi = cr.xi;
            o->eta = cr.eta;
            o->phi = cr.phi;
            o->creepForce[0] = res.Fx;
            o->creepForce[1] = res.Fy;
            o->spinMoment = res.Mz;
            o->slipFraction = res.slipFraction;
            Mz = res.Mz;
            for (int i = 0; i < 3; i++)
                F[i] += res.Fx * f.t1[i] + res.Fy * t2c[i];
        }
        for (int i = 0; i < 3; i++)
            if (!isfinite(F[i]) || !isfinite(Mz)) {
                ro_set_error(err, errSize,
                             "t = %.6f s: %s %s wheel, point %d: the contact force is not finite",
                             t, ws->name, sideName(k), j);
                return RO_ENAN;
            }
        dBodyAddForceAtPos(ws->body, F[0], F[1], F[2], q[0], q[1], q[2]);
        if (Mz != 0.0) dBodyAddTorque(ws->body, Mz * nc[0], Mz * nc[1], Mz * nc[2]);
        for (int i = 0; i < 3; i++)
            S->force[i] += F[i];
    }
    S->Y = -sigma * dot3(S->force, f.t2);
    S->Q = dot3(S->force, f.n);
    S->yq = S->Q > 0.0 ? S->Y / S->Q : NAN;
    return RO_OK;
}

static roStatus wheelsetBefore(void *self, roStepper *st, double t, double h, char *err,
                               size_t errSize) {
    (void)st;
    (void)h;
    roWheelset *ws = self;
    double t0 = nowSeconds();
    roStatus s = RO_OK;
    unsigned warn = 0;
    for (int k = 0; k < 2 && s == RO_OK; k++) {
        s = wheelForces(ws, k, t, err, errSize);
        ws->evaluations++;
        warn |= ws->state[k].warnings;
    }
    for (int w = 0; w < RO_WARN_COUNT; w++)
        if (warn & (1u << w)) ws->warningCount[w]++;
    ws->seconds += nowSeconds() - t0;
    return s;
}

static int finite3(const dReal *v) { return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]); }

static roStatus wheelsetCheck(void *self, double t, int forces, char *err, size_t errSize) {
    const roWheelset *ws = self;
    dBodyID b = ws->body;
    int bad = !finite3(dBodyGetPosition(b)) || !finite3(dBodyGetLinearVel(b)) ||
              !finite3(dBodyGetAngularVel(b)) || !finite3(dBodyGetQuaternion(b));
    int badForce = forces && (!finite3(dBodyGetForce(b)) || !finite3(dBodyGetTorque(b)));
    if (bad || badForce) {
        ro_set_error(err, errSize,
                     "t = %.6f s: %s: %s not finite (a contact too stiff for the ODE sub-step, "
                     "or a NaN set from outside?)",
                     t, ws->name, bad ? "position or velocity" : "force");
        return RO_ENAN;
    }
    return RO_OK;
}

void roWheelsetGetWheel(const roWheelset *ws, wrSide side, roWheelState *s) {
    if (!s) return;
    if (!ws || (side != WR_SIDE_LEFT && side != WR_SIDE_RIGHT)) {
        memset(s, 0, sizeof *s);
        s->time = s->Y = s->Q = s->yq = s->minGap = NAN;
        return;
    }
    *s = ws->state[side == WR_SIDE_LEFT ? 0 : 1];
}

long roWheelsetWarningCount(const roWheelset *ws, roWarning w) {
    if (!ws || (unsigned)w >= RO_WARN_COUNT) return -1;
    return ws->warningCount[w];
}

void roWheelsetTimings(const roWheelset *ws, double *seconds, long *wheelEvaluations) {
    if (seconds) *seconds = ws ? ws->seconds : NAN;
    if (wheelEvaluations) *wheelEvaluations = ws ? ws->evaluations : 0;
}

dBodyID roWheelsetBody(const roWheelset *ws) { return ws ? ws->body : NULL; }
