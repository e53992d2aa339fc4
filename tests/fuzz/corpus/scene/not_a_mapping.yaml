# expect: 2: a scene is a mapping
- image.volume
- image.labels
