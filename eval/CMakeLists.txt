find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)

# The report front ends (report/: the run report and the campaign report) bundled by esbuild and
# embedded in the library, so a report can be written from any folder. The npm modules come from
# scripts/setup.
set(report_dir ${PROJECT_SOURCE_DIR}/report)
set(report_bundle ${CMAKE_CURRENT_BINARY_DIR}/report_bundle.js)
set(campaign_report_bundle ${CMAKE_CURRENT_BINARY_DIR}/campaign_report_bundle.js)
set(report_assets ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp)
add_custom_command(
  OUTPUT ${report_bundle} ${campaign_report_bundle} ${report_assets}
  COMMAND ${CMAKE_COMMAND} -DREPORT_DIR=${report_dir} -DBUNDLE=${report_bundle}
          -DCAMPAIGN_BUNDLE=${campaign_report_bundle} -DOUTPUT=${report_assets}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/bundle_report.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/bundle_report.cmake
          ${report_dir}/package-lock.json
          ${report_dir}/src/main.js
          ${report_dir}/src/campaign.js
          ${report_dir}/src/box_plot.js
          ${report_dir}/src/dom.js
          ${report_dir}/src/style.css
          ${report_dir}/src/template.html
  COMMENT "Bundling the report front end (report/) with esbuild"
  VERBATIM)

# The source revision, regenerated at every build and rewritten only when it changes.
set(build_revision ${CMAKE_CURRENT_BINARY_DIR}/build_revision.cpp)
add_custom_target(marsupial_build_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${build_revision}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/build_revision.cmake
  BYPRODUCTS ${build_revision}
  COMMENT "Reading the source revision"
  VERBATIM)
# Reading a run folder's files back (run_folder.hpp, summary_file.hpp) links only mission, so a
# reader (and its fuzz target, fuzz/) builds without the planner and the simulator: it compiles
# against the simulator's headers for the event, status and summary types, all inline.
marsupial_module(eval_files
  SOURCES
    src/csv_table.cpp
    src/json_fields.cpp
    src/run_folder.cpp
    src/summary_file.cpp
  PUBLIC_DEPS marsupial::mission Eigen3::Eigen
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
target_include_directories(marsupial_eval_files
  PUBLIC $<BUILD_INTERFACE:$<TARGET_PROPERTY:marsupial_sim,INTERFACE_INCLUDE_DIRECTORIES>>
         $<BUILD_INTERFACE:$<TARGET_PROPERTY:marsupial_maps,INTERFACE_INCLUDE_DIRECTORIES>>
         $<BUILD_INTERFACE:$<TARGET_PROPERTY:marsupial_catenary,INTERFACE_INCLUDE_DIRECTORIES>>)

marsupial_module(eval
  SOURCES
    src/build_info.cpp
    src/csv_recorder.cpp
    src/evaluate.cpp
    src/metrics.cpp
    src/metrics_json.cpp
    src/paper_tables.cpp
    src/plan_file.cpp
    src/plan_reference.cpp
    src/report.cpp
    src/report_data.cpp
    src/statistics.cpp
    src/tether_shape.cpp
    src/validation.cpp
    ${report_assets}
    ${build_revision}
  PUBLIC_DEPS marsupial::eval_files marsupial::mission marsupial::catenary marsupial::maps
    marsupial::planner marsupial::sim Eigen3::Eigen
  PRIVATE_DEPS nlohmann_json::nlohmann_json fmt::fmt)
target_include_directories(marsupial_eval PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
add_dependencies(marsupial_eval marsupial_build_revision)
target_compile_definitions(marsupial_eval PRIVATE MARSUPIAL_VERSION="${PROJECT_VERSION}"
                                                  MARSUPIAL_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
