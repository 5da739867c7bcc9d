/* Numbers and strings as text the way Python writes and reads them (repr of a float, float() of a string),
 * and the messages they make, for the models in C and the native FMI layer, which the pythonfmu FMUs log in
 * the same words.  Independent of the C locale the host may have set (the decimal point is always '.').
 * No FMI here. */
#ifndef TX_TEXT_H
#define TX_TEXT_H

/* mingw-w64: its C99 printf and strtod (%zu, correctly rounded digits) instead of msvcrt's, in every
 * file that includes this header before any system header (all the native C files do) */
#ifndef __USE_MINGW_ANSI_STDIO
#define __USE_MINGW_ANSI_STDIO 1
#endif

#include <stddef.h>

#define TX_NUM 32 /* room for any number written by tx_repr or tx_fmt_g */

/* Python repr(float): shortest text that reads back to v ("0.05", "-1.0", "1e-05", "1e+16", "nan", "inf"). */
char *tx_repr(double v, char buf[TX_NUM]);

/* Python format(v, ".<prec>g"), which is C's %.<prec>g in the "C" locale. */
char *tx_fmt_g(double v, int prec, char buf[TX_NUM]);

/* Python float(s) of the n bytes at s (ASCII): surrounding whitespace, sign, digits with single underscores
 * between them, "inf", "infinity", "nan" in any case.  0 and *v, or -1 when Python raises ValueError. */
int tx_parse_float(const char *s, size_t n, double *v);

/* Characters (UTF-8 code points) of the n bytes at s, as Python's len(str). */
size_t tx_chars(const char *s, size_t n);

/* 1 when the n bytes at s are UTF-8 that Python decodes (no overlong forms, surrogates or code points
 * beyond U+10FFFF), else 0. */
int tx_utf8_valid(const char *s, size_t n);

/* torque_profile.shown(text, limit): the n bytes at s if they hold at most limit characters, else the
 * first limit characters and "... (N characters)"; into buf (size >= 4 limit + 32 bytes). */
char *tx_shown(const char *s, size_t n, size_t limit, char *buf, size_t size);

/* printf's format attribute (mingw: its C99 printf) for functions whose argument f is a format, v its values */
#if defined(__MINGW32__)
#define TX_PRINTF(f, v) __attribute__((format(gnu_printf, f, v)))
#elif defined(__GNUC__)
#define TX_PRINTF(f, v) __attribute__((format(printf, f, v)))
#else
#define TX_PRINTF(f, v)
#endif

/* The text of printf's fmt and its arguments, however long, handed to sink(env, status, text) (a model's
 * logger); nothing when sink is NULL or the format fails.  The models' messages (tq_model.c, ob_model.c). */
typedef void (*tx_sink)(void *env, int status, const char *text);
TX_PRINTF(4, 5) void tx_say(tx_sink sink, void *env, int status, const char *fmt, ...);

/* The checks of a parameter value, in the order of the generated FV_*: > 0, >= 0,
 * finite, a whole number; a Boolean is not checked.  Every other value must also lie in [low, high]. */
enum { TX_CHECK_POSITIVE, TX_CHECK_NONNEGATIVE, TX_CHECK_FINITE, TX_CHECK_INTEGER, TX_CHECK_BOOLEAN };

/* The problem with the parameter name = v in the words of params.FingerParams.problems() ("m_O = -1.0 kg must
 * be > 0 (mass of the object)"; a range: "... is outside [0, 1e+08] N/m, the range <made_for> is made for
 * (...)"): 1 with the text in msg, or 0. */
int tx_problem(const char *name, double v, int check, double low, double high, const char *unit,
               const char *description, const char *made_for, char *msg, size_t size);

/* The problems of the n values par[0..n-1], problem(k, par[k], msg, size) saying each (1 and msg, or 0): their
 * number; each sent as "invalid parameter: <msg>" with status to sink(env, ...) if sink is given, and joined by
 * "; " into text (of size bytes) if text is given. */
typedef int (*tx_problem_of)(int k, double v, char *msg, size_t size);
int tx_problems(int n, const double *par, tx_problem_of problem, tx_sink sink, void *env, int status, char *text,
                size_t size);

/* The checks every model and the native layer make of the life cycle's arguments, in the words of the FMI
 * functions that pass them: 0 when the start time is finite (tx_start_refused), when the communication point
 * t is finite and the step h a finite number > 0 (tx_step_refused); else 1, the refusal sent with status to
 * sink(env, ...) ("fmi2SetupExperiment refused: ...", "doStep refused: ..."). */
int tx_start_refused(tx_sink sink, void *env, int status, double start_time);
int tx_step_refused(tx_sink sink, void *env, int status, double t, double h);

/* Python str.isspace() for one ASCII byte. */
int tx_isspace(char c);

#endif
