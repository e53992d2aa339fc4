#pragma once
// Camera paths: keyframed cameras (orbit or posed, each with its field of view) and,
// optionally, the animation time, sampled along the path for a fly-through or a guided tour.
#include <optional>
#include <vector>

#include "runtime/render/camera.h"

namespace mgr {

struct CameraKey {
    double at = 0;                // where on the path, [0, 1], increasing key to key
    Camera camera;
    std::optional<double> time;   // the animation time at this key; none: not set here
};

struct CameraPath {
    std::vector<CameraKey> keys;  // at least two
    int frames = 60;              // frames from the first key to the last, both included
};

struct PathSample {
    Camera camera;
    std::optional<double> time;   // interpolated between the keys that set it
};

// The camera at `u` in [0, 1] (clamped). Between two orbit keys of the same projection the
// orbit's angles, distance, target and field of view are interpolated (an arc about the
// target); otherwise the eye follows a Catmull-Rom spline through the keys' eyes and the
// orientation turns by quaternion slerp, so a path through the airway keeps its up.
PathSample sampleCameraPath(const CameraPath& path, double u, const Bounds& bounds);

// Frame k of the path's frames: u = k / (frames - 1).
double pathFraction(const CameraPath& path, int frame);

}  // namespace mgr
