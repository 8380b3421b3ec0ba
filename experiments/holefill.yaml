hanimkit: 1
experiment: holefill
description: >-
  Which hole filler reconstructs the scanner's holes closer to the true surface? Each shared
  scan is cleaned and filled by Liepa's minimum-weight triangulation with fairing
  (holefill.liepa) and by volumetric diffusion of a signed distance field (holefill.volumetric);
  metrics.patch_error measures the new patches against the body's hole-free clean.ply.
pipeline: ../pipelines/fill.yaml
data: ../../shared/data             # relative to this file; --data DIR overrides it
bodies:
  glob: ${data}/bodies/*/scan.ply
  inputs: {truth: "${body_dir}/clean.ply", landmarks: "${body_dir}/scan.lnd"}
variants:
  - name: liepa                     # the base pipeline: the baseline
  - name: volumetric
    stages: {holefill: holefill.volumetric}
baseline: liepa
repeats: 3
seed: 1
metrics:
  - metrics.patch_error.patch_rms_mm
  - metrics.patch_error.patch_max_mm
  - {name: metrics.closed.watertight, better: higher}
  - holefill.new_triangles
  - holefill.wall_s
  - holefill.cpu_s
  - run.wall_s
