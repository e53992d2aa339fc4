# expect: 9: 'i61' is not one of u8, i8, u16, i16, u32, i32, f32, f64 (did you mean 'i16'?)
mgr: 1
nodes:
  ct:
    type: image.volume
    file: fixtures/short.raw
    raw:
      size: [8, 8, 8]
      type: i61
