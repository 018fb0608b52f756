cmake_minimum_required(VERSION 3.25)
project(crater VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

option(CRATER_BUILD_TESTS "Build the GoogleTest suite" ON)
option(CRATER_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(CRATER_WITH_RENDER "Build the OSMesa renderer and movie writer" ON)
option(CRATER_BUILD_FUZZ "Build only the core and scene layers and the libFuzzer target (clang)" OFF)
option(CRATER_WITH_PYTHON "Build the Python module crater (pybind11), where pybind11 and numpy are found" ON)
option(CRATER_NATIVE "Compile for this machine's instruction set (-march=native)" ON)

# The backend of the pair loop's wide type (src/core/wide.hpp): auto takes the widest the
# compiler targets (AVX-512, else AVX2, else scalar; with CRATER_NATIVE that is this machine's);
# scalar, avx2 or avx512 forces one. Every backend gives the same bits.
set(CRATER_WIDE auto CACHE STRING "Backend of the pair loop's wide type: auto, scalar, avx2, avx512")
set_property(CACHE CRATER_WIDE PROPERTY STRINGS auto scalar avx2 avx512)
if(NOT CRATER_WIDE MATCHES "^(auto|scalar|avx2|avx512)$")
  message(FATAL_ERROR "CRATER_WIDE=${CRATER_WIDE}: not one of auto, scalar, avx2, avx512")
elseif(NOT CRATER_WIDE STREQUAL "auto")
  string(TOUPPER "${CRATER_WIDE}" wide_upper)
  add_compile_definitions(CRATER_WIDE_${wide_upper})
endif()

# Deliberate faults for scripts/mutations.sh, which shows that the validation tests catch
# each one; empty (the default) builds the real engine. A name adds the definition
# CRATER_MUTATION_<NAME> to every target; the sources it touches say what it breaks.
set(CRATER_MUTATIONS restitution_2pct model_no_clip no_clip wrong_mu cap_swapped)
set(CRATER_MUTATION "" CACHE STRING "A deliberate fault (${CRATER_MUTATIONS}); empty: none")
if(CRATER_MUTATION)
  if(NOT CRATER_MUTATION IN_LIST CRATER_MUTATIONS)
    message(FATAL_ERROR "CRATER_MUTATION=${CRATER_MUTATION}: not one of ${CRATER_MUTATIONS}")
  endif()
  string(TOUPPER "${CRATER_MUTATION}" mutation_upper)
  add_compile_definitions(CRATER_MUTATION_${mutation_upper})
  message(WARNING "CRATER_MUTATION=${CRATER_MUTATION}: this build is deliberately wrong")
endif()

# Floating-point flags that change no result: no errno from sqrt and no trapping FP
# exceptions let the pair kernel's selects be if-converted and vectorised; -ffp-contract=off
# keeps a*b+c two roundings on machines with FMA, so a run gives the same bits with and
# without -march=native.
add_compile_options(-fno-math-errno -fno-trapping-math -ffp-contract=off)
# Every function starts on a 64-byte line, so where a hot loop falls against the cache lines
# depends on its own function only, not on the size of the code linked before it: an
# unrelated change elsewhere then cannot move the threaded pair loop across a line and slow
# it down. Changes no result.
add_compile_options(-falign-functions=64)
if(CRATER_NATIVE)
  add_compile_options(-march=native)
  # GCC's tuning for Intel's AVX-512 cores prefers 256-bit vectors, and then leaves the pair
  # kernel at 2 doubles a vector; with 512-bit vectors preferred it takes 8, which is measurably faster on
  # the reference problem (see bench/RESULTS.md). A preference only: a machine without
  # AVX-512 keeps its widest vectors. Changes no result (the operations are per lane).
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-mprefer-vector-width=512 CRATER_HAS_PREFER_512)
  if(CRATER_HAS_PREFER_512)
    add_compile_options(-mprefer-vector-width=512)
    # Except the pass over the bodies: its loop reads the 32-byte contact sums of each body,
    # and with 512-bit vectors GCC takes them apart by 512-bit permutes, which cores that
    # run 512-bit operations as two 256-bit halves pay twice; 256-bit vectors fit the sums
    # and are measurably faster on the reference problem. Changes no result.
    set_source_files_properties(src/core/world_motion.cpp PROPERTIES COMPILE_OPTIONS -mprefer-vector-width=256)
  endif()
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)  # header-only: Boost.Align's cache-line allocator
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenMP)  # optional: without it, --threads N runs serially (the same results)

