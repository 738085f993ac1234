/* modal.c - lowest natural frequencies about the current state.
 *
 * Subspace iteration with Rayleigh-Ritz (Bathe, Finite Element Procedures, sec. 11.6): a
 * block of p > count vectors is repeatedly multiplied by K^-1 M (one CHOLMOD factor of the
 * tangent stiffness K, solves per column), projected onto K and M, and the small dense
 * problem Kr z = lambda Mr z solved by a Cholesky reduction and cyclic Jacobi rotations
 * written here.  The lowest eigenvalues converge with the ratio (lambda_i/lambda_p+1)^2 per
 * iteration; the loop stops when the lowest count values change by < 1e-12 relative. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ancf_internal.h"

/* Eigenvalues w and eigenvectors (columns of V, row-major n x n) of the symmetric A
 * (destroyed), by cyclic Jacobi rotations. */
static void jacobiEig(int n, double *A, double *V, double *w) {
    for (int i = 0; i < n * n; i++)
        V[i] = 0.0;
    for (int i = 0; i < n; i++)
        V[i * n + i] = 1.0;
    for (int sweep = 0; sweep < 100; sweep++) {
        double off = 0.0, diag = 0.0;
        for (int i = 0; i < n; i++) {
            diag += A[i * n + i] * A[i * n + i];
            for (int j = i + 1; j < n; j++)
                off += A[i * n + j] * A[i * n + j];
        }
        if (off <= 1e-30 * diag) break;
        for (int p = 0; p < n; p++)
            for (int q = p + 1; q < n; q++) {
                double apq = A[p * n + q];
                if (apq == 0.0) continue;
                /* rotation that zeroes A[p][q] (Golub & Van Loan, alg. 8.4.1) */
                double tau = (A[q * n + q] - A[p * n + p]) / (2.0 * apq);
                double t = (tau >= 0 ? 1.0 : -1.0) / (fabs(tau) + sqrt(1.0 + tau * tau));
                double c = 1.0 / sqrt(1.0 + t * t), s = t * c;
                for (int k = 0; k < n; k++) {
                    double akp = A[k * n + p], akq = A[k * n + q];
                    A[k * n + p] = c * akp - s * akq;
                    A[k * n + q] = s * akp + c * akq;
                }
                for (int k = 0; k < n; k++) {
                    double apk = A[p * n + k], aqk = A[q * n + k];
                    A[p * n + k] = c * apk - s * aqk;
                    A[q * n + k] = s * apk + c * aqk;
                }
                for (int k = 0; k < n; k++) {
                    double vkp = V[k * n + p], vkq = V[k * n + q];
                    V[k * n + p] = c * vkp - s * vkq;
                    V[k * n + q] = s * vkp + c * vkq;
                }
            }
    }
    for (int i = 0; i < n; i++)
        w[i] = A[i * n + i];
}

/* Solves Kr z = lambda Mr z (p x p, row-major, both destroyed); lam ascending, Z columns
 * Mr-orthonormal.  Returns 0 when Mr is not positive definite. */
static int denseGeneralEig(int p, double *Kr, double *Mr, double *lam, double *Z, double *W) {
    /* Cholesky Mr = L L^T, L stored in the lower triangle of Mr */
    for (int j = 0; j < p; j++) {
        double d = Mr[j * p + j];
        for (int k = 0; k < j; k++)
            d -= Mr[j * p + k] * Mr[j * p + k];
        if (!(d > 0.0)) return 0;
        d = sqrt(d);
        Mr[j * p + j] = d;
        for (int i = j + 1; i < p; i++) {
            double s = Mr[i * p + j];
            for (int k = 0; k < j; k++)
                s -= Mr[i * p + k] * Mr[j * p + k];
            Mr[i * p + j] = s / d;
        }
    }
    /* C = L^-1 Kr L^-T: forward substitution on the columns, then on the rows */
    for (int c = 0; c < p; c++)
        for (int i = 0; i < p; i++) {
            double s = Kr[i * p + c];
            for (int k = 0; k < i; k++)
                s -= Mr[i * p + k] * Kr[k * p + c];
            Kr[i * p + c] = s / Mr[i * p + i];
        }
    for (int r = 0; r < p; r++)
        for (int i = 0; i < p; i++) {
            double s = Kr[r * p + i];
            for (int k = 0; k < i; k++)
                s -= Mr[i * p + k] * Kr[r * p + k];
            Kr[r * p + i] = s / Mr[i * p + i];
        }
    for (int i = 0; i < p; i++) /* symmetrise the roundoff */
        for (int j = i + 1; j < p; j++)
            Kr[i * p + j] = Kr[j * p + i] = 0.5 * (Kr[i * p + j] + Kr[j * p + i]);
    jacobiEig(p, Kr, W, lam);
    /* Z = L^-T W, then sort ascending */
    for (int c = 0; c < p; c++)
        for (int i = p - 1; i >= 0; i--) {
            double s = W[i * p + c];
            for (int k = i + 1; k < p; k++)
                s -= Mr[k * p + i] * Z[k * p + c];
            Z[i * p + c] = s / Mr[i * p + i];
        }
    for (int i = 0; i < p; i++) { /* selection sort of the columns */
        int b = i;
        for (int j = i + 1; j < p; j++)
            if (lam[j] < lam[b]) b = j;
        if (b == i) continue;
        double t = lam[i];
        lam[i] = lam[b];
        lam[b] = t;
        for (int k = 0; k < p; k++) {
            t = Z[k * p + i];
            Z[k * p + i] = Z[k * p + b];
            Z[k * p + b] = t;
        }
    }
    return 1;
}

