# expect: 7: expects volume or labels, but 'photo' (image.2d) outputs image2d
mgr: 1
nodes:
  photo: {type: image.2d, file: fixtures/small.nrrd}
  bone:
    type: image.segment
    source: photo
    threshold: [200, 3000]
