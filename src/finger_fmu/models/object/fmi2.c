/* Object.fmu, native: the C model of models/object/c/ob_model.h (the same code the pythonfmu FMU calls) behind the FMI
 * layer.  This file only maps value references to the model's parameters, input and outputs, the layer's
 * flags to the model's, and the model's messages to the host's logger:
 *   m_O, r0_O[k], v0_O[k], k_mount[k], d_mount[k], r_anchor[k], g[k]: fixed parameters (the model's values);
 *   F_O[1..3] (input, N): with fmi2SetRealInputDerivatives (order 1) F_O + dF_O (t - t_k) over the next step,
 *     which the model integrates exactly, and F_O + dF_O h after it;
 *   r_O, v_O and the energies (outputs).
 * The FMU state is the model's bytes (ob_state_write/ob_state_read), the same in both builds.
 */
#include "text.h" /* first: it selects mingw's C99 stdio */

#include "fmi2_layer.h"
#include "ob_model.h"
#include "object_vars.h"

/* the generated table and the model agree on the layout (a negative array size stops the build) */
typedef char ov_layout_matches_the_model[OV_N_PAR == OB_N_PAR && OV_VR_INPUT + 3 == OV_VR_OUTPUT &&
                                         OV_N_VARS - OV_VR_OUTPUT == OB_N_OUT ? 1 : -1];
/* the layer's FL_FLAG_* are the model's OB_* */
typedef char ov_flags_agree[(int)FL_FLAG_INITIALIZED == (int)MODEL_INITIALIZED && (int)FL_FLAG_REFUSED == (int)MODEL_REFUSED
                            ? 1 : -1];

/* the model's statuses are fmi2's (fl_status) */
typedef char statuses_agree[(int)MODEL_OK == (int)fmi2OK && (int)MODEL_WARNING == (int)fmi2Warning &&
                            (int)MODEL_DISCARD == (int)fmi2Discard && (int)MODEL_ERROR == (int)fmi2Error ? 1 : -1];

static void *ov_create(fl_instance *fi)
{
    ob_model *m = ob_new(fl_instance_name(fi), fl_model_log, fi);
    if (!m) fl_log(fi, fmi2Error, "Object: out of memory");
    return m;
}

static void ov_destroy(void *m) { ob_free(m); }

static fmi2Status ov_setup(fl_instance *fi, void *m, int tolerance_defined, double tolerance, double start_time)
{
    (void)fi, (void)tolerance_defined, (void)tolerance; /* the steps are exact */
    return fl_status(ob_setup(m, start_time));
}

static fmi2Status ov_exit_init(fl_instance *fi, void *m)
{
    (void)fi;
    return fl_status(ob_exit_init(m));
}

static fmi2Status ov_do_step(fl_instance *fi, void *m, double t, double h)
{
    (void)fi;
    return fl_status(ob_do_step(m, t, h));
}

static double ov_time(const void *m) { return ob_time(m); }

static double ov_get_real(const void *m, unsigned vr)
{
    if (vr < OV_VR_INPUT) return ob_par(m, (int)vr);
    if (vr < OV_VR_OUTPUT) return ob_input(m, (int)(vr - OV_VR_INPUT));
    return ob_output(m, (int)(vr - OV_VR_OUTPUT));
}

static fmi2Status ov_set_real(fl_instance *fi, void *m, unsigned vr, double v, int flags)
{
    (void)fi;
    if (vr < OV_VR_INPUT) return fl_status(ob_set_par(m, (int)vr, v, flags & FL_FLAG_INITIALIZED));
    return fl_status(ob_set_input(m, (int)(vr - OV_VR_INPUT), v));
}

static void ov_set_input_derivative(void *m, unsigned vr, double v)
{
    ob_set_input_derivative(m, (int)(vr - OV_VR_INPUT), v);
}

static long ov_state_size(const void *m) { return ob_state_size(m); }

static long ov_state_write(const void *m, int flags, unsigned char *buf, long cap)
{
    return ob_state_write(m, flags, buf, cap);
}

static int ov_state_read(fl_instance *fi, void *m, const unsigned char *buf, long len, int commit)
{
    (void)fi; /* the model logs through the logger it was made with */
    return ob_state_read(m, buf, len, commit);
}

const fl_model FL_MODEL = {
    .name = "Object",
    .guid = OV_GUID,
    .n_vars = OV_N_VARS,
    .vars = OV_VARIABLES,
    .input_derivative_order = 1,
    .output_derivative_order = 0,
    .create = ov_create,
    .destroy = ov_destroy,
    .setup = ov_setup,
    .exit_init = ov_exit_init,
    .do_step = ov_do_step,
    .time = ov_time,
    .get_real = ov_get_real,
    .set_real = ov_set_real,
    .set_input_derivative = ov_set_input_derivative,
    .state_size = ov_state_size,
    .state_write = ov_state_write,
    .state_read = ov_state_read,
};
