/* catenary.c - the EN 50318:2002 reference catenary: form finding, static checks, static
 * elasticity, and the wires' response to a constant uplift force moving along the line.
 *
 * What it shows: the catenary builder (ancf_catenary.h) with its embedded default, the EN
 * 50318:2002 reference catenary of en50318.md; the quality of the static state (height error
 * of the contact wire at droppers and supports, dropper verticality, slack droppers); the
 * static elasticity at the supports and mid-span of span 5; and, as a preview of the
 * pantograph passage, a constant upward force (120 N, the pantograph's static uplift force)
 * moving at 250 km/h over the whole line, integrated with the implicit wire dynamics.
 *
 * Output folder (--out, default out/catenary):
 *   parameters.json  the resolved parameters of the run (not with --static-only)
 *   droppers.csv     the static state at every dropper
 *   uplift.csv       time series: load position, uplift under the load and at the supports of
 *                    the analysis section (spans 5 and 6 of 10, en50318.md)
 * Each file is written under a temporary name and renamed when complete, so an interrupted
 * run never replaces an earlier result with a partial one.
 *
 * Sections: options, initialisation (build + form finding), static report, moving load,
 * shutdown.  Exit status: 0 success, 1 a failure of the model or of writing, 2 bad options. */
#include "ancf_catenary.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

/* --- options --------------------------------------------------------------------------- */

typedef struct Options {
    double speedKmh;      /* load speed [km/h] */
    double force;         /* upward load [N] */
    double dt;            /* macro step [s] */
    double elementLength; /* target element length [m] */
    int spans;
    int extraSpans;
    const char *out;
    int staticOnly;
} Options;

static void usage(FILE *f) {
    fprintf(f, "usage: catenary [options]\n"
               "Builds the EN 50318:2002 reference catenary, form-finds it, prints the static\n"
               "checks and the static elasticity, then moves a constant uplift force along the\n"
               "contact wire and writes the response as CSV.\n"
               "  --speed KMH           load speed [km/h], (0, 1000] (default 250)\n"
               "  --force N             upward load [N], [0, 10000] (default 120, the static\n"
               "                        uplift force of the EN 50318 pantograph)\n"
               "  --dt S                macro time step [s], [1e-5, 0.01] (default 0.001)\n"
               "  --element-length M    target element length [m], (0, 10] (default 0.5)\n"
               "  --spans N             number of spans, 1..1000 (default 10)\n"
               "  --extra-spans N       further spans at each end, 0..100 (default 0)\n"
               "  --out DIR             output folder (default out/catenary), created if missing\n"
               "  --static-only         stop after the static report\n"
               "  --help                this text\n");
}

static int parseNumber(const char *opt, const char *text, double lo, double hi, int loOpen,
                       double *v) {
    char *end = NULL;
    errno = 0;
    double x = text ? strtod(text, &end) : NAN;
    if (!text || end == text || *end != 0 || errno != 0 || !isfinite(x) ||
        (loOpen ? !(x > lo) : !(x >= lo)) || !(x <= hi)) {
        fprintf(stderr, "catenary: %s '%s': expected a number in %s%g, %g]\n", opt,
                text ? text : "(missing)", loOpen ? "(" : "[", lo, hi);
        return 0;
    }
    *v = x;
    return 1;
}

/* Returns 1 to run, 0 after --help, -1 on a bad option. */
static int parseOptions(int argc, char **argv, Options *o) {
    o->speedKmh = 250.0;
    o->force = 120.0;
    o->dt = 1e-3;
    o->elementLength = 0.5;
    o->spans = 10;
    o->extraSpans = 0;
    o->out = "out/catenary";
    o->staticOnly = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *val = i + 1 < argc ? argv[i + 1] : NULL;
        double x;
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            usage(stdout);
            return 0;
        } else if (!strcmp(a, "--static-only")) {
            o->staticOnly = 1;
        } else if (!strcmp(a, "--speed")) {
            if (!parseNumber(a, val, 0, 1000, 1, &o->speedKmh)) return -1;
            i++;
        } else if (!strcmp(a, "--force")) {
            if (!parseNumber(a, val, 0, 1e4, 0, &o->force)) return -1;
            i++;
        } else if (!strcmp(a, "--dt")) {
            if (!parseNumber(a, val, 1e-5, 0.01, 0, &o->dt)) return -1;
            i++;
        } else if (!strcmp(a, "--element-length")) {
            if (!parseNumber(a, val, 0, 10, 1, &o->elementLength)) return -1;
            i++;
        } else if (!strcmp(a, "--spans")) {
            if (!parseNumber(a, val, 1, 1000, 0, &x)) return -1;
            if (x != floor(x)) {
                fprintf(stderr, "catenary: --spans '%s': expected a whole number\n", val);
                return -1;
            }
            o->spans = (int)x;
            i++;
        } else if (!strcmp(a, "--extra-spans")) {
            if (!parseNumber(a, val, 0, 100, 0, &x)) return -1;
            if (x != floor(x)) {
                fprintf(stderr, "catenary: --extra-spans '%s': expected a whole number\n", val);
                return -1;
            }
            o->extraSpans = (int)x;
            i++;
        } else if (!strcmp(a, "--out")) {
            if (!val || !*val) {
                fprintf(stderr, "catenary: --out: expected a folder name\n");
                return -1;
            }
            o->out = val;
            i++;
        } else {
            fprintf(stderr, "catenary: unknown option '%s' (try --help)\n", a);
            return -1;
        }
    }
    return 1;
}

