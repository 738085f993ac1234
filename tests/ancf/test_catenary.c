/* test_catenary.c - the catenary builder: EN 50318 default, static form finding, static
 * elasticity, and the errors of bad definitions.
 *
 * Reference values: en50318.md (EN 50318:2002 reference catenary) and the statics of a
 * tensioned beam-string on point supports (derived in the comments).  Most checks run on a
 * 3-span version of the default (same wires, droppers, supports); the full 10-span case is
 * fast enough to run here too (about 0.1 s).  The moving-load convergence study is in
 * test_long_catenary.c. */
#include "ancf_catenary.h"
#include "rtest.h"

#include <stdlib.h>

static char err[ANCF_ERR_MAX];

/* The default definition is the EN 50318:2002 table of en50318.md. */
static void test_default_is_en50318(void) {
    ancfCatenaryDef d = ancfDefaultCatenaryDef();
    RT_CHECK(d.spanCount == 10);
    RT_NEAR(d.spanLength, 60.0, 0);
    RT_NEAR(d.encumbrance, 1.2, 0);
    RT_NEAR(d.presag, 0.0, 0);
    RT_CHECK(d.droppersPerSpan == 9);
    RT_NEAR(d.dropperX[0], 4.5, 1e-12);
    RT_NEAR(d.dropperX[8], 55.5, 1e-12);
    RT_NEAR(d.dropperStiffness, 1e5, 0);
    RT_CHECK(d.dropperLaw == ANCF_SPRING_TENSION_ONLY);
    RT_NEAR(d.contactWire.tension, 20000.0, 0);
    RT_NEAR(d.contactWire.rhoA, 1.35, 0);
    RT_REL(d.contactWire.EA, 17.7e6, 1e-12);
    RT_NEAR(d.messengerWire.tension, 16000.0, 0);
    RT_NEAR(d.messengerWire.rhoA, 1.07, 0);
    RT_REL(d.messengerWire.EA, 7.2039e6, 1e-12);
    RT_NEAR(d.contactWire.EI, 195.0, 0);
    RT_NEAR(d.messengerWire.EI, 131.7, 0);
    RT_NEAR(d.steadyArmStiffness, 300.0, 0);
    RT_CHECK(ancfCatenaryDefValidate(&d, err, ANCF_ERR_MAX) == ANCF_OK);
}

/* Builds the default catenary with 'spans' spans (and elementLength h when h > 0); NULL (and
 * a failed check) on error. */
/* Builds a catenary from d; a failure is a failed check with its message printed. */
static ancfCatenary *buildDef(const ancfCatenaryDef *d) {
    ancfCatenary *cat = NULL;
    ancfStatus s = ancfCatenaryCreate(d, &cat, err, ANCF_ERR_MAX);
    if (s != ANCF_OK) fprintf(stderr, "ancfCatenaryCreate: %s: %s\n", ancfStatusName(s), err);
    RT_CHECK(s == ANCF_OK && cat != NULL);
    return cat;
}

/* The default (EN 50318) catenary with spans spans and, when h > 0, elements of h. */
static ancfCatenary *build(int spans, double h) {
    ancfCatenaryDef d = ancfDefaultCatenaryDef();
    d.spanCount = spans;
    if (h > 0) d.elementLength = h;
    return buildDef(&d);
}

/* Static state after form finding, measured here from the mesh (not from the report):
 * contact wire at its design height within 0.1 mm at every dropper and support (the task's
 * tolerance; form finding aims at 0.01 mm), droppers vertical within 1 mm, none slack. */
