# A real single-node SLURM (tests/slurm/cluster.sh): skipped where the daemons cannot start,
# failed there instead with OCCAM_REQUIRE_SLURM=1 (CI).
add_test(NAME slurm.array_cancel_resubmit
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/array_test.sh $<TARGET_FILE:occam>
                 ${CMAKE_SOURCE_DIR}/tests/data/sweep_stride.toml ${CMAKE_CURRENT_BINARY_DIR}/scratch)
set_tests_properties(slurm.array_cancel_resubmit PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77)
