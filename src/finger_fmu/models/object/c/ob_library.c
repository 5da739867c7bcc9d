/* What the Python binding (finger_fmu.models.object.binding, ctypes) needs beyond ob_model.h, compiled into its
 * library only: the counts of the model, for the checks that the library was made from the binding's tables. */
#include "text.h"
#include "ob_model.h"

/* counts: parameter values, inputs, outputs, state version, state bytes, characters shown */
FF_API void ob_spec(long out[6])
{
    out[0] = OB_N_PAR, out[1] = OB_N_IN, out[2] = OB_N_OUT, out[3] = OB_STATE_VERSION, out[4] = ob_state_size(NULL);
    out[5] = OB_SHOWN;
}
