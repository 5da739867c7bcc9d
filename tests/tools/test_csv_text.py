"""The result CSV writer (finger_fmu.csv_text, Ryu's digits): the same bytes as pyarrow's CSV writer, and every
number reads back as the same double, over doubles of every kind a formatter could get wrong."""

import io

import numpy as np
import pytest

from finger_fmu import results
from finger_fmu.csv_text import write_rows

pa = pytest.importorskip("pyarrow")
pacsv = pytest.importorskip("pyarrow.csv")


def _pyarrow_rows(x):
    sink = pa.BufferOutputStream()
    pacsv.write_csv(
        pa.table({str(j): x[:, j] for j in range(x.shape[1])}), sink, pacsv.WriteOptions(include_header=False)
    )
    return sink.getvalue().to_pybytes()


def _rows(x):
    f = io.BytesIO()
    write_rows(x, f)
    return f.getvalue()


def _hard_doubles(rng):
    """Doubles by kind: random bit patterns (every exponent, subnormals, NaNs with payloads), decimals of few
    digits, integers about 2^53, powers of two (the asymmetric rounding interval), and each end of the fixed
    notation's range [1e-6, 1e10) with its neighbours."""
    n = 200_000
    bits = rng.integers(0, 2**64, size=n, dtype=np.uint64, endpoint=False).view(np.float64)
    decimals = np.round(rng.standard_normal(n) * 1e6) / 10.0 ** rng.integers(0, 12, n)
    integers = rng.integers(-(2**54), 2**54, n).astype(float)
    with np.errstate(over="ignore"):  # some overflow to infinities: kept, they are doubles too
        scaled = rng.standard_normal(n) * 10.0 ** rng.integers(-320, 309, n)
    powers = np.ldexp(1.0, np.arange(-1074, 1024))
    ends = np.array([1e-6, 1e-7, 1e10, 1e9, 9.999999999999999e9, 0.1, 1e21, 1e22, 1e23, 2.0**53, 2.0**63])
    ends = np.concatenate([np.nextafter(ends, 0), ends, np.nextafter(ends, np.inf)])
    special = np.array([0.0, -0.0, np.inf, -np.inf, np.nan, -np.nan, 5e-324, 1.7976931348623157e308])
    every = np.concatenate([bits, decimals, integers, scaled, powers, -powers, ends, -ends, special])
    return every[: len(every) // 8 * 8].reshape(-1, 8)


def test_same_bytes_as_pyarrow_and_exact():
    x = _hard_doubles(np.random.default_rng(2026))
    text = _rows(x)
    assert text == _pyarrow_rows(x)
    back = np.array([float(s) for s in text.replace(b"\n", b",").rstrip(b",").split(b",")]).reshape(x.shape)
    same = (back.view(np.uint64) == x.view(np.uint64)) | (np.isnan(back) & np.isnan(x))
    assert same.all()
    shortest = [
        len(repr(float(v)).replace("-", "").split("e")[0].replace(".", "").strip("0"))
        for v in x.ravel()[:20000]
        if np.isfinite(v) and v != 0
    ]
    ours = [
        len(s.lstrip(b"-").split(b"e")[0].replace(b".", b"").strip(b"0"))
        for s, v in zip(text.replace(b"\n", b",").split(b","), x.ravel()[:20000])
        if np.isfinite(v) and v != 0
    ]
    assert ours == shortest  # as short as Python's repr (David Gay's shortest), digit for digit count


def test_write_csv_of_any_layout(tmp_path):
    """Packed results are written from a view, anything else (strided rows, other field types) from a copy:
    the same bytes either way; a quote in a name is doubled, as pyarrow quotes it."""
    rng = np.random.default_rng(7)
    names = ["time", 'a "quoted", name', "K_S[1,1]"]
    packed = np.zeros(40, dtype=[(n, float) for n in names])
    for n in names:
        packed[n] = rng.standard_normal(40)
    mixed = np.zeros(20, dtype=[(names[0], float), (names[1], np.float32), (names[2], np.int32)])
    for n in names:
        mixed[n] = packed[n][::2]
    for result in (packed, packed[::2], mixed, packed[:0]):
        results.write_csv(result, tmp_path / "r.csv")
        table = pa.table({n: np.asarray(result[n], dtype=float) for n in names})
        pacsv.write_csv(table, str(tmp_path / "writer.csv"))
        assert (tmp_path / "r.csv").read_bytes() == (tmp_path / "writer.csv").read_bytes()
