#include "runtime/render/camera_path.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>

namespace mgr {

namespace {

// The key segment holding u, and where in it (0 at keys[k], 1 at keys[k + 1]).
std::pair<size_t, double> segmentAt(const std::vector<CameraKey>& keys, double u)
{
    size_t k = 0;
    while (k + 2 < keys.size() && u > keys[k + 1].at) ++k;
    const double span = keys[k + 1].at - keys[k].at;
    return {k, span > 0 ? std::clamp((u - keys[k].at) / span, 0.0, 1.0) : 1.0};
}

Camera orbitBetween(const Camera& a, const Camera& b, double s, const Bounds& bounds)
{
    const View va = makeView(a, bounds, {1, 1}), vb = makeView(b, bounds, {1, 1});
    Camera c = a;
    c.azimuth = glm::mix(a.azimuth, b.azimuth, s);
    c.elevation = glm::mix(a.elevation, b.elevation, s);
    c.distance = glm::mix(glm::length(va.eye - va.target), glm::length(vb.eye - vb.target), s);
    c.target = glm::mix(va.target, vb.target, s);
    c.fov = glm::mix(a.fov, b.fov, s);
    return c;
}

// Catmull-Rom through p1 (s = 0) and p2 (s = 1), with neighbours p0 and p3.
glm::dvec3 catmullRom(glm::dvec3 p0, glm::dvec3 p1, glm::dvec3 p2, glm::dvec3 p3, double s)
{
    const double s2 = s * s, s3 = s2 * s;
    return 0.5 * (2.0 * p1 + (p2 - p0) * s + (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * s2 + (3.0 * p1 - p0 - 3.0 * p2 + p3) * s3);
}

glm::dquat orientation(const ViewPose& p)
{
    // Columns: right, up, backward (a GL camera's axes in world coordinates).
    const glm::dvec3 right = glm::cross(p.forward, p.up);
    return glm::quat_cast(glm::dmat3(right, p.up, -p.forward));
}

Camera poseBetween(const std::vector<CameraKey>& keys, size_t k, double s, const Bounds& bounds)
{
    const auto eye = [&](size_t i) { return poseOf(keys[i].camera, bounds).position; };
    const ViewPose a = poseOf(keys[k].camera, bounds), b = poseOf(keys[k + 1].camera, bounds);
    // Past the ends, the neighbour is the next eye reflected: a constant speed into the end key.
    const glm::dvec3 before = k > 0 ? eye(k - 1) : 2.0 * a.position - b.position;
    const glm::dvec3 after = k + 2 < keys.size() ? eye(k + 2) : 2.0 * b.position - a.position;
    const glm::dvec3 position = catmullRom(before, a.position, b.position, after, s);
    const glm::dmat3 axes = glm::mat3_cast(glm::slerp(orientation(a), orientation(b), s));
    Camera c = keys[k].camera;
    c.pose = ViewPose{position, -axes[2], axes[1]};
    c.fov = glm::mix(keys[k].camera.fov, keys[k + 1].camera.fov, s);
    return c;
}

std::optional<double> timeAt(const std::vector<CameraKey>& keys, double u)
{
    const CameraKey* before = nullptr;
    const CameraKey* after = nullptr;
    for (const auto& key : keys) {
        if (!key.time) continue;
        if (key.at <= u) before = &key;
        if (key.at >= u && !after) after = &key;
    }
    if (!before && !after) return std::nullopt;
    if (!before) return after->time;
    if (!after || after->at <= before->at) return before->time;
    const double s = (u - before->at) / (after->at - before->at);
    return glm::mix(*before->time, *after->time, s);
}

}  // namespace

PathSample sampleCameraPath(const CameraPath& path, double u, const Bounds& bounds)
{
    const auto& keys = path.keys;
    u = std::clamp(u, 0.0, 1.0);
    const auto [k, s] = segmentAt(keys, u);
    const Camera& a = keys[k].camera;
    const Camera& b = keys[k + 1].camera;
    PathSample sample;
    sample.camera = !a.pose && !b.pose && a.projection == b.projection ? orbitBetween(a, b, s, bounds)
                                                                         : poseBetween(keys, k, s, bounds);
    sample.time = timeAt(keys, u);
    return sample;
}

double pathFraction(const CameraPath& path, int frame)
{
    return path.frames > 1 ? static_cast<double>(frame) / (path.frames - 1) : 0.0;
}

}  // namespace mgr
