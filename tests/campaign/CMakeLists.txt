marsupial_test(campaign_campaign_file_test
  SOURCES campaign_file_test.cpp
  DEPS marsupial::campaign
  LABEL unit)

# Runs the built executable on a small campaign of the built-in worlds (about a minute).
marsupial_test(campaign_run_test
  SOURCES campaign_run_test.cpp
  LABEL long
  TIMEOUT 600)
add_dependencies(campaign_run_test marsupial)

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
