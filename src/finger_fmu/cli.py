"""`finger-fmu`: build the FMUs, animate a result, set up a host without Python, run a design study (a thin
command line)."""
import argparse
from pathlib import Path


def main(argv=None):
    ap = argparse.ArgumentParser(prog="finger-fmu", description="Three-joint prosthetic finger FMU tools")
    sub = ap.add_subparsers(dest="command", required=True)
    b = sub.add_parser("build", help="build Finger.fmu and TorqueProfile.fmu")
    b.add_argument("--dest", default="build", help="folder for the FMUs (default: build)")
    b.add_argument("--model-description", default="modeldescription",
                   help="folder for the shipped modelDescription files (default: modeldescription)")
    an = sub.add_parser("animate", help="VRML97, X3D, offline HTML viewer (X3DOM) and GIF of a result CSV")
    an.add_argument("result", type=Path, help="result CSV (finger_fmu.cosim.write_csv or `fmpy simulate`)")
    an.add_argument("--out", type=Path, help="folder for the files (default: the CSV's folder)")
    an.add_argument("--rate", type=float, default=50.0, help="keys per second of simulated time (default 50)")
    an.add_argument("--speed", type=float, default=1.0,
                    help="simulated seconds per second of play (default 1 = real time)")
    an.add_argument("--viewer-dir", type=Path,
                    help="folder with x3dom.js and x3dom.css, or with node_modules/x3dom "
                         "(default: $FINGER_FMU_X3DOM, else ./viewer after `npm ci --prefix viewer`)")
    he = sub.add_parser("host-env", help="the environment a C/C++ FMI host needs for these pythonfmu FMUs: "
                                         "print it as shell exports, or run COMMAND with it")
    he.add_argument("host_command", nargs=argparse.REMAINDER, metavar="COMMAND",
                    help="host program and its arguments (optional)")
    sw = sub.add_parser("sweep", help="run a design study (a parameter sweep of the co-simulation) on Dask")
    sw.add_argument("study", type=Path, help="study file (TOML)")
    where = sw.add_mutually_exclusive_group()
    where.add_argument("--scheduler", metavar="ADDRESS",
                       help="address of a running Dask scheduler, e.g. tcp://10.0.0.5:8786 (default: a local cluster)")
    where.add_argument("--workers", type=int, metavar="N",
                       help="worker processes of the local cluster (default: one per core)")
    sw.add_argument("--out", type=Path, help="results folder of Parquet parts (default: the study file's name with "
                                             ".parquet)")
    sw.add_argument("--fmus", type=Path, default=Path("build"),
                    help="folder with Finger.fmu and TorqueProfile.fmu (default: build)")
    sw.add_argument("--resume", action="store_true", help="continue the results in --out, skipping the cases it holds")
    a = ap.parse_args(argv)
    if a.command == "host-env":
        from .host_env import run_host, shell_exports

        if a.host_command:
            return run_host(a.host_command)
        print(shell_exports())
    elif a.command == "build":
        from .build import build_all

        for path in build_all(a.dest, a.model_description):
            print(path)
    elif a.command == "animate":
        from .animation import export_all
        from .cosim import read_csv

        out = a.out or a.result.parent
        for path in export_all(read_csv(a.result), out, rate=a.rate, speed=a.speed, viewer_dir=a.viewer_dir):
            print(path)
    elif a.command == "sweep":
        from .sweep import load_study, run_study

        fmus = {name: a.fmus / f"{name}.fmu" for name in ("Finger", "TorqueProfile")}
        out = a.out or a.study.with_suffix(".parquet")
        try:
            counts = run_study(load_study(a.study, fmus), fmus, out, scheduler=a.scheduler, workers=a.workers,
                               resume=a.resume)
        except (ValueError, FileExistsError) as e:
            sw.error(str(e))
        print(f"{out}: {counts['cases']} cases: {counts['skipped']} finished before, {counts['ran']} ran, "
              f"{counts['failed']} of them failed")


if __name__ == "__main__":
    main()
