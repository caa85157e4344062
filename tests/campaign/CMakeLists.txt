find_package(nlohmann_json REQUIRED)

marsupial_test(campaign_campaign_file_test
  SOURCES campaign_file_test.cpp
  DEPS marsupial::campaign
  LABEL unit)

marsupial_test(campaign_scheduler_test
  SOURCES scheduler_test.cpp
  DEPS marsupial::campaign
  LABEL unit)

marsupial_test(campaign_campaign_report_test
  SOURCES campaign_report_test.cpp
  DEPS marsupial::campaign nlohmann_json::nlohmann_json
  LABEL unit)

# Runs the built executable on a small campaign of the built-in worlds (about 20 s), and node on
# report/test/check_campaign_report.mjs for its report.
find_program(MARSUPIAL_NODE node REQUIRED)
marsupial_test(campaign_run_test
  SOURCES campaign_run_test.cpp
  LABEL long
  TIMEOUT 600)
add_dependencies(campaign_run_test marsupial)
target_compile_definitions(campaign_run_test PRIVATE MARSUPIAL_NODE="${MARSUPIAL_NODE}")

# The launcher recipes of docs/campaigns.md on the small campaign (xargs -P, GNU parallel, and a
# Slurm job array on a private one-node cluster), each merged and compared with the table of one
# reference `campaign run -j 1`, which the fixture makes first.
set(recipe_args ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
add_test(NAME campaign_reference_run
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/campaign_launcher_test.sh reference ${recipe_args})
set_tests_properties(campaign_reference_run PROPERTIES LABELS long TIMEOUT 120
                                                       FIXTURES_SETUP campaign_reference)
foreach(launcher xargs parallel)
  add_test(NAME campaign_${launcher}_test
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/campaign_launcher_test.sh ${launcher}
                   ${recipe_args})
  set_tests_properties(campaign_${launcher}_test PROPERTIES LABELS long TIMEOUT 120
                                                            FIXTURES_REQUIRED campaign_reference)
endforeach()
add_test(NAME campaign_slurm_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/campaign_slurm_test.sh ${recipe_args})
set_tests_properties(campaign_slurm_test PROPERTIES LABELS long TIMEOUT 300
                                                    FIXTURES_REQUIRED campaign_reference)

# The campaign report in headless Chromium (report/test/check_campaign_report.mjs) against the
# results.csv of a small plan-only campaign of the built-in worlds with one task left missing. Not
# under the sanitizers (Node.js and Chromium are not instrumented).
if(TARGET marsupial AND NOT MARSUPIAL_SANITIZE)
  add_test(NAME campaign_report_browser_test
           COMMAND ${CMAKE_COMMAND} -DMARSUPIAL=$<TARGET_FILE:marsupial> -DNODE=${MARSUPIAL_NODE}
                   -DCHECKER=${PROJECT_SOURCE_DIR}/report/test/check_campaign_report.mjs
                   -DDIR=${CMAKE_CURRENT_BINARY_DIR}/report_browser
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/campaign_report_browser_test.cmake)
  set_tests_properties(campaign_report_browser_test PROPERTIES LABELS long TIMEOUT 600)
endif()
