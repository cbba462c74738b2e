# Programs that walk data sets and print counts (experiments/*.sh run them); not tests.
add_executable(model_walk model_walk.cpp)
target_link_libraries(model_walk PRIVATE occam_core)
add_dependencies(model_walk occam_shaders)
add_executable(tessellation_error tessellation_error.cpp)
target_link_libraries(tessellation_error PRIVATE occam_core)
add_executable(precision precision.cpp)
target_link_libraries(precision PRIVATE occam_core)
