"""3D animation of a result (the paper's sec. 2): VRML97, X3D, an offline X3DOM page and a GIF.

Reads results only (never the model, nothing of FMI): per link the centre of mass r_A[i,k] and
the orientation rot_A[i,k] (and _P).  `export_all` writes every file; the modules: keys (frames
and pose math), scene (the node graph), vrml, x3d, html, video.
"""

from .export import X3domMissing, export_all, find_x3dom
from .keys import Keys, sample

__all__ = ["Keys", "X3domMissing", "export_all", "find_x3dom", "sample"]
