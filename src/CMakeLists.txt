# The library: one source per piece, grouped by the folders of include/hooke.
add_library(hooke
  core/error.cpp
  core/collective.cpp
  core/root_stream.cpp
  core/interrupt.cpp
  core/mpi_start.cpp
  network/network.cpp
  network/distribution.cpp
  network/network_block.cpp
  network/network_part.cpp
  network/partition.cpp
  io/input_file.cpp
  io/network_files.cpp
  io/block_files.cpp
  io/generators.cpp
  io/nearest_neighbours.cpp
  io/mesh_files.cpp
  io/mesh_blocks.cpp
  io/parameter_text.cpp
  scene/scene_parameters.cpp
  scene/validation.cpp
  scene/overrides.cpp
  scene/scene.cpp
  scene/structures.cpp
  assembly/jacobian_graph.cpp
  assembly/block_jacobian.cpp
  effects/registry.cpp
  effects/springs.cpp
  effects/gravity.cpp
  effects/pinned_nodes.cpp
  effects/point_loads.cpp
  effects/dashpots.cpp
  effects/target_points.cpp
  effects/ground.cpp
  effects/beams.cpp
  problem/step_problem.cpp
  problem/discretize.cpp
  solvers/linear_solver.cpp
  solvers/block_gauss_seidel.cpp
  solvers/newton_matrix.cpp
  solvers/newton_solver.cpp
  solvers/convergence_tests.cpp
  solvers/newton_strategies.cpp
  solvers/root_direct_solver.cpp
  solvers/trust_region.cpp
  integrators/integrator.cpp
  integrators/backward_euler.cpp
  integrators/bdf2.cpp
  integrators/velocity_verlet.cpp
  integrators/step_controller.cpp
  simulation/simulation_setup.cpp
  simulation/simulation.cpp
  output/atomic_file.cpp
  output/json_writer.cpp
  output/vtk_writer.cpp
  output/run_output.cpp
  output/checkpoint.cpp
  output/run_checkpoint.cpp
  output/root_file.cpp
  output/output_paths.cpp
)
set(git_revision ${CMAKE_CURRENT_BINARY_DIR}/generated/git_revision.cpp)
add_custom_target(hooke_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${git_revision}
    -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/GitRevision.cmake
  BYPRODUCTS ${git_revision} VERBATIM)
target_sources(hooke PRIVATE ${git_revision})
add_dependencies(hooke hooke_git_revision)
target_include_directories(hooke PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(hooke
  PUBLIC $<BUILD_INTERFACE:hooke_trilinos> $<INSTALL_INTERFACE:Hooke::trilinos>
  PRIVATE $<BUILD_INTERFACE:hooke_warnings>)
add_library(Hooke::hooke ALIAS hooke)
# What the fuzz targets read gets libFuzzer's coverage feedback; the rest need not.
if(HOOKE_FUZZ)
  set_source_files_properties(core/error.cpp io/network_files.cpp io/parameter_text.cpp
    scene/validation.cpp scene/overrides.cpp scene/scene.cpp scene/structures.cpp
    PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
endif()

add_executable(hooke_app app/hooke.cpp)
set_target_properties(hooke_app PROPERTIES OUTPUT_NAME hooke RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(hooke_app PRIVATE hooke hooke_warnings)
target_compile_definitions(hooke_app PRIVATE HOOKE_PARAMS_DIR="${HOOKE_PARAMS_DIR}")

# cmake --install: the library, its headers, the hooke executable, the parameter files, and a
# package configuration so that other projects can find_package(Hooke) and link Hooke::hooke.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS hooke EXPORT HookeTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS hooke_app RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/hooke DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/xml-params/ DESTINATION ${CMAKE_INSTALL_DATADIR}/hooke/xml-params)
set(HOOKE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Hooke)
install(EXPORT HookeTargets NAMESPACE Hooke:: DESTINATION ${HOOKE_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/HookeConfig.cmake.in
  ${PROJECT_BINARY_DIR}/HookeConfig.cmake INSTALL_DESTINATION ${HOOKE_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/HookeConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/HookeConfig.cmake ${PROJECT_BINARY_DIR}/HookeConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/HookeTrilinos.cmake DESTINATION ${HOOKE_CMAKE_DIR})
