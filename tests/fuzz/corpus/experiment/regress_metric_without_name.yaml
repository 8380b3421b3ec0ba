hanimkit: 1
experiment: noname
pipeline: p.yaml
bodies: {manifest: b.tsv}
metrics:
  - better: lower
