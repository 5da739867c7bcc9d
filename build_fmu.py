"""Build the project's FMUs into build/ from the installed finger_fmu package.

    python build_fmu.py [--dest build] [--model-description modeldescription] [--native-only]

Also writes the shipped modelDescription of each FMU into modeldescription/
(tests/fmi/test_model_description.py fails when the committed one differs); --native-only builds the native FMUs
and their SSPs alone, without pythonfmu.
Same as `finger-fmu build --model-description <this folder>/modeldescription` (without the option `finger-fmu
build` writes no modelDescription files).
"""

import sys
from pathlib import Path

from finger_fmu.cli import main

if __name__ == "__main__":
    # the shipped modelDescriptions go beside this script, wherever it is run from
    default = (
        []
        if "--model-description" in sys.argv
        else ["--model-description", str(Path(__file__).parent / "modeldescription")]
    )
    raise SystemExit(main(["build", *default, *sys.argv[1:]]))
