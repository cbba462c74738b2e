# Command-line behaviour: bad flags, meshes and descriptors give located messages and a non-zero
# exit, and leave earlier results alone.
set(occam_bin $<TARGET_FILE:occam>)
set(scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch)

function(occam_cli_test name expect_failure pattern)
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${occam_bin};${ARGN}" -DEXPECT_FAILURE=${expect_failure}
                   "-DPATTERN=${pattern}" -DUNTOUCHED=${scratch}/${name}/results/bad/metrics.json
                   -DUNTOUCHED_DIR=${scratch}/${name}/results/bad -P ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake)
  set_tests_properties(cli.${name} PROPERTIES TIMEOUT 120)
endfunction()

occam_cli_test(bad_flag ON "--bogus" render --bogus)
occam_cli_test(no_subcommand ON "subcommand" )
occam_cli_test(missing_mesh ON "/no/such/mesh.ply: mesh file not found" render --mesh /no/such/mesh.ply
               --out ${scratch}/missing_mesh/results/bad)
occam_cli_test(garbage_mesh ON "garbage.ply: cannot read mesh" render
               --mesh ${CMAKE_SOURCE_DIR}/tests/data/garbage.ply --out ${scratch}/garbage_mesh/results/bad)
occam_cli_test(unknown_camera ON "--camera: unknown camera 'no_such_camera'.*expected one of: pinhole, orthographic"
               render --camera no_such_camera --out ${scratch}/unknown_camera/results/bad)
occam_cli_test(set_out_of_range ON "--set fov_y_deg: key 'fov_y_deg' of camera 'pinhole': expected a number in \\(0, 180\\), got 500"
               render --set fov_y_deg=500 --out ${scratch}/set_out_of_range/results/bad)
occam_cli_test(set_wrong_type ON "--set width: key 'width'.*expected an integer in \\[1, 16384\\], got \"wide\""
               render --set width=wide --out ${scratch}/set_wrong_type/results/bad)
occam_cli_test(set_unknown_key ON "--set fov_y_dg: unknown key 'fov_y_dg'.*did you mean 'fov_y_deg'"
               render --set fov_y_dg=30 --out ${scratch}/set_unknown_key/results/bad)
occam_cli_test(resolution_range ON "--resolution" render --resolution 0)
occam_cli_test(cameras_list OFF "pinhole: .*fov_y_deg.*orthographic: .*view_height" cameras)
occam_cli_test(cameras_describe OFF "orthographic: parallel projection" cameras describe orthographic)
occam_cli_test(cameras_describe_unknown ON "unknown camera 'spocc'" cameras describe spocc)
occam_cli_test(methods_describe OFF "orthographic: the pyramid along image lines.*spoc: the pyramid stretch by stretch" methods describe hierarchical)
# Each method lists the [intersect] knobs it reads, with the schema's defaults and ranges.
occam_cli_test(methods_describe_knobs OFF "curve: .*reads \\[intersect\\]:.*stride_px +float +default 1 +image-space step, pixels \\(a number in \\[0\\.05, 64\\]\\).*thickness +float +default 0\\.05 .*\\(a number in \\[0, 10\\]\\).*max_steps +int +default 1024 .*\\(an integer in \\[1, 1048576\\]\\).*refine_steps +int +default 8 .*\\(an integer in \\[0, 64\\]\\)"
               methods describe curve)
occam_cli_test(methods_describe_no_knobs OFF "billboard: .*reads no \\[intersect\\] knobs" methods describe billboard)
occam_cli_test(methods_describe_unknown ON "unknown intersection method 'curv'" methods describe curv)
occam_cli_test(render_wuson OFF "coverage agreement 99\\.[0-9]+%" render --out ${scratch}/render_wuson/out)

# --set experiment.name must not lead out of the results root (here onto results/bad beside it).
occam_cli_test(set_name_escapes ON "--set experiment.name: key 'experiment.name' = \"\\.\\./bad\": expected a plain folder name"
               run ${CMAKE_SOURCE_DIR}/tests/data/sweep_stride.toml --set experiment.name=../bad
               --results ${scratch}/set_name_escapes/results/sub)
occam_cli_test(set_name_empty ON "--set experiment.name: key 'experiment.name' = \"\": expected a plain folder name"
               run ${CMAKE_SOURCE_DIR}/tests/data/sweep_stride.toml --set experiment.name=
               --results ${scratch}/set_name_empty/results)
