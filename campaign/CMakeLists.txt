find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)

# Campaigns: campaign files, tasks, supervised task runs, workers, results.csv, OMPL logs and the
# campaign report.
marsupial_module(campaign
  SOURCES
    src/campaign.cpp
    src/campaign_file.cpp
    src/campaign_report.cpp
    src/campaign_folder.cpp
    src/merge.cpp
    src/scheduler.cpp
    src/task.cpp
    src/task_result.cpp
    src/task_runner.cpp
  PUBLIC_DEPS marsupial::mission marsupial::pipeline
  PRIVATE_DEPS yaml-cpp fmt::fmt nlohmann_json::nlohmann_json)
