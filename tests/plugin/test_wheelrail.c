/* test_wheelrail.c - the wheel-rail coupling of an ODE wheelset body (railode.h).
 *
 * The wheelset: 1813 kg, roll and yaw inertia 1120 kg m^2, spin 112 kg m^2 (the Manchester
 * benchmark vehicle's, vehicle.md), no suspension, on the ideal straight track (1435 mm,
 * 1:40) unless a case says otherwise.  It starts on the rigid-wheelset contact of the
 * library (wrWheelsetEquilibrium: both wheels touching with zero gap), spinning at V / r.
 *
 * References, case by case:
 *  - at rest under gravity: the vertical contact forces balance the weight m g (Newton),
 *    each wheel m g / 2 by symmetry;
 *  - held at a yaw angle psi on a carrier at speed V, lateral fixed, free to spin, roll and
 *    bounce: the creepages are eta = -sin(psi) (the spin's velocity at the contact, derived
 *    in the case) and phi from the contact angle; Kalker's linear theory (wr_creep.h,
 *    Kalker's coefficients of the library's table) gives the lateral creep force of each
 *    wheel from the semi-axes; the force measured is the carrier joint's reaction;
 *  - free conical wheelset released with a lateral offset: Klingel's wavelength
 *    2 pi sqrt(r e / lambda) (wheel_rail.md), r the rolling radius and e half the distance
 *    between the contact points of the centred wheelset;
 *  - derailment, NaN, determinism, bad definitions: the contract of railode.h. */
#include "railode.h"
#include "rtest.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

#define MASS 1813.0
#define I_ROLL 1120.0
#define I_SPIN 112.0
#define GRAV 9.81

typedef struct Rig {
    dWorldID world;
    roStepper *st;
    wrProfile *wheel, *rail;
    wrTrack *track;
    dBodyID body;
    roWheelset *ws;
    double rRoll;   /* rolling radius of the centred wheelset [m] */
    double eHalf;   /* half the distance between its contact points [m] */
    double lambdaC; /* the cone's conicity, 0 for S1002 */
} Rig;

typedef struct RigOptions {
    int cone; /* 1: a conical wheel of conicity lambda (0: a cylinder) instead of S1002 */
    double lambda;
    double V;    /* forward speed [m/s] */
    double y0;   /* lateral offset at the start [m] */
    double yaw0; /* yaw at the start [rad] */
    int subSteps;
    wrCreepMethod method;
    double alpha;        /* Hunt-Crossley damping [s/m], NaN: default */
    wrIrregularity *irr; /* borrowed, may be NULL */
} RigOptions;

static RigOptions defaultOptions(void) {
    RigOptions o = {0, 0.0, 0.0, 0.0, 0.0, 10, WR_CREEP_FASTSIM, NAN, NULL};
    return o;
}

static wrProfile *coneProfile(double lambda) {
    /* radius r0 + z, z = -lambda y (wr_profile.h: z down is a larger radius) */
    double y[27], z[27];
    for (int i = 0; i < 27; i++) {
        y[i] = -0.07 + 0.005 * i;
        z[i] = -lambda * y[i];
    }
    wrProfileSplineDef sd = wrDefaultProfileSplineDef();
    wrProfile *p = NULL;
    wrProfileCreateFromPoints(&sd, WR_PROFILE_WHEEL, y, z, 27, &p, NULL, 0);
    return p;
}

static void rigDestroy(Rig *r) {
    roStepperDestroy(r->st);
    if (r->world) dWorldDestroy(r->world);
    wrTrackDestroy(r->track);
    wrProfileDestroy(r->wheel);
    wrProfileDestroy(r->rail);
    memset(r, 0, sizeof *r);
}