add_library(crater_warnings INTERFACE)
target_compile_options(crater_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion)

# One library per layer; core depends on nothing of ours. Sources are listed by folder so that
# a file added to a layer joins it without editing this file.
# The layers are position-independent so that the Python module (a shared object) links the
# very libraries the program links; -fno-semantic-interposition lets GCC inline a layer's
# global functions into each other as it does in position-independent executable code.
function(crater_layer name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${dir}/*.cpp)
  add_library(${name} STATIC ${sources})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${name} PRIVATE -fno-semantic-interposition)
  target_include_directories(${name} PUBLIC ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(${name} PUBLIC ${ARGN} PRIVATE crater_warnings)
endfunction()

crater_layer(crater_core core Eigen3::Eigen Boost::headers)
if(OpenMP_CXX_FOUND)
  target_link_libraries(crater_core PRIVATE OpenMP::OpenMP_CXX)
endif()
crater_layer(crater_scene scene crater_core yaml-cpp)
if(CRATER_BUILD_FUZZ)  # scripts/fuzz.sh: nothing else is needed
  add_subdirectory(tests/fuzz)
  return()
endif()
crater_layer(crater_bed bed crater_core crater_io crater_analysis)
crater_layer(crater_io io crater_core nlohmann_json::nlohmann_json)
crater_layer(crater_analysis analysis crater_core)
# The radical tessellation of the structure measures (analysis/radical_tessellation.cpp) is
# CGAL's regular triangulation, header-only; only that file includes CGAL.
find_package(CGAL REQUIRED)
target_link_libraries(crater_analysis PRIVATE CGAL::CGAL)
crater_layer(crater_run run crater_scene crater_bed crater_io crater_analysis crater_core)
target_compile_definitions(crater_run PRIVATE CRATER_VERSION="${PROJECT_VERSION}")
crater_layer(crater_study study crater_run crater_scene crater_bed crater_io crater_analysis crater_core)
target_compile_definitions(crater_study PRIVATE CRATER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
crater_layer(crater_sweep sweep crater_run crater_scene crater_bed crater_io crater_core Threads::Threads)
target_compile_definitions(crater_sweep PRIVATE CRATER_SCRIPTS_DIR="${CMAKE_SOURCE_DIR}/scripts")
# The instruments of `crater bench` (the reference problem resized, thread pinning, interleaved
# cases): only the bench command and its tests link them.
crater_layer(crater_bench bench crater_run crater_scene crater_bed crater_io crater_core)
if(OpenMP_CXX_FOUND)
  target_link_libraries(crater_bench PRIVATE OpenMP::OpenMP_CXX)
endif()
# Optional: sweeps over MPI ranks (mpirun -np N crater sweep ...), when MPI is installed.
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  crater_layer(crater_mpi mpi crater_sweep MPI::MPI_CXX)
endif()

if(CRATER_WITH_RENDER)
  include(cmake/render.cmake OPTIONAL RESULT_VARIABLE crater_render_cmake)
endif()
if(TARGET crater_render)
  include(cmake/view.cmake OPTIONAL)
endif()
if(CRATER_WITH_PYTHON)
  include(cmake/python.cmake)
endif()

file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/app/*.cpp)
add_executable(crater ${app_sources})
target_link_libraries(crater PRIVATE crater_bench crater_run crater_scene crater_bed crater_io crater_analysis
                      crater_core Threads::Threads crater_warnings)
target_compile_definitions(crater PRIVATE CRATER_VERSION="${PROJECT_VERSION}"
                           CRATER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(crater PRIVATE crater_study)
target_link_libraries(crater PRIVATE crater_sweep)
if(TARGET crater_mpi)
  target_link_libraries(crater PRIVATE crater_mpi)
  target_compile_definitions(crater PRIVATE CRATER_HAVE_MPI=1)
endif()
if(TARGET crater_render)
  target_link_libraries(crater PRIVATE crater_render)
  target_compile_definitions(crater PRIVATE CRATER_HAVE_RENDER=1)
endif()
if(TARGET crater_view)
  target_link_libraries(crater PRIVATE crater_view)
  target_compile_definitions(crater PRIVATE CRATER_HAVE_VIEW=1)
endif()
set_target_properties(crater PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

if(CRATER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CRATER_BUILD_BENCH)
  add_subdirectory(bench)
endif()
