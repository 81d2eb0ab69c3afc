# The kernels bench/performance.py times; not installed.
add_executable(hooke_perf perf_kernels.cpp)
set_target_properties(hooke_perf PROPERTIES OUTPUT_NAME hooke-perf
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(hooke_perf PRIVATE hooke hooke_warnings)
