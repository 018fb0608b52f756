find_package(GTest REQUIRED)
include(GoogleTest)

# One GoogleTest program per test family (tests/<family>/*.cpp); ctest sees every TEST.
function(crater_test_family family)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${family}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${family}_tests ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/support/test_support.cpp
                 ${CMAKE_CURRENT_SOURCE_DIR}/support/readable_test_names.cpp)
  target_include_directories(${family}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${family}_tests PRIVATE ${ARGN} GTest::gtest_main crater_warnings)
  if(OpenMP_CXX_FOUND)  # tests of the threaded paths' own templates (parallel_chunks.hpp)
    target_link_libraries(${family}_tests PRIVATE OpenMP::OpenMP_CXX)
  endif()
  target_compile_definitions(${family}_tests PRIVATE
    CRATER_SOURCE_DIR="${CMAKE_SOURCE_DIR}" CRATER_BINARY="$<TARGET_FILE:crater>")
  add_dependencies(${family}_tests crater)
  # OMP_WAIT_POLICY: threads that sleep at a barrier, not spin: the tests share 2 cores.
  # CRATER_UNDER_CTEST: marks a suite run, in which the golden tests refuse
  # CRATER_UPDATE_GOLDEN=1 (golden/golden_compare.hpp). DISCOVERY_TIMEOUT is an option of
  # gtest_discover_tests, not a test property: written after PROPERTIES it ended them, and
  # the ENVIRONMENT after it was dropped without a word.
  gtest_discover_tests(${family}_tests WORKING_DIRECTORY ${CMAKE_BINARY_DIR} DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 600
                       # One variable each: gtest_discover_tests splits a list value into
                       # separate arguments of set_tests_properties.
                       ENVIRONMENT OMP_WAIT_POLICY=passive
                       ENVIRONMENT_MODIFICATION CRATER_UNDER_CTEST=set:1)
endfunction()

set(all_layers crater_sweep crater_bench crater_run crater_scene crater_bed crater_io crater_analysis crater_core)
list(PREPEND all_layers crater_study)
crater_test_family(unit ${all_layers})
crater_test_family(validation ${all_layers})
crater_test_family(regression ${all_layers})
# Crater against Debian's LAMMPS (lmp): skipped where lmp is absent, except under CI=true.
crater_test_family(lammps ${all_layers})
if(TARGET crater_mpi)
  target_compile_definitions(regression_tests PRIVATE CRATER_HAVE_MPI=1)
elseif(CMAKE_DISABLE_FIND_PACKAGE_MPI)  # on purpose: the MPI test skips even under CI=true
  target_compile_definitions(regression_tests PRIVATE CRATER_MPI_SWITCHED_OFF=1)
endif()

# A family this build leaves out is still a ctest test, `<family>.not_built`: it reports as
# skipped, saying why (support/family_not_built.sh). Mode `required`: scripts/setup.sh
# installs what the family needs, so under CI=true the stand-in fails instead; `optional`:
# the family was switched off on purpose (scripts/sanitize.sh builds without the renderer).
function(crater_family_not_built family mode reason)
  add_test(NAME ${family}.not_built
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/support/family_not_built.sh ${family} ${mode} "${reason}")
  set_tests_properties(${family}.not_built PROPERTIES SKIP_RETURN_CODE 77)
endfunction()
if(NOT CRATER_WITH_RENDER)
  set(crater_no_render optional "the renderer is switched off (CRATER_WITH_RENDER=OFF)")
else()
  set(crater_no_render required "the renderer was not configured (cmake/render.cmake: OSMesa, libpng, FreeType, FFmpeg)")
endif()
if(TARGET crater_render)
  set(crater_no_view required "cpp-httplib was not found (Debian's libcpp-httplib-dev)")
else()
  set(crater_no_view ${crater_no_render})
endif()

if(TARGET crater_render)
  crater_test_family(golden crater_render ${all_layers})
else()
  crater_family_not_built(golden ${crater_no_render})
endif()
if(TARGET crater_view)
  crater_test_family(view crater_view PkgConfig::CRATER_HTTPLIB ${all_layers})
  # The page in a real browser (Debian's chromium through Playwright): tests/browser/. The
  # script exits 77 (skipped) where it cannot install chromium and Playwright, except under
  # CI=true, where that fails.
  add_test(NAME browser.viewer
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/run_browser_test.sh
                   $<TARGET_FILE:crater> ${CMAKE_BINARY_DIR}/browser_test)
  set_tests_properties(browser.viewer PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77
                       ENVIRONMENT CRATER_UNDER_CTEST=1)
else()
  crater_family_not_built(view ${crater_no_view})
  crater_family_not_built(browser ${crater_no_view})
endif()

# The sweep statistics of scripts/sweep_stats.py, plot_sweep.py, penetration_outcome.py and
# compare_sweeps.py, and scripts/bed_displacement.py,
# by pytest (tests/python/):
# skipped (exit 77) where pytest is missing, failed then under CI=true.
add_test(NAME python.sweep_stats
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python/run_pytest.sh test_sweep_stats.py test_penetration_outcome.py test_compare_sweeps.py
                 test_bed_displacement.py)
set_tests_properties(python.sweep_stats PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)

# The Python module crater (cmake/python.cmake) by pytest, imported from build/python, against
# the crater program: tests/python/test_crater_*.py and the examples.
if(TARGET crater_python)
  add_test(NAME python.module
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python/run_pytest.sh
                   test_crater_scene.py test_crater_world.py test_crater_bed_preparation.py
                   test_crater_runs.py)
  set_tests_properties(python.module PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77
                       ENVIRONMENT "CRATER_PYTHON=${CRATER_PYTHON};CRATER_PYTHON_DIR=${CMAKE_BINARY_DIR}/python;CRATER_BINARY=$<TARGET_FILE:crater>;OMP_WAIT_POLICY=passive")
elseif(NOT CRATER_WITH_PYTHON)
  crater_family_not_built(python optional "the Python module is switched off (CRATER_WITH_PYTHON=OFF)")
else()
  crater_family_not_built(python required "${CRATER_PYTHON_MISSING}")
endif()