static void checkStatic(ancfCatenary *cat) {
    ancfMesh *m = ancfCatenaryMesh(cat);
    int cw = ancfCatenaryContactWire(cat), mw = ancfCatenaryMessengerWire(cat);
    double maxErr = 0, maxTilt = 0, maxDrift = 0;
    int slack = 0;
    for (int k = 0; k < ancfCatenaryDropperCount(cat); k++) {
        ancfCatenaryDropper d = ancfCatenaryGetDropper(cat, k);
        RT_CHECK(d.spring >= 0);
        double rc[2], rm[2], len, f;
        ancfPoint pc = {cw, d.sContact}, pm = {mw, d.sMessenger};
        ancfWireEval(m, pc, rc, NULL, NULL, NULL, 0);
        ancfWireEval(m, pm, rm, NULL, NULL, NULL, 0);
        ancfSpringState(m, d.spring, &len, &f);
        if (fabs(rc[1] - d.designHeight) > maxErr) maxErr = fabs(rc[1] - d.designHeight);
        if (fabs(rc[0] - d.x) > maxDrift) maxDrift = fabs(rc[0] - d.x); /* along the track */
        if (fabs(rm[0] - rc[0]) > maxTilt) maxTilt = fabs(rm[0] - rc[0]);
        if (!(f > 0.0)) slack++;
    }
    int spans = ancfCatenarySpanCount(cat);
    for (int i = 0; i <= spans; i++) {
        /* the end nodes by arc coordinate (a weighted end may sit a little inside) */
        double x = ancfCatenarySupportX(cat, i), s = 0.0, r[2];
        if (i == spans)
            s = ancfWireLength(m, cw);
        else if (i > 0)
            RT_CHECK(ancfWireLocateX(m, cw, x, &s, NULL, 0) == ANCF_OK);
        ancfPoint p = {cw, s};
        ancfWireEval(m, p, r, NULL, NULL, NULL, 0);
        double e = fabs(r[1] - ancfCatenaryDesignHeight(cat, x));
        if (e > maxErr) maxErr = e;
    }
    const ancfCatenaryReport *rep = ancfCatenaryGetReport(cat);
    printf("  form finding: %d correction passes, %d Newton iterations, max height error "
           "%.3g mm, max dropper tilt %.3g mm, max drift of a dropper clamp from its design x "
           "%.3g mm, slack droppers %d, dropper forces %.2f..%.2f N, free lengths "
           "%.4f..%.4f m\n",
           rep->iterations, rep->staticIterations, maxErr * 1e3, maxTilt * 1e3, maxDrift * 1e3,
           slack, rep->minDropperForce, rep->maxDropperForce, rep->minDropperLength,
           rep->maxDropperLength);
    RT_NEAR(maxErr, 0.0, 1e-4);
    RT_NEAR(maxTilt, 0.0, 1e-3);
    RT_CHECK(slack == 0);
    RT_CHECK(rep->compressedDroppers == 0);
    RT_CHECK(rep->converged);
    RT_CHECK(rep->warnings == 0u); /* no dropper changed state in any static solve */
}

/* Vertical balance of the middle span of three (symmetric about it): its droppers and half
 * of the two steady arms carry its contact wire, w L = 1.35 * 9.81 * 60 N.  Exact statics;
 * the static solve leaves 1e-4 N per coordinate: tolerance 0.01 N. */
static void checkSpanBalance(ancfCatenary *cat) {
    const ancfCatenaryDef *def = ancfCatenaryGetDef(cat);
    int nd = def->droppersPerSpan, span = ancfCatenarySpanCount(cat) / 2;
    double sum = 0.5 * (ancfCatenarySteadyArmPreload(cat, span) +
                        ancfCatenarySteadyArmPreload(cat, span + 1));
    for (int j = 0; j < nd; j++) {
        ancfCatenaryDropper d = ancfCatenaryGetDropper(cat, span * nd + j);
        sum += d.staticForce;
    }
    RT_NEAR(sum, def->contactWire.rhoA * def->gravity * def->spanLength, 0.01);
}

/* Dropper and steady-arm forces of the middle span against the statics of a tensioned beam
 * on level point supports.  A string gives R_i = w (d_l + d_r)/2 (half of both neighbouring
 * intervals).  Bending (lambda = sqrt(EI/H) = 0.099 m) rounds each kink of angle R/H over a
 * boundary layer with the hogging moment M_i = lambda R_i / 2 (infinite beam-string under a
 * point load: z = R/(2H) (|x| + lambda exp(-|x|/lambda))), and moment equilibrium of each
 * interval adds (M_i - M_j)/d_ij per neighbour j.  Neglected terms are O((lambda/d)^2 R) =
 * 0.04 N: tolerance 0.06 N, on a mesh of 0.1 m elements that resolves the boundary layer. */
