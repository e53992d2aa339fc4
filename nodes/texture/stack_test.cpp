#include <doctest/doctest.h>

#include "runtime/io/image2d_io.h"
#include "runtime/model/texture.h"
#include "tests/support/harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {
// A w x h RGB photo: `top` in its top row, `rest` below.
void writePhoto(const std::filesystem::path& file, int w, int h, glm::vec3 top, glm::vec3 rest)
{
    Image2D image;
    image.width = w, image.height = h, image.channels = 3, image.scalar = ScalarType::U8;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c) image.data.push_back(static_cast<std::byte>(static_cast<int>((y == 0 ? top : rest)[c] * 255.0f + 0.5f)));
    writeImage2D(image, file);
}
}  // namespace

TEST_CASE("nodes/texture.stack: key k at s = (k + 0.5) / N is photo k exactly, halfway is an even blend")
{
    TempDir dir;
    writePhoto(dir / "a.png", 8, 4, {0, 1, 0}, {1, 0, 0});
    writePhoto(dir / "b.png", 8, 4, {0, 1, 0}, {0, 0, 1});
    writePhoto(dir / "c.png", 8, 4, {0, 1, 0}, {1, 1, 1});
    writeText(dir / "s.yaml", "mgr: 1\nnodes:\n  a: {type: image.2d, file: a.png}\n  b: {type: image.2d, file: b.png}\n  c: {type: image.2d, file: c.png}\n"
                              "  keys: {type: texture.stack, photos: [a, b, c]}\n");
    auto s = loadFile(dir / "s.yaml");
    const auto t = s->evaluateAs<Texture3D>("keys");
    REQUIRE(t->size == glm::ivec3(8, 4, 3));
    CHECK(t->wrap == Wrap::Clamp);
    const glm::vec2 pq(0.5f, 0.8f);  // below the top row
    auto at = [&](double key) { return t->sample(glm::vec3(pq, static_cast<float>((key + 0.5) / 3.0))); };
    CHECK(at(0).r == doctest::Approx(1.0f));
    CHECK(at(0).b == doctest::Approx(0.0f));
    CHECK(at(1).b == doctest::Approx(1.0f));
    CHECK(at(1).r == doctest::Approx(0.0f));
    CHECK(at(0.5).r == doctest::Approx(0.5f));
    CHECK(at(0.5).b == doctest::Approx(0.5f));
    CHECK(at(1.5).g == doctest::Approx(0.5f));
    CHECK(at(1.5).b == doctest::Approx(1.0f));
    // Rows stay top first: q near 0 is the photo's top row (green).
    CHECK(t->sample(glm::vec3(0.5f, 0.1f, 0.5f / 3)).g == doctest::Approx(1.0f));
    // Clamped beyond the last key.
    CHECK(at(2.5).r == doctest::Approx(1.0f));
}

TEST_CASE("nodes/texture.stack: photos of different sizes are an error naming the one")
{
    TempDir dir;
    writePhoto(dir / "a.png", 8, 4, {0, 1, 0}, {1, 0, 0});
    writePhoto(dir / "b.png", 6, 4, {0, 1, 0}, {0, 0, 1});
    writeText(dir / "s.yaml", "mgr: 1\nnodes:\n  a: {type: image.2d, file: a.png}\n  b: {type: image.2d, file: b.png}\n"
                              "  keys:\n    type: texture.stack\n    photos:\n      - a\n      - b\n");
    const SceneError e = expectSceneErrorInFile(dir / "s.yaml");
    CHECK(e.nodeId() == "keys");
    CHECK(e.line() == 9);
    CHECK(e.message().find("'b'") != std::string::npos);
    CHECK(e.message().find("6 x 4") != std::string::npos);
}
