#!/usr/bin/env python3
"""Min-max against the ray march at equal error on any scene file (volshadow-bench's method,
docs/results.md "Min-max against ray marching at equal error", for a scene it does not ship).

The error: relative L1 of the scatter AOV at --error-size against `--method reference` on the
same shadow map (`volshadow compare`). The ray march's steps at equal error: doubled from 8
until its error is <= min-max's, then bisected. The time: both methods at --size, timed over
--repeat frames after a warm-up (`volshadow render --timings`), alternating, --rounds times,
the medians; "scatter" is the volumetric passes, "frame" every pass. Prints one Markdown row.

Usage: equal_error.py VOLSHADOW SCENE.gltf [--error-size WxH] [--size WxH] [--repeat N]
       [--rounds N] [--shadow-size N]
"""

import argparse
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

from timed_render import timed_render

MINMAX_SCATTER = ("rectify", "minmax", "prefix", "epipole march")


def scatter_ms(data, method):
    names = MINMAX_SCATTER if method == "minmax" else ("raymarch",)
    return sum(p["ms"] for p in data["passes"] if p["name"].startswith(names))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("volshadow")
    parser.add_argument("scene", type=Path)
    parser.add_argument("--error-size", default="128x128")
    parser.add_argument("--size", default="512x512")
    parser.add_argument("--shadow-size", default="1024")
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--rounds", type=int, default=3)
    args = parser.parse_args()
    common = ["--shadow-size", args.shadow_size]

    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)

        def image(name, flags):
            out = tmp / f"{name}.exr"
            subprocess.run([args.volshadow, "render", str(args.scene), "-o", str(out), "--size",
                            args.error_size, "--aov", "scatter"] + common + flags, check=True,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            return out

        reference = image("reference", ["--method", "reference"])

        def error(flags, name):
            result = subprocess.run([args.volshadow, "compare", str(image(name, flags)),
                                     str(reference)], check=True, capture_output=True, text=True)
            for line in result.stdout.splitlines():
                if line.startswith("relative_l1"):
                    return float(line.split()[1])
            raise RuntimeError("volshadow compare printed no relative_l1")

        minmax_error = error(["--method", "minmax"], "minmax")
        trials = {}

        def march(steps):
            if steps not in trials:
                trials[steps] = error(["--method", "raymarch", "--steps", str(steps)],
                                      f"raymarch{steps}")
                print(f"  {steps} steps: {trials[steps]:.4%}", file=sys.stderr)
            return trials[steps]

        low, high = 4, 8
        while march(high) > minmax_error and high < 16384:
            low, high = high, high * 2
        while high - low > max(1, high // 64):
            mid = (low + high) // 2
            if march(mid) <= minmax_error:
                high = mid
            else:
                low = mid
        steps = high

        times = {"minmax": [], "raymarch": []}
        for _ in range(args.rounds):
            for method, flags in (("minmax", ["--method", "minmax"]),
                                  ("raymarch", ["--method", "raymarch", "--steps", str(steps)])):
                data = timed_render(args.volshadow, args.scene, common + flags, args.size,
                                    args.repeat, tmp)
                times[method].append((scatter_ms(data, method), data["total_ms"]))
        med = {m: (statistics.median(t[0] for t in times[m]),
                   statistics.median(t[1] for t in times[m])) for m in times}
        print("| scene | minmax error | raymarch steps at equal error | raymarch error "
              "| minmax ms (scatter / frame) | raymarch ms (scatter / frame) | ratio scatter "
              "| ratio frame |")
        print("| --- | --- | --- | --- | --- | --- | --- | --- |")
        print(f"| {args.scene.stem} | {minmax_error:.3%} | {steps} | {trials[steps]:.3%} "
              f"| {med['minmax'][0]:.1f} / {med['minmax'][1]:.1f} "
              f"| {med['raymarch'][0]:.1f} / {med['raymarch'][1]:.1f} "
              f"| {med['raymarch'][0] / med['minmax'][0]:.1f}x "
              f"| {med['raymarch'][1] / med['minmax'][1]:.1f}x |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
