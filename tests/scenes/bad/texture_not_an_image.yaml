# expect: 7: broken_labels.txt
# stage: evaluate
mgr: 1
nodes:
  paper:
    type: texture.file
    file: fixtures/broken_labels.txt
