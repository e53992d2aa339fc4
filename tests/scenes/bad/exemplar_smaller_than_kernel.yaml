# expect: 8: smaller than the kernel
# stage: evaluate
mgr: 1
nodes:
  # A 4 x 4 exemplar cannot hold one 5 x 5 neighbourhood.
  stone:
    type: texture.synthesis
    exemplar: fixtures/tiny_4x4.png
    kernel: 5
