mgr: 1
doc: The two images tools/register-pelvis.sh registers, the bladder a quarter full and full.
nodes:
  empty: {type: image.phantom, kind: pelvis, pelvis: {bladder_fill: 0.25}}
  full: {type: image.phantom, kind: pelvis, pelvis: {bladder_fill: 1.0}}
