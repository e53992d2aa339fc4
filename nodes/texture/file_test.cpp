#include <doctest/doctest.h>

#include "runtime/io/image2d_io.h"
#include "runtime/model/texture.h"
#include "tests/support/harness.h"

using namespace mgr;
using namespace mgr::test;

TEST_CASE("nodes/texture.file: a PNG is a texture one texel deep, its top row at the top of q")
{
    TempDir dir;
    const int w = 4, h = 2;
    std::vector<unsigned char> pixels(static_cast<size_t>(w * h * 3));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            unsigned char* p = &pixels[static_cast<size_t>((y * w + x) * 3)];
            p[0] = static_cast<unsigned char>(x * 85);
            p[1] = static_cast<unsigned char>(y * 255);
            p[2] = 51;
        }
    writePixels(dir / "strokes.png", w, h, 3, ScalarType::U8, ScalarType::U8, pixels.data());
    writeText(dir / "s.yaml", "mgr: 1\nnodes:\n  t: {type: texture.file, file: strokes.png, wrap: mirror}\n");
    const auto t = loadFile(dir / "s.yaml")->evaluateAs<Texture3D>("t");
    CHECK(t->size == glm::ivec3(4, 2, 1));
    CHECK(t->wrap == Wrap::Mirror);
    CHECK(t->at(3, 0, 0).r == doctest::Approx(1.0f));  // x = 3: 255
    CHECK(t->at(0, 1, 0).g == doctest::Approx(0.0f));  // the image's top row (y = 0) is q's last
    CHECK(t->at(0, 0, 0).g == doctest::Approx(1.0f));
    CHECK(t->at(2, 1, 0).b == doctest::Approx(0.2f));
    CHECK(t->at(2, 1, 0).a == doctest::Approx(1.0f));
    // The same at every s: a 2D texture on (p, q).
    for (int c = 0; c < 4; ++c) CHECK(t->sample({0.6f, 0.3f, 0.1f})[c] == doctest::Approx(t->sample({0.6f, 0.3f, 0.9f})[c]));
}

TEST_CASE("nodes/texture.file: a 16-bit NRRD is a 3D texture, grey, its values divided by 65535")
{
    TempDir dir;
    Geometry g;
    g.size = {4, 3, 2};
    writeVolumeFile(dir / "solid.nrrd", g, ScalarType::U16, [](int i, int j, int k) { return 1000.0 * (i + 4 * j + 12 * k); });
    writeText(dir / "s.yaml", "mgr: 1\nnodes:\n  t: {type: texture.file, file: solid.nrrd}\n");
    const auto t = loadFile(dir / "s.yaml")->evaluateAs<Texture3D>("t");
    CHECK(t->size == glm::ivec3(4, 3, 2));
    CHECK(t->wrap == Wrap::Repeat);
    CHECK(t->at(1, 2, 1).r == doctest::Approx(1000.0 * 21 / 65535.0).epsilon(1e-4));
    CHECK(t->at(1, 2, 1).g == t->at(1, 2, 1).r);
    CHECK(t->at(1, 2, 1).a == 1.0f);
}

TEST_CASE("nodes/texture.file: a file that is not an image, or is missing, is an error naming it at its line")
{
    TempDir dir;
    writeText(dir / "fake.png", "this is not a PNG\n");
    writeText(dir / "fake.nrrd", "NRRD0004\ntype: what\n\n");
    for (const char* name : {"fake.png", "fake.nrrd", "missing.tif"}) {
        CAPTURE(name);
        writeText(dir / "s.yaml", std::string("mgr: 1\nnodes:\n  t:\n    type: texture.file\n    file: ") + name + "\n");
        const SceneError e = expectSceneErrorInFile(dir / "s.yaml");
        CHECK(e.nodeId() == "t");
        CHECK(e.line() == 5);
        CHECK(e.message().find(name) != std::string::npos);
    }
}
