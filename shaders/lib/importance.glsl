// Importance (docs/importance.md; seed §4.2, Programs 17-19): what hides an important shape
// from the camera is culled. Each important shape has a map rendered from its importance
// source Z (the camera reflected through the shape's centre, moved `zoom` toward it) holding,
// per direction from Z, the distance to the shape's nearest (r) and farthest (a) surface. A
// point x lies in the shape's importance shadow -- the seed's extruded shadow volume -- where
// the ray from Z to x has crossed the shape: |x - Z| past the nearest surface, or past the
// farthest with the interior kept (the seed's flipped test). Flashlights are spheres, tested
// the same way in closed form. A point of rank r is culled only by shapes of lower ranks.
#define MGR_MAX_IMPORTANT 4
#define MGR_MAX_FLASHLIGHTS 4
#define MGR_IMPORTANCE_MAP_SIZE 1024.0  // nodes/compositor/importance.h's kImportanceMapSize
uniform int u_imp_count;                       // important shapes with maps
uniform vec3 u_imp_eye;                        // the camera: a shadow ends at its plane
uniform int u_imp_self_rank;                   // what is drawn: a shape's rank, or the context's
uniform sampler2D u_imp_map[MGR_MAX_IMPORTANT];
uniform mat4 u_imp_view_projection[MGR_MAX_IMPORTANT];
uniform vec3 u_imp_source[MGR_MAX_IMPORTANT];
uniform int u_imp_rank[MGR_MAX_IMPORTANT];
uniform int u_imp_keep[MGR_MAX_IMPORTANT];     // 1: the interior is kept
uniform int u_flash_count;
uniform vec4 u_flash_sphere[MGR_MAX_FLASHLIGHTS];  // centre, radius (mm)
uniform vec3 u_flash_source[MGR_MAX_FLASHLIGHTS];
uniform float u_flash_edge[MGR_MAX_FLASHLIGHTS];   // mm of soft rim
uniform int u_flash_rank[MGR_MAX_FLASHLIGHTS];
uniform int u_flash_keep[MGR_MAX_FLASHLIGHTS];
// The cast shadow from a light (seed Program 19 steps 6-8): the important shapes' map from the
// light; what lies behind them from it is darkened.
uniform int u_light_on;
uniform sampler2D u_light_map;
uniform mat4 u_light_view_projection;
uniform vec3 u_light_source;
uniform float u_light_darkness;  // 0..1 of the colour taken away in the shadow
uniform float u_light_bias;      // mm: a surface does not shadow itself

// The map's (nearest, farthest) distance toward x, or (-1, -1) outside its frustum or where the
// shape does not cover it. A map holds (nearest, -farthest), both blended by GL_MIN, cleared to
// 1e30; its view-projection maps to texels (x, y in [0, size)).
vec2 mgr_map_distances(sampler2D map, mat4 viewProjection, vec3 x)
{
    vec4 p = viewProjection * vec4(x, 1.0);
    if (p.w <= 0.0) return vec2(-1.0);
    vec2 texel = p.xy / p.w;
    if (any(lessThan(texel, vec2(0.0))) || any(greaterThanEqual(texel, vec2(MGR_IMPORTANCE_MAP_SIZE)))) return vec2(-1.0);
    vec2 m = texelFetch(map, ivec2(texel), 0).rg;
    return m.r < 1e29 ? vec2(m.r, -m.g) : vec2(-1.0);
}

// How much of what lies at x is kept: 0 inside an importance shadow of a lower rank, 1 outside,
// in between on a flashlight's soft rim.
// A shadow holds what lies between its shape and the camera: it ends at the plane through the
// eye square to the source. An outside camera sees nothing past that plane; a camera inside the
// anatomy (an endoscope) that looks away from a shape then keeps what it looks at.
bool mgr_past_eye(vec3 x, vec3 source)
{
    return dot(x - u_imp_eye, source - u_imp_eye) < 0.0;
}

float mgr_importance_kept(vec3 x)
{
    for (int k = 0; k < MGR_MAX_IMPORTANT; ++k) {
        if (k >= u_imp_count) break;
        if (u_imp_rank[k] >= u_imp_self_rank || mgr_past_eye(x, u_imp_source[k])) continue;
        vec2 d = mgr_map_distances(u_imp_map[k], u_imp_view_projection[k], x);
        if (d.y < 0.0) continue;
        if (distance(x, u_imp_source[k]) > (u_imp_keep[k] != 0 ? d.y : d.x)) return 0.0;
    }
    float kept = 1.0;
    for (int k = 0; k < MGR_MAX_FLASHLIGHTS; ++k) {
        if (k >= u_flash_count) break;
        if (u_flash_rank[k] >= u_imp_self_rank || mgr_past_eye(x, u_flash_source[k])) continue;
        vec3 centre = u_flash_sphere[k].xyz;
        float radius = u_flash_sphere[k].w;
        vec3 toCentre = centre - u_flash_source[k];
        float len = distance(x, u_flash_source[k]);
        float along = dot(toCentre, (x - u_flash_source[k]) / max(len, 1e-6));
        float off2 = max(dot(toCentre, toCentre) - along * along, 0.0);
        if (along <= 0.0 || off2 >= radius * radius) continue;  // the ray from the source misses the sphere
        float chord = sqrt(radius * radius - off2);
        if (len <= (u_flash_keep[k] != 0 ? along + chord : along - chord)) continue;  // not yet past it
        // The rim: culling fades in over `edge` mm of the line's distance from the centre.
        float inside = u_flash_edge[k] > 0.0 ? clamp((radius - sqrt(off2)) / u_flash_edge[k], 0.0, 1.0) : 1.0;
        kept = min(kept, 1.0 - inside);
    }
    return kept;
}

