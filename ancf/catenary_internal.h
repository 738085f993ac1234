/* catenary_internal.h - the catenary object, shared by catenary.c (definition, layout,
 * accessors) and formfind.c (form finding, elasticity).  Not part of the public API. */
#ifndef ANCF_CATENARY_INTERNAL_H
#define ANCF_CATENARY_INTERNAL_H

#include "ancf_catenary.h"
#include "ancf_internal.h"

struct ancfCatenary {
    ancfCatenaryDef def; /* copy; its pointers are redirected to the arrays below */
    int spans;
    double *spanLen;     /* spans */
    double *supportX;    /* spans + 1 */
    double *dropperXAll; /* spans * droppersPerSpan, positions in the span */

    /* mesh layout: both wires have the same node x positions (nodes at every support and
     * dropper, equal elements in between) */
    int nodes;        /* nodes per wire */
    double *nodeX;    /* design x of each node */
    int *supportNode; /* spans + 1: node index (in the wire) of each support */
    int nDroppers;
    int *dropperNode; /* nDroppers: node index of each dropper */
    ancfCatenaryDropper *droppers;

    ancfMesh *mesh;
    int cw, mw;                /* wire indices of the contact and messenger wire */
    int *steadyArm;            /* spans + 1 ground spring ids, -1 at the ends */
    double *steadyArmPreload;  /* spans + 1 [N] */
    int *msgSupport;           /* spans + 1 ground spring ids (SPRING mode), else -1 */
    double *msgSupportPreload; /* spans + 1 [N] */

    int nq;          /* 4 * mesh node count */
    double *qStatic; /* the form-found static state */
    double *vZero;   /* nq zeros: the velocity of a static state */
    double *cwS;     /* nodes: arc coordinate of each contact wire node */
    ancfCatenaryReport report;
};

/* catenary.c: design height of the contact wire at x [m] (contact wire height minus the
 * pre-sag law). */
double ancf_cat_design_height(const ancfCatenary *cat, double x);

/* formfind.c: builds cat->mesh and form-finds it (layout already filled). */
ancfStatus ancf_cat_form_find(ancfCatenary *cat, char *err, size_t errSize);

#endif