static void checkDropperForces(ancfCatenary *cat) {
    const ancfCatenaryDef *def = ancfCatenaryGetDef(cat);
    double w = def->contactWire.rhoA * def->gravity, H = def->contactWire.tension;
    double lam = sqrt(def->contactWire.EI / H), L = def->spanLength;
    int nd = def->droppersPerSpan, span = ancfCatenarySpanCount(cat) / 2;
    /* held points of one span: support, droppers, support (periodic in the middle) */
    double x[ANCF_CAT_MAX_DROPPERS + 3], R[ANCF_CAT_MAX_DROPPERS + 3];
    int n = nd + 2;
    x[0] = 0.0;
    for (int j = 0; j < nd; j++)
        x[j + 1] = def->dropperX[j];
    x[n - 1] = L;
    for (int i = 0; i < n; i++) {
        double dl = i > 0 ? x[i] - x[i - 1] : L - x[n - 2]; /* the previous span's last gap */
        double dr = i < n - 1 ? x[i + 1] - x[i] : x[1];
        R[i] = 0.5 * w * (dl + dr);
    }
    for (int i = 1; i < n - 1; i++) { /* droppers */
        double Mi = 0.5 * lam * R[i], Ml = 0.5 * lam * R[i - 1], Mr = 0.5 * lam * R[i + 1];
        double want = R[i] + (Mi - Ml) / (x[i] - x[i - 1]) + (Mi - Mr) / (x[i + 1] - x[i]);
        ancfCatenaryDropper d = ancfCatenaryGetDropper(cat, span * nd + i - 1);
        RT_NEAR(d.staticForce, want, 0.06);
    }
    double M0 = 0.5 * lam * R[0], M1 = 0.5 * lam * R[1], Mp = 0.5 * lam * R[n - 2];
    double want = R[0] + (M0 - M1) / x[1] + (M0 - Mp) / (L - x[n - 2]);
    RT_NEAR(ancfCatenarySteadyArmPreload(cat, span), want, 0.06);
    printf("  steady arm preload %.4f N (beam-string %.4f N, string %.4f N)\n",
           ancfCatenarySteadyArmPreload(cat, span), want, R[0]);
}

/* Mid-span dropper length against the cable theorem for the messenger, z = z_s - M/H, M the
 * simply supported moment of its weight and of the dropper forces (from the model), with
 * the same beam-string correction: the hogging moment lambda R_s/2 at each support (R_s the
 * support reaction, lambda = sqrt(131.7/16000) = 0.091 m) lifts the span by lambda R_s/(2H)
 * = 3.9 mm and the rounded kink at the loaded point by lambda F/(2H) = 0.24 mm.  Neglected:
 * the weight per arc rather than per horizontal length (< 0.1 % of the load, < 0.3 mm of
 * sag).  Tolerance 0.5 mm on 0.1 m elements. */
