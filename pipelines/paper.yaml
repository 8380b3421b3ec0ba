hanimkit: 1
name: paper
description: >-
  The original pipeline: a scan and its CAESAR landmarks (or the built-in synthetic body) to an
  animatable H-Anim 2.0 humanoid: orient, clean, simplify to 50k faces, fill the holes (Liepa)
  and colour the patches from the scan, joints from landmark rules, plane segmentation, linear
  skin weights, body measurements, X3D, VRML and glTF export.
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
  glb: body.glb
  landmarks: landmarks.tsv
  joints: joints.tsv
  preview: preview.png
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
  # stature, girths, arm length, crotch height, volume and area (docs/metrics.md)
  - id: metrics.anthropometry
  - id: skeleton.landmarks
    options: {rules: default}
  - id: segment.planes
    unless: planes
  - id: segment.planes
    label: segment.planes.override
    if: planes
    options: {planes: "${input.planes}"}
  - id: weights.linear
  - id: export.x3d
    options: {path: "${output.x3d}"}
  - id: export.vrml
    options: {path: "${output.wrl}"}
  - id: export.gltf
    options: {path: "${output.glb}", pipeline: paper}
  - id: write.landmarks
    options: {path: "${output.landmarks}"}
  - id: write.joints
    options: {path: "${output.joints}"}
  - id: render.preview
    options: {path: "${output.preview}"}
