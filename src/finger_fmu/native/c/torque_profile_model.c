/* TorqueProfile.fmu: three channels of torque_profile.c behind the FMI layer, with the variables, start
 * values, semantics and messages of finger_fmu.torque_profile.TorqueProfile:
 *   kind[i] (Integer), amplitude[i] .. duration[i] (Real), table[i] (String): fixed parameters; every set
 *   before initialization remakes the three profiles (tau follows only when all three are valid);
 *   tau[i] (output, N m): the profiles at the communication point reached, the start time before the
 *   first step; fmi2GetRealOutputDerivatives: d tau/dt there (N m/s, right-hand at kinks).
 * FMU state: bytes, little-endian, fixed layout then the tables, closed by a CRC-32 (see below).
 */
#include "fl_text.h" /* first: it selects mingw's C99 stdio */

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2_layer.h"
#include "torque_profile.h"
#include "torque_profile_vars.h"

#define NC 3 /* channels */

typedef struct {
    int kind[NC];
    double num[TP_N_NUMBERS][NC];
    char *table[NC];
    double time;         /* s: the start time, then the last communication point reached */
    double tau[NC];      /* N m: the profiles at time, as last made from valid parameters */
    tp_profile prof[NC]; /* made from the last parameters that were valid for all channels */
} tq_model;

static char *copy_text(const char *s, size_t n)
{
    char *c = malloc(n + 1);
    if (c) memcpy(c, s, n), c[n] = '\0';
    return c;
}

/* Remake the profiles from m's parameters at m's time, as build_profiles: when every channel makes a
 * profile with a finite value, they replace m's profiles and tau; else m keeps both.  Returns the
 * number of refused channels, each logged as an invalid parameter if fi is given and written into
 * text ("channel i: why", joined by "; ") if it is given. */
static int tq_build(const fl_instance *fi, tq_model *m, char *text, size_t size)
{
    tp_profile made[NC];
    double tau[NC];
    char why[600];
    int problems = 0;
    if (text) text[0] = '\0';
    for (int i = 0; i < NC; i++) {
        double numbers[TP_N_NUMBERS];
        for (int j = 0; j < TP_N_NUMBERS; j++) numbers[j] = m->num[j][i];
        if (tp_make(&made[i], m->kind[i], numbers, m->table[i], why, sizeof why) ||
            tp_value(&made[i], m->time, &tau[i], why, sizeof why)) {
            if (fi) fl_log(fi, fmi2Error, "invalid parameter: channel %d: %s", i + 1, why);
            if (text) {
                const size_t n = strlen(text);
                snprintf(text + n, size - n, "%schannel %d: %s", problems ? "; " : "", i + 1, why);
            }
            problems++;
        }
    }
    for (int i = 0; i < NC; i++) {
        if (problems) {
            tp_clear(&made[i]);
        } else {
            tp_clear(&m->prof[i]);
            m->prof[i] = made[i];
            m->tau[i] = tau[i];
        }
    }
    return problems;
}

static void tq_destroy(void *model)
{
    tq_model *m = model;
    for (int i = 0; i < NC; i++) free(m->table[i]), tp_clear(&m->prof[i]);
    free(m);
}

static void *tq_create(fl_instance *fi)
{
    tq_model *m = calloc(1, sizeof *m);
    int ok = m != NULL;
    for (int i = 0; ok && i < NC; i++) {
        m->kind[i] = TV_KIND_START[i];
        for (int j = 0; j < TP_N_NUMBERS; j++) m->num[j][i] = TV_NUMBER_START[j][i];
        ok = (m->table[i] = copy_text(TV_TABLE_START[i], strlen(TV_TABLE_START[i]))) != NULL;
    }
    if (!ok) {
        fl_log(fi, fmi2Error, "TorqueProfile: out of memory");
    } else if (tq_build(fi, m, NULL, 0)) {
        fl_log(fi, fmi2Error, "TorqueProfile: its start values make no profile");
        ok = 0;
    }
    if (!ok && m) tq_destroy(m);
    return ok ? m : NULL;
}

static fmi2Status tq_setup(fl_instance *fi, void *model, int tolerance_defined, double tolerance, double start_time)
{
    (void)fi, (void)tolerance_defined, (void)tolerance; /* the profiles are exact */
    tq_model *m = model;
    m->time = start_time;
    tq_build(NULL, m, NULL, 0);
    return fmi2OK;
}

static fmi2Status tq_exit_init(fl_instance *fi, void *model)
{
    if (!tq_build(fi, model, NULL, 0)) return fmi2OK;
    char name[4 * TP_SHOWN + 32];
    const char *instance = fl_instance_name(fi);
    fl_log(fi, fmi2Error, "TorqueProfile instance '%s' refuses to initialise: correct the parameters above after "
           "fmi2Reset (or in a new instance)", fl_shown(instance, strlen(instance), TP_SHOWN, name, sizeof name));
    return fmi2Error;
}

