# expect: 4: a MetaImage header line without '='
mgr: 1
nodes:
  ct: {type: image.volume, file: fixtures/gdcm_bait.mha}
