/* Finger.fmu, native: the C model of c/finger_model.h (the same code the pythonfmu FMU calls) behind the FMI
 * layer.  This file only maps the layer's calls, value references and flags to the model's, and the model's
 * messages to the host's logger; the variables are the table c/finger_table.h, the GUID is this build's
 * (finger_vars.h).
 */
#include "text.h" /* first: it selects mingw's C99 stdio */

#include "finger_model.h"
#include "finger_table.h"

#include "finger_vars.h"
#include "fmi2_layer.h"

/* the layer's FL_FLAG_* are the model's FG_*, its statuses are fmi2's (fl_status) */
typedef char
    fn_flags_agree[(int)FL_FLAG_INITIALIZED == (int)FG_INITIALIZED && (int)FL_FLAG_REFUSED == (int)FG_REFUSED ? 1 : -1];
typedef char fn_statuses_agree[(int)FG_OK == (int)fmi2OK && (int)FG_WARNING == (int)fmi2Warning &&
                                       (int)FG_DISCARD == (int)fmi2Discard && (int)FG_ERROR == (int)fmi2Error
                                   ? 1
                                   : -1];

#define FN_VARIABLE(name, type, causality) {name, FL_##type, FL_##causality},
static const fl_variable VARIABLES[FT_N_VARS] = {FT_VARIABLES(FN_VARIABLE)};
#undef FN_VARIABLE

static void *fn_create(fl_instance *fi)
{
    fg_model *m = fg_new(fl_instance_name(fi), fl_model_log, fi);
    if (!m) fl_log(fi, fmi2Error, "Finger: out of memory");
    return m;
}

static void fn_destroy(void *m) { fg_free(m); }

static fmi2Status fn_setup(fl_instance *fi, void *m, int tolerance_defined, double tolerance, double start_time)
{
    (void)fi;
    return fl_status(fg_setup(m, start_time, tolerance_defined, tolerance, 1)); /* the host is told */
}

static fmi2Status fn_exit_init(fl_instance *fi, void *m)
{
    (void)fi;
    return fl_status(fg_exit_init(m));
}

static fmi2Status fn_do_step(fl_instance *fi, void *m, double t, double h)
{
    (void)fi;
    return fl_status(fg_do_step(m, t, h));
}

static double fn_time(const void *m) { return fg_time(m); }

static void fn_prepare_get(void *m, int flags) { fg_prepare(m, flags); }

static double fn_get_real(const void *m, unsigned vr) { return fg_get_real(m, vr); }

static fmi2Status fn_set_real(fl_instance *fi, void *m, unsigned vr, double v, int flags)
{
    (void)fi;
    return fl_status(fg_set_real(m, vr, v, flags));
}

static int fn_get_boolean(const void *m, unsigned vr) { return fg_get_boolean(m, vr); }

static fmi2Status fn_set_boolean(fl_instance *fi, void *m, unsigned vr, int v, int flags)
{
    (void)fi;
    return fl_status(fg_set_boolean(m, vr, v, flags));
}

static void fn_set_input_derivative(void *m, unsigned vr, double v) { fg_set_input_derivative(m, vr, v); }

static long fn_state_size(const void *m) { return fg_state_size(m); }

static long fn_state_write(const void *m, int flags, unsigned char *buf, long cap)
{
    return fg_state_write(m, flags, buf, cap);
}

static int fn_state_read(fl_instance *fi, void *m, const unsigned char *buf, long len, int commit)
{
    (void)fi; /* the model logs through the logger it was made with */
    return fg_state_read(m, buf, len, commit);
}

const fl_model FL_MODEL = {
    .name = "Finger",
    .guid = FV_GUID,
    .n_vars = FT_N_VARS,
    .vars = VARIABLES,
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
