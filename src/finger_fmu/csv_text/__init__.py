"""ctypes binding of csv_text.c: the CSV text of a table of doubles, each number in its shortest form that reads
back as the same double (Ryu's digits, laid out as pyarrow's CSV writer lays them out).

The library is the extension module ``_csv_text`` built beside this file; it has no Python API and is loaded
by path.  It releases the GIL while it writes (ctypes does).
"""

from __future__ import annotations

import ctypes
from pathlib import Path
from typing import BinaryIO

import numpy as np

from ..clib import load

CHUNK_BYTES = 1 << 22  # the text buffer, reused for every chunk of rows: 4 MiB
_LIB = load(
    Path(__file__).parent,
    "_csv_text",
    "the CSV writer",
    {
        "csv_text_capacity": (ctypes.c_size_t, [ctypes.c_size_t, ctypes.c_size_t]),
        "csv_text_rows": (ctypes.c_size_t, [ctypes.c_void_p, ctypes.c_size_t, ctypes.c_size_t, ctypes.c_void_p]),
    },
)


def write_rows(x: np.ndarray, f: BinaryIO) -> None:
    """The rows of x (2-D, doubles) as CSV lines, numbers separated by commas, to the binary file f, in chunks
    of CHUNK_BYTES of text.  (A second thread writing one chunk while the next is formatted gained nothing
    measurable: the formatting is 90 % of the time.)"""
    x = np.ascontiguousarray(x, dtype=np.float64)
    rows, cols = x.shape
    if rows == 0 or cols == 0:
        return
    step = max(1, CHUNK_BYTES // _LIB.csv_text_capacity(1, cols))
    text = np.empty(_LIB.csv_text_capacity(min(step, rows), cols), dtype=np.uint8)
    for i in range(0, rows, step):
        part = x[i : i + step]
        # the ignore: numpy's stubs declare ndarray.__buffer__ only for Python >= 3.12, yet an array is a buffer
        f.write(text[: _LIB.csv_text_rows(part.ctypes.data, len(part), cols, text.ctypes.data)])  # type: ignore[call-overload]
