#!/usr/bin/python3
"""Issue-4 prototype: oriented frames + height-ring descriptor + normal-height non-local update.

All along the oriented PCA normal n_i of the K-NN patch of p_i (MST-propagated signs):
  h_k   = (p_k - mean_i).n_i   heights over the patch's own PCA plane,
  rho_k = tangential distance of p_k from p_i;
  descriptor D_i = per radial ring r (edges rho/r0 in RINGS, r0 = median K-NN radius):
           ring mean height, |1st| and |2nd| angular harmonic of the heights (rotation invariant
           about n_i), the centre point itself excluded (its noise must not choose its peers);
  noise  sigma = median over patches of the RMS residual of a local quadric fit (dof corrected);
  z      = D / (sigma / sqrt(expected ring count)), so |z_i - z_j|^2 ~ 2 chi^2_dim for equal shapes;
  T_i    = { j : |z_i - z_j|^2 < tau * 2 * dim }     (or k-NN / all for the ablation);
  update (along n_i), target height t_i over i's PCA plane:
     plane : t_i = mean_{T_i} c_j                    c_j = centre height of p_j over its own plane
     resid : t_i = a_i + mean_{T_i} (c_j - a_j)      a_j = quadric fit value at the centre
     fit   : t_i = mean_{T_i} a_j
     jet   : t_i = a_i   (local only, about CGAL jet)
  p_i += alpha (t_i - c_i) n_i
Usage: proto.py IN.xyz OUT.xyz [--K 50] [--update plane] [--sim desc|knn|all] [--tau 1.5] [--iters 1]
"""
import argparse, sys, time
import numpy as np
from scipy.spatial import cKDTree
sys.path.insert(0, "/work/shared/reference")
from common_io import read_xyz, write_xyz  # noqa
from ref_variants import mst_orient  # noqa


def frames(P, K):
    _, idx = cKDTree(P).query(P, k=K)
    X = P[idx]
    mean = X.mean(axis=1)
    Mc = X - mean[:, None, :]
    C = np.einsum("nki,nkj->nij", Mc, Mc)
    w, V = np.linalg.eigh(C)
    n = V[:, :, 0]
    return idx, X, mean, n, V


def local_coords(P, X, mean, n, V, orient_sign):
    n = n * orient_sign[:, None]
    t1 = V[:, :, 2]
    t2 = np.cross(n, t1)
    D = X - P[:, None, :]
    u = np.einsum("nkj,nj->nk", D, t1)
    v = np.einsum("nkj,nj->nk", D, t2)
    h = np.einsum("nkj,nj->nk", X - mean[:, None, :], n)
    c = np.einsum("nj,nj->n", P - mean, n)
    return n, u, v, h, c


LOO = [False]


def quad_fit(u, v, h, self_mask, r0):
    """LSQ h = a + b u + c v + d u^2 + e uv + f v^2 (all K points incl. centre, like jet).
    Returns value at the centre a, and the dof-corrected RMS residual."""
    s = r0
    U, Vv = u / s, v / s
    A = np.stack([np.ones_like(U), U, Vv, U * U, U * Vv, Vv * Vv], axis=2)  # N,K,6
    W = (~self_mask).astype(float) if LOO[0] else np.ones_like(u)
    AtA = np.einsum("nki,nkj,nk->nij", A, A, W) + 1e-9 * np.eye(6)
    Atb = np.einsum("nki,nk,nk->ni", A, h, W)
    coef = np.linalg.solve(AtA, Atb[:, :, None])[:, :, 0]
    res = h - np.einsum("nki,ni->nk", A, coef)
    K = u.shape[1]
    rms = np.sqrt((res ** 2 * W).sum(axis=1) / (W.sum(axis=1) - 6))
    return coef[:, 0], rms, res


def descriptor(u, v, h, self_mask, r0, rings, harm):
    rho = np.sqrt(u * u + v * v) / r0
    phi = np.arctan2(v, u)
    feats, counts = [], []
    edges = list(rings) + [np.inf]
    for r in range(len(rings)):
        m = (rho >= edges[r]) & (rho < edges[r + 1]) & ~self_mask
        cnt = m.sum(axis=1)
        cs = np.maximum(cnt, 1)
        feats.append((h * m).sum(axis=1) / cs); counts.append(cnt)
        for q in range(1, harm + 1):
            cr = (h * m * np.cos(q * phi)).sum(axis=1) / cs
            sr = (h * m * np.sin(q * phi)).sum(axis=1) / cs
            feats.append(2 * np.sqrt(cr * cr + sr * sr)); counts.append(cnt / 2.0)
    return np.stack(feats, axis=1), np.stack(counts, axis=1).astype(float)


def similar_sets(Z, tau, block=800, cap=0):
    N, dim = Z.shape
    thr = tau * 2.0 * dim
    sq = (Z * Z).sum(axis=1)
    T = []
    for b0 in range(0, N, block):
        b1 = min(N, b0 + block)
        d2 = sq[b0:b1, None] + sq[None, :] - 2.0 * Z[b0:b1] @ Z.T
        for r in range(b1 - b0):
            j = np.nonzero(d2[r] < thr)[0]
            if cap and len(j) > cap:
                j = j[np.argsort(d2[r, j])[:cap]]
            T.append(j)
    return T


