"""All animation files of a result in one folder, and where X3DOM comes from."""

from __future__ import annotations

import os
import shutil
import warnings
from pathlib import Path

from ..models.finger.tables import FingerParams
from .html import X3DOM_FILES, html
from .keys import sample
from .scene import build
from .video import write_gif
from .vrml import vrml
from .x3d import x3d

X3DOM_ENV = "FINGER_FMU_X3DOM"


class X3domMissing(UserWarning):
    """finger.html was written without x3dom.js and x3dom.css beside it."""


def find_x3dom(viewer_dir=None) -> Path:
    """The folder holding x3dom.js and x3dom.css.

    Looks in the first of: viewer_dir, $FINGER_FMU_X3DOM, ./viewer (the repository's npm project,
    relative to the working directory); each may be the x3dom package folder itself or a folder
    with node_modules/x3dom.  Raises FileNotFoundError saying how to get it.
    """
    where = Path(viewer_dir or os.environ.get(X3DOM_ENV) or Path.cwd() / "viewer")
    for folder in (where, where / "node_modules" / "x3dom"):
        if all((folder / f).is_file() for f in X3DOM_FILES):
            return folder
    raise FileNotFoundError(
        f"X3DOM not found in {where} (nor in its node_modules/x3dom): run `npm ci --prefix viewer` "
        f"in the repository, or give the folder with --viewer-dir or ${X3DOM_ENV}"
    )


def export_all(
    result, out_dir, params: FingerParams | None = None, rate: float = 50.0, speed: float = 1.0, viewer_dir=None
) -> list:
    """Write finger.wrl, finger.x3d, finger.html with x3dom.js and x3dom.css, and finger.gif into out_dir.

    result: structured array or mapping, column name -> array (see keys.py); params: the run's
    parameters (link sizes; default the paper's); rate: keys per second of simulated time; speed:
    simulated seconds per second of play.  Without X3DOM (find_x3dom) the rest is still written and
    an X3domMissing warning says how to get it.  Returns the paths written.
    """
    scene = build(sample(result, rate, params), params, speed)  # first: a result it cannot take writes nothing
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for name, text in (("finger.wrl", vrml), ("finger.x3d", x3d), ("finger.html", html)):
        paths.append(out / name)
        paths[-1].write_text(text(scene), encoding="utf-8")
    try:
        x3dom = find_x3dom(viewer_dir)
        paths += [Path(shutil.copy(x3dom / f, out / f)) for f in X3DOM_FILES]
    except FileNotFoundError as e:
        warnings.warn(X3domMissing(f"{paths[-1]} cannot play yet: {e}"), stacklevel=2)
    paths.append(write_gif(result, out / "finger.gif", params, speed=speed))
    return paths
