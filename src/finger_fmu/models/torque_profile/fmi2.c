/* TorqueProfile.fmu, native: the C model of models/torque_profile/c/tq_model.h (the same code the pythonfmu FMU calls)
 * behind the FMI layer.  This file only maps value references to the model's parameters and outputs,
 * the layer's flags to the model's, and the model's messages to the host's logger:
 *   kind[i] (Integer), amplitude[i] .. duration[i] (Real), table[i] (String): fixed parameters;
 *   tau[i] (output, N m); fmi2GetRealOutputDerivatives: d tau/dt (N m/s, right-hand at kinks).
 * The FMU state is the model's bytes (tq_state_write/tq_state_read), the same in both builds.
 */
#include "text.h" /* first: it selects mingw's C99 stdio */

#include <string.h>

#include "fmi2_layer.h"
#include "torque_profile_vars.h"
#include "tq_model.h"

#define NC TQ_NC

/* the model's statuses are fmi2's (fl_status) */
typedef char statuses_agree[(int)MODEL_OK == (int)fmi2OK && (int)MODEL_WARNING == (int)fmi2Warning &&
                            (int)MODEL_DISCARD == (int)fmi2Discard && (int)MODEL_ERROR == (int)fmi2Error ? 1 : -1];

/* the layer's FL_FLAG_* are the model's TQ_* (checked at compile time below) */
typedef char flags_agree[(int)FL_FLAG_INITIALIZED == (int)MODEL_INITIALIZED && (int)FL_FLAG_REFUSED == (int)MODEL_REFUSED
                         ? 1 : -1];

static void *tp_create(fl_instance *fi)
{
    tq_model *m = tq_new(fl_instance_name(fi), fl_model_log, fi);
    if (!m) fl_log(fi, fmi2Error, "TorqueProfile: out of memory");
    return m;
}

static void tp_destroy(void *m) { tq_free(m); }

static fmi2Status tp_setup(fl_instance *fi, void *m, int tolerance_defined, double tolerance, double start_time)
{
    (void)fi, (void)tolerance_defined, (void)tolerance; /* the profiles are exact */
    return fl_status(tq_setup(m, start_time));
}

static fmi2Status tp_exit_init(fl_instance *fi, void *m)
{
    (void)fi;
    return fl_status(tq_exit_init(m));
}

static fmi2Status tp_do_step(fl_instance *fi, void *m, double t, double h)
{
    (void)fi;
    return fl_status(tq_do_step(m, t, h));
}

static double tp_time(const void *m) { return tq_time(m); }

static double tp_get_real(const void *m, unsigned vr)
{
    if (vr >= TV_VR_TAU) return tq_tau(m, (int)(vr - TV_VR_TAU));
    return tq_number(m, (int)(vr - TV_VR_NUMBERS) / NC, (int)(vr - TV_VR_NUMBERS) % NC);
}

static fmi2Status tp_set_real(fl_instance *fi, void *m, unsigned vr, double v, int flags)
{
    (void)fi;
    return fl_status(tq_set_number(m, (int)(vr - TV_VR_NUMBERS) / NC, (int)(vr - TV_VR_NUMBERS) % NC, v,
                                   flags & FL_FLAG_INITIALIZED));
}

static int tp_get_integer(const void *m, unsigned vr) { return tq_kind(m, (int)(vr - TV_VR_KIND)); }

static fmi2Status tp_set_integer(fl_instance *fi, void *m, unsigned vr, int v, int flags)
{
    (void)fi;
    return fl_status(tq_set_kind(m, (int)(vr - TV_VR_KIND), v, flags & FL_FLAG_INITIALIZED));
}

static const char *tp_get_string(const void *m, unsigned vr) { return tq_table(m, (int)(vr - TV_VR_TABLE)); }

static fmi2Status tp_set_string(fl_instance *fi, void *m, unsigned vr, const char *v, int flags)
{
    (void)fi;
    return fl_status(tq_set_table(m, (int)(vr - TV_VR_TABLE), v, strlen(v), flags & FL_FLAG_INITIALIZED));
}

static double tp_get_output_derivative(const void *m, unsigned vr) { return tq_slope(m, (int)(vr - TV_VR_TAU)); }

static long tp_state_size(const void *m) { return tq_state_size(m); }

static long tp_state_write(const void *m, int flags, unsigned char *buf, long cap)
{
    return tq_state_write(m, flags, buf, cap);
}

static int tp_state_read(fl_instance *fi, void *m, const unsigned char *buf, long len, int commit)
{
    (void)fi; /* the model logs through the logger it was made with */
    return tq_state_read(m, buf, len, commit);
}

const fl_model FL_MODEL = {
    .name = "TorqueProfile",
    .guid = TV_GUID,
    .n_vars = TV_N_VARS,
    .vars = TV_VARIABLES,
    .input_derivative_order = 0,
    .output_derivative_order = 1,
    .create = tp_create,
    .destroy = tp_destroy,
    .setup = tp_setup,
    .exit_init = tp_exit_init,
    .do_step = tp_do_step,
    .time = tp_time,
    .get_real = tp_get_real,
    .set_real = tp_set_real,
    .get_integer = tp_get_integer,
    .set_integer = tp_set_integer,
    .get_string = tp_get_string,
    .set_string = tp_set_string,
    .get_output_derivative = tp_get_output_derivative,
    .state_size = tp_state_size,
    .state_write = tp_state_write,
    .state_read = tp_state_read,
};
