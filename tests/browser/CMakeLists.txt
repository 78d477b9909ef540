# The report page in a real browser (Debian's chromium driven by playwright-core from
# report/node_modules, both installed by scripts/install-deps.sh). Screenshots land in
# ${CMAKE_CURRENT_BINARY_DIR}/screenshots.
find_program(TELEOMAP_NODE node)
if(TELEOMAP_NODE)
  add_test(NAME report_browser
    COMMAND ${TELEOMAP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/report_test.mjs --out ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(report_browser PROPERTIES TIMEOUT 150 LABELS browser)
  # The report `teleomap demo` writes, every scenario.
  add_test(NAME demo_report_browser
    COMMAND ${TELEOMAP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/demo_report_test.mjs --cli $<TARGET_FILE:teleomap_cli>
            --out ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(demo_report_browser PROPERTIES TIMEOUT 240 LABELS browser
    ENVIRONMENT "TELEOMAP_DATA_DIR=${TELEOMAP_DATA_DIR}")
  # The live viewer of the real `teleomap serve --viewer`.
  add_test(NAME live_viewer_browser
    COMMAND ${TELEOMAP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/live_viewer_test.mjs --cli $<TARGET_FILE:teleomap_cli>
            --out ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(live_viewer_browser PROPERTIES TIMEOUT 120 LABELS browser RUN_SERIAL TRUE
    ENVIRONMENT "TELEOMAP_DATA_DIR=${TELEOMAP_DATA_DIR}")
else()
  message(STATUS "node not found: test report_browser will be skipped (scripts/install-deps.sh installs nodejs)")
  add_test(NAME report_browser
    COMMAND sh -c "echo 'SKIPPED report_browser: node is not installed (scripts/install-deps.sh installs it)'; exit 77")
  set_tests_properties(report_browser PROPERTIES SKIP_RETURN_CODE 77 LABELS browser)
endif()
