/* teach_klingel.c - a single wheelset's kinematic oscillation against Klingel's wavelength.
 *
 * Shows: the wheel-rail coupling of plugin/ (roStepperAddWheelset) on one free ODE body: a
 * wheelset (the Manchester benchmark's mass and inertia) with purely conical wheels of
 * conicity lambda on 60E1 rails (1:40, 1435 mm), no suspension, no joint, rolling at speed V
 * after a lateral offset y0.  Every force it feels comes from the contact: Hertz normal
 * forces and FASTSIM creep forces.  The reader should see the wheelset snake along the
 * track: the wheel shifted outward rolls on a larger radius, runs ahead, and steers the axle
 * back past the centre - Klingel's (1883) kinematic sinusoid, whose wavelength depends on
 * the geometry alone,
 *     L_K = 2 pi sqrt(r0 e0 / lambda),
 * r0 the rolling radius and e0 half the distance between the two contact points of the
 * centred wheelset (wrWheelsetEquilibrium), not on the speed or the mass.  The printed
 * figure: the wavelength measured between the zero crossings of the lateral position
 * against L_K.  The wheelset's inertia and the contact's shift on the rail crown as the
 * axle rolls move it by well under 1 % (inertia: of the order of m V^2 / (f22 L_K), f22 =
 * G a b C22 the lateral creep coefficient, 1e-3 at 5 m/s; -0.5 % measured in all); the
 * yaw leads the lateral motion by a quarter wave.  A free wheelset is not stable: over many
 * waves the amplitude grows slowly (no suspension damps the creep-force dynamics).
 * Plot (klingel.png): lateral position and yaw against the distance travelled, with
 * Klingel's sinusoid y0 cos(2 pi x / L_K).  Files: klingel.csv, klingel.gp, klingel.png. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "railode.h"
#include "teach.h"

static const char *kHelp =
    "teach_klingel - a free wheelset with conical wheels released with a lateral offset: its\n"
    "        kinematic oscillation against Klingel's wavelength 2 pi sqrt(r0 e0 / lambda).\n"
    "        SI units.\n"
    "\n"
    "usage: teach_klingel [options]\n"
    "  --conicity L   cone conicity lambda, -, [0.02, 0.5]              (default 0.1)\n"
    "  --speed V      forward speed, m/s, [2, 30]                       (default 5)\n"
    "  --offset M     lateral offset at the start, m, [1e-4, 4e-3]      (default 1e-3)\n"
    "  --waves N      wavelengths to run, [1.5, 10]                     (default "
    "2.6)\n" TEACH_OUTPUT_HELP
    "Writes klingel.csv, klingel.gp and (with gnuplot) klingel.png into the run folder.\n"
    "\n";

static void usage(FILE *f) { fputs(kHelp, f); }

enum { O_CONICITY, O_SPEED, O_OFFSET, O_WAVES, O_OUT, O_FORCE, O_COUNT };
static const cliOption kOptions[O_COUNT] = {{"conicity", 1}, {"speed", 1}, {"offset", 1},
                                            {"waves", 1},    {"out", 1},   {"force", 0}};

/* the Manchester benchmark wheelset (roDefaultVehicleDef): kg, kg m^2 */
#define MASS 1813.0
#define I_ROLL 1120.0
#define I_SPIN 112.0
#define GRAVITY 9.81
#define CROSSINGS_MAX 64

enum { F_CSV, F_SCRIPT, F_PNG, F_FILES };
static const char *const kFiles[F_FILES] = {"klingel.csv", "klingel.gp", "klingel.png"};

/* A cone of conicity lambda: wheel radius r0 + lambda (-y) over the tread (wr_profile.h: z
 * down is a larger radius, y toward the flange side is negative). */
static wrProfile *cone(double lambda, char *err) {
    double y[29], z[29];
    for (int i = 0; i < 29; i++) {
        y[i] = -0.07 + 0.005 * i;
        z[i] = -lambda * y[i];
    }
    wrProfileSplineDef sd = wrDefaultProfileSplineDef();
    wrProfile *p = NULL;
    wrProfileCreateFromPoints(&sd, WR_PROFILE_WHEEL, y, z, 29, &p, err, RO_ERR_MAX);
    return p;
}

