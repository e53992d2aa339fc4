#version 450 core
// A mesh's vertices for the surface template: attribute locations as runtime/values/gpu_mesh.h
// binds them; (u, v, t) and the medial position are constant 0 where the mesh has none.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_uvt;
layout(location = 3) in vec3 a_medial;

uniform mat4 u_view_projection;

out vec3 v_position;
out vec3 v_normal;
out vec3 v_uvt;
out vec3 v_medial;

void main()
{
    v_position = a_position;
    v_normal = a_normal;
    v_uvt = a_uvt;
    v_medial = a_medial;
    gl_Position = u_view_projection * vec4(a_position, 1.0);
}
