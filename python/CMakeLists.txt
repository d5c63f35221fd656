# The povbench Python module (docs/python.md), pybind11 from Debian's
# pybind11-dev, for Debian's /usr/bin/python3:
#  - the bindings (an object library) once, linked into
#  - the extension module _povbench, laid out with the package's Python
#    half in build/python/povbench, so PYTHONPATH=build/python imports
#    povbench straight after scripts/build;
#  - the CLI's bridge, libpovbench_python_bridge.so beside the povbench
#    binary: an embedded interpreter the CLI loads with dlopen only when a
#    Python planner is asked for (the binary never links libpython).
# Off, with a note, when pybind11 or Python's headers are missing, and in
# sanitizer and fuzz builds.
if(POVBENCH_SANITIZE OR POVBENCH_FUZZ)
  # An instrumented module cannot load into the uninstrumented python3.
  message(STATUS "povbench: no Python module in sanitizer or fuzz builds")
  return()
endif()
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH
  "The interpreter the povbench module is built for")
find_package(Python3 COMPONENTS Interpreter Development)
find_package(pybind11 CONFIG)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "povbench: no Python module (needs python3-dev and "
                 "pybind11-dev; scripts/setup installs them)")
  return()
endif()

add_library(povbench_python_bindings OBJECT
  bind_all.cc
  bind_env.cc
  bind_outcomes.cc
  bind_report.cc
  bind_run.cc
  bind_stats.cc
  env_core.cc
  py_observation.cc
  python_planner.cc
  vector_env.cc)
target_include_directories(povbench_python_bindings PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(povbench_python_bindings PUBLIC pybind11::headers
  Python3::Module povbench_app)
set_target_properties(povbench_python_bindings PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

set(POVBENCH_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/povbench)
pybind11_add_module(povbench_python MODULE NO_EXTRAS extension_module.cc)
target_link_libraries(povbench_python PRIVATE povbench_python_bindings)
set_target_properties(povbench_python PROPERTIES
  OUTPUT_NAME _povbench
  LIBRARY_OUTPUT_DIRECTORY ${POVBENCH_PYTHON_DIR})

add_library(povbench_python_bridge SHARED bridge.cc)
target_link_libraries(povbench_python_bridge PRIVATE povbench_python_bindings
  pybind11::embed ${CMAKE_DL_LIBS})
set_target_properties(povbench_python_bridge PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The pure-Python half, copied beside the compiled one at every build.
file(GLOB POVBENCH_PYTHON_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/povbench/*.py)
foreach(source ${POVBENCH_PYTHON_SOURCES})
  get_filename_component(name ${source} NAME)
  list(APPEND POVBENCH_PYTHON_COPIES ${POVBENCH_PYTHON_DIR}/${name})
  add_custom_command(OUTPUT ${POVBENCH_PYTHON_DIR}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source}
            ${POVBENCH_PYTHON_DIR}/${name}
    DEPENDS ${source})
endforeach()
add_custom_target(povbench_python_package ALL
  DEPENDS ${POVBENCH_PYTHON_COPIES})
add_dependencies(povbench_python povbench_python_package)
add_dependencies(povbench_python_bridge povbench_python_package)
set(POVBENCH_PYTHON_MODULE ON PARENT_SCOPE)
