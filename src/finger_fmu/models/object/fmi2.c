/* Object.fmu, native: the C model of models/object/c/ob_model.h (the same code the pythonfmu FMU calls) behind the
 * FMI layer, its life cycle and state through FL_ADAPT, its name, variables and capabilities FL_DESCRIPTION
 * (object_vars.h, made at build time).  This file only maps value references (ob_tables.h, made from
 * tables.py) to the model's parameters, input and outputs:
 *   m_O, r0_O[k], v0_O[k], k_mount[k], d_mount[k], r_anchor[k], g[k]: fixed parameters (the model's values);
 *   F_O[1..3] (input, N): with fmi2SetRealInputDerivatives (order 1) F_O + dF_O (t - t_k) over the next step,
 *     which the model integrates exactly, and F_O + dF_O h after it;
 *   r_O, v_O and the energies (outputs).
 */
#include "text.h" /* first: it selects mingw's C99 stdio */

#include "fmi2_layer.h"
#include "ob_model.h"
#include "object_vars.h"

FL_ADAPT(ob);

/* the parameters, the inputs and the outputs, each consecutive (ob_tables.h), come in this order */
typedef char parameters_inputs_outputs[OB_VR_PAR < OB_VR_IN && OB_VR_IN < OB_VR_OUT ? 1 : -1];

static double get_real(const void *m, unsigned vr)
{
    if (vr < OB_VR_IN) return ob_par(m, (int)(vr - OB_VR_PAR));
    if (vr < OB_VR_OUT) return ob_input(m, (int)(vr - OB_VR_IN));
    return ob_output(m, (int)(vr - OB_VR_OUT));
}

static fmi2Status set_real(fl_instance *fi, void *m, unsigned vr, double v, int flags)
{
    (void)fi;
    if (vr < OB_VR_IN) return fl_status(ob_set_par(m, (int)(vr - OB_VR_PAR), v, flags & MODEL_INITIALIZED));
    return fl_status(ob_set_input(m, (int)(vr - OB_VR_IN), v));
}

static void set_input_derivative(void *m, unsigned vr, double v)
{
    ob_set_input_derivative(m, (int)(vr - OB_VR_IN), v);
}

/* the FMU: its description, its life cycle and state, its values */
const fl_model FL_MODEL = {FL_DESCRIPTION, FL_LIFE_CYCLE(ob), .get_real = get_real, .set_real = set_real,
                           .set_input_derivative = set_input_derivative};
