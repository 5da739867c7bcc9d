/* What the Python binding (finger_fmu.models.torque_profile.binding, ctypes) needs beyond tq_model.h, compiled into
 * its library only: the counts and limits of the model, for the checks that the library was made from the
 * binding's tables, and single profiles (finger_fmu.models.torque_profile.slave.Profile, parse_table) as opaque
 * pointers. */
#include "text.h"
#include "tq_model.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* the library's exports, called through ctypes only (models/torque_profile/binding.py) */
FF_API void tq_spec(long out[4]);
FF_API tp_profile *tp_new(int kind, const double *numbers, const char *table, char *why, size_t why_size);
FF_API void tp_free(tp_profile *p);
FF_API int tp_eval(const tp_profile *p, double t, double *v, char *why, size_t why_size);
FF_API double tp_derivative(const tp_profile *p, double t);
FF_API long tp_points(const tp_profile *p, double *t, double *v);

/* counts: channels, kinds, numbers, longest table (characters) */
FF_API void tq_spec(long out[4])
{
    out[0] = TQ_NC, out[1] = TP_N_KINDS, out[2] = TP_N_NUMBERS, out[3] = TP_MAX_TABLE_CHARS;
}

/* One profile (kind, numbers[TP_N_NUMBERS], table text) or NULL with why; free with tp_free. */
FF_API tp_profile *tp_new(int kind, const double *numbers, const char *table, char *why, size_t why_size)
{
    tp_profile *p = malloc(sizeof *p);
    if (!p) {
        snprintf(why, why_size, "out of memory");
        return NULL;
    }
    if (tp_make(p, kind, numbers, table, why, why_size)) {
        free(p);
        return NULL;
    }
    return p;
}

FF_API void tp_free(tp_profile *p)
{
    if (p) tp_clear(p), free(p);
}

/* tau(t) (N m) into *v: 0, or -1 with why */
FF_API int tp_eval(const tp_profile *p, double t, double *v, char *why, size_t why_size)
{
    return tp_value(p, t, v, why, why_size);
}

FF_API double tp_derivative(const tp_profile *p, double t) { return tp_slope(p, t); }

/* The points of a table profile: their number, and with t, v given their times (s) and values (N m). */
FF_API long tp_points(const tp_profile *p, double *t, double *v)
{
    if (t && v && p->n > 0) {
        memcpy(t, p->t, sizeof(double) * (size_t)p->n);
        memcpy(v, p->v, sizeof(double) * (size_t)p->n);
    }
    return p->n;
}
