"""What a process without its own Python (a C or C++ FMI host) needs to run the project's FMUs.

The FMUs are pythonfmu FMUs: their binary embeds the Python of the environment this package is
installed in, without linking it.  Such a host needs
  LD_PRELOAD   the shared libpython of that Python (the binary uses its C API; or the host dlopens
               it with RTLD_GLOBAL before loading the FMU),
  PYTHONHOME   that Python's installation (its standard library),
  PYTHONPATH   the site-packages holding numpy and pythonfmu.
"""

from __future__ import annotations

import os
import shlex
import site
import sys
import sysconfig
from pathlib import Path


def host_environment() -> dict:
    """The variables above for the running Python; ValueError if it has no shared libpython."""
    libdir, soname = sysconfig.get_config_var("LIBDIR"), sysconfig.get_config_var("INSTSONAME")
    libpython = Path(libdir or "", soname or "")
    if not soname or not libpython.is_file():
        raise ValueError(
            f"{sys.executable} has no shared libpython ({libpython}): a host without Python can "
            "only run these FMUs with a Python built with --enable-shared"
        )
    return {
        "LD_PRELOAD": str(libpython),
        "PYTHONHOME": sys.base_prefix,
        "PYTHONPATH": os.pathsep.join(site.getsitepackages()),
    }


def shell_exports() -> str:
    """`export NAME=value` lines, for `eval "$(finger-fmu host-env)"`."""
    return "\n".join(f"export {k}={shlex.quote(v)}" for k, v in host_environment().items())


def run_host(command: list) -> int:
    """Run a host program with the environment set (replaces this process on POSIX)."""
    env = dict(os.environ, **host_environment())
    os.execvpe(command[0], command, env)
