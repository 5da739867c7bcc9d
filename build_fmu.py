"""Build the project's FMUs into build/ from the installed finger_fmu package.

    python build_fmu.py [--dest build] [--model-description modeldescription]

Also writes the shipped modelDescription of each FMU into modeldescription/
(tests/test_model_description.py fails when the committed one differs).
"""
import argparse

from finger_fmu.build import build_all


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dest", default="build", help="folder for the .fmu files (default: build)")
    parser.add_argument("--model-description", default="modeldescription",
                        help="folder for the shipped modelDescription files (default: modeldescription)")
    args = parser.parse_args(argv)
    for path in build_all(args.dest, args.model_description):
        print(path)


if __name__ == "__main__":
    main()