static fmi2Status tq_do_step(fl_instance *fi, void *model, double t, double h)
{
    tq_model *m = model;
    const double next = t + h; /* the host's communication point is the profiles' time, as in Python */
    double tau[NC];
    char a[FL_NUM], b[FL_NUM], why[200];
    if (!isfinite(next)) {
        fl_log(fi, fmi2Error, "doStep refused at t = %s over %s s: the communication point reached, %s + %s, is not "
               "finite; the outputs are kept", fl_repr(t, a), fl_repr(h, b), a, b);
        return fmi2Discard;
    }
    for (int i = 0; i < NC; i++)
        if (tp_value(&m->prof[i], next, &tau[i], why, sizeof why)) {
            fl_log(fi, fmi2Error, "doStep refused at t = %s over %s s: %s; the outputs are kept", fl_repr(t, a),
                   fl_repr(h, b), why);
            return fmi2Discard;
        }
    m->time = next;
    memcpy(m->tau, tau, sizeof tau);
    return fmi2OK;
}

static double tq_time(const void *model) { return ((const tq_model *)model)->time; }

static fmi2Status ignored(fl_instance *fi, unsigned vr, const char *value)
{
    char shown[4 * TP_SHOWN + 32];
    fl_log(fi, fmi2Warning, "%s is a fixed parameter: set it before initialization; the value '%s' is ignored",
           TV_VARIABLES[vr].name, fl_shown(value, strlen(value), TP_SHOWN, shown, sizeof shown));
    return fmi2Warning;
}

static double tq_get_real(const void *model, unsigned vr)
{
    const tq_model *m = model;
    if (vr >= TV_VR_TAU) return m->tau[vr - TV_VR_TAU];
    return m->num[(vr - TV_VR_NUMBERS) / NC][(vr - TV_VR_NUMBERS) % NC];
}

static fmi2Status tq_set_real(fl_instance *fi, void *model, unsigned vr, double v, int flags)
{
    tq_model *m = model;
    char a[FL_NUM];
    if (flags) return ignored(fi, vr, fl_repr(v, a));
    m->num[(vr - TV_VR_NUMBERS) / NC][(vr - TV_VR_NUMBERS) % NC] = v;
    tq_build(NULL, m, NULL, 0);
    return fmi2OK;
}

static int tq_get_integer(const void *model, unsigned vr) { return ((const tq_model *)model)->kind[vr - TV_VR_KIND]; }

static fmi2Status tq_set_integer(fl_instance *fi, void *model, unsigned vr, int v, int flags)
{
    tq_model *m = model;
    char a[16];
    snprintf(a, sizeof a, "%d", v);
    if (flags) return ignored(fi, vr, a);
    m->kind[vr - TV_VR_KIND] = v;
    tq_build(NULL, m, NULL, 0);
    return fmi2OK;
}

static const char *tq_get_string(const void *model, unsigned vr)
{
    return ((const tq_model *)model)->table[vr - TV_VR_TABLE];
}

static fmi2Status tq_set_string(fl_instance *fi, void *model, unsigned vr, const char *v, int flags)
{
    tq_model *m = model;
    if (flags) return ignored(fi, vr, v);
    const size_t chars = fl_chars(v, strlen(v));
    if (chars > TP_MAX_TABLE_CHARS) {
        char kept[4 * TP_SHOWN + 32];
        const char *old = m->table[vr - TV_VR_TABLE];
        fl_log(fi, fmi2Error, "%s refused: %zu characters, more than %d; the value '%s' is kept", TV_VARIABLES[vr].name,
               chars, TP_MAX_TABLE_CHARS, fl_shown(old, strlen(old), TP_SHOWN, kept, sizeof kept));
        return fmi2Error;
    }
    char *copy = copy_text(v, strlen(v));
    if (!copy) {
        fl_log(fi, fmi2Error, "fmi2SetString: out of memory for %s", TV_VARIABLES[vr].name);
        return fmi2Error;
    }
    free(m->table[vr - TV_VR_TABLE]);
    m->table[vr - TV_VR_TABLE] = copy;
    tq_build(NULL, m, NULL, 0);
    return fmi2OK;
}

static double tq_get_output_derivative(const void *model, unsigned vr)
{
    const tq_model *m = model;
    return tp_slope(&m->prof[vr - TV_VR_TAU], m->time);
}

