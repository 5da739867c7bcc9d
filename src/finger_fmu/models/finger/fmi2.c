/* Finger.fmu, native: the C model of c/finger_model.h (the same code the pythonfmu FMU calls) behind the FMI
 * layer, its life cycle and state through FL_ADAPT, its name, variables and capabilities FL_DESCRIPTION
 * (finger_vars.h, made at build time).  This file only maps the layer's values to the model's getters and setters,
 * which take the value references (c/finger_table.h, made from tables.py) as they are:
 *   parameters (Real, Boolean): fixed; I_A[i,k], I_P[i,k]: calculated; tau_A, F_tip, r_O, v_O: inputs, with
 *   first derivatives (fmi2SetRealInputDerivatives, order 1); the rest: outputs.
 */
#include "text.h" /* first: it selects mingw's C99 stdio */

#include "finger_model.h"
#include "finger_vars.h"
#include "fmi2_layer.h"

FL_ADAPT(fg);

static void prepare_get(void *m, int flags) { fg_prepare(m, flags); }

static double get_real(const void *m, unsigned vr) { return fg_get_real(m, vr); }

static fmi2Status set_real(fl_instance *fi, void *m, unsigned vr, double v, int flags)
{
    (void)fi;
    return fl_status(fg_set_real(m, vr, v, flags & MODEL_INITIALIZED));
}

static int get_boolean(const void *m, unsigned vr) { return fg_get_boolean(m, vr); }

static fmi2Status set_boolean(fl_instance *fi, void *m, unsigned vr, int v, int flags)
{
    (void)fi;
    return fl_status(fg_set_boolean(m, vr, v, flags & MODEL_INITIALIZED));
}

static void set_input_derivative(void *m, unsigned vr, double v) { fg_set_input_derivative(m, vr, v); }

/* the FMU: its description, its life cycle and state, its values */
const fl_model FL_MODEL = {FL_DESCRIPTION,
                           FL_LIFE_CYCLE(fg),
                           .prepare_get = prepare_get,
                           .get_real = get_real,
                           .set_real = set_real,
                           .get_boolean = get_boolean,
                           .set_boolean = set_boolean,
                           .set_input_derivative = set_input_derivative};
