"""A self-contained HTML page that plays the X3D scene with X3DOM, offline.

The scene is inline (a browser does not fetch an .x3d beside a file:// page); the page loads
x3dom.js and x3dom.css from its own folder.  `finger.html?t=1.25` pauses at simulated time
1.25 s (the clock is disabled and every interpolator set to that fraction); without `t` the
animation loops.  The caption shows the simulated time of the frame on view (from the TimeSensor's
fraction_changed, through X3DOM's outputchange event).
"""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from string import Template

from .scene import TITLE, Scene, legend
from .x3d import scene_element

X3DOM_FILES = ("x3dom.js", "x3dom.css")
MISSING_X3DOM = (
    "X3DOM (x3dom.js, x3dom.css) was not found beside this page: run `npm ci --prefix viewer` and export again"
)

PAGE = Template("""<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>$title</title>
<link rel="stylesheet" href="x3dom.css">
<style>
html, body { margin: 0; height: 100%; overflow: hidden; background: #fff; color: #333; font: 14px sans-serif; }
x3d { display: block; width: 100%; height: 100%; border: none; }
#caption { position: absolute; left: 0.6em; top: 0.4em; z-index: 10; }
#clock { font-size: 20px; font-weight: bold; font-variant-numeric: tabular-nums; }
</style>
</head>
<body>
<div id="caption"><span id="clock">t = $start s</span><br>$title: $legend; the bases on the grey plate.
<span id="state"></span></div>
<x3d id="view" showProgress="false">
$scene
</x3d>
<script src="x3dom.js"></script>
<script>
(function (clip) {
  var state = document.getElementById("state"), clock = document.getElementById("clock");
  var t = parseFloat(new URLSearchParams(window.location.search).get("t"));
  if (typeof x3dom === "undefined") {
    state.textContent = clip.missing;
  } else if (isNaN(t)) {
    state.textContent = "Playing " + clip.start + " to " + (clip.start + clip.duration) + " s in a loop at " +
      clip.speed + " x real time (finger.html?t=SECONDS pauses at that time).";
    document.querySelector("TimeSensor").onoutputchange = function (event) {  // X3DOM's event of every field
      if (event.fieldName === "fraction_changed") {
        clock.textContent = "t = " + (clip.start + event.value * clip.duration).toFixed(2) + " s";
      }
    };
  } else {
    var fraction = Math.min(Math.max((t - clip.start) / clip.duration, 0), 1);
    document.querySelector("TimeSensor").setAttribute("enabled", "false");
    x3dom.runtime.ready = function () {
      document.querySelectorAll("$interpolators").forEach(function (n) {
        n.setAttribute("set_fraction", String(fraction));
      });
    };
    clock.textContent = "t = " + (clip.start + fraction * clip.duration).toFixed(2) + " s";
    state.textContent = "Paused (finger.html without ?t= plays).";
  }
})($clip);
</script>
</body>
</html>
""")


def html(scene: Scene) -> str:
    """The page's text."""
    clip = {"start": scene.start, "duration": scene.duration, "speed": scene.speed, "missing": MISSING_X3DOM}
    kinds = ["PositionInterpolator", "OrientationInterpolator"]  # those that every scene has, then the others
    kinds += sorted({n.type for n in scene.nodes if n.type.endswith("Interpolator")} - set(kinds))
    return PAGE.substitute(
        title=TITLE,
        legend=scene.caption or legend(),
        clip=json.dumps(clip),
        start=f"{scene.start:.2f}",
        interpolators=", ".join(kinds),
        scene=ET.tostring(scene_element(scene), encoding="unicode", method="html"),
    )