/* --- helpers --------------------------------------------------------------------------- */

static double now(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* mkdir -p */
static int makeDirs(const char *path) {
    char buf[4096];
    if (snprintf(buf, sizeof buf, "%s", path) >= (int)sizeof buf) return -1;
    for (char *p = buf + 1; *p; p++) {
        if (*p != '/') continue;
        *p = 0;
        if (mkdir(buf, 0777) != 0 && errno != EEXIST) return -1;
        *p = '/';
    }
    if (mkdir(buf, 0777) != 0 && errno != EEXIST) return -1;
    return 0;
}

/* A file written as NAME.partial, closed by closeFile and renamed to NAME by commitFile. */
typedef struct OutFile {
    FILE *f;
    char path[4096], tmp[4200];
} OutFile;

static int openFile(OutFile *o, const char *dir, const char *name) {
    snprintf(o->path, sizeof o->path, "%s/%s", dir, name);
    snprintf(o->tmp, sizeof o->tmp, "%s.partial", o->path);
    o->f = fopen(o->tmp, "w");
    if (!o->f) fprintf(stderr, "catenary: cannot write %s: %s\n", o->tmp, strerror(errno));
    return o->f != NULL;
}

/* Closes the temporary file; the result becomes visible only with commitFile. */
static int closeFile(OutFile *o) {
    int bad = ferror(o->f);
    int closed = fclose(o->f) == 0;
    o->f = NULL;
    if (bad || !closed) {
        fprintf(stderr, "catenary: writing %s failed: %s\n", o->tmp, strerror(errno));
        remove(o->tmp);
        return 0;
    }
    return 1;
}

static int commitFile(OutFile *o) {
    if (rename(o->tmp, o->path) != 0) {
        fprintf(stderr, "catenary: cannot rename %s to %s: %s\n", o->tmp, o->path, strerror(errno));
        remove(o->tmp);
        return 0;
    }
    printf("wrote %s\n", o->path);
    return 1;
}

static void abandonFile(OutFile *o) {
    if (o->f) fclose(o->f);
    o->f = NULL;
    remove(o->tmp);
}

/* The resolved parameters of the run, as JSON. */
static int writeParams(OutFile *fp, const char *dir, const Options *o, const ancfCatenaryDef *d,
                       const ancfDynamicsDef *dd) {
    OutFile f;
    if (!openFile(&f, dir, "parameters.json")) return 0;
    fprintf(f.f,
            "{\n  \"program\": \"catenary\",\n  \"case\": \"EN 50318:2002 reference catenary\",\n");
    fprintf(f.f, "  \"load\": {\"force_N\": %.15g, \"speed_km_h\": %.15g},\n", o->force,
            o->speedKmh);
    fprintf(f.f,
            "  \"dynamics\": {\"dt_s\": %.15g, \"rhoInf\": %.15g, \"maxIterations\": %d, "
            "\"tolResidual_N\": %.15g, \"refactor\": %d},\n",
            dd->h, dd->rhoInf, dd->maxIterations, dd->tolResidual, (int)dd->refactor);
    fprintf(f.f,
            "  \"catenary\": {\"spanCount\": %d, \"extraSpans\": %d, \"spanLength_m\": %.15g, "
            "\"encumbrance_m\": %.15g, \"contactWireHeight_m\": %.15g, \"presag_m\": %.15g,\n",
            d->spanCount, d->extraSpans, d->spanLength, d->encumbrance, d->contactWireHeight,
            d->presag);
    fprintf(f.f, "    \"droppersPerSpan\": %d, \"dropperX_m\": [", d->droppersPerSpan);
    for (int k = 0; k < d->droppersPerSpan; k++)
        fprintf(f.f, "%s%.15g", k ? ", " : "", d->dropperX[k]);
    fprintf(
        f.f,
        "],\n    \"dropperStiffness_N_m\": %.15g, \"dropperLaw\": %d, \"dropperMass_kg\": %.15g, "
        "\"contactClampMass_kg\": %.15g, \"messengerClampMass_kg\": %.15g,\n",
        d->dropperStiffness, (int)d->dropperLaw, d->dropperMass, d->contactClampMass,
        d->messengerClampMass);
    const ancfCatenaryWire *w[2] = {&d->contactWire, &d->messengerWire};
    const char *wn[2] = {"contactWire", "messengerWire"};
    for (int i = 0; i < 2; i++)
        fprintf(f.f,
                "    \"%s\": {\"tension_N\": %.15g, \"rhoA_kg_m\": %.15g, \"EA_N\": %.15g, "
                "\"EI_N_m2\": %.15g, \"alpha_1_s\": %.15g, \"beta_s\": %.15g},\n",
                wn[i], w[i]->tension, w[i]->rhoA, w[i]->EA, w[i]->EI, w[i]->alpha, w[i]->beta);
    fprintf(f.f,
            "    \"messengerSupport\": %d, \"messengerSupportStiffness_N_m\": %.15g, "
            "\"steadyArmStiffness_N_m\": %.15g, \"steadyArmMass_kg\": %.15g, \"ends\": %d,\n",
            (int)d->messengerSupport, d->messengerSupportStiffness, d->steadyArmStiffness,
            d->steadyArmMass, (int)d->ends);
    fprintf(
        f.f,
        "    \"elementLength_m\": %.15g, \"gravity_m_s2\": %.15g, \"formTolerance_m\": %.15g}\n}\n",
        d->elementLength, d->gravity, d->formTolerance);
    *fp = f;
    return closeFile(fp);
}

/* --- main ------------------------------------------------------------------------------ */

int main(int argc, char **argv) {
    Options opt;
    int r = parseOptions(argc, argv, &opt);
    if (r <= 0) return r == 0 ? 0 : 2;
    char err[ANCF_ERR_MAX];

    /* initialisation: the EN 50318 default with the chosen mesh and line length */
    ancfCatenaryDef def = ancfDefaultCatenaryDef();
    def.spanCount = opt.spans;
    def.extraSpans = opt.extraSpans;
    def.elementLength = opt.elementLength;
    ancfCatenary *cat = NULL;
    double t0 = now();
    ancfStatus s = ancfCatenaryCreate(&def, &cat, err, ANCF_ERR_MAX);
    double tForm = now() - t0;
    if (s != ANCF_OK) {
        fprintf(stderr, "catenary: %s: %s\n", ancfStatusName(s), err);
        return s == ANCF_EINVAL ? 2 : 1;
    }
    ancfMesh *m = ancfCatenaryMesh(cat);
    int cw = ancfCatenaryContactWire(cat), mw = ancfCatenaryMessengerWire(cat);
    int spans = ancfCatenarySpanCount(cat);
    double length = ancfCatenaryLength(cat);
    const ancfCatenaryReport *rep = ancfCatenaryGetReport(cat);

    /* static report */
    printf("EN 50318:2002 reference catenary: %d spans of %g m (%d extra at each end), %d "
           "droppers per span, contact wire %g kN, messenger %g kN\n",
           spans, def.spanLength, def.extraSpans, def.droppersPerSpan,
           def.contactWire.tension / 1e3, def.messengerWire.tension / 1e3);
    printf("mesh: %d elements (target %g m), %d nodes, %d free coordinates, %d springs\n",
           ancfMeshElementCount(m), def.elementLength, ancfMeshNodeCount(m), ancfMeshDofCount(m),
           ancfMeshSpringCount(m));
    printf("form finding: %.3f s, %d correction passes, %d Newton iterations, %s\n", tForm,
           rep->iterations, rep->staticIterations,
           rep->converged ? "converged" : "NOT converged to formTolerance");
    printf("static checks:\n");
    printf(
        "  max height error of the contact wire (droppers, supports): %.4f mm (target %.3f mm)\n",
        rep->maxHeightError * 1e3, def.formTolerance * 1e3);
    printf("  max dropper tilt |x_top - x_bottom|: %.4f mm\n", rep->maxDropperTilt * 1e3);
    printf("  compressed (slack) droppers: %d of %d\n", rep->compressedDroppers,
           ancfCatenaryDropperCount(cat));
    printf("  dropper forces %.2f .. %.2f N, free lengths %.4f .. %.4f m, steady-arm preload "
           "up to %.2f N, final residual %.2g N\n",
           rep->minDropperForce, rep->maxDropperForce, rep->minDropperLength, rep->maxDropperLength,
           rep->maxSteadyArmPreload, rep->residual);

    /* analysis section: the two middle spans (spans 5 and 6 of 10, en50318.md) */
    int a0 = spans >= 2 ? (spans - 2) / 2 : 0, a1 = spans >= 2 ? a0 + 1 : 0;
    double xs0 = ancfCatenarySupportX(cat, a0), xs1 = ancfCatenarySupportX(cat, a0 + 1);
    double elast[3], xe[3] = {xs0, 0.5 * (xs0 + xs1), xs1};
    const char *what[3] = {"left support", "mid-span", "right support"};
    printf("static elasticity of span %d (100 N upward, linear range):\n", a0 + 1);
    for (int i = 0; i < 3; i++) {
        double x = xe[i];
        if (x <= 0.0) x = 1e-6; /* a one-span line: its supports are the wire ends */
        if (x >= length) x = length - 1e-3;
        s = ancfCatenaryElasticity(cat, x, 100.0, &elast[i], err, ANCF_ERR_MAX);
        if (s != ANCF_OK) {
            fprintf(stderr, "catenary: %s: %s\n", ancfStatusName(s), err);
            ancfCatenaryDestroy(cat);
            return 1;
        }
        printf("  %-13s x = %7.2f m: %.4f mm/N (%.0f N/m)\n", what[i], xe[i], elast[i] * 1e3,
               1.0 / elast[i]);
    }

    if (makeDirs(opt.out) != 0) {
        fprintf(stderr, "catenary: cannot create the output folder %s: %s\n", opt.out,
                strerror(errno));
        ancfCatenaryDestroy(cat);
        return 1;
    }
    OutFile fd;
    if (!openFile(&fd, opt.out, "droppers.csv")) {
        ancfCatenaryDestroy(cat);
        return 1;
    }
    fprintf(fd.f, "dropper,span,x_m,design_height_m,contact_wire_z_m,messenger_z_m,tilt_m,"
                  "free_length_m,force_N\n");
    for (int k = 0; k < ancfCatenaryDropperCount(cat); k++) {
        ancfCatenaryDropper d;
        ancfCatenaryGetDropper(cat, k, &d, NULL, 0);
        ancfPoint pc = {cw, d.sContact}, pm = {mw, d.sMessenger};
        double rc[2], rm[2];
        ancfWireEval(m, pc, rc, NULL, NULL, NULL, 0);
        ancfWireEval(m, pm, rm, NULL, NULL, NULL, 0);
        fprintf(fd.f, "%d,%d,%.6f,%.6f,%.9f,%.9f,%.3e,%.9f,%.6f\n", k, d.span + 1, d.x,
                d.designHeight, rc[1], rm[1], rm[0] - rc[0], d.freeLength, d.staticForce);
    }
    if (!closeFile(&fd)) {
        ancfCatenaryDestroy(cat);
        return 1;
    }
    if (opt.staticOnly) {
        int done = commitFile(&fd);
        ancfCatenaryDestroy(cat);
        return done ? 0 : 1;
    }

    /* moving load: a constant upward force at x = v t over the whole line, held over each
     * macro step at the step's mid-time position */
    double v = opt.speedKmh / 3.6;
    double stepsWanted = floor(length / (v * opt.dt));
    if (!(stepsWanted >= 1.0 && stepsWanted <= 1e8)) {
        fprintf(stderr,
                "catenary: %.3g macro steps for %.1f m at %g km/h with --dt %g s: expected "
                "1 .. 1e8 (raise --speed or --dt)\n",
                stepsWanted, length, opt.speedKmh, opt.dt);
        abandonFile(&fd);
        ancfCatenaryDestroy(cat);
        return 2;
    }
    int nSteps = (int)stepsWanted;
    int nSup = a1 - a0 + 2; /* supports of the analysis section */
    double sSup[4], zSup0[4], maxSup[4] = {0, 0, 0, 0};
    for (int i = 0; i < nSup; i++) {
        double x = ancfCatenarySupportX(cat, a0 + i), r2[2];
        if (ancfWireLocateX(m, cw, x, &sSup[i], NULL, 0) != ANCF_OK)
            sSup[i] = x <= 0 ? 0 : ancfWireLength(m, cw);
        ancfPoint p = {cw, sSup[i]};
        ancfWireEval(m, p, r2, NULL, NULL, NULL, 0);
        zSup0[i] = r2[1];
    }
    ancfDynamicsDef dd = ancfDefaultDynamicsDef();
    dd.h = opt.dt;
    OutFile fp;
    if (!writeParams(&fp, opt.out, &opt, &def, &dd)) {
        abandonFile(&fd);
        ancfCatenaryDestroy(cat);
        return 1;
    }
    ancfDynamics *dyn = NULL;
    ancfDynamicsCreate(m, &dd, &dyn, err, ANCF_ERR_MAX);
    OutFile fu;
    fu.f = NULL;
    if (!dyn) fprintf(stderr, "catenary: ancfDynamicsCreate: %s\n", err);
    if (!dyn || !openFile(&fu, opt.out, "uplift.csv")) {
        abandonFile(&fd);
        abandonFile(&fp);
        ancfDynamicsDestroy(dyn);
        ancfCatenaryDestroy(cat);
        return 1;
    }
    fprintf(fu.f, "t_s,x_load_m,uplift_load_m");
    for (int i = 0; i < nSup; i++)
        fprintf(fu.f, ",uplift_support%d_x%.0fm_m", a0 + i, ancfCatenarySupportX(cat, a0 + i));
    fprintf(fu.f, "\n");
    printf("moving load: %g N up at %g km/h over %.1f m: %d steps of %g s\n", opt.force,
           opt.speedKmh, length, nSteps, opt.dt);
    fflush(stdout);

    double tRun = now(), maxLoadUplift = 0.0;
    long iters = 0, facts = 0;
    int ok = 1, every = nSteps / 10 > 0 ? nSteps / 10 : 1;
    for (int k = 0; k < nSteps; k++) {
        ancfPointLoad load;
        double x = v * (k + 0.5) * opt.dt;
        load.p.wire = cw;
        if (ancfWireLocateX(m, cw, x, &load.p.s, NULL, 0) != ANCF_OK) break; /* past the end */
        load.fx = 0.0;
        load.fz = opt.force;
        ancfStepReport sr;
        s = ancfDynamicsStep(dyn, &load, 1, &sr, err, ANCF_ERR_MAX);
        if (s != ANCF_OK) {
            fprintf(stderr, "catenary: step %d (t = %.4f s, load at x = %.2f m): %s: %s\n", k,
                    (k + 1) * opt.dt, x, ancfStatusName(s), err);
            ok = 0;
            break;
        }
        iters += sr.iterations;
        facts += sr.factorizations;
        double r2[2], z0;
        ancfWireEval(m, load.p, r2, NULL, NULL, NULL, 0);
        ancfCatenaryStaticHeight(cat, x, &z0, NULL, 0);
        double up = r2[1] - z0;
        fprintf(fu.f, "%.6f,%.4f,%.6e", ancfDynamicsTime(dyn), x, up);
        if (x >= xs0 && x <= ancfCatenarySupportX(cat, a1 + 1) && up > maxLoadUplift)
            maxLoadUplift = up;
        for (int i = 0; i < nSup; i++) {
            ancfPoint p = {cw, sSup[i]};
            ancfWireEval(m, p, r2, NULL, NULL, NULL, 0);
            double us = r2[1] - zSup0[i];
            if (us > maxSup[i]) maxSup[i] = us;
            fprintf(fu.f, ",%.6e", us);
        }
        fprintf(fu.f, "\n");
        if ((k + 1) % every == 0)
            fprintf(stderr, "catenary: %3d %% (t = %.2f s, %.1f s wall)\n",
                    (int)(100.0 * (k + 1) / nSteps), (k + 1) * opt.dt, now() - tRun);
    }
    double wall = now() - tRun, simT = ancfDynamicsTime(dyn);
    /* all or nothing: the run's files replace earlier ones only when all are complete */
    if (!ok || !closeFile(&fu) || !commitFile(&fd) || !commitFile(&fp) || !commitFile(&fu)) {
        abandonFile(&fu);
        abandonFile(&fd);
        abandonFile(&fp);
        ancfDynamicsDestroy(dyn);
        ancfCatenaryDestroy(cat);
        return 1;
    }

    /* summary */
    printf("dynamics: %.3f s simulated in %.2f s wall (real-time factor %.2f), %.2f Newton "
           "iterations and %.3f factorisations per step\n",
           simT, wall, simT / wall, (double)iters / nSteps, (double)facts / nSteps);
    printf("max uplift under the load in spans %d-%d: %.2f mm\n", a0 + 1, a1 + 1,
           maxLoadUplift * 1e3);
    for (int i = 0; i < nSup; i++)
        printf("max uplift at support %d (x = %.0f m): %.2f mm\n", a0 + i,
               ancfCatenarySupportX(cat, a0 + i), maxSup[i] * 1e3);

    /* shutdown */
    ancfDynamicsDestroy(dyn);
    ancfCatenaryDestroy(cat);
    return 0;
}
