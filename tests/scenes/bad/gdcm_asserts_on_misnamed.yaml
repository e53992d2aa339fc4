# expect: 4: a NUL byte in a MetaImage header key
mgr: 1
nodes:
  ct: {type: image.volume, file: fixtures/gdcm_bait.mha}
