/* TorqueProfile.fmu, native: the C model of models/torque_profile/c/tq_model.h (the same code the pythonfmu FMU
 * calls) behind the FMI layer, its life cycle and state through FL_ADAPT, its name, variables and capabilities
 * FL_DESCRIPTION (torque_profile_vars.h, made at build time).  This file only maps value references (tq_tables.h,
 * made from tables.py) to the model's parameters and outputs:
 *   kind[i] (Integer), amplitude[i] .. duration[i] (Real), table[i] (String): fixed parameters;
 *   tau[i] (output, N m); fmi2GetRealOutputDerivatives: d tau/dt (N m/s, right-hand at kinks).
 */
#include "text.h" /* first: it selects mingw's C99 stdio */

#include <string.h>

#include "fmi2_layer.h"
#include "torque_profile_vars.h"
#include "tq_model.h"

#define NC         TQ_NC
#define VR_KIND    (TQ_VR_PAR + TQ_PAR_KIND)      /* kind[i + 1] at VR_KIND + i */
#define VR_NUMBERS (TQ_VR_PAR + TQ_PAR_AMPLITUDE) /* number j of channel i + 1 at VR_NUMBERS + NC j + i */
#define VR_TABLE   (TQ_VR_PAR + TQ_PAR_TABLE)
#define VR_TAU     (TQ_VR_OUT + TQ_OUT_TAU)

/* the numbers come in the model's order TP_AMPLITUDE .. TP_DURATION, and tau is the only Real after them */
typedef char numbers_in_order[TQ_PAR_DURATION == TQ_PAR_AMPLITUDE + NC * TP_DURATION && VR_TAU > VR_NUMBERS ? 1 : -1];

FL_ADAPT(tq);

static double get_real(const void *m, unsigned vr)
{
    if (vr >= VR_TAU) return tq_tau(m, (int)(vr - VR_TAU));
    return tq_number(m, (int)(vr - VR_NUMBERS) / NC, (int)(vr - VR_NUMBERS) % NC);
}

static fmi2Status set_real(fl_instance *fi, void *m, unsigned vr, double v, int flags)
{
    (void)fi;
    return fl_status(
        tq_set_number(m, (int)(vr - VR_NUMBERS) / NC, (int)(vr - VR_NUMBERS) % NC, v, flags & MODEL_INITIALIZED));
}

static int get_integer(const void *m, unsigned vr) { return tq_kind(m, (int)(vr - VR_KIND)); }

static fmi2Status set_integer(fl_instance *fi, void *m, unsigned vr, int v, int flags)
{
    (void)fi;
    return fl_status(tq_set_kind(m, (int)(vr - VR_KIND), v, flags & MODEL_INITIALIZED));
}

static const char *get_string(const void *m, unsigned vr) { return tq_table(m, (int)(vr - VR_TABLE)); }

static fmi2Status set_string(fl_instance *fi, void *m, unsigned vr, const char *v, int flags)
{
    (void)fi;
    return fl_status(tq_set_table(m, (int)(vr - VR_TABLE), v, strlen(v), flags & MODEL_INITIALIZED));
}

static double get_output_derivative(const void *m, unsigned vr) { return tq_slope(m, (int)(vr - VR_TAU)); }

/* the FMU: its description, its life cycle and state, its values */
const fl_model FL_MODEL = {
    FL_DESCRIPTION,           FL_LIFE_CYCLE(tq),          .get_real = get_real,
    .set_real = set_real,     .get_integer = get_integer, .set_integer = set_integer,
    .get_string = get_string, .set_string = set_string,   .get_output_derivative = get_output_derivative};
