#!/usr/bin/env python3
"""An independent Python transcription of sim/random.cpp (Python floats are IEEE doubles,
never contracted). It prints the first values that tests/sim/random_test.cpp pins, so the pins
come from a second implementation, not from the C++ build's own output."""
import math

M = (1 << 64) - 1


class Random:
    def __init__(self, seed, stream=0):
        self.x = seed
        if stream:
            y = [stream]
            self.x ^= self._split(y)
        xs = [self.x]
        self.s = [self._split(xs) for _ in range(4)]

    @staticmethod
    def _split(box):
        box[0] = (box[0] + 0x9E3779B97F4A7C15) & M
        z = box[0]
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & M
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & M
        return z ^ (z >> 31)

    def next(self):
        rotl = lambda x, k: ((x << k) | (x >> (64 - k))) & M
        s = self.s
        result = (rotl((s[1] * 5) & M, 7) * 9) & M
        t = (s[1] << 17) & M
        s[2] ^= s[0]; s[3] ^= s[1]; s[1] ^= s[2]; s[0] ^= s[3]; s[2] ^= t
        s[3] = rotl(s[3], 45)
        return result

    def uniform(self, lo=None, hi=None):
        u = (self.next() >> 11) * 2.0**-53
        return u if lo is None else lo + (hi - lo) * u

    def uniform_int(self, lo, hi):
        r = hi - lo + 1
        m = self.next() * r
        if (m & M) < r:
            t = ((1 << 64) - r) % r
            while (m & M) < t:
                m = self.next() * r
        return lo + (m >> 64)

    def normal(self):
        while True:
            u, v = self.uniform(-1, 1), self.uniform(-1, 1)
            s = u * u + v * v
            if 0 < s < 1:
                return u * math.sqrt(-2 * plog(s) / s)

    def in_disc(self):
        while True:
            u, v = self.uniform(-1, 1), self.uniform(-1, 1)
            if u * u + v * v <= 1:
                return (u, v)

    def in_sphere(self):
        while True:
            x, y, z = self.uniform(-1, 1), self.uniform(-1, 1), self.uniform(-1, 1)
            if x * x + y * y + z * z <= 1:
                return (x, y, z)

    def on_sphere(self):
        while True:
            u, v = self.uniform(-1, 1), self.uniform(-1, 1)
            s = u * u + v * v
            if s < 1:
                f = 2 * math.sqrt(1 - s)
                return (u * f, v * f, 1 - 2 * s)

    def in_box(self, lo, hi):
        return tuple(self.uniform(lo[i], hi[i]) for i in range(3))

    def in_cone(self, axis, half):
        cmax = pcos(half)
        z = cmax + (1 - cmax) * self.uniform()
        while True:
            a, b = self.uniform(-1, 1), self.uniform(-1, 1)
            s = a * a + b * b
            if 0 < s <= 1:
                break
        r = math.sqrt(max(0.0, 1 - z * z)) / math.sqrt(s)
        lx, ly = r * a, r * b
        ln = math.sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2])
        nx, ny, nz = axis[0] / ln, axis[1] / ln, axis[2] / ln
        sign = 1.0 if nz >= 0 else -1.0
        c = -1 / (sign + nz)
        d = nx * ny * c
        t1 = (1 + sign * nx * nx * c, sign * d, -sign * nx)
        t2 = (d, sign + ny * ny * c, -ny)
        n = (nx, ny, nz)
        return tuple(lx * t1[i] + ly * t2[i] + z * n[i] for i in range(3))


def plog(x):
    m, e = math.frexp(x)
    if m < 0.70710678118654752440:
        m *= 2; e -= 1
    f = (m - 1) / (m + 1); f2 = f * f
    series = 1.0 / 23
    for k in range(21, 0, -2):
        series = 1.0 / k + f2 * series
    return e * 6.93147180369123816490e-01 + (e * 1.90821492927058770002e-10 + 2 * f * series)


def pcos(x):
    pi = 3.14159265358979323846
    x = abs(x)
    x -= 2 * pi * math.floor(x / (2 * pi))
    if x > pi:
        x = 2 * pi - x
    sign = -1.0 if x > pi / 2 else 1.0
    if sign < 0:
        x = pi - x
    y = x / 2; y2 = y * y
    series = 1.0
    for k in range(23, 2, -2):
        series = 1 - y2 / (float(k) * (k - 1)) * series
    s = y * series
    return sign * (1 - 2 * s * s)


if __name__ == "__main__":
    h = lambda v: float.hex(v)
    r = Random(42); print("next", [hex(r.next()) for _ in range(4)])
    r = Random(42, 7); print("stream7", [hex(r.next()) for _ in range(2)])
    r = Random(42); print("uniform", [h(r.uniform()) for _ in range(3)])
    r = Random(42); print("uniform(-3,5)", [h(r.uniform(-3, 5)) for _ in range(3)])
    r = Random(42); print("int[0,9]", [r.uniform_int(0, 9) for _ in range(12)])
    r = Random(42); print("int[-5,3]", [r.uniform_int(-5, 3) for _ in range(12)])
    r = Random(42); print("normal", [h(r.normal()) for _ in range(3)])
    r = Random(42); print("onSphere", [h(c) for c in r.on_sphere()])
    r = Random(42); print("inSphere", [h(c) for c in r.in_sphere()])
    r = Random(42); print("inDisc", [h(c) for c in r.in_disc()])
    r = Random(42); print("inBox", [h(c) for c in r.in_box((-1, 0, 2), (1, 10, 3))])
    r = Random(42); print("inCone", [h(c) for c in r.in_cone((0, 1, 0), 0.5)])
    print("log", [h(plog(x)) for x in (0.5, 3.0, 1e-300)], "cos", [h(pcos(x)) for x in (0.5, 3.0)])
