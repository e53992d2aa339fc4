#include <doctest/doctest.h>

#include <cmath>
#include <functional>

#include "runtime/io/volume_io.h"
#include "tests/support/harness.h"

using namespace mgr;
using namespace mgr::test;
namespace fs = std::filesystem;

namespace {

// A 4 x 3 x 2 grid, 2 x 3 x 4 mm voxels, with `value(i, j, k)` per voxel, in `ext`.
fs::path writeVectors(const fs::path& file, const std::function<glm::dvec3(int, int, int)>& value)
{
    Geometry g;
    g.size = {4, 3, 2};
    g.spacing = {2, 3, 4};
    g.origin = {-5, 7, 1};
    Volume v = Volume::allocate(g, ScalarType::F32, 3);
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 3; ++j)
            for (int i = 0; i < 4; ++i)
                for (int c = 0; c < 3; ++c) v.set(v.index(i, j, k), c, value(i, j, k)[c]);
    writeVolume(v, file);
    return file;
}

glm::dvec3 vectorAt(const Field& f, int i, int j, int k)
{
    const size_t n = f.index(i, j, k);
    return {f.at(n, 0), f.at(n, 1), f.at(n, 2)};
}

}  // namespace

TEST_CASE("nodes/image.field: displacements in mm from NRRD, NIfTI and MetaImage, on the file's grid")
{
    TempDir dir;
    for (const char* name : {"h.nrrd", "h.nii.gz", "h.mha"}) {
        CAPTURE(name);
        writeVectors(dir / name, [](int i, int j, int k) { return glm::dvec3(i, -j, 0.5 * k); });
        writeText(dir / "s.yaml", std::string("mgr: 1\nnodes:\n  h: {type: image.field, file: ") + name + ", scale: 2}\n");
        auto f = loadFile(dir / "s.yaml");
        const auto h = f->evaluateAs<Field>("h");
        CHECK(h->components == 3);
        CHECK(h->units == "mm");
        CHECK(h->geometry.spacing.y == doctest::Approx(3));
        CHECK(h->geometry.origin.x == doctest::Approx(-5));
        CHECK(vectorAt(*h, 3, 2, 1) == glm::dvec3(6, -4, 1));  // scaled by 2
        CHECK(h->largest() == doctest::Approx(std::sqrt(36.0 + 16 + 1)));
        CHECK(h->describe().find("displacement field 4 x 3 x 2") != std::string::npos);
    }
}

TEST_CASE("nodes/image.field: an ImMap h-field holds destinations in voxels, the identity is subtracted")
{
    TempDir dir;
    // Every voxel goes one voxel along i and two back along k: 2 mm in x, -8 mm in z.
    writeVectors(dir / "immap.mha", [](int i, int j, int k) { return glm::dvec3(i + 1, j, k - 2); });
    writeText(dir / "s.yaml", "mgr: 1\nnodes:\n  h: {type: image.field, file: immap.mha, convention: destination_voxels}\n");
    auto f = loadFile(dir / "s.yaml");
    const auto h = f->evaluateAs<Field>("h");
    for (int i = 0; i < 4; ++i) CHECK(vectorAt(*h, i, 1, 1) == glm::dvec3(2, 0, -8));
}

TEST_CASE("nodes/image.field: a rigid transform moves the grid and turns the vectors with it")
{
    TempDir dir;
    writeVectors(dir / "h.nrrd", [](int, int, int) { return glm::dvec3(1, 0, 0); });
    writeText(dir / "s.yaml", "mgr: 1\nnodes:\n  h: {type: image.field, file: h.nrrd, precision: float16, "
                              "transform: {rotate: [0, 0, 90], translate: [10, 0, 0]}}\n");
    auto f = loadFile(dir / "s.yaml");
    const auto h = f->evaluateAs<Field>("h");
    const glm::dvec3 d = vectorAt(*h, 0, 0, 0);
    CHECK(d.x == doctest::Approx(0).epsilon(1e-6));
    CHECK(d.y == doctest::Approx(1));
    CHECK(h->storage == Field::Storage::Float16);
}

TEST_CASE("nodes/image.field: a scalar volume where a field is expected is an error at the file line")
{
    TempDir dir;
    Geometry g;
    g.size = {3, 3, 3};
    writeVolumeFile(dir / "ct.nrrd", g, ScalarType::I16, [](int, int, int) { return 0; });
    const SceneError e = expectSceneError("mgr: 1\nnodes:\n  h:\n    type: image.field\n    file: " + (dir / "ct.nrrd").string() + "\n");
    CHECK(e.nodeId() == "h");
    CHECK(e.field() == "file");
    CHECK(e.line() == 5);
    CHECK(e.message().find("has 1 component per voxel; a displacement field has 3 (a vector file, not a scalar volume)") != std::string::npos);
}

