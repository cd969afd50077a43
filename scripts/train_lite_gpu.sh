#!/usr/bin/env bash
# Train the large lite configuration on a GPU machine (same code as `anypart train lite`; the shipped weights are
# the small one, trained on 2 CPU cores). Rendering stays on the CPU (pybullet): more scenes take longer to make
# than to learn from. Usage: scripts/train_lite_gpu.sh [OUT_DIR]
set -euo pipefail
OUT="${1:-out/lite-large}"
anypart train lite --size large --device cuda --threads "$(nproc)" --scenes 12000 --steps 12000 --seed 0 --out-dir "$OUT"
anypart bench vision --generate out/vision_eval11 --variants 1 --variant-seed 11 --n-single 40 --n-multi 12
ANYPART_LITE_DIR="$OUT" anypart bench vision --dataset out/vision_eval11 --detector lite --segmenter lite --json \
  > "$OUT/vision_seed11.json"