/* Builds the rig; 0 with the message in err. */
static int rigCreate(Rig *r, const RigOptions *o, char *err) {
    memset(r, 0, sizeof *r);
    r->lambdaC = o->lambda;
    if (o->cone)
        r->wheel = coneProfile(o->lambda);
    else
        wrProfileCreateS1002(&r->wheel, err, RO_ERR_MAX);
    wrProfileCreate60E1(&r->rail, err, RO_ERR_MAX);
    wrTrackDef td = wrDefaultTrackDef();
    td.irregularity = o->irr;
    if (!r->wheel || !r->rail || wrTrackCreate(&td, &r->track, err, RO_ERR_MAX) != WR_OK) return 0;
    /* the rigid-wheelset contact at (y0, yaw0) */
    wrGeometryDef gd = wrDefaultGeometryDef();
    wrWheelset *geo = NULL;
    if (wrWheelsetCreate(&gd, r->track, r->wheel, r->wheel, r->rail, r->rail, &geo, err,
                         RO_ERR_MAX) != WR_OK)
        return 0;
    wrWheelsetPose pose = {o->y0, 0.0, 0.0, o->yaw0};
    wrContactSet L, Rs;
    wrStatus ws = wrWheelsetEquilibrium(geo, &pose, &L, &Rs, err, RO_ERR_MAX);
    /* the centred wheelset's contact: rolling radius and contact spacing */
    wrWheelsetPose c0 = {0.0, 0.0, 0.0, 0.0};
    wrContactSet L0, R0;
    if (ws == WR_OK) ws = wrWheelsetEquilibrium(geo, &c0, &L0, &R0, err, RO_ERR_MAX);
    wrWheelsetDestroy(geo);
    if (ws != WR_OK) return 0;
    r->rRoll = 0.5 * (L0.pt[L0.main].rollingRadius + R0.pt[R0.main].rollingRadius);
    r->eHalf = 0.5 * (L0.pt[L0.main].trackY - R0.pt[R0.main].trackY);
    r->world = dWorldCreate();
    dWorldSetGravity(r->world, 0, 0, -GRAV);
    roStepperDef sd = roDefaultStepperDef();
    sd.subSteps = o->subSteps;
    if (roStepperCreate(r->world, NULL, &sd, &r->st, err, RO_ERR_MAX) != RO_OK) return 0;
    r->body = dBodyCreate(r->world);
    dMass m;
    dMassSetZero(&m);
    m.mass = MASS;
    m.I[0] = I_ROLL;
    m.I[5] = I_SPIN;
    m.I[10] = I_ROLL;
    dBodySetMass(r->body, &m);
    dBodySetPosition(r->body, 0.0, pose.y, gd.wheelRadius + pose.z);
    dMatrix3 R;
    /* Rx(roll) Rz(yaw) as the search's pose (railode.h's frame: axle = body y) */
    double cr = cos(pose.roll), sr = sin(pose.roll), cy = cos(pose.yaw), sy = sin(pose.yaw);
    double M[3][3] = {{cy, -sy, 0}, {cr * sy, cr * cy, -sr}, {sr * sy, sr * cy, cr}};
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 4; j++)
            R[4 * i + j] = j < 3 ? M[i][j] : 0.0;
    dBodySetRotation(r->body, R);
    double Om = o->V / r->rRoll;
    dBodySetLinearVel(r->body, o->V, 0, 0);
    dBodySetAngularVel(r->body, Om * M[0][1], Om * M[1][1], Om * M[2][1]);
    roWheelsetDef wd = roDefaultWheelsetDef();
    wd.wheel = r->wheel;
    wd.rail = r->rail;
    wd.track = r->track;
    wd.creep.method = o->method;
    if (!isnan(o->alpha)) wd.hertz.dampingAlpha = o->alpha;
    return roStepperAddWheelset(r->st, r->body, &wd, &r->ws, err, RO_ERR_MAX) == RO_OK;
}

/* rigCreate with the test's failure handling: on failure a failed check, the message printed
 * and the rig freed; 1 when it is ready. */
static int rigOpen(Rig *r, const RigOptions *o, char *err) {
    int ok = rigCreate(r, o, err);
    RT_CHECK(ok);
    if (!ok) {
        printf("  %s\n", err);
        rigDestroy(r);
    }
    return ok;
}

static double vertical(const Rig *r, wrSide side) {
    roWheelState s;
    roWheelsetGetWheel(r->ws, side, &s);
    return s.force[2];
}

static void printCost(const char *what, const Rig *r) {
    double sec;
    long n;
    roWheelsetTimings(r->ws, &sec, &n);
    printf("  cost (%s): %.2f us per wheel per sub-step (%ld wheel evaluations, %.3f s)\n", what,
           1e6 * sec / (double)(n > 0 ? n : 1), n, sec);
}

/* (1) At rest under gravity the two wheels carry the weight, each half of it. */
static void test_rest_under_gravity(void) {
    RigOptions o = defaultOptions();
    o.alpha = 10.0; /* the bounce settles in ~20 ms */
    Rig r;
    char err[RO_ERR_MAX] = "";
    if (!rigOpen(&r, &o, err)) return;
    roStatus s = RO_OK;
    double zmin = INFINITY, z0 = dBodyGetPosition(r.body)[2];
    for (int k = 0; k < 500 && s == RO_OK; k++) {
        s = roStepperStep(r.st, err, sizeof err);
        zmin = fmin(zmin, dBodyGetPosition(r.body)[2]);
    }
    RT_CHECK(s == RO_OK);
    if (s != RO_OK) printf("  %s\n", err);
    double QL = vertical(&r, WR_SIDE_LEFT), QR = vertical(&r, WR_SIDE_RIGHT), W = MASS * GRAV;
    roWheelState L;
    roWheelsetGetWheel(r.ws, WR_SIDE_LEFT, &L);
    printf("  after 0.5 s: left %.3f N, right %.3f N, sum %.3f N (m g = %.3f N): sum off by "
           "%.2e, left off m g / 2 by %.2e; drop %.2f um (lowest %.2f um), left penetration "
           "%.2f um, a = %.2f mm, b = %.2f mm\n",
           QL, QR, QL + QR, W, (QL + QR - W) / W, (QL - 0.5 * W) / (0.5 * W),
           1e6 * (z0 - dBodyGetPosition(r.body)[2]), 1e6 * (z0 - zmin), 1e6 * L.pt[0].penetration,
           1e3 * L.pt[0].a, 1e3 * L.pt[0].b);
    RT_REL(QL + QR, W, 1e-3);
    RT_REL(QL, 0.5 * W, 5e-3);
    RT_REL(QR, 0.5 * W, 5e-3);
    for (int w = 0; w < RO_WARN_COUNT; w++)
        RT_CHECK(roWheelsetWarningCount(r.ws, (roWarning)w) == 0);
    printCost("at rest", &r);
    rigDestroy(&r);
}

