#include "runtime/model/medial.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace mgr {

const char* medialKindName(MedialKind kind) { return kind == MedialKind::Slab ? "slab" : "tube"; }

std::string FitQuality::text() const
{
    // Folds to three decimals, as the warning and docs/medial.md give them: one hid up to 0.05 %.
    char out[320];
    std::snprintf(out, sizeof out,
                  "two-sided distance mean %.2f, p95 %.2f, max %.2f voxels (%.2f / %.2f / %.2f mm); folded %.3f %% of the "
                  "boundary, %.3f %% of the map; Dice %.3f; round trip within 0.5 voxel %.1f %%",
                  mean, p95, max, mean * voxel, p95 * voxel, max * voxel, 100.0 * folded, 100.0 * mapFolds, dice,
                  100.0 * roundTrip);
    return out;
}

std::string MedialModel::describe() const
{
    std::ostringstream out;
    out << medialKindName(kind) << " " << grid.x << " x " << grid.y << " atoms, " << rows.size() << " rows of "
        << spokesPerRow() << " spokes";
    if (!note.empty()) out << "; " << note;
    if (quality) out << "; fit to label " << quality->label << ": " << quality->text();
    return out.str();
}

std::vector<std::string> MedialModel::problems(const FitTolerance& tolerance) const
{
    std::vector<std::string> out;
    if (!quality) return out;
    char text[200];
    if (quality->p95 > tolerance.p95) {
        std::snprintf(text, sizeof text, "the fit's two-sided p95 distance is %.2f voxels (tolerance %.2f)", quality->p95,
                      tolerance.p95);
        out.push_back(text);
    }
    if (quality->dice < tolerance.dice) {
        std::snprintf(text, sizeof text, "Dice of the model against its label is %.3f (tolerance %.2f)", quality->dice,
                      tolerance.dice);
        out.push_back(text);
    }
    if (quality->roundTrip < tolerance.roundTrip) {
        std::snprintf(text, sizeof text, "only %.1f %% of its voxels round-trip within 0.5 voxel (tolerance %.0f %%)",
                      100.0 * quality->roundTrip, 100.0 * tolerance.roundTrip);
        out.push_back(text);
    }
    if (quality->folded > tolerance.folded || quality->mapFolds > 0) {
        // Two digits, and a sliver below a thousandth of a percent as that, not as 1.8e-06.
        auto percent = [](double share) {
            char p[32];
            if (share > 0 && share < 1e-5) return std::string("under 0.001");
            std::snprintf(p, sizeof p, "%.2g", 100.0 * share);
            return std::string(p);
        };
        out.push_back("the model folds: " + percent(quality->folded) + " % of its boundary, " + percent(quality->mapFolds) + " % of its map");
    }
    return out;
}

glm::vec3 catmullRom(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2, const glm::vec3& p3, float f)
{
    const float f2 = f * f, f3 = f2 * f;
    return 0.5f * ((2.0f * p1) + (-p0 + p2) * f + (2.0f * p0 - 5.0f * p1 + 4.0f * p2 - p3) * f2 +
                   (-p0 + 3.0f * p1 - 3.0f * p2 + p3) * f3);
}

namespace {

// The row index and fraction for u; rows are spaced by their own u values.
std::pair<int, float> rowAt(const std::vector<MedialRow>& rows, float u)
{
    const int n = static_cast<int>(rows.size());
    int i = 0;
    while (i < n - 2 && rows[static_cast<size_t>(i + 1)].u <= u) ++i;
    const float span = rows[static_cast<size_t>(i + 1)].u - rows[static_cast<size_t>(i)].u;
    const float f = span > 0 ? (u - rows[static_cast<size_t>(i)].u) / span : 0.0f;
    return {i, std::clamp(f, 0.0f, 1.0f)};
}

// Catmull-Rom around a ring (periodic) at v, of the tails or the tips.
glm::vec3 aroundRing(const MedialRow& row, float v, bool tip)
{
    const int s = static_cast<int>(row.spokes.size());
    const float x = std::fmod(std::fmod(v, 1.0f) + 1.0f, 1.0f) * static_cast<float>(s);
    const int k = std::min(static_cast<int>(std::floor(x)), s - 1);
    auto p = [&](int j) -> const glm::vec3& {
        const Spoke& sp = row.spokes[static_cast<size_t>(((j % s) + s) % s)];
        return tip ? sp.tip : sp.tail;
    };
    // Tails linearly: a crest fan's spokes share one tail, and a curve through them must stay
    // there rather than overshoot off the medial sheet.
    if (!tip) return glm::mix(p(k), p(k + 1), x - static_cast<float>(k));
    return catmullRom(p(k - 1), p(k), p(k + 1), p(k + 2), x - static_cast<float>(k));
}

// Catmull-Rom along the rows at fraction f between rows i and i + 1, through ring(j) for the
// rows j; at the ends the missing neighbour is mirrored so the curve keeps its direction there.
template <class Ring> glm::vec3 betweenRows(Ring ring, int n, int i, float f)
{
    const glm::vec3 p1 = ring(i), p2 = ring(i + 1);
    const glm::vec3 p0 = i > 0 ? ring(i - 1) : 2.0f * p1 - p2;
    const glm::vec3 p3 = i + 2 < n ? ring(i + 2) : 2.0f * p2 - p1;
    return catmullRom(p0, p1, p2, p3, f);
}

glm::vec3 evaluate(const std::vector<MedialRow>& rows, float u, float v, bool tip)
{
    const auto [i, f] = rowAt(rows, u);
    const int n = static_cast<int>(rows.size());
    return betweenRows([&](int j) { return aroundRing(rows[static_cast<size_t>(std::clamp(j, 0, n - 1))], v, tip); }, n, i, f);
}

// The same from rings sampled at `around` values of v per row (row-major).
glm::vec3 alongRows(const std::vector<glm::vec3>& rings, int n, int around, int i, int k, float f)
{
    return betweenRows([&](int j) { return rings[static_cast<size_t>(std::clamp(j, 0, n - 1) * around + k)]; }, n, i, f);
}

}  // namespace