TEST_CASE("nodes/image.field: uint8 stores the seed's bytes: steps of 1/16 voxel over +-8 voxels, zero exact, more refused")
{
    TempDir dir;
    // 2 mm voxels (the finest axis): steps of 0.125 mm, up to 16 mm.
    Geometry g;
    g.size = {6, 5, 4};
    g.spacing = {2, 3, 2};
    auto smooth = [](int i, int j, int k) { return glm::dvec3(3.7 * std::sin(i * 0.9), -15.2 + j * 0.01, 0.3 * k - 0.05); };
    Volume v = Volume::allocate(g, ScalarType::F32, 3);
    for (int k = 0; k < 4; ++k)
        for (int j = 0; j < 5; ++j)
            for (int i = 0; i < 6; ++i)
                for (int c = 0; c < 3; ++c) v.set(v.index(i, j, k), c, smooth(i, j, k)[c]);
    writeVolume(v, dir / "h.nrrd");
    v.set(0, 0, 16.5);  // past 8 voxels
    writeVolume(v, dir / "far.nrrd");
    writeText(dir / "s.yaml", "mgr: 1\nnodes:\n  h: {type: image.field, file: h.nrrd, precision: uint8}\n"
                              "  far: {type: image.field, file: far.nrrd,\n         precision: uint8}\n");
    auto f = loadFile(dir / "s.yaml");
    const auto h = f->evaluateAs<Field>("h");
    CHECK(h->storage == Field::Storage::Byte);
    CHECK(h->byteStep == doctest::Approx(2.0 / 16));
    double worst = 0;
    for (int k = 0; k < 4; ++k)
        for (int j = 0; j < 5; ++j)
            for (int i = 0; i < 6; ++i) worst = std::max(worst, glm::length(vectorAt(*h, i, j, k) - smooth(i, j, k)) / std::sqrt(3.0));
    CHECK(worst <= 2.0 / 32 + 1e-9);  // half a step: 1/32 voxel
    CHECK(worst > 0.0);                 // and it did round
    CHECK(vectorAt(*h, 0, 0, 0).x == 0.0);  // zero is a byte of its own (128)
    CHECK_THROWS_WITH_AS(f->evaluate("far"), doctest::Contains("s.yaml:5:"), SceneError);
    CHECK_THROWS_WITH_AS(f->evaluate("far"), doctest::Contains("a displacement component reaches 16.5 mm, past the 8-bit range of 8 voxels (16 mm)"),
                         SceneError);
}

TEST_CASE("nodes/image.field: a wave is the known smooth field over another volume's box, and one that folds is refused")
{
    auto f = loadYaml("mgr: 1\nnodes:\n"
                      "  p: {type: image.phantom, kind: ellipsoid, size: [40, 30, 20], spacing: [2, 2, 2]}\n"
                      "  w: {type: image.field, wave: {over: p.intensity, amplitude: 3, wavelength: 50, spacing: 5}}\n");
    const auto field = f->evaluateAs<Field>("w");
    const Geometry& over = f->evaluateAs<Volume>("p.intensity")->geometry;
    CHECK(field->geometry.spacing == glm::dvec3(5.0));
    CHECK(field->geometry.origin == over.origin);
    // It reaches the far corner of the box.
    const glm::dvec3 far = over.indexToWorld(over.size - 1), last = field->geometry.indexToWorld(field->geometry.size - 1);
    CHECK(last.x >= far.x - 1e-9);
    CHECK(last.z >= far.z - 1e-9);
    const double k = 2.0 * std::numbers::pi / 50.0;
    for (const glm::ivec3 at : {glm::ivec3(0, 0, 0), glm::ivec3(3, 5, 2), glm::ivec3(7, 1, 4)}) {
        const glm::dvec3 x = field->geometry.indexToWorld(at), d = vectorAt(*field, at.x, at.y, at.z);
        CHECK(d.x == doctest::Approx(3.0 * std::sin(k * x.y)).epsilon(1e-5));
        CHECK(d.y == doctest::Approx(3.0 * std::sin(k * x.z)).epsilon(1e-5));
        CHECK(d.z == doctest::Approx(3.0 * std::sin(k * x.x)).epsilon(1e-5));
    }
    const SceneError e = expectSceneError("mgr: 1\nnodes:\n  p: {type: image.phantom, kind: ellipsoid}\n"
                                          "  w:\n    type: image.field\n    wave: {over: p.intensity, amplitude: 10, wavelength: 50}\n");
    CHECK(e.nodeId() == "w");
    CHECK(e.line() == 6);
    CHECK(std::string(e.what()).find("folds space over") != std::string::npos);
}
