// The plane value type's struct (runtime/values/plane.cpp). A plane input `x` of a fragment
// arrives as one of these, named `x` (no sampler).

// A plane in world mm (LPS).
struct MgrPlane {
    vec3 normal;  // unit; as a clip, the side it points to is the removed one
    vec3 point;   // on the plane
};

// The signed distance (mm) of `world` from the plane, positive on the normal's side.
float mgr_plane_distance(MgrPlane plane, vec3 world) { return dot(plane.normal, world - plane.point); }
