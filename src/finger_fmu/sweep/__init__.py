"""Design studies: parameter sweeps of the co-simulation (Finger.fmu + TorqueProfile.fmu) on Dask.

    study = load_study("study.toml", fmus)      # fmus = {"Finger": path, "TorqueProfile": path}
    run_study(study, fmus, "results.parquet")   # a LocalCluster, one worker process per core
    table = read_results("results.parquet")     # a pyarrow.Table, one row per case

Needs the 'sweep' extra (dask[distributed], pyarrow, fmpy).
"""

from .metrics import METRICS, metrics
from .run import client_for, run_study
from .store import read_results
from .study import Case, Study, load_study, model_variables, parse_study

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
