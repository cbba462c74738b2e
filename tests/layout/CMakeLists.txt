# The host/device layouts against the SPIR-V's own reflection: a program of its own, since it
# needs spirv-cross and the compiled kernels but no Vulkan device. It builds the test-only
# cameras too, to check the blocks they write.
find_program(SPIRV_CROSS spirv-cross REQUIRED)
add_executable(occam_layout_test device_layout_test.cpp)
target_include_directories(occam_layout_test PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(occam_layout_test PRIVATE occam_core GTest::gtest_main
                                                nlohmann_json::nlohmann_json)
target_compile_definitions(occam_layout_test PRIVATE OCCAM_SPIRV_DIR="${OCCAM_SPIRV_DIR}"
                                                     OCCAM_SPIRV_CROSS="${SPIRV_CROSS}")
add_dependencies(occam_layout_test occam_shaders)
gtest_discover_tests(occam_layout_test DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 120)
