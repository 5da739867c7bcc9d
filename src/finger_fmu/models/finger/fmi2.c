/* Finger.fmu: the compiled finger pair of core/ behind the FMI layer, with the variables, semantics and
 * messages of finger_fmu.slave.Finger (the pythonfmu binding):
 *   parameters (value references 0 .. FV_N_PAR-1, finger_vars.h): fixed, checked at
 *     fmi2ExitInitializationMode with the rules and words of params.FingerParams.problems();
 *   I_A, I_P: the cuboid inertias of Table 1 from the current parameters (kg m^2, body axes);
 *   tau_A[1..3] (N m about the active joints), F_tip[1..3] (N, inertial frame), r_O[1..3] (m), v_O[1..3]
 *     (m/s), the object's centre and velocity: inputs (start values finger.INPUTS); a non-finite one
 *     is kept and refuses the next fmi2DoStep; with fmi2SetRealInputDerivatives (order 1) the inputs are
 *     u + du (tau - t) over the next step, and u + du h after it;
 *   outputs: fp_outputs, recomputed when an input or (before initialization) a parameter changed.
 * FMU state: the core's serialized state (models/finger/c/fp_state.h), shared with the pythonfmu binding.
 */
#include "text.h" /* first: it selects mingw's C99 stdio */

#define EXPORT           /* the core's functions stay inside: the binary exports the fmi2 functions only */
#include "finger_core.c"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "finger_vars.h"
#include "fmi2_layer.h"

/* the generated table and the core agree on the layout (a negative array size stops the build) */
typedef char fn_layout_matches_the_core[FV_N_OUTPUT == N_OUT && FV_N_INPUT == NU ? 1 : -1];

typedef struct {
    double par[FV_N_PAR];    /* parameter values by value reference, Booleans 0 or 1 */
    int par_dirty;           /* par changed since p and the initial state were made (before initialization) */
    fp_params p;             /* from the last valid par */
    double start_time, time; /* s */
    double x[NX], quad[NQUAD], u[NU];
    double du[NU];           /* d u/dt over the next doStep (unit of u per s), if have_du */
    int have_du;
    int n_bad, bad[NU];      /* the non-finite inputs, in the order they became so */
    double out[N_OUT];
    int out_stale;           /* out is not fp_outputs of the current x, quad, u */
    double largest;          /* longest communication step, fp_max_steps() h_max (s) */
    double host_tolerance;   /* the tolerance of fmi2SetupExperiment, 0 if none */
    fp_work w;
} fn_model;

/* the generated at names every parameter the core reads (a name it lacks does not compile) */
typedef char fn_at_complete[FV_N_AT == FP_N_AT ? 1 : -1];

/* the generated checks are text.h's (tx_problem), in the same order */
typedef char fn_checks_agree[(int)FV_POSITIVE == (int)TX_CHECK_POSITIVE && (int)FV_NONNEGATIVE ==
                             (int)TX_CHECK_NONNEGATIVE && (int)FV_FINITE == (int)TX_CHECK_FINITE &&
                             (int)FV_INTEGER == (int)TX_CHECK_INTEGER && (int)FV_BOOLEAN == (int)TX_CHECK_BOOLEAN
                             ? 1 : -1];

/* The problem with parameter vr = v, in the words of FingerParams.problems(): 1 and msg, or 0. */
static int fn_problem(unsigned vr, double v, char *msg, size_t size)
{
    const fv_parameter *s = &FV_PARAMETERS[vr];
    return tx_problem(FV_VARIABLES[vr].name, v, s->check, s->low, s->high, s->unit, s->description, "the integrator",
                      msg, size);
}

static int fn_problem_of(int vr, double v, char *msg, size_t size) { return fn_problem((unsigned)vr, v, msg, size); }

/* Number of refused parameters; each logged as "invalid parameter: ..." if fi is given, and the first
 * ones written into text, joined by "; ", if it is given. */
static int fn_problems(const fl_instance *fi, const double *par, char *text, size_t size)
{
    return tx_problems(FV_N_PAR, par, fn_problem_of, fi ? fl_model_log : NULL, (void *)fi, fmi2Error, text, size);
}

/* params.FingerParams.warnings(): strings of a joint pair with different pulley ratios. */
static int fn_warnings(const fl_instance *fi, const double *par)
{
    int n = 0;
    for (int i = 0; i < NPAIR; i++) {
        const double r1 = par[FV_r_pulley_P + 2 * i] / par[FV_r_pulley_A + 2 * i];
        const double r2 = par[FV_r_pulley_P + 2 * i + 1] / par[FV_r_pulley_A + 2 * i + 1];
        if (fabs(r1 - r2) > 1e-12 * fabs(r1)) {
            char a[TX_NUM], b[TX_NUM];
            fl_log(fi, fmi2Warning, "joint pair %d: string 1 has r_P/r_A = %s but string 2 has %s; the strings cannot "
                   "both stay at rest length and will strain (eq. 3)", i + 1, tx_fmt_g(r1, 6, a), tx_fmt_g(r2, 6, b));
            n++;
        }
    }
    return n;
}

