hanimkit: 1
name: anthro-clean
description: >-
  metrics.anthropometry on a ground-truth surface (clean.ply) with the scan's landmarks, in the
  frame orient.landmarks gives the paper pipeline's body.
inputs:
  mesh: {required: true, help: "clean.ply"}
  landmarks: {required: true, help: "scan.lnd"}
stages:
  - id: read.ply
    options: {path: "${input.mesh}"}
  - id: read.lnd
    options: {path: "${input.landmarks}"}
  - id: orient.landmarks
  - id: metrics.anthropometry
