hanimkit: 1
experiment: weights
description: >-
  Which weighting scheme deforms better? Each scheme's weights on the six shared scans (paper
  pipeline body: oriented, cleaned, simplified to 50k faces, holes filled, joints from the
  landmark rules, plane segmentation), put through the 61 documented test poses of pose.test
  under linear blend and under dual quaternion skinning, measured by metrics.deform
  (docs/metrics.md). Four schemes: the plane segmentation's rigid and linear weights
  (plugins/hanim) and the weights plugin's bone heat and geodesic voxel binding. With each
  body's clean.ply, metrics.deform_reference also compares the posed body with the same poses
  skinned with MakeHuman's artist weights.
pipeline: ../pipelines/deform.yaml
data: ../../shared/data             # relative to this file; --data DIR overrides it
bodies:
  glob: ${data}/bodies/*/scan.ply   # the six shared scans (landmarks pair by stem) ...
  inputs: {clean: "${body_dir}/clean.ply"}   # ... with clean.ply for the reference rig
variants:
  weights: [weights.rigid, weights.linear, weights.heat, weights.geodesic]
  deform: [deform.lbs, deform.dqs]
# metrics.deform and metrics.deform_reference declare no directions yet (docs/metrics.md
# says which way each improves)
metrics:
  - {name: metrics.deform.volume_error_max, better: lower}
  - {name: metrics.deform.local_volume_ratio_min, better: higher}
  - {name: metrics.deform.local_volume_error_mean, better: lower}
  - {name: metrics.deform.candy_wrapper_min, better: higher}
  - {name: metrics.deform.self_intersections_mean, better: lower}
  - {name: metrics.deform.self_intersections_max, better: lower}
  - {name: metrics.deform.self_intersection_area_fraction_max, better: lower}
  - {name: metrics.deform.inverted_faces_mean, better: lower}
  - {name: metrics.deform.dirichlet_energy, better: lower}
  - {name: metrics.deform.weight_mass_outside_top4_max, better: lower}
  - {name: metrics.deform.self_intersections_rest, better: lower}
  - {name: metrics.deform_reference.ref_distance_mean_mm, better: lower}
  - {name: metrics.deform_reference.ref_distance_p95_mm, better: lower}
  - {name: metrics.deform_reference.ref_distance_max_mm, better: lower}
  - metrics.deform.wall_s
