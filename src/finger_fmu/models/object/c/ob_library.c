/* What the Python binding (finger_fmu.models.object.binding, ctypes) needs beyond ob_model.h, compiled into its library only:
 * the counts and tables of the model, for the FMI variables and the checks of the binding's layout. */
#include "text.h"
#include "ob_model.h"

/* counts: parameter rows, parameter values, output rows, output values, state version, state bytes, shown */
FF_API void ob_spec(long out[7])
{
    out[0] = OB_N_PARAMS, out[1] = OB_N_PAR, out[2] = OB_N_OUTPUTS, out[3] = OB_N_OUT, out[4] = OB_STATE_VERSION;
    out[5] = ob_state_size(NULL), out[6] = OB_SHOWN;
}

/* row j of the tables, or NULL */
FF_API const ob_param *ob_param_row(int j) { return j >= 0 && j < OB_N_PARAMS ? &OB_PARAMS[j] : NULL; }

FF_API const ob_output_info *ob_output_row(int j) { return j >= 0 && j < OB_N_OUTPUTS ? &OB_OUTPUTS[j] : NULL; }

