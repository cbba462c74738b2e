# libFuzzer targets (clang, with AddressSanitizer and UndefinedBehaviorSanitizer), built by the
# `fuzz` preset. The mesh targets import in this process (scene/mesh_import.h,
# import_mesh_in_process); the descriptor target loads meshes as occam does, in a child process
# (scene/isolated_import.h) limited here to 10 s and 2 GiB, with the per-malloc limit raised so a
# child's large allocation is the child's to fail. Each target's CTest entry replays its seeds and
# its regression inputs once; tests/fuzz/run.sh fuzzes them for real.
set(fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(seed_dir ${CMAKE_CURRENT_BINARY_DIR}/seeds)
set(models /usr/share/assimp/models)
add_custom_target(occam_fuzzers)

function(occam_fuzzer name source)
  add_executable(${name}_fuzz ${source})
  target_link_libraries(${name}_fuzz PRIVATE occam_experiment_plan)
  target_include_directories(${name}_fuzz PRIVATE ${fuzz_dir})
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  add_dependencies(occam_fuzzers ${name}_fuzz)
  # Seeds gathered at configure time (files under 256 KiB of the given folders and extensions),
  # so the replay needs nothing but the build folder and the repository.
  set(seeds ${seed_dir}/${name})
  file(REMOVE_RECURSE ${seeds})
  file(MAKE_DIRECTORY ${seeds})
  foreach(pattern ${ARGN})
    file(GLOB_RECURSE found ${pattern})
    foreach(f ${found})
      file(SIZE ${f} bytes)
      if(bytes LESS 262144)
        string(SHA1 id "${f}")
        get_filename_component(ext ${f} LAST_EXT)
        configure_file(${f} ${seeds}/${id}${ext} COPYONLY)
      endif()
    endforeach()
  endforeach()
  add_test(NAME fuzz.replay.${name}
           COMMAND ${name}_fuzz -runs=0 -rss_limit_mb=4096 -malloc_limit_mb=16384 -timeout=60
                   -dict=${fuzz_dir}/dictionary.txt ${seeds} ${fuzz_dir}/regressions/${name})
  set_tests_properties(fuzz.replay.${name} PROPERTIES TIMEOUT 300
    ENVIRONMENT "OCCAM_MESH_TIME_LIMIT_S=10;OCCAM_MESH_MEMORY_MIB=2048;ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1;LSAN_OPTIONS=suppressions=${CMAKE_SOURCE_DIR}/tests/sanitizer/lsan.supp:print_suppressions=0;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endfunction()

occam_fuzzer(descriptor descriptor_fuzz.cpp ${CMAKE_SOURCE_DIR}/tests/descriptors/*.toml
             ${CMAKE_SOURCE_DIR}/experiments/*.toml ${CMAKE_SOURCE_DIR}/tests/data/*.toml)
occam_fuzzer(set_value set_value_fuzz.cpp ${fuzz_dir}/seeds/set_value/*)
occam_fuzzer(graph_ops graph_ops_fuzz.cpp ${fuzz_dir}/seeds/graph_ops/*)
occam_fuzzer(exr exr_fuzz.cpp ${fuzz_dir}/seeds/exr/*)
foreach(format obj ply gltf glb dae)
  occam_fuzzer(mesh_${format} mesh_fuzz.cpp ${models}/*.${format})
  target_compile_definitions(mesh_${format}_fuzz PRIVATE OCCAM_FUZZ_MESH_FORMAT="${format}")
endforeach()
