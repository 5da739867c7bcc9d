"""finger-fmu: a three-joint prosthetic finger driven by a natural finger through string-tubes, as FMUs."""

__version__ = "0.1.0"  # the one source of the version (pyproject.toml, the FMUs, the documentation)
