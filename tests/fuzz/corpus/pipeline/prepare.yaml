hanimkit: 1
name: prepare
description: >-
  Read a scan and its landmarks (or make the built-in synthetic body), bring both into the
  H-Anim frame (metres, +Y up, facing +Z), clean the mesh, and write both out.
inputs:
  mesh:
    help: "scan mesh (PLY, PLY.GZ); without it, the built-in synthetic body"
  landmarks:
    help: "CAESAR .lnd landmark file; needed with mesh"

outputs:
  mesh: prepared.ply
  landmarks: landmarks.tsv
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
  - id: write.ply
    options: {path: "${output.mesh}"}
  - id: write.landmarks
    options: {path: "${output.landmarks}"}