/* (2) Held at a small yaw psi on a carrier at speed V (lateral and yaw held by ODE motors,
 * free to spin, roll and bounce): the lateral creep force against Kalker's linear theory.
 * Creepages: the wheel spins at Omega about a = (-sin psi, cos psi, 0); at the contact,
 * r = q - c has r_z = -r_roll, so (omega x r)_y = -omega_x r_z = -Omega r_roll sin psi and,
 * rolling freely (Omega r_roll = V), eta = -sin(psi); phi = Omega a.n / V = cos(psi) ny /
 * r_roll.  Linear theory per wheel: Fy = -G a b C22 eta - G (ab)^1.5 C23 phi.  The carrier's
 * lateral reaction is minus the lateral contact force (creep along t2 plus the normal
 * force's lateral part N ny). */
static void yawCase(wrCreepMethod method, int cylinder, double psi, double tol) {
    RigOptions o = defaultOptions();
    o.cone = cylinder;
    o.V = 10.0;
    o.yaw0 = psi;
    o.method = method;
    Rig r;
    char err[RO_ERR_MAX] = "";
    if (!rigOpen(&r, &o, err)) return;
    /* the carrier: motors to the static environment whose target velocities are the
     * carrier's (V, 0) and yaw rate 0 (an ODE kinematic body as the motors' second body
     * lets them drift: measured 2e-6 m/s per step) */
    dJointID lm = dJointCreateLMotor(r.world, 0);
    dJointAttach(lm, r.body, 0);
    dJointSetLMotorNumAxes(lm, 2);
    dJointSetLMotorAxis(lm, 0, 0, 1, 0, 0);
    dJointSetLMotorAxis(lm, 1, 0, 0, 1, 0);
    dJointSetLMotorParam(lm, dParamVel, o.V);
    dJointSetLMotorParam(lm, dParamVel2, 0.0);
    dJointSetLMotorParam(lm, dParamFMax, dInfinity);
    dJointSetLMotorParam(lm, dParamFMax2, dInfinity);
    dJointSetLMotorParam(lm, dParamCFM, 0.0);
    dJointSetLMotorParam(lm, dParamCFM2, 0.0);
    dJointFeedback fb;
    dJointSetFeedback(lm, &fb);
    dJointID am = dJointCreateAMotor(r.world, 0);
    dJointAttach(am, r.body, 0);
    dJointSetAMotorMode(am, dAMotorUser);
    dJointSetAMotorNumAxes(am, 1);
    dJointSetAMotorAxis(am, 0, 0, 0, 0, 1);
    dJointSetAMotorParam(am, dParamFMax, dInfinity);
    dJointSetAMotorParam(am, dParamCFM, 0.0);
    roStatus s = RO_OK;
    for (int k = 0; k < 400 && s == RO_OK; k++) {
        /* the yaw motor's axis: vertical, made orthogonal to the axle, so that it holds the
         * axle's heading and leaves the spin free (world z alone would turn a rolled axle
         * spinning at Omega by Omega * roll) */
        const dReal *R = dBodyGetRotation(r.body);
        double a[3] = {R[1], R[5], R[9]}, e[3] = {-a[2] * a[0], -a[2] * a[1], 1.0 - a[2] * a[2]};
        dJointSetAMotorAxis(am, 0, 0, e[0], e[1], e[2]);
        s = roStepperStep(r.st, err, sizeof err);
    }
    double yawEnd = atan2(-dBodyGetRotation(r.body)[1], dBodyGetRotation(r.body)[5]);
    printf("  yaw held at %.6e rad (start %.6e)\n", yawEnd, psi);
    RT_REL(yawEnd, psi, 1e-3);
    RT_CHECK(s == RO_OK);
    if (s != RO_OK) printf("  %s\n", err);
    wrCreepDef cd = wrDefaultCreepDef();
    double ref = 0.0, lateralContact = 0.0, creepSum = 0.0, refCreep = 0.0;
    for (int side = 0; side < 2; side++) {
        roWheelState w;
        roWheelsetGetWheel(r.ws, side == 0 ? WR_SIDE_LEFT : WR_SIDE_RIGHT, &w);
        for (int j = 0; j < w.n; j++) {
            const roWheelContact *c = &w.pt[j];
            if (c->normalForce <= 0) continue;
            wrKalkerCoeffs kc;
            wrKalkerCoefficients(c->a / c->b, cd.nu, &kc, NULL, 0);
            double ab = c->a * c->b;
            double eta = -sin(psi), phi = cos(psi) * c->n[1] / c->rollingRadius;
            double fy = -cd.G * ab * kc.c22 * eta - cd.G * pow(ab, 1.5) * kc.c23 * phi;
            printf("  %s: N %.1f N, a/b %.3f, eta %.4e (-sin psi %.4e), phi %.4e 1/m (%.4e), "
                   "Fy %.2f N, linear %.2f N, xi %.2e\n",
                   side == 0 ? "left" : "right", c->normalForce, c->a / c->b, c->eta, eta, c->phi,
                   phi, c->creepForce[1], fy, c->xi);
            RT_REL(c->eta, eta, 1e-3);
            ref += fy * c->t2[1] + c->normalForce * c->n[1];
            refCreep += fy * c->t2[1];
            creepSum += c->creepForce[1] * c->t2[1];
            lateralContact += w.force[1];
        }
    }
    double reaction = -fb.f1[1];
    printf("  %s, %s, psi = %.1e rad: carrier's lateral reaction gives a contact force %.3f N, "
           "Kalker's linear theory %.3f N (off by %.2e); lateral creep forces %.3f N, linear "
           "%.3f N (off by %.2e)\n",
           cylinder ? "cylindrical wheels" : "S1002", wrCreepMethodName(method), psi, reaction, ref,
           (reaction - ref) / fabs(ref), creepSum, refCreep,
           (creepSum - refCreep) / fabs(refCreep));
    RT_REL(reaction, ref, tol);
    RT_REL(creepSum, refCreep, tol);
    RT_REL(reaction, lateralContact, 1e-3);
    printCost("yawed, rolling", &r);
    rigDestroy(&r);
}

