/* Numbers and strings as text the way Python writes and reads them (repr of a float, float() of a string),
 * for the messages of the TorqueProfile model and of the native FMI layer, which the pythonfmu FMUs log in
 * the same words.  Independent of the C locale the host may have set (the decimal point is always '.').
 * No FMI here. */
#ifndef FL_TEXT_H
#define FL_TEXT_H

/* mingw-w64: its C99 printf and strtod (%zu, correctly rounded digits) instead of msvcrt's, in every
 * file that includes this header before any system header (all the native C files do) */
#ifndef __USE_MINGW_ANSI_STDIO
#define __USE_MINGW_ANSI_STDIO 1
#endif

#include <stddef.h>

#define FL_NUM 32 /* room for any number written by fl_repr or fl_fmt_g */

/* Python repr(float): shortest text that reads back to v ("0.05", "-1.0", "1e-05", "1e+16", "nan", "inf"). */
char *fl_repr(double v, char buf[FL_NUM]);

/* Python format(v, ".<prec>g"), which is C's %.<prec>g in the "C" locale. */
char *fl_fmt_g(double v, int prec, char buf[FL_NUM]);

/* Python float(s) of the n bytes at s (ASCII): surrounding whitespace, sign, digits with single underscores
 * between them, "inf", "infinity", "nan" in any case.  0 and *v, or -1 when Python raises ValueError. */
int fl_parse_float(const char *s, size_t n, double *v);

/* Characters (UTF-8 code points) of the n bytes at s, as Python's len(str). */
size_t fl_chars(const char *s, size_t n);

/* 1 when the n bytes at s are UTF-8 that Python decodes (no overlong forms, surrogates or code points
 * beyond U+10FFFF), else 0. */
int fl_utf8_valid(const char *s, size_t n);

/* torque_profile.shown(text, limit): the n bytes at s if they hold at most limit characters, else the
 * first limit characters and "... (N characters)"; into buf (size >= 4 limit + 32 bytes). */
char *fl_shown(const char *s, size_t n, size_t limit, char *buf, size_t size);

/* printf's format attribute (mingw: its C99 printf) for functions whose argument f is a format, v its values */
#if defined(__MINGW32__)
#define FL_PRINTF(f, v) __attribute__((format(gnu_printf, f, v)))
#elif defined(__GNUC__)
#define FL_PRINTF(f, v) __attribute__((format(printf, f, v)))
#else
#define FL_PRINTF(f, v)
#endif

/* The text of printf's fmt and its arguments, however long, handed to sink(env, status, text) (a model's
 * logger); nothing when sink is NULL or the format fails.  The models' messages (tq_model.c, ob_model.c). */
typedef void (*fl_sink)(void *env, int status, const char *text);
FL_PRINTF(4, 5) void fl_say(fl_sink sink, void *env, int status, const char *fmt, ...);

/* The checks of a parameter value, in the order of OB_POSITIVE .. (the Finger's table names them): > 0, >= 0,
 * finite, a whole number; a Boolean is not checked.  Every other value must also lie in [low, high]. */
enum { FL_CHECK_POSITIVE, FL_CHECK_NONNEGATIVE, FL_CHECK_FINITE, FL_CHECK_INTEGER, FL_CHECK_BOOLEAN };

/* The problem with the parameter name = v in the words of params.FingerParams.problems() ("m_O = -1.0 kg must
 * be > 0 (mass of the object)"; a range: "... is outside [0, 1e+08] N/m, the range <made_for> is made for
 * (...)"): 1 with the text in msg, or 0. */
int fl_problem(const char *name, double v, int check, double low, double high, const char *unit,
               const char *description, const char *made_for, char *msg, size_t size);

/* The problems of the n values par[0..n-1], problem(k, par[k], msg, size) saying each (1 and msg, or 0): their
 * number; each sent as "invalid parameter: <msg>" with status to sink(env, ...) if sink is given, and joined by
 * "; " into text (of size bytes) if text is given. */
typedef int (*fl_problem_of)(int k, double v, char *msg, size_t size);
int fl_problems(int n, const double *par, fl_problem_of problem, fl_sink sink, void *env, int status, char *text,
                size_t size);

/* Python str.isspace() for one ASCII byte. */
int fl_isspace(char c);

#endif
