file(GLOB_RECURSE core_sources CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/util/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/math/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/groundtruth/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/vk/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/params/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/capture/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/refract/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/impostor/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/intersect/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/reflect/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/metrics/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/store/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/precision/*.cpp)
file(GLOB_RECURSE camera_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/cameras/*.cpp)

# The code version runs record and resume by (util/build_info.h): a hash of the sources the
# library, its cameras and its shaders are built from, taken when one of them changes.
file(GLOB_RECURSE stamped_sources CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h
  ${CMAKE_SOURCE_DIR}/cameras/*.cpp ${CMAKE_SOURCE_DIR}/cameras/*.h
  ${CMAKE_SOURCE_DIR}/shaders/*.glsl ${CMAKE_SOURCE_DIR}/shaders/*.comp
  ${CMAKE_SOURCE_DIR}/shaders/*.vert ${CMAKE_SOURCE_DIR}/shaders/*.frag
  ${CMAKE_SOURCE_DIR}/shaders/*.h)
string(REPLACE ";" "\n" stamped_list "${stamped_sources}")
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/stamped_sources.txt
     CONTENT "${stamped_list}\n")
set(source_stamp ${CMAKE_CURRENT_BINARY_DIR}/generated/source_stamp.cpp)
add_custom_command(
  OUTPUT ${source_stamp}
  COMMAND ${CMAKE_COMMAND} -DLIST=${CMAKE_CURRENT_BINARY_DIR}/generated/stamped_sources.txt
          -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${source_stamp}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/util/source_stamp.cmake
  DEPENDS ${stamped_sources} ${CMAKE_CURRENT_SOURCE_DIR}/util/source_stamp.cmake
  COMMENT "Stamping the code version")

add_library(occam_core STATIC ${core_sources} ${camera_sources} ${source_stamp})
# shaders/: the texts the C++ includes as well (device_dialect.h) find their own includes there.
target_include_directories(occam_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}
                                             ${CMAKE_SOURCE_DIR}/shaders)
target_compile_definitions(occam_core PRIVATE OCCAM_VERSION="${PROJECT_VERSION}")
target_link_libraries(occam_core
  PUBLIC Vulkan::Vulkan glm::glm fmt::fmt
  PRIVATE embree TBB::tbb OpenEXR::OpenEXR PNG::PNG assimp::assimp tomlplusplus::tomlplusplus
          nlohmann_json::nlohmann_json Eigen3::Eigen Threads::Threads md4c::md4c-html md4c::md4c)
add_dependencies(occam_core occam_shaders occam_runtime_files)

# The experiment pipeline, one library per room of core/experiment/, each linking only the rooms
# below it: spec <- plan <- run <- report <- score (docs/architecture.md; tests/layering_check.py
# fails on an include against that direction). occam_core is below every room.
function(occam_experiment_room room)
  file(GLOB room_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/experiment/${room}/*.cpp)
  add_library(occam_experiment_${room} STATIC ${room_sources})
  target_link_libraries(occam_experiment_${room} PUBLIC occam_core ${ARGN}
                                                 PRIVATE nlohmann_json::nlohmann_json)
endfunction()
occam_experiment_room(spec)
target_link_libraries(occam_experiment_spec PRIVATE tomlplusplus::tomlplusplus)
occam_experiment_room(plan occam_experiment_spec)
occam_experiment_room(run occam_experiment_plan)
target_link_libraries(occam_experiment_run PRIVATE TBB::tbb OpenEXR::OpenEXR assimp::assimp)
target_compile_definitions(occam_experiment_run PRIVATE OCCAM_VERSION="${PROJECT_VERSION}")
occam_experiment_room(report occam_experiment_run)
occam_experiment_room(score occam_experiment_report)

# What calls the rooms from outside: the jobs of `occam compare` and `occam render` ([metrics]
# lengths of the spec), and the SLURM side of `occam submit` and `status` (plans and shards).
file(GLOB job_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/jobs/*.cpp)
add_library(occam_jobs STATIC ${job_sources})
target_link_libraries(occam_jobs PUBLIC occam_experiment_spec PRIVATE nlohmann_json::nlohmann_json)
file(GLOB cluster_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cluster/*.cpp)
add_library(occam_cluster STATIC ${cluster_sources})
target_link_libraries(occam_cluster PUBLIC occam_experiment_plan
                                    PRIVATE nlohmann_json::nlohmann_json)

# Everything the occam executable and the tests link.
add_library(occam_engine INTERFACE)
target_link_libraries(occam_engine INTERFACE occam_experiment_score occam_experiment_report
                                             occam_experiment_run occam_experiment_plan
                                             occam_experiment_spec occam_jobs occam_cluster)
