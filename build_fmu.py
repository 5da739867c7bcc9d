"""Build the project's FMUs into build/ from the installed finger_fmu package.

    python build_fmu.py [--dest build] [--model-description modeldescription]

Also writes the shipped modelDescription of each FMU into modeldescription/
(tests/test_model_description.py fails when the committed one differs).
Same as `finger-fmu build`.
"""
import sys

from finger_fmu.cli import main

if __name__ == "__main__":
    main(["build", *sys.argv[1:]])
