#!/usr/bin/env python3
"""Independent implementation of SVME Lab's Monte Carlo normal stream (core/src/model/random.rs).

Written from the published definitions, with Python's own maths library (so the ziggurat
tables may differ from libm's in the last bit; values agree to rounding):

* SplitMix64 (Steele, Lea, Flood 2014) spreads `seed ^ run * 0xD1B54A32D192ED03` into two
  wyrand states: the first output seeds the *main* generator, the second the *spare* one.
* wyrand (Wang Yi 2019): state += 0xa0761d6478bd642f; t = state * (state ^ 0xe7037ed1a0b428db)
  as a 128-bit product; output = high64(t) ^ low64(t).
* Marsaglia–Tsang 256-layer ziggurat. Each deviate takes one main output: layer i = low 8
  bits, u = (high 52 bits as a mantissa in [2, 4)) - 3, x = u * X[i]; accepted when
  |x| < X[i+1]. Otherwise the rest of that trial (wedge test with a uniform, or the tail
  for i = 0) and any further trials use the spare generator.

Run: python3 tests/reference/normal_stream.py  (prints the values tests/monte_carlo.rs checks)
"""

import math
import struct

M64 = (1 << 64) - 1
R = 3.654152885361009
V = 0.00492867323399
LAYERS = 256


def splitmix64(state):
    state = (state + 0x9E3779B97F4A7C15) & M64
    z = state
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & M64
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & M64
    return state, z ^ (z >> 31)


class WyRand:
    def __init__(self, state):
        self.state = state

    def next(self):
        self.state = (self.state + 0xA0761D6478BD642F) & M64
        t = self.state * (self.state ^ 0xE7037ED1A0B428DB)
        return (t >> 64) ^ (t & M64)

    def uniform(self):
        return ((self.next() >> 11) + 0.5) / float(1 << 53)


def pdf(x):
    return math.exp(-0.5 * x * x)


X = [0.0] * (LAYERS + 1)
X[0] = V / pdf(R)
X[1] = R
for i in range(2, LAYERS):
    X[i] = math.sqrt(-2.0 * math.log(V / X[i - 1] + pdf(X[i - 1])))
F = [pdf(x) for x in X]


def candidate(bits):
    i = bits & 0xFF
    u = struct.unpack("<d", struct.pack("<Q", 0x4000000000000000 | (bits >> 12)))[0] - 3.0
    return i, u * X[i]


class Stream:
    def __init__(self, seed, run):
        sm = (seed ^ (run * 0xD1B54A32D192ED03)) & M64
        sm, a = splitmix64(sm)
        sm, b = splitmix64(sm)
        self.main = WyRand(a)
        self.spare = WyRand(b)
        self.slow = 0  # deviates that needed the spare generator

    def normal(self):
        bits = self.main.next()
        first = True
        while True:
            i, x = candidate(bits)
            if abs(x) < X[i + 1]:
                return x
            if first:
                self.slow += 1
                first = False
            if i == 0:
                while True:
                    xt = -math.log(self.spare.uniform()) / R
                    yt = -math.log(self.spare.uniform())
                    if 2.0 * yt >= xt * xt:
                        return -(R + xt) if x < 0.0 else R + xt
            y = F[i + 1] + (F[i] - F[i + 1]) * self.spare.uniform()
            if y < pdf(x):
                return x
            bits = self.spare.next()


if __name__ == "__main__":
    s = Stream(1, 0)
    print("seed 1 run 0, first 4:", [repr(s.normal()) for _ in range(4)])
    s = Stream(1, 0)
    first = [s.normal() for _ in range(200)]
    print("seed 1 run 0, deviates needing the spare generator among the first 200:", s.slow)
    print("seed 1 run 0, deviate 199:", repr(first[199]))
    s = Stream(5, 9)
    total = math.fsum(s.normal() for _ in range(100_000))
    print("seed 5 run 9, fsum of 100000:", repr(total), "slow:", s.slow)
    # Summation order of the Rust test: left to right.
    s = Stream(5, 9)
    acc = 0.0
    for _ in range(100_000):
        acc += s.normal()
    print("seed 5 run 9, left-to-right sum:", repr(acc))