static void test_yaw_lateral_creep_kalker(void) {
    /* the chain against the theory it evaluates: 2e-3 covers the held yaw (7e-6 relative)
     * and the loads' residual bounce */
    yawCase(WR_CREEP_LINEAR, 0, 2e-4, 2e-3);
    /* FASTSIM (the default) in its linear range: cylindrical wheels, no spin creepage (with
     * S1002's phi = 0.07 1/m the spin's lateral forces, 290 N per wheel in opposite senses,
     * reach 11 % of mu N and FASTSIM's saturation of each shows as 8 % of their small
     * difference), |F| = 3 % of mu N: FASTSIM is within ~1 % of the linear theory there
     * (wheel_rail.md's check); tolerance 2 % */
    yawCase(WR_CREEP_FASTSIM, 1, 2e-5, 2e-2);
    yawCase(WR_CREEP_LINEAR, 1, 2e-5, 2e-3);
    /* the other selectable methods, whose initial slope is Kalker's: Polach's
     * (2 mu N / pi)(eps / (1 + eps^2) + atan eps) -> G a b C22 eta, SHE's t - t^2/3 (1 % at
     * t = 3 %) */
    yawCase(WR_CREEP_POLACH, 1, 2e-5, 2e-2);
    yawCase(WR_CREEP_SHE, 1, 2e-5, 2e-2);
}

/* (3) A free conical wheelset (no suspension, no joint) released at low speed with a 1 mm
 * lateral offset runs Klingel's kinematic sinusoid: its wavelength, measured as the
 * distance travelled between successive zero crossings of the lateral position (linear
 * interpolation between macro steps), against 2 pi sqrt(r e / lambda) with r, e of the
 * centred wheelset's contact (rigCreate).  At V = 5 m/s the wheelset's inertia shifts it by
 * m V^2 / (f22 L) ~ 1e-3 (f22 = G a b C22 ~ 4e6 N); the wheelset's roll moves the contact
 * on the rail crown, a second-order change of lambda (~1 %): tolerance 3 %. */
static void test_klingel_cone(void) {
    const double lambda = 0.1;
    RigOptions o = defaultOptions();
    o.cone = 1;
    o.lambda = lambda;
    o.V = 5.0;
    o.y0 = 1e-3;
    Rig r;
    char err[RO_ERR_MAX] = "";
    if (!rigOpen(&r, &o, err)) return;
    double L = 2 * M_PI * sqrt(r.rRoll * r.eHalf / lambda);
    double xPrev = dBodyGetPosition(r.body)[0], yPrev = dBodyGetPosition(r.body)[1];
    double cross[8];
    int nc = 0;
    double ymax = 0;
    roStatus s = RO_OK;
    double tEnd = 2.6 * L / o.V;
    for (int k = 0; k < (int)(tEnd / 1e-3) && s == RO_OK && nc < 8; k++) {
        s = roStepperStep(r.st, err, sizeof err);
        double x = dBodyGetPosition(r.body)[0], y = dBodyGetPosition(r.body)[1];
        if (fabs(y) > ymax) ymax = fabs(y);
        if ((yPrev < 0) != (y < 0)) cross[nc++] = xPrev + (x - xPrev) * (0 - yPrev) / (y - yPrev);
        xPrev = x;
        yPrev = y;
    }
    RT_CHECK(s == RO_OK);
    if (s != RO_OK) printf("  %s\n", err);
    RT_CHECK(nc >= 4);
    double Lm = NAN;
    if (nc >= 4) Lm = (cross[nc - 1] - cross[nc - 1 - 2 * ((nc - 1) / 2)]) / ((nc - 1) / 2);
    printf("  cone lambda = %.3f, r = %.5f m, e = %.5f m: Klingel %.4f m; measured %.4f m "
           "(%d zero crossings, off by %.2e), speed at the end %.4f m/s, largest |y| %.3f mm\n",
           lambda, r.rRoll, r.eHalf, L, Lm, nc, (Lm - L) / L, dBodyGetLinearVel(r.body)[0],
           1e3 * ymax);
    RT_REL(Lm, L, 3e-2);
    printCost("free, rolling", &r);
    rigDestroy(&r);
}

static int contains(const char *s, const char *what) { return strstr(s, what) != NULL; }

/* (4) A wheel leaving its rail stops the run with RO_ENOCONTACT naming the time, the wheel and
 * the cause; a NaN with RO_ENAN, a penetration runaway with RO_EUNSTABLE; never an abort.  The
 * push: an ODE linear motor along y whose force is capped at 60 kN, 3.4 times the wheelset's weight
 * (Y/Q far beyond Nadal's limit ~1.3 for S1002's 70 degree flank at mu 0.3). */
