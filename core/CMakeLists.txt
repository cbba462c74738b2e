file(GLOB_RECURSE core_sources CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/util/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/math/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/groundtruth/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/vk/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/params/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/capture/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/impostor/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/intersect/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/reflect/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/metrics/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/experiment/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cluster/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/precision/*.cpp)
file(GLOB_RECURSE camera_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/cameras/*.cpp)

add_library(occam_core STATIC ${core_sources} ${camera_sources})
target_include_directories(occam_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR})
target_compile_definitions(occam_core
  PRIVATE OCCAM_SPIRV_BUILD_DIR="${OCCAM_SPIRV_DIR}" OCCAM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
          OCCAM_VERSION="${PROJECT_VERSION}")
target_link_libraries(occam_core
  PUBLIC Vulkan::Vulkan glm::glm fmt::fmt
  PRIVATE embree TBB::tbb OpenEXR::OpenEXR PNG::PNG assimp::assimp tomlplusplus::tomlplusplus
          nlohmann_json::nlohmann_json Eigen3::Eigen Threads::Threads)
add_dependencies(occam_core occam_shaders)
