// Solid texture bumping (the seed's Programs 8 and 9, corrected as notes/2-appearance.md §1.4
// says; docs/appearance.md): the texture is a height field over the face, and its differences
// along two directions in the face's plane tip the normal. The volume's bump, model_bump and
// the surfaces' surface_bump share these.

// The height a texel stands for: its luminance (the seed reads red; for grey textures the same).
float mgr_bump_height(vec4 texel)
{
    return dot(texel.rgb, vec3(0.299, 0.587, 0.114));
}

// The tangent for a face with unit normal n: the cardinal axis with the longest projection
// onto the face's plane (the seed's cut-plane rule), made orthogonal to n by one step of
// Gram-Schmidt. The axis least aligned with n is never parallel to it.
vec3 mgr_bump_tangent(vec3 n)
{
    vec3 a = abs(n);
    vec3 axis = a.x <= a.y && a.x <= a.z ? vec3(1.0, 0.0, 0.0) : a.y <= a.z ? vec3(0.0, 1.0, 0.0) : vec3(0.0, 0.0, 1.0);
    return normalize(axis - dot(axis, n) * n);
}

// n tipped by the heights r at the point, r_t one step along the tangent t and r_b one step
// along b = n x t: normalize(n + C (r - r_t) t + C (r - r_b) b), to first order
// n - C step grad(r) in the plane -- the height field raised along n. C = 0 or a constant
// texture leaves n as it is.
vec3 mgr_bump_tip(vec3 n, vec3 t, float r, float r_t, float r_b, float strength)
{
    vec3 b = cross(n, t);
    return normalize(n + strength * (r - r_t) * t + strength * (r - r_b) * b);
}

// World mapping: three fetches, at x, x + step t and x + step b (mm), through the transform.
vec3 mgr_bump_world(sampler3D solid, mat4 transform, vec3 x, vec3 n, float step, float strength)
{
    vec3 t = mgr_bump_tangent(n);
    vec3 b = cross(n, t);
    float r = mgr_bump_height(textureLod(solid, (transform * vec4(x, 1.0)).xyz, 0.0));
    float r_t = mgr_bump_height(textureLod(solid, (transform * vec4(x + step * t, 1.0)).xyz, 0.0));
    float r_b = mgr_bump_height(textureLod(solid, (transform * vec4(x + step * b, 1.0)).xyz, 0.0));
    return mgr_bump_tip(n, t, r, r_t, r_b, strength);
}


// The face a ray sample lies on, for bump and model_bump: on a cap or a cut plane the cut's
// normal; elsewhere, where boundaries are bumped, the boundary's -gradient / |gradient|.
// False where there is no face to bump.
bool mgr_bump_face(vec3 gradient, vec3 cut_normal, bool boundaries, out vec3 n)
{
    bool cap = dot(cut_normal, cut_normal) > 0.0;
    float m = length(gradient);
    n = cap ? cut_normal : m > 0.0 ? -gradient / m : vec3(0.0);
    return cap || (boundaries && m > 0.0);
}

// The tipped normal handed back as the face's: the cut normal on a cap, else the gradient
// turned as its normal is, its length kept.
void mgr_bump_hand_back(vec3 tipped, vec3 gradient, vec3 cut_normal, out vec3 bumped_gradient, out vec3 bumped_cut_normal)
{
    bool cap = dot(cut_normal, cut_normal) > 0.0;
    bumped_gradient = cap ? gradient : -length(gradient) * tipped;
    bumped_cut_normal = cap ? tipped : cut_normal;
}