static void test_derailment_stops_the_run(void) {
    RigOptions o = defaultOptions();
    o.V = 10.0;
    Rig r;
    char err[RO_ERR_MAX] = "";
    if (!rigOpen(&r, &o, err)) return;
    dJointID push = dJointCreateLMotor(r.world, 0);
    dJointAttach(push, r.body, 0);
    dJointSetLMotorNumAxes(push, 1);
    dJointSetLMotorAxis(push, 0, 0, 0, 1, 0);
    dJointSetLMotorParam(push, dParamVel, 5.0);
    dJointSetLMotorParam(push, dParamFMax, 6e4);
    roStatus s = RO_OK;
    int k = 0;
    double yqMax = 0;
    for (; k < 2000 && s == RO_OK; k++) {
        s = roStepperStep(r.st, err, sizeof err);
        roWheelState w;
        roWheelsetGetWheel(r.ws, WR_SIDE_LEFT, &w);
        if (s == RO_OK && w.yq > yqMax) yqMax = w.yq;
    }
    printf("  after %d ms (largest left Y/Q %.2f): %s: %s\n", k, yqMax, roStatusName(s), err);
    RT_CHECK(s == RO_ENOCONTACT);
    RT_CHECK(contains(err, "t = "));
    RT_CHECK(contains(err, "left wheel") || contains(err, "right wheel"));
    RT_CHECK(contains(err, "left its rail"));
    RT_CHECK(yqMax > 1.0);
    RT_CHECK(roStepperStep(r.st, err, sizeof err) == RO_ESTATE);
    rigDestroy(&r);

    /* a NaN set from outside */
    int ok = rigCreate(&r, &o, err);
    RT_CHECK(ok);
    if (ok) {
        RT_CHECK(roStepperStep(r.st, err, sizeof err) == RO_OK);
        dBodySetLinearVel(r.body, NAN, 0, 0);
        s = roStepperStep(r.st, err, sizeof err);
        printf("  NaN velocity: %s: %s\n", roStatusName(s), err);
        RT_CHECK(s == RO_ENAN);
        RT_CHECK(contains(err, "t = 0.001000 s"));
    }
    rigDestroy(&r);

    /* a penetration runaway: thrown down onto the rails at 30 m/s */
    ok = rigCreate(&r, &o, err);
    RT_CHECK(ok);
    if (ok) {
        dBodySetLinearVel(r.body, 10.0, 0, -30.0);
        s = roStepperStep(r.st, err, sizeof err);
        printf("  thrown down at 30 m/s: %s: %s\n", roStatusName(s), err);
        RT_CHECK(s == RO_EUNSTABLE);
        RT_CHECK(contains(err, "penetration"));
    }
    rigDestroy(&r);
}

/* The bodies' state and every wheel figure after a run, hashed bit for bit. */
static unsigned long long runHash(void) {
    RigOptions o = defaultOptions();
    o.V = 10.0;
    o.y0 = 1e-3;
    o.yaw0 = 1e-3;
    Rig r;
    char err[RO_ERR_MAX] = "";
    if (!rigCreate(&r, &o, err)) {
        printf("  %s\n", err);
        rigDestroy(&r);
        return 0;
    }
    unsigned long long h = RT_HASH_START;
    for (int k = 0; k < 100; k++) {
        if (roStepperStep(r.st, err, sizeof err) != RO_OK) {
            printf("  %s\n", err);
            break;
        }
        for (int side = 0; side < 2; side++) {
            roWheelState w;
            roWheelsetGetWheel(r.ws, side == 0 ? WR_SIDE_LEFT : WR_SIDE_RIGHT, &w);
            h = rtHash(h, &w.force, sizeof w.force);
            for (int j = 0; j < w.n; j++)
                h = rtHash(h, &w.pt[j], sizeof w.pt[j]);
        }
    }
    h = rtHash(h, dBodyGetPosition(r.body), 3 * sizeof(dReal));
    h = rtHash(h, dBodyGetQuaternion(r.body), 4 * sizeof(dReal));
    h = rtHash(h, dBodyGetLinearVel(r.body), 3 * sizeof(dReal));
    h = rtHash(h, dBodyGetAngularVel(r.body), 3 * sizeof(dReal));
    rigDestroy(&r);
    return h;
}

/* (5) Two runs give bit-identical states. */
static void test_determinism(void) {
    unsigned long long a = runHash(), b = runHash();
    printf("  hashes %016llx %016llx\n", a, b);
    RT_CHECK(a != 0 && a == b);
}

/* (6) Bad definitions are refused naming the field, before any ODE call (the body's finite
 * rotation mode, which a successful add sets, stays off). */
