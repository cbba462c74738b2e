# Every camera under shaders/cameras gets one SPIR-V per camera-dependent kernel: adding
# cameras/<name>.glsl is all this file needs.
file(GLOB camera_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cameras/*.glsl)
set(OCCAM_CAMERA_SHADERS "")
foreach(path ${camera_sources})
  get_filename_component(camera ${path} NAME_WE)
  list(APPEND OCCAM_CAMERA_SHADERS ${camera})
endforeach()
set(OCCAM_CAMERA_SHADERS ${OCCAM_CAMERA_SHADERS} PARENT_SCOPE)

set(camera_kernels capture.vert capture.frag intersect.comp)
foreach(camera ${OCCAM_CAMERA_SHADERS})
  foreach(kernel ${camera_kernels})
    occam_add_shader(${kernel} NAME ${kernel} CAMERA ${camera} INSTALL)
  endforeach()
  occam_add_shader(../tests/shaders/camera_contract.comp NAME camera_contract.comp CAMERA ${camera})
endforeach()
occam_add_shader(envmap.comp NAME envmap.comp INSTALL)

# Test-only cameras (tests/cameras/, GLSL in tests/shaders/cameras/) get the kernels their
# suites run: raster capture and the contract.
if(OCCAM_BUILD_TESTS)
  file(GLOB test_camera_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/shaders/cameras/*.glsl)
  foreach(path ${test_camera_sources})
    get_filename_component(camera ${path} NAME_WE)
    foreach(kernel capture.vert capture.frag ../tests/shaders/camera_contract.comp)
      get_filename_component(kernel_name ${kernel} NAME)
      occam_add_shader(${kernel} NAME ${kernel_name} CAMERA ${camera}
                       CAMERA_ROOT ${CMAKE_SOURCE_DIR}/tests/shaders)
    endforeach()
  endforeach()
endif()

get_property(spirv_outputs GLOBAL PROPERTY OCCAM_SPIRV_OUTPUTS)
add_custom_target(occam_shaders ALL DEPENDS ${spirv_outputs})
