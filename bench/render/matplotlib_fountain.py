"""The peer of `opensim render fireworks --quality draft`: what a teacher would write instead.

    python3 bench/render/matplotlib_fountain.py OUT.mp4 [--frames 150] [--width 1280 --height 720]

A fountain of 500 dots (seen from the side) (the fireworks demo's particles: integer launch speeds in a cone, gravity
9, lifetimes falling 0.3 a second, reborn at the origin) as a matplotlib scatter, written to
MP4 through ffmpeg (matplotlib.animation.FFMpegWriter, libx264) at 30 frames a second. Prints
one line: frames, wall seconds from the first frame to the closed file, frames per second."""
import argparse
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.animation import FFMpegWriter  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out")
    parser.add_argument("--frames", type=int, default=150)
    parser.add_argument("--width", type=int, default=1280)
    parser.add_argument("--height", type=int, default=720)
    parser.add_argument("--particles", type=int, default=500)
    args = parser.parse_args()

    fps, dt, g, fade = 30, 1 / 30, 9.0, 0.3
    rng = np.random.default_rng(1)
    n = args.particles

    def launch(count):
        v = np.stack([rng.integers(0, 10, count) - 5, rng.integers(0, 40, count),
                      rng.integers(0, 10, count) - 5], axis=1).astype(float)
        return np.zeros((count, 3)), v, rng.random(count)

    x, v, life = launch(n)
    dpi = 100
    fig = plt.figure(figsize=(args.width / dpi, args.height / dpi), dpi=dpi)
    ax = fig.add_subplot()
    ax.set_xlim(-20, 20), ax.set_ylim(-15, 90)
    ax.set_title("Fireworks")
    dots = ax.scatter(x[:, 0], x[:, 1], s=8, c=life, cmap="autumn", vmin=0, vmax=1)

    writer = FFMpegWriter(fps=fps, codec="libx264", extra_args=["-pix_fmt", "yuv420p"])
    start = time.perf_counter()
    with writer.saving(fig, args.out, dpi):
        for _ in range(args.frames):
            v[:, 1] -= g * dt  # Euler, as the demo
            x += v * dt
            life -= fade * dt
            dead = life < 0
            if dead.any():
                x[dead], v[dead], life[dead] = launch(int(dead.sum()))
            dots.set_offsets(x[:, :2])
            dots.set_array(life)
            writer.grab_frame()
    seconds = time.perf_counter() - start
    print(f"{args.frames} {seconds:.3f} {args.frames / seconds:.2f}")


if __name__ == "__main__":
    main()
