"""One timed `volshadow render` for the benchmark scripts of tools/bench (effect_culling.py,
minmax_forms.py): a warm-up frame, then --repeat frames, their per-pass GPU medians read back
from --timings (the JSON of tools/volshadow/render_command.cpp)."""

import argparse
import json
import subprocess
from pathlib import Path


def timed_render(volshadow, scene, flags, size, repeat, out_dir):
    """Renders `scene` with `flags` at `size` (WxH); returns the timings JSON as a dict."""
    out_dir = Path(out_dir)
    timings = out_dir / "timings.json"
    command = [volshadow, "render", str(scene), "-o", str(out_dir / "frame.exr"), "--size", size,
               "--timings", str(timings), "--repeat", str(repeat)] + list(flags)
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return json.loads(timings.read_text())


def parse_arguments(description, size, repeat):
    """The scripts' common command line: VOLSHADOW SCENES_DIR [--size WxH] [--repeat N]
    [--rounds N], with each script's default size and repeat."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("volshadow")
    parser.add_argument("scenes", type=Path)
    parser.add_argument("--size", default=size)
    parser.add_argument("--repeat", type=int, default=repeat)
    parser.add_argument("--rounds", type=int, default=3)
    return parser.parse_args()
