#set ct.window.width=3
#set output.camera.azimuth=30
mgr: 1
nodes:
  ct: {type: image.phantom}
