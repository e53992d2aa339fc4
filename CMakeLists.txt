cmake_minimum_required(VERSION 3.25)
# C as well as CXX: ITK's config runs FindHDF5, which needs a C compiler.
project(mgr VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

find_package(PkgConfig REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(glm REQUIRED)
find_package(glfw3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(doctest REQUIRED)
# OpenImageIO's CMake config names /usr/include/opencv4, absent without OpenCV: use pkg-config.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
# Dear ImGui, with its GLFW and OpenGL3 backends in the same static library (and -lstb).
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_package(ITK 5 REQUIRED COMPONENTS
  ITKCommon ITKIOImageBase ITKIONIFTI ITKIONRRD ITKIOMeta ITKIOGDCM ITKGDCM
  ITKThresholding ITKConnectedComponents ITKBinaryMathematicalMorphology ITKMathematicalMorphology
  ITKMesh)
# Meshes: OBJ, PLY, STL, OFF through OpenMesh; glTF/GLB through tinygltf (Debian builds it as a shared library).
find_package(OpenMesh REQUIRED)
find_package(TinyGLTF REQUIRED)
# RT Structure Sets through DCMTK's dcmrt (GDCM, inside ITK, reads the image modalities).
find_package(DCMTK REQUIRED CONFIG)
find_package(EXPAT REQUIRED)  # .vtp (VTK XML polydata)

# Hardening (docs/hardening.md): MGR_SANITIZE builds everything with AddressSanitizer and
# UndefinedBehaviorSanitizer; MGR_FUZZ (clang only) also instruments the parsers for libFuzzer
# and builds the fuzz targets of tests/fuzz/.
option(MGR_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(MGR_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(MGR_SANITIZE OR MGR_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    add_compile_options(-fsanitize-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/tools/sanitizers/ubsan_ignore.txt)
  endif()
endif()
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  # Debian's ITK headers accept GCC alone (tools/cmake/itk_clang.h).
  add_compile_options("SHELL:-include ${CMAKE_CURRENT_SOURCE_DIR}/tools/cmake/itk_clang.h")
endif()
if(MGR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MGR_FUZZ needs clang (CXX=clang++)")
  endif()
endif()

# libmgr_oiio.so (below) is loaded from the build folder by every executable.
set(CMAKE_BUILD_RPATH ${CMAKE_BINARY_DIR})

# Node registrations are static objects: an OBJECT library keeps every one of them linked.
file(GLOB MGR_RUNTIME_SOURCES CONFIGURE_DEPENDS runtime/*.cpp runtime/*/*.cpp)
file(GLOB MGR_NODE_SOURCES CONFIGURE_DEPENDS nodes/*/*.cpp)
list(FILTER MGR_NODE_SOURCES EXCLUDE REGEX "_test\\.cpp$")
file(GLOB MGR_CLI_SOURCES CONFIGURE_DEPENDS tools/cli/*.cpp tools/viewer/*.cpp)
list(REMOVE_ITEM MGR_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tools/cli/main.cpp)

# What every part of MGR compiles and links with.
function(mgr_core_usage target)
  target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${ITK_INCLUDE_DIRS})
  target_compile_options(${target} PUBLIC -Wall -Wextra)
  target_compile_definitions(${target} PUBLIC
    MGR_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    MGR_VERSION="${PROJECT_VERSION}")
  target_link_libraries(${target} PUBLIC
    yaml-cpp nlohmann_json::nlohmann_json glm::glm CLI11::CLI11 PkgConfig::EPOXY glfw ${ITK_LIBRARIES} gdcmCommon z
    OpenMeshCore TinyGLTF::TinyGLTF PkgConfig::IMGUI DCMTK::dcmrt DCMTK::dcmdata EXPAT::EXPAT ${CMAKE_DL_LIBS})
endfunction()

# Precompiled headers: the standard, JSON, YAML and GLM headers nearly every file includes took
# most of each file's compile time (docs/hardening.md, "CI time"). MGR's own headers stay out,
# so each file still has to include what it uses.
set(MGR_PRECOMPILED <algorithm> <filesystem> <functional> <map> <memory> <optional> <string> <variant> <vector>
  <nlohmann/json.hpp> <yaml-cpp/yaml.h> <glm/glm.hpp>)

set(MGR_CORE_SOURCES ${MGR_RUNTIME_SOURCES} ${MGR_NODE_SOURCES} ${MGR_CLI_SOURCES})
if(MGR_FUZZ)
  # Coverage guides the fuzzers: it instruments the code they parse with (runtime/base, engine,
  # glsl and io, the .m3d reader, the viewer's script) and leaves out the compute-heavy rest
  # (nodes, models, rendering, the tests), which the sanitized suite then runs faster. The
  # parsers are an object library of their own, with a precompiled header built with the same
  # flag (clang refuses one built without it); mgr_core hands their objects on.
  file(GLOB MGR_FUZZED_SOURCES CONFIGURE_DEPENDS runtime/base/*.cpp runtime/engine/*.cpp runtime/glsl/*.cpp
    runtime/io/*.cpp nodes/shape/m3d.cpp tools/viewer/script.cpp)
  list(REMOVE_ITEM MGR_CORE_SOURCES ${MGR_FUZZED_SOURCES})
  add_library(mgr_parsers OBJECT ${MGR_FUZZED_SOURCES})
  mgr_core_usage(mgr_parsers)
  target_compile_options(mgr_parsers PRIVATE -fsanitize=fuzzer-no-link)
  target_precompile_headers(mgr_parsers PRIVATE ${MGR_PRECOMPILED})
endif()
add_library(mgr_core OBJECT ${MGR_CORE_SOURCES})
mgr_core_usage(mgr_core)
target_precompile_headers(mgr_core PRIVATE ${MGR_PRECOMPILED})
if(MGR_FUZZ)
  target_link_libraries(mgr_core PUBLIC mgr_parsers)
  target_sources(mgr_core INTERFACE $<TARGET_OBJECTS:mgr_parsers>)
endif()

# Picture files: OpenImageIO in a module that MGR loads on first use (runtime/io/oiio/codec.h):
# its 260 libraries cost 0.2 s of every start. Every executable's build run path names the
# folder that holds it.
add_library(mgr_oiio MODULE runtime/io/oiio/oiio_codec.cpp)
target_include_directories(mgr_oiio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(mgr_oiio PRIVATE -Wall -Wextra)
target_link_libraries(mgr_oiio PRIVATE PkgConfig::OIIO)
set_target_properties(mgr_oiio PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
add_dependencies(mgr_core mgr_oiio)

add_executable(mgr tools/cli/main.cpp)
target_link_libraries(mgr PRIVATE mgr_core)

# The benchmarks (bench/); the sanitized build leaves them out.
option(MGR_BENCH "Build the benchmarks" ON)
if(MGR_BENCH)
  add_subdirectory(bench)
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(MGR_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
