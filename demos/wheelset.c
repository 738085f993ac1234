/* wheelset.c - the contact of one wheelset on its track at one pose: per wheel and contact
 * point the contact geometry, the Hertz ellipse, the creepages and the creep forces, the
 * quantities the Manchester contact benchmark (Shackleton & Iwnicki, Vehicle System Dynamics
 * 46, 2008) tabulates per lateral shift and yaw.
 *
 * Shows the library's whole chain for a wheelset: wrWheelsetCreate, the rigid-wheelset
 * constraint (wrWheelsetEquilibrium), the contact search (wrWheelsetContact), Hertz
 * (wrHertzAtContact), creepages (wrCreepages) and creep forces (wrCreepForces), with the
 * wheelset pressed onto the rails until each wheel carries the wheel load.
 *
 *   wheelset                                S1002 on 60E1 1:40, centred, 100 kN per wheel
 *   wheelset --shift-mm 4 --yaw-mrad 2 --method polach --load 80000
 *   wheelset --height-mm -0.1 --roll-mrad 0 (a given pose: the loads follow from it)
 *
 * Kinematics (a [choice] of this program, the benchmark's steady case): the wheelset centre
 * moves along the track at the speed V with no lateral velocity and no yaw rate, and spins
 * about its axle at Omega = V / r0 (r0 the nominal radius): the free rolling of the centred
 * wheelset.  At a contact point at r from the centre (track frame) the wheel's velocity is
 * (V, 0, 0) + omega x r, omega = Omega * axle, axle = Rz(yaw) Rx(roll) (0, 1, 0); the rail is
 * at rest.  Contact frame (wr_creep.h): t1 along the rail (track x), n the point's normal
 * (0, ny, nz), t2 = n x t1.
 *
 * Load ([choice]): the wheel load is the vertical part of the normal forces of the wheel's
 * points, sum N_i nz_i; the vertical part of the creep forces (|F| sin(contactAngle), below
 * mu N sin(contactAngle)) is not counted.  The pose's height and roll are solved by Newton's
 * method (finite-difference Jacobian) so that both wheels carry the load, starting from the
 * rigid-wheelset constraint (zero gaps) pressed in by the Hertz approach of the load.
 *
 * Sections: options, set-up, load solve, per-point evaluation, output. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "wr_creep.h"
#include "wr_geometry.h"
#include "wr_hertz.h"
#include "wr_profile.h"

typedef struct {
    const char *wheel, *rail;
    double gauge, flangeBack, incl, radius; /* mm, 1:N, mm */
    double shift, yaw, roll, height;        /* mm, mrad, mrad, mm */
    double load, speed, mu;                 /* N, km/h, - */
    int method;                             /* index into kMethodNames */
    int givenPose, timing;
    int wheelMirrorY, wheelMirrorZ, railMirrorY, railMirrorZ;
    double railCant; /* 1:N already in the rail file, 0 none; used when railCantGiven */
    int railCantGiven;
} options;

enum {
    O_WHEEL,
    O_RAIL,
    O_GAUGE,
    O_FLANGE_BACK,
    O_INCLINATION,
    O_RADIUS,
    O_SHIFT,
    O_YAW,
    O_ROLL,
    O_HEIGHT,
    O_LOAD,
    O_SPEED,
    O_MU,
    O_METHOD,
    O_TIMING,
    O_WHEEL_MIRROR_Y,
    O_WHEEL_MIRROR_Z,
    O_RAIL_MIRROR_Y,
    O_RAIL_MIRROR_Z,
    O_RAIL_CANT,
    O_COUNT
};
static const cliOption kOptions[O_COUNT] = {{"wheel", 1},
                                            {"rail", 1},
                                            {"gauge-mm", 1},
                                            {"flange-back-mm", 1},
                                            {"inclination", 1},
                                            {"radius-mm", 1},
                                            {"shift-mm", 1},
                                            {"yaw-mrad", 1},
                                            {"roll-mrad", 1},
                                            {"height-mm", 1},
                                            {"load", 1},
                                            {"speed-kmh", 1},
                                            {"mu", 1},
                                            {"method", 1},
                                            {"timing", 0},
                                            {"wheel-mirror-y", 0},
                                            {"wheel-mirror-z", 0},
                                            {"rail-mirror-y", 0},
                                            {"rail-mirror-z", 0},
                                            {"rail-cant", 1}};

