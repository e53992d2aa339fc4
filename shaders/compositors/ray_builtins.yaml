# The values every ray-sample template offers fragments as builtins (header `builtins:
# ray_builtins`); the GLSL variable is ray_<name>.
position: vec3     # the sample, world mm (after warp)
unwarped: vec3     # the sample before any warp, world mm: what stays fixed in world while anatomy moves (a dose grid)
time: float        # the animation time, [0, 1]: --time, the viewer's slider
direction: vec3    # the ray, unit length, world
step: float        # mm between samples along the ray
eye: vec3          # the camera, world mm
distance: float    # mm from the eye
accumulated: vec4  # the colour composited so far, premultiplied
cut_normal: vec3 # on a cap (within the cap depth behind a clip's cut face): the clip's normal, toward the viewer; on a cut plane (shader.plane) the plane's; else 0