static void test_bad_definitions(void) {
    char err[RO_ERR_MAX];
    wrProfile *wheel = NULL, *rail = NULL;
    wrTrack *track = NULL;
    wrProfileCreateS1002(&wheel, NULL, 0);
    wrProfileCreate60E1(&rail, NULL, 0);
    wrTrackDef td = wrDefaultTrackDef();
    wrTrackCreate(&td, &track, NULL, 0);
    dWorldID world = dWorldCreate(), other = dWorldCreate();
    roStepperDef sd = roDefaultStepperDef();
    roStepper *st = NULL;
    roStepperCreate(world, NULL, &sd, &st, NULL, 0);
    dBodyID body = dBodyCreate(world), foreign = dBodyCreate(other);
    roWheelsetDef good = roDefaultWheelsetDef();
    good.wheel = wheel;
    good.rail = rail;
    good.track = track;
    struct {
        const char *what, *expect;
        roWheelsetDef d;
    } bad[16];
    int n = 0;
#define BAD(field, value, text)                                                                    \
    do {                                                                                           \
        bad[n].d = good;                                                                           \
        bad[n].d.field = value;                                                                    \
        bad[n].what = #field " = " #value;                                                         \
        bad[n].expect = text;                                                                      \
        n++;                                                                                       \
    } while (0)
    BAD(cookie, 0, "was not made by roDefaultWheelsetDef()");
    BAD(wheel, NULL, "roWheelsetDef.wheel is NULL");
    BAD(wheel, rail, "roWheelsetDef.wheel = '60E1' is a rail profile");
    BAD(railRight, wheel, "roWheelsetDef.railRight = 'S1002' is a wheel profile");
    BAD(track, NULL, "roWheelsetDef.track is NULL");
    BAD(geometry.wheelRadius, 5.0, "roWheelsetDef.geometry: wrGeometryDef.wheelRadius");
    BAD(hertz.dampingAlpha, 20.0, "roWheelsetDef.hertz.dampingAlpha = 20 is out of range");
    BAD(hertz.load, WR_HERTZ_LOAD_FORCE, "roWheelsetDef.hertz.load");
    BAD(hertz.wheelNu, 0.5, "roWheelsetDef.hertz.wheelNu = 0.5 is out of range");
    BAD(creep.mu, -1.0, "roWheelsetDef.creep: wrCreepDef.mu");
    BAD(creep.method, (wrCreepMethod)7, "roWheelsetDef.creep: wrCreepDef.method");
    BAD(creepSpeedMin, 0.0, "roWheelsetDef.creepSpeedMin = 0 is out of range, expected (0, 100]");
    BAD(maxPenetration, NAN, "roWheelsetDef.maxPenetration = nan is not a finite number");
    BAD(liftLimit, 1.0, "roWheelsetDef.liftLimit = 1 is out of range, expected (0, 0.5]");
#undef BAD
    for (int i = 0; i < n; i++) {
        roWheelset *ws = (roWheelset *)1;
        err[0] = 0;
        roStatus s = roStepperAddWheelset(st, body, &bad[i].d, &ws, err, sizeof err);
        int okText = contains(err, bad[i].expect);
        printf("  %-40s -> %s: %s\n", bad[i].what, roStatusName(s), err);
        RT_CHECK(s == RO_EINVAL && ws == NULL && okText);
        RT_CHECK(roWheelsetDefValidate(&bad[i].d, NULL, 0) == RO_EINVAL);
    }
    RT_CHECK(dBodyGetFiniteRotationMode(body) == 0);
    roWheelset *ws = NULL;
    RT_CHECK(roStepperAddWheelset(st, NULL, &good, &ws, err, sizeof err) == RO_EINVAL);
    RT_CHECK(roStepperAddWheelset(st, foreign, &good, &ws, err, sizeof err) == RO_EINVAL);
    printf("  foreign body: %s\n", err);
    RT_CHECK(contains(err, "another ODE world"));
    RT_CHECK(roStepperAddWheelset(NULL, body, &good, &ws, err, sizeof err) == RO_EINVAL);
    RT_CHECK(roWheelsetDefValidate(&good, err, sizeof err) == RO_OK);
    RT_CHECK(roStepperAddWheelset(st, body, &good, &ws, err, sizeof err) == RO_OK);
    RT_CHECK(dBodyGetFiniteRotationMode(body) == 1);
    RT_CHECK(roStepperStart(st, err, sizeof err) == RO_OK);
    roWheelset *late = NULL;
    RT_CHECK(roStepperAddWheelset(st, body, &good, &late, err, sizeof err) == RO_ESTATE);
    RT_CHECK(late == NULL);
    /* accessors on NULL and out-of-range input */
    roWheelState w;
    roWheelsetGetWheel(NULL, WR_SIDE_LEFT, &w);
    RT_CHECK(isnan(w.Q));
    RT_CHECK(roWheelsetWarningCount(ws, RO_WARN_COUNT) == -1);
    RT_CHECK(roWheelsetWarningCount(NULL, RO_WARN_CONTACT_RANGE) == -1);
    RT_CHECK(roWheelsetBody(ws) == body);
    roStepperDestroy(st);
    dWorldDestroy(world);
    dWorldDestroy(other);
    wrTrackDestroy(track);
    wrProfileDestroy(wheel);
    wrProfileDestroy(rail);
}

/* The integration of the normal contact (explicit Hertz at the ODE sub-step, wheelrail.c):
 * an S1002 wheelset at 10 m/s with 1 mm lateral offset and 1 mrad yaw, started on the
 * zero-gap contact so that it drops into its Hertz approach and bounces (~130 Hz, 3 %
 * damped), run for 30 ms at h = 0.2 ms ... 6.25 us; the left wheel's normal force, the
 * lateral and vertical positions at the end against the finest run.  ODE's semi-implicit
 * Euler is first order: the differences should halve with h.  Checks: at the default
 * h = 0.1 ms the normal force within 1 % of the static wheel load of the finest run, and
 * the differences shrinking by more than 1.5 per halving from there down. */
