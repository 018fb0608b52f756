# The libFuzzer target on the scene reader; configured by scripts/fuzz.sh with clang and
# -DCRATER_BUILD_FUZZ=ON, which builds only the core and scene layers and this program.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "CRATER_BUILD_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
# Instrument our layers for coverage and sanitizers; libFuzzer's main is linked only here.
set(fuzz_flags -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
foreach(layer crater_core crater_scene)
  target_compile_options(${layer} PRIVATE ${fuzz_flags} -fsanitize=fuzzer-no-link)
endforeach()
add_executable(scene_reader_fuzz scene_reader_fuzz.cpp)
target_link_libraries(scene_reader_fuzz PRIVATE crater_scene crater_core crater_warnings)
target_compile_options(scene_reader_fuzz PRIVATE ${fuzz_flags} -fsanitize=fuzzer)
target_link_options(scene_reader_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
set_target_properties(scene_reader_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
