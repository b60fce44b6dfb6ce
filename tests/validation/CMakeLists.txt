# docs/validation.md against its committed data: makeFigures refits the tables of
# docs/validation/data/ and every fitted number the page states must be the refit's, within the
# page's error (checkPage.sh says exactly what is compared).
add_test(NAME validation.page
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkPage.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/bin)
set_tests_properties(validation.page PROPERTIES LABELS validation TIMEOUT 600)
