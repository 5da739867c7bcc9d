/* A deliberately faulty FMI 2.0 co-simulation library: the control of tests/bindings/test_valgrind.py, which must
 * see valgrind report what this does wrong in cycle_host.  Each instance leaks its name buffer
 * (definitely lost) and fmi2GetReal reads one double past the end of its array (invalid read).
 * Everything else is the least an FMU needs for cycle_host's calls: one Real output, a state of one double.
 */
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"

static char *volatile last_name; /* each instance overwrites it: the previous name is definitely lost */

typedef struct {
    double time;
    double *out; /* one output */
} Instance;

fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String resources,
                              const fmi2CallbackFunctions *functions, fmi2Boolean visible, fmi2Boolean logging)
{
    (void)type;
    (void)guid;
    (void)resources;
    (void)functions;
    (void)visible;
    (void)logging;
    Instance *i = calloc(1, sizeof *i);
    i->out = calloc(1, sizeof *i->out);
    char *copy = malloc(strlen(name) + 1); /* never freed */
    strcpy(copy, name);
    last_name = copy;
    return i;
}

void fmi2FreeInstance(fmi2Component c)
{
    Instance *i = c;
    free(i->out);
    free(i);
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean td, fmi2Real tol, fmi2Real start, fmi2Boolean sd,
                               fmi2Real stop)
{
    (void)td;
    (void)tol;
    (void)sd;
    (void)stop;
    ((Instance *)c)->time = start;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c)
{
    (void)c;
    return fmi2OK;
}
fmi2Status fmi2ExitInitializationMode(fmi2Component c)
{
    (void)c;
    return fmi2OK;
}
fmi2Status fmi2Terminate(fmi2Component c)
{
    (void)c;
    return fmi2OK;
}
fmi2Status fmi2Reset(fmi2Component c)
{
    ((Instance *)c)->time = 0.0;
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real v[])
{
    (void)c;
    (void)vr;
    (void)n;
    (void)v;
    return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real v[])
{
    Instance *i = c;
    for (size_t k = 0; k < n; k++) v[k] = i->out[vr[k] + 1] * 0.0 + i->time; /* out[1]: one past the end */
    return fmi2OK;
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean no_prior)
{
    (void)no_prior;
    ((Instance *)c)->time = t + h;
    return fmi2OK;
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *state)
{
    if (!*state) *state = malloc(sizeof(double));
    *(double *)*state = ((Instance *)c)->time;
    return fmi2OK;
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state)
{
    ((Instance *)c)->time = *(double *)state;
    return fmi2OK;
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *state)
{
    (void)c;
    free(*state);
    *state = NULL;
    return fmi2OK;
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate state, size_t *size)
{
    (void)c;
    (void)state;
    *size = sizeof(double);
    return fmi2OK;
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate state, fmi2Byte bytes[], size_t size)
{
    (void)c;
    memcpy(bytes, state, size);
    return fmi2OK;
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte bytes[], size_t size, fmi2FMUstate *state)
{
    (void)c;
    if (size != sizeof(double)) return fmi2Error;
    if (!*state) *state = malloc(sizeof(double));
    memcpy(*state, bytes, size);
    return fmi2OK;
}
