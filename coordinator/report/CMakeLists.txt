# What a plan leaves behind: the JSON report, the plan page, experiment tables and plots.
add_library(sda_coordinator_report benchmark_merge.cc benchmark_results.cc bootstrap.cc execution_report.cc experiment_results.cc plan_page.cc
            plan_report.cc report_json.cc text_format.cc)
add_library(sda::coordinator_report ALIAS sda_coordinator_report)
target_link_libraries(sda_coordinator_report PUBLIC sda::coordinator_search sda::coordinator_execute
                      PRIVATE sda::options nlohmann_json::nlohmann_json)
add_dependencies(sda_coordinator_report sda_build_info)  # report_json.cc includes build_info.h

# The plan page's template and viewer, compiled in (cmake/web_assets.cmake).
set(SDA_WEB_ASSETS ${PROJECT_BINARY_DIR}/generated/web_assets.h)
add_custom_command(OUTPUT ${SDA_WEB_ASSETS}
  COMMAND ${CMAKE_COMMAND} -DPAGE=${PROJECT_SOURCE_DIR}/web/page.html -DVIEWER=${PROJECT_SOURCE_DIR}/web/viewer.js
          -DTHREE=${PROJECT_SOURCE_DIR}/web/node_modules/three/build/three.min.js -DOUT=${SDA_WEB_ASSETS}
          -P ${PROJECT_SOURCE_DIR}/cmake/web_assets.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/web/page.html ${PROJECT_SOURCE_DIR}/web/viewer.js ${PROJECT_SOURCE_DIR}/cmake/web_assets.cmake
  COMMENT "Embedding web/page.html and web/viewer.js")
target_sources(sda_coordinator_report PRIVATE ${SDA_WEB_ASSETS})
