# expect: 6: size mismatch: expected 1024 bytes (0 of header + 8 x 8 x 8 x 1 uint16), the file has 1100
mgr: 1
nodes:
  ct:
    type: image.volume
    file: fixtures/long.raw
    raw: {size: [8, 8, 8], type: u16}
