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

# A usage error: exit 2, with the closest name where one is near.
function(occam_usage_test name pattern)
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${occam_bin};${ARGN}" -DEXPECT_FAILURE=ON
                   -DEXPECT_STATUS=2 "-DPATTERN=${pattern}" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake)
endfunction()

occam_usage_test(unknown_command "unknown command 'frobnicate'; expected one of: render, cameras" frobnicate)
occam_usage_test(misspelt_command "unknown command 'rn' \\(did you mean 'run'\\?\\)" rn)
occam_usage_test(misspelt_option "unknown option '--dryrun' for `occam run` \\(did you mean '--dry-run'\\?\\)"
                 run ${CMAKE_SOURCE_DIR}/experiments/quickstart.toml --dryrun)
occam_usage_test(misspelt_choice "got \"hierarchial\" \\(did you mean 'hierarchical'\\?\\)"
                 run ${CMAKE_SOURCE_DIR}/experiments/quickstart.toml --dry-run --set intersect.method=hierarchial)
occam_usage_test(missing_command "A subcommand is required")
occam_cli_test(version OFF "^occam [0-9]+\\.[0-9]+\\.[0-9]+\\+[0-9a-f]+" --version)
occam_cli_test(out_alias OFF "experiment 'quickstart': 14 point"
               run ${CMAKE_SOURCE_DIR}/experiments/quickstart.toml --dry-run --out ${scratch}/out_alias)
occam_cli_test(bad_flag ON "--bogus" render --bogus)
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
# The cube-map methods list the [intersect] keys they read, and only those.
occam_cli_test(methods_describe_cube_keys OFF "distance_impostor: .*reads \\[intersect\\]:.*probe_offset +vec3 +default \\[0,0,0\\].*iterations +int +default 8 .*\\(an integer in \\[1, 64\\]\\)"
               methods describe distance_impostor)
occam_cli_test(methods_describe_parallax_keys OFF "parallax_cube: .*reads \\[intersect\\]:.*proxy +string +default \"sphere\".*proxy_scale +float +default 1 "
               methods describe parallax_cube)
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
# What is not a regular file is refused by what it is, before it is read: /dev/zero would grow
# without end, a FIFO would block. A missing or unreadable one gives the system's reason.
occam_cli_test(descriptor_is_device ON "/dev/zero: is a character device, not a regular file; expected an experiment descriptor"
               run /dev/zero --results ${scratch}/descriptor_is_device/results)
file(MAKE_DIRECTORY ${scratch}/descriptor_is_fifo)
execute_process(COMMAND mkfifo ${scratch}/descriptor_is_fifo/exp.toml ERROR_QUIET)
occam_cli_test(descriptor_is_fifo ON "exp.toml: is a FIFO \\(named pipe\\), not a regular file"
               run ${scratch}/descriptor_is_fifo/exp.toml --results ${scratch}/descriptor_is_fifo/results)
set_tests_properties(cli.descriptor_is_fifo PROPERTIES TIMEOUT 20)
occam_cli_test(descriptor_missing ON "no_such.toml: cannot read it: No such file or directory"
               run ${scratch}/no_such.toml --results ${scratch}/descriptor_missing/results)
occam_cli_test(mesh_is_folder ON "--set scene.object: key 'scene.object': \"[^\"]*tests/data\": is a folder \\(expected"
               run ${CMAKE_SOURCE_DIR}/tests/data/sweep_stride.toml --set scene.object=${CMAKE_SOURCE_DIR}/tests/data
               --results ${scratch}/mesh_is_folder/results)
occam_cli_test(mesh_is_device ON "/dev/null: is a character device, not a regular file \\(expected an OBJ"
               render --mesh /dev/null --out ${scratch}/mesh_is_device/results/bad)
occam_cli_test(point_cloud_mesh ON "--set scene.object: key 'scene.object': .*point_cloud.ply: cannot read mesh: it holds points or lines but no triangles"
               run ${CMAKE_SOURCE_DIR}/tests/data/sweep_stride.toml --set scene.object=${CMAKE_SOURCE_DIR}/tests/data/point_cloud.ply
               --results ${scratch}/point_cloud_mesh/results)
# [camera.spoc] spelled as one --set key reaches the SPOC's table; a TOML hex integer is an integer.
occam_cli_test(set_camera_table_key ON "--set camera.spoc.displacement: key 'displacement' of camera 'spoc': expected a number in \\[-10, 10\\], got 70"
               run ${CMAKE_SOURCE_DIR}/tests/data/sweep_stride.toml --set camera.spoc.displacement=70 --dry-run)