static const char *const kMethodNames[] = {"fastsim", "linear", "polach", "she"};
static const wrCreepMethod kMethodOf[] = {WR_CREEP_FASTSIM, WR_CREEP_LINEAR, WR_CREEP_POLACH,
                                          WR_CREEP_SHE};

/* A patch counts as fully sliding when FASTSIM finds every cell sliding, or, for the methods
 * without a grid, when the force reaches mu N to within this fraction ([choice]: SHE reaches
 * mu N exactly at three times the saturation creepage; Polach approaches it asymptotically;
 * the linear theory's force beyond mu N is flagged as sliding, with its warning) */
#define WHEELSET_SLIDING_FRACTION 0.99

static void usage(FILE *f) {
    fprintf(
        f,
        "usage: wheelset [options]\n"
        "The contact of one wheelset on its track at one pose: per wheel and contact point\n"
        "the contact position, angle and rolling radius, the Hertz ellipse, the creepages and\n"
        "the creep forces in the contact and track frames (CSV on stdout), as tabulated by the\n"
        "Manchester contact benchmark.  Lengths in mm, angles in mrad, as the names say.\n"
        "Pose:\n"
        "  --shift-mm MM            lateral shift of the wheelset to the left, mm, [-12, 12] (0)\n"
        "  --yaw-mrad MRAD          yaw, nose to the left positive, mrad, [-100, 100] (0);\n"
        "                           beyond 20 the search warns WR_WARN_YAW_BEYOND_SECOND_ORDER\n"
        "  --height-mm MM --roll-mrad MRAD   a given height of the axle centre above r0, mm,\n"
        "                           (-50, 50), and roll (left wheel up), mrad, [-100, 100]:\n"
        "                           together; the normal forces then follow from the\n"
        "                           penetrations.  Without them the wheelset is pressed onto\n"
        "                           the rails until each wheel carries --load (height and roll\n"
        "                           solved, from the rigid-wheelset constraint)\n"
        "  --load N                 vertical wheel load, N, (0, 1e6] (1e5); not with --height-mm\n"
        "Motion and contact:\n"
        "  --speed-kmh KMH          forward speed, km/h, [1, 600] (100); the wheelset spins at\n"
        "                           V / r0 (free rolling of the centred wheelset)\n"
        "  --mu MU                  friction coefficient, (0, 10] (0.3)\n"
        "  --method M               fastsim | linear | polach | she (fastsim, 20 x 20 grid)\n"
        "Track and profiles:\n"
        "  --wheel s1002|FILE       wheel profile: analytic S1002 (default) or a .prw /\n"
        "                           two-column file\n"
        "  --rail 60e1|FILE         rail profile: analytic 60E1 (default) or a .prr / two-column\n"
        "                           file (untilted, or say its cant with --rail-cant)\n"
        "  --wheel-mirror-y, --wheel-mirror-z, --rail-mirror-y, --rail-mirror-z\n"
        "                           with a profile file: mirror its y (z) after the file's own\n"
        "                           transformations (conventions of wr_profile.h)\n"
        "  --rail-cant N            with a rail file: the file is already canted 1:N; it is\n"
        "                           turned back before --inclination cants it.  0 (none) or\n"
        "                           [10, 1e6].  A rail file whose head looks tilted is refused\n"
        "                           (exit 2) unless --rail-cant is given\n"
        "  --gauge-mm MM            track gauge, mm, [1000, 1700] (1435)\n"
        "  --flange-back-mm MM      flange-back spacing, mm, [900, 1700] (1360); with the gauge:\n"
        "                           gauge - 240 <= flange-back <= gauge\n"
        "  --inclination N          rail inclination 1:N, 0 (none) or [10, 1e6] (40)\n"
        "  --radius-mm MM           nominal wheel radius r0, mm, [200, 800] (460)\n"
        "  --timing                 also print the cost of one evaluation of both wheels\n"
        "                           (search + Hertz + creepages + creep forces) and of the\n"
        "                           load solve ('# ..._time' lines)\n");
    fprintf(
        f, "  -h, --help               this text\n"
           "Output: one CSV row per contact point (side L or R, point index from the flange):\n"
           "side,point,wheelS_mm,railU_mm,trackX_mm,trackY_mm,trackZ_mm,contactAngle_rad,\n"
           "rollingRadius_mm,penetration_um,N_N,a_mm,b_mm,C11,C22,C23,C33,xi,eta,phi_1/m,Fx_N,\n"
           "Fy_N,Mz_Nm,trackFx_N,trackFy_N,trackFz_N,slip_fraction,sliding.  Fx, Fy, Mz: the\n"
           "rail's force on the wheel in the contact frame (t1 along the rail, t2 lateral in the\n"
           "tangent plane, n the normal into the wheel; wr_creep.h); trackF: the whole force,\n"
           "normal included, in the track frame (x forward, y left, z up).  sliding is 1 when the\n"
           "patch slides entirely (FASTSIM: every cell; the other methods: |F| >= 0.99 mu N).\n"
           "Then '# name value unit' lines: the pose (height, roll), each wheel's total forces\n"
           "and load, and the warnings of the searches and creep calls (NAME=count, or none).\n"
           "Everything is computed before anything is printed: a failure prints only its error.\n"
           "Failures (exit 1): no pose carries the load (a wheel's contact point jumps between\n"
           "zones, e.g. S1002/60E1 near 5 mm), a conformal point (Hertz refuses it) or an ellipse\n"
           "beyond Kalker's table (a/b outside [0.1, 10]: flange contacts of S1002/60E1).\n");
}

