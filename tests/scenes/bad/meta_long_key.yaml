# expect: 4: a MetaImage header key of 300 characters
mgr: 1
nodes:
  ct: {type: image.volume, file: fixtures/long_key.mha}