occam_cli_test(set_hex_integer ON "key 'resolution' of \\[impostor\\]: expected an integer in \\[8, 8192\\], got 4\n"
               run ${CMAKE_SOURCE_DIR}/tests/data/sweep_stride.toml --set impostor.resolution=0x4 --dry-run)

# Graph operations one per line (the documented multi-line string) and a tab run: the value goes
# into params.json and plan.json as JSON with its control characters escaped.
occam_cli_test(graph_ops_lines OFF "1 computed, 0 already finished, 0 failed"
               run ${CMAKE_SOURCE_DIR}/tests/data/graph_ops_lines.toml --force
               --results ${scratch}/graph_ops_lines/results)

# An empty output folder would write into the current one; a --set key given twice is refused
# (which value was meant cannot be known, and TOML refuses a key twice too).
add_test(NAME cli.results_empty
         COMMAND sh -c "'${occam_bin}' run '${CMAKE_SOURCE_DIR}/tests/data/sweep_stride.toml' --results '' 2>&1; echo \"exit $?\"")
set_tests_properties(cli.results_empty PROPERTIES PASS_REGULAR_EXPRESSION "--(out|results): an empty path; expected a folder.*exit [1-9]")
occam_cli_test(set_key_twice ON "--set impostor.resolution: key 'impostor.resolution' given twice \\('impostor.resolution=32' and 'impostor.resolution=64'\\); expected each key once"
               run ${CMAKE_SOURCE_DIR}/tests/data/sweep_stride.toml --set impostor.resolution=32
               --set impostor.resolution=64 --dry-run)
# Two spellings of one key (a [camera.spoc] key with and without its "camera." prefix) are one key.
occam_cli_test(set_key_twice_spelt_apart ON "--set spoc.displacement: key 'spoc.displacement' given twice \\('camera.spoc.displacement=1' and 'spoc.displacement=2'\\); expected each key once"
               run ${CMAKE_SOURCE_DIR}/tests/data/sweep_stride.toml --set camera.spoc.displacement=1
               --set spoc.displacement=2 --dry-run)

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
set_tests_properties(cli.quickstart_dry_run PROPERTIES PASS_REGULAR_EXPRESSION "capture 4, envmap capture 2")
# tuned.toml tunes the pinhole (distance and field of view) with as many settings as the SPOC
# and the graph camera; best_setting.py names the pinhole's best one.
add_test(NAME cli.tuned_plan
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_tuned_plan.py ${occam_bin}
                 ${CMAKE_SOURCE_DIR}/experiments/tuned.toml)
add_test(NAME cli.best_setting_pinhole
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/experiments/best_setting.py
                 ${CMAKE_SOURCE_DIR}/tests/data/best_setting)
set_tests_properties(cli.best_setting_pinhole PROPERTIES PASS_REGULAR_EXPRESSION
                     "\\| two_spheres \\| pinhole \\| distance 8x, fov margin 1 \\| 99\\.0% \\|.*\\| two_spheres \\| spoc \\| pole")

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
# One writer per experiment: a second descriptor of the name is refused with its holder named, a
# rerun with --wait waits and computes nothing again.
add_test(NAME cli.one_writer
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/one_writer.sh ${occam_bin} ${CMAKE_SOURCE_DIR}/tests/data/sweep_stride.toml
                 ${CMAKE_SOURCE_DIR}/tests/data/same_name.toml ${scratch}/one_writer)
set_tests_properties(cli.one_writer PROPERTIES TIMEOUT 300)
add_test(NAME cli.nothing_hidden
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/nothing_hidden.sh ${occam_bin}
                 ${CMAKE_SOURCE_DIR}/tests/data/same_name.toml ${scratch}/nothing_hidden)
set_tests_properties(cli.nothing_hidden PROPERTIES TIMEOUT 300)
occam_cli_test(bad_shard ON "--shard: expected I/N with 0 <= I < N \\(shard I of N\\), got \"2/2\""
               run ${CMAKE_SOURCE_DIR}/tests/data/sweep_stride.toml --shard 2/2 --results ${scratch}/bad_shard/results)
add_test(NAME cli.status_with_fake_squeue
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/status_with_fake_squeue.sh ${occam_bin} ${scratch}/status_with_fake_squeue)
set_tests_properties(cli.status_with_fake_squeue PROPERTIES TIMEOUT 120)
# A second submission while the first's tasks are queued: refused, or with --replace cancelled
# and submitted anew.
add_test(NAME cli.double_submit
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/double_submit.sh ${occam_bin} ${CMAKE_SOURCE_DIR}/tests/data/sweep_stride.toml
                 ${scratch}/double_submit)
