hanimkit: 1
experiment: debris-threshold
description: >-
  How much of each shared scan does clean.mesh throw away as floating debris, for three
  component-area thresholds? The islands near the platform and inside holes are 40-510 faces;
  flakes are 1-6 faces.
pipeline: ../pipelines/prepare.yaml
data: ../../shared/data             # relative to this file; --data DIR overrides it
bodies:
  glob: ${data}/bodies/*/scan.ply
variants:
  clean.mesh.min_component_area_fraction: [0.0001, 0.001, 0.01]
metrics:
  - clean.mesh.debris_faces
  - clean.mesh.debris_components
  - {name: clean.mesh.faces, better: higher}
  - orient.landmarks.landmark_distance_median_mm
