#include "tests/support/dicom_series.h"

#include "runtime/io/itk_image.h"

#include <itkGDCMImageIO.h>
#include <itkImage.h>
#include <itkImageSeriesWriter.h>
#include <itkMetaDataObject.h>

#include <cstring>
#include <sstream>

namespace mgr::test {

namespace fs = std::filesystem;

namespace {
std::string joined(const glm::dvec3& v)
{
    std::ostringstream s;
    s.precision(10);
    s << v.x << "\\" << v.y << "\\" << v.z;
    return s.str();
}
}  // namespace

void writeDicomSeries(const Volume& volume, const fs::path& dir, const DicomSeriesOptions& options)
{
    using Image3 = itk::Image<std::int16_t, 3>;
    using Image2 = itk::Image<std::int16_t, 2>;
    auto image = makeItkImage<Image3>(volume.geometry);
    std::memcpy(image->GetBufferPointer(), volume.data.data(), volume.data.size());

    fs::create_directories(dir);
    const auto& g = volume.geometry;
    std::vector<std::string> files;
    itk::ImageSeriesWriter<Image3, Image2>::DictionaryArrayType dictionaries;
    std::vector<itk::MetaDataDictionary> storage(static_cast<std::size_t>(g.size.z));
    for (int k = 0; k < g.size.z; ++k) {
        auto& d = storage[static_cast<std::size_t>(k)];
        itk::EncapsulateMetaData<std::string>(d, "0008|0060", "CT");
        itk::EncapsulateMetaData<std::string>(d, "0020|000d", "1.2.826.0.1.3680043.2.1125.1");
        itk::EncapsulateMetaData<std::string>(d, "0020|000e", options.uid);
        itk::EncapsulateMetaData<std::string>(d, "0008|103e", options.description);
        itk::EncapsulateMetaData<std::string>(d, "0020|0011", std::to_string(options.number));
        itk::EncapsulateMetaData<std::string>(d, "0008|0018", options.uid + "." + std::to_string(k + 1));
        itk::EncapsulateMetaData<std::string>(d, "0020|0013", std::to_string(k + 1));
        itk::EncapsulateMetaData<std::string>(d, "0020|0032", joined(g.indexToWorld({0, 0, k})));
        itk::EncapsulateMetaData<std::string>(
            d, "0020|0037", joined(g.direction[0]) + "\\" + joined(g.direction[1]));
        itk::EncapsulateMetaData<std::string>(d, "0028|0030", std::to_string(g.spacing.y) + "\\" + std::to_string(g.spacing.x));
        itk::EncapsulateMetaData<std::string>(d, "0018|0050", std::to_string(g.spacing.z));
        itk::EncapsulateMetaData<std::string>(d, "0028|1052", "0");
        itk::EncapsulateMetaData<std::string>(d, "0028|1053", "1");
        dictionaries.push_back(&d);
        // Reverse name order: the reader must sort by position, not by file name.
        files.push_back((dir / (options.prefix + std::to_string(1000 - k) + ".dcm")).string());
    }
    auto io = itk::GDCMImageIO::New();
    io->KeepOriginalUIDOn();
    auto writer = itk::ImageSeriesWriter<Image3, Image2>::New();
    writer->SetInput(image);
    writer->SetImageIO(io);
    writer->SetFileNames(files);
    writer->SetMetaDataDictionaryArray(&dictionaries);
    writer->Update();
    if (options.skipSlice >= 0) fs::remove(files[static_cast<std::size_t>(options.skipSlice)]);
}

}  // namespace mgr::test
