#include "runtime/io/volume_io.h"

#include "runtime/io/dicom_series.h"
#include "runtime/io/nifti_header.h"

#include <itkGDCMImageIO.h>
#include <itkGDCMImageIOFactory.h>
#include <itkImage.h>
#include <itkImageIOFactory.h>
#include <itkImageSeriesReader.h>
#include <itkMetaDataObject.h>
#include <itkMetaImageIO.h>
#include <itkMetaImageIOFactory.h>
#include <itkNiftiImageIO.h>
#include <itkNiftiImageIOFactory.h>
#include <itkNrrdImageIO.h>
#include <itkNrrdImageIOFactory.h>

#include <gdcmTrace.h>
#include <zlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <thread>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>

#include "runtime/io/itk_image.h"
#include "runtime/base/limits.h"
#include "runtime/base/paths.h"
#include "runtime/engine/scene_error.h"
#include "runtime/base/text.h"

namespace mgr {

namespace fs = std::filesystem;

namespace {

// GDCM reports problems such as a short pixel data element only as warnings on a stream:
// collect them, to turn the ones that mean "truncated" into errors.
std::ostringstream& gdcmWarnings()
{
    static std::ostringstream warnings;
    return warnings;
}

// Explicit registration: only the formats MGR documents, in a fixed order.
void registerFactories()
{
    static std::once_flag once;
    std::call_once(once, [] {
        gdcm::Trace::SetWarningStream(gdcmWarnings());
        gdcm::Trace::SetErrorStream(gdcmWarnings());
        gdcm::Trace::DebugOff();
        itk::NrrdImageIOFactory::RegisterOneFactory();
        itk::NiftiImageIOFactory::RegisterOneFactory();
        itk::MetaImageIOFactory::RegisterOneFactory();
        itk::GDCMImageIOFactory::RegisterOneFactory();
    });
}


// An ITK exception's description without its class names, object addresses and library
// prefixes ("ITK ERROR: NrrdImageIO(0x55..): Write: ...", "[nrrd] nrrdSave: ..."): the last
// line, which says what went wrong.
std::string itkWords(const std::string& description)
{
    std::string text = description;
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    const size_t lastLine = text.rfind('\n');
    if (lastLine != std::string::npos) text = text.substr(lastLine + 1);
    for (const std::string prefix : {"ITK ERROR: ", "[nrrd] "}) {
        if (text.rfind(prefix, 0) == 0) text = text.substr(prefix.size());
    }
    // "Class(0x1234): rest" and "function: rest" lose their heads.
    const size_t paren = text.find("(0x");
    if (paren != std::string::npos) {
        const size_t colon = text.find("): ", paren);
        if (colon != std::string::npos) text = text.substr(colon + 3);
    }
    const size_t word = text.find(": ");
    if (word != std::string::npos && text.find(' ') > word) text = text.substr(word + 2);
    return text;
}

// The format a file claims by its name, for a message when no reader accepts it.
std::string claimedFormat(const fs::path& path)
{
    const std::string name = path.filename().string();
    auto endsWith = [&](const char* suffix) {
        const std::string s(suffix);
        return name.size() >= s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0;
    };
    if (endsWith(".nii") || endsWith(".nii.gz") || endsWith(".hdr") || endsWith(".img")) return "NIfTI";
    if (endsWith(".nrrd") || endsWith(".nhdr")) return "NRRD";
    if (endsWith(".mha") || endsWith(".mhd")) return "MetaImage";
    if (endsWith(".dcm")) return "DICOM";
    return "";
}

std::optional<ScalarType> fromItk(itk::IOComponentEnum c)
{
    using C = itk::IOComponentEnum;
    switch (c) {
    case C::UCHAR: return ScalarType::U8;
    case C::CHAR: return ScalarType::I8;
    case C::USHORT: return ScalarType::U16;
    case C::SHORT: return ScalarType::I16;
    case C::UINT: return ScalarType::U32;
    case C::INT: return ScalarType::I32;
    case C::FLOAT: return ScalarType::F32;
    case C::DOUBLE: return ScalarType::F64;
    default: return std::nullopt;
    }
}

itk::IOComponentEnum toItk(ScalarType s)
{
    using C = itk::IOComponentEnum;
    switch (s) {
    case ScalarType::U8: return C::UCHAR;
    case ScalarType::I8: return C::CHAR;
    case ScalarType::U16: return C::USHORT;
    case ScalarType::I16: return C::SHORT;
    case ScalarType::U32: return C::UINT;
    case ScalarType::I32: return C::INT;
    case ScalarType::F32: return C::FLOAT;
    case ScalarType::F64: return C::DOUBLE;
    }
    return C::FLOAT;
}

bool isGzip(const fs::path& path)
{
    std::ifstream in(path, std::ios::binary);
    unsigned char magic[2] = {0, 0};
    in.read(reinterpret_cast<char*>(magic), 2);
    return in && magic[0] == 0x1f && magic[1] == 0x8b;
}

std::string metaString(const itk::MetaDataDictionary& dict, const std::string& key)
{
    std::string value;
    if (itk::ExposeMetaData<std::string>(dict, key, value)) {
        value.erase(value.find_last_not_of(" \t\r\n\\") + 1);
        value.erase(0, value.find_first_not_of(" \t"));
    }
    return value;
}

// A DICOM window may hold several values "40\400": take the first.
std::optional<double> firstNumber(const std::string& text)
{
    if (text.empty()) return std::nullopt;
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end == text.c_str()) return std::nullopt;
    return v;
}

// RT dose: stored integers times DoseGridScaling (3004,000E), in DoseUnits (3004,0002): GY, or
// RELATIVE to a reference the file does not carry (often the prescription).
void readDoseMetadata(const itk::MetaDataDictionary& dict, VolumeInfo& info)
{
    info.doseScaling = firstNumber(metaString(dict, "3004|000e"));
    const std::string units = metaString(dict, "3004|0002");
    if (units == "GY") info.units = "Gy";
    else if (units == "RELATIVE") info.units = "relative";
    else if (units.empty()) throw IoError("an RT dose without DoseUnits (3004,0002): GY or RELATIVE?");
    else throw IoError("an RT dose in units '" + units + "' (DoseUnits, 3004,0002): MGR reads GY and RELATIVE");
}

void readMetadata(const itk::MetaDataDictionary& dict, VolumeInfo& info)
{
    auto center = firstNumber(metaString(dict, "window_center"));
    auto width = firstNumber(metaString(dict, "window_width"));
    if (!center || !width) {
        center = firstNumber(metaString(dict, "0028|1050"));
        width = firstNumber(metaString(dict, "0028|1051"));
    }
    if (center && width && *width > 0) info.window = Window{*center, *width};
    info.units = metaString(dict, "units");
    if (metaString(dict, "0008|0060") == "RTDOSE") readDoseMetadata(dict, info);
    if (info.units.empty() && metaString(dict, "0008|0060") == "CT") info.units = "HU";
    std::map<std::string, std::string> segmentKeys;
    for (const auto& key : dict.GetKeys())
        if (key.rfind("Segment", 0) == 0) segmentKeys[key] = metaString(dict, key);
    info.segments = parseSegments(segmentKeys, "segmentation");
}

VolumeInfo infoFromIo(itk::ImageIOBase& io, const fs::path& path)
{
    const unsigned dims = io.GetNumberOfDimensions();
    if (dims < 2 || dims > 4 || (dims == 4 && io.GetDimensions(3) != 1))
        throw IoError(quoted(path) + ": " + std::to_string(dims) + "-D images are not supported (2-D and 3-D only)");
    VolumeInfo info;
    const auto scalar = fromItk(io.GetComponentType());
    if (!scalar)
        throw IoError(quoted(path) + ": unsupported voxel type " +
                      itk::ImageIOBase::GetComponentTypeAsString(io.GetComponentType()));
    info.scalar = *scalar;
    info.components = static_cast<int>(io.GetNumberOfComponents());
    for (unsigned axis = 0; axis < 3; ++axis) {
        const bool present = axis < dims;
        if (present && io.GetDimensions(axis) > static_cast<itk::SizeValueType>(std::numeric_limits<int>::max()))
            throw IoError(quoted(path) + ": " + std::to_string(io.GetDimensions(axis)) + " voxels along axis " +
                          std::to_string(axis) + ": too many");
        info.geometry.size[axis] = present ? static_cast<int>(io.GetDimensions(axis)) : 1;
        info.geometry.spacing[axis] = present ? io.GetSpacing(axis) : 1.0;
        info.geometry.origin[axis] = present ? io.GetOrigin(axis) : 0.0;
        if (!present) continue;
        const auto d = io.GetDirection(axis);
        for (unsigned row = 0; row < 3; ++row) info.geometry.direction[axis][row] = row < d.size() ? d[row] + 0.0 : 0.0;
    }
    try {
        readMetadata(io.GetMetaDataDictionary(), info);
    } catch (const IoError& e) {
        throw IoError(quoted(path) + ": " + e.what());
    }
    // A segmentation's layers are its components; anything else has 1-4 (grey, RGB(A), vectors).
    const int most = info.segments.empty() ? 4 : 64;
    if (info.components < 1 || info.components > most)
        throw IoError(quoted(path) + ": " + std::to_string(info.components) + " components per voxel (at most " +
                      std::to_string(most) + (info.segments.empty() ? "" : " layers in a segmentation") + ")");
    return info;
}

// Where the voxels of a single-file, uncompressed format start and which file holds them, so a
// short file can be reported with expected and actual sizes instead of a library's message.
struct DataLocation {
    fs::path file;
    std::uint64_t offset = 0;
    bool known = false;
};

std::string headerText(const fs::path& path, std::size_t limit = 1 << 16)
{
    std::ifstream in(path, std::ios::binary);
    std::string text(limit, '\0');
    in.read(text.data(), static_cast<std::streamsize>(limit));
    text.resize(static_cast<std::size_t>(in.gcount()));
    return text;
}

std::string headerField(const std::string& header, const std::string& key, const char* separator)
{
    std::istringstream lines(header);
    std::string line;
    while (std::getline(lines, line)) {
        if (line.rfind(key, 0) != 0) continue;
        const size_t at = line.find(separator);
        if (at == std::string::npos) continue;
        std::string value = line.substr(at + std::strlen(separator));
        value.erase(0, value.find_first_not_of(" \t"));
        value.erase(value.find_last_not_of(" \t\r") + 1);
        return value;
    }
    return {};
}

// A NRRD header's fields ("key: value", up to the first empty line) as teem reads them: keys
// in any case, "datafile" for "data file"; comments and key/value pairs (":=") skipped.
struct NrrdFieldLine {
    int line = 0;
    std::string key, value;
};

std::vector<NrrdFieldLine> nrrdFields(const std::string& header)
{
    std::vector<NrrdFieldLine> fields;
    std::istringstream lines(header);
    std::string line;
    for (int n = 1; std::getline(lines, line); ++n) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (n > 1 && line.empty()) break;  // the voxels follow
        const size_t at = line.find(": ");
        if (n == 1 || line[0] == '#' || at == std::string::npos) continue;
        std::string key = lowerCase(line.substr(0, at));
        if (key == "datafile") key = "data file";
        fields.push_back({n, key, std::string(trim(std::string_view(line).substr(at + 2)))});
    }
    return fields;
}

