#pragma once
// The boundary between MGR and its image-file module (libmgr_oiio.so, built from oiio_codec.cpp).
// OpenImageIO brings 260 shared libraries (OpenCV, FFmpeg, GDAL, ...) whose loading took 0.2 s
// of every process's start, also of `mgr validate` and of each test; MGR loads the module, and so
// OpenImageIO, the first time a picture is read or written (runtime/io/pixel_file.cpp).
// Nothing throws across it: each call returns false and sets `error`.
#include <string>

namespace mgr::oiio {

constexpr int kAbi = 1;

// Channel formats across the boundary.
enum class Format : int { U8, U16, F32 };

struct Spec {
    int width = 0, height = 0, depth = 1, channels = 0;
    Format format = Format::F32;  // as stored; formats other than U8 and U16 read as F32
};

struct Codec {
    int abi = kAbi;
    // Opens `file` for reading and fills `spec`; the handle goes to read and close.
    void* (*open)(const char* file, Spec& spec, std::string& error);
    // Every pixel of the first subimage, `spec.channels` interleaved, converted to `as`.
    bool (*read)(void* handle, Format as, void* pixels, std::string& error);
    void (*close)(void* handle);
    // Writes `pixels` (given in `given`) into `file`, stored as `spec.format`, by the writer for
    // `formatFrom`'s extension.
    bool (*write)(const char* formatFrom, const char* file, const Spec& spec, Format given, const void* pixels,
                  std::string& error);
};

}  // namespace mgr::oiio

// The module's one entry point.
extern "C" const mgr::oiio::Codec* mgr_oiio_codec();
