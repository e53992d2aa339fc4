#version 450 core
// Premultiplied 0.25 at alpha 0.5, for the pipeline test.
layout(location = 0) out vec4 o_color;
void main() { o_color = vec4(0.25, 0.25, 0.25, 0.5); }