static void checkMessengerSag(ancfCatenary *cat) {
    const ancfCatenaryDef *def = ancfCatenaryGetDef(cat);
    int nd = def->droppersPerSpan, span = ancfCatenarySpanCount(cat) / 2, mid = nd / 2;
    double L = def->spanLength, wm = def->messengerWire.rhoA * def->gravity;
    double H = def->messengerWire.tension, lam = sqrt(def->messengerWire.EI / H);
    double x0 = ancfCatenarySupportX(cat, span), xm = def->dropperX[mid];
    double Va = 0.5 * wm * L, M;
    ancfCatenaryDropper d[ANCF_CAT_MAX_DROPPERS];
    for (int j = 0; j < nd; j++) {
        d[j] = ancfCatenaryGetDropper(cat, span * nd + j);
        Va += d[j].staticForce * (L - def->dropperX[j]) / L;
    }
    M = Va * xm - 0.5 * wm * xm * xm;
    for (int j = 0; j < mid; j++)
        M -= d[j].staticForce * (xm - def->dropperX[j]);
    double lenString = def->encumbrance - M / H;
    double Rs = 2.0 * Va; /* symmetric spans on both sides of the support */
    double len = lenString + lam * Rs / (2.0 * H) + lam * d[mid].staticForce / (2.0 * H);
    double lenModel = d[mid].freeLength + d[mid].staticForce / def->dropperStiffness;
    printf("  mid-span dropper of span %d at x = %.3f m: length %.5f m (beam-string %.5f m, "
           "string %.5f m)\n",
           span, x0 + xm, lenModel, len, lenString);
    RT_NEAR(lenModel, len, 5e-4);
}

/* Static height midway between two droppers of the middle span: a string sags by
 * w d^2/(8H) = 3.36 mm over d = 6.375 m; the beam's boundary layer at each held point lifts
 * the string part by lambda R/(2H) = 0.21 mm (see checkDropperForces).  Tolerance 0.02 mm
 * (the next terms are O(lambda/d) of the correction). */
static void checkStaticHeight(ancfCatenary *cat) {
    const ancfCatenaryDef *def = ancfCatenaryGetDef(cat);
    int span = ancfCatenarySpanCount(cat) / 2;
    double w = def->contactWire.rhoA * def->gravity, H = def->contactWire.tension;
    double lam = sqrt(def->contactWire.EI / H), dd = def->dropperX[3] - def->dropperX[2];
    double x = ancfCatenarySupportX(cat, span) + 0.5 * (def->dropperX[2] + def->dropperX[3]);
    double z = 0, R = w * dd; /* both droppers carry w d (equal intervals) */
    RT_CHECK(ancfCatenaryStaticHeight(cat, x, &z, err, ANCF_ERR_MAX) == ANCF_OK);
    double want = def->contactWireHeight - w * dd * dd / (8.0 * H) + lam * R / (2.0 * H);
    printf("  static height midway between droppers (x = %.4f m): %.5f m (beam-string %.5f m)\n", x,
           z, want);
    RT_NEAR(z, want, 2e-5);
    RT_CHECK(ancfCatenaryStaticHeight(cat, -1.0, &z, err, ANCF_ERR_MAX) == ANCF_EINVAL);
}

/* Static elasticity at a support and at mid-span of the middle span.  en50318.md: with a
 * weak steady arm the wire's stiffness at a support comes from the wires and droppers, a
 * few kN/m; mid-span must be more elastic than the support. */
static void checkElasticity(ancfCatenary *cat) {
    int span = ancfCatenarySpanCount(cat) / 2;
    double xs = ancfCatenarySupportX(cat, span);
    double xm = 0.5 * (xs + ancfCatenarySupportX(cat, span + 1));
    double es = 0, em = 0;
    ancfStatus s1 = ancfCatenaryElasticity(cat, xs, 100.0, &es, err, ANCF_ERR_MAX);
    if (s1 != ANCF_OK) fprintf(stderr, "elasticity: %s\n", err);
    ancfStatus s2 = ancfCatenaryElasticity(cat, xm, 100.0, &em, err, ANCF_ERR_MAX);
    if (s2 != ANCF_OK) fprintf(stderr, "elasticity: %s\n", err);
    RT_CHECK(s1 == ANCF_OK && s2 == ANCF_OK);
    printf("  static elasticity (100 N up): support x = %.1f m: %.4f mm/N (%.0f N/m), mid-span "
           "x = %.1f m: %.4f mm/N (%.0f N/m), ratio %.2f\n",
           xs, es * 1e3, 1.0 / es, xm, em * 1e3, 1.0 / em, em / es);
    RT_CHECK(es > 0.0);
    RT_CHECK(em > es);
    /* en50318.md: "a few kN/m" at a support; a stiff steady arm (1e5 N/m) would break this */
    RT_CHECK(1.0 / es > 1000.0 && 1.0 / es < 10000.0);
    /* the mesh is back in its static state afterwards */
    const double *q0 = ancfCatenaryStaticState(cat);
    int nq = 4 * ancfMeshNodeCount(ancfCatenaryMesh(cat));
    double *q = malloc(sizeof(double) * nq), dmax = 0;
    ancfMeshGetState(ancfCatenaryMesh(cat), q, NULL);
    for (int i = 0; i < nq; i++)
        dmax = fmax(dmax, fabs(q[i] - q0[i]));
    free(q);
    RT_NEAR(dmax, 0.0, 0.0);
}

