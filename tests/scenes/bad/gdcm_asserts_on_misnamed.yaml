# expect: 4: not a readable MetaImage file
mgr: 1
nodes:
  ct: {type: image.volume, file: fixtures/gdcm_bait.mha}
