// image.phantom: deterministic analytic volumes for tests and demos (docs/phantom.md). The
// objects are defined in world millimetres (LPS) by signed distance functions; the grid only
// samples them, so changing size or spacing changes resolution, never anatomy.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <string>
#include <variant>
#include <vector>

#include "runtime/engine/node_context.h"
#include "runtime/model/volume.h"

namespace mgr {
namespace {

// ---- Shapes: signed distance in mm, negative inside -------------------------------------

// Axes are the columns of `axes`: the world directions of the local x, y, z radii.
struct Ellipsoid {
    glm::dvec3 center{0.0};
    glm::dvec3 radii{1.0};
    glm::dmat3 axes{1.0};
};

// A segment with a radius (a rod with round ends).
struct Capsule {
    glm::dvec3 a{0.0};
    glm::dvec3 b{0.0};
    double radius = 1.0;
};

// A tube whose centre line is a circular arc: center + bend * (cos phi * e1 + sin phi * e2)
// for phi in [-halfAngle, halfAngle] (radians); e1 points at the middle of the arc.
struct ArcTube {
    glm::dvec3 center{0.0};
    glm::dvec3 e1{0.0, 0.0, 1.0};
    glm::dvec3 e2{1.0, 0.0, 0.0};
    double bend = 1.0;
    double halfAngle = 0.0;
    double radius = 1.0;
};

using Shape = std::variant<Ellipsoid, Capsule, ArcTube>;

// The usual first-order approximation (exact on the axes and in sign), which is all the
// one-voxel partial-volume blend needs; an exact ellipsoid distance needs a root solve.
double signedDistance(const Ellipsoid& e, const glm::dvec3& p)
{
    const glm::dvec3 q = glm::transpose(e.axes) * (p - e.center);
    const double k0 = glm::length(q / e.radii);
    const double k1 = glm::length(q / (e.radii * e.radii));
    if (k1 == 0.0) return -std::min({e.radii.x, e.radii.y, e.radii.z});
    return k0 * (k0 - 1.0) / k1;
}

double signedDistance(const Capsule& c, const glm::dvec3& p)
{
    const glm::dvec3 ab = c.b - c.a;
    const double t = std::clamp(glm::dot(p - c.a, ab) / std::max(glm::dot(ab, ab), 1e-12), 0.0, 1.0);
    return glm::length(p - (c.a + t * ab)) - c.radius;
}

// Clamping the angle picks the angularly nearer end, which is the nearer one (atan2 is in
// (-pi, pi]); off-plane points project onto the circle at their own angle.
glm::dvec3 nearestOnArc(const ArcTube& t, const glm::dvec3& p)
{
    const glm::dvec3 q = p - t.center;
    const double phi = std::clamp(std::atan2(glm::dot(q, t.e2), glm::dot(q, t.e1)), -t.halfAngle, t.halfAngle);
    return t.center + t.bend * (std::cos(phi) * t.e1 + std::sin(phi) * t.e2);
}

double signedDistance(const ArcTube& t, const glm::dvec3& p) { return glm::length(p - nearestOnArc(t, p)) - t.radius; }

double signedDistance(const Shape& s, const glm::dvec3& p)
{
    return std::visit([&p](const auto& shape) { return signedDistance(shape, p); }, s);
}

// ---- Bounding boxes, so that far shapes cost a few comparisons ---------------------------

struct Box {
    glm::dvec3 lo{0.0};
    glm::dvec3 hi{0.0};

    bool contains(const glm::dvec3& p, double margin) const
    {
        return glm::all(glm::greaterThanEqual(p, lo - margin)) && glm::all(glm::lessThanEqual(p, hi + margin));
    }
    Box grown(double margin) const { return {lo - margin, hi + margin}; }
    Box joined(const Box& o) const { return {glm::min(lo, o.lo), glm::max(hi, o.hi)}; }
};

Box boundsOf(const Ellipsoid& e)
{
    glm::dvec3 half{0.0};
    for (int i = 0; i < 3; ++i)
        half[i] = glm::length(glm::dvec3(e.axes[0][i] * e.radii.x, e.axes[1][i] * e.radii.y, e.axes[2][i] * e.radii.z));
    return {e.center - half, e.center + half};
}

Box boundsOf(const Capsule& c) { return Box{glm::min(c.a, c.b), glm::max(c.a, c.b)}.grown(c.radius); }

// Sampled along the arc; the chords miss it by at most bend * (1 - cos(step / 2)).
Box boundsOf(const ArcTube& t)
{
    constexpr int kSteps = 64;
    const double step = 2.0 * t.halfAngle / kSteps;
    Box box{glm::dvec3(INFINITY), glm::dvec3(-INFINITY)};
    for (int i = 0; i <= kSteps; ++i) {
        const double phi = -t.halfAngle + step * i;
        const glm::dvec3 p = t.center + t.bend * (std::cos(phi) * t.e1 + std::sin(phi) * t.e2);
        box = box.joined({p, p});
    }
    return box.grown(t.radius + t.bend * (1.0 - std::cos(step / 2.0)));
}

Box boundsOf(const Shape& s)
{
    return std::visit([](const auto& shape) { return boundsOf(shape); }, s);
}

// A shape with its box. distance() is exact where it is below `band` and at least `band`
// elsewhere: outside the grown box the shape is farther than band.
struct Part {
    Shape shape;
    Box box;