static void test_static_3_spans(void) {
    ancfCatenary *cat = build(3, 0.0);
    if (!cat) return;
    checkStatic(cat);
    checkSpanBalance(cat);
    checkElasticity(cat);
    /* accessors by index: -1 / NaN out of range */
    ancfCatenaryDropper none = ancfCatenaryGetDropper(cat, ancfCatenaryDropperCount(cat));
    RT_CHECK(none.spring == -1 && none.span == -1 && isnan(none.x) && isnan(none.staticForce));
    RT_CHECK(ancfCatenaryGetDropper(cat, -1).spring == -1);
    RT_CHECK(ancfCatenaryGetDropper(NULL, 0).spring == -1);
    RT_CHECK(isnan(ancfCatenarySupportX(cat, 4)) && ancfCatenarySteadyArm(cat, -1) == -1);
    ancfCatenaryDestroy(cat);
}

/* The full EN 50318:2002 catenary (10 spans, 0.5 m elements, ~2 400 elements). */
static void test_static_en50318_10_spans(void) {
    ancfCatenary *cat = build(10, 0.0);
    if (!cat) return;
    printf("  %d elements, %d free coordinates\n", ancfMeshElementCount(ancfCatenaryMesh(cat)),
           ancfMeshDofCount(ancfCatenaryMesh(cat)));
    checkStatic(cat);
    checkSpanBalance(cat);
    checkElasticity(cat);
    ancfCatenaryDestroy(cat);
}

/* The same catenary on 0.1 m elements against the beam-string statics. */
static void test_statics_vs_beam_string(void) {
    ancfCatenary *cat = build(3, 0.1);
    if (!cat) return;
    checkStatic(cat);
    checkSpanBalance(cat);
    checkDropperForces(cat);
    checkMessengerSag(cat);
    checkStaticHeight(cat);
    ancfCatenaryDestroy(cat);
}

/* The 2015 benchmark layout (en50318.md "Beyond the 2002 case"): 55 m spans, 22 kN,
 * droppers at 4.5 m + k 5.75 m, 55 mm pre-sag, clamp masses, expressed with fields only;
 * the form finding must meet the same static criteria. */
static void test_static_2015_layout(void) {
    ancfCatenaryDef d = ancfDefaultCatenaryDef();
    d.spanCount = 3;
    d.spanLength = 55.0;
    d.contactWire.tension = 22000.0;
    for (int k = 0; k < 9; k++)
        d.dropperX[k] = 4.5 + 5.75 * k;
    d.presag = 0.055;
    d.contactClampMass = 0.195;
    d.messengerClampMass = 0.165;
    ancfCatenary *cat = buildDef(&d);
    if (!cat) return;
    checkStatic(cat);
    RT_NEAR(ancfCatenaryDesignHeight(cat, 55.0 + 27.5), 5.3 - 0.055, 1e-12);
    ancfCatenaryDestroy(cat);
}

/* The other support and end options form-find to the same criteria: messenger on 50 kN/m
 * springs (en50318.md), both wire ends anchored (tension held by pre-strain only). */
static void test_static_spring_supports_fixed_ends(void) {
    ancfCatenaryDef d = ancfDefaultCatenaryDef();
    d.spanCount = 3;
    d.messengerSupport = ANCF_CAT_SUPPORT_SPRING;
    d.ends = ANCF_CAT_ENDS_FIXED;
    ancfCatenary *cat = buildDef(&d);
    if (!cat) return;
    checkStatic(cat);
    checkSpanBalance(cat);
    checkElasticity(cat);
    ancfCatenaryDestroy(cat);
}

