# expect: 4: not a readable NIfTI file (corrupt, truncated gzip data, or another format)
mgr: 1
nodes:
  ct: {type: image.volume, file: fixtures/corrupt.nii.gz}
