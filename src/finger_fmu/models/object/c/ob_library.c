/* What the Python binding (finger_fmu.models.object.binding, ctypes) needs beyond ob_model.h, compiled into its
 * library only: the counts of the model, for the checks that the library was made from the binding's tables. */
#include "text.h"
#include "ob_model.h"

FF_API void ob_spec(long out[4]); /* the library's export, called through ctypes only (binding.py) */

/* counts: parameter values, inputs, outputs, state bytes */
FF_API void ob_spec(long out[4])
{
    out[0] = OB_N_PAR, out[1] = OB_N_IN, out[2] = OB_N_OUT, out[3] = ob_state_size(NULL);
}
