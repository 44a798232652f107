"""`opensim render fireworks --quality draft` against its matplotlib peer, in the same run.

    python3 bench/render/draft_vs_matplotlib.py [--opensim build/release/app/opensim] \
        [--seconds 5] [--repeats 3]

Renders the fireworks demo at 1280x720 (draft, and final for reference) and runs
matplotlib_fountain.py (500 dots, MP4 through ffmpeg, same size and frame count), alternately,
--repeats times each. Each side's rate is frames over the wall time from its first frame to
its closed MP4 (opensim: run.json's wall_seconds; the peer: its own timer), the best of the
repeats. Prints the rates and draft / peer (the target: >= 1)."""
import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path


def opensim_rate(binary, quality, seconds, out):
    subprocess.run([str(binary), "render", "fireworks", "--quality", quality, "--width", "1280",
                    "--height", "720", "--seconds", str(seconds), "--out", str(out)],
                   check=True, capture_output=True, text=True)
    record = json.loads((out / "fireworks" / "run.json").read_text())
    return record["solver"]["frames"] / record["timings"]["wall_seconds"]


def peer_rate(script, frames, out):
    line = subprocess.run([sys.executable, str(script), str(out), "--frames", str(frames)],
                          check=True, capture_output=True, text=True).stdout.split()
    return float(line[2])


def main():
    here = Path(__file__).resolve().parent
    root = here.parent.parent
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--opensim", type=Path, default=root / "build/release/app/opensim")
    parser.add_argument("--seconds", type=float, default=5)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    frames = round(args.seconds * 30)
    best = {"draft": 0.0, "final": 0.0, "peer": 0.0}
    with tempfile.TemporaryDirectory(prefix="opensim_draft_bench_") as tmp:
        tmp = Path(tmp)
        for i in range(args.repeats):
            for side in ("draft", "peer", "final"):
                if side == "peer":
                    rate = peer_rate(here / "matplotlib_fountain.py", frames, tmp / "peer.mp4")
                else:
                    rate = opensim_rate(args.opensim, side, args.seconds, tmp / side)
                best[side] = max(best[side], rate)
                print(f"run {i + 1}: {side:5s} {rate:7.1f} frames/s", flush=True)
    print(f"\nbest of {args.repeats}, {frames} frames at 1280x720:")
    print(f"  opensim render fireworks --quality draft  {best['draft']:7.1f} frames/s")
    print(f"  opensim render fireworks --quality final  {best['final']:7.1f} frames/s")
    print(f"  matplotlib scatter -> ffmpeg (peer)       {best['peer']:7.1f} frames/s")
    print(f"  draft / peer = {best['draft'] / best['peer']:.2f}x (target >= 1); "
          f"final / peer = {best['final'] / best['peer']:.2f}x")


if __name__ == "__main__":
    main()
