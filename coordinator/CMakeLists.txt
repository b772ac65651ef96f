# The planner: tree expansion, branch-and-bound, the similarity cache, dispatch.
add_library(sda_coordinator
  experiment_results.cc
  farm_coordinator.cc
  log_replay.cc
  plan_page.cc
  plan_report.cc
  report_json.cc
  planner.cc
  search_statistics.cc
  similarity_cache.cc
  zmq_dispatcher.cc
)
add_library(sda::coordinator ALIAS sda_coordinator)
target_link_libraries(sda_coordinator PUBLIC sda::common Threads::Threads PRIVATE sda::options sda::wire nlohmann_json::nlohmann_json)
add_dependencies(sda_coordinator sda_build_info)  # plan_report.cc includes build_info.h

# The plan page's template and viewer, compiled in (cmake/web_assets.cmake).
set(SDA_WEB_ASSETS ${PROJECT_BINARY_DIR}/generated/web_assets.h)
add_custom_command(OUTPUT ${SDA_WEB_ASSETS}
  COMMAND ${CMAKE_COMMAND} -DPAGE=${PROJECT_SOURCE_DIR}/web/page.html -DVIEWER=${PROJECT_SOURCE_DIR}/web/viewer.js
          -DTHREE=${PROJECT_SOURCE_DIR}/web/node_modules/three/build/three.min.js -DOUT=${SDA_WEB_ASSETS}
          -P ${PROJECT_SOURCE_DIR}/cmake/web_assets.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/web/page.html ${PROJECT_SOURCE_DIR}/web/viewer.js ${PROJECT_SOURCE_DIR}/cmake/web_assets.cmake
  COMMENT "Embedding web/page.html and web/viewer.js")
target_sources(sda_coordinator PRIVATE ${SDA_WEB_ASSETS})
