# Benchmarks print a table and, with --benchmark_out=<file> --benchmark_out_format=json, write
# JSON. Quote medians: run with --benchmark_repetitions=5 --benchmark_report_aggregates_only=true.
foreach(name embree_bench capture_bench intersect_bench)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE occam_core benchmark::benchmark_main TBB::tbb)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
target_link_libraries(intersect_bench PRIVATE occam_jobs)  # compare_job.h
