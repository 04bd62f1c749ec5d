#!/usr/bin/python3
"""What MSE10 rewards: heights along the normal, or their shrinkage towards the centre of curvature.

Reads the clouds of a run of nonlocal_quality_benchmark with --save-clouds MODEL:LEVEL (every
result with its point-to-surface error, and the ground truth, all in the benchmark's frame and
the noisy cloud's order) and compares two of its methods, OURS and PEER:

- MSE10 of each against the ground truth (per result point, the mean distance to its 10 nearest
  ground-truth points: the benchmark's own metric, reproduced here) and their mean P2S;
- MSE10 of each with the other's heights: every point moved along its surface normal (the PCA
  normal of its 30 nearest ground-truth points) to the other's height, so that only the tangential
  positions are its own. If the swap swaps the scores, the heights make the whole difference;
- the mean of PEER's height minus OURS', signed towards the local centre of curvature (the side of
  the centroid of the point's 10 nearest ground-truth points): positive where PEER is shrunk
  towards it relative to OURS;
- on the ground truth itself, split in two halves (one the reference, the other a perfect result
  lying on the surface): MSE10 of the perfect result and of the same moved along its normal
  towards the centroid of its 10 nearest reference points, by a fraction of that offset. A lower
  score off the surface than on it is a reward for shrinkage.

Needs numpy and scipy (Debian: python3-numpy, python3-scipy).

Example (from the repository root, after a build with the benchmarks):
  build/benchmark/nonlocal_quality_benchmark --methods benchmark/methods_sheet_vs_plain.txt \
      --n 50000 --noise 0.005 --models bunny00 --save-clouds bunny00:0.005 --out OUT
  benchmark/mse10_heights.py --clouds OUT/clouds --model bunny00 --ours default-call --peer plain-fits
"""
import argparse
import os
import sys

import numpy as np
from scipy.spatial import cKDTree


def load(clouds, model, method):
    path = os.path.join(clouds, "%s_%s.xyz" % (model, method))
    data = np.loadtxt(path, ndmin=2)
    if data.shape[1] != 4 or len(data) == 0:
        raise ValueError("%s: expected rows of x y z error" % path)
    return data[:, :3], data[:, 3]


def mse10(tree, points):
    distances, _ = tree.query(points, k=10)
    return float(distances.mean())


def surface_normals(tree, reference, points, k=30):
    """The PCA normal of the k nearest reference points of each point (unoriented)."""
    _, index = tree.query(points, k=k)
    neighbours = reference[index]
    centred = neighbours - neighbours.mean(axis=1, keepdims=True)
    _, vectors = np.linalg.eigh(np.einsum("nki,nkj->nij", centred, centred))
    return vectors[:, :, 0]


def offset_to_centroid(tree, reference, points, normals):
    """The signed normal offset from each point to the centroid of its 10 nearest reference points."""
    _, index = tree.query(points, k=10)
    return np.einsum("ni,ni->n", reference[index].mean(axis=1) - points, normals)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--clouds", required=True, help="OUT/clouds of a run with --save-clouds")
    parser.add_argument("--model", required=True)
    parser.add_argument("--ours", default="default-call")
    parser.add_argument("--peer", default="plain-fits")
    a = parser.parse_args()

    truth, _ = load(a.clouds, a.model, "ground-truth")
    ours, ours_p2s = load(a.clouds, a.model, a.ours)
    peer, peer_p2s = load(a.clouds, a.model, a.peer)
    if len(ours) != len(truth) or len(peer) != len(truth):
        raise ValueError("the two results must keep every point (the swap pairs them by order)")
    tree = cKDTree(truth)

    normals = surface_normals(tree, truth, ours)
    peer_minus_ours = np.einsum("ni,ni->n", peer - ours, normals)
    ours_at_peer_heights = ours + peer_minus_ours[:, None] * normals
    peer_at_ours_heights = peer - peer_minus_ours[:, None] * normals
    towards_centre = np.sign(offset_to_centroid(tree, truth, ours, normals))

    print("%s: MSE10 x1e-3 against the ground truth (%d points)" % (a.model, len(truth)))
    print("| cloud | MSE10 | P2S mean |")
    print("|---|---|---|")
    print("| %s | %.4f | %.4f |" % (a.ours, 1e3 * mse10(tree, ours), 1e3 * ours_p2s.mean()))
    print("| %s | %.4f | %.4f |" % (a.peer, 1e3 * mse10(tree, peer), 1e3 * peer_p2s.mean()))
    print("| %s with %s's heights | %.4f | |" % (a.ours, a.peer, 1e3 * mse10(tree, ours_at_peer_heights)))
    print("| %s with %s's heights | %.4f | |" % (a.peer, a.ours, 1e3 * mse10(tree, peer_at_ours_heights)))
    print("%s's height minus %s's, towards the centre of curvature: mean %.3e" %
          (a.peer, a.ours, float((peer_minus_ours * towards_centre).mean())))

    reference, perfect = truth[0::2], truth[1::2]
    half_tree = cKDTree(reference)
    half_normals = surface_normals(half_tree, reference, perfect)
    offset = offset_to_centroid(half_tree, reference, perfect, half_normals)
    print("A perfect result (half of the ground truth) against the other half:")
    for fraction in (0., 0.5, 1., 2.):
        moved = perfect + fraction * offset[:, None] * half_normals
        print("  moved %.1f of its normal offset to its 10 neighbours' centroid (%.2e off the surface):"
              " MSE10 %.4f" % (fraction, fraction * float(np.abs(offset).mean()), 1e3 * mse10(half_tree, moved)))
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except (OSError, ValueError) as error:
        print("mse10_heights.py: %s" % error, file=sys.stderr)
        sys.exit(1)
