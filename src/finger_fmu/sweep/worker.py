"""What runs on a Dask worker: the FMUs it was sent, its re-used co-simulation sessions, one case.

The client registers `ShipFMUs` (the .fmu bytes) as a worker plugin: the scheduler hands it to every
worker once, joining and restarted ones included, and the worker writes the files to its local
directory, so no shared file system is needed.  Each worker thread instantiates the FMUs once (a
cosim.Session) and re-uses them for all its cases (fmi2Reset between cases).
"""

from __future__ import annotations

import hashlib
import threading
import time
from pathlib import Path

from distributed import WorkerPlugin

from ..cosim import STATUS, Session
from .metrics import metrics

FATAL = 4  # fmi2Fatal: the instance is gone, a reset cannot bring it back

_FILES: dict = {}  # FMU set key -> {instance: path of its .fmu} on this worker
_LOCAL = threading.local()  # per thread: {FMU set key: cosim.Session}


def fmu_key(fmus: dict) -> str:
    """A hash of the FMU set {instance: bytes}."""
    h = hashlib.sha256()
    for name in sorted(fmus):
        h.update(name.encode() + b"\0" + hashlib.sha256(fmus[name]).digest())
    return h.hexdigest()[:16]


class ShipFMUs(WorkerPlugin):
    """Carries the FMU bytes {instance: bytes} to each worker and writes them to its local directory."""

    idempotent = True  # the name is the hash of the bytes: registered once per cluster

    def __init__(self, fmus: dict):
        self.fmus = fmus
        self.key = fmu_key(fmus)
        self.name = f"finger-fmu-{self.key}"

    def setup(self, worker):
        folder = Path(worker.local_directory) / self.name
        folder.mkdir(parents=True, exist_ok=True)
        for name, data in self.fmus.items():
            (folder / f"{name}.fmu").write_bytes(data)
        _FILES[self.key] = {name: folder / f"{name}.fmu" for name in self.fmus}


def _session(key: str) -> Session:
    sessions = _LOCAL.__dict__.setdefault("sessions", {})
    if key not in sessions:
        if key not in _FILES:
            raise RuntimeError(f"this worker has not received the FMUs {key} (ShipFMUs plugin)")
        # extracted into the worker's folder, where the FMUs are: Dask removes it when the worker closes, which
        # ends the worker process without closing its sessions
        folder = next(iter(_FILES[key].values())).parent
        sessions[key] = Session(_FILES[key], scratch=folder)
    return sessions[key]


def run_case(key: str, start_values: dict, stop_time: float, step_size: float, series=(), series_every=1) -> dict:
    """Co-simulate one case on this worker's session; its row: status, error, log, wall_s, metrics, series.

    A case the FMUs refuse (or any error of its run) gives status 'failed' and the error with the FMUs'
    messages; only a failure to load the FMUs raises (Dask then retries the case elsewhere).
    """
    session = _session(key)
    t0 = time.perf_counter()
    row: dict = {"status": "ok", "error": None}
    try:
        result = session.run(stop_time, step_size, start_values)
        row.update(metrics(result))
        if series:
            row.update({f"series.{n}": result[n][::series_every].tolist() for n in ("time",) + tuple(series)})
    except Exception as e:  # noqa: BLE001 - a failed case is a result: the study goes on
        row.update(status="failed", error=f"{type(e).__name__}: {e}")
        if getattr(e, "status", None) == FATAL:
            del _LOCAL.sessions[key]  # the next case instantiates afresh
    logged = [f"{name} [{STATUS[status]}] {text}" for name, status, text in session.log if status > 0]
    row["log"] = "\n".join(logged) or None
    row["wall_s"] = time.perf_counter() - t0
    return row