/* Parses an inclination-like 1:N value (0 or [10, 1e6]); 1 on success. */
static int parseRatio(const cliParser *p, int k, const char *v, double *out) {
    if (!cliParseNumber(p, k, v, 0, 1e6, CLI_CLOSED, out)) return 0;
    if (*out != 0 && *out < 10)
        return !cliUsageError(p,
                              "--%s %s is out of range, expected 0 (none) or [10, 1e+06] (1:10 "
                              "is 0.0997 rad, the library's 0.1 rad)",
                              kOptions[k].name, v);
    return 1;
}

/* Parses the options into o; returns -1 to go on, else the exit code. */
static int parse(int argc, char **argv, options *o) {
    memset(o, 0, sizeof *o);
    o->wheel = "s1002";
    o->rail = "60e1";
    o->gauge = 1435;
    o->flangeBack = 1360;
    o->incl = 40;
    o->radius = 460;
    o->load = 1e5;
    o->speed = 100;
    o->mu = 0.3;
    cliParser p;
    cliParserInit(&p, "wheelset", usage, kOptions, O_COUNT, argc, argv);
    const char *v;
    int ok = 1;
    for (int k; ok && (k = cliParserNext(&p, &v)) != CLI_END;) {
        if (k < 0) return cliExitCode(k); /* after --help, or a bad option */
        switch (k) {
        case O_WHEEL:
            o->wheel = v;
            break;
        case O_RAIL:
            o->rail = v;
            break;
        case O_GAUGE:
            ok = cliParseNumber(&p, k, v, 1000, 1700, CLI_CLOSED, &o->gauge);
            break;
        case O_FLANGE_BACK:
            ok = cliParseNumber(&p, k, v, 900, 1700, CLI_CLOSED, &o->flangeBack);
            break;
        case O_INCLINATION:
            ok = parseRatio(&p, k, v, &o->incl);
            break;
        case O_RADIUS:
            ok = cliParseNumber(&p, k, v, 200, 800, CLI_CLOSED, &o->radius);
            break;
        case O_SHIFT:
            ok = cliParseNumber(&p, k, v, -12, 12, CLI_CLOSED, &o->shift);
            break;
        case O_YAW:
            ok = cliParseNumber(&p, k, v, -100, 100, CLI_CLOSED, &o->yaw);
            break;
        case O_ROLL:
            ok = cliParseNumber(&p, k, v, -100, 100, CLI_CLOSED, &o->roll);
            break;
        case O_HEIGHT:
            ok = cliParseNumber(&p, k, v, -50, 50, CLI_OPEN, &o->height);
            break;
        case O_LOAD:
            ok = cliParseNumber(&p, k, v, 0, 1e6, CLI_OPEN_LO, &o->load);
            break;
        case O_SPEED:
            ok = cliParseNumber(&p, k, v, 1, 600, CLI_CLOSED, &o->speed);
            break;
        case O_MU:
            ok = cliParseNumber(&p, k, v, 0, 10, CLI_OPEN_LO, &o->mu);
            break;
        case O_METHOD:
            ok = cliParseChoice(&p, k, v, kMethodNames, 4, &o->method);
            break;
        case O_TIMING:
            o->timing = 1;
            break;
        case O_WHEEL_MIRROR_Y:
            o->wheelMirrorY = 1;
            break;
        case O_WHEEL_MIRROR_Z:
            o->wheelMirrorZ = 1;
            break;
        case O_RAIL_MIRROR_Y:
            o->railMirrorY = 1;
            break;
        case O_RAIL_MIRROR_Z:
            o->railMirrorZ = 1;
            break;
        case O_RAIL_CANT:
            ok = parseRatio(&p, k, v, &o->railCant);
            o->railCantGiven = 1;
            break;
        }
    }
    const char *pose = "a given pose needs its height and its roll";
    if (!ok || cliRequires(&p, O_HEIGHT, O_ROLL, pose) || cliRequires(&p, O_ROLL, O_HEIGHT, pose) ||
        cliConflicts(&p, O_LOAD, O_HEIGHT,
                     "at a given pose the loads follow from the penetrations"))
        return CLI_EXIT_USAGE;
    o->givenPose = cliGiven(&p, O_HEIGHT);
    /* the readers' options apply to files only, not to the analytic profiles */
    static const int fileOption[5] = {O_WHEEL_MIRROR_Y, O_WHEEL_MIRROR_Z, O_RAIL_MIRROR_Y,
                                      O_RAIL_MIRROR_Z, O_RAIL_CANT};
    for (int i = 0; i < 5; i++) {
        int wheelOpt = i < 2;
        const char *name = wheelOpt ? o->wheel : o->rail;
        if (cliGiven(&p, fileOption[i]) && !strcmp(name, wheelOpt ? "s1002" : "60e1"))
            return cliUsageError(&p, "--%s applies to a profile file, not to the analytic --%s %s",
                                 kOptions[fileOption[i]].name, wheelOpt ? "wheel" : "rail", name);
    }
    const char *names[2] = {o->wheel, o->rail};
    for (int i = 0; i < 2; i++) {
        int bad = cliControlCharacter(names[i]);
        if (bad >= 0)
            return cliUsageError(&p,
                                 "--%s: the name holds the control character 0x%02x, which "
                                 "the output cannot show",
                                 kOptions[i == 0 ? O_WHEEL : O_RAIL].name, (unsigned)bad);
    }
    /* the flange backs inside the gauge with the treads on the rails (as conicity) */
    double taping = wrDefaultGeometryDef().tapingOffset * 1e3;
    if (o->flangeBack + 2.0 * taping < o->gauge - 100.0 || o->flangeBack > o->gauge)
        return cliUsageError(&p,
                             "--flange-back-mm %g does not fit --gauge-mm %g: expected gauge - "
                             "%g <= flange-back <= gauge (taping offset %g mm at each wheel)",
                             o->flangeBack, o->gauge, 2.0 * taping + 100.0, taping);
    return -1;
}

