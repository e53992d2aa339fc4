# expect: 8: expected a number, got a string 'forty'
mgr: 1
nodes:
  ct:
    type: image.volume
    file: fixtures/small.nrrd
    window:
      center: forty
      width: 400
