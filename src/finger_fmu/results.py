"""Result files: a result (a structured array: time, then one double column per variable, as cosim.Session.run
and `finger-fmu simulate` make it) written to and read from CSV or Parquet, exactly (every double reads back
bit for bit).

The CSV is fmpy's layout (a header of the quoted variable names, then one row per time) with the numbers in
their shortest round-trip form (csv_text, in C); the Parquet file has one double column per variable.  Reading, and
writing Parquet, need pyarrow (the 'fmu' extra).
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

_INDEX = re.compile(r"\[(\d+(?:[,;]\d+)*)\]$")  # the index of an FMI structured name, ',' or fmpy_name's ';'


def fmpy_name(name: str) -> str:
    """name with the commas of its index written as ';' (r_A[1;2] for r_A[1,2]): fmpy's read_csv splits a header
    at every comma, quoted or not."""
    return _INDEX.sub(lambda m: "[" + m[1].replace(",", ";") + "]", name)


def fmi_name(name: str) -> str:
    """The FMI name of a column named as fmpy_name writes it (any other name as it is)."""
    return _INDEX.sub(lambda m: "[" + m[1].replace(";", ",") + "]", name)


def write_csv(result: np.ndarray, path: Path, fmpy_names: bool = False) -> None:
    """The result as CSV with a header of the quoted variable names, as fmpy writes it (with fmpy_names, as
    fmpy_name writes them, for fmpy's read_csv): every number in its shortest form that reads back as the same
    double (csv_text: Ryu's digits, the same bytes as pyarrow's CSV writer makes of the table; 0.03 s for the
    paper scenario, benchmarks/bench_results.py)."""
    from numpy.lib.recfunctions import structured_to_unstructured

    from .csv_text import write_rows

    names = result.dtype.names
    assert names is not None  # a structured array
    shown = [fmpy_name(n) for n in names] if fmpy_names else names
    header = ",".join('"' + n.replace('"', '""') + '"' for n in shown) + "\n"
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "wb") as f:
        f.write(header.encode())
        write_rows(structured_to_unstructured(result, dtype=np.float64), f)  # a view where it can


def read_csv(path: Path) -> np.ndarray:
    """A result CSV of write_csv or of `fmpy simulate` as a structured array with the FMI names (names may
    contain commas; fmpy_name's are read as their FMI names).  Every column is read as doubles (a column of "0"
    and "-0" left to pyarrow's inference would become integers and lose the sign of zero)."""
    import csv

    import pyarrow as pa
    import pyarrow.csv as pacsv

    with open(path, newline="") as f:
        names = next(csv.reader(f), [])
    doubles = pacsv.ConvertOptions(column_types={n: pa.float64() for n in names})
    table = pacsv.read_csv(str(path), convert_options=doubles)
    return _structured(table.rename_columns([fmi_name(n) for n in table.column_names]))


def write_parquet(result: np.ndarray, path: Path) -> None:
    """The result as a Parquet file, one double column per variable, exact (snappy, no dictionary: 0.01-0.02 s and
    3.7 MB for the paper scenario)."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    path.parent.mkdir(parents=True, exist_ok=True)
    names = result.dtype.names
    assert names is not None  # a structured array
    pq.write_table(
        pa.table({n: np.ascontiguousarray(result[n], dtype=float) for n in names}), str(path), use_dictionary=False
    )


def read_parquet(path: Path) -> np.ndarray:
    """A result of write_parquet as a structured array."""
    import pyarrow.parquet as pq

    return _structured(pq.read_table(str(path)))


def write_result(result: np.ndarray, path: Path, fmpy_names: bool = False) -> None:
    """write_parquet for a path ending in .parquet, write_csv (with fmpy_names) otherwise."""
    if Path(path).suffix == ".parquet":
        write_parquet(result, Path(path))
    else:
        write_csv(result, Path(path), fmpy_names)


def read_result(path: Path) -> np.ndarray:
    """read_parquet for a path ending in .parquet, read_csv otherwise."""
    return (read_parquet if Path(path).suffix == ".parquet" else read_csv)(Path(path))


def _structured(table) -> np.ndarray:
    """A pyarrow table of numbers as a structured array of doubles, one field per column."""
    result = np.zeros(table.num_rows, dtype=[(n, float) for n in table.column_names])
    for n in table.column_names:
        result[n] = table.column(n).to_numpy().astype(float)
    return result