/* The wheel or rail of the options; NULL with the message printed. */
static wrProfile *profile(const options *o, wrProfileKind kind) {
    int isWheel = kind == WR_PROFILE_WHEEL;
    const char *name = isWheel ? o->wheel : o->rail;
    wrProfile *p = NULL;
    char err[WR_ERR_MAX] = "";
    wrStatus st;
    if (isWheel && !strcmp(name, "s1002"))
        st = wrProfileCreateS1002(&p, err, sizeof err);
    else if (!isWheel && !strcmp(name, "60e1"))
        st = wrProfileCreate60E1(&p, err, sizeof err);
    else {
        wrProfileFileDef d = wrDefaultProfileFileDef();
        d.kind = kind;
        d.mirrorY = isWheel ? o->wheelMirrorY : o->railMirrorY;
        d.mirrorZ = isWheel ? o->wheelMirrorZ : o->railMirrorZ;
        if (!isWheel && o->railCant > 0) d.railCant = atan(1.0 / o->railCant);
        st = wrProfileLoad(name, &d, &p, err, sizeof err);
    }
    if (st != WR_OK)
        fprintf(stderr, "wheelset: --%s %s: %s\n", isWheel ? "wheel" : "rail", name, err);
    return p;
}

/* ---- the evaluation of one pose ---- */

/* One contact point's results. */
typedef struct pointResult {
    wrContactPoint p;
    wrHertzContact h;
    wrKalkerCoeffs k;
    wrCreepage c;
    wrCreepResult r;
    double trackF[3]; /* the whole force of the rail on the wheel, track frame, N */
    int sliding;
} pointResult;

