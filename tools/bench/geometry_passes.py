#!/usr/bin/env python3
"""What the geometry passes cost (docs/results.md, "Geometry passes on a real model").

Renders each scene with the camera pass drawn per node (one draw and one descriptor push per
glTF primitive: the pass before the batching), per material (one draw per material, the
default) and per material after a depth pre-pass, alternating, ROUNDS times each, every render
timed over --repeat frames after a warm-up frame (`volshadow render --timings`: GPU timestamps
per pass, the median frame), all with --depth-only-passes, which adds bare depth-only passes of
the same geometry from the camera and from the light. Prints a Markdown table of the medians
of the rounds: the shadow-map pass (faces summed) against the bare depth-only pass from the
light, and the camera pass in each form against the bare depth-only pass from the camera. All
rows come from one run on one device, side by side. The frame (every pass, the depth-only ones
included) is the check on the per-pass split, which lavapipe's timestamps blur between
neighbouring passes.

The scattering pass is a 16-step ray march at a fixed 1024 shadow map: the geometry passes do
not depend on the method, and a cheap frame keeps the run short.

Usage: geometry_passes.py VOLSHADOW SCENES_DIR [--house HOUSE.gltf] [--size WxH] [--repeat N]
       [--rounds N]
(the house: `volshadow-scenegen --house build/generated`, then --house build/generated/house.gltf)
"""

import argparse
import statistics
import sys
import tempfile
from pathlib import Path

from timed_render import timed_render

SCENES = ["colonnade.gltf", "window_room.gltf", "projector.gltf", "canopy.gltf"]
FORMS = {
    "node": ["--draw-batching", "node", "--depth-prepass", "off"],
    "material": ["--draw-batching", "material", "--depth-prepass", "off"],
    "prepass": ["--draw-batching", "material", "--depth-prepass", "on"],
}
COMMON = ["--method", "raymarch", "--steps", "16", "--shadow-size", "1024",
          "--depth-only-passes"]


def times(data):
    """GPU ms of the geometry passes of one timed render, by role."""
    out = {"shadow": 0.0, "light depth": 0.0, "camera": 0.0, "prepass": 0.0,
           "camera depth": 0.0, "frame": data["total_ms"]}
    for p in data["passes"]:
        name = p["name"]
        if name.startswith("shadow-map"):
            out["shadow"] += p["ms"]
        elif name.startswith("depth-only light"):
            out["light depth"] += p["ms"]
        elif name == "camera":
            out["camera"] += p["ms"]
        elif name == "camera depth":
            out["prepass"] += p["ms"]
        elif name == "depth-only camera":
            out["camera depth"] += p["ms"]
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("volshadow")
    parser.add_argument("scenes", type=Path)
    parser.add_argument("--house", type=Path)
    parser.add_argument("--size", default="512x512")
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--only-house", action="store_true")
    args = parser.parse_args()

    scenes = ([args.house] if args.house else []) + (
        [] if args.only_house else [args.scenes / s for s in SCENES])
    print("| scene | shadow map | depth-only, light | camera per node | camera per material "
          "| camera per material after pre-pass (pre-pass + camera) | depth-only, camera "
          "| frame per node / per material / after pre-pass |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    with tempfile.TemporaryDirectory() as tmp:
        for scene in scenes:
            runs = {form: [] for form in FORMS}
            for _ in range(args.rounds):
                for form, flags in FORMS.items():
                    runs[form].append(times(timed_render(args.volshadow, scene, COMMON + flags,
                                                         args.size, args.repeat, tmp)))

            def med(form, key):
                return statistics.median(r[key] for r in runs[form])

            every = [r for form in FORMS for r in runs[form]]
            shadow = statistics.median(r["shadow"] for r in every)
            light = statistics.median(r["light depth"] for r in every)
            depth = statistics.median(r["camera depth"] for r in every)
            prepass = med("prepass", "prepass")
            shaded = med("prepass", "camera")
            print(f"| {scene.name} | {shadow:.1f} | {light:.1f} | {med('node', 'camera'):.1f} "
                  f"| {med('material', 'camera'):.1f} "
                  f"| {prepass + shaded:.1f} ({prepass:.1f} + {shaded:.1f}) | {depth:.1f} "
                  f"| {med('node', 'frame'):.1f} / {med('material', 'frame'):.1f} "
                  f"/ {med('prepass', 'frame'):.1f} |",
                  flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
