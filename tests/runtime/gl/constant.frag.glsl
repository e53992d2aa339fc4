#version 450 core
// A constant colour, for the program cache test (which edits the colour to get a second source).
layout(location = 0) out vec4 o_color;
void main() { o_color = vec4(1.0, 0.0, 0.0, 1.0); }
