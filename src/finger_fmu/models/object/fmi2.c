/* Object.fmu, native: the C model of models/object/c/ob_model.h (the same code the pythonfmu FMU calls) behind the
 * FMI layer, its life cycle and state through FL_ADAPT.  This file only maps value references to the model's
 * parameters, input and outputs:
 *   m_O, r0_O[k], v0_O[k], k_mount[k], d_mount[k], r_anchor[k], g[k]: fixed parameters (the model's values);
 *   F_O[1..3] (input, N): with fmi2SetRealInputDerivatives (order 1) F_O + dF_O (t - t_k) over the next step,
 *     which the model integrates exactly, and F_O + dF_O h after it;
 *   r_O, v_O and the energies (outputs).
 */
#include "text.h" /* first: it selects mingw's C99 stdio */

#include "fmi2_layer.h"
#include "ob_model.h"
#include "object_vars.h"

/* the generated table and the model agree on the layout (a negative array size stops the build) */
typedef char layout_matches_the_model[OV_N_PAR == OB_N_PAR && OV_VR_INPUT + 3 == OV_VR_OUTPUT &&
                                      OV_N_VARS - OV_VR_OUTPUT == OB_N_OUT ? 1 : -1];

FL_ADAPT(ob);

static double get_real(const void *m, unsigned vr)
{
    if (vr < OV_VR_INPUT) return ob_par(m, (int)vr);
    if (vr < OV_VR_OUTPUT) return ob_input(m, (int)(vr - OV_VR_INPUT));
    return ob_output(m, (int)(vr - OV_VR_OUTPUT));
}

static fmi2Status set_real(fl_instance *fi, void *m, unsigned vr, double v, int flags)
{
    (void)fi;
    if (vr < OV_VR_INPUT) return fl_status(ob_set_par(m, (int)vr, v, flags & MODEL_INITIALIZED));
    return fl_status(ob_set_input(m, (int)(vr - OV_VR_INPUT), v));
}

static void set_input_derivative(void *m, unsigned vr, double v)
{
    ob_set_input_derivative(m, (int)(vr - OV_VR_INPUT), v);
}

const fl_model FL_MODEL = {
    .name = "Object",
    .guid = OV_GUID,
    .n_vars = OV_N_VARS,
    .vars = OV_VARIABLES,
    .input_derivative_order = 1,
    .output_derivative_order = 0,
    FL_LIFE_CYCLE(ob),
    .get_real = get_real,
    .set_real = set_real,
    .set_input_derivative = set_input_derivative,
};
