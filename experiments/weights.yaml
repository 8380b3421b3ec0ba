hanimkit: 1
experiment: weights
description: >-
  Which weighting scheme deforms better? Each scheme's weights on the six shared scans (paper
  pipeline body: oriented, cleaned, simplified to 50k faces, holes filled, joints from the
  landmark rules, plane segmentation), put through the 61 documented test poses of pose.test
  under linear blend and under dual quaternion skinning, measured by metrics.deform
  (docs/metrics.md). The weighting schemes of the weights plugin (weights.heat,
  weights.geodesic) join the weights axis when they are built.
pipeline: ../pipelines/deform.yaml
bodies:
  glob: ../../shared/data/bodies/*/scan.ply
variants:
  weights: [weights.rigid, weights.linear]
  deform: [deform.lbs, deform.dqs]
metrics:
  - metrics.deform.volume_error_max
  - {name: metrics.deform.local_volume_ratio_min, better: higher}
  - metrics.deform.local_volume_error_mean
  - {name: metrics.deform.candy_wrapper_min, better: higher}
  - metrics.deform.self_intersections_mean
  - metrics.deform.self_intersections_max
  - metrics.deform.self_intersection_area_fraction_max
  - metrics.deform.inverted_faces_mean
  - metrics.deform.dirichlet_energy
  - metrics.deform.weight_mass_outside_top4_max
  - metrics.deform.self_intersections_rest
  - metrics.deform.wall_s