def one_iteration(P, a, sigma_fixed=None, T_fixed=None, log=print):
    N = len(P)
    t0 = time.time()
    idx, X, mean, n0, V = frames(P, a.K)
    sg = mst_orient(P, n0, k=a.mst_k)
    n, u, v, h, c = local_coords(P, X, mean, n0, V, sg)
    self_mask = idx == np.arange(N)[:, None]
    r0 = np.median(np.sqrt(u * u + v * v).max(axis=1))
    LOO[0] = a.loo
    af, rms, res = quad_fit(u, v, h, self_mask, r0)
    sigma = np.median(rms) if sigma_fixed is None else sigma_fixed
    if a.desc == "height":
        D, cnt = descriptor(u, v, h, self_mask, r0, a.rings, a.harm)
    elif a.desc == "resid":
        D, cnt = descriptor(u, v, res, self_mask, r0, a.rings, a.harm)
    else:
        D1, c1 = descriptor(u, v, h, self_mask, r0, a.rings, a.harm)
        D2, c2 = descriptor(u, v, res, self_mask, r0, a.rings, a.harm)
        D, cnt = np.hstack([D1, D2]), np.hstack([c1, c2])
    ecnt = np.maximum(np.median(cnt, axis=0), 1.0)
    Z = D * np.sqrt(ecnt)[None, :] / sigma
    t1 = time.time()
    if T_fixed is not None:
        T = T_fixed
    elif a.sim == "desc":
        T = similar_sets(Z, a.tau, cap=a.cap)
    elif a.sim == "window":
        _, W = cKDTree(P).query(P, k=a.window)
        W = W[:, a.skip:]
        d2 = ((Z[W] - Z[:, None, :]) ** 2).sum(axis=2)
        if a.weights == "gauss":
            WT = np.exp(-d2 / (2.0 * a.tau * 2.0 * Z.shape[1]))
            T = ("w", W, WT)
        else:
            keep = d2 < a.tau * 2.0 * Z.shape[1]
            T = [W[i][keep[i]] for i in range(N)]
    elif a.sim == "knn":
        T = [idx[i] for i in range(N)]
    elif a.sim == "all":
        T = None
    elif a.sim == "self":
        T = [np.array([i]) for i in range(N)]
    t2 = time.time()
    if a.update == "jet":
        val_j = None
    elif a.update == "plane":
        val_j = c
    elif a.update == "fit":
        val_j = af
    elif a.update == "resid":
        val_j = c - af
    if val_j is not None:
        if isinstance(T, tuple):
            _, W, WT = T
            sw = WT.sum(axis=1)
            m = (WT * val_j[W]).sum(axis=1) / sw
            sizes = sw
            if a.shrink > 0 and a.update == "resid":
                # Wiener-style shrinkage of the correction: keep it only where it stands out
                # from the noise of a weighted mean of residuals
                s_r2 = (1.4826 * np.median(np.abs(val_j))) ** 2
                var_m = s_r2 * (WT ** 2).sum(axis=1) / sw ** 2
                m = m * m * m / (m * m + a.shrink * var_m + 1e-300)
        elif T is None:
            m = np.full(N, val_j.mean())
            sizes = np.full(N, N)
        else:
            m = np.array([val_j[t].mean() for t in T])
            sizes = np.array([len(t) for t in T])
    if a.update == "jet":
        tgt = af; sizes = np.ones(N)
    elif a.update == "resid":
        tgt = af + m
    else:
        tgt = m
    Pn = P + a.alpha * (tgt - c)[:, None] * n
    log("  sigma %.5f r0 %.4f |T| mean %.1f median %.0f min %d  move %.5f  t_desc %.1fs t_sim %.1fs" % (
        sigma, r0, sizes.mean(), np.median(sizes), sizes.min(), np.abs(tgt - c).mean() * a.alpha, t1 - t0, t2 - t1))
    return Pn, sigma, T


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("inp"); ap.add_argument("out")
    ap.add_argument("--K", type=int, default=50)
    ap.add_argument("--mst-k", type=int, default=10)
    ap.add_argument("--rings", type=float, nargs="+", default=[0.0, 0.35, 0.6, 0.8])
    ap.add_argument("--harm", type=int, default=2)
    ap.add_argument("--tau", type=float, default=1.5)
    ap.add_argument("--window", type=int, default=200)
    ap.add_argument("--weights", default="hard", choices=["hard", "gauss"])
    ap.add_argument("--shrink", type=float, default=0.0)
    ap.add_argument("--skip", type=int, default=0)
    ap.add_argument("--cap", type=int, default=0)
    ap.add_argument("--sim", default="desc", choices=["desc", "knn", "all", "self", "window"])
    ap.add_argument("--update", default="plane", choices=["plane", "resid", "fit", "jet"])
    ap.add_argument("--desc", default="height", choices=["height", "resid", "both"])
    ap.add_argument("--loo", type=int, default=1)
    ap.add_argument("--alpha", type=float, default=1.0)
    ap.add_argument("--iters", type=int, default=1)
    ap.add_argument("--scheme", type=int, default=1)
    ap.add_argument("--save-iters", action="store_true")
    a = ap.parse_args()
    P = read_xyz(a.inp)
    T = None
    for it in range(a.iters):
        P, s, Tn = one_iteration(P, a, T_fixed=T if a.scheme == 2 else None)
        if it == 0:
            T = Tn
        if a.save_iters:
            write_xyz(a.out + ".it%d.xyz" % (it + 1), P)
    write_xyz(a.out, P)


if __name__ == "__main__":
    main()
