/*--- mgr-fragment
name: surface_color
doc: A surface's base colour, one for the whole layer.
stage: attributes
params:
  rgba: {type: color4, default: [0.85, 0.75, 0.65, 1.0], ui: color}
outputs:
  color: {type: vec4}
---*/
void mgr_surface_color(vec4 rgba, out vec4 color)
{
    color = rgba;
}
