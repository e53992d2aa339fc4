#include <doctest/doctest.h>

#include <itkBinaryBallStructuringElement.h>
#include <itkBinaryMorphologicalClosingImageFilter.h>
#include <itkBinaryMorphologicalOpeningImageFilter.h>

#include <cmath>

#include "runtime/io/itk_image.h"
#include "tests/support/harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {
// Two balls of 400 HU (radius 4 and 2 voxels) in -1000 HU air, with one bright speck.
struct Balls {
    TempDir dir;
    Balls()
    {
        Geometry g;
        g.size = {32, 16, 16};
        writeVolumeFile(dir / "ct.nrrd", g, ScalarType::I16, [](int i, int j, int k) {
            const double big = std::hypot(i - 8, j - 8, k - 8), small = std::hypot(i - 24, j - 8, k - 8);
            if (i == 30 && j == 1 && k == 1) return 400.0;  // speck
            return big <= 4 || small <= 2 ? 400.0 : -1000.0;
        });
    }
    std::shared_ptr<const Labels> segment(const std::string& params)
    {
        writeText(dir / "s.yaml", "mgr: 1\nnodes:\n  ct: {type: image.volume, file: ct.nrrd}\n"
                                  "  seg: {type: image.segment, source: ct, threshold: [0, 1000]" + params + "}\n");
        return loadFile(dir / "s.yaml")->evaluateAs<Labels>("seg");
    }
};

std::size_t inside(const Labels& l)
{
    std::size_t n = 0;
    for (std::size_t i = 0; i < l.voxelCount(); ++i) n += l.at(i) != 0;
    return n;
}
}  // namespace

TEST_CASE("nodes/image.segment: threshold keeps every component")
{
    Balls b;
    auto all = b.segment("");
    CHECK(inside(*all) == 257 + 33 + 1);  // voxel balls of radius 4 and 2, and the speck
    CHECK(all->table.entries.at(0).name == "seg");
}

TEST_CASE("nodes/image.segment: the largest component, and the one at a seed")
{
    Balls b;
    CHECK(inside(*b.segment(", component: largest")) == 257);
    auto small = b.segment(", component: {seed: [24, 8, 8]}, label: 7, name: small ball, color: [1, 0, 0]");
    CHECK(inside(*small) == 33);
    CHECK(small->sampleNearest({24, 8, 8}) == 7);
    CHECK(small->table.find(7)->name == "small ball");
    CHECK(small->table.find(7)->color == glm::vec4(1, 0, 0, 1));
}

TEST_CASE("nodes/image.segment: opening removes the speck and the small ball's rim")
{
    Balls b;
    auto opened = b.segment(", open: 1");
    CHECK(opened->sampleNearest({30, 1, 1}) == 0);
    CHECK(opened->sampleNearest({8, 8, 8}) == 1);
    CHECK(inside(*opened) < 257 + 33);
}

TEST_CASE("nodes/image.segment: closing fills a hole")
{
    TempDir dir;
    Geometry g;
    g.size = {16, 16, 16};
    writeVolumeFile(dir / "ct.nrrd", g, ScalarType::I16, [](int i, int j, int k) {
        const double r = std::hypot(i - 8, j - 8, k - 8);
        return r <= 5 && !(i == 8 && j == 8 && k == 8) ? 400.0 : -1000.0;  // a one-voxel hole at the centre
    });
    writeText(dir / "s.yaml", "mgr: 1\nnodes:\n  ct: {type: image.volume, file: ct.nrrd}\n"
                              "  seg: {type: image.segment, source: ct, threshold: [0, 1000], close: 1}\n");
    CHECK(loadFile(dir / "s.yaml")->evaluateAs<Labels>("seg")->sampleNearest({8, 8, 8}) == 1);
}

namespace {
using Mask = itk::Image<std::uint8_t, 3>;
using Ball = itk::BinaryBallStructuringElement<std::uint8_t, 3>;

// ITK's ball filter on the same mask, as the reference: radius max(1, round(r / spacing)) voxels.
template <class Filter> Mask::Pointer itkMorphology(const Labels& mask, double radiusMm)
{
    auto image = makeItkImage<Mask>(mask.geometry);
    for (std::size_t i = 0; i < mask.voxelCount(); ++i) image->GetBufferPointer()[i] = mask.at(i) != 0;
    Ball ball;
    Ball::SizeType radius;
    for (unsigned a = 0; a < 3; ++a)
        radius[a] = static_cast<itk::SizeValueType>(std::max(1.0, std::round(radiusMm / mask.geometry.spacing[static_cast<int>(a)])));
    ball.SetRadius(radius);
    ball.CreateStructuringElement();
    auto filter = Filter::New();
    filter->SetInput(image);
    filter->SetKernel(ball);
    filter->SetForegroundValue(1);
    filter->Update();
    return filter->GetOutput();
}

std::size_t differences(const Labels& a, const Mask& b)
{
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.voxelCount(); ++i) n += (a.at(i) != 0) != (b.GetBufferPointer()[i] != 0);
    return n;
}
}  // namespace