/* ---- FMU state -------------------------------------------------------------------------------------
 *   "TQPROFST" magic (8)   u32 version   u32 length of the whole state   u32 flags (FL_FLAG_*)
 *   i32 kind[3]            f64 numbers[TP_N_NUMBERS][3]   f64 time (s), tau[3] (N m)
 *   u32 table length[3] (bytes)   the three table texts (UTF-8, no terminators)
 *   u32 CRC-32 (IEEE, as zlib.crc32) of all bytes before it
 * As in the Python binding a state holds only what the instance could have held: parameters the setters
 * accept, valid ones once initialised (invalid ones when refused), a finite time, and outputs that are
 * the profiles at that time, bit for bit, whenever the parameters make profiles. */
#define TQ_VERSION 1u
#define TQ_FIXED (8 + 4 * 3 + 4 * NC + 8 * TP_N_NUMBERS * NC + 8 * (1 + NC) + 4 * NC)

static uint32_t crc32(const unsigned char *b, long n)
{
    uint32_t c = 0xFFFFFFFFu;
    for (long i = 0; i < n; i++) {
        c ^= b[i];
        for (int k = 0; k < 8; k++) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
    }
    return ~c;
}

static unsigned char *put_u32(unsigned char *b, uint32_t v)
{
    for (int i = 0; i < 4; i++) b[i] = (unsigned char)(v >> (8 * i));
    return b + 4;
}

static uint32_t get_u32(const unsigned char *b)
{
    uint32_t v = 0;
    for (int i = 0; i < 4; i++) v |= (uint32_t)b[i] << (8 * i);
    return v;
}

static unsigned char *put_f64(unsigned char *b, double v)
{
    uint64_t bits;
    memcpy(&bits, &v, 8);
    for (int i = 0; i < 8; i++) b[i] = (unsigned char)(bits >> (8 * i));
    return b + 8;
}

static double get_f64(const unsigned char *b)
{
    uint64_t bits = 0;
    for (int i = 0; i < 8; i++) bits |= (uint64_t)b[i] << (8 * i);
    double v;
    memcpy(&v, &bits, 8);
    return v;
}

static long tq_state_size(const void *model)
{
    const tq_model *m = model;
    long n = TQ_FIXED + 4;
    for (int i = 0; i < NC; i++) n += (long)strlen(m->table[i]);
    return n;
}

static long tq_state_write(const void *model, int flags, unsigned char *buf, long cap)
{
    const tq_model *m = model;
    const long n = tq_state_size(m);
    if (cap < n) return -1;
    unsigned char *b = buf;
    memcpy(b, "TQPROFST", 8);
    b = put_u32(b + 8, TQ_VERSION);
    b = put_u32(b, (uint32_t)n);
    b = put_u32(b, (uint32_t)flags);
    for (int i = 0; i < NC; i++) b = put_u32(b, (uint32_t)m->kind[i]);
    for (int j = 0; j < TP_N_NUMBERS; j++)
        for (int i = 0; i < NC; i++) b = put_f64(b, m->num[j][i]);
    b = put_f64(b, m->time);
    for (int i = 0; i < NC; i++) b = put_f64(b, m->tau[i]);
    for (int i = 0; i < NC; i++) b = put_u32(b, (uint32_t)strlen(m->table[i]));
    for (int i = 0; i < NC; i++) {
        const size_t len = strlen(m->table[i]);
        memcpy(b, m->table[i], len);
        b += len;
    }
    b = put_u32(b, crc32(buf, (long)(b - buf)));
    return (long)(b - buf);
}

#define STATE_REFUSED(...)                                                                         \
    do {                                                                                           \
        snprintf(why, sizeof why, __VA_ARGS__);                                                    \
        goto done;                                                                                 \
    } while (0)

