# The library: one source per piece, grouped by the folders of include/hooke.
add_library(hooke
  core/error.cpp
  network/network.cpp
  network/distribution.cpp
  io/network_files.cpp
  io/generators.cpp
  scene/scene.cpp
  assembly/jacobian_graph.cpp
  effects/registry.cpp
  effects/springs.cpp
  effects/gravity.cpp
  effects/pinned_nodes.cpp
  effects/point_loads.cpp
  effects/dashpots.cpp
  effects/target_points.cpp
  effects/ground.cpp
  problem/step_problem.cpp
  solvers/linear_solver.cpp
  solvers/newton_solver.cpp
  solvers/newton_strategies.cpp
  integrators/integrator.cpp
  integrators/backward_euler.cpp
  integrators/bdf2.cpp
  simulation/simulation.cpp
  output/atomic_file.cpp
  output/json_writer.cpp
  output/vtk_writer.cpp
  output/run_output.cpp
)
target_include_directories(hooke PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(hooke PUBLIC hooke::trilinos PRIVATE hooke_warnings)
target_compile_definitions(hooke PRIVATE HOOKE_VERSION="${PROJECT_VERSION}")

add_executable(hooke_app app/hooke.cpp)
set_target_properties(hooke_app PROPERTIES OUTPUT_NAME hooke RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(hooke_app PRIVATE hooke hooke_warnings)
target_compile_definitions(hooke_app PRIVATE HOOKE_VERSION="${PROJECT_VERSION}"
  HOOKE_PARAMS_DIR="${HOOKE_PARAMS_DIR}")
