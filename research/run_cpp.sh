#!/bin/bash
# usage: run_cpp.sh TAG nl_driver-options...  -> /tmp/nl4/out/<model>_n<level>_<TAG>.xyz (+ .log)
cd /tmp/nl4
tag=$1; shift
for m in fandisk_large armadillo bunny00 ChineseDragon-10kv; do for l in 0.010 0.015; do
  ./nl_driver d10k/${m}_n$l.xyz out/${m}_n${l}_$tag.xyz "$@" 2> out/${m}_n${l}_$tag.log
done; done