// The factor a light's cast shadow leaves of the colour at x: 1 in the light.
float mgr_light_factor(vec3 x)
{
    if (u_light_on == 0) return 1.0;
    vec2 d = mgr_map_distances(u_light_map, u_light_view_projection, x);
    if (d.y < 0.0) return 1.0;
    return distance(x, u_light_source) > d.x + u_light_bias ? 1.0 - u_light_darkness : 1.0;
}

#ifdef MGR_IMPORTANCE
// The same test for the samples of one ray x = origin + t dir (|dir| = 1), for what is not
// important (kContextRank: every shape and flashlight applies), set up once per ray: each map's
// clip coordinates and each squared distance from a source are linear and quadratic in t, so
// a sample costs a few multiply-adds and one fetch per shape. MGR_IMPORTANCE and
// MGR_FLASHLIGHTS are the counts, fixed when the program is made.
struct MgrImportanceRay {
    vec4 clip0[MGR_MAX_IMPORTANT], clipStep[MGR_MAX_IMPORTANT];  // clip = clip0 + t clipStep
    vec2 square[MGR_MAX_IMPORTANT];                              // |x - Z|^2 = s.x + t (s.y + t)
    vec4 flash[MGR_MAX_FLASHLIGHTS];  // |x - Z|^2 terms as above, then (C - Z).(x - Z) = z + t w
    vec2 plane[MGR_MAX_IMPORTANT], flashPlane[MGR_MAX_FLASHLIGHTS];  // (x - eye).(Z - eye) = p.x + t p.y
};

MgrImportanceRay mgr_importance_ray(vec3 origin, vec3 dir)
{
    MgrImportanceRay r;
    for (int k = 0; k < MGR_IMPORTANCE; ++k) {
        r.clip0[k] = u_imp_view_projection[k] * vec4(origin, 1.0);
        r.clipStep[k] = u_imp_view_projection[k] * vec4(dir, 0.0);
        vec3 w = origin - u_imp_source[k];
        r.square[k] = vec2(dot(w, w), 2.0 * dot(w, dir));
        r.plane[k] = vec2(dot(origin - u_imp_eye, u_imp_source[k] - u_imp_eye), dot(dir, u_imp_source[k] - u_imp_eye));
    }
    for (int k = 0; k < MGR_FLASHLIGHTS; ++k) {
        vec3 w = origin - u_flash_source[k];
        vec3 toCentre = u_flash_sphere[k].xyz - u_flash_source[k];
        r.flash[k] = vec4(dot(w, w), 2.0 * dot(w, dir), dot(toCentre, w), dot(toCentre, dir));
        r.flashPlane[k] = vec2(dot(origin - u_imp_eye, u_flash_source[k] - u_imp_eye), dot(dir, u_flash_source[k] - u_imp_eye));
    }
    return r;
}

float mgr_importance_kept_along(MgrImportanceRay r, float t)
{
    float kept = 1.0;
    for (int k = 0; k < MGR_IMPORTANCE; ++k) {
        if (r.plane[k].x + t * r.plane[k].y < 0.0) continue;  // past the eye (mgr_past_eye)
        vec4 p = r.clip0[k] + t * r.clipStep[k];  // u_imp_view_projection maps to texels: no bias here
        vec2 texel = p.xy / max(p.w, 1e-6);  // behind the source (w <= 0) is outside anyway
        bool inMap = p.w > 0.0 && all(greaterThanEqual(texel, vec2(0.0))) && all(lessThan(texel, vec2(MGR_IMPORTANCE_MAP_SIZE)));
        vec2 m = texelFetch(u_imp_map[k], ivec2(clamp(texel, vec2(0.0), vec2(MGR_IMPORTANCE_MAP_SIZE - 1.0))), 0).rg;
        float surface = u_imp_keep[k] != 0 ? -m.g : m.r;
        float square = r.square[k].x + t * (r.square[k].y + t);
        if (inMap && m.r < 1e29 && square > surface * surface) kept = 0.0;
    }
    for (int k = 0; k < MGR_FLASHLIGHTS; ++k) {
        if (r.flashPlane[k].x + t * r.flashPlane[k].y < 0.0) continue;
        float square = max(r.flash[k].x + t * (r.flash[k].y + t), 1e-12);
        float radius = u_flash_sphere[k].w;
        vec3 toCentre = u_flash_sphere[k].xyz - u_flash_source[k];
        float along = (r.flash[k].z + t * r.flash[k].w) * inversesqrt(square);
        float off2 = max(dot(toCentre, toCentre) - along * along, 0.0);
        float chord = sqrt(max(radius * radius - off2, 0.0));
        float past = u_flash_keep[k] != 0 ? along + chord : along - chord;
        bool culled = along > 0.0 && off2 < radius * radius && (past < 0.0 || square > past * past);
        float inside = u_flash_edge[k] > 0.0 ? clamp((radius - sqrt(off2)) / u_flash_edge[k], 0.0, 1.0) : 1.0;
        kept = culled ? min(kept, 1.0 - inside) : kept;
    }
    return kept;
}
#endif