const NrrdFieldLine* findNrrdField(const std::vector<NrrdFieldLine>& fields, const std::string& key)
{
    for (const auto& field : fields)
        if (field.key == key) return &field;
    return nullptr;
}

std::string nrrdField(const std::vector<NrrdFieldLine>& fields, const std::string& key)
{
    const NrrdFieldLine* field = findNrrdField(fields, key);
    return field ? field->value : std::string();
}

// teem reads each of a NRRD's sizes with sscanf, so "1000?00" is 1000 and "1nan00000" is 1:
// such a header reaches the voxels with sizes nobody wrote (found by fuzzing). MGR reads
// whole numbers only, one per dimension, before ITK does.
void checkNrrdHeader(const fs::path& path)
{
    const auto fields = nrrdFields(headerText(path));
    const NrrdFieldLine* dimension = findNrrdField(fields, "dimension");
    const NrrdFieldLine* sizes = findNrrdField(fields, "sizes");
    if (!dimension || !sizes) return;  // teem names what is missing
    const auto at = [&](const NrrdFieldLine& field) { return quoted(path) + ":" + std::to_string(field.line) + ": "; };
    const int axes = isInteger(dimension->value) && dimension->value.size() <= 2 ? std::stoi(dimension->value) : 0;
    if (axes < 1 || axes > 16)
        throw IoError(at(*dimension) + "dimension '" + dimension->value + "' is not a whole number from 1 to 16");
    std::vector<std::string> words;
    std::istringstream in(sizes->value);
    for (std::string word; in >> word;) words.push_back(word);
    for (const auto& word : words)
        if (!isInteger(word) || word[0] == '-' || word[0] == '+')
            throw IoError(at(*sizes) + "sizes '" + sizes->value + "': '" + word + "' is not a whole number");
    if (words.size() != static_cast<size_t>(axes))
        throw IoError(at(*sizes) + "sizes '" + sizes->value + "' gives " + std::to_string(words.size()) + " sizes for dimension " +
                      dimension->value);
}

