# image.field given a scalar volume's file.
# expect: 5: has 1 component per voxel; a displacement field has 3
mgr: 1
nodes:
  h: {type: image.field, file: fixtures/small.nrrd}