typedef struct evaluation {
    wrWheelset *ws;
    wrCreepDef creep;
    wrHertzContactDef hertz;
    double V, Omega, r0;
    wrWheelsetPose pose;
    wrContactSet set[2]; /* left, right */
    double load[2];      /* vertical load of each wheel, N */
    unsigned warnings;   /* of the creep calls */
    pointResult pt[2][WR_MAX_CONTACTS];
    char err[WR_ERR_MAX];
} evaluation;

/* The search and Hertz at ev->pose: the sets and each wheel's vertical load.  A status. */
static wrStatus normalProblem(evaluation *ev) {
    wrStatus st =
        wrWheelsetContact(ev->ws, &ev->pose, &ev->set[0], &ev->set[1], ev->err, sizeof ev->err);
    for (int s = 0; s < 2 && st == WR_OK; s++) {
        ev->load[s] = 0.0;
        for (int i = 0; i < ev->set[s].n && st == WR_OK; i++) {
            pointResult *q = &ev->pt[s][i];
            q->p = ev->set[s].pt[i];
            st = wrHertzAtContact(&ev->hertz, &q->p, 0.0, NULL, &q->h, ev->err, sizeof ev->err);
            ev->load[s] += q->h.N * q->p.nz;
        }
    }
    return st;
}

/* Creepages and creep forces of every loaded point at ev->pose (after normalProblem). */
static wrStatus tangentialProblem(evaluation *ev) {
    const wrWheelsetPose *ps = &ev->pose;
    double axle[3] = {-sin(ps->yaw) * cos(ps->roll), cos(ps->yaw) * cos(ps->roll), sin(ps->roll)};
    double w[3] = {ev->Omega * axle[0], ev->Omega * axle[1], ev->Omega * axle[2]};
    ev->warnings = 0;
    for (int s = 0; s < 2; s++)
        for (int i = 0; i < ev->set[s].n; i++) {
            pointResult *q = &ev->pt[s][i];
            const wrContactPoint *p = &q->p;
            memset(&q->k, 0, sizeof q->k);
            memset(&q->r, 0, sizeof q->r);
            q->c = wrDefaultCreepage();
            q->sliding = 0;
            double t1[3] = {1.0, 0.0, 0.0}, n[3] = {0.0, p->ny, p->nz},
                   t2[3] = {0.0, p->nz, -p->ny};
            for (int j = 0; j < 3; j++)
                q->trackF[j] = q->h.N * n[j];
            if (q->h.N <= 0.0) continue; /* no overlap: no contact force */
            /* the wheel's velocity at the point: centre (V, 0, 0) + omega x r */
            double r[3] = {p->trackX, p->trackY - ps->y, p->trackZ - (ev->r0 + ps->z)};
            wrCreepKinematics kin;
            memset(&kin, 0, sizeof kin);
            kin.vWheel[0] = ev->V + w[1] * r[2] - w[2] * r[1];
            kin.vWheel[1] = w[2] * r[0] - w[0] * r[2];
            kin.vWheel[2] = w[0] * r[1] - w[1] * r[0];
            memcpy(kin.wWheel, w, sizeof w);
            memcpy(kin.t1, t1, sizeof t1);
            memcpy(kin.t2, t2, sizeof t2);
            memcpy(kin.n, n, sizeof n);
            kin.V = ev->V;
            wrStatus st = wrCreepages(&kin, &q->c, ev->err, sizeof ev->err);
            wrCreepDef d = ev->creep;
            d.a = q->h.a;
            d.b = q->h.b;
            d.N = q->h.N;
            if (st == WR_OK)
                st = wrKalkerCoefficients(d.a / d.b, d.nu, &q->k, ev->err, sizeof ev->err);
            if (st == WR_OK) st = wrCreepForces(&d, &q->c, &q->r, NULL, 0, ev->err, sizeof ev->err);
            if (st != WR_OK) return st;
            ev->warnings |= q->r.warnings;
            q->sliding = d.method == WR_CREEP_FASTSIM
                             ? q->r.slipFraction >= 1.0
                             : hypot(q->r.Fx, q->r.Fy) >= WHEELSET_SLIDING_FRACTION * d.mu * d.N;
            for (int j = 0; j < 3; j++)
                q->trackF[j] += q->r.Fx * t1[j] + q->r.Fy * t2[j];
        }
    return WR_OK;
}

