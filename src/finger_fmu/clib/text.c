/* Python-compatible number formatting and parsing, and the messages made with them (see text.h). */
#include "text.h" /* first: it selects mingw's C99 stdio */

#include <locale.h>
#include <stdarg.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The decimal point printf and strtod use in the host's current locale. */
static char locale_point(void)
{
    const struct lconv *lc = localeconv();
    return lc && lc->decimal_point && lc->decimal_point[0] ? lc->decimal_point[0] : '.';
}

char *tx_repr(double v, char buf[TX_NUM])
{
    if (isnan(v)) return strcpy(buf, "nan");
    if (isinf(v)) return strcpy(buf, v > 0.0 ? "inf" : "-inf");
    char e[40], digits[20];
    for (int p = 0; p < 17; p++) { /* the fewest significant digits that read back to v */
        snprintf(e, sizeof e, "%.*e", p, v);
        if (strtod(e, NULL) == v) break;
    }
    const char *c = e;
    char *out = buf;
    if (*c == '-') *out++ = *c++;
    int nd = 0;
    for (; *c && *c != 'e'; c++)
        if (*c >= '0' && *c <= '9') digits[nd++] = *c;
    const int exp10 = atoi(c + 1);
    while (nd > 1 && digits[nd - 1] == '0') nd--;
    if (exp10 >= -4 && exp10 < 16) { /* Python's repr: positional notation in this range */
        if (exp10 < 0) {
            *out++ = '0', *out++ = '.';
            for (int i = 0; i < -exp10 - 1; i++) *out++ = '0';
            for (int i = 0; i < nd; i++) *out++ = digits[i];
        } else {
            for (int i = 0; i <= exp10; i++) *out++ = i < nd ? digits[i] : '0';
            *out++ = '.';
            if (nd > exp10 + 1)
                for (int i = exp10 + 1; i < nd; i++) *out++ = digits[i];
            else
                *out++ = '0';
        }
        *out = '\0';
    } else {
        *out++ = digits[0];
        if (nd > 1) {
            *out++ = '.';
            for (int i = 1; i < nd; i++) *out++ = digits[i];
        }
        const int magnitude = abs(exp10); /* at least two digits, as Python */
        *out++ = 'e', *out++ = exp10 < 0 ? '-' : '+';
        if (magnitude >= 100) *out++ = (char)('0' + magnitude / 100);
        *out++ = (char)('0' + magnitude / 10 % 10), *out++ = (char)('0' + magnitude % 10), *out = '\0';
    }
    return buf;
}

char *tx_fmt_g(double v, int prec, char buf[TX_NUM])
{
    if (isnan(v)) return strcpy(buf, "nan");
    snprintf(buf, TX_NUM, "%.*g", prec, v);
    const char point = locale_point();
    for (char *c = buf; *c; c++)
        if (*c == point) *c = '.';
    return buf;
}

int tx_isspace(char c) { return c == ' ' || (c >= '\t' && c <= '\r') || (c >= '\x1c' && c <= '\x1f'); }

static int is_digit(char c) { return c >= '0' && c <= '9'; }

/* the whitespace float() strips: str.isspace() without the separators \x1c .. \x1f */
static int float_space(char c) { return c == ' ' || (c >= '\t' && c <= '\r'); }

/* Python's digitpart, digit (["_"] digit)*, at s[0..n): the bytes it covers (0: none); its digits
 * are appended to out at *k. */
static size_t digit_part(const char *s, size_t n, char *out, size_t *k)
{
    size_t i = 0;
    while (i < n && is_digit(s[i])) {
        out[(*k)++] = s[i++];
        if (i + 1 < n && s[i] == '_' && is_digit(s[i + 1])) i++;
    }
    return i;
}

static int equals_nocase(const char *s, size_t n, const char *word)
{
    size_t i = 0;
    for (; i < n && word[i]; i++)
        if ((s[i] | 0x20) != word[i]) return 0;
    return i == n && word[i] == '\0';
}

int tx_parse_float(const char *s, size_t n, double *v)
{
    size_t a = 0, b = n;
    while (a < b && float_space(s[a])) a++;
    while (b > a && float_space(s[b - 1])) b--;
    int neg = 0;
    if (a < b && (s[a] == '+' || s[a] == '-')) neg = s[a++] == '-';
    const char *t = s + a;
    const size_t m = b - a;
    if (equals_nocase(t, m, "inf") || equals_nocase(t, m, "infinity")) {
        *v = neg ? -INFINITY : INFINITY;
        return 0;
    }
    if (equals_nocase(t, m, "nan")) {
        *v = NAN;
        return 0;
    }
    char *clean = malloc(m + 3); /* sign, the digits and marks of t, terminator */
    if (!clean) return -1;
    size_t k = 0, i = 0;
    clean[k++] = neg ? '-' : '+';
    const size_t int_digits = digit_part(t, m, clean, &k);
    i += int_digits;
    size_t frac_digits = 0;
    if (i < m && t[i] == '.') {
        clean[k++] = locale_point();
        i++;
        frac_digits = digit_part(t + i, m - i, clean, &k);
        i += frac_digits;
    }
    int ok = int_digits + frac_digits > 0;
    if (ok && i < m && (t[i] == 'e' || t[i] == 'E')) {
        clean[k++] = 'e';
        i++;
        if (i < m && (t[i] == '+' || t[i] == '-')) clean[k++] = t[i++];
        const size_t exp_digits = digit_part(t + i, m - i, clean, &k);
        ok = exp_digits > 0;
        i += exp_digits;
    }
    ok = ok && i == m;
    clean[k] = '\0';
    if (ok) {
        char *end;
        *v = strtod(clean, &end);
        ok = *end == '\0';
    }
    free(clean);
    return ok ? 0 : -1;
}