    explicit Part(Shape s) : shape(std::move(s)), box(boundsOf(shape)) {}
    double distance(const glm::dvec3& p, double band) const
    {
        return box.contains(p, band) ? signedDistance(shape, p) : band;
    }
};

// ---- Painting tissues in priority order with a one-voxel partial-volume edge -------------

struct Sample {
    double hu = 0.0;
    double mr = 0.0;  // the MR-like value (arbitrary units), painted alongside
    std::uint8_t label = 0;
};

// The fraction of a voxel of size h inside a surface at signed distance sd from its centre,
// as if the surface were a plane: 1 deep inside, 0 outside, linear across one voxel.
double coverage(double sd, double h) { return std::clamp(0.5 - sd / h, 0.0, 1.0); }

// A later tissue covers earlier ones; the label goes to the last tissue containing the voxel
// centre, so labels never overlap and agree with the intensity.
void paint(Sample& s, double sd, double hu, std::uint8_t label, double h, double mr)
{
    s.hu += (hu - s.hu) * coverage(sd, h);
    s.mr += (mr - s.mr) * coverage(sd, h);
    if (sd < 0.0) s.label = label;
}

// Tissue values in HU.
constexpr double kAirHu = -1000.0;
constexpr double kFatHu = -100.0;
constexpr double kMuscleHu = 40.0;
constexpr double kUrineHu = 10.0;
constexpr double kProstateHu = 45.0;
constexpr double kBowelContentHu = 20.0;
constexpr double kCancellousHu = 300.0;
constexpr double kCorticalHu = 1200.0;

// MR-like (T2-weighted) values in arbitrary units, 0 to 1000: the same tissues with another
// contrast, as a second modality registered to the CT. Where CT barely tells the prostate
// (45 HU) from muscle (40), here it is bright against dark muscle (the seed's Fig. 133); urine
// is brightest, fat bright, gas and cortical bone dark.
constexpr double kAirMr = 0.0;
constexpr double kFatMr = 380.0;
constexpr double kMuscleMr = 90.0;
constexpr double kUrineMr = 950.0;
constexpr double kProstateMr = 640.0;  // the peripheral zone
constexpr double kCentralGlandMr = 420.0;
constexpr double kBowelContentMr = 300.0;
constexpr double kCancellousMr = 330.0;  // fatty marrow
constexpr double kCorticalMr = 30.0;

// Pelvis labels.
constexpr std::uint8_t kBody = 1, kBone = 2, kBladder = 3, kProstate = 4, kRectum = 5;

// Layer thicknesses, mm.
constexpr double kSubcutaneousFat = 15.0;
constexpr double kBladderWall = 3.0;
constexpr double kRectalWall = 3.0;
constexpr double kCortex = 2.5;

// Cortical bone in the outer kCortex mm, cancellous inside.
double boneHu(double sd, double h) { return kCorticalHu + (kCancellousHu - kCorticalHu) * coverage(sd + kCortex, h); }
double boneMr(double sd, double h) { return kCorticalMr + (kCancellousMr - kCorticalMr) * coverage(sd + kCortex, h); }

// ---- The pelvis (LPS: +x patient left, +y posterior, +z superior; origin mid-pelvis) -------

struct Pelvis {
    std::vector<Part> bones;
    Part pelvicFat{Ellipsoid{{0, -5, -10}, {70, 72, 75}}};
    Part bladder{Ellipsoid{}};
    Part prostate{Ellipsoid{{0, -43, -48}, {22, 16, 17}}};
    Part centralGland{Ellipsoid{{0, -41, -46}, {12, 9, 10}}};  // darker than the peripheral zone on MR, alike on CT
    Part rectum{ArcTube{}};
    Part rectumLumen{ArcTube{}};
    Part analCanal{Capsule{{0, -8.7, -45.4}, {0, 8, -78}, 9}};
    Part gas{Ellipsoid{}};
};

// The bladder sits anterior-superior to the prostate, its neck on the prostate's base. Filling
// scales its radii from nearly empty (about 60 ml) to full (about 470 ml) while the neck, the
// wall point in the fixed normalized direction kNeckDirection, stays put.
Ellipsoid bladderAt(double fill)
{
    const glm::dvec3 emptyRadii{30, 25, 20}, fullRadii{55, 45, 45}, neck{0, -43, -30};
    const glm::dvec3 kNeckDirection = glm::normalize(glm::dvec3(0, 0.4, -1));  // down and back
    const glm::dvec3 radii = emptyRadii + (fullRadii - emptyRadii) * fill;
    return Ellipsoid{neck - radii * kNeckDirection, radii};
}

// An orthonormal frame with y along `y` and z as close to `z` as possible (columns x, y, z).
glm::dmat3 frame(const glm::dvec3& y, const glm::dvec3& z)
{
    const glm::dvec3 ny = glm::normalize(y);
    const glm::dvec3 nx = glm::normalize(glm::cross(ny, z));
    return glm::dmat3(nx, ny, glm::cross(nx, ny));
}

// One side's bones; side = +1 is the patient's left. Femur, ilium, pubis and ischium.
void addHipBones(std::vector<Part>& bones, double side)
{
    const auto at = [side](double x, double y, double z) { return glm::dvec3(side * x, y, z); };
    bones.emplace_back(Ellipsoid{at(92, -15, -35), glm::dvec3(24)});         // femoral head
    bones.emplace_back(Capsule{at(92, -15, -35), at(122, -8, -58), 14});      // femoral neck
    bones.emplace_back(Ellipsoid{at(128, -2, -52), glm::dvec3(17)});          // greater trochanter
    bones.emplace_back(Capsule{at(124, -4, -60), at(130, 2, -150), 14});      // femoral shaft
    bones.emplace_back(Capsule{at(88, -10, -22), at(86, 5, 15), 20});         // acetabulum and iliac body
    // The iliac wing runs from the sacroiliac joint to the anterior superior iliac spine and
    // flares outward towards its crest.
    const glm::dvec3 wingBack = at(52, 55, 55), wingFront = at(112, -55, 55);
    const double flare = 15.0 * std::numbers::pi / 180.0;
    bones.emplace_back(Ellipsoid{(wingBack + wingFront) * 0.5, {9, glm::length(wingFront - wingBack) / 2, 48},
                                 frame(wingFront - wingBack, at(std::sin(flare), 0, std::cos(flare)))});
    bones.emplace_back(Capsule{at(75, -30, -30), at(10, -78, -38), 9});       // superior pubic ramus
    bones.emplace_back(Capsule{at(8, -78, -55), at(52, -10, -75), 8});        // inferior pubic ramus
    bones.emplace_back(Capsule{at(82, -5, -45), at(55, 5, -75), 13});         // ischium to its tuberosity
}

std::vector<Part> pelvisBones()
{
    std::vector<Part> bones;
    addHipBones(bones, 1.0);
    addHipBones(bones, -1.0);
    const double tilt = 20.0 * std::numbers::pi / 180.0;  // the sacrum's top leans forward
    bones.emplace_back(Ellipsoid{{0, -80, -45}, {12, 11, 20}});  // pubic symphysis
    bones.emplace_back(Ellipsoid{{0, 88, 38}, {48, 15, 55},  // sacrum
                                 frame({0, std::cos(tilt), std::sin(tilt)}, {0, -std::sin(tilt), std::cos(tilt)})});
    bones.emplace_back(Capsule{{0, 104, -14}, {0, 92, -42}, 7});  // coccyx
    bones.emplace_back(Ellipsoid{{0, 66, 106}, {26, 20, 13}});    // fifth lumbar vertebral body
    return bones;
}

// An arc in the plane of unit vectors a (angle 0) and b (angle 90 degrees).
ArcTube arcBetween(const glm::dvec3& center, const glm::dvec3& a, const glm::dvec3& b,
                   std::array<double, 2> degrees, double bend)
{
    const double from = degrees[0] * std::numbers::pi / 180.0, to = degrees[1] * std::numbers::pi / 180.0;
    const double mid = 0.5 * (from + to);
    ArcTube t;
    t.center = center;
    t.e1 = std::cos(mid) * a + std::sin(mid) * b;
    t.e2 = -std::sin(mid) * a + std::cos(mid) * b;
    t.bend = bend;
    t.halfAngle = 0.5 * (to - from);
    return t;
}

// `gasRadius` 0 leaves the rectum without gas.
Pelvis makePelvis(double bladderFill, double gasRadius)
{
    Pelvis m;
    m.bones = pelvisBones();
    m.bladder = Part(bladderAt(bladderFill));
    // The rectum follows the sacral curve: from behind the prostate up and back towards S3.
    ArcTube rectum = arcBetween({0, -30, 40}, {0, 1, 0}, {0, 0, 1}, {-76, -8}, 88);
    rectum.radius = 14;
    m.rectum = Part(rectum);
    rectum.radius -= kRectalWall;
    m.rectumLumen = Part(rectum);
    // Supine, gas rises to the anterior (-y) side of the lumen.
    const glm::dvec3 gasCenter = nearestOnArc(rectum, {0, 30, -16}) + glm::dvec3(0, -5, 0);
    m.gas = Part(Ellipsoid{gasCenter, glm::dvec3(std::max(gasRadius, 1e-3))});
    if (gasRadius <= 0.0) m.gas.box = {glm::dvec3(INFINITY), glm::dvec3(-INFINITY)};  // empty: never inside
    return m;
}

// The trunk is an elliptic cylinder cut at the crotch; below it the thighs are two cylinders.
double bodyDistance(const glm::dvec3& p)
{
    const auto ellipse = [](glm::dvec2 q, glm::dvec2 r) {
        const double k0 = glm::length(q / r), k1 = glm::length(q / (r * r));
        return k1 == 0.0 ? -std::min(r.x, r.y) : k0 * (k0 - 1.0) / k1;
    };
    const double trunk = std::max(ellipse({p.x, p.y}, {170, 125}), -90.0 - p.z);
    const double thighs = ellipse({std::abs(p.x) - 100.0, p.y}, {70, 80});
    return std::min(trunk, thighs);
}

double boneDistance(const Pelvis& m, const glm::dvec3& p, double band)
{
    double d = band;
    for (const Part& bone : m.bones) d = std::min(d, bone.distance(p, band));
    return d;
}

// Outer to inner; later tissues win (bone over everything, the prostate over the bladder).
Sample samplePelvis(const Pelvis& m, const glm::dvec3& p, double h)
{
    const double band = 2.0 * h;  // beyond it a distance only needs its sign
    Sample s{kAirHu, kAirMr, 0};
    const double body = bodyDistance(p);
    if (body > band) return s;
    paint(s, body, kFatHu, kBody, h, kFatMr);
    paint(s, body + kSubcutaneousFat, kMuscleHu, kBody, h, kMuscleMr);
    paint(s, m.pelvicFat.distance(p, band), kFatHu, kBody, h, kFatMr);
    paint(s, std::min(m.rectum.distance(p, band), m.analCanal.distance(p, band)), kMuscleHu, kRectum, h, kMuscleMr);
    const double lumen = m.rectumLumen.distance(p, band);
    paint(s, lumen, kBowelContentHu, kRectum, h, kBowelContentMr);
    paint(s, std::max(lumen, m.gas.distance(p, band)), kAirHu, kRectum, h, kAirMr);
    const double bladder = m.bladder.distance(p, band);
    paint(s, bladder, kMuscleHu, kBladder, h, kMuscleMr);
    paint(s, bladder + kBladderWall, kUrineHu, kBladder, h, kUrineMr);
    paint(s, m.prostate.distance(p, band), kProstateHu, kProstate, h, kProstateMr);
    paint(s, m.centralGland.distance(p, band), kProstateHu, kProstate, h, kCentralGlandMr);
    const double bone = boneDistance(m, p, band);
    paint(s, bone, boneHu(bone, h), kBone, h, boneMr(bone, h));
    return s;
}

// ---- The phantom as a whole ----------------------------------------------------------------

enum class Kind { Ellipsoid, Tube, Pelvis };

// The displacement that grows an ellipsoid into another with the same axes: affine inside,
// fading outside. A tube grows by radius about its fixed centre line.
struct EllipsoidGrowth {
    Ellipsoid from;
    Ellipsoid to;
};
struct TubeGrowth {
    ArcTube from;
    double toRadius = 1.0;
};
using Growth = std::variant<EllipsoidGrowth, TubeGrowth>;

struct Phantom {
    Kind kind = Kind::Pelvis;
    Pelvis pelvis;
    Part object{Ellipsoid{}};  // the ellipsoid or tube
    double objectHu = 0.0;
    std::uint8_t objectLabel = 1;
    Shape target;           // what the dose covers
    glm::dvec3 targetCenter{0.0};
    std::string targetField;  // where to point when the target misses the grid
    Growth growth;
    LabelTable table;
};

Sample sampleAt(const Phantom& ph, const glm::dvec3& p, double h)
{
    if (ph.kind == Kind::Pelvis) return samplePelvis(ph.pelvis, p, h);
    Sample s{kAirHu, kAirMr, 0};
    // The analytic objects' MR: a tenth of their value above air's, bright on a dark ground.
    paint(s, ph.object.distance(p, 2.0 * h), ph.objectHu, ph.objectLabel, h, std::max(0.0, 0.1 * (ph.objectHu - kAirHu)));
    return s;
}

// 1 - smoothstep: 1 at the wall, 0 from `falloff` mm outside it, C1 in between.
double fade(double distance, double falloff)
{
    const double u = std::clamp(distance / falloff, 0.0, 1.0);
    return 1.0 - u * u * (3.0 - 2.0 * u);
}

// Inside: x -> to.center + to.axes * (scale * local(x)), which maps the wall onto the new wall.
// Outside: the displacement of the wall point on the ray from the centre, faded by distance.
glm::dvec3 displacementAt(const EllipsoidGrowth& g, const glm::dvec3& x, double falloff)
{
    const glm::dvec3 local = glm::transpose(g.from.axes) * (x - g.from.center);
    const double rho = glm::length(local / g.from.radii);  // 1 on the wall
    const glm::dvec3 scale = g.to.radii / g.from.radii;
    const auto moved = [&](const glm::dvec3& q) { return g.to.center + g.to.axes * (scale * q); };
    if (rho <= 1.0) return moved(local) - x;
    const glm::dvec3 wall = g.from.center + g.from.axes * (local / rho);
    return fade(glm::length(x - wall), falloff) * (moved(local / rho) - wall);
}

glm::dvec3 displacementAt(const TubeGrowth& g, const glm::dvec3& x, double falloff)
{
    const glm::dvec3 radial = x - nearestOnArc(g.from, x);
    const double r = glm::length(radial);
    const double scale = g.toRadius / g.from.radius;
    if (r <= g.from.radius) return (scale - 1.0) * radial;
    return fade(r - g.from.radius, falloff) * (g.toRadius - g.from.radius) * (radial / r);
}

Box boundsOf(const Growth& growth)
{
    if (const auto* e = std::get_if<EllipsoidGrowth>(&growth)) return boundsOf(e->from).joined(boundsOf(e->to));
    const auto& t = std::get<TubeGrowth>(growth);
    ArcTube wider = t.from;
    wider.radius = std::max(t.from.radius, t.toRadius);
    return boundsOf(wider);
}

// The same motion described from its end state: `pull` fields are sampled where tissue ends up.
Growth reversed(const Growth& growth)
{
    if (const auto* e = std::get_if<EllipsoidGrowth>(&growth)) return EllipsoidGrowth{e->to, e->from};
    const auto& t = std::get<TubeGrowth>(growth);
    ArcTube end = t.from;
    end.radius = t.toRadius;
    return TubeGrowth{end, t.from.radius};
}

LabelTable pelvisTable()
{
    LabelTable table;
    table.entries = {{kBody, "body", {0.90f, 0.72f, 0.60f, 1.0f}, {}},
                     {kBone, "bone", {0.95f, 0.93f, 0.82f, 1.0f}, {}},
                     {kBladder, "bladder", {0.98f, 0.85f, 0.20f, 1.0f}, {}},
                     {kProstate, "prostate", {0.90f, 0.25f, 0.25f, 1.0f}, {}},
                     {kRectum, "rectum", {0.55f, 0.35f, 0.15f, 1.0f}, {}}};
    return table;
}

Phantom readPelvis(const NodeContext& c)
{
    Phantom ph;
    ph.kind = Kind::Pelvis;
    ph.pelvis = makePelvis(c.number("pelvis.bladder_fill"), c.number("pelvis.rectal_gas"));
    const auto& prostate = std::get<Ellipsoid>(ph.pelvis.prostate.shape);
    ph.target = prostate;
    ph.targetCenter = prostate.center;
    ph.targetField = "center";
    ph.growth = EllipsoidGrowth{bladderAt(c.number("pelvis.bladder_fill")), bladderAt(c.number("pelvis.fill_to"))};
    ph.table = pelvisTable();
    return ph;
}

Phantom readEllipsoid(const NodeContext& c)
{
    Phantom ph;
    ph.kind = Kind::Ellipsoid;
    const Ellipsoid e{c.vec3("ellipsoid.center"), c.vec3("ellipsoid.radii")};
    ph.object = Part(e);
    ph.objectHu = c.number("ellipsoid.value");
    ph.objectLabel = static_cast<std::uint8_t>(c.integer("ellipsoid.label"));  // schema: 1..255
    ph.target = e;
    ph.targetCenter = e.center;
    ph.targetField = "ellipsoid.center";
    ph.growth = EllipsoidGrowth{e, Ellipsoid{e.center, e.radii * c.number("ellipsoid.expand")}};
    ph.table.entries = {{ph.objectLabel, "ellipsoid", paletteColor(ph.objectLabel), {}}};
    return ph;
}

// The arc lies in the coronal (x-z) plane, its middle straight above `tube.center` (+z).
Phantom readTube(const NodeContext& c)
{
    const double radius = c.number("tube.radius"), bend = c.number("tube.bend_radius");
    if (radius >= bend)
        throw c.error("tube.radius", "must be smaller than bend_radius (" + std::to_string(bend) +
                                         " mm), or the tube folds through its own centre line");
    Phantom ph;
    ph.kind = Kind::Tube;
    const double half = 0.5 * c.number("tube.angle");
    ArcTube t = arcBetween(c.vec3("tube.center"), {0, 0, 1}, {1, 0, 0}, {-half, half}, bend);
    t.radius = radius;
    ph.object = Part(t);
    ph.objectHu = c.number("tube.value");
    ph.objectLabel = static_cast<std::uint8_t>(c.integer("tube.label"));
    ph.target = t;
    ph.targetCenter = t.center + t.bend * t.e1;
    ph.targetField = "tube.center";
    ph.growth = TubeGrowth{t, radius * c.number("tube.expand")};
    ph.table.entries = {{ph.objectLabel, "tube", paletteColor(ph.objectLabel), {}}};
    return ph;
}

Phantom readPhantom(const NodeContext& c)
{
    const std::string kind = c.text("kind");  // the schema's enum admits only these
    // A block for another kind would be silently ignored: say so instead.
    for (const char* block : {"ellipsoid", "tube", "pelvis"})
        if (kind != block && c.has(block))
            throw c.error(block, std::string("applies to kind: ") + block + ", and this phantom's kind is " + kind);
    Phantom ph = kind == "ellipsoid" ? readEllipsoid(c) : kind == "tube" ? readTube(c) : readPelvis(c);
    if (c.text("displacement.convention") == "pull") ph.growth = reversed(ph.growth);
    return ph;
}

// ---- Grids --------------------------------------------------------------------------------

// The main grid, centred on `center`, axis-aligned.
Geometry mainGrid(const NodeContext& c)
{
    Geometry g;
    g.size = c.ivec3("size");
    g.spacing = c.vec3("spacing");
    g.origin = c.vec3("center") - g.spacing * (glm::dvec3(g.size) - 1.0) * 0.5;
    return g;
}

// A grid of `spacing` over `box` clipped to the main grid's voxel centres; size 0 if they miss.
Geometry subGrid(const Geometry& main, const Box& box, const glm::dvec3& spacing)
{
    const glm::dvec3 lo = glm::max(box.lo, main.origin);
    const glm::dvec3 hi = glm::min(box.hi, main.indexToWorld(glm::dvec3(main.size - 1)));
    Geometry g;
    g.spacing = spacing;
    g.origin = lo;
    if (glm::any(glm::lessThan(hi, lo))) return g;
    // Rounded down so the sub-grid stays inside the main one; one voxel at least. Clamped so a
    // tiny spacing overflows no int and is refused by the size check instead.
    g.size = glm::ivec3(glm::min(glm::floor((hi - lo) / spacing + 1e-9), glm::dvec3(1 << 30))) + 1;
    return g;
}

// Throws at `field` when a grid would be too large to allocate.
void checkSize(const NodeContext& c, const std::string& field, const Geometry& g, int components, ScalarType type)
{
    try {
        checkVolumeSize(g.size, components, type, "the grid");
    } catch (const IoError& e) {
        throw c.error(field, e.what());
    }
}

struct DoseModel {
    double max = 0.0;
    double margin = 0.0;    // target to planning target volume, mm
    double penumbra = 0.0;  // standard deviation of the dose edge, mm
};

// A fraction of the dose spreads wider, as the low-dose bath of a multi-field plan.
constexpr double kBathFraction = 0.15;
constexpr double kBathWidth = 15.0;  // mm, standard deviation

// Relative dose at signed distance sd (mm) from the target: error-function edges at the PTV.
double relativeDose(const DoseModel& d, double sd)
{
    const double s = sd - d.margin;
    const double core = 0.5 * std::erfc(s / (d.penumbra * std::numbers::sqrt2));
    const double bath = 0.5 * std::erfc(s / (kBathWidth * std::numbers::sqrt2));
    return (1.0 - kBathFraction) * core + kBathFraction * bath;
}

// Everything evaluation needs, found without allocating: `check` builds it too.
struct Plan {
    Phantom phantom;
    Geometry grid;
    Geometry doseGrid;
    Geometry displacementGrid;
    DoseModel dose;
    double falloff = 0.0;
};

Plan makePlan(const NodeContext& c)
{
    Plan plan;
    plan.phantom = readPhantom(c);
    plan.grid = mainGrid(c);
    checkSize(c, "size", plan.grid, 1, ScalarType::I16);
    plan.dose = {c.number("dose.max"), c.number("dose.margin"), c.number("dose.penumbra")};
    // Out to where the bath has fallen below half a percent of its peak.
    const Box doseBox = boundsOf(plan.phantom.target).grown(plan.dose.margin + 3.0 * kBathWidth);
    plan.doseGrid = subGrid(plan.grid, doseBox, c.vec3("dose.spacing"));
    if (plan.doseGrid.size.x == 0)
        throw c.error(plan.phantom.targetField, "the dose target lies outside the grid");
    checkSize(c, "dose.spacing", plan.doseGrid, 1, ScalarType::F32);
    plan.falloff = c.number("displacement.falloff");
    const glm::dvec3 spacing = c.vec3("displacement.spacing");
    // One voxel beyond the fade, so the field is zero on the grid's edge (and clamped beyond).
    const Box motionBox = boundsOf(plan.phantom.growth).grown(plan.falloff + glm::length(spacing));
    plan.displacementGrid = subGrid(plan.grid, motionBox, spacing);
    if (plan.displacementGrid.size.x == 0)
        throw c.error(plan.phantom.targetField, "the displaced object lies outside the grid");
    checkSize(c, "displacement.spacing", plan.displacementGrid, 3, ScalarType::F32);
    return plan;
}

// ---- Outputs --------------------------------------------------------------------------------

// splitmix64's finalizer: a well-mixed, platform-independent hash.
std::uint64_t mix64(std::uint64_t x)
{
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

// A standard normal number for (seed, voxel), by Box-Muller on two hashed uniforms.
double gaussian(std::uint64_t seed, std::uint64_t voxel)
{
    const std::uint64_t key = mix64(seed + 0x9e3779b97f4a7c15ull) ^ (voxel * 2);
    const double u1 = (static_cast<double>(mix64(key) >> 11) + 0.5) * 0x1p-53;  // (0, 1)
    const double u2 = static_cast<double>(mix64(key + 1) >> 11) * 0x1p-53;      // [0, 1)
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

struct Noise {
    double sigma = 0.0;  // HU
    std::uint64_t seed = 0;
};

// Intensity (int16 HU, clamped to the CT range), the MR-like image (int16, its own noise of
// the same sigma) and labels, voxel by voxel.
void rasterize(const Phantom& ph, const Noise& noise, Volume& intensity, Volume& mr, Labels& labels)
{
    const Geometry& g = intensity.geometry;
    const double h = std::cbrt(g.spacing.x * g.spacing.y * g.spacing.z);  // voxel size for the blend
    auto* hu = intensity.as<std::int16_t>();
    auto* label = labels.as<std::uint8_t>();
    auto* mrValue = mr.as<std::int16_t>();
    for (int k = 0; k < g.size.z; ++k)
        for (int j = 0; j < g.size.y; ++j)
            for (int i = 0; i < g.size.x; ++i) {
                const std::size_t v = intensity.index(i, j, k);
                const Sample s = sampleAt(ph, g.indexToWorld({i, j, k}), h);
                const double value = noise.sigma > 0.0 ? s.hu + noise.sigma * gaussian(noise.seed, v) : s.hu;
                hu[v] = static_cast<std::int16_t>(std::lround(std::clamp(value, -1024.0, 3071.0)));
                const double m = noise.sigma > 0.0 ? s.mr + noise.sigma * gaussian(noise.seed + 1, v) : s.mr;
                mrValue[v] = static_cast<std::int16_t>(std::lround(std::clamp(m, 0.0, 4095.0)));
                label[v] = s.label;
            }
}

std::shared_ptr<Volume> makeDose(const Plan& plan)
{
    auto dose = std::make_shared<Volume>(Volume::allocate(plan.doseGrid, ScalarType::F32));
    const Geometry& g = dose->geometry;
    const Phantom& ph = plan.phantom;
    // Normalized so that the target's centre receives exactly the maximum.
    const double peak = relativeDose(plan.dose, signedDistance(ph.target, ph.targetCenter));
    auto* gy = dose->as<float>();
    for (int k = 0; k < g.size.z; ++k)
        for (int j = 0; j < g.size.y; ++j)
            for (int i = 0; i < g.size.x; ++i) {
                const double sd = signedDistance(ph.target, g.indexToWorld({i, j, k}));
                gy[dose->index(i, j, k)] =
                    static_cast<float>(plan.dose.max * std::min(1.0, relativeDose(plan.dose, sd) / peak));
            }
    dose->units = "Gy";
    dose->window = Window{0.5 * plan.dose.max, plan.dose.max};
    dose->computeRange();
    return dose;
}

std::shared_ptr<Volume> makeDisplacement(const Plan& plan)
{
    auto field = std::make_shared<Volume>(Volume::allocate(plan.displacementGrid, ScalarType::F32, 3));
    const Geometry& g = field->geometry;
    auto* mm = field->as<float>();
    for (int k = 0; k < g.size.z; ++k)
        for (int j = 0; j < g.size.y; ++j)
            for (int i = 0; i < g.size.x; ++i) {
                const glm::dvec3 x = g.indexToWorld({i, j, k});
                const glm::dvec3 d = std::visit(
                    [&](const auto& growth) { return displacementAt(growth, x, plan.falloff); }, plan.phantom.growth);
                float* out = mm + 3 * field->index(i, j, k);
                for (int c = 0; c < 3; ++c) out[c] = static_cast<float>(d[c]);
            }
    field->units = "mm";
    field->computeRange();
    return field;
}

void check(NodeContext& c) { makePlan(c); }

Outputs evaluate(NodeContext& c)
{
    const Plan plan = makePlan(c);
    auto intensity = std::make_shared<Volume>(Volume::allocate(plan.grid, ScalarType::I16));
    auto mr = std::make_shared<Volume>(Volume::allocate(plan.grid, ScalarType::I16));
    auto labels = std::make_shared<Labels>();
    static_cast<Volume&>(*labels) = Volume::allocate(plan.grid, ScalarType::U8);
    rasterize(plan.phantom, {c.number("noise"), static_cast<std::uint64_t>(c.integer("seed"))}, *intensity, *mr, *labels);
    mr->window = Window{450.0, 900.0};
    mr->computeRange();
    intensity->units = "HU";
    intensity->window = Window{40.0, 400.0};  // soft tissue
    intensity->computeRange();
    labels->table = plan.phantom.table;
    labels->computeRange();
    auto displacement = makeDisplacement(plan);
    // The patient's rigid error moves the anatomy; the dose stays where the plan put it.
    if (const auto motion = c.transform()) {
        RigidMotion shared = *motion;
        shared.center = motion->center.value_or(plan.grid.centre());
        moveRigidly(*intensity, shared);
        moveRigidly(*mr, shared);
        moveRigidly(*labels, shared);
        moveRigidly(*displacement, shared);
        turnVectors(*displacement, shared.rotation());
    }
    return {{"intensity", intensity}, {"mr", mr}, {"labels", labels}, {"dose", makeDose(plan)}, {"displacement", displacement}};
}

const NodeRegistration registration{NodeTypeDef{
    .name = "image.phantom",
    .doc = "Deterministic analytic volumes for tests and demos: an ellipsoid, a curved tube or a pelvis.",
    .inputs = {},
    .outputs = {{"intensity", Volume::kType, "CT-like int16 HU on the main grid"},
                {"mr", Volume::kType, "an MR-like (T2-weighted) int16 image of the same tissues on the main grid: a second modality, registered"},
                {"labels", Labels::kType, "uint8 object labels on the main grid, with their table"},
                {"dose", Volume::kType, "float32 Gy on a coarser grid over a sub-box around the target"},
                {"displacement", Volume::kType, "float32 3-vectors in mm over a sub-box: the object growing"}},
    .fileParams = {},
    .cache = CachePolicy::Disk,
    .check = check,
    .evaluate = evaluate,
}};

}  // namespace
}  // namespace mgr
