#pragma once
// A value type is one registration, the way a node type is: its name, how the disk cache
// writes and reads it, which files `mgr export` writes it to, and how a fragment's data input
// of this type reaches the GPU. Each type registers itself from its own files
// (runtime/values/, or the node family that owns it); no list of value types exists anywhere.
// describe() and probe() are the value class's own (PortValue).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <istream>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "runtime/engine/port.h"

namespace mgr {

namespace gl {
class Program;
}

// The disk cache's record of a value. `read` throws IoError for a damaged record.
struct ValueCodec {
    std::function<void(std::ostream&, const PortValue&)> write;
    std::function<PortValuePtr(std::istream&)> read;
};

// `mgr export`: the extensions it writes (lower case, with the dot) and the writer, which is
// given a path with one of them and writes it atomically (throws IoError).
struct ValueExport {
    std::vector<std::string> extensions;
    std::function<void(const PortValue&, const std::filesystem::path&)> write;
};

// A value's copy on the GPU, made once per value (GpuContext caches it by identity).
class GpuData {
public:
    virtual ~GpuData() = default;
    // Binds the copy to texture `unit` as `sampler` and sets its info struct `info`.
    virtual void bind(const gl::Program& program, const std::string& sampler, const std::string& info, unsigned unit) const = 0;
};

// How a fragment input of this type is declared in GLSL and bound: as a sampler plus an info
// struct (`x` and `x_info` in the fragment's signature), or, with no sampler, as the struct
// alone (`x`: a plane's normal and point are uniforms, no texture).
struct GpuBinding {
    std::string sampler;          // "sampler3D"; empty: the struct only
    std::string infoStruct;       // "MgrVolume"
    std::filesystem::path glsl;   // the file that declares infoStruct (shaders/values/*.glsl)
    std::function<std::shared_ptr<const GpuData>(const PortValue&)> upload;  // needs a current GL context
};

// Where values of a type are made: anywhere, or only on the thread that owns the GL context
// (frames: compositors compile programs and upload textures when they evaluate).
enum class MadeOn { AnyThread, GlThread };

struct ValueTypeDef {
    PortType type;
    std::string doc;
    MadeOn madeOn = MadeOn::AnyThread;
    std::optional<ValueCodec> codec;     // unset: not kept on disk
    std::optional<ValueExport> exporter;  // unset: `mgr export` refuses it
    std::optional<GpuBinding> gpu;        // unset: not a fragment data input
};

class ValueTypeRegistry {
public:
    static ValueTypeRegistry& instance();
    void add(ValueTypeDef def);
    const ValueTypeDef* find(PortType type) const;
    const ValueTypeDef* find(const std::string& name) const;
    std::vector<const ValueTypeDef*> all() const;  // by name

private:
    std::vector<std::unique_ptr<ValueTypeDef>> types_;  // stable addresses
};

// Declared at namespace scope in the type's .cpp: `const ValueTypeRegistration reg{ValueTypeDef{...}};`
struct ValueTypeRegistration {
    explicit ValueTypeRegistration(ValueTypeDef def) { ValueTypeRegistry::instance().add(std::move(def)); }
};

// The registered definition of `type`; throws RuntimeError for an unregistered one (MGR's bug).
const ValueTypeDef& valueType(PortType type);
// A registered type by name ("volume"), or nothing.
std::optional<PortType> portTypeFromName(const std::string& name);
// The names of the registered types that have `what` ("export", "gpu", ...), for messages.
std::vector<std::string> valueTypeNames(const std::function<bool(const ValueTypeDef&)>& which);

// The codec's little-endian-as-stored primitives, shared by every value type's record.
namespace codec {
template <class T> void put(std::ostream& out, const T& v) { out.write(reinterpret_cast<const char*>(&v), sizeof v); }
void putString(std::ostream& out, const std::string& s);
void putBytes(std::ostream& out, const void* data, std::uint64_t bytes);
void checkStream(const std::istream& in);  // throws IoError("truncated cache file")
template <class T> T get(std::istream& in)
{
    T v{};
    in.read(reinterpret_cast<char*>(&v), sizeof v);
    checkStream(in);
    return v;
}
std::string getString(std::istream& in);
}  // namespace codec

}  // namespace mgr
