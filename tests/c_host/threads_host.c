/* A multi-threaded FMI 2.0 host in C: TorqueProfile.fmu -> Finger.fmu, several cases at once, each on its own
 * instances (built and run by tests/bindings/test_threads.py and benchmarks/bench_threads.py).
 *
 *   threads_host <threads> <steps> <h> <derivatives> <Finger dir> <Finger GUID> <TorqueProfile dir> <TorqueProfile GUID>
 *                <vr tau[1..3]> <vr tau_A[1..3]> <n> <vr of n Finger parameters> <m> <vr of m Finger outputs>
 *                <one value per case...>
 *
 * Case i sets its value on the n Finger parameters and co-simulates as finger_fmu.cosim does (the torques, and
 * with <derivatives> 1 their first derivatives, passed at every communication point, then both FMUs step), on
 * thread i mod <threads>: one thread runs the cases one after the other.  Prints per case, in case order, the m
 * outputs at the end (%a, exact), then "wall <s>" of all cases.  The pythonfmu build needs the environment of
 * `finger-fmu host-env` (libpython preloaded).
 */
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "host.h"

typedef struct {
    fmi2InstantiateTYPE *instantiate;
    fmi2SetupExperimentTYPE *setup;
    fmi2EnterInitializationModeTYPE *enter;
    fmi2ExitInitializationModeTYPE *exit;
    fmi2SetRealTYPE *set;
    fmi2GetRealTYPE *get;
    fmi2GetRealOutputDerivativesTYPE *get_der;
    fmi2SetRealInputDerivativesTYPE *set_der;
    fmi2DoStepTYPE *step;
    fmi2TerminateTYPE *terminate;
    fmi2FreeInstanceTYPE *free_instance;
    const char *guid;
    char uri[4200];
} Fmu;

static struct {
    Fmu finger, torque;
    int threads, steps, derivatives, n_par, n_out, n_cases;
    double h;
    fmi2ValueReference tau[3], tau_A[3], *par, *out;
    double *values, *results; /* one value per case; n_out results per case */
    int *failed;
} H;

#define SYM(f, field, name)                                                                                            \
    if (!((f)->field = (void *)dlsym(lib, name))) {                                                                    \
        fprintf(stderr, "missing %s\n", name);                                                                         \
        return 0;                                                                                                      \
    }

/* the FMU unzipped in dir loaded into f; 0 on failure */
static int load(Fmu *f, const char *dir, const char *id, const char *guid)
{
    void *lib = host_open(dir, id);
    if (!lib) return 0;
    SYM(f, instantiate, "fmi2Instantiate")
    SYM(f, setup, "fmi2SetupExperiment")
    SYM(f, enter, "fmi2EnterInitializationMode")
    SYM(f, exit, "fmi2ExitInitializationMode")
    SYM(f, set, "fmi2SetReal")
    SYM(f, get, "fmi2GetReal")
    SYM(f, get_der, "fmi2GetRealOutputDerivatives")
    SYM(f, set_der, "fmi2SetRealInputDerivatives")
    SYM(f, step, "fmi2DoStep")
    SYM(f, terminate, "fmi2Terminate")
    SYM(f, free_instance, "fmi2FreeInstance")
    f->guid = guid;
    snprintf(f->uri, sizeof f->uri, "file://%s/resources", dir);
    return 1;
}

