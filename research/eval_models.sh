#!/bin/bash
# usage: eval_models.sh TAG1 TAG2 ...  (prints metrics per model/level)
cd /tmp/nl4
for m in fandisk_large armadillo bunny00 ChineseDragon-10kv; do for l in 0.010 0.015; do
  files=""; for t in "$@"; do files="$files out/${m}_n${l}_$t.xyz"; done
  /usr/bin/python3 /work/main/research/eval_metrics.py d10k/${m}_gt.xyz data/meshes/$m.off $files | grep -v "^#"
done; done
