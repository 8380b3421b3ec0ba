hanimkit: 1
name: simplify
description: >-
  Read a scan mesh and simplify it to 50000 triangles with quadric edge collapse that keeps the
  colours, the hole borders and the topology; written in the input's own frame and units.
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
  - id: write.ply
    options: {path: "${output.simplified}"}
