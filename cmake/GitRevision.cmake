# Writes OUT, the definitions of hooke::version() and hooke::gitRevision(), at every build, and
# touches it only when the revision changed: a summary names the revision it was built from.
execute_process(COMMAND git describe --always --dirty --abbrev=12
  WORKING_DIRECTORY ${SOURCE_DIR} OUTPUT_VARIABLE revision ERROR_QUIET
  OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE failed)
if(failed OR revision STREQUAL "")
  set(revision "unknown")
endif()
file(WRITE ${OUT}.new "#include \"hooke/core/version.hpp\"\n\n"
  "namespace hooke {\n\n"
  "const char* version() { return \"${VERSION}\"; }\n"
  "const char* gitRevision() { return \"${revision}\"; }\n\n"
  "}  // namespace hooke\n")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different ${OUT}.new ${OUT})
file(REMOVE ${OUT}.new)