int main(int argc, char **argv) {
    double lambda = 0.1, V = 5.0, y0 = 1e-3, waves = 2.6;
    int force = 0, ok = 1;
    const char *outDir = NULL, *v;
    cliParser p;
    cliParserInit(&p, "teach_klingel", usage, kOptions, O_COUNT, argc, argv);
    for (int k; ok && (k = cliParserNext(&p, &v)) != CLI_END;) {
        if (k < 0) return cliExitCode(k);
        if (teachOutputOption(&p, k, O_OUT, O_FORCE, v, &outDir, &force, &ok)) continue;
        switch (k) {
        case O_CONICITY:
            ok = cliParseNumber(&p, k, v, 0.02, 0.5, CLI_CLOSED, &lambda);
            break;
        case O_SPEED:
            ok = cliParseNumber(&p, k, v, 2.0, 30.0, CLI_CLOSED, &V);
            break;
        case O_OFFSET:
            ok = cliParseNumber(&p, k, v, 1e-4, 4e-3, CLI_CLOSED, &y0);
            break;
        case O_WAVES:
            ok = cliParseNumber(&p, k, v, 1.5, 10.0, CLI_CLOSED, &waves);
            break;
        }
    }
    if (!ok) return CLI_EXIT_USAGE;
    teachOutput out;
    int rc = teachOutputPrepare(&out, "teach_klingel", outDir, force, kFiles, F_FILES);
    if (rc >= 0) return rc;

    /* profiles, track, and the centred wheelset's rigid contact: r0 and e0 */
    char err[RO_ERR_MAX] = "";
    wrProfile *wheel = cone(lambda, err), *rail = NULL;
    wrTrack *track = NULL;
    wrWheelset *geo = NULL;
    wrTrackDef td = wrDefaultTrackDef();
    wrGeometryDef gd = wrDefaultGeometryDef();
    wrWheelsetPose centred = {0.0, 0.0, 0.0, 0.0}, pose = {y0, 0.0, 0.0, 0.0};
    wrContactSet L0, R0, L1, R1;
    ok = wheel && wrProfileCreate60E1(&rail, err, sizeof err) == WR_OK &&
         wrTrackCreate(&td, &track, err, sizeof err) == WR_OK &&
         wrWheelsetCreate(&gd, track, wheel, wheel, rail, rail, &geo, err, sizeof err) == WR_OK &&
         wrWheelsetEquilibrium(geo, &centred, &L0, &R0, err, sizeof err) == WR_OK &&
         wrWheelsetEquilibrium(geo, &pose, &L1, &R1, err, sizeof err) == WR_OK;
    double r0 = NAN, e0 = NAN, LK = NAN;
    if (ok) {
        r0 = 0.5 * (L0.pt[L0.main].rollingRadius + R0.pt[R0.main].rollingRadius);
        e0 = 0.5 * (L0.pt[L0.main].trackY - R0.pt[R0.main].trackY);
        LK = 2.0 * M_PI * sqrt(r0 * e0 / lambda); /* Klingel 1883 */
    }
    /* the ODE wheelset at the offset's rigid contact (pose.z, pose.roll from the search),
     * spinning at V / r0 */
    dInitODE2(0);
    dWorldID world = dWorldCreate();
    dWorldSetGravity(world, 0, 0, -GRAVITY);
    roStepper *st = NULL;
    roStepperDef sd = roDefaultStepperDef();
    ok = ok && roStepperCreate(world, NULL, &sd, &st, err, sizeof err) == RO_OK;
    dBodyID body = dBodyCreate(world);
    dMass m;
    dMassSetZero(&m);
    m.mass = MASS;
    m.I[0] = I_ROLL;  /* roll, about x */
    m.I[5] = I_SPIN;  /* spin, about the axle y */
    m.I[10] = I_ROLL; /* yaw, about z: as roll (Manchester) */
    dBodySetMass(body, &m);
    dBodySetPosition(body, 0.0, pose.y, gd.wheelRadius + pose.z);
    dMatrix3 R;
    dRFromAxisAndAngle(R, 1, 0, 0, pose.roll);
    dBodySetRotation(body, R);
    dBodySetLinearVel(body, V, 0, 0);
    dBodySetAngularVel(body, 0, (V / r0) * cos(pose.roll), (V / r0) * sin(pose.roll));
    roWheelsetDef wd = roDefaultWheelsetDef();
    wd.wheel = wheel;
    wd.rail = rail;
    wd.track = track;
    ok = ok && roStepperAddWheelset(st, body, &wd, NULL, err, sizeof err) == RO_OK;
    if (!ok) fprintf(stderr, "teach_klingel: %s\n", err);

    FILE *f = ok ? teachOpen(&out, F_CSV) : NULL;
    ok = ok && f;
    if (ok) fprintf(f, "t_s,x_m,y_m,yaw_rad,klingel_y_m\n");
    double cross[CROSSINGS_MAX], xPrev = 0.0, yPrev = pose.y, ymax = 0.0;
    int nc = 0;
    const int steps = ok ? (int)(waves * LK / V / roStepperMacroStep(st)) : 0;
    for (int i = 0; ok && i < steps; i++) {
        if (roStepperStep(st, err, sizeof err) != RO_OK) {
            fprintf(stderr, "teach_klingel: %s\n", err);
            ok = 0;
            break;
        }
        const dReal *pos = dBodyGetPosition(body), *Rb = dBodyGetRotation(body);
        double x = pos[0], y = pos[1], yaw = atan2(-Rb[1], Rb[5]); /* of the axle, body y */
        if (fabs(y) > ymax) ymax = fabs(y);
        if ((yPrev < 0) != (y < 0) && nc < CROSSINGS_MAX)
            cross[nc++] = xPrev + (x - xPrev) * (0 - yPrev) / (y - yPrev);
        xPrev = x;
        yPrev = y;
        if (i % 10 == 9)
            fprintf(f, "%.4f,%.5f,%.6e,%.6e,%.6e\n", roStepperTime(st), x, y, yaw,
                    y0 * cos(2 * M_PI * x / LK));
    }
    ok = teachClose(&out, f, F_CSV) && ok;
    if (ok && nc < 3) {
        fprintf(stderr,
                "teach_klingel: %d zero crossings of y in %g wavelengths: no "
                "oscillation to measure\n",
                nc, waves);
        ok = 0;
    }
    if (ok) {
        /* zero crossings come every half wave: the first to the last over (nc - 1) halves */
        double Lm = 2.0 * (cross[nc - 1] - cross[0]) / (nc - 1);
        printf("conical wheels lambda = %g on 60E1, V = %g m/s, y0 = %g mm: r0 = %.5f m, "
               "e0 = %.5f m\n",
               lambda, V, 1e3 * y0, r0, e0);
        printf("wavelength %.3f m (%d zero crossings), Klingel 2 pi sqrt(r0 e0 / lambda) %.3f m, "
               "%+.2f %%; largest |y| %.3f mm\n",
               Lm, nc, LK, 100 * (Lm / LK - 1), 1e3 * ymax);
    }
    FILE *g = ok ? teachOpen(&out, F_SCRIPT) : NULL;
    if (g)
        fprintf(g,
                "# teach_klingel: a free conical wheelset's kinematic oscillation\n"
                "set terminal pngcairo size 1000,650\nset output 'klingel.png'\n"
                "set datafile separator ','\nset grid\nset multiplot layout 2,1 title "
                "'free wheelset, conicity %g, V = %g m/s: Klingel L_K = %.3f m'\n"
                "set ylabel 'lateral y [mm]'\nplot 'klingel.csv' skip 1 u 2:($3*1e3) w l lw 2 "
                "t 'ODE wheelset', '' skip 1 u 2:($5*1e3) w l dt 2 t 'y0 cos(2 pi x / L_K)'\n"
                "set xlabel 'distance travelled x [m]'\nset ylabel 'yaw [mrad]'\n"
                "plot 'klingel.csv' skip 1 u 2:($4*1e3) w l lw 2 t 'yaw of the axle'\n"
                "unset multiplot\n",
                lambda, V, LK);
    ok = ok && g && teachClose(&out, g, F_SCRIPT);
    ok = teachFinish(&out, ok, force, F_SCRIPT, F_PNG, 1);
    roStepperDestroy(st);
    dWorldDestroy(world);
    dCloseODE();
    wrWheelsetDestroy(geo);
    wrTrackDestroy(track);
    wrProfileDestroy(wheel);
    wrProfileDestroy(rail);
    return cliFinishOutput("teach_klingel", ok ? CLI_EXIT_OK : CLI_EXIT_FAILED);
}