/* The model at the start time in the initial configuration of (valid) par, at rest; inputs kept. */
static void fn_restart(fn_model *m)
{
    fp_params_from(m->par, FV_AT, &m->p);
    fp_initial_state(&m->p, m->x);
    memset(m->quad, 0, sizeof m->quad);
    fp_reset_work(&m->w);
    m->time = m->start_time;
    m->par_dirty = 0;
    m->out_stale = 1;
}

static void fn_update_outputs(fn_model *m)
{
    fp_outputs(&m->p, &m->w, m->x, m->quad, m->u, m->out);
    m->out_stale = 0;
}

/* Track input k as finite or not, keeping the order in which inputs became non-finite. */
static void fn_track_input(fn_model *m, int k)
{
    int at = 0;
    while (at < m->n_bad && m->bad[at] != k) at++;
    if (!isfinite(m->u[k])) {
        if (at == m->n_bad) m->bad[m->n_bad++] = k;
    } else if (at < m->n_bad) {
        memmove(m->bad + at, m->bad + at + 1, sizeof(int) * (size_t)(m->n_bad - at - 1));
        m->n_bad--;
    }
}

static void *fn_create(fl_instance *fi)
{
    fn_model *m = calloc(1, sizeof *m);
    if (!m) {
        fl_log(fi, fmi2Error, "Finger: out of memory");
        return NULL;
    }
    for (unsigned vr = 0; vr < FV_N_PAR; vr++) m->par[vr] = FV_PARAMETERS[vr].start;
    memcpy(m->u, FV_INPUT_START, sizeof m->u);
    fn_restart(m);
    fn_update_outputs(m);
    return m;
}

static void fn_destroy(void *m) { free(m); }

static fmi2Status fn_setup(fl_instance *fi, void *model, int tolerance_defined, double tolerance, double start_time)
{
    fn_model *m = model;
    char a[TX_NUM], b[TX_NUM];
    if (!(fabs(start_time) <= fp_time_limit())) {
        fl_log(fi, fmi2Error, "fmi2SetupExperiment refused: start time %s s is not a finite number within +-%s s",
               tx_repr(start_time, a), tx_fmt_g(fp_time_limit(), 6, b));
        return fmi2Error;
    }
    m->host_tolerance = 0.0;
    if (tolerance_defined) {
        if (isfinite(tolerance) && tolerance > 0.0) { /* it can tighten rtol at initialization, never loosen it */
            m->host_tolerance = tolerance;
        } else {
            fl_log(fi, fmi2Warning, "the tolerance %s of fmi2SetupExperiment is not a number > 0; rtol stays %s",
                   tx_repr(tolerance, a), tx_repr(m->par[FV_rtol], b));
        }
    }
    m->start_time = m->time = start_time;
    return fmi2OK;
}

static fmi2Status fn_exit_init(fl_instance *fi, void *model)
{
    fn_model *m = model;
    if (fn_problems(fi, m->par, NULL, 0)) {
        fl_log(fi, fmi2Error, "Finger refuses to initialise: correct the parameters above after fmi2Reset (or in a "
               "new instance)");
        return fmi2Error;
    }
    const int warned = fn_warnings(fi, m->par);
    /* the integrator runs at the tighter of the parameter rtol and the host's tolerance (within rtol's range) */
    const double tight = fmax(m->host_tolerance, FV_PARAMETERS[FV_rtol].low);
    if (m->host_tolerance > 0.0 && tight < m->par[FV_rtol]) {
        char a[TX_NUM], b[TX_NUM];
        fl_log(fi, fmi2OK, "rtol = %s: the tolerance of fmi2SetupExperiment, tighter than the parameter's %s",
               tx_repr(tight, a), tx_repr(m->par[FV_rtol], b));
        m->par[FV_rtol] = tight;
    }
    fn_restart(m);
    fn_update_outputs(m);
    m->largest = fp_max_steps() * m->p.h_max;
    return warned ? fmi2Warning : fmi2OK;
}

