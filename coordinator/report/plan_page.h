// What `sda view` and `sda tree` make of a JSON plan report: a self-contained HTML page
// (three.js, the viewer and the report inlined: it opens from disk with no network) and the
// search tree as Graphviz DOT.
#pragma once

#include <string>

namespace sda {

// Where three.js (its UMD build, three.min.js) is read from: $SDA_THREE_JS, else the copy that
// scripts/setup installs under web/node_modules.
std::string three_js_path();

// The page. Throws std::runtime_error when the report is not a plan report or three.js is missing.
std::string plan_page_html(const std::string& report_json);

// The search tree: one node per tree entry of the report, coloured by outcome, the best
// sequence's path drawn bold. Throws std::runtime_error on a report without a tree.
std::string tree_dot(const std::string& report_json);

}  // namespace sda
