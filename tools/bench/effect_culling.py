#!/usr/bin/env python3
"""What effect culling saves (docs/architecture.md, "Simulate only what the scene calls for").

Renders each rule's case with the culled graph and with --no-effect-culling, alternating,
ROUNDS times each, every render timed over --repeat frames after a warm-up frame
(`volshadow render --timings`), and prints a Markdown table: the median GPU time of a frame
and the CPU time to set it up (effect detection, min-max state, graph build and compile)
for both graphs, and their ratio. All rows come from one run on one device.

Usage: effect_culling.py VOLSHADOW SCENES_DIR [--size WxH] [--repeat N] [--rounds N]
"""

import statistics
import sys
import tempfile
from pathlib import Path

from timed_render import parse_arguments, timed_render

# (rule, scene, extra flags): each rule on a shipped scene that has the effect missing.
CASES = [
    ("no shadow in view (no geometry), min-max", "unshadowed.gltf", ["--method", "minmax"]),
    ("no shadow in view (no geometry), ray march", "unshadowed.gltf", ["--method", "raymarch"]),
    ("sigma_s = 0, min-max", "colonnade.gltf",
     ["--method", "minmax", "--sigma-s", "0,0,0", "--sigma-a", "0.05,0.05,0.05"]),
    ("sigma_s = 0, ray march", "colonnade.gltf",
     ["--method", "raymarch", "--sigma-s", "0,0,0", "--sigma-a", "0.05,0.05,0.05"]),
    ("epipole off screen, min-max", "colonnade.gltf", ["--method", "minmax"]),
]


def render(volshadow, scene, flags, size, repeat, out_dir):
    data = timed_render(volshadow, scene, flags, size, repeat, out_dir)
    return data["total_ms"], data["cpu_setup_ms"], [p["name"] for p in data["passes"]]


def main():
    args = parse_arguments(__doc__.splitlines()[0], size="512x384", repeat=5)

    print(f"| rule | passes culled / full | GPU ms culled / full | CPU setup ms culled / full "
          f"| GPU saving |")
    print("| --- | --- | --- | --- | --- |")
    with tempfile.TemporaryDirectory() as tmp:
        out_dir = Path(tmp)
        for rule, scene, flags in CASES:
            runs = {"culled": [], "full": []}
            for _ in range(args.rounds):
                for graph, extra in (("culled", []), ("full", ["--no-effect-culling"])):
                    runs[graph].append(render(args.volshadow, args.scenes / scene, flags + extra,
                                              args.size, args.repeat, out_dir))
            gpu = {g: statistics.median(r[0] for r in runs[g]) for g in runs}
            cpu = {g: statistics.median(r[1] for r in runs[g]) for g in runs}
            passes = {g: len(runs[g][0][2]) for g in runs}
            print(f"| {rule} ({scene}) | {passes['culled']} / {passes['full']} "
                  f"| {gpu['culled']:.1f} / {gpu['full']:.1f} "
                  f"| {cpu['culled']:.2f} / {cpu['full']:.2f} "
                  f"| {gpu['full'] / gpu['culled']:.2f}x |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
