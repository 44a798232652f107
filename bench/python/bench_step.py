"""Stepping a demo from Python against stepping it from C++, in the same run.

    PYTHONPATH=build/release/python python3 bench/python/bench_step.py \
        [--baseline build/release/bench/python/opensim_step_bench] [--demo cloth] [--frames 1000]

Runs the C++ baseline and the two Python ways (one step() call a frame, and one step(N)
call) alternately, --repeats times each, and prints the best of each and the ratios. The
binding adds no per-particle work, so the ratio should be about 1 (target <= 1.05)."""
import argparse
import subprocess
import time
from pathlib import Path

import opensim


def python_per_frame(demo, frames):
    scene = opensim.Scene(demo)
    start = time.perf_counter()
    for _ in range(frames):
        scene.step()
    return time.perf_counter() - start


def python_one_call(demo, frames):
    scene = opensim.Scene(demo)
    start = time.perf_counter()
    scene.step(frames)
    return time.perf_counter() - start


def cpp(baseline, demo, frames):
    out = subprocess.run([str(baseline), demo, str(frames)], check=True, capture_output=True, text=True)
    return float(out.stdout)


def main():
    here = Path(__file__).resolve()
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--baseline", type=Path,
                        default=here.parents[2] / "build/release/bench/python/opensim_step_bench")
    parser.add_argument("--demo", default="cloth")
    parser.add_argument("--frames", type=int, default=1000)
    parser.add_argument("--repeats", type=int, default=9)
    args = parser.parse_args()

    runs = {"C++ (demo->step per frame)": [], "Python scene.step() per frame": [],
            "Python scene.step(frames)": []}
    for _ in range(args.repeats):
        runs["C++ (demo->step per frame)"].append(cpp(args.baseline, args.demo, args.frames))
        runs["Python scene.step() per frame"].append(python_per_frame(args.demo, args.frames))
        runs["Python scene.step(frames)"].append(python_one_call(args.demo, args.frames))
    base = min(runs["C++ (demo->step per frame)"])
    print(f"{args.demo}, {args.frames} frames, best of {args.repeats}:")
    for name, seconds in runs.items():
        print(f"  {name:32s} {min(seconds):8.3f} s   {min(seconds) / base:5.3f}x")


if __name__ == "__main__":
    main()