static int tq_state_read(fl_instance *fi, void *model, const unsigned char *buf, long len, int commit)
{
    tq_model *m = model, t;
    int result = -1;
    char why_build[3 * 700], why[sizeof why_build + 100];
    memset(&t, 0, sizeof t);
    if (len < TQ_FIXED + 4 || memcmp(buf, "TQPROFST", 8) != 0)
        STATE_REFUSED("the bytes are not a serialized TorqueProfile state");
    if (get_u32(buf + 8) != TQ_VERSION)
        STATE_REFUSED("state format version %u, this TorqueProfile reads version %u", (unsigned)get_u32(buf + 8),
                      TQ_VERSION);
    if (get_u32(buf + 12) != (uint64_t)len)
        STATE_REFUSED("the state has %ld bytes, its header says %u", len, (unsigned)get_u32(buf + 12));
    if (get_u32(buf + len - 4) != crc32(buf, len - 4))
        STATE_REFUSED("the checksum does not match: the state is damaged");
    const int flags = (int)get_u32(buf + 16);
    if (flags < 0 || flags > FL_FLAG_REFUSED) STATE_REFUSED("the state has unknown flags %d", flags);
    const unsigned char *b = buf + 20;
    for (int i = 0; i < NC; i++, b += 4) t.kind[i] = (int)(int32_t)get_u32(b);
    for (int j = 0; j < TP_N_NUMBERS; j++)
        for (int i = 0; i < NC; i++, b += 8) t.num[j][i] = get_f64(b);
    t.time = get_f64(b), b += 8;
    for (int i = 0; i < NC; i++, b += 8) t.tau[i] = get_f64(b);
    uint64_t text = 0;
    uint32_t lengths[NC];
    for (int i = 0; i < NC; i++, b += 4) text += lengths[i] = get_u32(b);
    if (text != (uint64_t)(len - 4 - TQ_FIXED)) STATE_REFUSED("the lengths of its tables do not add up");
    if (!isfinite(t.time)) STATE_REFUSED("its time is not a finite number");
    for (int i = 0; i < NC; i++)
        if (!isfinite(t.tau[i])) STATE_REFUSED("its tau[%d] is not a finite number", i + 1);
    for (int i = 0; i < NC; b += lengths[i++]) {
        if (memchr(b, '\0', lengths[i])) STATE_REFUSED("table[%d] holds a NUL character", i + 1);
        if (fl_chars((const char *)b, lengths[i]) > TP_MAX_TABLE_CHARS)
            STATE_REFUSED("table[%d] has more than %d characters", i + 1, TP_MAX_TABLE_CHARS);
        if (!(t.table[i] = copy_text((const char *)b, lengths[i]))) STATE_REFUSED("out of memory");
    }
    const double tau[NC] = {t.tau[0], t.tau[1], t.tau[2]};
    const int problems = tq_build(NULL, &t, why_build, sizeof why_build); /* into t.prof, t.tau when valid */
    if (problems && flags == FL_FLAG_INITIALIZED)
        STATE_REFUSED("an initialised state with parameters that do not initialise: %s", why_build);
    if (!problems && flags == FL_FLAG_REFUSED)
        STATE_REFUSED("the state says its parameters were refused, but they initialise");
    for (int i = 0; i < NC; i++)
        if (!problems && tau[i] != t.tau[i]) {
            char a[FL_NUM], b2[FL_NUM], c[FL_NUM];
            STATE_REFUSED("tau[%d] = %s is not the profile at t = %s s (%s)", i + 1, fl_repr(tau[i], a),
                          fl_repr(t.time, b2), fl_repr(t.tau[i], c));
        }
    result = flags;
    if (commit) {
        for (int i = 0; i < NC; i++) {
            free(m->table[i]);
            m->table[i] = t.table[i], t.table[i] = NULL;
            if (!problems) { /* else m keeps its last valid profiles (for the derivatives) */
                tp_clear(&m->prof[i]);
                m->prof[i] = t.prof[i];
                memset(&t.prof[i], 0, sizeof t.prof[i]);
            }
        }
        memcpy(m->kind, t.kind, sizeof t.kind);
        memcpy(m->num, t.num, sizeof t.num);
        m->time = t.time;
        memcpy(m->tau, tau, sizeof tau);
    }
done:
    for (int i = 0; i < NC; i++) free(t.table[i]), tp_clear(&t.prof[i]);
    if (result < 0) {
        char name[4 * TP_SHOWN + 32];
        const char *instance = fl_instance_name(fi);
        fl_log(fi, fmi2Error, "fmi2SetFMUstate/fmi2DeSerializeFMUstate refused: %s; TorqueProfile instance '%s' keeps "
               "its state", why, fl_shown(instance, strlen(instance), TP_SHOWN, name, sizeof name));
    }
    return result;
}

const fl_model FL_MODEL = {
    .name = "TorqueProfile",
    .guid = TV_GUID,
    .n_vars = TV_N_VARS,
    .vars = TV_VARIABLES,
    .input_derivative_order = 0,
    .output_derivative_order = 1,
    .create = tq_create,
    .destroy = tq_destroy,
    .setup = tq_setup,
    .exit_init = tq_exit_init,
    .do_step = tq_do_step,
    .time = tq_time,
    .get_real = tq_get_real,
    .set_real = tq_set_real,
    .get_integer = tq_get_integer,
    .set_integer = tq_set_integer,
    .get_string = tq_get_string,
    .set_string = tq_set_string,
    .get_output_derivative = tq_get_output_derivative,
    .state_size = tq_state_size,
    .state_write = tq_state_write,
    .state_read = tq_state_read,
};
