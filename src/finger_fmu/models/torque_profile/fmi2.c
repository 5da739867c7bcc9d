/* TorqueProfile.fmu, native: the C model of models/torque_profile/c/tq_model.h (the same code the pythonfmu FMU
 * calls) behind the FMI layer, its life cycle and state through FL_ADAPT.  This file only maps value
 * references to the model's parameters and outputs:
 *   kind[i] (Integer), amplitude[i] .. duration[i] (Real), table[i] (String): fixed parameters;
 *   tau[i] (output, N m); fmi2GetRealOutputDerivatives: d tau/dt (N m/s, right-hand at kinks).
 */
#include "text.h" /* first: it selects mingw's C99 stdio */

#include <string.h>

#include "fmi2_layer.h"
#include "torque_profile_vars.h"
#include "tq_model.h"

#define NC TQ_NC

FL_ADAPT(tq);

static double get_real(const void *m, unsigned vr)
{
    if (vr >= TV_VR_TAU) return tq_tau(m, (int)(vr - TV_VR_TAU));
    return tq_number(m, (int)(vr - TV_VR_NUMBERS) / NC, (int)(vr - TV_VR_NUMBERS) % NC);
}

static fmi2Status set_real(fl_instance *fi, void *m, unsigned vr, double v, int flags)
{
    (void)fi;
    return fl_status(tq_set_number(m, (int)(vr - TV_VR_NUMBERS) / NC, (int)(vr - TV_VR_NUMBERS) % NC, v,
                                   flags & MODEL_INITIALIZED));
}

static int get_integer(const void *m, unsigned vr) { return tq_kind(m, (int)(vr - TV_VR_KIND)); }

static fmi2Status set_integer(fl_instance *fi, void *m, unsigned vr, int v, int flags)
{
    (void)fi;
    return fl_status(tq_set_kind(m, (int)(vr - TV_VR_KIND), v, flags & MODEL_INITIALIZED));
}

static const char *get_string(const void *m, unsigned vr) { return tq_table(m, (int)(vr - TV_VR_TABLE)); }

static fmi2Status set_string(fl_instance *fi, void *m, unsigned vr, const char *v, int flags)
{
    (void)fi;
    return fl_status(tq_set_table(m, (int)(vr - TV_VR_TABLE), v, strlen(v), flags & MODEL_INITIALIZED));
}

static double get_output_derivative(const void *m, unsigned vr) { return tq_slope(m, (int)(vr - TV_VR_TAU)); }

const fl_model FL_MODEL = {
    .name = "TorqueProfile",
    .guid = TV_GUID,
    .n_vars = TV_N_VARS,
    .vars = TV_VARIABLES,
    .input_derivative_order = 0,
    .output_derivative_order = 1,
    FL_LIFE_CYCLE(tq),
    .get_real = get_real,
    .set_real = set_real,
    .get_integer = get_integer,
    .set_integer = set_integer,
    .get_string = get_string,
    .set_string = set_string,
    .get_output_derivative = get_output_derivative,
};
