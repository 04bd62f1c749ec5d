#!/usr/bin/env python3
"""Writes a noisy cube point set (XYZ, one "x y z" line per point) for the demo check.

Points are uniform on the surface of the cube [-0.5, 0.5]^3 (with --open-ends, on its four
faces parallel to z only: a square tube, which shows its noise and its sharp edges when seen
along z), plus Gaussian noise whose standard deviation is a fraction of the bounding-box
diagonal. Standard library only, and
deterministic: the noise comes from random.Random(seed), Box-Muller written out here.
"""
import argparse
import math
import random


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("output")
    parser.add_argument("--points", type=int, default=6000)
    parser.add_argument("--noise", type=float, default=0.005,
                        help="noise standard deviation, in bounding-box diagonals")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--open-ends", action="store_true",
                        help="leave out the faces z = +-0.5 (a square tube)")
    args = parser.parse_args()
    if args.points < 10:
        parser.error("--points must be at least 10")

    rng = random.Random(args.seed)
    sigma = args.noise * math.sqrt(3.0)

    def gauss():
        u1 = 1.0 - rng.random()
        u2 = rng.random()
        return math.sqrt(-2.0 * math.log(u1)) * math.cos(2.0 * math.pi * u2)

    with open(args.output, "w") as out:
        for _ in range(args.points):
            face = rng.randrange(4 if args.open_ends else 6)
            axis, side = face // 2, (face % 2) - 0.5
            p = [rng.random() - 0.5, rng.random() - 0.5, rng.random() - 0.5]
            p[axis] = side
            out.write("%.9f %.9f %.9f\n" % tuple(c + sigma * gauss() for c in p))


if __name__ == "__main__":
    main()
