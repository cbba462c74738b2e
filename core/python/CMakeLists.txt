# The Python module `occam` (docs/python.md): the package folder occam/ with its compiled part
# _occam, laid out in <build>/python so that PYTHONPATH=<build>/python imports it from the build
# tree; `cmake --install` puts the same package into <prefix>/lib/python3/dist-packages.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)  # Debian's, whose numpy the module is built against
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 2.10 CONFIG REQUIRED)

# For the tests: the interpreter the module is built for, and the folder PYTHONPATH names.
set(OCCAM_PYTHON ${Python_EXECUTABLE} PARENT_SCOPE)
set(OCCAM_PYTHONPATH ${CMAKE_BINARY_DIR}/python PARENT_SCOPE)
set(package_dir ${CMAKE_BINARY_DIR}/python/occam)

# NO_EXTRAS: no link-time optimization, whose serial link of the whole library costs minutes.
pybind11_add_module(_occam MODULE NO_EXTRAS module.cpp python_keys.cpp python_errors.cpp python_scene.cpp
                    python_impostor.cpp python_answers.cpp python_run.cpp)
target_link_libraries(_occam PRIVATE occam_experiment_run nlohmann_json::nlohmann_json)
set_target_properties(_occam PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})
add_dependencies(_occam occam_shaders occam_runtime_files)

# The package's Python files, linked into the build tree so an edit is seen without a rebuild,
# and where to find the run-time data folder (core/util/runtime_files.h) from each tree.
set(package_files __init__.py __init__.pyi py.typed tables.py progress.py)
set(link_commands "")
foreach(file ${package_files})
  list(APPEND link_commands COMMAND ${CMAKE_COMMAND} -E create_symlink
       ${CMAKE_CURRENT_SOURCE_DIR}/occam/${file} ${package_dir}/${file})
endforeach()
add_custom_target(occam_python_files ALL ${link_commands} VERBATIM)
add_dependencies(_occam occam_python_files)
set(OCCAM_PYTHON_DATA_DIR ${OCCAM_DATA_BUILD_DIR})
configure_file(data_dir.py.in ${package_dir}/_data_dir.py @ONLY)
set(OCCAM_PYTHON_DATA_DIR ../../../../${OCCAM_DATA_INSTALL_DIR})
configure_file(data_dir.py.in ${CMAKE_CURRENT_BINARY_DIR}/install/_data_dir.py @ONLY)

set(install_dir lib/python3/dist-packages/occam)
install(TARGETS _occam LIBRARY DESTINATION ${install_dir})
list(TRANSFORM package_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/occam/)
install(FILES ${package_files} ${CMAKE_CURRENT_BINARY_DIR}/install/_data_dir.py
        DESTINATION ${install_dir})