TEST_CASE("nodes/image.segment: opening and closing give ITK's ball filters' result, voxel for voxel, on an anisotropic grid")
{
    TempDir dir;
    Geometry g;
    g.size = {48, 40, 26};
    g.spacing = {0.7, 1.0, 1.6};
    // A lumpy blob with thin bridges, pits inside and specks round it, 4 mm from the border at
    // least (ITK pads the grid for closing; MGR counts outside the grid as foreground).
    writeVolumeFile(dir / "ct.nrrd", g, ScalarType::I16, [](int i, int j, int k) {
        const double x = i * 0.7, y = j * 1.0, z = k * 1.6;
        const double lumps = std::sin(x * 0.9) * std::cos(y * 0.7) + std::sin(z * 1.3 + x * 0.4);
        const double r = std::hypot(x - 16.4, y - 19.5, z - 20);
        if ((i * 7 + j * 13 + k * 5) % 23 == 0 && r < 12) return r < 9 ? -1000.0 : 400.0;
        if (r > 9.5 || r > 7 + 2 * lumps) return -1000.0;
        return 400.0;
    });
    const std::shared_ptr<const Labels> raw = [&] {
        writeText(dir / "s.yaml", "mgr: 1\nnodes:\n  ct: {type: image.volume, file: ct.nrrd}\n"
                                  "  seg: {type: image.segment, source: ct, threshold: [0, 1000]}\n");
        return loadFile(dir / "s.yaml")->evaluateAs<Labels>("seg");
    }();
    for (const double radius : {0.5, 1.0, 2.0, 3.3}) {
        CAPTURE(radius);
        const std::string r = std::to_string(radius);
        for (const std::string op : {"open", "close"}) {
            CAPTURE(op);
            writeText(dir / "s.yaml", "mgr: 1\nnodes:\n  ct: {type: image.volume, file: ct.nrrd}\n"
                                      "  seg: {type: image.segment, source: ct, threshold: [0, 1000], " + op + ": " + r + "}\n");
            const auto ours = loadFile(dir / "s.yaml")->evaluateAs<Labels>("seg");
            const Mask::Pointer reference =
                op == "open" ? itkMorphology<itk::BinaryMorphologicalOpeningImageFilter<Mask, Mask, Ball>>(*raw, radius)
                             : itkMorphology<itk::BinaryMorphologicalClosingImageFilter<Mask, Mask, Ball>>(*raw, radius);
            CHECK(differences(*ours, *reference) == 0);
            std::size_t changed = 0;
            for (std::size_t i = 0; i < raw->voxelCount(); ++i) changed += ours->at(i) != raw->at(i);
            CHECK(changed > 0);
        }
    }
}

TEST_CASE("nodes/image.segment: morphology of an empty and of a full mask leaves it as it is")
{
    Balls b;
    for (const std::string range : {"[2000, 3000]", "[-2000, 3000]"}) {
        writeText(b.dir / "s.yaml", "mgr: 1\nnodes:\n  ct: {type: image.volume, file: ct.nrrd}\n"
                                    "  seg: {type: image.segment, source: ct, threshold: " + range + ", open: 2, close: 2}\n");
        const auto out = loadFile(b.dir / "s.yaml")->evaluateAs<Labels>("seg");
        CHECK(inside(*out) == (range[1] == '2' ? 0u : out->voxelCount()));
    }
}

TEST_CASE("nodes/image.segment: a seed outside the thresholded region is an error at its line")
{
    Balls b;
    try {
        b.segment(", component: {seed: [16, 8, 8]}");
        FAIL("no error");
    } catch (const SceneError& e) {
        CHECK(e.nodeId() == "seg");
        CHECK(e.field() == "component.seed");
        CHECK(e.message().find("not inside the thresholded region") != std::string::npos);
    }
}

TEST_CASE("nodes/image.segment: within a half-space or a box (one hemisphere of a bilateral label)")
{
    Balls b;
    const std::size_t all = inside(*b.segment(""));
    const std::size_t bigBall = inside(*b.segment(", component: largest"));
    // x >= 16: the small ball and the speck only.
    const auto right = b.segment(", within: {half_space: {point: [16, 0, 0], normal: [1, 0, 0]}}");
    CHECK(inside(*right) == all - bigBall);
    CHECK(right->at(right->index(8, 8, 8)) == 0);
    CHECK(right->at(right->index(24, 8, 8)) != 0);
    // The box round the big ball.
    CHECK(inside(*b.segment(", within: {box: {min: [0, 0, 0], max: [15, 15, 15]}}")) == bigBall);
    // Both: nothing is in the box and beyond x = 16.
    CHECK(inside(*b.segment(", within: {box: {min: [0, 0, 0], max: [15, 15, 15]}, half_space: {point: [16, 0, 0], normal: [1, 0, 0]}}")) == 0);
    writeText(b.dir / "bad.yaml", "mgr: 1\nnodes:\n  ct: {type: image.volume, file: ct.nrrd}\n"
                                  "  seg: {type: image.segment, source: ct, threshold: [0, 1000],\n"
                                  "        within: {half_space: {normal: [0, 0, 0]}}}\n");
    const SceneError e = expectSceneErrorInFile(b.dir / "bad.yaml");
    CHECK(e.nodeId() == "seg");
    CHECK(e.message().find("normal that is not zero") != std::string::npos);
}
