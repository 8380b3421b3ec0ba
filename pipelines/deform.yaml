hanimkit: 1
name: deform
description: >-
  The paper pipeline's skinned body (orient, clean, simplify to 50k faces, fill the holes,
  joints from landmark rules, plane segmentation, linear weights) put through the documented
  test poses, deformed by linear blend skinning (swap the stage labelled deform for deform.dqs,
  the one labelled weights for another weighting scheme)
  and measured by metrics.deform. Writes the rest mesh and one posed mesh (elbow flexed 90
  degrees) as PLY.
inputs:
  mesh:
    help: "scan mesh (PLY, PLY.GZ); without it, the built-in synthetic body"
  landmarks:
    help: "CAESAR .lnd landmark file; needed with mesh"
  clean:
    help: >-
      the shared body's clean.ply: with it, metrics.deform_reference also poses the body with
      MakeHuman's artist weights and reports the vertex distance (mm)
  makehuman_weights:
    default: ../../shared/data/makehuman/skin_weights.json.gz
    help: "MakeHuman skin_weights.json.gz (default rig beside it), for metrics.deform_reference"
outputs:
  rest: rest.ply
  posed: posed.ply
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
  - id: colour.transfer
    options: {method: nearest}
  - id: skeleton.landmarks
    options: {rules: default}
  - id: segment.planes
  - id: weights.linear        # label weights: experiments swap it for another scheme
    label: weights
  - id: pose.test
  - id: deform.lbs
    label: deform
  - id: metrics.deform
  - id: metrics.deform_reference      # the same poses skinned with the artist weights
    if: clean
    options: {clean: "${input.clean}", weights: "${input.makehuman_weights}"}
  - id: write.ply
    options: {path: "${output.rest}"}
  - id: write.ply
    label: write.posed
    options: {path: "${output.posed}", pose: l_elbow_flex_090}
  - id: render.preview                # the posed body: an experiment report shows each scheme
    options: {path: "${output.preview}", pose: l_elbow_flex_090, landmarks: false, skeleton: false}
