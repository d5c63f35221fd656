# Every tracked .cc/.h file formatted as the committed .clang-format says
# (Debian 12's clang-format, which scripts/setup installs). Skipped outside a
# git checkout (no tracked files to check).
find_program(POVBENCH_CLANG_FORMAT clang-format)
if(NOT POVBENCH_CLANG_FORMAT)
  set(POVBENCH_CLANG_FORMAT clang-format)  # the test says it is missing
endif()
add_test(NAME SourcesFormatted
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_format.sh ${PROJECT_SOURCE_DIR}
          ${POVBENCH_CLANG_FORMAT})
set_tests_properties(SourcesFormatted PROPERTIES SKIP_RETURN_CODE 77
  TIMEOUT 120)

# docs/architecture.md's dependency rule (its table "What may include
# what"), against every #include of the tracked sources.
add_test(NAME LayersFollowTheArchitecture
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py
          ${PROJECT_SOURCE_DIR})