// Whether a MetaImage header says its data are compressed, as MetaIO reads the flag: true when
// its value starts with T, t or 1 (the key exactly: not CompressedDataSize).
bool metaCompressed(const std::string& header)
{
    const std::string flag = headerField(header, "CompressedData ", "=") + headerField(header, "CompressedData=", "=");
    return !flag.empty() && (flag[0] == 'T' || flag[0] == 't' || flag[0] == '1');
}

// NIfTI's vox_offset is a float: as a byte offset, no further than any file reaches (a cast
// of a larger float is undefined).
std::uint64_t voxelOffset(float voxOffset) { return static_cast<std::uint64_t>(std::min(voxOffset, 1e15f)); }

DataLocation locateData(const fs::path& path, const std::string& format)
{
    if (isGzip(path)) return {};
    const std::string header = headerText(path);
    if (format == "NIfTI") {
        if (header.size() < 112) return {path, 352, true};
        float voxOffset = 0;
        std::memcpy(&voxOffset, header.data() + 108, sizeof voxOffset);
        if (voxOffset >= 348) return {path, voxelOffset(voxOffset), true};
        // A .hdr/.img pair, a byte-swapped header, NaN: the offset is not known. But a .nii
        // whose header is Analyze's (no magic) has its voxels in itself, from an offset of at
        // least 0, unless a .img beside it holds them: ITK read a cut one without a word.
        std::error_code ec;
        const bool single = path.extension() == ".nii" && !fs::exists(fs::path(path).replace_extension(".img"), ec);
        return single ? DataLocation{path, 0, true} : DataLocation{};
    }
    if (format == "NRRD") {
        const auto fields = nrrdFields(header);
        if (lowerCase(nrrdField(fields, "encoding")) != "raw") return {};
        if (const std::string data = nrrdField(fields, "data file"); !data.empty())
            return {path.parent_path() / data, 0, true};
        const size_t end = header.find("\n\n");
        if (end == std::string::npos) return {};
        return {path, end + 2, true};
    }
    if (format == "MetaImage") {
        if (metaCompressed(header)) return {};
        const std::string data = headerField(header, "ElementDataFile", "=");
        if (data.empty()) return {};
        if (data != "LOCAL") return {path.parent_path() / data, 0, true};
        const size_t at = header.find("ElementDataFile");
        const size_t end = header.find('\n', at);
        if (end == std::string::npos) return {};
        return {path, end + 1, true};
    }
    return {};
}