/* Presses the wheelset (height z, roll) until both wheels carry `load`: Newton's method on
 * (loadL - load, loadR - load) with a finite-difference Jacobian (steps of 1e-8 m at the
 * wheels, far below the ~0.1 mm Hertz approach and far above the search's rounding), each
 * step halved while it does not reduce the residual.  Converged when both loads are within
 * 1e-7 of the load.  A status, the message in ev->err. */
static wrStatus solveLoad(evaluation *ev, double load) {
    double e0 = wrWheelsetHalfTapingDistance(ev->ws);
    wrStatus st = wrWheelsetEquilibrium(ev->ws, &ev->pose, NULL, NULL, ev->err, sizeof ev->err);
    if (st != WR_OK) return st;
    /* first guess: pressed in by the approach of the load at each main point */
    wrHertzContactDef byForce = ev->hertz;
    byForce.load = WR_HERTZ_LOAD_FORCE;
    byForce.N = load;
    st = wrWheelsetContact(ev->ws, &ev->pose, &ev->set[0], &ev->set[1], ev->err, sizeof ev->err);
    double press[2] = {0.0, 0.0};
    for (int s = 0; s < 2 && st == WR_OK; s++) {
        const wrContactPoint *p = &ev->set[s].pt[ev->set[s].main];
        wrHertzContact h;
        st = wrHertzAtContact(&byForce, p, 0.0, NULL, &h, ev->err, sizeof ev->err);
        press[s] = h.penetration / (p->nz * p->nz); /* vertical motion for that overlap */
    }
    if (st != WR_OK) return st;
    ev->pose.z -= 0.5 * (press[0] + press[1]);
    ev->pose.roll -= 0.5 * (press[0] - press[1]) / e0;
    const double h = 1e-8;
    for (int it = 0; it < 60; it++) {
        if ((st = normalProblem(ev)) != WR_OK) return st;
        double f[2] = {ev->load[0] - load, ev->load[1] - load};
        double res = fmax(fabs(f[0]), fabs(f[1]));
        if (res <= 1e-7 * load) return WR_OK;
        wrWheelsetPose base = ev->pose;
        double J[2][2];
        for (int c = 0; c < 2; c++) {
            ev->pose = base;
            if (c == 0)
                ev->pose.z += h;
            else
                ev->pose.roll += h / e0;
            if ((st = normalProblem(ev)) != WR_OK) return st;
            J[0][c] = (ev->load[0] - load - f[0]) / (c == 0 ? h : h / e0);
            J[1][c] = (ev->load[1] - load - f[1]) / (c == 0 ? h : h / e0);
        }
        double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
        if (!(fabs(det) > 0.0) || !isfinite(det)) {
            snprintf(ev->err, sizeof ev->err,
                     "the wheel loads do not change with the height and roll (no contact)");
            return WR_ENOCONV;
        }
        double dz = -(J[1][1] * f[0] - J[0][1] * f[1]) / det;
        double dr = -(-J[1][0] * f[0] + J[0][0] * f[1]) / det;
        for (double step = 1.0;; step *= 0.5) {
            ev->pose = base;
            ev->pose.z += step * dz;
            ev->pose.roll += step * dr;
            st = normalProblem(ev);
            double r2 =
                st == WR_OK ? fmax(fabs(ev->load[0] - load), fabs(ev->load[1] - load)) : INFINITY;
            if (r2 < res || step < 1e-3) break;
        }
        if (st != WR_OK) return st;
    }
    snprintf(ev->err, sizeof ev->err,
             "the wheel loads did not converge to --load %g N in 60 Newton steps (left %g N, "
             "right %g N): where a wheel's contact point jumps between zones of a flat gap "
             "its load jumps past the target, and no pose carries it",
             load, ev->load[0], ev->load[1]);
    return WR_ENOCONV;
}

static int evaluateBoth(void *ctx) {
    evaluation *ev = ctx;
    return normalProblem(ev) != WR_OK || tangentialProblem(ev) != WR_OK;
}

