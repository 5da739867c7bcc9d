"""The command line's errors: one line on stderr, no traceback; exit code 2 for a usage error (the command line
or its files are wrong, e.g. a missing file, a step <= 0, an unknown variable name), 1 for a run that failed
(an FMU refused a call, a missing optional package)."""

from __future__ import annotations

import argparse
import functools
import math
import sys
from pathlib import Path

USAGE, FAILED = 2, 1  # exit codes

# optional packages -> the extra that installs them
EXTRAS = {
    "fmpy": "fmu",
    "pyarrow": "fmu",
    "matplotlib": "plot",
    "dask": "sweep",
    "distributed": "sweep",
    "tomli": "sweep",
    "libcosimpy": "ssp",
    "ecospy": "ssp",
    "vrml": "test",
    "x3d": "test",
}


class UsageError(Exception):
    """The command line or a file it names is wrong: exit code 2."""


class RunError(Exception):
    """The run itself failed (an FMU refused it): exit code 1."""


NUMERIC_OPTIONS = ("--step", "--stop", "--start-time", "--stop-time", "--rate", "--speed")


class Parser(argparse.ArgumentParser):
    """argparse with a mistake as one line ('prog: error: ...', exit code 2, the usage left to --help), and a
    negative number after an option taken as its value (--step -1e-3 is refused as a step, not as an option)."""

    def __init__(self, *args, doc: str | None = None, **kwargs):
        """doc: a script's docstring, whose first paragraph (its first sentence or more) becomes the description."""
        if doc is not None:
            kwargs["description"] = " ".join(doc.strip().split("\n\n")[0].split())
        super().__init__(*args, **kwargs)

    def error(self, message):
        self.exit(USAGE, f"{self.prog}: error: {message} (see --help)\n")

    merge_numbers = True  # False for a parser whose arguments are another program's command line

    def parse_known_args(self, args=None, namespace=None):
        args = list(sys.argv[1:] if args is None else args)
        if not self.merge_numbers:
            return super().parse_known_args(args, namespace)
        merged, i = [], 0
        while i < len(args):
            if args[i] in ("--", "host-env"):  # what follows is another program's command line
                merged += args[i:]
                break
            if args[i] in NUMERIC_OPTIONS and i + 1 < len(args) and _negative_number(args[i + 1]):
                merged.append(f"{args[i]}={args[i + 1]}")
                i += 2
            else:
                merged.append(args[i])
                i += 1
        return super().parse_known_args(merged, namespace)

    def parse_run(self, argv=None, names=("TorqueProfile", "Finger")) -> tuple:
        """(the parsed arguments, {name: FMU} of --fmus: built_fmus) of an example's run."""
        a = self.parse_args(argv)
        return a, built_fmus(a.fmus, names)

    def add_run_options(self, root: Path, out: str, fmus: str = "build/native", step=True, stop=True, figures=True):
        """The options of an example's run: --step (s) and --stop (s) unless False, --fmus (the folder with the
        FMUs), --out (the results folder), their defaults relative to the repository root, not the current
        folder, and with figures --no-figures.  fmus: "build/native" (the native C FMUs, which report every
        refusal and pass the torques' first derivatives) or "build" (the pythonfmu FMUs)."""
        if step:
            self.add_argument("--step", type=step_size, default=1e-3, help="communication step, s (default 1e-3)")
        if stop:
            self.add_argument("--stop", type=float, default=5.0, help="stop time, s (default 5)")
        build = "the native C FMUs" if fmus == "build/native" else "the pythonfmu FMUs"
        self.add_argument(
            "--fmus",
            type=Path,
            default=root / fmus,
            help=f"folder with the FMUs (default {fmus} of the repository: {build}; `python build_fmu.py` makes both)",
        )
        self.add_argument(
            "--out", type=Path, default=root / out, help=f"folder for the results (default {out} of the repository)"
        )
        if figures:
            self.add_argument("--no-figures", action="store_true", help="the results only: no figures, no animation")


def _negative_number(text: str) -> bool:
    try:
        return text.startswith("-") and math.isfinite(float(text)) or text in ("-inf", "-nan")
    except ValueError:
        return False


