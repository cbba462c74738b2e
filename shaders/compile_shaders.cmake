# Compiles GLSL to SPIR-V at build time and validates it with spirv-val. A shader error fails the
# build with glslangValidator's "ERROR: <file>:<line>: ..." message. Include changes are tracked
# through glslangValidator's --depfile. The SPIR-V is part of the run-time data folder
# (core/util/runtime_files.cmake).
set(OCCAM_SPIRV_DIR ${OCCAM_DATA_BUILD_DIR}/spirv)
set(OCCAM_SHADER_SOURCE_DIR ${CMAKE_SOURCE_DIR}/shaders)
set_property(GLOBAL PROPERTY OCCAM_SPIRV_OUTPUTS "")

# occam_add_shader(<source> NAME <spirv name> [CAMERA <camera> [CAMERA_ROOT <dir>]] [INSTALL])
# With CAMERA, the kernel's `#include "camera.glsl"` resolves to shaders/cameras/<camera>.glsl
# (or <dir>/cameras/<camera>.glsl, for test-only cameras) and the output is <name>.<camera>.spv:
# one SPIR-V per kernel x camera. INSTALL: `cmake --install` puts it in the installed data folder
# (the kernels occam runs; the tests' own stay in the build tree).
function(occam_add_shader source)
  cmake_parse_arguments(ARG "INSTALL" "NAME;CAMERA;CAMERA_ROOT" "" ${ARGN})
  set(include_args -I${OCCAM_SHADER_SOURCE_DIR})
  if(ARG_CAMERA_ROOT)
    list(APPEND include_args -I${ARG_CAMERA_ROOT})
  endif()
  set(output ${OCCAM_SPIRV_DIR}/${ARG_NAME}.spv)
  if(ARG_CAMERA)
    set(shim_dir ${CMAKE_BINARY_DIR}/shader_shims/${ARG_CAMERA})
    file(WRITE ${shim_dir}/camera.glsl.in "#include \"cameras/${ARG_CAMERA}.glsl\"\n")
    configure_file(${shim_dir}/camera.glsl.in ${shim_dir}/camera.glsl COPYONLY)
    list(PREPEND include_args -I${shim_dir})
    set(output ${OCCAM_SPIRV_DIR}/${ARG_NAME}.${ARG_CAMERA}.spv)
  endif()
  get_filename_component(output_name ${output} NAME)
  add_custom_command(
    OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${OCCAM_SPIRV_DIR}
    COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.3 --quiet ${include_args}
            --depfile ${output}.d -o ${output} ${OCCAM_SHADER_SOURCE_DIR}/${source}
    COMMAND ${SPIRV_VAL} --target-env vulkan1.3 ${output}
    MAIN_DEPENDENCY ${OCCAM_SHADER_SOURCE_DIR}/${source}
    DEPFILE ${output}.d
    COMMENT "GLSL ${source} -> ${output_name}"
    VERBATIM)
  set_property(GLOBAL APPEND PROPERTY OCCAM_SPIRV_OUTPUTS ${output})
  if(ARG_INSTALL)
    install(FILES ${output} DESTINATION ${OCCAM_DATA_INSTALL_DIR}/spirv)
  endif()
endfunction()
