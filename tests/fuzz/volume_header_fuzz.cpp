// Volume headers MGR checks before a library reads them: the input is one file, given as
// NRRD, NIfTI (.nii) and MetaImage (.mha); a part "\n--- raw\n" is also read as a raw
// volume whose layout the first line of the part gives ("64 64 1 2 i16 big 0").
#include <sstream>

#include "runtime/io/volume_io.h"
#include "tests/fuzz/fuzz_support.h"

using namespace mgr;

namespace {
RawLayout layoutFrom(const std::string& line)
{
    std::istringstream in(line);
    RawLayout l;
    std::string scalar, order;
    long long header = 0;
    in >> l.size.x >> l.size.y >> l.size.z >> l.components >> scalar >> order >> header;
    l.scalar = scalar == "u8" ? ScalarType::U8 : scalar == "i16" ? ScalarType::I16 : scalar == "f32" ? ScalarType::F32 : ScalarType::U16;
    l.byteOrder = order == "big" ? ByteOrder::Big : ByteOrder::Little;
    l.headerFromEnd = header < 0;
    l.headerBytes = header < 0 ? 0 : static_cast<std::uint64_t>(header);
    return l;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    fuzz::limitMemory();
    for (const auto& part : fuzz::parts({reinterpret_cast<const char*>(data), size})) {
        const std::string& name = part.first;
        const std::string& text = part.second;
        if (name == "raw") {
            const size_t eol = text.find('\n');
            const auto file = fuzz::writeScratch("volume.raw", eol == std::string::npos ? "" : text.substr(eol + 1));
            fuzz::expectClean([&] { readRawVolume(file, layoutFrom(text.substr(0, eol))); });
            continue;
        }
        for (const char* ext : {".nrrd", ".nii", ".mha"}) {
            const auto file = fuzz::writeScratch(std::string("volume") + ext, text);
            fuzz::expectClean([&] { readVolume(file); });
        }
    }
    return 0;
}
