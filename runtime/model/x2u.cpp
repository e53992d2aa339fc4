#include "runtime/model/x2u.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <optional>
#include <thread>

#include <sys/mman.h>

#include "runtime/model/catalog.h"

namespace mgr {

namespace {
// Rounded up to whole 2 MiB pages: a huge page cannot be part of two mappings.
size_t pageBytes(size_t bytes)
{
    const size_t huge = size_t{2} << 20;
    return (std::max(bytes, size_t{1}) + huge - 1) / huge * huge;
}
}  // namespace

void* allocatePages(size_t bytes)
{
    void* p = mmap(nullptr, pageBytes(bytes), PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    madvise(p, pageBytes(bytes), MADV_HUGEPAGE);  // advice only: small pages work as well
    return p;
}

void freePages(void* p, size_t bytes) { munmap(p, pageBytes(bytes)); }

X2UGrid::X2UGrid(const Geometry& g)
    : geometry(g), x2u(Volume::allocate(g, ScalarType::U16, 4)), object(g.voxelCount()), t(g.voxelCount())
{
}

namespace {

struct Cell {
    glm::vec3 m00, m10, m01, m11;  // tails: (a, b) = (0,0), (1,0), (0,1), (1,1)
    glm::vec3 b00, b10, b01, b11;  // tips
    float u0, u1, v0, v1;
};

struct Solution {
    float a, b, t;
    bool ok;
};

// A cell's map in monomial form, X(a, b, t) = M(a, b) + t D(a, b) with M = m0 + a ma + b mb
// + ab mab and D (the spoke, tip - tail) alike: the same map as the corners give, in fewer
// operations per Newton step.
struct CellMap {
    glm::vec3 m0, ma, mb, mab, d0, da, db, dab;

    explicit CellMap(const Cell& c)
        : m0(c.m00), ma(c.m10 - c.m00), mb(c.m01 - c.m00), mab(c.m11 - c.m10 - c.m01 + c.m00), d0(c.b00 - c.m00),
          da((c.b10 - c.m10) - d0), db((c.b01 - c.m01) - d0), dab((c.b11 - c.m11) - (c.b10 - c.m10) - (c.b01 - c.m01) + d0)
    {
    }

    glm::vec3 at(float a, float b, float t) const
    {
        return m0 + a * ma + b * (mb + a * mab) + t * (d0 + a * da + b * (db + a * dab));
    }
};

// One step toward X(a, b, t) = p, given the residual r and the Jacobian's columns: Newton's
// (Cramer's rule) where the Jacobian is well conditioned, else damped (Levenberg-Marquardt)
// so that a tube's axis, where every spoke of a ring starts at one point and b has no say,
// does not stop it.
glm::vec3 step(const glm::vec3& ja, const glm::vec3& jb, const glm::vec3& jt, const glm::vec3& r)
{
    const glm::vec3 bt = glm::cross(jb, jt);
    const float det = glm::dot(ja, bt);
    // |det| / (|ja| |jb| |jt|) is the sine-volume of the columns: above 1e-3 the damping (1e-6
    // of the trace) would change the step by less than a part in a thousand.
    if (det * det > 1e-6f * glm::dot(ja, ja) * glm::dot(jb, jb) * glm::dot(jt, jt))
        return glm::vec3(glm::dot(r, bt), glm::dot(ja, glm::cross(r, jt)), glm::dot(ja, glm::cross(jb, r))) / det;
    const glm::mat3 j(ja, jb, jt);
    glm::mat3 normal = glm::transpose(j) * j;
    const float lambda = 1e-6f * (normal[0][0] + normal[1][1] + normal[2][2]) + 1e-12f;
    for (int k = 0; k < 3; ++k) normal[k][k] += lambda;
    return glm::inverse(normal) * (glm::transpose(j) * r);
}

// Newton's method on X(a, b, t) = p, by default from the cell's middle, until the residual is
// under `tolerance` (mm, squared).
Solution newton(const CellMap& c, const glm::vec3& p, float t, float a = 0.5f, float b = 0.5f, float tolerance = 4e-6f)
{
    const glm::vec3 local = p - c.m0;  // small numbers: float keeps its digits for the residual
    for (int iteration = 0; iteration < 20; ++iteration) {
        const glm::vec3 mb = c.mb + a * c.mab, db = c.db + a * c.dab;  // d/db of M and of D
        const glm::vec3 d = c.d0 + a * c.da + b * db;
        const glm::vec3 r = local - (a * c.ma + b * mb + t * d);
        // Converged to 2 micrometres by default: on an axis, where v has no say, no closer is possible.
        if (glm::dot(r, r) < tolerance) return {a, b, t, true};
        const glm::vec3 ja = (c.ma + b * c.mab) + t * (c.da + b * c.dab), jb = mb + t * db;
        const glm::vec3 delta = step(ja, jb, d, r);
        a += delta.x;
        b += delta.y;
        t += delta.z;
        // Far outside after a few steps: this cell does not hold the point.
        if (iteration >= 1 && (a < -1 || a > 2 || b < -1 || b > 2 || t < -1 || t > 3)) return {a, b, t, false};
    }
    return {a, b, t, false};
}

// From the boundary first; near a degenerate medial locus (a tube's axis, a crest fan's
// hub) that can stall, so again from close to the locus.
Solution invert(const Cell& c, const glm::vec3& p)
{
    const CellMap map(c);
    const Solution s = newton(map, p, 1.0f);
    return s.ok ? s : newton(map, p, 0.05f);
}

// The point's (u, v, t) in this cell, if the cell's prism holds it.
std::optional<ModelInverse::UVT> solveIn(const Cell& c, const glm::vec3& p)
{
    const float eps = 1e-3f;
    const Solution s = invert(c, p);
    // A point on the medial locus may come out a hair below it (t < 0): it is still on it.
    if (!s.ok || s.a < -eps || s.a > 1 + eps || s.b < -eps || s.b > 1 + eps || s.t < -0.05f || s.t > 2) return std::nullopt;
    return ModelInverse::UVT{glm::mix(c.u0, c.u1, std::clamp(s.a, 0.0f, 1.0f)), glm::mix(c.v0, c.v1, std::clamp(s.b, 0.0f, 1.0f)),
                             std::max(s.t, 0.0f)};
}

std::vector<Cell> cellsOf(const MedialModel& model, int density)
{
    const MedialModel::Dense d = model.dense(density);
    std::vector<Cell> cells;
    for (int i = 0; i + 1 < d.rows; ++i)
        for (int k = 0; k < d.around; ++k) {
            const int k1 = (k + 1) % d.around;
            Cell c{d.tail(i, k), d.tail(i + 1, k), d.tail(i, k1), d.tail(i + 1, k1),
                   d.tip(i, k), d.tip(i + 1, k), d.tip(i, k1), d.tip(i + 1, k1),
                   d.u[static_cast<size_t>(i)], d.u[static_cast<size_t>(i + 1)],
                   static_cast<float>(k) / d.around, static_cast<float>(k + 1) / d.around};
            cells.push_back(c);
        }
    return cells;
}

// What rasterize() accepts in a layer [t0, t1] of a cell: a, b and t within kEps of [0, 1]^2
// x [t0, t1] (a point on the medial locus may come out a hair below it).
constexpr float kEps = 1e-3f;

struct Layer {
    float t0, t1;
    float tLow() const { return t0 - kEps; }
    float tHigh() const { return t1 + kEps; }
    bool accepts(const Solution& s) const
    {
        return s.ok && s.a >= -kEps && s.a <= 1 + kEps && s.b >= -kEps && s.b <= 1 + kEps && s.t >= tLow() && s.t <= tHigh();
    }
    // Outside, but by less than 0.05 in a parameter that has little say where it is.
    bool nearMiss(const Solution& s) const
    {
        auto near = [](float x, float low, float high) { return (x < low && x > low - 0.05f) || (x > high && x < high + 0.05f); };
        return !accepts(s) && (near(s.a, -kEps, 1 + kEps) || near(s.b, -kEps, 1 + kEps) || near(s.t, tLow(), tHigh()));
    }
};

// Near a tube's axis b has little say in the position (and near an end cap, where spokes
// shrink to nothing, t): converged to 2 micrometres it can be off by a few hundredths, which
// leaves a voxel on the seam between two cells outside both. A near miss is solved to 0.1
// micrometre before it is turned away.
Solution polished(const CellMap& map, const glm::vec3& p, const Solution& s)
{
    const Solution fine = newton(map, p, s.t, s.a, s.b, 1e-8f);
    return fine.ok ? fine : s;
}

// A layer of a cell, {X(a, b, t)} over the box of (a, b, t) it accepts, is a trilinear image
// of that box and so lies in the convex hull of the box's eight corners: between the corners'
// lowest and highest n . x for any n. With n the normals of the six faces (unit; degenerate
// faces, a tube's axis, are left out) that bounds it closely, and a voxel row's stretch
// inside all six slabs is a few divisions. Exact: a voxel outside cannot have an accepted
// solution, so no Newton solve is wasted on it and none that counts is skipped.
struct LayerHull {
    glm::vec3 corner[8];  // index: a + 2 b + 4 t, each 0 (low) or 1 (high)
    glm::vec3 normal[6];
    float lo[6], hi[6], inverseSlope[6] = {};
    int count = 0;

    LayerHull(const CellMap& map, const Layer& layer)
    {
        for (int k = 0; k < 8; ++k)
            corner[k] = map.at(k & 1 ? 1 + kEps : -kEps, k & 2 ? 1 + kEps : -kEps, k & 4 ? layer.tHigh() : layer.tLow());
        // Each face by its corners in order around it; its normal from the diagonals.
        const int faces[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};
        for (const auto& f : faces) {
            const glm::vec3 n = glm::cross(corner[f[2]] - corner[f[0]], corner[f[3]] - corner[f[1]]);
            const float length = glm::length(n);
            if (length < 1e-6f) continue;
            normal[count] = n / length;
            lo[count] = 1e30f, hi[count] = -1e30f;
            for (const auto& c : corner) {
                const float h = glm::dot(normal[count], c);
                lo[count] = std::min(lo[count], h), hi[count] = std::max(hi[count], h);
            }
            // A micrometre for float rounding in the voxel positions.
            lo[count] -= 1e-3f, hi[count] += 1e-3f;
            ++count;
        }
    }

    // The voxel index box around the corners.
    void box(const Geometry& g, glm::ivec3& boxLo, glm::ivec3& boxHi) const
    {
        glm::dvec3 mn(1e30), mx(-1e30);
        for (const auto& c : corner) {
            const glm::dvec3 q = g.worldToIndex(glm::dvec3(c));
            mn = glm::min(mn, q), mx = glm::max(mx, q);
        }
        boxLo = glm::max(glm::ivec3(glm::ceil(mn)), glm::ivec3(0));
        boxHi = glm::min(glm::ivec3(glm::floor(mx)), g.size - 1);
    }

    // For rows along `step`: each slab's n . step, inverted (0 where the row runs along the slab).
    void alongRows(const glm::vec3& step)
    {
        for (int k = 0; k < count; ++k) {
            const float slope = glm::dot(normal[k], step);
            inverseSlope[k] = std::abs(slope) < 1e-9f ? 0.0f : 1.0f / slope;
        }
    }

    // The stretch [x0, x1] of the row start + x step (x in [x0, x1] on entry) inside every
    // slab; x0 > x1 when none.
    void clip(const glm::vec3& start, int& x0, int& x1) const
    {
        float f0 = static_cast<float>(x0), f1 = static_cast<float>(x1);
        for (int k = 0; k < count; ++k) {
            const float base = glm::dot(normal[k], start);
            if (inverseSlope[k] == 0) {
                if (base < lo[k] || base > hi[k]) f1 = f0 - 1;
                continue;
            }
            const float e0 = (lo[k] - base) * inverseSlope[k], e1 = (hi[k] - base) * inverseSlope[k];
            f0 = std::max(f0, std::min(e0, e1)), f1 = std::min(f1, std::max(e0, e1));
        }
        if (f0 > f1) {
            x1 = x0 - 1;
            return;
        }
        x0 = static_cast<int>(std::ceil(f0)), x1 = static_cast<int>(std::floor(f1));
    }
};

// Neighbouring voxels have neighbouring solutions: each solve starts from the row's last two
// extrapolated (off by the square of a voxel, which saves a Newton step), else from its last
// one, else from the first of the row before.
struct Guesses {
    Solution rowFirst;
    Solution last{}, before{};
    int lastX = 0, beforeX = 0;
    bool inRow = false;

    void newRow()
    {
        inRow = false;
        lastX = beforeX = -3;
    }
    Solution at(int x) const
    {
        if (!inRow) return rowFirst;
        if (lastX == x - 1 && beforeX == x - 2) return {2 * last.a - before.a, 2 * last.b - before.b, 2 * last.t - before.t, true};
        return last;
    }
    void record(int x, const Solution& s)
    {
        if (!inRow) rowFirst = s;
        inRow = true;
        before = last, beforeX = lastX;
        last = s, lastX = x;
    }
};

// (u, q, s) of a voxel's texel in x2u, each [0, 1] scaled to [0, 65535] and rounded to nearest
// by + 0.5 and truncation, inline, where std::lround is a library call per value.
void write(std::uint16_t* texel, float u, float v, float t)
{
    auto scaled = [](float x) { return static_cast<std::uint16_t>(std::clamp(x, 0.0f, 1.0f) * kCatalogScale + 0.5f); };
    const glm::vec2 qs = splitMapping(v, t);
    texel[0] = scaled(u);
    texel[1] = scaled(qs.x);
    texel[2] = scaled(qs.y);
}

// A chunk of z, [zBegin, zEnd), of one object: the unit a worker takes.
struct Slab {
    X2UGrid& grid;
    std::uint16_t id;
    int zBegin, zEnd;
    RasterStats& stats;
};

// One layer of one cell, prepared once per object for every chunk: its hull and voxel box.
struct CellLayer {
    const Cell* cell;
    const CellMap* map;
    Layer layer;
    LayerHull hull;
    glm::ivec3 lo, hi;

    CellLayer(const Cell& c, const CellMap& m, const Layer& l, const Geometry& g)
        : cell(&c), map(&m), layer(l), hull(m, l)
    {
        hull.box(g, lo, hi);
        hull.alongRows(glm::vec3(g.direction[0] * g.spacing.x));
    }
};

// A voxel row's stretch inside a layer's hull, along index x.
struct Row {
    glm::vec3 start, step;  // world: the voxel at x = 0, and one voxel along x
    size_t first;           // the index of the voxel at x = 0
    int x0, x1;
};

// The voxel's solution in the cell, starting from the row's guess. Where the cell folds over
// (in a collar) a guess from a neighbour can lead to a root outside the cell while the voxel
// has one inside: a turned-away or failed solve is tried again from the layer's middle.
Solution solve(const CellLayer& cl, const glm::vec3& p, const Solution& from)
{
    const float middle = 0.5f * (cl.layer.t0 + cl.layer.t1);
    const CellMap& map = *cl.map;
    Solution s = from.ok ? newton(map, p, from.t, from.a, from.b) : newton(map, p, middle);
    if (from.ok && !cl.layer.accepts(s)) {
        const Solution cold = newton(map, p, middle);
        if (!s.ok || cl.layer.accepts(cold)) s = cold;
    }
    if (!s.ok && cl.layer.t0 == 0) s = newton(map, p, 0.05f);
    if (s.ok && cl.layer.nearMiss(s)) s = polished(map, p, s);
    return s;
}

void rasterizeRow(const CellLayer& cl, const Row& row, Guesses& guess, Slab& slab)
{
    X2UGrid& grid = slab.grid;
    for (int x = row.x0; x <= row.x1; ++x) {
        const size_t voxel = row.first + static_cast<size_t>(x);
        const bool taken = grid.object[voxel] != 0;
        if (taken && grid.t[voxel] <= cl.layer.t0) continue;  // nothing here can beat what it has
        ++slab.stats.tested;
        const Solution s = solve(cl, row.start + static_cast<float>(x) * row.step, guess.at(x));
        if (s.ok && s.a > -0.5f && s.a < 1.5f && s.b > -0.5f && s.b < 1.5f) guess.record(x, s);
        if (!cl.layer.accepts(s)) continue;
        const float t = std::clamp(s.t, 0.0f, 2.0f);
        if (taken && t >= grid.t[voxel]) continue;
        grid.t[voxel] = t;
        grid.object[voxel] = slab.id;
        write(grid.x2u.as<std::uint16_t>() + 4 * voxel, glm::mix(cl.cell->u0, cl.cell->u1, std::clamp(s.a, 0.0f, 1.0f)),
              glm::mix(cl.cell->v0, cl.cell->v1, std::clamp(s.b, 0.0f, 1.0f)), t);
        ++slab.stats.written;
    }
}

// One cell's layer over the chunk's voxels.
void rasterizeLayer(const CellLayer& cl, Slab& slab)
{
    const Geometry& g = slab.grid.geometry;
    const glm::ivec3& lo = cl.lo;
    // World positions in float from each z plane's first voxel, as the Newton solves take them.
    const glm::vec3 stepX(g.direction[0] * g.spacing.x), stepY(g.direction[1] * g.spacing.y);
    Guesses guess{{0.5f, 0.5f, 0.5f * (cl.layer.t0 + cl.layer.t1), false}};
    for (int z = std::max(lo.z, slab.zBegin); z <= std::min(cl.hi.z, slab.zEnd - 1); ++z) {
        const glm::vec3 plane(g.indexToWorld({lo.x, lo.y, z}));
        for (int y = lo.y; y <= cl.hi.y; ++y) {
            const size_t first = (static_cast<size_t>(z) * static_cast<size_t>(g.size.y) + static_cast<size_t>(y)) *
                                     static_cast<size_t>(g.size.x) + static_cast<size_t>(lo.x);
            Row row{plane + static_cast<float>(y - lo.y) * stepY, stepX, first, 0, cl.hi.x - lo.x};
            cl.hull.clip(row.start, row.x0, row.x1);
            guess.newRow();
            rasterizeRow(cl, row, guess, slab);
        }
    }
}

// A prism is visited in four layers of t: their hulls hug a slanted prism far tighter than
// one for all of it, and the Newton solves each start in their layer. Layer by layer over all
// cells (`layers` is in that order): by the time the collar's wide layers come, the inside is
// written and its voxels are passed over at a glance.
void rasterizeChunk(const std::vector<CellLayer>& layers, Slab slab)
{
    for (const CellLayer& cl : layers)
        if (cl.lo.z < slab.zEnd && cl.hi.z >= slab.zBegin) rasterizeLayer(cl, slab);
}

// Every cell's four layers, layer by layer.
std::vector<CellLayer> cellLayers(const std::vector<Cell>& cells, const std::vector<CellMap>& maps, const Geometry& g)
{
    std::vector<CellLayer> layers;
    layers.reserve(4 * cells.size());
    for (int layer = 0; layer < 4; ++layer)
        for (size_t i = 0; i < cells.size(); ++i) layers.emplace_back(cells[i], maps[i], Layer{0.5f * layer, 0.5f * layer + 0.5f}, g);
    return layers;
}

}  // namespace

struct ModelInverse::Cells {
    std::vector<Cell> cells;
    std::vector<std::pair<glm::vec3, glm::vec3>> boxes;  // world bounds of each cell's prism
};

ModelInverse::ModelInverse(const MedialModel& model, int density) : cells_(std::make_unique<Cells>())
{
    cells_->cells = cellsOf(model, density);
    for (const Cell& c : cells_->cells) {
        const glm::vec3 points[8] = {c.m00, c.m10, c.m01, c.m11, 2.0f * c.b00 - c.m00, 2.0f * c.b10 - c.m10,
                                     2.0f * c.b01 - c.m01, 2.0f * c.b11 - c.m11};
        glm::vec3 lo(1e30f), hi(-1e30f);
        for (const auto& p : points) lo = glm::min(lo, p), hi = glm::max(hi, p);
        // The smooth model bulges a little past the cells' corners: pad the boxes.
        const glm::vec3 pad = 0.05f * (hi - lo) + 0.1f;
        cells_->boxes.push_back({lo - pad, hi + pad});
    }
}

ModelInverse::~ModelInverse() = default;

ModelInverse::UVT ModelInverse::at(const glm::vec3& world) const
{
    UVT best;
    for (size_t i = 0; i < cells_->cells.size(); ++i) {
        const auto& [lo, hi] = cells_->boxes[i];
        if (glm::any(glm::lessThan(world, lo)) || glm::any(glm::greaterThan(world, hi))) continue;
        const auto uvt = solveIn(cells_->cells[i], world);
        if (uvt && uvt->t < best.t) best = *uvt;
    }
    return best;
}

RasterStats rasterize(const MedialModel& model, std::uint16_t objectId, int density, X2UGrid& grid,
                      const std::function<void()>& onLayer)
{
    const std::vector<Cell> cells = cellsOf(model, density);
    std::vector<CellMap> maps;
    for (const Cell& c : cells) maps.emplace_back(c);
    const std::vector<CellLayer> layers = cellLayers(cells, maps, grid.geometry);
    int zLo = grid.geometry.size.z, zHi = -1;
    for (const CellLayer& cl : layers) zLo = std::min(zLo, cl.lo.z), zHi = std::max(zHi, cl.hi.z);
    // Chunks of kChunk planes of z, taken by whichever worker is free: no two write the same
    // voxel, an object in one corner still keeps every worker busy, and as the chunks are fixed
    // (by z alone) the result depends neither on timing nor on the number of workers.
    constexpr int kChunk = 8;
    const int firstChunk = std::max(zLo, 0) / kChunk, chunks = zHi < zLo ? 0 : zHi / kChunk + 1 - firstChunk;
    const int workers = static_cast<int>(std::max(1u, std::min(8u, std::thread::hardware_concurrency())));
    std::vector<RasterStats> stats(static_cast<size_t>(workers));
    std::atomic<int> next{0}, done{0};
    int reported = 0;  // calls of onLayer so far: a quarter of the chunks each
    std::vector<std::thread> threads;
    for (int w = 0; w < workers; ++w)
        threads.emplace_back([&, w] {
            // Counted apart and added once: neighbouring elements of `stats` share a cache line,
            // and counting into them from both workers took as long as the solves.
            RasterStats mine;
            for (int c = next++; c < chunks; c = next++) {
                const int z0 = (firstChunk + c) * kChunk;
                rasterizeChunk(layers, {grid, objectId, z0, z0 + kChunk, mine});
                ++done;
                // The first worker reports progress, so onLayer never runs on two threads at once.
                while (w == 0 && onLayer && reported < 4 && 4 * done >= (reported + 1) * chunks) onLayer(), ++reported;
            }
            stats[static_cast<size_t>(w)] = mine;
        });
    for (auto& t : threads) t.join();
    for (; onLayer && reported < 4; ++reported) onLayer();
    RasterStats total;
    total.cells = cells.size();
    for (const auto& s : stats) total.tested += s.tested, total.written += s.written;
    return total;
}

namespace {
template <class Label> void finishSlab(X2UGrid& grid, Label* labels, size_t begin, size_t end)
{
    // Without branches, so that it vectorizes: t is 0 where object is 0 (fresh pages), and every
    // voxel's texel and label are written anyway.
    std::uint16_t* texels = grid.x2u.as<std::uint16_t>();
    const std::uint16_t* ids = grid.object.data();
    const float* t = grid.t.data();
    for (size_t i = begin; i < end; ++i) {
        const std::uint16_t id = ids[i];
        texels[4 * i + 2] = id == 0 ? std::uint16_t{65535} : texels[4 * i + 2];
        texels[4 * i + 3] = id;
        labels[i] = static_cast<Label>(t[i] <= 1.0f ? id : 0);
    }
}
}  // namespace

void finish(X2UGrid& grid, Labels& objects)
{
    const size_t n = grid.object.size();
    const int workers = static_cast<int>(std::max(1u, std::min(8u, std::thread::hardware_concurrency())));
    std::vector<std::thread> threads;
    for (int w = 0; w < workers; ++w)
        threads.emplace_back([&, w] {
            const size_t begin = n * static_cast<size_t>(w) / static_cast<size_t>(workers);
            const size_t end = n * static_cast<size_t>(w + 1) / static_cast<size_t>(workers);
            if (objects.scalar == ScalarType::U8) finishSlab(grid, objects.as<std::uint8_t>(), begin, end);
            else finishSlab(grid, objects.as<std::uint16_t>(), begin, end);
        });
    for (auto& t : threads) t.join();
}

}  // namespace mgr