size_t tx_chars(const char *s, size_t n)
{
    size_t k = 0;
    for (size_t i = 0; i < n; i++) k += ((unsigned char)s[i] & 0xC0) != 0x80; /* not a continuation byte */
    return k;
}

int tx_utf8_valid(const char *s, size_t n)
{
    const unsigned char *b = (const unsigned char *)s;
    for (size_t i = 0; i < n;) {
        const unsigned c = b[i];
        size_t len;
        unsigned lo = 0x80, hi = 0xBF; /* the range of the second byte */
        if (c < 0x80)
            len = 1;
        else if (c >= 0xC2 && c <= 0xDF)
            len = 2;
        else if (c >= 0xE0 && c <= 0xEF)
            len = 3, lo = c == 0xE0 ? 0xA0 : 0x80, hi = c == 0xED ? 0x9F : 0xBF;
        else if (c >= 0xF0 && c <= 0xF4)
            len = 4, lo = c == 0xF0 ? 0x90 : 0x80, hi = c == 0xF4 ? 0x8F : 0xBF;
        else
            return 0;
        if (len > n - i) return 0;
        for (size_t k = 1; k < len; k++)
            if (b[i + k] < (k == 1 ? lo : 0x80) || b[i + k] > (k == 1 ? hi : 0xBF)) return 0;
        i += len;
    }
    return 1;
}

char *tx_shown(const char *s, size_t n, size_t limit, char *buf, size_t size)
{
    const size_t chars = tx_chars(s, n);
    size_t end = n;
    if (chars > limit) { /* the byte where character limit + 1 starts */
        size_t k = 0;
        for (end = 0; end < n; end++)
            if (((unsigned char)s[end] & 0xC0) != 0x80 && k++ == limit) break;
    }
    if (end + 32 > size) end = size > 32 ? size - 32 : 0; /* malformed UTF-8 (continuation bytes) is cut */
    memcpy(buf, s, end);
    if (chars > limit)
        snprintf(buf + end, size - end, "... (%zu characters)", chars);
    else
        buf[end] = '\0';
    return buf;
}

void tx_say(tx_sink sink, void *env, int status, const char *fmt, ...)
{
    char small[1024], *text = small;
    va_list ap;
    va_start(ap, fmt);
    const int n = vsnprintf(small, sizeof small, fmt, ap);
    va_end(ap);
    if (n < 0 || !sink) return;
    if ((size_t)n >= sizeof small && (text = malloc((size_t)n + 1)) != NULL) {
        va_start(ap, fmt);
        vsnprintf(text, (size_t)n + 1, fmt, ap);
        va_end(ap);
    }
    sink(env, status, text ? text : small);
    if (text != small) free(text);
}

int tx_problem(const char *name, double v, int check, double low, double high, const char *unit,
               const char *description, const char *made_for, char *msg, size_t size)
{
    char a[TX_NUM], lo[TX_NUM], hi[TX_NUM];
    if (check == TX_CHECK_BOOLEAN) return 0;
    tx_repr(v, a);
    if (!isfinite(v))
        snprintf(msg, size, "%s = %s is not a finite number", name, a);
    else if (check == TX_CHECK_POSITIVE && v <= 0.0)
        snprintf(msg, size, "%s = %s %s must be > 0 (%s)", name, a, unit, description);
    else if (check == TX_CHECK_NONNEGATIVE && v < 0.0)
        snprintf(msg, size, "%s = %s %s must be >= 0 (%s)", name, a, unit, description);
    else if (!(low <= v && v <= high))
        snprintf(msg, size, "%s = %s %s is outside [%s, %s] %s, the range %s is made for (%s)", name, a, unit,
                 tx_fmt_g(low, 6, lo), tx_fmt_g(high, 6, hi), unit, made_for, description);
    else if (check == TX_CHECK_INTEGER && v != floor(v))
        snprintf(msg, size, "%s = %s must be a whole number (%s)", name, a, description);
    else
        return 0;
    return 1;
}

int tx_problems(int n, const double *par, tx_problem_of problem, tx_sink sink, void *env, int status, char *text,
                size_t size)
{
    char msg[800];
    int count = 0;
    if (text) text[0] = '\0';
    for (int k = 0; k < n; k++)
        if (problem(k, par[k], msg, sizeof msg)) {
            if (sink) tx_say(sink, env, status, "invalid parameter: %s", msg);
            if (text) {
                const size_t used = strlen(text);
                snprintf(text + used, size - used, "%s%s", count ? "; " : "", msg);
            }
            count++;
        }
    return count;
}

int tx_start_refused(tx_sink sink, void *env, int status, double start_time)
{
    char a[TX_NUM];
    if (isfinite(start_time)) return 0;
    tx_say(sink, env, status, "fmi2SetupExperiment refused: the start time %s must be a finite number",
           tx_repr(start_time, a));
    return 1;
}

int tx_step_refused(tx_sink sink, void *env, int status, double t, double h)
{
    char a[TX_NUM];
    if (!isfinite(t))
        tx_say(sink, env, status,
               "doStep refused: the communication point %s is not a finite number; the outputs are "
               "kept",
               tx_repr(t, a));
    else if (!(isfinite(h) && h > 0.0))
        tx_say(sink, env, status, "doStep refused: communication step size %s must be a finite number > 0",
               tx_repr(h, a));
    else
        return 0;
    return 1;
}
