# Benchmarks print figures; they are never part of the test suite's pass/fail.
find_package(benchmark REQUIRED)

set(bench_layers crater_run crater_scene crater_bed crater_io crater_analysis crater_core)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/core_bench.cpp)
  add_executable(core_bench core_bench.cpp)
  target_link_libraries(core_bench PRIVATE ${bench_layers} benchmark::benchmark crater_warnings)
endif()
if(TARGET crater_render AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render_bench.cpp)
  add_executable(render_bench render_bench.cpp)
  target_link_libraries(render_bench PRIVATE crater_render ${bench_layers} benchmark::benchmark)
endif()
if(TARGET crater_view AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/view_bench.cpp)
  add_executable(view_bench view_bench.cpp)
  target_link_libraries(view_bench PRIVATE crater_view PkgConfig::CRATER_HTTPLIB ${bench_layers}
                        benchmark::benchmark)
endif()
# A reading of the machine, not of Crater: how far apart its first two CPUs are.
find_package(Threads REQUIRED)
add_executable(vcpu_probe vcpu_probe.cpp)
target_link_libraries(vcpu_probe PRIVATE Threads::Threads crater_warnings)
