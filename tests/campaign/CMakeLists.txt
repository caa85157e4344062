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
