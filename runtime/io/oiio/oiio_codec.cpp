// The image-file module: OpenImageIO behind the plain functions of codec.h. Built as its own
// shared library and loaded on first use (runtime/io/pixel_file.cpp).
#include "runtime/io/oiio/codec.h"

#include <OpenImageIO/imageio.h>

#include <memory>

namespace mgr::oiio {

namespace {

OIIO::TypeDesc typeOf(Format f)
{
    switch (f) {
    case Format::U8: return OIIO::TypeDesc::UINT8;
    case Format::U16: return OIIO::TypeDesc::UINT16;
    case Format::F32: break;
    }
    return OIIO::TypeDesc::FLOAT;
}

void* openFile(const char* file, Spec& spec, std::string& error)
{
    auto input = OIIO::ImageInput::open(file);
    if (!input) {
        error = OIIO::geterror();
        return nullptr;
    }
    const OIIO::ImageSpec& s = input->spec();
    spec.width = s.width;
    spec.height = s.height;
    spec.depth = s.depth;
    spec.channels = s.nchannels;
    spec.format = s.format == OIIO::TypeDesc::UINT8 ? Format::U8 : s.format == OIIO::TypeDesc::UINT16 ? Format::U16 : Format::F32;
    return input.release();
}

bool readFile(void* handle, Format as, void* pixels, std::string& error)
{
    auto* input = static_cast<OIIO::ImageInput*>(handle);
    if (input->read_image(0, 0, 0, input->spec().nchannels, typeOf(as), pixels)) return true;
    error = input->geterror();
    return false;
}

void closeFile(void* handle)
{
    std::unique_ptr<OIIO::ImageInput> input(static_cast<OIIO::ImageInput*>(handle));
}

bool writeFile(const char* formatFrom, const char* file, const Spec& spec, Format given, const void* pixels, std::string& error)
{
    auto out = OIIO::ImageOutput::create(formatFrom);
    if (!out) {
        error = "no image writer for this extension: " + OIIO::geterror();
        return false;
    }
    const OIIO::ImageSpec stored(spec.width, spec.height, spec.channels, typeOf(spec.format));
    if (out->open(file, stored) && out->write_image(typeOf(given), pixels) && out->close()) return true;
    error = out->geterror();
    return false;
}

const Codec kCodec{kAbi, openFile, readFile, closeFile, writeFile};

}  // namespace

}  // namespace mgr::oiio

extern "C" const mgr::oiio::Codec* mgr_oiio_codec()
{
    return &mgr::oiio::kCodec;
}
