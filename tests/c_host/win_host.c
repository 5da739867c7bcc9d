/* A portable FMI 2.0 co-simulation host in C for the native Finger.fmu (and TorqueProfile.fmu, Object.fmu), built by
 * tests/bindings/test_win64.py twice from this one file: with mingw-w64 for win64 (LoadLibrary, run under wine on
 * binaries/win64/<id>.dll) and with cc for linux64 (dlopen on binaries/linux64/<id>.so), the reference.
 *
 *   win_host [-id <identifier>] (-tau <torques.csv> | -tp <TorqueProfile dir> <TP GUID> <vr tau[1..3]>)
 *            <Finger dir> <Finger GUID> <out.csv> <steps> <h> <vr tau_A[1..3]> <vr of each Finger output...>
 *
 * With -id the driven FMU is another one with three Real inputs (Object: F_O[1..3] from the csv).
 *
 * The dirs are unzipped FMUs (on Windows: Windows paths, e.g. Z:\tmp\...).  The torques tau_A, held over
 * each step, are read from torques.csv (three per line, one line per communication point: the paper's
 * eqs 7-9 as the test computes them, so that both platforms get the same bits) or are the outputs tau[1..3]
 * of TorqueProfile at each communication point (both FMUs stepped alongside, TorqueProfile.tau[i] ->
 * Finger.tau_A[i]).  Writes per communication point: time, the torques fed to the finger and the recorded
 * outputs, each as %.17g (exact round trip).
 */
#include <stdlib.h>
#include <string.h>

#include "host.h"