int main(int argc, char **argv) {
    /* options */
    options o;
    int rc = parse(argc, argv, &o);
    if (rc >= 0) return rc;

    /* set-up */
    wrProfile *wheel = profile(&o, WR_PROFILE_WHEEL), *rail = profile(&o, WR_PROFILE_RAIL);
    unsigned railWarnings = rail ? wrProfileGetWarnings(rail) : 0;
    if (rail && (railWarnings & (1u << WR_WARN_RAIL_TILTED)) && !o.railCantGiven) {
        double tilt = wrProfileRailTilt(rail);
        fprintf(stderr,
                "wheelset: --rail %s: the rail's head is tilted by %.4f rad (about 1:%.0f): the "
                "file looks already canted, and --inclination would cant it again; give "
                "--rail-cant N to turn it back from 1:N first, or --rail-cant 0 to use it as it "
                "is\n",
                o.rail, tilt, fabs(1.0 / tan(tilt)));
        wrProfileDestroy(wheel);
        wrProfileDestroy(rail);
        return CLI_EXIT_USAGE;
    }
    if (!wheel || !rail) { /* a bad --wheel / --rail value */
        wrProfileDestroy(wheel);
        wrProfileDestroy(rail);
        return CLI_EXIT_USAGE;
    }
    wrTrackDef tdef = wrDefaultTrackDef(); /* an ideal straight track */
    tdef.gauge = o.gauge * 1e-3;
    tdef.railInclination = o.incl > 0 ? atan(1.0 / o.incl) : 0.0;
    wrGeometryDef gdef = wrDefaultGeometryDef();
    gdef.flangeBackSpacing = o.flangeBack * 1e-3;
    gdef.wheelRadius = o.radius * 1e-3;
    static evaluation ev; /* large (contact sets): not on the stack */
    memset(&ev, 0, sizeof ev);
    wrTrack *track = NULL;
    rc = CLI_EXIT_OK;
    if (wrTrackCreate(&tdef, &track, ev.err, sizeof ev.err) != WR_OK ||
        wrWheelsetCreate(&gdef, track, wheel, wheel, rail, rail, &ev.ws, ev.err, sizeof ev.err) !=
            WR_OK) {
        fprintf(stderr, "wheelset: %s\n", ev.err);
        rc = CLI_EXIT_FAILED; /* the options are checked: what fails is the profiles' geometry */
        goto shutdown;
    }
    ev.creep = wrDefaultCreepDef();
    ev.creep.method = kMethodOf[o.method];
    ev.creep.mu = o.mu;
    ev.hertz = wrDefaultHertzContactDef(); /* steel, by penetration */
    ev.V = o.speed / 3.6;
    ev.r0 = gdef.wheelRadius;
    ev.Omega = ev.V / ev.r0;

    /* the centred wheelset first: without an equilibrium there the profiles, the gauge and
     * the flange-back spacing do not fit each other (bad input, as in conicity) */
    wrWheelsetPose centred = {0.0, 0.0, 0.0, 0.0};
    if (wrWheelsetEquilibrium(ev.ws, &centred, NULL, NULL, ev.err, sizeof ev.err) != WR_OK) {
        fprintf(stderr,
                "wheelset: --wheel %s, --rail %s, --gauge-mm %g and --flange-back-mm %g do not "
                "fit each other: the centred wheelset has no contact equilibrium: %s (see "
                "wheelset --help)\n",
                o.wheel, o.rail, o.gauge, o.flangeBack, ev.err);
        rc = CLI_EXIT_USAGE;
        goto shutdown;
    }
    long warnedBefore[WR_WARN_COUNT];
    for (int w = 0; w < WR_WARN_COUNT; w++)
        warnedBefore[w] = wrWheelsetWarningCount(ev.ws, (wrWarning)w);

    /* load solve (or the given pose), then the per-point evaluation */
    ev.pose.y = o.shift * 1e-3;
    ev.pose.yaw = o.yaw * 1e-3;
    double t0 = cliNow();
    wrStatus st;
    if (o.givenPose) {
        ev.pose.z = o.height * 1e-3;
        ev.pose.roll = o.roll * 1e-3;
        st = normalProblem(&ev);
    } else
        st = solveLoad(&ev, o.load);
    double tSolve = cliNow() - t0;
    if (st == WR_OK) st = tangentialProblem(&ev);
    if (st != WR_OK) {
        fprintf(stderr, "wheelset: at --shift-mm %g --yaw-mrad %g: %s: %s\n", o.shift, o.yaw,
                wrStatusName(st), ev.err);
        rc = CLI_EXIT_FAILED;
        goto shutdown;
    }
    /* the warnings of the solve and evaluation (not of the timing's repeats) */
    long warned[WR_WARN_COUNT];
    for (int w = 0; w < WR_WARN_COUNT; w++)
        warned[w] = wrWheelsetWarningCount(ev.ws, (wrWarning)w) - warnedBefore[w] +
                    ((ev.warnings >> w) & 1u) + ((railWarnings >> w) & 1u) +
                    ((wrProfileGetWarnings(wheel) >> w) & 1u);
    double usEval = o.timing ? cliMedianMicros(evaluateBoth, &ev, 21, 0.01) : 0.0;
    if (o.timing && (usEval < 0 || tangentialProblem(&ev) != WR_OK)) {
        fprintf(stderr, "wheelset: the timed evaluation failed: %s\n", ev.err);
        rc = CLI_EXIT_FAILED;
        goto shutdown;
    }

    /* output: CSV, one row per contact point */
    printf("side,point,wheelS_mm,railU_mm,trackX_mm,trackY_mm,trackZ_mm,contactAngle_rad,"
           "rollingRadius_mm,penetration_um,N_N,a_mm,b_mm,C11,C22,C23,C33,xi,eta,phi_1/m,Fx_N,"
           "Fy_N,Mz_Nm,trackFx_N,trackFy_N,trackFz_N,slip_fraction,sliding\n");
    double total[2][3] = {{0, 0, 0}, {0, 0, 0}};
    for (int s = 0; s < 2; s++)
        for (int i = 0; i < ev.set[s].n; i++) {
            const pointResult *q = &ev.pt[s][i];
            const wrContactPoint *p = &q->p;
            for (int j = 0; j < 3; j++)
                total[s][j] += q->trackF[j];
            printf("%c,%d,%.4f,%.4f,%.4f,%.4f,%.4f,%.6f,%.5f,%.4f,%.6g,%.5f,%.5f,%.5f,%.5f,%.5f,"
                   "%.5f,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.4f,%d\n",
                   s == 0 ? 'L' : 'R', i, 1e3 * p->wheelS, 1e3 * p->railU, 1e3 * p->trackX + 0.0,
                   1e3 * p->trackY, 1e3 * p->trackZ + 0.0, p->contactAngle, 1e3 * p->rollingRadius,
                   1e6 * p->penetration, q->h.N, 1e3 * q->h.a, 1e3 * q->h.b, q->k.c11, q->k.c22,
                   q->k.c23, q->k.c33, q->c.xi + 0.0, q->c.eta + 0.0, q->c.phi + 0.0, q->r.Fx + 0.0,
                   q->r.Fy + 0.0, q->r.Mz + 0.0, q->trackF[0] + 0.0, q->trackF[1] + 0.0,
                   q->trackF[2] + 0.0, q->r.slipFraction, q->sliding);
        }

    /* output: scalars */
    printf("# wheel %s -\n# rail %s -\n", wrProfileGetName(wheel), wrProfileGetName(rail));
    printf("# method %s -\n# speed %.3f m/s\n# mu %g -\n# G %g Pa\n# nu %g -\n",
           wrCreepMethodName(ev.creep.method), ev.V, ev.creep.mu, ev.creep.G, ev.creep.nu);
    printf("# shift %.4f mm\n# yaw %.4f mrad\n# height %.6f mm\n# roll %.6f mrad\n", o.shift, o.yaw,
           1e3 * ev.pose.z, 1e3 * ev.pose.roll + 0.0);
    for (int s = 0; s < 2; s++) {
        const char *side = s == 0 ? "left" : "right";
        printf("# %s_load %.6g N\n# %s_trackFx %.6g N\n# %s_trackFy %.6g N\n# %s_trackFz %.6g N\n",
               side, ev.load[s], side, total[s][0] + 0.0, side, total[s][1] + 0.0, side,
               total[s][2] + 0.0);
    }
    printf("# warnings ");
    int anyWarning = 0;
    for (int w = 0; w < WR_WARN_COUNT; w++)
        if (warned[w] > 0)
            printf("%s%s=%ld", anyWarning++ ? "," : "", wrWarningName((wrWarning)w), warned[w]);
    printf("%s -\n", anyWarning ? "" : "none");
    if (o.timing) {
        printf("# %s_time %.4f s\n", o.givenPose ? "pose" : "load_solve", tSolve);
        printf("# evaluation_time %.2f us\n", usEval);
    }

shutdown:
    wrWheelsetDestroy(ev.ws);
    wrTrackDestroy(track);
    wrProfileDestroy(wheel);
    wrProfileDestroy(rail);
    return cliFinishOutput("wheelset", rc);
}
