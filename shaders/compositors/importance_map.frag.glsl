#version 450 core
// An importance map (shaders/lib/importance.glsl): the distance of each surface point from
// the source, and its negative, blended by GL_MIN (gl::Blend::Min) so that a texel keeps the
// nearest in r and the farthest, negated, in g. The mesh comes through surface.vert.glsl:
// moved by its field.
in vec3 v_position;
uniform vec3 u_source;
layout(location = 0) out vec4 o_distance;

void main()
{
    float d = distance(v_position, u_source);
    o_distance = vec4(d, -d, 0.0, 0.0);
}
