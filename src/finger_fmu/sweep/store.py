"""A study's results: a folder of Parquet part files, one per batch of finished cases, read as one table.

Each part is written to a hidden temporary file, synced and renamed into place, so a study stopped at
any moment leaves only whole parts; `_study.json` holds the study (its text and fingerprint).  Parquet
readers skip names that start with '.' or '_': pyarrow.parquet.read_table(folder) reads the results.
"""

from __future__ import annotations

import json
import os
import time
import uuid
from pathlib import Path

import pyarrow as pa
import pyarrow.parquet as pq

from .metrics import METRICS

STUDY_FILE = "_study.json"
BASE_COLUMNS = (
    ("case_id", pa.string()),
    ("status", pa.string()),
    ("error", pa.string()),
    ("log", pa.string()),
    ("wall_s", pa.float64()),
)
ARROW_TYPES = {"Real": pa.float64(), "Integer": pa.int64(), "Boolean": pa.bool_(), "String": pa.string()}


def schema(study) -> pa.Schema:
    """The columns: case_id, status, error, log, wall_s, the varied parameters, METRICS, series.*."""
    series = [f"series.{n}" for n in ("time",) + study.series] if study.series else []
    return pa.schema(
        [pa.field(n, t) for n, t in BASE_COLUMNS]
        + [pa.field(c, ARROW_TYPES[kind]) for c, kind in study.columns.items()]
        + [pa.field(m, pa.float64()) for m, _, _ in METRICS]
        + [pa.field(s, pa.list_(pa.float64())) for s in series]
    )


def parts(out: Path) -> list:
    return sorted(Path(out).glob("part-*.parquet"))


def read_results(out, columns=None) -> pa.Table:
    """All finished cases of the results folder out (FileNotFoundError if none)."""
    if not parts(out):
        raise FileNotFoundError(f"{out} holds no finished cases")
    return pq.read_table(out, columns=columns)


class ResultStore:
    """The results folder of one study; add() rows, flushed as a part at least every flush_seconds."""

    def __init__(self, out, study, resume: bool = False, flush_seconds: float = 10.0, flush_rows: int = 500):
        self.out, self.schema = Path(out), schema(study)
        self.flush_seconds, self.flush_rows = flush_seconds, flush_rows
        info = self.out / STUDY_FILE
        if info.exists():
            if not resume:
                raise FileExistsError(
                    f"{self.out} holds results already: resume (--resume) to continue them, or choose another output"
                )
            if json.loads(info.read_text())["fingerprint"] != study.fingerprint:
                raise ValueError(
                    f"{self.out} holds the results of another study (its fixed parameters, scenario, "
                    "varied names or series differ): choose another output"
                )
        elif self.out.exists() and any(self.out.iterdir()):
            raise FileExistsError(f"{self.out} exists and is not the results folder of a study")
        else:
            self.out.mkdir(parents=True, exist_ok=True)
            self._write_atomic(
                STUDY_FILE,
                lambda f: f.write(
                    json.dumps({"fingerprint": study.fingerprint, "study": study.text}, indent=1).encode()
                ),
            )
        for tmp in self.out.glob(".tmp-*"):  # remains of a write that was interrupted
            tmp.unlink()
        self.finished = set(read_results(self.out, ["case_id"])["case_id"].to_pylist()) if parts(self.out) else set()
        self.pending: list = []
        self.last_flush = time.monotonic()

    def add(self, row: dict) -> None:
        """One finished case; writes a part when the batch is due."""
        self.pending.append(row)
        self.finished.add(row["case_id"])
        if len(self.pending) >= self.flush_rows or time.monotonic() - self.last_flush >= self.flush_seconds:
            self.flush()

    def flush(self) -> None:
        """Write the pending rows as one part (one row group)."""
        if self.pending:
            table = pa.Table.from_pylist(self.pending, schema=self.schema)
            self._write_atomic(
                f"part-{time.strftime('%Y%m%dT%H%M%S')}-{uuid.uuid4().hex[:8]}.parquet",
                lambda f: pq.write_table(table, f),
            )
            self.pending = []
        self.last_flush = time.monotonic()

    def _write_atomic(self, name: str, write) -> None:
        tmp = self.out / f".tmp-{uuid.uuid4().hex}"
        with open(tmp, "wb") as f:
            write(f)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, self.out / name)
