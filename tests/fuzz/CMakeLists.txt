# libFuzzer targets, one per parser MGR owns (docs/hardening.md). Each is tests/fuzz/<name>_fuzz.cpp;
# its seeds are tests/fuzz/corpus/<name>/ (inputs made for it) and the repository's own files
# of its kind. ctest runs each for a fixed number of inputs from a fixed seed, so a commit's
# fuzz tests find the same inputs on every machine (about 10 s each on 2 cores; rates differ
# by target). Long campaigns run the targets by hand (docs/hardening.md).
set(MGR_FUZZ_RUNS_scene 6000)
set(MGR_FUZZ_RUNS_fragment 15000)
set(MGR_FUZZ_RUNS_byu 10000)
set(MGR_FUZZ_RUNS_m3d 12500)
set(MGR_FUZZ_RUNS_label_table 6000)
set(MGR_FUZZ_RUNS_volume_header 2000)
set(MGR_FUZZ_RUNS_script 10000)
set(MGR_FUZZ_RUNS_mesh 2500)
set(src ${CMAKE_SOURCE_DIR})
set(MGR_FUZZ_SEEDS_scene ${src}/scenes ${src}/tests/scenes/bad)
set(MGR_FUZZ_SEEDS_fragment ${src}/shaders/fragments ${src}/nodes/shader/fixtures)
set(MGR_FUZZ_SEEDS_byu ${src}/nodes/shape/fixtures)
set(MGR_FUZZ_SEEDS_m3d ${src}/nodes/shape/fixtures)
set(MGR_FUZZ_SEEDS_mesh ${src}/nodes/shape/fixtures)
set(MGR_FUZZ_SEEDS_label_table ${src}/tests/scenes/bad/fixtures)
set(MGR_FUZZ_SEEDS_volume_header ${src}/tests/scenes/bad/fixtures)
file(GLOB MGR_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
foreach(source ${MGR_FUZZ_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  string(REGEX REPLACE "_fuzz$" "" target ${name})
  add_executable(fuzz_${target} ${source} fuzz_support.cpp)
  target_link_libraries(fuzz_${target} PRIVATE mgr_core)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  set(seeds)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    list(APPEND seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  endif()
  list(APPEND seeds ${MGR_FUZZ_SEEDS_${target}})
  add_test(NAME fuzz.${target}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh $<TARGET_FILE:fuzz_${target}> ${MGR_FUZZ_RUNS_${target}} ${seeds}
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(fuzz.${target} PROPERTIES COST 3000)  # 10-20 s each under load: start them early
endforeach()
