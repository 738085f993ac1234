/* embed.c - railode inside a user's own ODE program.
 *
 * The program owns its ODE world and a body of its own: a 40 t box, the "car body", held on
 * a slider joint along the track (x) whose motor drives it at 250 km/h.  railode adds the
 * EN 50318 catenary (ancf) and a pantograph standing on the car body's roof, and its stepper
 * advances everything: per catenary step of 1 ms, ten ODE steps of the whole world (the
 * user's joint and body included), then the wires.  The pantograph's springs and uplift
 * react on the car body, as on a real roof.
 *
 * What the reader should see: the mean contact force near the static force of 120 N, and a
 * standard deviation of some 20-30 N, the catenary's stiffness varying along each span;
 * over spans 5 and 6 (the default) EN 50318 expects Fm 110-120 N, sigma 26-31 N for its
 * own set-up (demos/en50318.c, which adds extra spans at the line's ends).
 *
 * Build: inside railode's build (build/demos/embed/embed), or against an installed railode
 * (this folder's CMakeLists.txt, or cc embed.c $(pkg-config --static --cflags --libs railode)).
 * It parses its one option by hand: demos/cli.h, which the other programs use, is not
 * installed.  Usage: embed [--spans N], exit 0 success, 1 the computation failed, 2 usage. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <ode/ode.h>

#include "railode.h"

#define SPEED (250.0 / 3.6) /* the car body's speed [m/s]: EN 50318's 250 km/h */

/* --spans N: the car runs N spans from the line's first support, [1, 10]. */
static int parseSpans(int argc, char **argv, int *spans) {
    int given = 0;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "-h") || !strcmp(argv[i], "--help")) {
            printf("usage: embed [--spans N]\n  --spans N  spans to run, [1, 10]; 6: the "
                   "statistics are taken over the last two (EN 50318's spans 5 and 6)\n"
                   "exit status: 0 success, 1 the computation failed, 2 bad usage\n");
            exit(0);
        }
        char *end = NULL;
        long v = 0;
        if (!strcmp(argv[i], "--spans") && i + 1 < argc && !given++)
            v = strtol(argv[++i], &end, 10);
        if (!end || *end || end == argv[i] || v < 1 || v > 10) {
            fprintf(stderr,
                    "embed: bad argument '%s', expected --spans N, N a whole number in "
                    "[1, 10], once (see embed --help)\n",
                    argv[i]);
            return 0;
        }
        *spans = (int)v;
    }
    return 1;
}

int main(int argc, char **argv) {
    int spans = 6;
    if (!parseSpans(argc, argv, &spans)) return 2;
    char err[RO_ERR_MAX];
    dInitODE2(0);

    /* 1. The user's own ODE model: world, car body, a slider joint to the ground along x
     *    whose motor holds the speed (the joint's constraint forces carry the weight). */
    dWorldID world = dWorldCreate();
    dWorldSetGravity(world, 0, 0, -9.81);
    dBodyID car = dBodyCreate(world);
    dMass m;
    dMassSetBoxTotal(&m, 40000.0, 20.0, 3.0, 3.0); /* 40 t, 20 m x 3 m x 3 m */
    dBodySetMass(car, &m);
    dBodySetPosition(car, 0.0, 0.0, 2.5); /* roof at 4.0 m; the contact wire at 5.3 m */
    dBodySetLinearVel(car, SPEED, 0.0, 0.0);
    dJointID rail = dJointCreateSlider(world, 0);
    dJointAttach(rail, car, 0); /* 0: the static environment */
    dJointSetSliderAxis(rail, 1.0, 0.0, 0.0);
    dJointSetSliderParam(rail, dParamVel, SPEED);
    dJointSetSliderParam(rail, dParamFMax, 1e6); /* [N], far above what the pantograph asks */

    /* 2. railode: the EN 50318 catenary, form-found (its static shape under gravity). */
    ancfCatenaryDef cd = ancfDefaultCatenaryDef(); /* 10 spans of 60 m, x = 0 at support 0 */
    ancfCatenary *cat = NULL;
    if (ancfCatenaryCreate(&cd, &cat, err, sizeof err) != ANCF_OK) {
        fprintf(stderr, "embed: catenary: %s\n", err);
        return 1;
    }

    /* 3. The stepper on the user's world, and the pantograph mounted on the car body. */
    roStepperDef sd = roDefaultStepperDef();       /* 1 ms catenary steps, 10 ODE steps each */
    roPantographDef pd = roDefaultPantographDef(); /* EN 50318 two-mass pantograph, 120 N */
    pd.base = RO_BASE_BODY;
    pd.mountBody = car;
    pd.mountPoint[2] = 1.5; /* the roof, in the car body's frame [m] */
    roStepper *st = NULL;
    roPantograph *panto = NULL;
    roStatus s = roStepperCreate(world, cat, &sd, &st, err, sizeof err);
    if (s == RO_OK) s = roStepperAddPantograph(st, &pd, &panto, err, sizeof err);
    /* the start: the catenary's static state under the head's static force, the head
     * seated on the wire; the run begins in equilibrium */
    if (s == RO_OK) s = roStepperStart(st, err, sizeof err);

    /* 4. Run to just before support `spans`, recording the head's x and contact force. */
    double H = roStepperMacroStep(st), xEnd = ancfCatenarySupportX(cat, spans);
    int n = s == RO_OK ? (int)(xEnd / (SPEED * H) - 1e-9) : 0; /* t = 0, then one per step */
    double *x = malloc(sizeof(double) * n), *f = malloc(sizeof(double) * n);
    if (s == RO_OK && (!x || !f)) s = RO_ENOMEM;
    for (int i = 0; s == RO_OK && i < n; i++) {
        if (i > 0) s = roStepperStep(st, err, sizeof err);
        roPantographState ps;
        roPantographGetState(panto, &ps);
        x[i] = ps.x;
        f[i] = ps.contactForce;
    }

    /* 5. EN 50318 statistics (20 Hz low-pass) over the last two spans run (or the one). */
    roStatsDef td = roDefaultStatsDef();
    td.sampleRate = 1.0 / H;
    td.sectionStart = ancfCatenarySupportX(cat, spans > 1 ? spans - 2 : 0);
    td.sectionEnd = xEnd;
    roContactStats cs;
    if (s == RO_OK)
        s = roContactStatistics(&td, x, f, n, NULL, NULL, 0, &cs, NULL, err, sizeof err);
    if (s == RO_OK) {
        printf("embed: railode %s; %s\n", roVersion(), dGetConfiguration());
        printf("embed: car body at x = %.3f m, %.4f m/s after %.3f s; static force %.2f N\n",
               dBodyGetPosition(car)[0], dBodyGetLinearVel(car)[0], roStepperTime(st),
               roPantographStaticForce(panto));
        printf("embed: x = %g .. %g m (%d samples): mean contact force %.3f N, standard "
               "deviation %.3f N, min %.3f N, max %.3f N\n",
               td.sectionStart, td.sectionEnd, cs.samples, cs.mean, cs.sigma, cs.actualMin,
               cs.actualMax);
    } else {
        fprintf(stderr, "embed: %s: %s\n", roStatusName(s), s == RO_ENOMEM ? "out of memory" : err);
    }

    /* 6. Clean up: the stepper (and the pantograph's bodies) before the world and catenary. */
    free(x);
    free(f);
    roStepperDestroy(st);
    ancfCatenaryDestroy(cat);
    dWorldDestroy(world);
    dCloseODE();
    return s == RO_OK ? 0 : 1;
}