occam_cli_test(set_name_absolute ON "expected a plain folder name"
               run ${CMAKE_SOURCE_DIR}/tests/data/sweep_stride.toml --set experiment.name=${scratch}/set_name_absolute/results/bad
               --results ${scratch}/set_name_absolute/results/sub)

# A results root that is a file is the user's mistake, named with its path (exit 2, not 3).
file(MAKE_DIRECTORY ${scratch}/results_root_is_file)
file(WRITE ${scratch}/results_root_is_file/root "a file, not a folder\n")
occam_cli_test(results_root_is_file ON "occam: error: .*results_root_is_file/root.*: Not a directory"
               run ${CMAKE_SOURCE_DIR}/tests/data/sweep_stride.toml --results ${scratch}/results_root_is_file/root)

occam_cli_test(descriptor_is_folder ON "tests/descriptors/?: is a folder; expected an experiment descriptor"
               run ${CMAKE_SOURCE_DIR}/tests/descriptors --results ${scratch}/descriptor_is_folder/results)
occam_cli_test(point_cloud_mesh ON "--set scene.object: key 'scene.object': .*point_cloud.ply: cannot read mesh: it holds points or lines but no triangles"
               run ${CMAKE_SOURCE_DIR}/tests/data/sweep_stride.toml --set scene.object=${CMAKE_SOURCE_DIR}/tests/data/point_cloud.ply
               --results ${scratch}/point_cloud_mesh/results)
# [camera.spoc] spelled as one --set key reaches the SPOC's table; a TOML hex integer is an integer.
occam_cli_test(set_camera_table_key ON "--set camera.spoc.displacement: key 'displacement' of camera 'spoc': expected a number in \\[-10, 10\\], got 70"
               run ${CMAKE_SOURCE_DIR}/tests/data/sweep_stride.toml --set camera.spoc.displacement=70 --dry-run)
occam_cli_test(set_hex_integer ON "key 'resolution' of \\[impostor\\]: expected an integer in \\[8, 8192\\], got 4\n"
               run ${CMAKE_SOURCE_DIR}/tests/data/sweep_stride.toml --set impostor.resolution=0x4 --dry-run)