glm::vec3 MedialModel::medial(float u, float v) const { return evaluate(rows, u, v, false); }
glm::vec3 MedialModel::boundary(float u, float v) const { return evaluate(rows, u, v, true); }

MedialModel::Dense MedialModel::dense(int density) const
{
    Dense d;
    const int n = static_cast<int>(rows.size());
    d.rows = (n - 1) * density + 1;
    d.around = spokesPerRow() * density;
    for (int i = 0; i < d.rows; ++i) {
        const int row = std::min(i / density, n - 2);
        const float f = static_cast<float>(i - row * density) / static_cast<float>(density);
        d.u.push_back(glm::mix(rows[static_cast<size_t>(row)].u, rows[static_cast<size_t>(row + 1)].u, f));
    }
    for (int k = 0; k < d.around; ++k) d.v.push_back(static_cast<float>(k) / static_cast<float>(d.around));
    // Each row's ring at each v once (what evaluate() would compute four times per sample).
    std::vector<glm::vec3> tailRing(static_cast<size_t>(n * d.around)), tipRing(tailRing.size());
    for (int j = 0; j < n; ++j)
        for (int k = 0; k < d.around; ++k) {
            const size_t at = static_cast<size_t>(j * d.around + k);
            tailRing[at] = aroundRing(rows[static_cast<size_t>(j)], d.v[static_cast<size_t>(k)], false);
            tipRing[at] = aroundRing(rows[static_cast<size_t>(j)], d.v[static_cast<size_t>(k)], true);
        }
    d.tails.resize(static_cast<size_t>(d.rows * d.around));
    d.tips.resize(d.tails.size());
    for (int i = 0; i < d.rows; ++i) {
        const auto [row, f] = rowAt(rows, d.u[static_cast<size_t>(i)]);
        for (int k = 0; k < d.around; ++k) {
            const size_t out = static_cast<size_t>(i * d.around + k);
            d.tails[out] = alongRows(tailRing, n, d.around, row, k, f);
            d.tips[out] = alongRows(tipRing, n, d.around, row, k, f);
        }
    }
    return d;
}

Mesh MedialModel::surface(float t, int density) const { return surface(dense(density), t); }

Mesh MedialModel::surface(const Dense& d, float t)
{
    Mesh m;
    for (int i = 0; i < d.rows; ++i)
        for (int k = 0; k < d.around; ++k) {
            m.positions.push_back(glm::mix(d.tail(i, k), d.tip(i, k), t));
            m.medial.push_back(d.tail(i, k));
            m.uvt.push_back({d.u[static_cast<size_t>(i)], d.v[static_cast<size_t>(k)], t});
        }
    auto at = [&](int i, int k) { return static_cast<unsigned>(i * d.around + (k % d.around)); };
    for (int i = 0; i + 1 < d.rows; ++i)
        for (int k = 0; k < d.around; ++k) {
            m.triangles.push_back({at(i, k), at(i + 1, k), at(i + 1, k + 1)});
            m.triangles.push_back({at(i, k), at(i + 1, k + 1), at(i, k + 1)});
        }
    m.computeNormals();
    // Orientation depends on how u and v turn: make the normals point away from the medial locus.
    double outward = 0;
    for (size_t i = 0; i < m.positions.size(); ++i) outward += glm::dot(m.normals[i], m.positions[i] - m.medial[i]);
    if (outward < 0) {
        for (auto& tri : m.triangles) std::swap(tri.y, tri.z);
        for (auto& n : m.normals) n = -n;
    }
    return m;
}

}  // namespace mgr
