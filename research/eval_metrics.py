#!/usr/bin/python3
"""Metrics for issue-4 research (numpy/scipy only), all in prepare.py's normalised frame.

  CD     reference metrics.py chamfer (squared NN both ways)          reported x1e5
  MSEr   reference metrics.py MSE (GT->pred, squared 10-NN)            reported x1e3
  MSE10  Pointfilter's: mean over pred of mean unsquared dist to 10 nearest GT   x1e3
  P2S    mean exact point-to-mesh distance of pred points                x1e3
  P2Se   same, restricted to points whose GT sample lies within 2% of the bbox
         diagonal of a sharp mesh edge (dihedral angle between face normals > --sharp deg)
         (index correspondence: prepare.py keeps the order, filters keep the order)

Usage: eval_metrics.py GT.xyz MESH.off PRED.xyz [PRED2 ...] [--sharp 30]
"""
import argparse, os, sys
import numpy as np
from scipy.spatial import cKDTree
sys.path.insert(0, "/work/shared/reference")
from common_io import read_xyz, read_off  # noqa
from prepare import normalise_mesh  # noqa


def seg_dist(P, A, B):
    AB = B - A
    t = np.einsum("ij,ij->i", P - A, AB) / np.maximum(np.einsum("ij,ij->i", AB, AB), 1e-300)
    t = np.clip(t, 0, 1)
    C = A + t[:, None] * AB
    return np.linalg.norm(P - C, axis=1)


def tri_dist(P, A, B, C):
    n = np.cross(B - A, C - A)
    nn = np.linalg.norm(n, axis=1)
    n = n / np.maximum(nn, 1e-300)[:, None]
    d = np.einsum("ij,ij->i", P - A, n)
    Q = P - d[:, None] * n
    # barycentric inside test
    def side(U, V):
        return np.einsum("ij,ij->i", np.cross(V - U, Q - U), n)
    inside = (side(A, B) >= 0) & (side(B, C) >= 0) & (side(C, A) >= 0)
    e = np.minimum(np.minimum(seg_dist(P, A, B), seg_dist(P, B, C)), seg_dist(P, C, A))
    return np.where(inside, np.abs(d), e)


class Mesh:
    def __init__(self, path):
        V, F = read_off(path)
        V, _, _ = normalise_mesh(V, F)
        self.V, self.F = V, F
        self.cent = V[F].mean(axis=1)
        self.rad = np.linalg.norm(V[F] - self.cent[:, None, :], axis=2).max(axis=1)
        self.tree = cKDTree(self.cent)
        self.rmax = self.rad.max()

    def dist(self, P, k=24):
        k = min(k, len(self.F))
        dc, idx = self.tree.query(P, k=k)
        best = np.full(len(P), np.inf)
        for j in range(k):
            f = self.F[idx[:, j]]
            best = np.minimum(best, tri_dist(P, self.V[f[:, 0]], self.V[f[:, 1]], self.V[f[:, 2]]))
        # any triangle not checked is at least dc[:, -1] - rmax away
        bad = best > dc[:, -1] - self.rmax
        if bad.any():
            sub = np.nonzero(bad)[0]
            cands = self.tree.query_ball_point(P[sub], best[sub] + self.rmax)
            for i, c in zip(sub, cands):  # exact fallback over every triangle that can be closer
                f = self.F[np.asarray(c, dtype=np.int64)]
                Pi = np.repeat(P[i:i + 1], len(f), axis=0)
                best[i] = min(best[i], tri_dist(Pi, self.V[f[:, 0]], self.V[f[:, 1]], self.V[f[:, 2]]).min())
        return best

    def sharp_edges(self, deg):
        F = self.F
        fn = np.cross(self.V[F[:, 1]] - self.V[F[:, 0]], self.V[F[:, 2]] - self.V[F[:, 0]])
        fn /= np.maximum(np.linalg.norm(fn, axis=1), 1e-300)[:, None]
        E = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])
        fid = np.tile(np.arange(len(F)), 3)
        key = np.sort(E, axis=1)
        order = np.lexsort((key[:, 1], key[:, 0]))
        key, fid = key[order], fid[order]
        same = (key[1:] == key[:-1]).all(axis=1)
        i = np.nonzero(same)[0]
        cosang = np.einsum("ij,ij->i", fn[fid[i]], fn[fid[i + 1]])
        sharp = cosang < np.cos(np.radians(deg))
        return key[i[sharp]]

    def near_sharp_mask(self, G, radius, deg):
        E = self.sharp_edges(deg)
        if len(E) == 0:
            return np.zeros(len(G), dtype=bool)
        A, B = self.V[E[:, 0]], self.V[E[:, 1]]
        mid = 0.5 * (A + B)
        half = 0.5 * np.linalg.norm(B - A, axis=1).max()
        tree = cKDTree(mid)
        cand = tree.query_ball_point(G, radius + half)
        m = np.zeros(len(G), dtype=bool)
        for i, c in enumerate(cand):
            if c:
                c = np.asarray(c)
                m[i] = seg_dist(np.repeat(G[i:i + 1], len(c), 0), A[c], B[c]).min() <= radius
        return m


def metrics(gt, pred, mesh=None, mask=None):
    d1, _ = cKDTree(pred).query(gt, k=1)
    d2, _ = cKDTree(gt).query(pred, k=1)
    cd = np.mean(d1 ** 2) + np.mean(d2 ** 2)
    d10, _ = cKDTree(pred).query(gt, k=10)
    mser = np.mean(np.mean(d10 ** 2, axis=1))
    g10, _ = cKDTree(gt).query(pred, k=10)
    mse10 = np.mean(np.mean(g10, axis=1))
    r = dict(cd=cd * 1e5, mser=mser * 1e3, mse10=mse10 * 1e3)
    if mesh is not None:
        dd = mesh.dist(pred)
        r["p2s"] = dd.mean() * 1e3
        if mask is not None and mask.any():
            r["p2se"] = dd[mask].mean() * 1e3
    return r


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("gt"); ap.add_argument("mesh"); ap.add_argument("preds", nargs="+")
    ap.add_argument("--sharp", type=float, default=30.0)
    a = ap.parse_args()
    gt = read_xyz(a.gt)
    mesh = Mesh(a.mesh)
    diag = np.linalg.norm(mesh.V.max(0) - mesh.V.min(0))
    mask = mesh.near_sharp_mask(gt, 0.02 * diag, a.sharp)
    print("# near-sharp points: %d / %d" % (mask.sum(), len(gt)))
    for p in a.preds:
        r = metrics(gt, read_xyz(p), mesh, mask)
        print("%-50s CD %7.3f MSEr %6.4f MSE10 %6.3f P2S %6.3f P2Se %s" % (
            os.path.basename(p), r["cd"], r["mser"], r["mse10"], r["p2s"],
            ("%6.3f" % r["p2se"]) if "p2se" in r else "-"))
