find_package(nlohmann_json REQUIRED)

marsupial_test(eval_report_test SOURCES report_test.cpp DEPS marsupial::eval LABEL unit)
marsupial_test(eval_statistics_test SOURCES statistics_test.cpp DEPS marsupial::eval LABEL unit)
marsupial_test(eval_metrics_test SOURCES metrics_test.cpp DEPS marsupial::eval LABEL unit)
marsupial_test(eval_csv_recorder_test SOURCES csv_recorder_test.cpp DEPS marsupial::eval LABEL unit)
marsupial_test(eval_run_folder_test SOURCES run_folder_test.cpp DEPS marsupial::eval LABEL unit)
marsupial_test(eval_summary_file_test SOURCES summary_file_test.cpp DEPS marsupial::eval nlohmann_json::nlohmann_json
               LABEL unit)
marsupial_test(eval_tether_shape_test SOURCES tether_shape_test.cpp DEPS marsupial::eval LABEL unit)
marsupial_test(eval_paper_tables_test SOURCES paper_tables_test.cpp DEPS marsupial::eval LABEL unit)
marsupial_test(eval_plan_reference_test
  SOURCES plan_reference_test.cpp
  DEPS marsupial::eval
  LABEL unit)
# The verdict against verify's measure (planner) and the exact backend's tether (sim).
marsupial_test(eval_validation_test
  SOURCES validation_test.cpp
  DEPS marsupial::eval marsupial::planner marsupial::sim
  LABEL unit)

# report.html of a whole run opened in headless Chromium (Debian chromium, from scripts/setup);
# not defined under the sanitizers (Node.js and Chromium are not instrumented).
if(TARGET marsupial AND NOT MARSUPIAL_SANITIZE)
  find_program(MARSUPIAL_NODE node REQUIRED)
  add_test(NAME eval_report_browser_test
           COMMAND ${CMAKE_COMMAND} -DMARSUPIAL=$<TARGET_FILE:marsupial> -DNODE=${MARSUPIAL_NODE}
                   -DCHECKER=${PROJECT_SOURCE_DIR}/report/test/check_report.mjs
                   -DDIR=${CMAKE_CURRENT_BINARY_DIR}/report_browser
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.cmake)
  set_tests_properties(eval_report_browser_test PROPERTIES LABELS long TIMEOUT 1200)
endif()
