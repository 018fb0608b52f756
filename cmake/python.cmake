# The Python module `crater` (src/python/, docs/python.md): a pybind11 extension `_crater`
# beside the pure-Python package files, laid out in ${CMAKE_BINARY_DIR}/python/crater so that
#   PYTHONPATH=build/python python3 -c 'import crater'
# imports it from the build tree, and installed by `cmake --install build --prefix P` into
# P/${CRATER_PYTHON_INSTALL_DIR}/crater.
#
# Included by the top-level CMakeLists.txt when CRATER_WITH_PYTHON is ON. Sets
# CRATER_PYTHON_MISSING to the reason when the module cannot be built (no pybind11, or a
# Python without numpy), so tests/CMakeLists.txt registers python.not_built instead.
#
# The module links the program's own layer libraries, which CMakeLists.txt builds
# position-independent for it.

# The Python the module is built for: Debian's (python3-numpy, python3-pytest are its
# packages), not whatever python3 comes first on PATH.
if(EXISTS /usr/bin/python3)
  set(crater_default_python /usr/bin/python3)
else()
  find_program(crater_default_python python3)
endif()
set(CRATER_PYTHON "${crater_default_python}" CACHE FILEPATH "The Python the crater module is built for")

set(CRATER_PYTHON_MISSING "")
execute_process(COMMAND "${CRATER_PYTHON}" -c "import numpy"
                RESULT_VARIABLE crater_numpy_status OUTPUT_QUIET ERROR_QUIET)
if(NOT crater_numpy_status EQUAL 0)
  set(CRATER_PYTHON_MISSING "${CRATER_PYTHON} cannot import numpy (Debian's python3-numpy)")
  return()
endif()
set(PYTHON_EXECUTABLE "${CRATER_PYTHON}")
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  set(CRATER_PYTHON_MISSING "pybind11 was not found (Debian's pybind11-dev, python3-dev)")
  return()
endif()

set(crater_python_layers crater_core crater_scene crater_io crater_analysis crater_bed crater_run)
if(TARGET crater_render)
  list(APPEND crater_python_layers crater_render)
endif()

set(crater_python_dir ${CMAKE_BINARY_DIR}/python/crater)
file(GLOB crater_python_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/python/*.cpp)
pybind11_add_module(crater_python MODULE ${crater_python_sources})
set_target_properties(crater_python PROPERTIES OUTPUT_NAME _crater
                      LIBRARY_OUTPUT_DIRECTORY ${crater_python_dir})
target_include_directories(crater_python PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(crater_python PRIVATE ${crater_python_layers} crater_warnings)
target_compile_definitions(crater_python PRIVATE CRATER_VERSION="${PROJECT_VERSION}")
if(TARGET crater_render)
  target_compile_definitions(crater_python PRIVATE CRATER_HAVE_RENDER=1)
endif()

# The pure-Python files, copied beside the extension at every build.
file(GLOB crater_python_files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/python/crater/*.py)
set(crater_python_copies "")
foreach(file IN LISTS crater_python_files)
  get_filename_component(name ${file} NAME)
  add_custom_command(OUTPUT ${crater_python_dir}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${file} ${crater_python_dir}/${name}
                     DEPENDS ${file} COMMENT "Copying crater/${name}")
  list(APPEND crater_python_copies ${crater_python_dir}/${name})
endforeach()
add_custom_target(crater_python_files ALL DEPENDS ${crater_python_copies})
add_dependencies(crater_python crater_python_files)

execute_process(COMMAND "${CRATER_PYTHON}" -c
                "import sys; print(f'lib/python{sys.version_info[0]}.{sys.version_info[1]}/site-packages')"
                OUTPUT_VARIABLE crater_site_packages OUTPUT_STRIP_TRAILING_WHITESPACE)
set(CRATER_PYTHON_INSTALL_DIR "${crater_site_packages}" CACHE STRING
    "Where `cmake --install` puts the crater package, under the prefix")
install(TARGETS crater_python LIBRARY DESTINATION ${CRATER_PYTHON_INSTALL_DIR}/crater)
install(FILES ${crater_python_files} DESTINATION ${CRATER_PYTHON_INSTALL_DIR}/crater)