typedef struct ConvResult {
    double N, y, z;
} ConvResult;

static int convRun(int subSteps, ConvResult *out) {
    RigOptions o = defaultOptions();
    o.V = 10.0;
    o.y0 = 1e-3;
    o.yaw0 = 1e-3;
    o.subSteps = subSteps;
    Rig r;
    char err[RO_ERR_MAX] = "";
    int ok = rigCreate(&r, &o, err);
    for (int k = 0; ok && k < 30; k++)
        ok = roStepperStep(r.st, err, sizeof err) == RO_OK;
    if (!ok) printf("  subSteps %d: %s\n", subSteps, err);
    roWheelState w;
    roWheelsetGetWheel(r.ws, WR_SIDE_LEFT, &w);
    out->N = 0;
    for (int j = 0; j < w.n; j++)
        out->N += w.pt[j].normalForce;
    out->y = dBodyGetPosition(r.body)[1];
    out->z = dBodyGetPosition(r.body)[2];
    rigDestroy(&r);
    return ok;
}

static void test_substep_convergence(void) {
    enum { NS = 6 };
    const int sub[NS] = {5, 10, 20, 40, 80, 160};
    ConvResult res[NS];
    for (int i = 0; i < NS; i++)
        RT_CHECK(convRun(sub[i], &res[i]));
    const ConvResult *ref = &res[NS - 1];
    double eN[NS], ey[NS], ez[NS];
    printf("  h [us]   N_left [N]        dN [N]      dy [um]     dz [um]   (vs h = %.2f us)\n",
           1e3 / sub[NS - 1]);
    for (int i = 0; i < NS; i++) {
        eN[i] = fabs(res[i].N - ref->N);
        ey[i] = fabs(res[i].y - ref->y);
        ez[i] = fabs(res[i].z - ref->z);
        printf("  %7.2f  %12.4f  %12.4e  %10.4e  %10.4e\n", 1e3 / sub[i], res[i].N, eN[i],
               1e6 * ey[i], 1e6 * ez[i]);
    }
    for (int i = 1; i + 2 < NS; i++)
        printf("  halving h = %.2f us: dN ratio %.2f, dz ratio %.2f\n", 1e3 / sub[i],
               eN[i] / eN[i + 1], ez[i] / ez[i + 1]);
    RT_CHECK(eN[1] < 1e-2 * ref->N);
    for (int i = 1; i + 2 < NS; i++) {
        RT_CHECK(eN[i] > 1.5 * eN[i + 1]);
        RT_CHECK(ez[i] > 1.5 * ez[i + 1]);
    }
}

/* The same with S1002 on 60E1 1:40 released at 3 mm: each full cycle's wavelength against
 * the one of the library's equivalent conicity at that cycle's amplitude (half its
 * peak-to-peak lateral motion; wrEquivalentConicity on the rigid-wheelset rolling radius
 * difference, EN 15302's nonlinear integration, r0 = 0.46 m, e0 = 0.75 m).  The tolerance,
 * 5 %, covers what the kinematic reference leaves out: the gravitational stiffness of the
 * changing contact angles and the spin, which S1002's curved tread has and a cone has not,
 * and EN 15302's nominal r0, e0 against the contact's own (the cone's e = 0.740 m: -0.7 % in
 * the wavelength).  Measured: +2.9 % on each of three cycles. */
static void test_klingel_s1002(void) {
    RigOptions o = defaultOptions();
    o.V = 5.0;
    o.y0 = 3e-3;
    Rig r;
    char err[RO_ERR_MAX] = "";
    if (!rigOpen(&r, &o, err)) return;
    /* the rolling radius difference of the rigid wheelset, every 0.1 mm over +-10 mm */
    enum { NY = 201 };
    double yt[NY], dr[NY];
    wrGeometryRow rows[NY];
    for (int i = 0; i < NY; i++)
        yt[i] = -0.01 + 1e-4 * i;
    wrGeometryDef gd = wrDefaultGeometryDef();
    wrWheelset *geo = NULL;
    RT_CHECK(wrWheelsetCreate(&gd, r.track, r.wheel, r.wheel, r.rail, r.rail, &geo, err,
                              sizeof err) == WR_OK);
    RT_CHECK(wrWheelsetGeometryFunctions(geo, yt, NY, rows, err, sizeof err) == WR_OK);
    for (int i = 0; i < NY; i++)
        dr[i] = rows[i].dr;
    wrWheelsetDestroy(geo);
    double xPrev = dBodyGetPosition(r.body)[0], yPrev = dBodyGetPosition(r.body)[1];
    double cross[8], ymin[8], ymax[8];
    int nc = 0;
    roStatus s = RO_OK;
    for (int k = 0; k < 6000 && s == RO_OK && nc < 5; k++) {
        s = roStepperStep(r.st, err, sizeof err);
        double x = dBodyGetPosition(r.body)[0], y = dBodyGetPosition(r.body)[1];
        if ((yPrev < 0) != (y < 0)) {
            cross[nc] = xPrev + (x - xPrev) * (0 - yPrev) / (y - yPrev);
            ymin[nc] = ymax[nc] = 0.0;
            nc++;
        }
        if (nc > 0) {
            ymin[nc - 1] = fmin(ymin[nc - 1], y);
            ymax[nc - 1] = fmax(ymax[nc - 1], y);
        }
        xPrev = x;
        yPrev = y;
    }
    RT_CHECK(s == RO_OK);
    if (s != RO_OK) printf("  %s\n", err);
    RT_CHECK(nc >= 3);
    for (int c = 0; c + 2 < nc; c++) {
        double Lm = cross[c + 2] - cross[c];
        /* the cycle's two half-waves: its largest excursion on either side */
        double lo = fmin(ymin[c], ymin[c + 1]), hi = fmax(ymax[c], ymax[c + 1]);
        double amp = 0.5 * (hi - lo), lam = NAN, Le = NAN;
        wrStatus ws = wrEquivalentConicity(yt, dr, NY, amp, 0.46, 0.75, &lam, &Le, err, sizeof err);
        RT_CHECK(ws == WR_OK);
        printf("  cycle %d: amplitude %.3f mm, wavelength %.4f m; equivalent conicity %.4f, its "
               "wavelength %.4f m (off by %.2e)\n",
               c, 1e3 * amp, Lm, lam, Le, (Lm - Le) / Le);
        RT_REL(Lm, Le, 5e-2);
    }
    printCost("S1002, free", &r);
    rigDestroy(&r);
}