typedef void (*Proc)(void);
#ifdef _WIN32
#include <windows.h>
#define PLATFORM "win64"
#define EXT      "dll"
#define SEP      "\\"
typedef HMODULE Lib;
static Lib lib_open(const char *path) { return LoadLibraryA(path); }
static Proc lib_sym(Lib lib, const char *name) { return (Proc)GetProcAddress(lib, name); }
static void lib_close(Lib lib) { FreeLibrary(lib); }
static const char *lib_error(void)
{
    static char buf[64];
    snprintf(buf, sizeof buf, "LoadLibrary error %lu", (unsigned long)GetLastError());
    return buf;
}
#else
#define PLATFORM "linux64"
#define EXT      "so"
#define SEP      "/"
typedef void *Lib;
static Lib lib_open(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static Proc lib_sym(Lib lib, const char *name)
{
    Proc p;
    *(void **)&p = dlsym(lib, name);
    return p;
}
static void lib_close(Lib lib) { dlclose(lib); }
static const char *lib_error(void) { return dlerror(); }
#endif

typedef struct {
    Lib lib;
    fmi2Component c;
    fmi2InstantiateTYPE *fmi2Instantiate;
    fmi2SetupExperimentTYPE *fmi2SetupExperiment;
    fmi2EnterInitializationModeTYPE *fmi2EnterInitializationMode;
    fmi2ExitInitializationModeTYPE *fmi2ExitInitializationMode;
    fmi2SetRealTYPE *fmi2SetReal;
    fmi2GetRealTYPE *fmi2GetReal;
    fmi2DoStepTYPE *fmi2DoStep;
    fmi2TerminateTYPE *fmi2Terminate;
    fmi2FreeInstanceTYPE *fmi2FreeInstance;
} Fmu;

static const fmi2CallbackFunctions callbacks = {host_logger, calloc, free, NULL, NULL};

#define LOAD(f, name)                                                                                                  \
    if (!((f)->name = (name##TYPE *)lib_sym((f)->lib, #name))) {                                                       \
        fprintf(stderr, "%s: missing %s\n", path, #name);                                                              \
        return 2;                                                                                                      \
    }
#define CHECK(call)                                                                                                    \
    if ((call) > fmi2Warning) {                                                                                        \
        fprintf(stderr, "%s failed\n", #call);                                                                         \
        return 3;                                                                                                      \
    }

/* Load dir/binaries/<platform>/<id>.<ext>, instantiate and initialize it; 0 on success. */
static int open_fmu(Fmu *f, const char *dir, const char *id, const char *guid)
{
    char path[4096], uri[4200];
    snprintf(path, sizeof path, "%s" SEP "binaries" SEP PLATFORM SEP "%s." EXT, dir, id);
    if (!(f->lib = lib_open(path))) {
        fprintf(stderr, "%s: %s\n", path, lib_error());
        return 2;
    }
    /* clang-format off */
    LOAD(f, fmi2Instantiate) LOAD(f, fmi2SetupExperiment) LOAD(f, fmi2EnterInitializationMode)
    LOAD(f, fmi2ExitInitializationMode) LOAD(f, fmi2SetReal) LOAD(f, fmi2GetReal) LOAD(f, fmi2DoStep)
    LOAD(f, fmi2Terminate) LOAD(f, fmi2FreeInstance); /* (each LOAD is a whole statement) */
    /* clang-format on */
#ifdef _WIN32
    snprintf(uri, sizeof uri, "file:///%s/resources", dir);
    for (char *p = uri; *p; p++)
        if (*p == '\\') *p = '/';
#else
    snprintf(uri, sizeof uri, "file://%s/resources", dir);
#endif
    f->c = f->fmi2Instantiate(id, fmi2CoSimulation, guid, uri, &callbacks, fmi2False, fmi2False);
    if (!f->c) {
        fprintf(stderr, "%s: fmi2Instantiate failed\n", id);
        return 3;
    }
    CHECK(f->fmi2SetupExperiment(f->c, fmi2False, 0.0, 0.0, fmi2False, 0.0))
    CHECK(f->fmi2EnterInitializationMode(f->c))
    CHECK(f->fmi2ExitInitializationMode(f->c))
    return 0;
}

static int close_fmu(Fmu *f)
{
    CHECK(f->fmi2Terminate(f->c))
    f->fmi2FreeInstance(f->c);
    lib_close(f->lib);
    return 0;
}

int main(int argc, char **argv)
{
    Fmu tp = {0}, finger = {0};
    fmi2ValueReference tp_vr[3];
    const char *tp_dir = NULL, *tp_guid = NULL, *tau_csv = NULL;
    FILE *torques = NULL;
    const char *id = "Finger";
    int a = 0, o = 1, rc;
    if (argc > 3 && strcmp(argv[1], "-id") == 0) id = argv[2], o = 3;
    if (argc > o + 1 && strcmp(argv[o], "-tau") == 0) {
        tau_csv = argv[o + 1];
        a = o + 2;
    } else if (argc > o + 5 && strcmp(argv[o], "-tp") == 0) {
        tp_dir = argv[o + 1], tp_guid = argv[o + 2];
        for (int i = 0; i < 3; i++) tp_vr[i] = (fmi2ValueReference)atoi(argv[o + 3 + i]);
        a = o + 6;
    }
    if (!a || argc - a < 9) {
        fprintf(stderr,
                "usage: %s [-id identifier] (-tau torques.csv | -tp dir guid vr_tau1 vr_tau2 vr_tau3) dir guid out.csv "
                "steps h "
                "vr_tau_A1 vr_tau_A2 vr_tau_A3 vr_out...\n",
                argv[0]);
        return 1;
    }
    if (tau_csv && !(torques = fopen(tau_csv, "r"))) {
        fprintf(stderr, "cannot read %s\n", tau_csv);
        return 4;
    }
    const char *dir = argv[a], *guid = argv[a + 1], *csv = argv[a + 2];
    const int steps = atoi(argv[a + 3]);
    const double h = strtod(argv[a + 4], NULL);
    fmi2ValueReference tau_vr[3];
    for (int i = 0; i < 3; i++) tau_vr[i] = (fmi2ValueReference)atoi(argv[a + 5 + i]);
    const int n_out = argc - a - 8;
    fmi2ValueReference *out_vr = calloc(n_out, sizeof *out_vr);
    fmi2Real *out = calloc(n_out, sizeof *out);
    for (int i = 0; i < n_out; i++) out_vr[i] = (fmi2ValueReference)atoi(argv[a + 8 + i]);

    if (tp_dir && (rc = open_fmu(&tp, tp_dir, "TorqueProfile", tp_guid))) return rc;
    if ((rc = open_fmu(&finger, dir, id, guid))) return rc;
    FILE *f = fopen(csv, "w");
    if (!f) {
        fprintf(stderr, "cannot write %s\n", csv);
        return 4;
    }
    for (int k = 0; k <= steps; k++) {
        const double t = k * h;
        fmi2Real tau[3];
        if (tp_dir) {
            CHECK(tp.fmi2GetReal(tp.c, tp_vr, 3, tau))
        } else if (fscanf(torques, "%lf,%lf,%lf", &tau[0], &tau[1], &tau[2]) != 3) {
            fprintf(stderr, "%s: no torques for step %d\n", tau_csv, k);
            return 4;
        }
        CHECK(finger.fmi2SetReal(finger.c, tau_vr, 3, tau))
        CHECK(finger.fmi2GetReal(finger.c, out_vr, n_out, out))
        fprintf(f, "%.17g,%.17g,%.17g,%.17g", t, tau[0], tau[1], tau[2]);
        for (int i = 0; i < n_out; i++) fprintf(f, ",%.17g", out[i]);
        fputc('\n', f);
        if (k < steps) {
            if (tp_dir) CHECK(tp.fmi2DoStep(tp.c, t, h, fmi2True))
            CHECK(finger.fmi2DoStep(finger.c, t, h, fmi2True))
        }
    }
    fclose(f);
    if (torques) fclose(torques);
    if ((rc = close_fmu(&finger))) return rc;
    if (tp_dir && (rc = close_fmu(&tp))) return rc;
    free(out_vr);
    free(out);
    return 0;
}
