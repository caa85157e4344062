find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)

# The report front end (report/) bundled by esbuild and embedded in the library, so a report
# can be written from any folder. The npm modules come from scripts/setup.
set(report_dir ${PROJECT_SOURCE_DIR}/report)
set(report_bundle ${CMAKE_CURRENT_BINARY_DIR}/report_bundle.js)
set(report_assets ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp)
add_custom_command(
  OUTPUT ${report_bundle} ${report_assets}
  COMMAND ${CMAKE_COMMAND} -DREPORT_DIR=${report_dir} -DBUNDLE=${report_bundle}
          -DOUTPUT=${report_assets} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/bundle_report.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/bundle_report.cmake
          ${report_dir}/package-lock.json
          ${report_dir}/src/main.js
          ${report_dir}/src/style.css
          ${report_dir}/src/template.html
  COMMENT "Bundling the report front end (report/) with esbuild"
  VERBATIM)

marsupial_module(eval
  SOURCES
    src/csv_table.cpp
    src/evaluate.cpp
    src/metrics.cpp
    src/metrics_json.cpp
    src/paper_tables.cpp
    src/plan_reference.cpp
    src/report.cpp
    src/report_data.cpp
    src/run_folder.cpp
    src/statistics.cpp
    src/tether_shape.cpp
    src/ugv_body_clearance.cpp
    src/validation.cpp
    ${report_assets}
  PUBLIC_DEPS marsupial::mission marsupial::catenary marsupial::maps Eigen3::Eigen
  PRIVATE_DEPS nlohmann_json::nlohmann_json fmt::fmt)
target_include_directories(marsupial_eval PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
