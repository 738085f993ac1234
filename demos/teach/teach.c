/* teach.c - the run folder and gnuplot run of the teaching demos (teach.h). */
#include "teach.h"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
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

FILE *teachOpen(const teachOutput *o, int i) { return cliRunFolderOpen(&o->run, i); }

int teachClose(const teachOutput *o, FILE *f, int i) { return cliRunFolderClose(&o->run, f, i); }

/* Waits for gnuplot's end and reaps it, cleared from the cleanup with the signals held before
 * it is reaped (cli.h: the handler must never signal a reused pid); 1 when it exited 0. */
static int reap(pid_t pid) {
    siginfo_t si;
    int waited, status = 0;
    while ((waited = waitid(P_PID, (id_t)pid, &si, WEXITED | WNOWAIT)) < 0 && errno == EINTR)
        ;
    cliSignalsHold(1);
    cliCleanupChild(0);
    pid_t w = -1;
    if (waited == 0)
        while ((w = waitpid(pid, &status, 0)) < 0 && errno == EINTR)
            ;
    cliSignalsHold(0);
    return w == pid && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

int teachPlot(const teachOutput *o, int script, int first, int count) {
    if (!o->plots) return 0;
    cliSignalsHold(1);
    pid_t pid = fork();
    if (pid == 0) { /* the child: our signal handling is not gnuplot's */
        cliCleanupForget();
        cliSignalsHold(0);
        int devnull = open("/dev/null", O_WRONLY);
        if (devnull >= 0) dup2(devnull, STDOUT_FILENO); /* stdout is the report's */
        if (chdir(o->run.tmp) != 0) _exit(127);
        execlp("gnuplot", "gnuplot", o->run.name[script], (char *)NULL);
        _exit(127);
    }
    if (pid > 0) cliCleanupChild(pid);
    cliSignalsHold(0);
    int ok = pid > 0 && reap(pid);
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
