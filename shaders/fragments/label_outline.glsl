/*--- mgr-fragment
name: label_outline
doc: "Outlines of labelled objects over a colour, as a slice view draws segmentations over grey CT: where the label at the sample differs from the label `width` mm away along any axis, the line colour lies over the colour. `label` 0 outlines every object; another value only that one."
stage: classify
requires: [volume]
inputs:
  color: {type: vec4}
  labels: {type: labels}
  position: {type: vec3, builtin: position}
params:
  width: {type: float, default: 1.0, min: 0.01, max: 50.0, ui: slider, doc: "mm from the boundary that is line, on each side."}
  line: {type: color4, default: [1.0, 0.85, 0.1, 1.0], ui: color}
  label: {type: int, default: 0, min: 0, doc: "The label to outline; 0: all of them."}
outputs:
  outlined: {type: vec4}
---*/
void mgr_label_outline(vec4 color, usampler3D labels, MgrVolume labels_info, vec3 position, float width, vec4 line, int label,
                       out vec4 outlined)
{
    int here = mgr_labels_value(labels, labels_info, position);
    bool edge = false;
    for (int axis = 0; axis < 3; ++axis)
        for (int side = -1; side <= 1; side += 2) {
            vec3 offset = vec3(0.0);
            offset[axis] = float(side) * width;
            int there = mgr_labels_value(labels, labels_info, position + offset);
            bool counts = label == 0 ? (here != 0 || there != 0) : (here == label || there == label);
            edge = edge || (there != here && counts);
        }
    outlined = edge ? vec4(mix(color.rgb, line.rgb, line.a), max(color.a, line.a)) : color;
}
