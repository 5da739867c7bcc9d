/* The CSV text of a table of doubles: each number in its shortest form that reads back as the same double.

   The digits are Ryu's (Ulf Adams 2018, vendored unchanged in ryu/: the shortest decimal in the double's
   rounding interval, the nearest one where several are shortest).  The layout is that of pyarrow's CSV
   writer (double-conversion's ToShortest with the decimal range [1e-6, 1e10)), so the files are the same
   bytes as before:
     fixed notation for a decimal exponent k in [-6, 10): 0.0000015, 123, 12345.678;
     otherwise exponential, sign always, no padding: 1e-7, 1.5e+10, 5e-324;
     -0, inf, -inf, nan (any NaN, no sign).
   Rows end in '\n'; no quoting (numbers hold no comma).  Used through ctypes (csv_text/__init__.py). */
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "ryu/d2s.c" /* for its d2d and d2d_small_int (static): the shortest digits, not Ryu's layout */

#include "export.h" /* FF_API */

/* The longest text of one number: "-1.2345678901234567e-308". */
#define CSV_TEXT_MAX 24

/* The n decimal digits of m (n = decimalLength17(m)) written at out[0..n-1], two at a time. */
static void put_digits(uint64_t m, uint32_t n, char *out)
{
    char *p = out + n;
    while (m >= 100) {
        const uint32_t r = (uint32_t)(m % 100);
        m /= 100;
        p -= 2;
        memcpy(p, DIGIT_TABLE + 2 * r, 2);
    }
    if (m >= 10) {
        p -= 2;
        memcpy(p, DIGIT_TABLE + 2 * m, 2);
    } else {
        *--p = (char)('0' + m);
    }
}

/* x's text at out (at most CSV_TEXT_MAX bytes, no terminator); returns its length. */
static int format_double(double x, char *out)
{
    const uint64_t bits = double_to_bits(x);
    const int sign = (int)(bits >> 63);
    const uint64_t mantissa = bits & ((1ull << DOUBLE_MANTISSA_BITS) - 1);
    const uint32_t exponent = (uint32_t)((bits >> DOUBLE_MANTISSA_BITS) & 0x7ffu);
    char *p = out;
    if (exponent == 0x7ffu) {
        if (mantissa) {
            memcpy(out, "nan", 3);
            return 3;
        }
        if (sign) *p++ = '-';
        memcpy(p, "inf", 3);
        return (int)(p - out) + 3;
    }
    if (sign) *p++ = '-';
    if (exponent == 0 && mantissa == 0) {
        *p++ = '0';
        return (int)(p - out);
    }
    floating_decimal_64 v;
    if (d2d_small_int(mantissa, exponent, &v)) {
        while (v.mantissa % 10 == 0) { /* an integer's trailing zeros go into the exponent */
            v.mantissa /= 10;
            ++v.exponent;
        }
    } else {
        v = d2d(mantissa, exponent);
    }
    const uint32_t n = decimalLength17(v.mantissa);
    const int k = v.exponent + (int)n - 1; /* x = d.ddd × 10^k */
    if (k >= -6 && k < 10) {
        if (v.exponent >= 0) { /* an integer: the digits and the zeros */
            put_digits(v.mantissa, n, p);
            p += n;
            memset(p, '0', (size_t)v.exponent);
            p += v.exponent;
        } else if (k >= 0) { /* the point inside the digits */
            put_digits(v.mantissa, n, p + 1);
            memmove(p, p + 1, (size_t)k + 1);
            p[k + 1] = '.';
            p += n + 1;
        } else { /* 0.000ddd */
            const int zeros = -k - 1;
            memcpy(p, "0.", 2);
            memset(p + 2, '0', (size_t)zeros);
            p += 2 + zeros;
            put_digits(v.mantissa, n, p);
            p += n;
        }
        return (int)(p - out);
    }
    put_digits(v.mantissa, n, p + 1); /* d.ddde±k */
    p[0] = p[1];
    if (n > 1) {
        p[1] = '.';
        p += n + 1;
    } else {
        p += 1;
    }
    *p++ = 'e';
    *p++ = k < 0 ? '-' : '+';
    const int a = k < 0 ? -k : k;
    if (a >= 100) *p++ = (char)('0' + a / 100);
    if (a >= 10) *p++ = (char)('0' + a / 10 % 10);
    *p++ = (char)('0' + a % 10);
    return (int)(p - out);
}

/* The bytes n_rows rows of n_cols numbers take at most. */
FF_API size_t csv_text_capacity(size_t n_rows, size_t n_cols) { return n_rows * n_cols * (CSV_TEXT_MAX + 1); }

/* The rows of x (row-major, n_rows × n_cols) as CSV lines into out, which holds csv_text_capacity(n_rows,
   n_cols) bytes; returns the bytes written.  Holds no lock and no state: parts of a table can be written
   at once from several threads. */
FF_API size_t csv_text_rows(const double *x, size_t n_rows, size_t n_cols, char *out)
{
    char *p = out;
    for (size_t i = 0; i < n_rows; ++i) {
        const double *row = x + i * n_cols;
        for (size_t j = 0; j < n_cols; ++j) {
            p += format_double(row[j], p);
            *p++ = ',';
        }
        if (n_cols) p[-1] = '\n';
    }
    return (size_t)(p - out);
}
