// Label tables (AAL, Slicer, ITK-SNAP text) and FreeSurfer-style .lut colour tables: the
// same bytes through both readers.
#include "runtime/io/label_table.h"
#include "tests/fuzz/fuzz_support.h"

using namespace mgr;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    fuzz::expectClean([&] { readLabelTable(fuzz::writeScratch("labels.txt", text)); });
    fuzz::expectClean([&] {
        LabelTable table = readLabelTable(fuzz::writeScratch("labels.txt", "1 one\n2 two\n"));
        applyLut(table, readColorLut(fuzz::writeScratch("colors.lut", text)));
    });
    return 0;
}
