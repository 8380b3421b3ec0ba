hanimkit: 1
experiment: synth
description: synthetic bodies
pipeline: p.yaml
bodies:
  synthetic: 4
  first_seed: 10
variants:
  simplify.qem.target_faces: [1000, 5000]
  simplify.qem.strategy: [greedy, passes]
metrics:
  - simplify.rms_mm
  - {name: simplify.hausdorff_mm, better: lower}