/* Extra spans copy the end spans: one defined span with one extra span at each end is the
 * same line as three defined spans, and must give the same static state. */
static void test_extra_spans(void) {
    ancfCatenaryDef d = ancfDefaultCatenaryDef();
    d.spanCount = 1;
    d.extraSpans = 1;
    ancfCatenary *a = NULL, *b = build(3, 0.0);
    RT_CHECK(ancfCatenaryCreate(&d, &a, err, ANCF_ERR_MAX) == ANCF_OK);
    if (!a || !b) {
        ancfCatenaryDestroy(a);
        ancfCatenaryDestroy(b);
        return;
    }
    RT_CHECK(ancfCatenarySpanCount(a) == 3 && ancfCatenaryExtraSpans(a) == 1);
    RT_NEAR(ancfCatenaryLength(a), 180.0, 1e-12);
    RT_CHECK(ancfCatenaryDropperCount(a) == 27);
    checkStatic(a);
    double ea = 0, eb = 0;
    RT_CHECK(ancfCatenaryElasticity(a, 90.0, 100.0, &ea, err, ANCF_ERR_MAX) == ANCF_OK);
    RT_CHECK(ancfCatenaryElasticity(b, 90.0, 100.0, &eb, err, ANCF_ERR_MAX) == ANCF_OK);
    RT_NEAR(ea, eb, 0.0); /* the same mesh and the same arithmetic */
    ancfCatenaryDestroy(a);
    ancfCatenaryDestroy(b);
}

/* --- bad definitions: status ANCF_EINVAL and a message naming the field -------------- */

static void expectError(const ancfCatenaryDef *d, const char *field) {
    ancfCatenary *cat = (ancfCatenary *)&err; /* must be reset to NULL */
    err[0] = 0;
    ancfStatus s = ancfCatenaryCreate(d, &cat, err, ANCF_ERR_MAX);
    RT_CHECK(s == ANCF_EINVAL);
    RT_CHECK(cat == NULL);
    if (!strstr(err, field)) {
        fprintf(stderr, "  message '%s' does not name '%s'\n", err, field);
        RT_CHECK(strstr(err, field) != NULL);
    }
}

static void test_bad_negative_span(void) {
    ancfCatenaryDef d = ancfDefaultCatenaryDef();
    d.spanLength = -60.0;
    expectError(&d, "spanLength");
    double L[3] = {60.0, 0.0, 60.0};
    d = ancfDefaultCatenaryDef();
    d.spanCount = 3;
    d.spanLengths = L;
    expectError(&d, "spanLengths[1]");
}

static void test_bad_span_count(void) {
    ancfCatenaryDef d = ancfDefaultCatenaryDef();
    d.spanCount = 0;
    expectError(&d, "spanCount");
}

static void test_bad_dropper_outside_span(void) {
    ancfCatenaryDef d = ancfDefaultCatenaryDef();
    d.dropperX[8] = 61.0;
    expectError(&d, "dropperX[8]");
    d = ancfDefaultCatenaryDef();
    d.dropperX[0] = -1.0;
    expectError(&d, "dropperX[0]");
    d = ancfDefaultCatenaryDef();
    d.dropperX[4] = d.dropperX[3]; /* not increasing */
    expectError(&d, "dropperX[4]");
}

static void test_bad_element_length(void) {
    ancfCatenaryDef d = ancfDefaultCatenaryDef();
    d.elementLength = 0.0;
    expectError(&d, "elementLength");
    d.elementLength = -0.5;
    expectError(&d, "elementLength");
    d.elementLength = NAN;
    expectError(&d, "elementLength");
}