static fmi2Status fn_do_step(fl_instance *fi, void *model, double t, double h)
{
    fn_model *m = model;
    char a[TX_NUM], b[TX_NUM], c[TX_NUM];
    if (h > m->largest) {
        fl_log(fi, fmi2Error, "doStep refused: communication step size %s s is larger than one call can take (%d "
               "internal steps of at most h_max = %s s = %s s); split it into smaller steps", tx_repr(h, a),
               fp_max_steps(), tx_repr(m->p.h_max, b), tx_repr(m->largest, c));
        return fmi2Discard;
    }
    if (m->n_bad) {
        char list[NU * (16 + TX_NUM)] = "";
        for (int i = 0; i < m->n_bad; i++) {
            const int k = m->bad[i];
            snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s = %s", i ? ", " : "",
                     FV_VARIABLES[FV_VR_INPUT + k].name, tx_repr(m->u[k], a));
        }
        fl_log(fi, fmi2Error, "doStep refused: non-finite input %s; set finite values and step again", list);
        return fmi2Discard;
    }
    const int status = fp_advance(&m->p, &m->w, m->x, m->quad, m->time, h, m->u, m->have_du ? m->du : NULL, m->out);
    if (status != 0) {
        fl_log(fi, fmi2Error, "doStep refused at t = %s over %s s: %s; the state is kept. Reduce the inputs or the "
               "communication step, or loosen rtol/atol", tx_repr(t, a), tx_repr(h, b), FV_STEP_ERRORS[-status - 1]);
        return fmi2Discard;
    }
    m->time += h;
    if (m->have_du) { /* the inputs at the new communication point, as fp_advance used them for out */
        for (int k = 0; k < NU; k++) m->u[k] = m->u[k] + m->du[k] * h;
        memset(m->du, 0, sizeof m->du);
        m->have_du = 0;
    }
    m->out_stale = 0;
    return fmi2OK;
}

static double fn_time(const void *model) { return ((const fn_model *)model)->time; }

static void fn_prepare_get(void *model, int flags)
{
    fn_model *m = model;
    if (!flags && m->par_dirty && !fn_problems(NULL, m->par, NULL, 0)) fn_restart(m);
    if (m->out_stale) fn_update_outputs(m);
}

static double fn_get_real(const void *model, unsigned vr)
{
    const fn_model *m = model;
    if (vr < FV_N_PAR) return m->par[vr];
    if (vr < FV_VR_INPUT) { /* I_A[i,k] then I_P[i,k]: Table 1's cuboids of the current parameters */
        const unsigned k = vr - FV_VR_CALCULATED;
        fp_params p;
        fp_params_from(m->par, FV_AT, &p);
        return p.inertia[k / 3][k % 3];
    }
    if (vr < FV_VR_OUTPUT) return m->u[vr - FV_VR_INPUT];
    return m->out[vr - FV_VR_OUTPUT];
}

static fmi2Status fixed_parameter(fl_instance *fi, unsigned vr, const char *value)
{
    fl_log(fi, fmi2Warning, "%s is a fixed parameter: it can only be set before initialization; the value %s is "
           "ignored", FV_VARIABLES[vr].name, value);
    return fmi2Warning;
}

static fmi2Status fn_set_real(fl_instance *fi, void *model, unsigned vr, double v, int flags)
{
    fn_model *m = model;
    if (vr < FV_N_PAR) {
        char a[TX_NUM];
        if (flags) return fixed_parameter(fi, vr, tx_repr(v, a));
        m->par[vr] = v;
        m->par_dirty = 1;
    } else {
        m->u[vr - FV_VR_INPUT] = v;
        fn_track_input(m, (int)(vr - FV_VR_INPUT));
    }
    m->out_stale = 1;
    return fmi2OK;
}

static int fn_get_boolean(const void *model, unsigned vr) { return ((const fn_model *)model)->par[vr] != 0.0; }

static fmi2Status fn_set_boolean(fl_instance *fi, void *model, unsigned vr, int v, int flags)
{
    fn_model *m = model;
    if (flags) return fixed_parameter(fi, vr, v ? "True" : "False");
    m->par[vr] = v ? 1.0 : 0.0;
    m->par_dirty = m->out_stale = 1;
    return fmi2OK;
}

static void fn_set_input_derivative(void *model, unsigned vr, double v)
{
    fn_model *m = model;
    m->du[vr - FV_VR_INPUT] = v;
    m->have_du = 1;
}

static long fn_state_size(const void *model)
{
    (void)model;
    return fp_state_size(FV_N_PAR);
}

static long fn_state_write(const void *model, int flags, unsigned char *buf, long cap)
{
    const fn_model *m = model;
    return fp_state_write(&m->w, m->time, m->x, m->quad, m->u, m->par, FV_N_PAR, flags, m->start_time, buf, cap);
}

/* Restore: decode into temporaries, check the parameters as fmi2SetBoolean and fmi2ExitInitializationMode
 * do, rebuild the integrator's matrices under them, and only then replace the model's state.  A state
 * from before initialization carries the settable values (parameters, inputs, start time); its model
 * is made from them as after fmi2SetReal. */
