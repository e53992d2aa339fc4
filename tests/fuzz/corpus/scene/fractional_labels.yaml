# stage: evaluate
# expect: 7: holds non-integer value 2.5: not a label volume
mgr: 1
nodes:
  organs:
    type: image.labels
    file: fixtures/fractional.nrrd
