# expect: 5: the text is not valid UTF-8
mgr: 1
nodes:
  ct:
    file: fixtures/long‡‡‡.raw
    type: image.volume