std::string formatName(const itk::ImageIOBase& io)
{
    const std::string name = io.GetNameOfClass();
    if (name == "NrrdImageIO") return "NRRD";
    if (name == "NiftiImageIO") return "NIfTI";
    if (name == "MetaImageIO") return "MetaImage";
    if (name == "GDCMImageIO") return "DICOM";
    return name;
}

// ITK's NIfTI reader (znzlib) fills a short .nii.gz with zeros without a word: decompress and
// count. The gzip trailer's size field would be cheaper but is garbage in a cut file anyway.
void checkGzipNifti(const fs::path& path, const VolumeInfo& info)
{
    gzFile in = gzopen(path.c_str(), "rb");
    if (!in) throw IoError(quoted(path) + ": cannot open");
    char header[352];
    std::uint64_t total = static_cast<std::uint64_t>(std::max(0, gzread(in, header, sizeof header)));
    float voxOffset = 352;
    if (total >= 112) std::memcpy(&voxOffset, header + 108, sizeof voxOffset);
    std::vector<char> buffer(1 << 20);
    int got = 0;
    while ((got = gzread(in, buffer.data(), static_cast<unsigned>(buffer.size()))) > 0) total += static_cast<std::uint64_t>(got);
    int status = Z_OK;
    const std::string zerror = got < 0 ? gzerror(in, &status) : "";
    gzclose(in);
    const std::uint64_t expected = voxelOffset(voxOffset >= 352.0f ? voxOffset : 352.0f) + info.dataBytes();
    if (total < expected)
        throw IoError(quoted(path) + ": truncated: expected " + std::to_string(expected) + " bytes once decompressed (" +
                      layoutText(info.geometry.size, info.components, info.scalar) + "), the gzip data holds " +
                      std::to_string(total) + (zerror.empty() ? "" : " (" + zerror + ")"));
}

void checkDataSize(const fs::path& path, const VolumeInfo& info)
{
    if (info.format == "NIfTI" && isGzip(path)) return checkGzipNifti(path, info);
    const DataLocation at = locateData(path, info.format);
    if (!at.known) return;
    std::error_code ec;
    const auto actual = fs::file_size(at.file, ec);
    if (ec) throw IoError(quoted(at.file) + ": cannot read (" + ec.message() + ")");
    const std::uint64_t expected = at.offset + info.dataBytes();
    if (actual < expected)
        throw IoError(quoted(at.file) + ": truncated: expected " + std::to_string(expected) + " bytes (" +
                      std::to_string(at.offset) + " of header + " +
                      layoutText(info.geometry.size, info.components, info.scalar) + "), the file has " +
                      std::to_string(actual));
}

// A MetaImage's separate data file must exist before MetaIO opens it: MetaIO leaks its
// stream when it cannot (compressed data skips MGR's size check). LOCAL and the slice list
// (LIST) are left to MetaIO, which reports them itself; printf patterns are refused before.
void checkMetaDataFile(const fs::path& header, const std::string& name)
{
    if (name.empty() || name == "LOCAL" || name == "Local" || name == "local") return;
    if (name.rfind("LIST", 0) == 0) return;
    const fs::path data = fs::path(name).is_absolute() ? fs::path(name) : header.parent_path() / name;
    for (const char* suffix : {"", ".gz", ".Z"}) {
        std::error_code ec;
        if (fs::is_regular_file(data.string() + suffix, ec)) return;
    }
    throw IoError(quoted(header) + ": its ElementDataFile " + quoted(data) + " is not a file");
}

// MetaIO inflates compressed data from a buffer of CompressedDataSize bytes; without that field
// it takes the stream's length, and a failed stream's length (-1) as a size makes it ask for
// 2^63 bytes (found by fuzzing). So compressed data needs a size, which its file must hold.
void checkCompressedSize(const fs::path& path, const std::string& header, const std::string& dataFile)
{
    if (!metaCompressed(header)) return;
    const std::string size = headerField(header, "CompressedDataSize", "=");
    char* end = nullptr;
    const double bytes = std::strtod(size.c_str(), &end);
    if (size.empty() || end == size.c_str() || !(bytes >= 1))
        throw IoError(quoted(path) + ": compressed MetaImage data without a CompressedDataSize (MGR needs it)");
    const bool local = dataFile == "LOCAL" || dataFile == "Local" || dataFile == "local";
    const fs::path data = local || fs::path(dataFile).is_absolute() ? fs::path(local ? path.string() : dataFile) : path.parent_path() / dataFile;
    std::error_code ec;
    const auto available = fs::file_size(data, ec);
    if (!ec && bytes > static_cast<double>(available))
        throw IoError(quoted(path) + ": CompressedDataSize " + size + " is more than the " + std::to_string(available) + " bytes of " +
                      quoted(data));
}