static int fn_state_read(fl_instance *fi, void *model, const unsigned char *buf, long len, int commit)
{
    fn_model *m = model, *t = malloc(sizeof *t);
    char why[300], problems_text[2048];
    int flags = -1;
    if (!t) {
        fl_log(fi, fmi2Error, "fmi2SetFMUstate/fmi2DeSerializeFMUstate refused: out of memory");
        return -1;
    }
    if (fp_state_read(buf, len, FV_N_PAR, t->par, &flags, &t->start_time, &t->time, t->x, t->quad, t->u, &t->w, why,
                      (int)sizeof why) != 0) {
        fl_log(fi, fmi2Error, "fmi2SetFMUstate/fmi2DeSerializeFMUstate refused: %s; the instance keeps its state", why);
        flags = -1;
    }
    for (unsigned vr = 0; flags >= 0 && vr < FV_N_PAR; vr++)
        if (FV_PARAMETERS[vr].check == FV_BOOLEAN && t->par[vr] != 0.0 && t->par[vr] != 1.0) {
            char a[TX_NUM];
            fl_log(fi, fmi2Error, "fmi2SetFMUstate/fmi2DeSerializeFMUstate refused: its %s = %s is not a Boolean "
                   "(0 or 1); the instance keeps its state", FV_VARIABLES[vr].name, tx_repr(t->par[vr], a));
            flags = -1;
        }
    const int problems = flags >= 0 ? fn_problems(NULL, t->par, problems_text, sizeof problems_text) : 0;
    if (flags == FL_FLAG_INITIALIZED && problems) {
        fl_log(fi, fmi2Error, "fmi2SetFMUstate/fmi2DeSerializeFMUstate refused: the Finger state holds invalid "
               "parameters: %s; the instance keeps its state", problems_text);
        flags = -1;
    } else if (flags == (FL_FLAG_INITIALIZED | FL_FLAG_REFUSED) || (flags == FL_FLAG_REFUSED && !problems)) {
        fl_log(fi, fmi2Error, "fmi2SetFMUstate/fmi2DeSerializeFMUstate refused: the Finger state's parameters (%d "
               "refused) contradict its flags (%d); the instance keeps its state", problems, flags);
        flags = -1;
    } else if (flags == FL_FLAG_INITIALIZED) {
        fp_params_from(t->par, FV_AT, &t->p);
        if (fp_work_rebuild(&t->p, &t->w, why, (int)sizeof why) != 0) {
            fl_log(fi, fmi2Error, "fmi2SetFMUstate/fmi2DeSerializeFMUstate refused: %s; the instance keeps its state",
                   why);
            flags = -1;
        }
    } else if (flags >= 0 && t->w.have_jac) {
        fl_log(fi, fmi2Error, "fmi2SetFMUstate/fmi2DeSerializeFMUstate refused: a Finger state from before "
               "initialization has integrator history; the instance keeps its state");
        flags = -1;
    }
    if (flags >= 0 && commit) {
        memcpy(m->par, t->par, sizeof m->par);
        memcpy(m->u, t->u, sizeof m->u);
        memcpy(m->x, t->x, sizeof m->x);
        memcpy(m->quad, t->quad, sizeof m->quad);
        m->start_time = t->start_time, m->time = t->time;
        if (flags == FL_FLAG_INITIALIZED) {
            m->p = t->p;
            m->w = t->w;
            m->par_dirty = 0;
            m->largest = fp_max_steps() * m->p.h_max;
            fn_update_outputs(m);
        } else { /* made again from par when they are valid, at the next read or initialization */
            fp_reset_work(&m->w);
            m->par_dirty = m->out_stale = 1;
        }
        memset(m->du, 0, sizeof m->du);
        m->have_du = 0;
        m->n_bad = 0;
        for (int k = 0; k < NU; k++) fn_track_input(m, k);
    }
    free(t);
    return flags;
}

const fl_model FL_MODEL = {
    .name = "Finger",
    .guid = FV_GUID,
    .n_vars = FV_N_VARS,
    .vars = FV_VARIABLES,
    .input_derivative_order = 1,
    .output_derivative_order = 0,
    .create = fn_create,
    .destroy = fn_destroy,
    .setup = fn_setup,
    .exit_init = fn_exit_init,
    .do_step = fn_do_step,
    .time = fn_time,
    .prepare_get = fn_prepare_get,
    .get_real = fn_get_real,
    .set_real = fn_set_real,
    .get_boolean = fn_get_boolean,
    .set_boolean = fn_set_boolean,
    .set_input_derivative = fn_set_input_derivative,
    .state_size = fn_state_size,
    .state_write = fn_state_write,
    .state_read = fn_state_read,
};
