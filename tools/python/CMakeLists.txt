# The Python module `cecbs`: the package folder cecbs/ (pure Python: the public
# names and the matplotlib drawing) around the extension cecbs._cecbs, which
# binds the library's own readers, writers, solver path and validator.
# In the build tree the package is ${PROJECT_BINARY_DIR}/python/cecbs, so
# PYTHONPATH=${PROJECT_BINARY_DIR}/python imports it (the pytest test does).
set(cecbs_python_dir ${PROJECT_BINARY_DIR}/python/cecbs)
set_property(GLOBAL PROPERTY CECBS_PYTHON_PATH ${PROJECT_BINARY_DIR}/python)

file(GLOB binding_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no link-time optimization: the libraries the module links are not built
# for it, so it would only slow the link of the binding files.
pybind11_add_module(_cecbs NO_EXTRAS ${binding_sources})
target_link_libraries(_cecbs PRIVATE cecbs_tools)
# The bindings check outputs as the commands do (tools/src/output_check.hpp).
target_include_directories(_cecbs PRIVATE ${PROJECT_SOURCE_DIR}/tools/src)
set_target_properties(_cecbs PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${cecbs_python_dir})
cecbs_warnings(_cecbs)

file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cecbs/*.py)
foreach(file ${package_files})
  get_filename_component(name ${file} NAME)
  configure_file(${file} ${cecbs_python_dir}/${name} COPYONLY)
endforeach()

# Installed where the interpreter looks for packages: its platlib (on Debian
# /usr/local/lib/python3.X/dist-packages), relative to the install prefix when it
# lies under it, else lib/python3.X/site-packages under the prefix (then put that
# folder on PYTHONPATH).
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
  OUTPUT_VARIABLE python_platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
set(python_install_dir lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages)
cmake_path(IS_PREFIX CMAKE_INSTALL_PREFIX "${python_platlib}" NORMALIZE platlib_under_prefix)
if(platlib_under_prefix)
  cmake_path(RELATIVE_PATH python_platlib BASE_DIRECTORY ${CMAKE_INSTALL_PREFIX} OUTPUT_VARIABLE python_install_dir)
endif()
set(CECBS_PYTHON_INSTALL_DIR ${python_install_dir} CACHE STRING
  "Where cmake --install puts the Python package, relative to the prefix")
install(TARGETS _cecbs LIBRARY DESTINATION ${CECBS_PYTHON_INSTALL_DIR}/cecbs)
install(FILES ${package_files} DESTINATION ${CECBS_PYTHON_INSTALL_DIR}/cecbs)
