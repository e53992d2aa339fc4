# libFuzzer targets, one per parser MGR owns (docs/hardening.md). Each is tests/fuzz/<name>_fuzz.cpp
# with its seed corpus in tests/fuzz/corpus/<name>/; ctest runs each for a short, fixed time.
file(GLOB MGR_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
set(MGR_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzz target runs under ctest")
foreach(source ${MGR_FUZZ_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  string(REGEX REPLACE "_fuzz$" "" target ${name})
  add_executable(fuzz_${target} ${source} fuzz_support.cpp)
  target_link_libraries(fuzz_${target} PRIVATE mgr_core)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  add_test(NAME fuzz.${target}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh $<TARGET_FILE:fuzz_${target}>
            ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target} ${MGR_FUZZ_SECONDS}
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endforeach()
