# expect: 6: truncated: expected at least 4096 bytes (8 x 8 x 16 x 1 float32), the file has 1100
mgr: 1
nodes:
  dose:
    type: image.volume
    file: fixtures/long.raw
    raw: {size: [8, 8, 16], type: f32, skip_header: true}