// ITK's MetaIO copies each header key, and string values such as ObjectType, Comment and Name,
// into 255-byte fields with strcpy: a longer one overflows it (glibc's fortified strcpy aborts
// the process; found by fuzzing). And it passes an ElementDataFile
// with a '%' (a slice-file pattern) to snprintf as the format, whatever conversions it holds
// (%s, %n: a read or a write through a stray pointer). MGR reads no slice-file patterns: both
// are refused here first.
void checkMetaHeader(const fs::path& path)
{
    const std::string header = headerText(path);
    std::istringstream lines(header);
    std::string line, dataFile = "LOCAL";
    for (int n = 1; std::getline(lines, line); ++n) {
        const size_t eq = line.find('=');
        const std::string_view key = trim(std::string_view(line).substr(0, eq));
        if (key.size() > 200)
            throw IoError(quoted(path) + ":" + std::to_string(n) + ": a MetaImage header key of " + std::to_string(key.size()) +
                          " characters (at most 200)");
        if (key.find('\0') != std::string_view::npos)
            throw IoError(quoted(path) + ":" + std::to_string(n) + ": a NUL byte in a MetaImage header key (not a text header)");
        // MetaIO reads a key on across line ends up to the next '=', so a line without one
        // joins the next into a key MGR never sees (found by fuzzing: an ElementDataFile
        // pattern hidden so reached printf). Every line of a header has its '='.
        if (eq == std::string::npos && !key.empty())
            throw IoError(quoted(path) + ":" + std::to_string(n) + ": a MetaImage header line without '=' (every line is 'Key = value')");
        const size_t valueLength = eq == std::string::npos ? 0 : trim(std::string_view(line).substr(eq + 1)).size();
        const size_t most = key == "ElementDataFile" ? 1000 : 200;  // the file name is a std::string, the rest 255-byte fields
        if (valueLength > most)
            throw IoError(quoted(path) + ":" + std::to_string(n) + ": a MetaImage header value of " + std::to_string(valueLength) + " characters for " +
                          std::string(key) + " (at most " + std::to_string(most) + ")");
        if (key == "ElementDataFile") {  // the last field: the voxels follow
            if (eq == std::string::npos)
                throw IoError(quoted(path) + ":" + std::to_string(n) + ": ElementDataFile has no '=' and value");
            const std::string value(trim(std::string_view(line).substr(eq + 1)));
            if (value.find('%') != std::string::npos)
                throw IoError(quoted(path) + ":" + std::to_string(n) + ": ElementDataFile '" + value +
                              "' is a slice-file pattern (MetaIO would hand it to printf); MGR reads one data file or LOCAL data");
            checkMetaDataFile(path, value);
            dataFile = value;
            break;
        }
    }
    checkCompressedSize(path, header, dataFile);
}

// The reader of a format MGR names, or none (DICOM and unnamed files go through the factory).
itk::ImageIOBase::Pointer readerFor(const std::string& format)
{
    if (format == "NIfTI") return itk::NiftiImageIO::New();
    if (format == "NRRD") return itk::NrrdImageIO::New();
    if (format == "MetaImage") return itk::MetaImageIO::New();
    return nullptr;
}

itk::ImageIOBase::Pointer openImageIo(const fs::path& path)
{
    registerFactories();
    // A file named as one format is read by that format's reader alone: the factory would ask
    // every reader, GDCM too, and GDCM asserts (aborts) on some malformed non-DICOM files.
    const std::string claimed = claimedFormat(path);
    itk::ImageIOBase::Pointer io = readerFor(claimed);
    if (claimed == "MetaImage") checkMetaHeader(path);
    if (claimed == "NRRD") checkNrrdHeader(path);
    if (io && !io->CanReadFile(path.c_str())) io = nullptr;
    if (!io && (claimed.empty() || claimed == "DICOM"))
        io = itk::ImageIOFactory::CreateImageIO(path.c_str(), itk::IOFileModeEnum::ReadMode);
    if (!io) {
        if (!claimed.empty())
            throw IoError(quoted(path) + ": not a readable " + claimed + " file (corrupt, truncated" +
                          (isGzip(path) ? " gzip data" : "") + ", or another format)");
        throw IoError(quoted(path) + ": not a volume format MGR reads (NIfTI, NRRD, MetaImage, DICOM)");
    }
    io->SetFileName(path.string());
    checkNiftiHeader(path);  // what ITK would abort on rather than report
    try {
        io->ReadImageInformation();
    } catch (const itk::ExceptionObject& e) {
        throw IoError(quoted(path) + ": cannot read the header: " + e.GetDescription());
    }
    return io;
}

