#!/usr/bin/env python3
"""Means of a PU-Net benchmark run over the two halves of the training split (split.txt).

    benchmark/punet/split_means.py RESULTS.csv [MORE.csv ...] [--methods a,b] [--out TABLE.md]

Reads the per-shape rows (results.csv of nonlocal_punet_benchmark; a later file's row replaces an
earlier one's for the same shape, size, noise and method, so that a run of the default call can be
read over a run of the peers), and prints, per cell (size, noise) and method, the mean CD and P2M
(x1e4) of the tuning half and of the checking half, and how many shapes of each half are worse
than their noisy input in CD or in P2M. Python 3 standard library only.
"""
import argparse
import csv
import os
import sys
from collections import defaultdict


def read_split(path):
    halves = {}
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line or line.startswith('#'):
                continue
            name, _, shapes = line.partition(':')
            halves[name.strip()] = shapes.split()
    return halves


def read_rows(paths):
    rows = {}
    for path in paths:
        with open(path, newline='') as f:
            for r in csv.DictReader(f):
                key = (r['shape'], int(r['n']), float(r['noise']), r['method'])
                rows[key] = (float(r['cd_x1e4']), float(r['p2m_x1e4']))
    return rows


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('results', nargs='+')
    ap.add_argument('--split', default=os.path.join(here, 'split.txt'))
    ap.add_argument('--methods', help='methods to report, comma-separated (default: all)')
    ap.add_argument('--out', help='also write the table to this file')
    a = ap.parse_args()
    halves = read_split(a.split)
    rows = read_rows(a.results)
    methods = a.methods.split(',') if a.methods else sorted({k[3] for k in rows}, key=lambda m: (m != 'noisy', m))
    cells = sorted({(k[1], k[2]) for k in rows})
    names = list(halves)
    lines = ['| cell | method | ' + ' | '.join(f'{h} CD / P2M (shapes)' for h in names) +
             ' | ' + ' | '.join(f'{h}: worse than noisy' for h in names) + ' |',
             '|---|---|' + '---|' * (2 * len(names))]
    for n, noise in cells:
        for m in methods:
            means, worse = [], []
            for h in names:
                vals = [(s, rows[(s, n, noise, m)]) for s in halves[h] if (s, n, noise, m) in rows]
                if not vals:
                    means.append('–')
                    worse.append('–')
                    continue
                cd = sum(v[0] for _, v in vals) / len(vals)
                p2m = sum(v[1] for _, v in vals) / len(vals)
                means.append(f'{cd:.3f} / {p2m:.3f} ({len(vals)})')
                bad = [s for s, v in vals if (s, n, noise, 'noisy') in rows and
                       (v[0] > rows[(s, n, noise, 'noisy')][0] or v[1] > rows[(s, n, noise, 'noisy')][1])]
                worse.append(', '.join(bad) if bad else 'none')
            if all(x == '–' for x in means):
                continue
            lines.append(f'| {n // 1000}k {noise * 100:g}% | {m} | ' + ' | '.join(means) + ' | ' +
                         ' | '.join(worse) + ' |')
    text = '\n'.join(lines) + '\n'
    sys.stdout.write(text)
    if a.out:
        with open(a.out, 'w') as f:
            f.write(text)


if __name__ == '__main__':
    main()
