# expect: 4: truncated: expected 8367 bytes (175 of header + 16 x 16 x 16 x 1 int16), the file has 275
mgr: 1
nodes:
  ct: {type: image.volume, file: fixtures/truncated.nrrd}
