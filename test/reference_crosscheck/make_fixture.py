#!/usr/bin/python3
"""Writes the cross-check fixture of test_reference_crosscheck.cpp (test/data/crosscheck/) from an
independent Python implementation of the paper, which is not part of this package and is not
shipped with it (see test/data/crosscheck/README.md). The tests only read the fixture; this script
is needed only to regenerate it.

  /usr/bin/python3 test/reference_crosscheck/make_fixture.py REFERENCE_DIR MESH.off OUTDIR \
      [--n 400] [--K 30] [--theta 0.05]

REFERENCE_DIR is the directory of that implementation: it must hold ref_nonlocal.py (the filter's
stages), prepare.py (sampling and noise) and common_io.py. With CGAL's fandisk_large.off and the
default options the script rewrites the committed fixture byte for byte.

It samples MESH (prepare.py: 1% noise, seed 0), normalises the noisy cloud to this package's frame
(bounding-box centre at 0, unit diagonal) so that theta means the same on both sides, and runs the
reference's stages with the settings this package's INPUT_AXES descriptor frame and default RPCA
(lambda = 1/sqrt(3)) reproduce:
  input.xyz        the cloud (normalised)
  descriptors.txt  singular values of the RPCA low-rank part, per point
  pairs.txt        for every similar pair (i, j): i j tie x y z, with (x, y, z) = F_i^T S_f F_j (p_j - mean_j)
                   the aligned central point in world axes (independent of eigenvector sign conventions
                   unless the flip is a tie: tie = 1 when another flip scores within 1e-9)
  output.xyz       the positions after one iteration of scheme 1
  meta.txt         K theta
"""
import argparse
import os
import subprocess
import sys
import tempfile

import numpy as np


def main():
    ap = argparse.ArgumentParser(description="Regenerates test/data/crosscheck/ from an independent "
                                 "implementation of the paper (not part of this package).")
    ap.add_argument("reference", metavar="REFERENCE_DIR",
                    help="directory of the independent implementation (ref_nonlocal.py, prepare.py, common_io.py)")
    ap.add_argument("mesh", metavar="MESH.off", help="the mesh to sample (the fixture: CGAL's fandisk_large.off)")
    ap.add_argument("outdir", metavar="OUTDIR")
    ap.add_argument("--n", type=int, default=400)
    ap.add_argument("--K", type=int, default=30)
    ap.add_argument("--theta", type=float, default=0.05)
    args = ap.parse_args()
    missing = [f for f in ("ref_nonlocal.py", "prepare.py", "common_io.py")
               if not os.path.isfile(os.path.join(args.reference, f))]
    if missing:
        ap.error("REFERENCE_DIR %r does not hold %s: give the directory of the independent "
                 "implementation of the paper (see test/data/crosscheck/README.md)"
                 % (args.reference, ", ".join(missing)))
    if not os.path.isfile(args.mesh):
        ap.error("cannot read the mesh %r" % args.mesh)
    sys.path.insert(0, os.path.abspath(args.reference))
    import ref_nonlocal as ref
    from common_io import read_xyz

    tmp = tempfile.mkdtemp()
    subprocess.check_call([sys.executable, os.path.join(args.reference, "prepare.py"), args.mesh, tmp,
                           "--n", str(args.n), "--levels", "0.01", "--seed", "0", "--name", "m"],
                          stdout=subprocess.DEVNULL)
    P = read_xyz(os.path.join(tmp, "m_n0.010.xyz"))
    lo, hi = P.min(axis=0), P.max(axis=0)
    P = (P - 0.5 * (lo + hi)) / np.linalg.norm(hi - lo)

    K, theta = args.K, args.theta
    idx = ref.knn_patches(P, K)
    X = P[idx]
    mean = X.mean(axis=1)
    Mc = X - mean[:, None, :]
    L, S, _ = ref.rpca_batch(np.transpose(Mc, (0, 2, 1)), lam=1.0 / np.sqrt(3.0))
    v = np.linalg.svd(L, compute_uv=False)
    F = ref.canonical_maps(Mc)
    O = np.einsum("nij,nkj->nki", F, Mc)
    c0 = np.einsum("nij,nj->ni", F, P - mean)
    E, valid = ref.octant_pca(O, which="largest", center=True)
    mask = ref.similar_mask_block(v, 0, len(P), theta)
    I, J = np.nonzero(mask)
    sig = ref.pair_sigmas(I, J, E, valid)
    best = ref.pick_flip(sig, 1, 1e-9)
    ties = (sig <= sig.min(axis=1, keepdims=True) + 1e-9).sum(axis=1) > 1
    aligned = np.einsum("nji,nj->ni", F[I], ref.FLIPS[best] * c0[J])

    class A:  # the reference's command-line defaults, with this fixture's lambda
        rpca_lambda = str(1.0 / np.sqrt(3.0))
        rpca_variant = "lin"
        octant_eig = "largest"
        octant_center = 1
        pair_chunk = 200000
        block_elems = 1.5e6
        dense_threshold = 0.1
        tie_tol = 1e-9
    out, _ = ref.filter_iteration(P, K, theta, A())

    os.makedirs(args.outdir, exist_ok=True)
    np.savetxt(os.path.join(args.outdir, "input.xyz"), P, fmt="%.17g")
    np.savetxt(os.path.join(args.outdir, "descriptors.txt"), v, fmt="%.17g")
    np.savetxt(os.path.join(args.outdir, "pairs.txt"),
               np.column_stack([I, J, ties.astype(int), aligned]), fmt=["%d", "%d", "%d", "%.17g", "%.17g", "%.17g"])
    np.savetxt(os.path.join(args.outdir, "output.xyz"), out, fmt="%.17g")
    with open(os.path.join(args.outdir, "meta.txt"), "w") as f:
        f.write("%d %.17g\n" % (K, theta))
    print("n %d, K %d, theta %g: %d similar pairs (mean |T| %.1f), %d ties" %
          (len(P), K, theta, len(I), len(I) / len(P), int(ties.sum())))


if __name__ == "__main__":
    main()
