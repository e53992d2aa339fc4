/*--- mgr-fragment
name: plane_line
doc: "Where another plane crosses, a line over the colour: samples within `width` mm of `plane` take the line colour (its alpha the coverage). On a slice view or a cut plane it is the crossing line of linked slices, as a radiology viewer draws the other views' positions on each slice; in a ray caster it is a slab of that thickness."
stage: classify
inputs:
  color: {type: vec4}
  plane: {type: plane, doc: "A shape.plane node: the plane whose crossing is drawn."}
  position: {type: vec3, builtin: position}
params:
  width: {type: float, default: 0.6, min: 0.01, max: 20.0, ui: slider, doc: "mm on each side of the plane that is line."}
  line: {type: color4, default: [1.0, 0.9, 0.2, 1.0], ui: color}
outputs:
  lined: {type: vec4}
---*/
void mgr_plane_line(vec4 color, MgrPlane plane, vec3 position, float width, vec4 line, out vec4 lined)
{
    bool on = abs(mgr_plane_distance(plane, position)) <= width;
    lined = on ? vec4(mix(color.rgb, line.rgb, line.a), max(color.a, line.a)) : color;
}
