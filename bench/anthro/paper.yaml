hanimkit: 1
name: anthro-paper
description: >-
  pipelines/paper.yaml's mesh processing (orient, clean, simplify to 50k faces, Liepa hole
  filling) and then metrics.anthropometry on the processed body. The stages after it in the
  paper pipeline (skeleton, segmentation, weights, export) do not move the mesh.
inputs:
  mesh: {required: true, help: "scan.ply"}
  landmarks: {required: true, help: "scan.lnd"}
stages:
  - id: read.ply
    options: {path: "${input.mesh}"}
  - id: read.lnd
    options: {path: "${input.landmarks}"}
  - id: orient.landmarks
  - id: clean.mesh
  - id: simplify.qem
    options: {target_faces: 50000}
  - id: holefill.liepa
  - id: metrics.closed
  - id: metrics.anthropometry
