# expect: 7: broken_labels.txt':3: expected 'value name [code | r g b [a]]'
mgr: 1
nodes:
  organs:
    type: image.labels
    file: fixtures/small.nrrd
    table: fixtures/broken_labels.txt