set_tests_properties(cli.double_submit PROPERTIES TIMEOUT 120)
occam_cli_test(status_not_results ON "no plan here" status ${CMAKE_SOURCE_DIR}/tests)
occam_cli_test(submit_needs_slurm ON "--slurm is required" submit ${CMAKE_SOURCE_DIR}/tests/data/sweep_stride.toml)

# A deforming object's frames as PNGs and, per point, an animated PNG the report links.
add_test(NAME cli.sequences
         COMMAND sh -c "'${occam_bin}' run '${CMAKE_SOURCE_DIR}/tests/data/wobbling_object.toml' --results '${scratch}/sequences' --force && /usr/bin/python3 '${CMAKE_CURRENT_SOURCE_DIR}/check_sequences.py' '${scratch}/sequences/wobbling_object' 4")
set_tests_properties(cli.sequences PROPERTIES TIMEOUT 300 FIXTURES_SETUP sequences_folder)

# report.html as headless Chromium shows it (report_in_browser.py): every image loaded, every link
# leads to a file and id of the folder (its own metrics.html and store.html too), each linked head
# has a tooltip and the results table sorts; a copy with an image, an id and a page removed must
# be caught. Skipped without Chromium, failed instead with OCCAM_REQUIRE_CHROMIUM=1 (CI).
# Quickstart's report, and the animated strips of the sequences above.
add_test(NAME cli.report_in_browser
         COMMAND sh -c "'${occam_bin}' run '${CMAKE_SOURCE_DIR}/experiments/quickstart.toml' --results '${scratch}/report_in_browser' --force --timing-batch-ms 2 > /dev/null && /usr/bin/python3 '${CMAKE_CURRENT_SOURCE_DIR}/report_in_browser.py' '${scratch}/report_in_browser/quickstart' --screenshot '${scratch}/report_in_browser/report.png'")
add_test(NAME cli.report_in_browser_sequences
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/report_in_browser.py ${scratch}/sequences/wobbling_object)
set_tests_properties(cli.report_in_browser cli.report_in_browser_sequences PROPERTIES TIMEOUT 300
                     SKIP_RETURN_CODE 77)
set_tests_properties(cli.report_in_browser_sequences PROPERTIES FIXTURES_REQUIRED sequences_folder)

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
# A data folder without experiments/suite (core/util/runtime_files.h) fails `occam score` alone,
# with the path it looked for; every other command runs.
file(MAKE_DIRECTORY ${scratch}/data_without_suite)
function(occam_data_without_suite_test name status pattern)
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${occam_bin};${ARGN}" -DEXPECT_FAILURE=$<BOOL:${status}>
                   -DEXPECT_STATUS=${status} "-DPATTERN=${pattern}" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake)
  set_tests_properties(cli.${name} PROPERTIES ENVIRONMENT OCCAM_DATA_DIR=${scratch}/data_without_suite
                       TIMEOUT 60)
endfunction()
occam_data_without_suite_test(no_suite_version 0 "^occam [0-9]+\\.[0-9]+\\.[0-9]+" --version)
occam_data_without_suite_test(no_suite_cameras 0 "pinhole: .*fov_y_deg" cameras)
occam_data_without_suite_test(no_suite_score 2
  "occam: error: [^\n]*data_without_suite/experiments/suite: run-time file missing from the data folder"
  score pinhole --cache ${scratch}/no_suite_score/cache --out ${scratch}/no_suite_score/out)

# The plot script finds its columns, units and parameters in columns.json (core/store/columns.h).
# One Pareto front per scene, and the exact trace timed beside every method.
add_test(NAME cli.plot_fronts_per_scene
         COMMAND sh -c "'${occam_bin}' run '${CMAKE_SOURCE_DIR}/tests/data/two_scenes.toml' --results '${scratch}/fronts' --force --timing-batch-ms 2 && /usr/bin/python3 '${CMAKE_CURRENT_SOURCE_DIR}/check_fronts.py' '${CMAKE_SOURCE_DIR}/experiments/plot_results.py' '${scratch}/fronts/two_scenes'")
