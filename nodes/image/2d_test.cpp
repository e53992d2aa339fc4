#include <doctest/doctest.h>

#include "runtime/io/image2d_io.h"
#include "tests/support/harness.h"

using namespace mgr;
using namespace mgr::test;

TEST_CASE("nodes/image.2d: a PNG keeps its size, channels and 8 bits, top row first")
{
    TempDir dir;
    const int w = 5, h = 3;
    std::vector<unsigned char> pixels(static_cast<size_t>(w * h * 3));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            unsigned char* p = &pixels[static_cast<size_t>((y * w + x) * 3)];
            p[0] = static_cast<unsigned char>(x * 50);
            p[1] = static_cast<unsigned char>(y * 100);
            p[2] = 7;
        }
    writePixels(dir / "photo.png", w, h, 3, ScalarType::U8, ScalarType::U8, pixels.data());
    writeText(dir / "s.yaml", "mgr: 1\nnodes:\n  photo: {type: image.2d, file: photo.png}\n");
    auto photo = loadFile(dir / "s.yaml")->evaluateAs<Image2D>("photo");
    CHECK(photo->width == 5);
    CHECK(photo->height == 3);
    CHECK(photo->channels == 3);
    CHECK(photo->scalar == ScalarType::U8);
    CHECK(photo->at(4, 0, 0) == 200);
    CHECK(photo->at(0, 2, 1) == 200);
}

TEST_CASE("nodes/image.2d: a file that is no image is reported at its line")
{
    TempDir dir;
    writeText(dir / "notes.png", "not a png");
    const SceneError e = expectSceneError("mgr: 1\nnodes:\n  photo:\n    type: image.2d\n    file: " +
                                          (dir / "notes.png").string() + "\n");
    CHECK(e.line() == 5);
    CHECK(e.nodeId() == "photo");
}