/* The rails' irregularity where each wheel is: vertical level and cross level of wavelength
 * 10 m (A = 0.5 mm on the left rail, -0.25 mm on the right, in phase) run over at 5 m/s
 * (0.5 Hz, far below the 130 Hz bounce: quasi-static, the following acceleration A k^2 V^2 =
 * 5e-3 m/s^2 changes the load by 5e-4 and the approach by 3e-4 of its 16 um).  Reference:
 * the wheelset rides its rails rigidly, so its height follows the mean of the two rail
 * heights and its roll the section's, asin((zL - zR) / |pL - pR|) (wr_track.h's sleeper
 * line), at its own x; checked as the spread of (measured - reference) after the start's
 * settling, within 1 % of the irregularity. */
static void test_irregularity_followed(void) {
    enum { NS = 201 };
    double sv[NS], yL[NS], zL[NS], yR[NS], zR[NS];
    const double A = 5e-4, wl = 10.0;
    for (int i = 0; i < NS; i++) {
        sv[i] = -10.0 + 0.1 * i;
        double u = sin(2 * M_PI * sv[i] / wl);
        if (i == NS - 1) u = sin(2 * M_PI * sv[0] / wl);
        yL[i] = yR[i] = 0.0;
        zL[i] = A * u;
        zR[i] = -0.5 * A * u;
    }
    wrIrregularity *irr = NULL;
    char err[RO_ERR_MAX] = "";
    RT_CHECK(wrIrregularityFromSamples(NS, sv, yL, zL, yR, zR, 1, &irr, err, sizeof err) == WR_OK);
    RigOptions o = defaultOptions();
    o.V = 5.0;
    o.irr = irr;
    Rig r;
    int ok = rigCreate(&r, &o, err);
    RT_CHECK(ok);
    if (!ok) {
        printf("  %s\n", err);
        rigDestroy(&r);
        wrIrregularityDestroy(irr);
        return;
    }
    double zlo = INFINITY, zhi = -INFINITY, rlo = INFINITY, rhi = -INFINITY;
    roStatus s = RO_OK;
    for (int k = 0; k < 1500 && s == RO_OK; k++) {
        s = roStepperStep(r.st, err, sizeof err);
        if (k < 300) continue;
        const dReal *p = dBodyGetPosition(r.body), *R = dBodyGetRotation(r.body);
        wrRailFrame fl, fr;
        wrTrackRailFrames(r.track, p[0], &fl, &fr, NULL, 0);
        double dz = fl.p[2] - fr.p[2], dy = fl.p[1] - fr.p[1];
        double zref = 0.5 * (fl.p[2] + fr.p[2]), rollRef = asin(dz / sqrt(dz * dz + dy * dy));
        double roll = asin(R[9]);
        zlo = fmin(zlo, p[2] - zref);
        zhi = fmax(zhi, p[2] - zref);
        rlo = fmin(rlo, roll - rollRef);
        rhi = fmax(rhi, roll - rollRef);
    }
    RT_CHECK(s == RO_OK);
    if (s != RO_OK) printf("  %s\n", err);
    double rollAmp = 1.5 * A / 1.435;
    printf("  over 6 m: height - rails' mean spreads %.3f um (level amplitude %.0f um), roll - "
           "section's %.3f urad (cross-level amplitude %.1f urad)\n",
           1e6 * (zhi - zlo), 1e6 * 0.25 * A, 1e6 * (rhi - rlo), 1e6 * rollAmp);
    RT_CHECK(zhi - zlo < 1e-2 * 0.25 * A * 2);
    RT_CHECK(rhi - rlo < 1e-2 * rollAmp * 2);
    rigDestroy(&r);
    wrIrregularityDestroy(irr);
}

int main(int argc, char **argv) {
    dInitODE2(0);
    RT_RUN(test_rest_under_gravity);
    RT_RUN(test_yaw_lateral_creep_kalker);
    RT_RUN(test_irregularity_followed);
    RT_RUN(test_klingel_cone);
    RT_RUN(test_klingel_s1002);
    RT_RUN(test_substep_convergence);
    RT_RUN(test_derailment_stops_the_run);
    RT_RUN(test_determinism);
    RT_RUN(test_bad_definitions);
    dCloseODE();
    return rtFinish();
}
