# The stage order (docs/architecture.md): no header or source of include/ and src/ includes a
# higher stage than its own. The order is parsed from the doc, so the doc and the test cannot
# drift; stage_order_checker shows that the check fails on deliberate violations.
if(TELEOMAP_PYTHON)
  set(stage_python "${TELEOMAP_PYTHON}")
else()
  find_program(stage_python NAMES python3 HINTS /usr/bin NO_CACHE)
endif()
add_test(NAME stage_order COMMAND ${stage_python} ${CMAKE_CURRENT_SOURCE_DIR}/check_stages.py ${PROJECT_SOURCE_DIR})
add_test(NAME stage_order_checker COMMAND ${stage_python} ${CMAKE_CURRENT_SOURCE_DIR}/test_check_stages.py)
set_tests_properties(stage_order stage_order_checker PROPERTIES TIMEOUT 60 LABELS architecture)
