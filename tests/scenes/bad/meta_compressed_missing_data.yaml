# A compressed MetaImage whose separate data file is missing (MetaIO leaked its stream on it).
# expect: 5: its ElementDataFile
mgr: 1
nodes:
  ct: {type: image.volume, file: fixtures/compressed_missing_data.mha}
