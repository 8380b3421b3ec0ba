hanimkit: 1
name: fill
description: >-
  Read a scan (or make the built-in synthetic body with its scanner holes), clean it, fill every
  hole (Liepa: minimum-weight triangulation, refinement, biharmonic fairing), colour the patches
  from the scan, check that the result is a closed 2-manifold, and write it in the input's own
  frame and units, so it compares directly with a ground-truth surface such as clean.ply. With
  -i truth=clean.ply, metrics.patch_error measures the patches against that surface.
inputs:
  mesh:
    required: false
    help: "scan mesh (PLY, PLY.GZ); without it, the built-in synthetic body (holes on)"
  truth:
    required: false
    help: "ground-truth surface in the scan's frame and units (a body's clean.ply)"
outputs:
  filled: filled.ply
stages:
  - id: synth.body
    unless: mesh
    options: {holes: true}
  - id: read.ply
    if: mesh
    options: {path: "${input.mesh}"}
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
