/*--- mgr-fragment
name: mip
doc: "Maximum intensity projection as a composite variant: keeps the largest level along the ray."
stage: composite
inputs:
  level: {type: float, doc: "In [0, 1], e.g. a window's output."}
  accumulated: {type: vec4, builtin: accumulated}
outputs:
  result: {type: vec4, doc: "Grey, alpha = level: a ray stops early once it meets the top of the window."}
---*/
void mgr_mip(float level, vec4 accumulated, out vec4 result)
{
    float m = max(accumulated.a, level);
    result = vec4(vec3(m), m);
}
