// Debian 12's ITK 5.2 ships compiler information for GCC alone, and its detection header
// stops any other compiler with "#error Unsupported compiler". Clang speaks GCC's dialect:
// the fuzz build (clang, for libFuzzer) reads that header once as GCC 12 would, before ITK
// does; every C++ feature it asks about, clang 14 has. (Targets without ITK skip it.)
#if defined(__clang__) && defined(__cplusplus) && __has_include(<itk_compiler_detection.h>)
#pragma clang diagnostic push
#pragma clang diagnostic ignored "-Wbuiltin-macro-redefined"
#pragma push_macro("__clang__")
#pragma push_macro("__GNUC__")
#pragma push_macro("__GNUC_MINOR__")
#undef __clang__
#undef __GNUC__
#undef __GNUC_MINOR__
#define __GNUC__ 12
#define __GNUC_MINOR__ 2
#include <itk_compiler_detection.h>
#pragma pop_macro("__GNUC_MINOR__")
#pragma pop_macro("__GNUC__")
#pragma pop_macro("__clang__")
#pragma clang diagnostic pop
#endif
