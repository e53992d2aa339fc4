#pragma once
// The one error type for bad input: it says where (file, line, column) and who (node, field).
#include <stdexcept>
#include <string>

namespace mgr {

// A place in a source file, 1-based as printed; line 0 means "the file as a whole".
struct SourceMark {
    std::string path;
    int line = 0;
    int column = 0;
};

// Bad input: malformed scene, unknown type, missing or corrupt file. Exits with code 2.
class SceneError : public std::runtime_error {
public:
    SceneError(SourceMark mark, std::string nodeId, std::string field, std::string message);

    const std::string& path() const { return mark_.path; }
    int line() const { return mark_.line; }
    int column() const { return mark_.column; }
    const std::string& nodeId() const { return nodeId_; }
    const std::string& field() const { return field_; }
    const std::string& message() const { return message_; }
    const SourceMark& mark() const { return mark_; }

    // "path:line:col: error: node 'id': field: message"
    std::string format() const;

private:
    SourceMark mark_;
    std::string nodeId_;
    std::string field_;
    std::string message_;
};

// "path:line:col: warning: node 'id': message": for results that are usable but worse than
// their stated tolerances (a medial fit that folds). Warnings never change the exit code.
std::string formatWarning(const SourceMark& mark, const std::string& nodeId, const std::string& message);

// A failure that is not the input's fault (no GL, out of memory, a library bug). Exits with code 1.
class RuntimeError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// An I/O or format problem found below the scene layer; the node turns it into a SceneError.
class IoError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace mgr
