find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/cameras/*.cpp)
add_executable(occam_tests ${test_sources} support/gpu.cpp support/camera_kernel.cpp)
target_include_directories(occam_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(occam_tests PRIVATE occam_engine GTest::gtest_main TBB::tbb)
target_compile_definitions(occam_tests PRIVATE OCCAM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(occam_tests DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 300)

add_subdirectory(cli)
add_subdirectory(layout)
add_subdirectory(slurm)

# The code version runs resume by is the built sources' hash (core/util/source_stamp.cmake).
add_test(NAME build.source_stamp
         COMMAND ${CMAKE_COMMAND} -DLIST=${CMAKE_BINARY_DIR}/core/generated/stamped_sources.txt
                 -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                 -DSTAMP=${CMAKE_BINARY_DIR}/core/generated/source_stamp.cpp
                 -DSCRIPT=${CMAKE_SOURCE_DIR}/core/util/source_stamp.cmake
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/source_stamp
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/build/source_stamp_test.cmake)

# The C++ follows the committed .clang-format.
add_test(NAME build.clang_format COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_format.sh)
# A camera's registry entry is one line of its own (cameras/registry.cpp).
add_test(NAME build.registry_one_per_line
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/registry_one_per_line.sh)

# README.md's descriptor table lists every descriptor of experiments/ and names only real ones.
add_test(NAME docs.readme_descriptors
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/readme_descriptors.py ${CMAKE_SOURCE_DIR})

# metrics.json against an independent numpy recomputation from the points' own per-ray files.
add_test(NAME metrics.crosscheck
         COMMAND sh -c "'$<TARGET_FILE:occam>' run '${CMAKE_CURRENT_SOURCE_DIR}/data/same_reference.toml' --results '${CMAKE_CURRENT_BINARY_DIR}/crosscheck' --force && /usr/bin/python3 '${CMAKE_CURRENT_SOURCE_DIR}/metrics_crosscheck.py' '${CMAKE_CURRENT_BINARY_DIR}/crosscheck/same_reference'")
set_tests_properties(metrics.crosscheck PROPERTIES TIMEOUT 300)

# The rooms of core/experiment/ include one way, spec <- plan <- run <- report <- score, and
# occam_core none of them (docs/architecture.md).
add_test(NAME build.experiment_layering
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layering_check.py ${CMAKE_SOURCE_DIR})

# The Python module's tests (pytest) and its example, against the build tree's package.
if(TARGET _occam)
  set(python_env "PYTHONPATH=${OCCAM_PYTHONPATH}" "OCCAM_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
                 "OCCAM_BINARY=$<TARGET_FILE:occam>")
  add_test(NAME python.pytest
           COMMAND ${OCCAM_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python
                   --basetemp=${CMAKE_CURRENT_BINARY_DIR}/pytest)
  add_test(NAME python.example
           COMMAND ${OCCAM_PYTHON} ${CMAKE_SOURCE_DIR}/experiments/python_example.py
                   --out ${CMAKE_CURRENT_BINARY_DIR}/python_example/coverage.png)
  set_tests_properties(python.pytest python.example PROPERTIES ENVIRONMENT "${python_env}"
                       TIMEOUT 600)
endif()
