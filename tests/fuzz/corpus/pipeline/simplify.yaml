hanimkit: 1
name: simplify
description: >-
  Read a scan mesh and simplify it to 50000 triangles with quadric edge collapse that keeps the
  colours, the hole borders and the topology; written in the input's own frame and units, and
  measured against the original scan (distances in mm, colour RMS, mesh quality).
inputs:
  mesh:
    required: true
    help: "scan mesh (PLY, PLY.GZ)"
outputs:
  simplified: simplified.ply
stages:
  - id: read.ply
    options: {path: "${input.mesh}"}
  - id: simplify.qem
    options: {target_faces: 50000}
  # The reader kept the original scan as the reference: the report records simplify.rms_mm etc.
  - id: metrics.distance
    label: simplify
  - id: write.ply
    options: {path: "${output.simplified}"}
