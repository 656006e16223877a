#!/usr/bin/env python3
"""The price of the DX9 profile, pass by pass: the min-max passes in fragment and compute form.

Renders each shipped scene with `--method minmax --path fragment` and `--path compute`,
alternating, ROUNDS times each, every render timed over --repeat frames after a warm-up
frame (`volshadow render --timings`: GPU timestamps per pass, the median frame), and prints a
Markdown table: per logical pass (engine/passes/minmax/minmax_forms.hpp) the median of the
rounds' ms in each form, their ratio, and the whole frame. All rows come from one run on one
device, so the forms are compared side by side.

Usage: minmax_forms.py VOLSHADOW SCENES_DIR [--size WxH] [--repeat N] [--rounds N]
"""

import statistics
import tempfile
from pathlib import Path

from timed_render import parse_arguments, timed_render

SCENES = ["colonnade.gltf", "window_room.gltf", "projector.gltf", "canopy.gltf",
          "unshadowed.gltf"]
LOGICAL = ["rectify", "tree", "prefix", "scatter", "epipole", "unshadowed"]


def logical_pass(name):
    """The logical pass a graph pass belongs to (minmax_forms_test.cpp's mapping), or None."""
    if name == "rectify":
        return "rectify"
    if name in ("minmax tree", "minmax merge") or name.startswith("minmax level"):
        return "tree"
    if name.startswith("prefix"):
        return "prefix"
    return {"minmax scatter": "scatter", "epipole march": "epipole",
            "minmax unshadowed scatter": "unshadowed"}.get(name)


def render(volshadow, scene, form, size, repeat, out_dir):
    data = timed_render(volshadow, scene,
                        ["--method", "minmax", "--aov", "scatter", "--path", form], size, repeat,
                        out_dir)
    per_pass = {}
    for p in data["passes"]:
        key = logical_pass(p["name"])
        if key is not None:
            per_pass[key] = per_pass.get(key, 0.0) + p["ms"]
    per_pass["frame"] = data["total_ms"]
    return per_pass


def main():
    args = parse_arguments(__doc__.splitlines()[0], size="512x512", repeat=3)

    print("| scene | pass | fragment ms | compute ms | compute / fragment |")
    print("| --- | --- | --- | --- | --- |")
    with tempfile.TemporaryDirectory() as tmp:
        out_dir = Path(tmp)
        for scene in SCENES:
            runs = {"fragment": [], "compute": []}
            for _ in range(args.rounds):
                for form in runs:
                    runs[form].append(render(args.volshadow, args.scenes / scene, form, args.size,
                                             args.repeat, out_dir))
            for key in LOGICAL + ["frame"]:
                if key not in runs["fragment"][0]:
                    continue
                ms = {form: statistics.median(r[key] for r in runs[form]) for form in runs}
                ratio = ms["compute"] / ms["fragment"] if ms["fragment"] > 0 else float("nan")
                print(f"| {Path(scene).stem} | {key} | {ms['fragment']:.2f} | "
                      f"{ms['compute']:.2f} | {ratio:.2f} |", flush=True)


if __name__ == "__main__":
    main()