// The chosen series of a folder or DICOMDIR.
DicomSeries pickSeries(const fs::path& where, const std::string& choice)
{
    return chooseSeries(findDicomSeries(where), choice, where);
}

std::vector<std::string> fileNames(const DicomSeries& series)
{
    std::vector<std::string> names;
    for (const auto& file : series.files) names.push_back(file.string());
    return names;
}

template <class T> Volume readSeriesAs(const std::vector<std::string>& files, VolumeInfo info)
{
    using Image = itk::Image<T, 3>;
    auto reader = itk::ImageSeriesReader<Image>::New();
    auto io = itk::GDCMImageIO::New();
    reader->SetImageIO(io);
    reader->SetFileNames(files);
    reader->Update();
    const Image* image = reader->GetOutput();
    Volume v = Volume::allocate(geometryOf(*image), info.scalar, 1);
    std::memcpy(v.data.data(), image->GetBufferPointer(), v.data.size());
    v.units = info.units;
    v.window = info.window;
    return v;
}

Volume readSeries(const DicomSeries& series, const fs::path& where)
{
    const auto files = fileNames(series);
    VolumeInfo info = infoFromIo(*openImageIo(files.front()), files.front());
    info.geometry.size.z = static_cast<int>(files.size());
    if (info.components != 1) throw IoError(quoted(where) + ": multi-component DICOM series are not supported");
    checkVolumeSize(info.geometry.size, 1, info.scalar, quoted(where));
    return visitScalar(info.scalar, [&](auto t) { return readSeriesAs<typename decltype(t)::type>(files, info); });
}

