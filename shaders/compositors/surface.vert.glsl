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
out vec3 v_split;  // the split texture coordinates of (u, v, t), interpolated as they are: no seam
out vec3 v_medial;

#ifdef MGR_FIELD
// A displacement field the volume is pulled along (shader.surface's field): as
// shaders/values/volume.glsl declares it for fragments.
struct MgrVolume {
    mat4 world_to_tex;
    vec3 size;
    vec3 spacing;
    float scale;
    float offset;
    vec2 range;
};
uniform sampler3D u_field;
uniform MgrVolume u_field_info;
uniform float u_field_amount;  // warp_pull's amount; 0: no field
uniform float u_time;

vec3 fieldAt(vec3 x)
{
    vec3 t = (u_field_info.world_to_tex * vec4(x, 1.0)).xyz;
    return all(greaterThanEqual(t, vec3(0.0))) && all(lessThanEqual(t, vec3(1.0))) ? textureLod(u_field, t, 0.0).rgb * u_field_info.scale + u_field_info.offset : vec3(0.0);
}

// The volume pulls (warp_pull): what lies at p shows at the x with x + s H(x) = p. A vertex
// goes there too, so the surface stays on its organ: x by fixed-point iteration, which
// converges while s |dH/dx| < 1 (smooth fields). Normals are left as they are.
vec3 moved(vec3 p)
{
    float s = u_field_amount * u_time;
    if (s == 0.0) return p;
    vec3 x = p;
    for (int k = 0; k < 8; ++k) x = p - s * fieldAt(x);
    return x;
}

#endif

// The seed's split mapping (Eqn. 6, q = 2 - 2v on the bottom; docs/appearance.md): computed
// per vertex and interpolated, so that a face across v's seam at 0 / 1 or the medial crest at
// 0.5 never interpolates v through the other side.
vec3 split(vec3 uvt)
{
    bool top = uvt.y <= 0.5;
    return vec3(uvt.x, top ? 2.0 * uvt.y : 2.0 - 2.0 * uvt.y, top ? 0.5 + 0.5 * uvt.z : 0.5 - 0.5 * uvt.z);
}

void main()
{
#ifdef MGR_FIELD
    vec3 position = moved(a_position);
#else
    vec3 position = a_position;  // a layer without a field: its vertices stay (the field's code is not free)
#endif
    v_position = position;
    v_normal = a_normal;
    v_uvt = a_uvt;
    v_split = split(a_uvt);
    v_medial = a_medial;
    gl_Position = u_view_projection * vec4(position, 1.0);
}
