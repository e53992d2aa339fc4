# expect: 7: raw.size: raw layout: 65536 x 65536 x 65536 x 1 float32 would need 1024.0 TiB, more than the memory budget
mgr: 1
nodes:
  ct:
    type: image.volume
    file: fixtures/long.raw
    raw: {size: [65536, 65536, 65536], type: f32}
