# libFuzzer targets (HOOKE_FUZZ, clang): one per network-file reader, from one source, and one
# per scene format (XML, YAML) for scene validation. scripts/fuzz.sh builds and runs them on
# their seed corpora in corpus/<name>/.

set(HOOKE_FUZZ_TARGETS)
foreach(reader vertex spring mass velocity target anchor beam)
  add_executable(fuzz_${reader} readers.cpp)
  target_compile_definitions(fuzz_${reader} PRIVATE HOOKE_FUZZ_READER="${reader}")
  list(APPEND HOOKE_FUZZ_TARGETS fuzz_${reader})
endforeach()
foreach(format xml yaml)
  set(target fuzz_scene)
  if(format STREQUAL yaml)
    set(target fuzz_scene_yaml)
  endif()
  add_executable(${target} scene.cpp)
  target_compile_definitions(${target} PRIVATE HOOKE_FUZZ_SCENE_FILE="fuzz.${format}")
  list(APPEND HOOKE_FUZZ_TARGETS ${target})
endforeach()

foreach(target IN LISTS HOOKE_FUZZ_TARGETS)
  target_link_libraries(${target} PRIVATE hooke hooke_warnings)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endforeach()
add_custom_target(fuzz_targets DEPENDS ${HOOKE_FUZZ_TARGETS})