bool hasSuffix(const std::string& name, const std::string& suffix)
{
    return name.size() >= suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Files that may end up in GDCM: folders, and files no other reader claims by name.
bool mayBeDicom(const fs::path& path)
{
    std::error_code ec;
    if (fs::is_directory(path, ec)) return true;
    const std::string name = path.filename().string();
    for (const char* suffix : {".nii", ".nii.gz", ".nrrd", ".nhdr", ".mha", ".mhd", ".hdr", ".img"})
        if (hasSuffix(name, suffix)) return false;
    return true;
}

// Debian's GDCM is built with assertions, and a few malformed files make it abort the process.
// So DICOM is read once in a child process first: if the child dies, the file is reported as
// unreadable and MGR keeps running. The rehearsal costs one extra read of the (small) files.
void rehearseDicom(const fs::path& path, const std::function<void()>& read)
{
    std::fflush(nullptr);
    const pid_t child = fork();
    if (child < 0) return;  // no process to spare: read directly
    if (child == 0) {
        // Die as GDCM intends, without any handler the host installed (a test runner's, say).
        for (int signal : {SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL}) std::signal(signal, SIG_DFL);
        std::freopen("/dev/null", "w", stdout);
        std::freopen("/dev/null", "w", stderr);
        try {
            read();
        } catch (...) {
            _exit(3);  // an ordinary error: the parent's own read reports it with its message
        }
        _exit(0);
    }
    int status = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (waitpid(child, &status, WNOHANG) == 0) {
        if (std::chrono::steady_clock::now() > deadline) {
            kill(child, SIGKILL);
            waitpid(child, &status, 0);
            return;  // a stuck rehearsal proves nothing; read directly
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    if (WIFSIGNALED(status))
        throw IoError(quoted(path) + ": the DICOM reader (GDCM) aborted on this file: it is malformed, or uses a "
                                     "layout GDCM cannot read");
}

void checkGdcmWarnings(const fs::path& path)
{
    const std::string warnings = gdcmWarnings().str();
    gdcmWarnings().str("");
    if (warnings.find("Incomplete Pixel Data") != std::string::npos)
        throw IoError(quoted(path) + ": truncated: the DICOM pixel data is shorter than its header declares");
}

VolumeInfo readInfoDirect(const fs::path& path);
Volume readVolumeDirect(const fs::path& path);
void applyNiftiOrientation(const fs::path& path, VolumeInfo& info);

// RT dose stores integers and a scale: give the renderer float32 in the dose's units.
void applyDoseScaling(Volume& v, double scaling)
{
    Volume gy = Volume::allocate(v.geometry, ScalarType::F32, v.components);
    for (std::size_t i = 0; i < v.voxelCount(); ++i)
        for (int c = 0; c < v.components; ++c) gy.set(i, c, v.at(i, c) * scaling);
    v.data = std::move(gy.data);
    v.scalar = ScalarType::F32;
}

}  // namespace

std::uint64_t VolumeInfo::dataBytes() const
{
    return static_cast<std::uint64_t>(geometry.voxelCount()) * static_cast<std::uint64_t>(components) *
           scalarSize(scalar);
}

std::string layoutText(const glm::ivec3& size, int components, ScalarType scalar)
{
    return std::to_string(size.x) + " x " + std::to_string(size.y) + " x " + std::to_string(size.z) + " x " +
           std::to_string(components) + " " + scalarName(scalar);
}

namespace {

// A folder or a DICOMDIR: a DICOM series to choose from.
bool isSeriesSource(const fs::path& path)
{
    std::error_code ec;
    return fs::is_directory(path, ec) || isDicomdir(path);
}

void checkExists(const fs::path& path)
{
    std::error_code ec;
    if (!fs::exists(path, ec)) throw IoError(quoted(path) + ": no such file or folder");
    if (!fs::is_directory(path, ec)) checkRegularFile(path, UINT64_MAX);
}

VolumeInfo seriesInfo(const DicomSeries& series)
{
    const std::string first = series.files.front().string();
    VolumeInfo info = infoFromIo(*openImageIo(first), first);
    info.geometry.size.z = static_cast<int>(series.files.size());
    if (series.positions.size() > 1)  // one file's header does not know the step
        info.geometry.spacing.z = (series.positions.back() - series.positions.front()) / double(series.positions.size() - 1);
    info.files = series.files.size();
    info.format = "DICOM series";
    info.series = series.summary();
    return info;
}

Volume readSeriesDirect(const DicomSeries& series, const fs::path& where)
{
    try {
        gdcmWarnings().str("");
        gdcm::Trace::WarningOn();  // GDCMImageIO may have turned them off; checkGdcmWarnings needs them
        Volume v = readSeries(series, where);
        checkGdcmWarnings(where);
        v.computeRange();
        return v;
    } catch (const itk::ExceptionObject& e) {
        throw IoError(quoted(where) + ": cannot read the series' voxels (truncated or corrupt?): " + e.GetDescription());
    }
}

}  // namespace

VolumeInfo readVolumeInfo(const fs::path& path, const std::string& series)
{
    checkExists(path);
    if (isSeriesSource(path)) {
        const DicomSeries chosen = pickSeries(path, series);
        if (chosen.files.size() == 1) {  // one slice, or one multi-frame file
            VolumeInfo info = readVolumeInfo(chosen.files.front());
            info.series = chosen.summary();
            return info;
        }
        rehearseDicom(path, [&] { seriesInfo(chosen); });
        return seriesInfo(chosen);
    }
    if (!series.empty()) throw IoError(quoted(path) + ": 'series' picks a DICOM series from a folder or a DICOMDIR, and this is one file");
    if (mayBeDicom(path)) rehearseDicom(path, [&] { readInfoDirect(path); });
    return readInfoDirect(path);
}

Volume readVolume(const fs::path& path, const std::string& series)
{
    checkExists(path);
    if (isSeriesSource(path)) {
        const DicomSeries chosen = pickSeries(path, series);
        if (chosen.files.size() == 1) return readVolume(chosen.files.front());
        rehearseDicom(path, [&] { readSeriesDirect(chosen, path); });
        return readSeriesDirect(chosen, path);
    }
    if (!series.empty()) throw IoError(quoted(path) + ": 'series' picks a DICOM series from a folder or a DICOMDIR, and this is one file");
    if (mayBeDicom(path)) rehearseDicom(path, [&] { readVolumeDirect(path); });
    return readVolumeDirect(path);
}

std::vector<std::string> listDicomSeries(const fs::path& path)
{
    std::vector<std::string> lines;
    if (!isSeriesSource(path)) return lines;
    for (const auto& s : findDicomSeries(path)) lines.push_back(s.summary());
    return lines;
}

namespace {

VolumeInfo readInfoDirect(const fs::path& path)
{
    auto io = openImageIo(path);
    VolumeInfo info = infoFromIo(*io, path);
    info.format = formatName(*io);
    if (info.format == "NIfTI") applyNiftiOrientation(path, info);
    checkVolumeSize(info.geometry.size, info.components, info.scalar, quoted(path));
    checkDataSize(path, info);
    return info;
}

// FSL's and nibabel's choice of sform, qform or neither, instead of ITK's (docs/io.md).
void applyNiftiOrientation(const fs::path& path, VolumeInfo& info)
{
    const auto nifti = readNiftiOrientation(path);
    if (!nifti) return;
    const glm::ivec3 size = info.geometry.size;
    info.geometry = nifti->geometry;
    info.geometry.size = size;
    info.orientation = nifti->method;
}

Volume readVolumeDirect(const fs::path& path)
{
    try {
        gdcmWarnings().str("");
        gdcm::Trace::WarningOn();  // GDCMImageIO may have turned them off; checkGdcmWarnings needs them
        const VolumeInfo info = readInfoDirect(path);
        auto io = openImageIo(path);
        Volume v = Volume::allocate(info.geometry, info.scalar, info.components);
        v.units = info.units;
        v.window = info.window;
        // ImageIO reads only its IO region, which starts empty: ask for every voxel.
        itk::ImageIORegion region(io->GetNumberOfDimensions());
        for (unsigned a = 0; a < io->GetNumberOfDimensions(); ++a) {
            region.SetIndex(a, 0);
            region.SetSize(a, io->GetDimensions(a));
        }
        io->SetIORegion(region);
        io->Read(v.data.data());
        checkGdcmWarnings(path);
        if (info.doseScaling) applyDoseScaling(v, *info.doseScaling);
        v.computeRange();
        return v;
    } catch (const itk::ExceptionObject& e) {
        throw IoError(quoted(path) + ": cannot read the voxels (truncated or corrupt?): " + e.GetDescription());
    }
}

}  // namespace

void writeVolume(const Volume& volume, const fs::path& path, const std::map<std::string, std::string>& keys)
{
    registerFactories();
    auto io = itk::ImageIOFactory::CreateImageIO(path.c_str(), itk::IOFileModeEnum::WriteMode);
    if (!io) throw IoError(quoted(path) + ": no writer for this extension (use .nrrd, .nii, .nii.gz, .mha)");
    io->SetNumberOfDimensions(3);
    for (unsigned a = 0; a < 3; ++a) {
        io->SetDimensions(a, static_cast<unsigned>(volume.geometry.size[a]));
        io->SetSpacing(a, volume.geometry.spacing[a]);
        io->SetOrigin(a, volume.geometry.origin[a]);
        io->SetDirection(a, std::vector<double>{volume.geometry.direction[a][0], volume.geometry.direction[a][1],
                                                volume.geometry.direction[a][2]});
    }
    io->SetComponentType(toItk(volume.scalar));
    io->SetNumberOfComponents(static_cast<unsigned>(volume.components));
    io->SetPixelType(volume.components == 1 ? itk::IOPixelEnum::SCALAR : itk::IOPixelEnum::VECTOR);
    io->SetUseCompression(true);
    itk::MetaDataDictionary dict;
    if (volume.window) {
        itk::EncapsulateMetaData<std::string>(dict, "window_center", std::to_string(volume.window->center));
        itk::EncapsulateMetaData<std::string>(dict, "window_width", std::to_string(volume.window->width));
    }
    if (!volume.units.empty()) itk::EncapsulateMetaData<std::string>(dict, "units", volume.units);
    for (const auto& [key, value] : keys) itk::EncapsulateMetaData<std::string>(dict, key, value);
    io->SetMetaDataDictionary(dict);
    itk::ImageIORegion region(3);  // MetaImage writes only its IO region
    for (unsigned a = 0; a < 3; ++a) region.SetSize(a, static_cast<itk::SizeValueType>(volume.geometry.size[static_cast<int>(a)]));
    io->SetIORegion(region);
    writeThroughTemporary(path, [&](const fs::path& temp) {
        io->SetFileName(temp.string());
        try {
            io->WriteImageInformation();
            io->Write(volume.data.data());
        } catch (const itk::ExceptionObject& e) {
            throw IoError(quoted(path) + ": cannot write: " + itkWords(e.GetDescription()));
        }
    });
}

std::uint64_t RawLayout::dataBytes() const
{
    return static_cast<std::uint64_t>(size.x) * static_cast<std::uint64_t>(size.y) *
           static_cast<std::uint64_t>(size.z) * static_cast<std::uint64_t>(components) * scalarSize(scalar);
}

std::uint64_t rawDataOffset(const fs::path& path, const RawLayout& layout)
{
    checkVolumeSize(layout.size, layout.components, layout.scalar, quoted(path));
    std::error_code ec;
    const std::uint64_t actual = fs::file_size(path, ec);
    if (ec) throw IoError(quoted(path) + ": cannot read (" + ec.message() + ")");
    const std::uint64_t data = layout.dataBytes();
    const std::string what = layoutText(layout.size, layout.components, layout.scalar);
    if (layout.headerFromEnd) {
        if (actual < data)
            throw IoError(quoted(path) + ": truncated: expected at least " + std::to_string(data) + " bytes (" + what +
                          "), the file has " + std::to_string(actual));
        return actual - data;
    }
    const std::uint64_t expected = layout.headerBytes + data;
    if (actual != expected)
        throw IoError(quoted(path) + ": " + (actual < expected ? "truncated: " : "size mismatch: ") + "expected " +
                      std::to_string(expected) + " bytes (" + std::to_string(layout.headerBytes) + " of header + " +
                      what + "), the file has " + std::to_string(actual) +
                      (actual > expected ? "; wrong size or type, or set skip_header" : ""));
    return layout.headerBytes;
}

Volume readRawVolume(const fs::path& path, const RawLayout& layout)
{
    const std::uint64_t offset = rawDataOffset(path, layout);
    Geometry g;
    g.size = layout.size;
    g.spacing = layout.spacing;
    g.origin = layout.origin;
    Volume v = Volume::allocate(g, layout.scalar, layout.components);
    std::ifstream in(path, std::ios::binary);
    in.seekg(static_cast<std::streamoff>(offset));
    in.read(reinterpret_cast<char*>(v.data.data()), static_cast<std::streamsize>(v.data.size()));
    if (!in) throw IoError(quoted(path) + ": read failed after " + std::to_string(in.gcount()) + " bytes");
    const std::size_t width = scalarSize(layout.scalar);
    if (layout.byteOrder == ByteOrder::Big && width > 1)
        for (std::size_t i = 0; i < v.data.size(); i += width) std::reverse(v.data.begin() + static_cast<long>(i),
                                                                            v.data.begin() + static_cast<long>(i + width));
    v.computeRange();
    return v;
}

}  // namespace mgr
