# The values the surface template offers fragments as builtins (header `builtins:
# surface_builtins`); the GLSL variable is ray_<name>. Per pixel of a surface, interpolated
# from its vertices.
position: vec3   # the surface point, world mm
normal: vec3     # unit, world, turned to face the viewer (surfaces are two-sided)
facing: float    # 1 where the viewer sees the outside (the mesh's normal side), -1 the inside
uvt: vec3        # (u, v, t) where the mesh carries them (BYU -uvt sidecars, medial surfaces), else 0
split: vec3      # the split texture coordinates of uvt (Eqn. 6: u, 2v or 2 - 2v, 0.5 +- t/2), computed per vertex and interpolated: no seam
medial: vec3     # the medial point of the vertex's spoke where known, else 0
direction: vec3  # from the eye to the point, unit length, world
eye: vec3        # the camera, world mm
distance: float  # mm from the eye
pixel: vec2      # the pixel's window coordinates (gl_FragCoord.xy)
time: float      # the animation time, [0, 1]: --time, the viewer's slider
