#!/bin/sh
# The study of docs/results/closure-2d-3d: contact.rolling_friction of the 2D slice fitted to
# the 3D slab at the standard point, and checked at 80, 90 and 100 % of critical, 45 % filling and on the
# 0.254 m validation mill (1 discarded and 3 measured revolutions per run, each scene's seed).
# Run from the repository root; OUT is reused (finished runs are kept).
OUT=${1:-closure-2d-3d}
exec nice -n 10 build/bin/millsim calibrate closure examples/scenes/standard.toml \
  --check examples/studies/closure_2d_3d/standard_80.toml \
  --check examples/studies/closure_2d_3d/standard_90.toml \
  --check examples/studies/closure_2d_3d/standard_100.toml \
  --check examples/validation/mill_0254.toml \
  --check examples/studies/closure_2d_3d/standard_fill45.toml \
  --parameter contact.rolling_friction --bounds 0,0.15 \
  --set run.settle_revolutions=1 --set run.revolutions=3 \
  --samples 8 --jobs 1 --output "$OUT"