ancfStatus ancfModalAnalysis(ancfMesh *m, int count, double *freqs, double *modes, char *err,
                             size_t errSize) {
    ancfStatus ready = ancf_check_ready(m, "ancfModalAnalysis", err, errSize);
    if (ready != ANCF_OK) return ready;
    if (!freqs) {
        ancf_set_error(err, errSize, "ancfModalAnalysis: freqs is NULL");
        return ANCF_EINVAL;
    }
    int n = m->nFree;
    ancfStatus cs = ancf_check_int("ancfModalAnalysis", "count", count, 1, n, err, errSize);
    if (cs != ANCF_OK) return cs;
    int p = 2 * count > count + 8 ? 2 * count : count + 8;
    if (p > n) p = n;
    size_t nnz = ((const int *)m->A->p)[n];
    double *Kx = malloc(nnz * sizeof(double));
    double *X = malloc((size_t)n * p * sizeof(double)), *Y = malloc((size_t)n * p * sizeof(double));
    double *KY = malloc((size_t)n * p * sizeof(double)),
           *MY = malloc((size_t)n * p * sizeof(double));
    double *dense = malloc((size_t)5 * p * p * sizeof(double));
    double *lam = malloc((size_t)2 * p * sizeof(double));
    ancfStatus st = ANCF_OK;
    if (!Kx || !X || !Y || !KY || !MY || !dense || !lam) {
        ancf_set_error(err, errSize, "ancfModalAnalysis: out of memory");
        st = ANCF_ENOMEM;
        goto done;
    }
    double *Kr = dense, *Mr = dense + p * p, *Z = dense + 2 * p * p, *W = dense + 3 * p * p;
    double *lamOld = lam + p;

    /* tangent stiffness about the current state (velocities play no part) */
    ancf_assemble(m, m->q, NULL, 0.0, 1.0, 0.0, Kx);
    st = ancf_factor(m, m->L, Kx, "ancfModalAnalysis", err, errSize);
    if (st != ANCF_OK) goto done;

    /* deterministic pseudo-random start block */
    unsigned long long seed = 0x9E3779B97F4A7C15ULL;
    for (size_t i = 0; i < (size_t)n * p; i++) {
        seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
        X[i] = (double)(seed >> 11) / 9007199254740992.0 - 0.5;
    }
    for (int j = 0; j < p; j++)
        lamOld[j] = INFINITY;
    int converged = 0;
    for (int it = 0; it < 300 && !converged; it++) {
        /* Y = K^-1 M X, columns scaled to unit M-norm */
        for (int j = 0; j < p; j++) {
            double *xj = X + (size_t)j * n, *yj = Y + (size_t)j * n, *myj = MY + (size_t)j * n;
            ancf_symv(m, m->Mx, xj, myj);
            st = ancf_solve(m, m->L, myj, yj, err, errSize);
            if (st != ANCF_OK) goto done;
            ancf_symv(m, m->Mx, yj, myj);
            double s = 0.0;
            for (int i = 0; i < n; i++)
                s += yj[i] * myj[i];
            s = 1.0 / sqrt(s);
            for (int i = 0; i < n; i++) {
                yj[i] *= s;
                myj[i] *= s;
            }
            ancf_symv(m, Kx, yj, KY + (size_t)j * n);
        }
        for (int a = 0; a < p; a++)
            for (int b = a; b < p; b++) {
                double k = 0.0, mm = 0.0;
                const double *ya = Y + (size_t)a * n, *kb = KY + (size_t)b * n,
                             *mb = MY + (size_t)b * n;
                for (int i = 0; i < n; i++) {
                    k += ya[i] * kb[i];
                    mm += ya[i] * mb[i];
                }
                Kr[a * p + b] = Kr[b * p + a] = k;
                Mr[a * p + b] = Mr[b * p + a] = mm;
            }
        if (!denseGeneralEig(p, Kr, Mr, lam, Z, W)) {
            ancf_set_error(err, errSize,
                           "ancfModalAnalysis: the iteration block lost rank (Mr not positive "
                           "definite); try a smaller count");
            st = ANCF_ESINGULAR;
            goto done;
        }
        /* X = Y Z */
        for (int j = 0; j < p; j++) {
            double *xj = X + (size_t)j * n;
            memset(xj, 0, (size_t)n * sizeof(double));
            for (int k = 0; k < p; k++) {
                double z = Z[k * p + j];
                const double *yk = Y + (size_t)k * n;
                for (int i = 0; i < n; i++)
                    xj[i] += z * yk[i];
            }
        }
        converged = 1;
        for (int j = 0; j < count; j++)
            if (!(fabs(lam[j] - lamOld[j]) <= 1e-12 * fabs(lam[j]))) converged = 0;
        memcpy(lamOld, lam, (size_t)p * sizeof(double));
    }
    if (!converged) {
        ancf_set_error(err, errSize,
                       "ancfModalAnalysis: subspace iteration did not converge in 300 iterations");
        st = ANCF_ENOCONV;
        goto done;
    }
    for (int j = 0; j < count; j++) {
        freqs[j] = sqrt(fabs(lam[j])) / (2.0 * M_PI);
        if (modes) {
            double *md = modes + (size_t)j * 4 * m->nNodes;
            memset(md, 0, 4 * (size_t)m->nNodes * sizeof(double));
            for (int i = 0; i < n; i++)
                md[m->coordOf[i]] = X[(size_t)j * n + i];
        }
    }
done:
    free(Kx);
    free(X);
    free(Y);
    free(KY);
    free(MY);
    free(dense);
    free(lam);
    return st;
}