static void test_bad_tension(void) {
    ancfCatenaryDef d = ancfDefaultCatenaryDef();
    d.contactWire.tension = 0.0;
    expectError(&d, "contactWire.tension");
    d = ancfDefaultCatenaryDef();
    d.messengerWire.tension = -16000.0;
    expectError(&d, "messengerWire.tension");
}

static void test_bad_wire_data(void) {
    ancfCatenaryDef d = ancfDefaultCatenaryDef();
    d.contactWire.rhoA = 0.0;
    expectError(&d, "contactWire.rhoA");
    d = ancfDefaultCatenaryDef();
    d.messengerWire.EA = 20000.0; /* below twice the tension */
    expectError(&d, "messengerWire.EA");
    d = ancfDefaultCatenaryDef();
    d.contactWire.EI = -1.0;
    expectError(&d, "contactWire.EI");
}

static void test_bad_extra_spans(void) {
    ancfCatenaryDef d = ancfDefaultCatenaryDef();
    d.extraSpans = -1;
    expectError(&d, "extraSpans");
}

static void test_bad_dropper_count(void) {
    ancfCatenaryDef d = ancfDefaultCatenaryDef();
    d.droppersPerSpan = ANCF_CAT_MAX_DROPPERS + 1;
    expectError(&d, "droppersPerSpan");
}

static void test_bad_dropper_stiffness(void) {
    ancfCatenaryDef d = ancfDefaultCatenaryDef();
    d.dropperStiffness = 0.0;
    expectError(&d, "dropperStiffness");
}

static void test_bad_presag(void) {
    ancfCatenaryDef d = ancfDefaultCatenaryDef();
    d.presag = 1.5; /* more than the encumbrance */
    expectError(&d, "presag");
}

static void test_bad_not_from_default(void) {
    ancfCatenaryDef d;
    memset(&d, 0, sizeof d);
    expectError(&d, "ancfDefaultCatenaryDef");
    expectError(NULL, "NULL");
}

/* An encumbrance smaller than the messenger's sag cannot be form-found: the mid-span
 * droppers would need a negative length (the messenger sags ~0.8 m, en50318.md geometry). */
static void test_bad_encumbrance_too_small(void) {
    ancfCatenaryDef d = ancfDefaultCatenaryDef();
    d.spanCount = 2;
    d.encumbrance = 0.3;
    expectError(&d, "free length");
    /* the stage that failed names itself once, the callee's text follows */
    RT_CHECK(strstr(err, "form finding, stage 3 (full model): dropper 1 (span 0") != NULL);
    RT_CHECK(strstr(err, "form finding: dropper") == NULL);
}

/* A pre-sag so deep that the wire's curvature needs more than its weight: with z'' = 8 p/L^2
 * the droppers would carry w d - H z'' d < 0 for p = 0.5 m (w d = 84 N, H z'' d = 142 N). */
static void test_bad_dropper_would_push(void) {
    ancfCatenaryDef d = ancfDefaultCatenaryDef();
    d.spanCount = 2;
    d.presag = 0.5;
    expectError(&d, "push");
}

int main(int argc, char **argv) {
    RT_RUN(test_default_is_en50318);
    RT_RUN(test_bad_negative_span);
    RT_RUN(test_bad_span_count);
    RT_RUN(test_bad_dropper_outside_span);
    RT_RUN(test_bad_element_length);
    RT_RUN(test_bad_tension);
    RT_RUN(test_bad_wire_data);
    RT_RUN(test_bad_extra_spans);
    RT_RUN(test_bad_dropper_count);
    RT_RUN(test_bad_dropper_stiffness);
    RT_RUN(test_bad_presag);
    RT_RUN(test_bad_not_from_default);
    RT_RUN(test_bad_encumbrance_too_small);
    RT_RUN(test_bad_dropper_would_push);
    RT_RUN(test_static_3_spans);
    RT_RUN(test_static_en50318_10_spans);
    RT_RUN(test_statics_vs_beam_string);
    RT_RUN(test_static_2015_layout);
    RT_RUN(test_static_spring_supports_fixed_ends);
    RT_RUN(test_extra_spans);
    return rtFinish();
}
