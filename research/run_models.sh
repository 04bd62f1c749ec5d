#!/bin/bash
# Runs prototype variants on the 4 models x 2 noise levels (10k points, prepare.py seed 0).
# usage: run_models.sh TAG proto-args...   -> out/<model>_<level>_<TAG>.xyz
cd /tmp/nl4
tag=$1; shift
for m in fandisk_large armadillo bunny00 ChineseDragon-10kv; do for l in 0.010 0.015; do
  /usr/bin/python3 /work/main/research/proto.py d10k/${m}_n$l.xyz out/${m}_n${l}_$tag.xyz "$@" > /dev/null
done; done
