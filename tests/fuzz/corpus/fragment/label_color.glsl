/*--- mgr-fragment
name: label_color
doc: Each object in its label colour, from a label table (transfer.label_colors); label 0 and hidden labels are transparent.
stage: classify
requires: [volume]
inputs:
  labels: {type: labels}
  colors: {type: image2d, doc: "One RGBA texel per label value."}
  position: {type: vec3, builtin: position}
outputs:
  color: {type: vec4}
  label: {type: float, doc: "The label value at the sample (nearest voxel)."}
---*/
void mgr_label_color(usampler3D labels, MgrVolume labels_info, sampler2D colors, MgrImage colors_info, vec3 position,
                     out vec4 color, out float label)
{
    int value = mgr_labels_value(labels, labels_info, position);
    label = float(value);
    color = value > 0 && value < int(colors_info.size.x) ? texelFetch(colors, ivec2(value, 0), 0) : vec4(0.0);
}
