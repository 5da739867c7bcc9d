"""The command line of a study script (examples/sweep/*.py): run its TOML on Dask, resuming, then plot it.

    main = study_script(__file__, STUDY, figure, __doc__)   # the script's main(argv=None) -> exit code

Options --fmus (default build of the repository), --out (default results/sweep of the repository),
--scheduler ADDRESS | --workers N; the results go to OUT/<study name>.parquet and the figure to OUT/<script
name>.png (one figure of one or more studies); mistakes raise errors.UsageError, failed cases errors.RunError.
"""

from __future__ import annotations

from pathlib import Path

from ..errors import Parser, RunError, UsageError, one_line


def study_script(script: str, study, figure, doc: str):
    """The main(argv=None) of the study script at path script (in examples/sweep/ of the repository): mistakes
    and a missing extra as one line (errors.one_line); study_main with the script's name and docstring."""
    prog = Path(script).name
    root = Path(script).resolve().parents[2]
    return one_line(prog)(lambda argv=None: study_main(prog, root, study, figure, doc, argv))


def study_main(prog: str, root: Path, study, figure, doc: str, argv=None) -> None:
    """Parse argv, run `study` (a TOML file, or a sequence of them on one cluster) with resume, print the counts
    and save figure(results table, ...), one table per study, as OUT/<the script's name>.png; the default folders
    are root's build/ and results/sweep/."""
    from ..plots import pyplot
    from .run import client_for, run_study
    from .store import read_results
    from .study import load_study

    studies = [Path(study)] if isinstance(study, (str, Path)) else [Path(s) for s in study]
    ap = Parser(prog=prog, doc=doc)
    ap.add_run_options(root, "results/sweep", fmus="build", step=False, stop=False, figures=False)
    where = ap.add_mutually_exclusive_group()
    where.add_argument("--scheduler", help="address of a running Dask scheduler (default: a local cluster)")
    where.add_argument("--workers", type=int, help="worker processes of the local cluster (default: one per core)")
    a, fmus = ap.parse_run(argv, ("Finger", "TorqueProfile"))
    tables: list = []
    failed: dict[str, int] = {}  # the first line of a failed case's error: cases, over all the studies
    with client_for(a.scheduler, a.workers) as client:
        for path in studies:
            results = a.out / path.with_suffix(".parquet").name
            try:
                counts = run_study(load_study(path, fmus), fmus, results, client=client, resume=True)
            except (ValueError, FileExistsError) as e:
                raise UsageError(str(e)) from None
            print(
                f"{counts['cases']} cases: {counts['skipped']} finished before, {counts['ran']} ran, "
                f"{counts['failed']} failed"
            )
            for why, n in counts["why"].items():
                failed[why] = failed.get(why, 0) + n
            print(f"results: {results}")
            tables.append(read_results(results))
    fig = figure(*tables)
    png = a.out / Path(prog).with_suffix(".png").name
    fig.savefig(png, dpi=120)
    pyplot().close(fig)
    print(f"figure:  {png}")
    if failed:
        raise RunError("cases failed: " + "; ".join(f"{n}: {why}" for why, n in failed.items()))
