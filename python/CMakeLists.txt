# The Python module `lookout` (README, "Python"): the compiled part _lookout
# (pybind11) and the pure-Python package around it, both laid out in
# build/python/lookout/ so that PYTHONPATH=build/python finds them, and
# installed into LOOKOUT_PYTHON_INSTALL_DIR under the prefix:
# lib/python3.X/dist-packages, X the minor version the module is built for
# (its file name says so too), which Debian's python3 reads under /usr/local
# (the default prefix) and /usr alike.
set(LOOKOUT_PYTHON_INSTALL_DIR lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages
    CACHE PATH "Where cmake --install puts the Python package lookout (relative to the prefix)")
set(package_dir ${PROJECT_BINARY_DIR}/python/lookout)

# NO_EXTRAS: no link-time optimisation (a second, serial compile of the
# module for little gain) and no stripping.
pybind11_add_module(lookout_python MODULE NO_EXTRAS
  lookout_module.cpp
  observation.cpp
  python_planner.cpp
  run_bindings.cpp
  env_bindings.cpp)
target_link_libraries(lookout_python PRIVATE lookout::experiments lookout::scenarios)
set_target_properties(lookout_python PROPERTIES
  OUTPUT_NAME _lookout
  LIBRARY_OUTPUT_DIRECTORY ${package_dir})

# The pure-Python files, copied at configure time (an edit reconfigures).
file(GLOB package_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lookout/*.py)
foreach(source ${package_sources})
  get_filename_component(name ${source} NAME)
  configure_file(${source} ${package_dir}/${name} COPYONLY)
endforeach()

install(TARGETS lookout_python LIBRARY DESTINATION ${LOOKOUT_PYTHON_INSTALL_DIR}/lookout)
install(FILES ${package_sources} DESTINATION ${LOOKOUT_PYTHON_INSTALL_DIR}/lookout)
