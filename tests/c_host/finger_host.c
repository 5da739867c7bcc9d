/* A minimal FMI 2.0 co-simulation host in C for Finger.fmu (built and run by tests/bindings/test_c_host.py).
 *
 *   finger_host <unzipped FMU dir> <GUID> <out.csv> <steps> <h> <vr tau_A[1..3]> <vr of each output to record...>
 *
 * Runs the paper scenario: tau_A = (0.001, 0.00025, 0.00005) sin(pi t), computed here, held over
 * each step; writes time and the recorded outputs at every communication point.  The process must
 * provide the Python C API to the pythonfmu library (see `finger-fmu host-env`): either preloaded
 * (LD_PRELOAD) or, if the environment names it in FINGER_FMU_LIBPYTHON, loaded here globally.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "host.h"

#define LOAD(name)                                                                                                     \
    name##TYPE *name = (name##TYPE *)dlsym(lib, #name);                                                                \
    if (!name) {                                                                                                       \
        fprintf(stderr, "missing %s\n", #name);                                                                        \
        return 2;                                                                                                      \
    }
#define CHECK(call)                                                                                                    \
    if ((call) > fmi2Warning) {                                                                                        \
        fprintf(stderr, "%s failed\n", #call);                                                                         \
        return 3;                                                                                                      \
    }

int main(int argc, char **argv)
{
    if (argc < 10) {
        fprintf(stderr, "usage: %s dir guid out.csv steps h vr_tau1 vr_tau2 vr_tau3 vr_out...\n", argv[0]);
        return 1;
    }
    const char *dir = argv[1], *guid = argv[2], *csv = argv[3];
    const int steps = atoi(argv[4]);
    const double h = atof(argv[5]);
    fmi2ValueReference tau_vr[3] = {atoi(argv[6]), atoi(argv[7]), atoi(argv[8])};
    const int n_out = argc - 9;
    fmi2ValueReference *out_vr = calloc(n_out, sizeof *out_vr);
    fmi2Real *out = calloc(n_out, sizeof *out);
    for (int i = 0; i < n_out; i++) out_vr[i] = atoi(argv[9 + i]);

    const char *libpython = getenv("FINGER_FMU_LIBPYTHON");
    if (libpython && !dlopen(libpython, RTLD_NOW | RTLD_GLOBAL)) {
        fprintf(stderr, "dlopen %s: %s\n", libpython, dlerror());
        return 2;
    }
    char uri[4200];
    void *lib = host_open(dir, "Finger");
    if (!lib) return 2;
    /* clang-format off */
    LOAD(fmi2Instantiate) LOAD(fmi2SetupExperiment) LOAD(fmi2EnterInitializationMode)
    LOAD(fmi2ExitInitializationMode) LOAD(fmi2SetReal) LOAD(fmi2GetReal) LOAD(fmi2DoStep)
    LOAD(fmi2Terminate) LOAD(fmi2FreeInstance); /* (each LOAD is a whole statement) */
    /* clang-format on */

    fmi2CallbackFunctions cb = {host_logger, calloc, free, NULL, NULL};
    snprintf(uri, sizeof uri, "file://%s/resources", dir);
    fmi2Component c = fmi2Instantiate("finger", fmi2CoSimulation, guid, uri, &cb, fmi2False, fmi2False);
    if (!c) {
        fprintf(stderr, "fmi2Instantiate failed\n");
        return 3;
    }
    CHECK(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0))
    CHECK(fmi2EnterInitializationMode(c))
    CHECK(fmi2ExitInitializationMode(c))

    FILE *f = fopen(csv, "w");
    const double amp[3] = {0.001, 0.00025, 0.00005}, pi = 3.14159265358979323846;
    for (int k = 0; k <= steps; k++) {
        const double t = k * h;
        fmi2Real tau[3];
        for (int i = 0; i < 3; i++) tau[i] = amp[i] * sin(pi * t);
        CHECK(fmi2SetReal(c, tau_vr, 3, tau))
        CHECK(fmi2GetReal(c, out_vr, n_out, out))
        fprintf(f, "%.17g", t);
        for (int i = 0; i < n_out; i++) fprintf(f, ",%.17g", out[i]);
        fputc('\n', f);
        if (k < steps) CHECK(fmi2DoStep(c, t, h, fmi2True))
    }
    fclose(f);
    CHECK(fmi2Terminate(c))
    fmi2FreeInstance(c);
    dlclose(lib);
    free(out_vr);
    free(out);
    return 0;
}
