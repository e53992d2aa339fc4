# expect: 6: raw.skip_header: expected a boolean, or an integer >= 0; got -3
mgr: 1
nodes:
  ct:
    type: image.volume
    raw: {size: [8, 8, 8], skip_header: -3}
    file: fixtures/long.raw
