# expect: 6: fragments/windoww.glsl': cannot open the fragment
mgr: 1
nodes:
  ct: {type: image.volume, file: fixtures/small.nrrd}
  window:
    file: ../../../shaders/fragments/windoww.glsl
    type: shader.fragment
