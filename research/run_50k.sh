#!/bin/bash
# 50k-point comparison: jet (K=50) vs ours (update_rule NORMAL_HEIGHT, 2 iterations, K=50); paper on fandisk 1% for timing.
cd /tmp/nl4
for m in fandisk_large armadillo bunny00 ChineseDragon-10kv; do
  /usr/bin/python3 /work/shared/reference/prepare.py data/meshes/$m.off d50k --n 50000 --levels 0.01 0.015 --seed 0 > /dev/null
done
for m in fandisk_large armadillo bunny00 ChineseDragon-10kv; do for l in 0.010 0.015; do
  ./jet_driver d50k/${m}_n$l.xyz out50/${m}_n${l}_jet.xyz 50 2> out50/${m}_n${l}_jet.log
  ./nl_driver d50k/${m}_n$l.xyz out50/${m}_n${l}_nh2.xyz --public-nh --iters 2 --K 50 2> out50/${m}_n${l}_nh2.log
  ./nl_driver d50k/${m}_n$l.xyz out50/${m}_n${l}_nh1.xyz --public-nh --iters 1 --K 50 2> out50/${m}_n${l}_nh1.log
done; done
./nl_driver d50k/fandisk_large_n0.010.xyz out50/fandisk_large_n0.010_paper.xyz --public --K 50 2> out50/fandisk_large_n0.010_paper.log
