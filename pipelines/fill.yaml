hanimkit: 1
name: fill
description: >-
  Read a scan (or make the built-in synthetic body with its scanner holes), clean it, fill every
  hole (Liepa: minimum-weight triangulation, refinement, biharmonic fairing), colour the patches
  from the scan, check that the result is a closed 2-manifold, and write it in the input's own
  frame and units, so it compares directly with a ground-truth surface such as clean.ply. With
  -i truth=clean.ply, metrics.patch_error measures the patches against that surface. preview.png
  shows the filled body upright: render.preview finds its up axis from the landmarks
  (-i landmarks=scan.lnd; the synthetic body has its own) without turning the mesh.
inputs:
  mesh:
    required: false
    help: "scan mesh (PLY, PLY.GZ); without it, the built-in synthetic body (holes on)"
  landmarks:
    required: false
    help: "CAESAR .lnd landmarks of the scan, for the preview's up and front"
  truth:
    required: false
    help: "ground-truth surface in the scan's frame and units (a body's clean.ply)"
outputs:
  filled: filled.ply
  preview: preview.png
stages:
  - id: synth.body
    unless: mesh
    options: {holes: true}
  - id: read.ply
    if: mesh
    options: {path: "${input.mesh}"}
  - id: read.lnd
    if: landmarks
    options: {path: "${input.landmarks}"}
  - id: clean.mesh
  - id: holefill.liepa
  - id: colour.transfer
    options: {method: harmonic}
  - id: metrics.closed
  - id: metrics.patch_error
    if: truth
    options: {truth: "${input.truth}"}
  - id: write.ply
    options: {path: "${output.filled}"}
  - id: render.preview
    options: {path: "${output.preview}"}