def missing_extra(e: ModuleNotFoundError) -> str | None:
    """What to install for an optional package (its extra, in the form for a clone and for an index), None for
    anything else."""
    top = (e.name or "").split(".")[0]
    if top not in EXTRAS:
        return None
    extra = EXTRAS[top]
    return (
        f"needs the optional package {top} of the '{extra}' extra: in the repository `.venv/bin/pip install "
        f"'.[{extra}]'` (or pip install 'finger-fmu[{extra}]')"
    )


SSP_TOOLS = "examples/co_sim/ssp_engines.py --ssp FILE (the project's master, fmpy's SSP support, libcosim, Ecos)"


def not_an_ssp(path: Path, wanted: str) -> None:
    """UsageError for an SSP (a .ssp archive with SystemStructure.ssd) given where wanted is asked for."""
    import zipfile

    if path.is_file() and zipfile.is_zipfile(path):
        with zipfile.ZipFile(path) as z:
            if "SystemStructure.ssd" in z.namelist():
                raise UsageError(f"{path}: an SSP, not {wanted}; an SSP runs in {SSP_TOOLS}")


def existing(path, what: str = "file") -> Path:
    """path as a Path if it exists; UsageError naming it otherwise."""
    path = Path(path)
    if what == "folder" and not path.is_dir():
        raise UsageError(f"{path}: no such folder")
    if what != "folder" and not path.is_file():
        raise UsageError(f"{path}: no such file" + (" (a folder)" if path.is_dir() else ""))
    return path


def built_fmus(folder, names=("TorqueProfile", "Finger")) -> dict:
    """{name: folder/name.fmu} of FMUs that build_fmu.py made; UsageError naming the missing folder or FMUs."""
    folder = Path(folder)
    not_an_ssp(folder, "a folder of FMUs (--fmus build/native)")
    fmus = {name: folder / f"{name}.fmu" for name in names}
    missing = [str(p) for p in fmus.values() if not p.is_file()]
    if missing:
        what = f"{folder}: no such folder" if not folder.is_dir() else f"missing {', '.join(missing)}"
        raise UsageError(f"{what}: run `python build_fmu.py` in the repository first, or pass --fmus FOLDER")
    return fmus


def step_size(text) -> float:
    """argparse type of a communication step (s): a finite number > 0."""
    try:
        value = float(text)
    except ValueError:
        raise UsageError(f"--step {text}: not a number") from None
    if not math.isfinite(value) or value <= 0:
        raise UsageError(f"--step {text}: the communication step must be a finite number > 0 s")
    return value


def check_run(stop: float, step: float) -> None:
    """The run a script's --stop (s) and --step (s) ask for: a stop time > 0 and a step no longer than it."""
    if not stop > 0:
        raise UsageError(f"--stop {stop:g}: the stop time must be > 0 s")
    if step > stop:
        raise UsageError(f"--step {step:g}: larger than the run (--stop {stop:g})")


COARSE_STEP = 1e-2  # s: above it the held torques move the paper scenario's joint angles by over 1e-2 rad


def warn_coarse(step: float, stream=None) -> None:
    """A warning on stderr for a communication step over COARSE_STEP (the step study's numbers)."""
    if step > COARSE_STEP:
        print(
            f"warning: a communication step of {step:g} s is coarse: the inputs are held over each step; in the "
            f"paper scenario the joint angles deviate by 1.5e-2 rad at 1e-2 s and by 1.4e-3 rad at the default "
            f"1e-3 s (docs/cli.md)",
            file=stream or sys.stderr,
        )


def one_line(prog: str):
    """Decorate a main(argv) -> exit code: UsageError, RunError and a missing optional package become one line
    '<prog>: error: ...' on stderr and exit code 2 or 1."""

    def decorate(main):
        @functools.wraps(main)
        def wrapped(*args, **kwargs):
            try:
                return main(*args, **kwargs) or 0
            except UsageError as e:
                print(f"{prog}: error: {e}", file=sys.stderr)
                return USAGE
            except RunError as e:
                print(f"{prog}: error: {e}", file=sys.stderr)
                return FAILED
            except ModuleNotFoundError as e:
                why = missing_extra(e)
                if why is None:
                    raise
                print(f"{prog}: error: {why}", file=sys.stderr)
                return FAILED
            except KeyboardInterrupt:
                print(f"{prog}: interrupted", file=sys.stderr)
                return 130

        return wrapped

    return decorate