set_tests_properties(cli.plot_fronts_per_scene PROPERTIES TIMEOUT 300)
add_test(NAME cli.plot_reads_columns
         COMMAND sh -c "'${occam_bin}' run '${CMAKE_SOURCE_DIR}/tests/data/sweep_stride.toml' --results '${scratch}/plot_columns' --force && /usr/bin/python3 '${CMAKE_CURRENT_SOURCE_DIR}/check_plot_columns.py' '${CMAKE_SOURCE_DIR}/experiments/plot_results.py' '${scratch}/plot_columns/sweep_stride'")
set_tests_properties(cli.plot_reads_columns PROPERTIES TIMEOUT 300)
# Plots a reader can trust: a colour per setting, zips as one axis, two tick labels per axis,
# legends outside the data, identical values said in words (experiments/plot_style.py).
add_test(NAME cli.plots_trustworthy
         COMMAND sh -c "'${occam_bin}' run '${CMAKE_SOURCE_DIR}/tests/data/zip_sweep.toml' --results '${scratch}/plots_trust' --force && '${occam_bin}' run '${CMAKE_SOURCE_DIR}/tests/data/moving_object.toml' --results '${scratch}/plots_trust' --force && /usr/bin/python3 '${CMAKE_CURRENT_SOURCE_DIR}/check_plots.py' '${CMAKE_SOURCE_DIR}/experiments' '${scratch}/plots_trust/zip_sweep' '${scratch}/plots_trust/moving_object'")
set_tests_properties(cli.plots_trustworthy PROPERTIES TIMEOUT 300)

# An impostor EXR of every camera read with OpenImageIO alone (docs/store.md): every camera
# parameter typed, and the pinhole's and orthographic's projection from worldToNDC.
add_test(NAME cli.exr_header_stands_alone
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_exr_header.py ${occam_bin}
                 ${scratch}/exr_header_stands_alone)
set_tests_properties(cli.exr_header_stands_alone PROPERTIES TIMEOUT 120)

# A results folder of another schema version (core/store/store_layout.h) is refused by name,
# and nothing in it is written.
file(WRITE ${scratch}/run_foreign_schema/results/bad/manifest.json "{\"schema_version\": 2}\n")
occam_cli_test(run_foreign_schema ON "results/bad/manifest.json: results store of schema version 2, expected 1"
               run ${CMAKE_SOURCE_DIR}/tests/data/sweep_stride.toml --set experiment.name=bad --force
               --results ${scratch}/run_foreign_schema/results)
file(WRITE ${scratch}/status_foreign_schema/results/bad/manifest.json "{\"schema_version\": 2}\n")
occam_cli_test(status_foreign_schema ON "results/bad/manifest.json: results store of schema version 2, expected 1"
               status ${scratch}/status_foreign_schema/results/bad)

# A damaged line of results.jsonl refuses the report at its line (exit 2, not an internal error),
# and says how to rebuild the file; the point's own files stay as they are.
file(WRITE ${scratch}/report_damaged_jsonl/results/bad/manifest.json "{\"schema_version\": 1}\n")
file(WRITE ${scratch}/report_damaged_jsonl/results/bad/results.jsonl "{\"point\": \"a\"}\ngarbage\n")
occam_cli_test(report_damaged_jsonl ON "occam: error: [^\n]*results/bad/results.jsonl:2: not JSON; expected one JSON object per line.*occam merge [^\n]*results/bad rebuilds"
               report ${scratch}/report_damaged_jsonl/results/bad)

# Planning's warnings of a point reach its metrics.json, results.csv and the report.
add_test(NAME cli.warnings_recorded
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/warnings_recorded.sh ${occam_bin} ${scratch}/warnings_recorded)
set_tests_properties(cli.warnings_recorded PROPERTIES TIMEOUT 120)

# The committed Markdown (README.md, docs/, results/reference/) links only files of the repository,
# and results/reference/ holds no image none of it links (check_reference_links.py).
add_test(NAME cli.reference_links
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_reference_links.py ${CMAKE_SOURCE_DIR})
set_tests_properties(cli.reference_links PROPERTIES TIMEOUT 60)

# The refraction table by impact band, and the truth each row's exact path traced.
add_test(NAME cli.refraction_table_bands
         COMMAND sh -c "'${occam_bin}' run '${CMAKE_SOURCE_DIR}/tests/data/refraction_rim.toml' --results '${scratch}/refraction_rim' --force && /usr/bin/python3 '${CMAKE_CURRENT_SOURCE_DIR}/check_refraction_table.py' '${CMAKE_SOURCE_DIR}/experiments/refraction_table.py' '${scratch}/refraction_rim/refraction_rim'")
set_tests_properties(cli.refraction_table_bands PROPERTIES TIMEOUT 300)
