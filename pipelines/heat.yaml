hanimkit: 1
name: heat
description: >-
  The paper pipeline with bone heat skin weights (weights.heat, Baran & Popovic 2007) in place
  of the paper's linear blend across the segmentation planes: orient, clean, simplify to 50k
  faces, fill the holes and colour the patches, joints from landmark rules, plane segmentation
  (kept for the export's segments), bone heat weights, X3D and VRML export.
inputs:
  mesh:
    help: "scan mesh (PLY, PLY.GZ); without it, the built-in synthetic body"
  landmarks:
    help: "CAESAR .lnd landmark file; needed with mesh"
  planes:
    help: "optional per-body YAML plane file for segment.planes (arms touching the torso)"
outputs:
  x3d: body.x3d
  wrl: body.wrl
  landmarks: landmarks.tsv
  joints: joints.tsv
stages:
  - id: synth.body
    unless: mesh
  - id: read.ply
    if: mesh
    options: {path: "${input.mesh}"}
  - id: read.lnd
    if: landmarks
    options: {path: "${input.landmarks}"}
  - id: orient.landmarks
  - id: clean.mesh
  - id: simplify.qem
    options: {target_faces: 50000}
  - id: holefill.liepa
  # The original work took the nearest scan vertex's colour; --set colour.transfer.method=harmonic
  # blends each patch from its border instead (no shirt colour in the armpits).
  - id: colour.transfer
    options: {method: nearest}
  - id: metrics.closed
  - id: skeleton.landmarks
    options: {rules: default}
  - id: segment.planes
    unless: planes
  - id: segment.planes
    label: segment.planes.override
    if: planes
    options: {planes: "${input.planes}"}
  - id: weights.heat
  - id: export.x3d
    options: {path: "${output.x3d}"}
  - id: export.vrml
    options: {path: "${output.wrl}"}
  - id: write.landmarks
    options: {path: "${output.landmarks}"}
  - id: write.joints
    options: {path: "${output.joints}"}
