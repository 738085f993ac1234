/* teach.c - the run folder and gnuplot run of the teaching demos (teach.h). */
#include "teach.h"

#include <errno.h>
#include <signal.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* The names of the run being prepared (one run per program), for cliRunFolder's isRunFile:
 * --force replaces only a folder that holds nothing but these. */
static const teachOutput *gOutput;

static int isRunFile(const char *name) {
    for (int i = 0; gOutput && i < gOutput->run.fileCount; i++)
        if (!strcmp(name, gOutput->run.name[i])) return 1;
    return 0;
}

int teachOutputPrepare(teachOutput *o, const char *program, const char *out, int force,
                       const char *const *names, int count) {
    memset(o, 0, sizeof *o);
    gOutput = o;
    o->plots = cliOnPath("gnuplot");
    int rc = cliRunFolderPrepare(&o->run, program, out, force, names, count, isRunFile);
    if (rc < 0 && !o->plots)
        fprintf(stderr, "%s: gnuplot is not on PATH: no figures (the CSV files hold the data)\n",
                program);
    return rc;
}

int teachOutputOption(const cliParser *p, int k, int outOption, int forceOption, const char *value,
                      const char **out, int *force, int *ok) {
    if (k == forceOption) {
        *force = 1;
        return 1;
    }
    if (k != outOption) return 0;
    *out = value;
    if (cliControlCharacter(value) >= 0)
        *ok = !cliUsageError(p, "--out: the folder name holds a control character");
    return 1;
}

FILE *teachOpen(const teachOutput *o, int i) { return cliRunFolderOpen(&o->run, i); }

int teachClose(const teachOutput *o, FILE *f, int i) { return cliRunFolderClose(&o->run, f, i); }

int teachPlot(const teachOutput *o, int script, int first, int count) {
    if (!o->plots) return 0;
    int ok = cliRunGnuplot(o->run.tmp, o->run.name[script]);
    for (int i = first; i < first + count; i++) {
        struct stat st;
        if (!(ok && stat(o->run.path[i], &st) == 0 && st.st_size > 0)) ok = 0;
    }
    if (!ok) {
        for (int i = first; i < first + count; i++)
            unlink(o->run.path[i]);
        fprintf(stderr, "%s: gnuplot did not draw the figures of %s: none in the folder\n",
                o->run.program, o->run.name[script]);
    }
    return ok;
}

int teachCommit(const teachOutput *o, int force) { return cliRunFolderCommit(&o->run, force); }

int teachFinish(const teachOutput *o, int ok, int force, int script, int first, int count) {
    if (ok) teachPlot(o, script, first, count);
    if (ok)
        ok = teachCommit(o, force);
    else
        cliCleanupNow();
    if (ok) printf("results in %s\n", o->run.dir);
    return ok;
}
