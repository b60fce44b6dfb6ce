# The format check: every C++ file of the tree follows .clang-format (skipped without the
# clang-format version the tree is formatted with).
add_test(NAME format.clangFormat
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkFormat.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(format.clangFormat PROPERTIES LABELS format SKIP_RETURN_CODE 77 TIMEOUT 300)
