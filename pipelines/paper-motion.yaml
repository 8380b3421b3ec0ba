hanimkit: 1
name: paper-motion
description: >-
  paper.yaml plus motion: a BVH capture (-i motion=FILE.bvh) retargeted onto the body's H-Anim
  skeleton (rest pose aligned automatically, root path scaled by leg length, resampled to
  30 fps) and embedded as TimeSensor + interpolator animation in the X3D and VRML files, and
  written as BVH on the H-Anim skeleton. The original pipeline: a scan and its CAESAR landmarks (or the built-in synthetic body) to an
  animatable H-Anim 2.0 humanoid: orient, clean, simplify to 50k faces, fill the holes (Liepa)
  and colour the patches from the scan, joints from landmark rules, plane segmentation, linear
  skin weights, X3D, VRML and glTF export.
inputs:
  mesh:
    help: "scan mesh (PLY, PLY.GZ); without it, the built-in synthetic body"
  landmarks:
    help: "CAESAR .lnd landmark file; needed with mesh"
  motion:
    required: true
    help: "BVH motion capture, e.g. /usr/share/assimp/models/BVH/01_01.bvh (CMU)"
  planes:
    help: "optional per-body YAML plane file for segment.planes (arms touching the torso)"
outputs:
  x3d: body.x3d
  wrl: body.wrl
  glb: body.glb
  segmentation: segmentation.json
  landmarks: landmarks.tsv
  joints: joints.tsv
  preview: preview.png
  motion: motion.bvh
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
  # segmentation.json: the planes and plane rules, for the plane editor of `hanimkit view`
  - id: segment.planes
    unless: planes
    options: {write_rules: "${output.segmentation}"}
  - id: segment.planes
    label: segment.planes.override
    if: planes
    options: {planes: "${input.planes}", write_rules: "${output.segmentation}"}
  - id: weights.linear
  - id: read.bvh
    options: {path: "${input.motion}"}
  - id: motion.retarget
    options: {fps: 30}
  - id: export.x3d
    options: {path: "${output.x3d}"}
  - id: export.vrml
    options: {path: "${output.wrl}"}
  - id: export.gltf
    options: {path: "${output.glb}", pipeline: paper-motion}
  - id: write.landmarks
    options: {path: "${output.landmarks}"}
  - id: write.joints
    options: {path: "${output.joints}"}
  - id: render.preview
    options: {path: "${output.preview}"}
  - id: write.bvh
    options: {path: "${output.motion}"}
