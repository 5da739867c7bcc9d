"""Design studies: parameter sweeps of the co-simulation (Finger.fmu + TorqueProfile.fmu) on Dask.

    study = load_study("study.toml", fmus)      # fmus = {"Finger": path, "TorqueProfile": path}
    run_study(study, fmus, "results.parquet")   # a LocalCluster, one worker process per core
    table = read_results("results.parquet")     # a pyarrow.Table, one row per case

Needs the 'sweep' extra (dask[distributed], pyarrow, fmpy).
"""

import importlib

# each name from its module, imported at first use: finger_fmu.sweep.example can be imported without the extra
_MODULES = {
    "METRICS": "metrics",
    "metrics": "metrics",
    "client_for": "run",
    "run_study": "run",
    "read_results": "store",
    "Case": "study",
    "Study": "study",
    "load_study": "study",
    "model_variables": "study",
    "parse_study": "study",
}

__all__ = [
    "METRICS",
    "Case",
    "Study",
    "client_for",
    "load_study",
    "metrics",
    "model_variables",
    "parse_study",
    "read_results",
    "run_study",
]


def __getattr__(name: str):
    if name not in _MODULES:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(f".{_MODULES[name]}", __name__), name)
