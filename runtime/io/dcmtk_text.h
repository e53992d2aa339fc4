#pragma once
// What MGR's two DCMTK readers (RT structure sets, DICOM series) share.
#include <string>

#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/oflog/oflog.h>

namespace mgr {

// DCMTK logs warnings (missing type 1 attributes, say) to stderr: MGR reports what matters itself.
inline void quietDcmtk()
{
    static const bool once = [] {
        OFLog::configure(OFLogger::FATAL_LOG_LEVEL);
        return true;
    }();
    (void)once;
}

// A DICOM string without the spaces that pad it (not significant in names, codes and UIDs).
inline std::string dcmtkText(const OFString& s)
{
    std::string out = s.c_str();
    out.erase(out.find_last_not_of(' ') + 1);
    out.erase(0, out.find_first_not_of(' '));
    return out;
}

}  // namespace mgr