#define CHECK(call)                                                                                                    \
    if ((call) > fmi2Warning) {                                                                                        \
        fprintf(stderr, "case %d: %s failed\n", k, #call);                                                             \
        ok = 0;                                                                                                        \
        goto done;                                                                                                     \
    }

/* case k on its own two instances; its outputs into H.results; 1 if every call succeeded */
static int run_case(int k)
{
    static const fmi2CallbackFunctions cb = {host_logger, calloc, free, NULL, NULL};
    char name[32];
    int ok = 1;
    snprintf(name, sizeof name, "case%d", k);
    fmi2Component f = H.finger.instantiate(name, fmi2CoSimulation, H.finger.guid, H.finger.uri, &cb, 0, 0);
    fmi2Component t = H.torque.instantiate(name, fmi2CoSimulation, H.torque.guid, H.torque.uri, &cb, 0, 0);
    double par[64], tau[3];
    const fmi2Integer order[3] = {1, 1, 1};
    if (!f || !t || H.n_par > 64) {
        ok = 0;
        goto done;
    }
    for (int i = 0; i < H.n_par; i++) par[i] = H.values[k];
    CHECK(H.finger.setup(f, fmi2False, 0.0, 0.0, fmi2False, 0.0))
    CHECK(H.torque.setup(t, fmi2False, 0.0, 0.0, fmi2False, 0.0))
    CHECK(H.finger.enter(f))
    CHECK(H.torque.enter(t))
    CHECK(H.finger.set(f, H.par, H.n_par, par))
    CHECK(H.finger.exit(f))
    CHECK(H.torque.exit(t))
    for (int s = 0;; s++) {
        const double time = s * H.h;
        CHECK(H.torque.get(t, H.tau, 3, tau))
        CHECK(H.finger.set(f, H.tau_A, 3, tau))
        if (H.derivatives) {
            CHECK(H.torque.get_der(t, H.tau, 3, order, tau))
            CHECK(H.finger.set_der(f, H.tau_A, 3, order, tau))
        }
        if (s == H.steps) break;
        CHECK(H.torque.step(t, time, H.h, fmi2True))
        CHECK(H.finger.step(f, time, H.h, fmi2True))
    }
    CHECK(H.finger.get(f, H.out, H.n_out, H.results + (size_t)k * H.n_out))
    CHECK(H.finger.terminate(f))
    CHECK(H.torque.terminate(t))
done:
    if (f) H.finger.free_instance(f);
    if (t) H.torque.free_instance(t);
    return ok;
}

static void *worker(void *arg)
{
    for (int k = (int)(size_t)arg; k < H.n_cases; k += H.threads) H.failed[k] = !run_case(k);
    return NULL;
}

/* n value references from argv[*at...]; *at moves past them */
static fmi2ValueReference *refs(char **argv, int *at, int n)
{
    fmi2ValueReference *vr = calloc(n ? n : 1, sizeof *vr);
    for (int i = 0; i < n; i++) vr[i] = (fmi2ValueReference)strtoul(argv[(*at)++], NULL, 10);
    return vr;
}

int main(int argc, char **argv)
{
    if (argc < 17) {
        fprintf(
            stderr,
            "usage: %s threads steps h derivatives fdir fguid tdir tguid vr_tau*3 vr_tau_A*3 n vr*n m vr*m value...\n",
            argv[0]);
        return 1;
    }
    H.threads = atoi(argv[1]);
    H.steps = atoi(argv[2]);
    H.h = atof(argv[3]);
    H.derivatives = atoi(argv[4]);
    if (!load(&H.finger, argv[5], "Finger", argv[6]) || !load(&H.torque, argv[7], "TorqueProfile", argv[8])) return 2;
    int at = 9;
    for (int i = 0; i < 3; i++) H.tau[i] = (fmi2ValueReference)strtoul(argv[at++], NULL, 10);
    for (int i = 0; i < 3; i++) H.tau_A[i] = (fmi2ValueReference)strtoul(argv[at++], NULL, 10);
    H.n_par = atoi(argv[at++]);
    H.par = refs(argv, &at, H.n_par);
    H.n_out = atoi(argv[at++]);
    H.out = refs(argv, &at, H.n_out);
    H.n_cases = argc - at;
    if (H.threads < 1 || H.n_cases < 1 || H.n_out < 1) return 1;
    H.values = calloc(H.n_cases, sizeof *H.values);
    H.results = calloc((size_t)H.n_cases * H.n_out, sizeof *H.results);
    H.failed = calloc(H.n_cases, sizeof *H.failed);
    for (int k = 0; k < H.n_cases; k++) H.values[k] = atof(argv[at + k]);

    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    pthread_t *tid = calloc(H.threads, sizeof *tid);
    for (int j = 0; j < H.threads; j++) pthread_create(&tid[j], NULL, worker, (void *)(size_t)j);
    for (int j = 0; j < H.threads; j++) pthread_join(tid[j], NULL);
    clock_gettime(CLOCK_MONOTONIC, &t1);

    int failed = 0;
    for (int k = 0; k < H.n_cases; k++) {
        failed |= H.failed[k];
        printf("%d", k);
        for (int i = 0; i < H.n_out; i++) printf(" %a", H.results[(size_t)k * H.n_out + i]);
        putchar('\n');
    }
    printf("wall %.6f\n", (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec));
    free(tid);
    free(H.par);
    free(H.out);
    free(H.values);
    free(H.results);
    free(H.failed);
    return failed ? 3 : 0;
}