# Malformed descriptors: the first line of each names the message expected, as `# expect: <regex>`.
file(GLOB bad_descriptors CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/descriptors/*.toml)
foreach(descriptor ${bad_descriptors})
  get_filename_component(stem ${descriptor} NAME_WE)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${descriptor})
  file(STRINGS ${descriptor} first_line LIMIT_COUNT 1)
  string(REGEX REPLACE "^# expect: " "" pattern "${first_line}")
  occam_cli_test(descriptor_${stem} ON "${pattern}" run ${descriptor} --results ${scratch}/descriptor_${stem}/results)
endforeach()

# kill -9 in the middle of a sweep, rerun: the same table, and only the unfinished points computed.
add_test(NAME cli.resume_after_kill
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/resume_after_kill.sh ${occam_bin} ${CMAKE_SOURCE_DIR}/tests/data/sweep_stride.toml
                 ${scratch}/resume)
set_tests_properties(cli.resume_after_kill PROPERTIES TIMEOUT 300)
# --dry-run estimates each stage from what an earlier run recorded in the folder, and says when
# nothing there did.
occam_cli_test(dry_run_no_estimate OFF "capture: 2 run\\(s\\), no estimate available"
               run ${CMAKE_SOURCE_DIR}/tests/data/sweep_stride.toml --dry-run --results ${scratch}/dry_run_no_estimate)
add_test(NAME cli.dry_run_estimates
         COMMAND sh -c "'${occam_bin}' run '${CMAKE_SOURCE_DIR}/tests/data/sweep_stride.toml' --results '${scratch}/dry_run_estimates' --force > /dev/null && '${occam_bin}' run '${CMAKE_SOURCE_DIR}/tests/data/sweep_stride.toml' --results '${scratch}/dry_run_estimates' --dry-run")
set_tests_properties(cli.dry_run_estimates PROPERTIES TIMEOUT 300
                     PASS_REGULAR_EXPRESSION "capture: 2 run\\(s\\), about [0-9.]+ m?s \\(2 measured\\).*intersection: 16 run\\(s\\), about [0-9.]+ m?s \\(16 measured\\)")
add_test(NAME cli.quickstart_dry_run COMMAND ${occam_bin} run ${CMAKE_SOURCE_DIR}/experiments/quickstart.toml --dry-run)
set_tests_properties(cli.quickstart_dry_run PROPERTIES PASS_REGULAR_EXPRESSION "capture 2, envmap capture 1")

# The installed tree runs from anywhere, without the source tree (core/util/runtime_files.h).
add_test(NAME cli.installed_run
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/installed_run.sh ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR}
                 ${CMAKE_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/tests/data/installed_run.toml)
set_tests_properties(cli.installed_run PROPERTIES TIMEOUT 120)

# Two `run --shard` processes at once into one folder, then `occam merge`: the whole run's table.
add_test(NAME cli.shards_concurrent
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/shards_concurrent.sh ${occam_bin} ${CMAKE_SOURCE_DIR}/tests/data/sweep_stride.toml
                 ${scratch}/shards)
set_tests_properties(cli.shards_concurrent PROPERTIES TIMEOUT 300)
occam_cli_test(bad_shard ON "--shard: expected I/N with 0 <= I < N \\(shard I of N\\), got \"2/2\""
               run ${CMAKE_SOURCE_DIR}/tests/data/sweep_stride.toml --shard 2/2 --results ${scratch}/bad_shard/results)
occam_cli_test(status_not_results ON "no plan here" status ${CMAKE_SOURCE_DIR}/tests)
occam_cli_test(submit_needs_slurm ON "--slurm is required" submit ${CMAKE_SOURCE_DIR}/tests/data/sweep_stride.toml)

# A deforming object's frames as PNGs and, per point, an animated PNG the report links.
add_test(NAME cli.sequences
         COMMAND sh -c "'${occam_bin}' run '${CMAKE_SOURCE_DIR}/tests/data/wobbling_object.toml' --results '${scratch}/sequences' --force && /usr/bin/python3 '${CMAKE_CURRENT_SOURCE_DIR}/check_sequences.py' '${scratch}/sequences/wobbling_object' 4")
set_tests_properties(cli.sequences PROPERTIES TIMEOUT 300)

# occam score refuses a camera it does not know and a --set that would choose the cameras, before
# any work.
occam_cli_test(score_unknown_camera ON "occam score: unknown camera 'pinhol'.*did you mean 'pinhole'"
               score pinhol --cache ${scratch}/score_unknown_camera/cache --out ${scratch}/score_unknown_camera/out)
occam_cli_test(score_set_camera ON "--set impostor.camera: the score chooses the cameras"
               score pinhole --set impostor.camera=spoc --cache ${scratch}/score_set_camera/cache
               --out ${scratch}/score_set_camera/out)
occam_cli_test(score_no_suite ON "VERSION: no suite version here"
               score pinhole --suite ${scratch}/score_no_suite --cache ${scratch}/score_no_suite/cache
               --out ${scratch}/score_no_suite/out)

# The plot script finds its columns, units and parameters in columns.json (core/store/columns.h).
add_test(NAME cli.plot_reads_columns
         COMMAND sh -c "'${occam_bin}' run '${CMAKE_SOURCE_DIR}/tests/data/sweep_stride.toml' --results '${scratch}/plot_columns' --force && /usr/bin/python3 '${CMAKE_CURRENT_SOURCE_DIR}/check_plot_columns.py' '${CMAKE_SOURCE_DIR}/experiments/plot_results.py' '${scratch}/plot_columns/sweep_stride'")
set_tests_properties(cli.plot_reads_columns PROPERTIES TIMEOUT 300)

# A results folder of another schema version (core/store/store_layout.h) is refused by name,
# and nothing in it is written.
file(WRITE ${scratch}/run_foreign_schema/results/bad/manifest.json "{\"schema_version\": 2}\n")
occam_cli_test(run_foreign_schema ON "results/bad/manifest.json: results store of schema version 2, expected 1"
               run ${CMAKE_SOURCE_DIR}/tests/data/sweep_stride.toml --set experiment.name=bad --force
               --results ${scratch}/run_foreign_schema/results)
file(WRITE ${scratch}/status_foreign_schema/results/bad/manifest.json "{\"schema_version\": 2}\n")
occam_cli_test(status_foreign_schema ON "results/bad/manifest.json: results store of schema version 2, expected 1"
               status ${scratch}/status_foreign_schema/results/bad)
