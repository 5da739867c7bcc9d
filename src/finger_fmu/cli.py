"""`finger-fmu`: build the FMUs (a thin command line; the work is in the modules)."""
import argparse


def main(argv=None):
    ap = argparse.ArgumentParser(prog="finger-fmu", description="Three-joint prosthetic finger FMU tools")
    sub = ap.add_subparsers(dest="command", required=True)
    b = sub.add_parser("build", help="build Finger.fmu and TorqueProfile.fmu")
    b.add_argument("--dest", default="build", help="folder for the FMUs (default: build)")
    b.add_argument("--model-description", default="modeldescription",
                   help="folder for the shipped modelDescription files (default: modeldescription)")
    a = ap.parse_args(argv)
    if a.command == "build":
        from .build import build_all

        for path in build_all(a.dest, a.model_description):
            print(path)


if __name__ == "__main__":
    main()
