#include "coordinator/report/plan_page.h"

#include <cstdlib>
#include <filesystem>
#include <map>
// GCC 12 reports a "potential null pointer dereference" inside nlohmann::json's own string
// conversion when reading values out of a parsed document: a false positive in the library.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "common/util/text_file.h"
#include "web_assets.h"  // generated from web/page.html and web/viewer.js

namespace sda {
namespace {

using json = nlohmann::json;

json parse_report(const std::string& text) {
  json r;
  try {
    r = json::parse(text);
  } catch (const json::parse_error& e) {
    throw std::runtime_error(std::string("not JSON: ") + e.what());
  }
  if (!r.is_object() || !r.contains("scene") || !r.contains("ranked"))
    throw std::runtime_error("not a plan report (no \"scene\" or \"ranked\"); write one with sda plan --report");
  return r;
}

void replace(std::string& text, const std::string& placeholder, const std::string& value) {
  const auto at = text.find(placeholder);
  if (at == std::string::npos) throw std::logic_error("page template lacks " + placeholder);
  text.replace(at, placeholder.size(), value);
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return out;
}

// Inside <script> only "</" can end the element early: write it as "<\/" (the same JSON string).
std::string script_safe(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    out += s[i];
    if (s[i] == '<' && i + 1 < s.size() && s[i + 1] == '/') out += '\\';
  }
  return out;
}

std::string read_three_js(const std::string& path) {
  if (!std::filesystem::is_regular_file(path))
    throw std::runtime_error("three.js not found at " + path + ": run scripts/setup, or set SDA_THREE_JS");
  return read_text_file(path);
}

std::string dot_quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += c == '"' || c == '\\' ? std::string("\\") + c : std::string(1, c);
  return out + "\"";
}

}  // namespace

std::string three_js_path() {
  if (const char* env = std::getenv("SDA_THREE_JS"); env && *env) return env;
  return web_assets::kThreeJsDefaultPath;
}

std::string plan_page_html(const std::string& report_json) {
  const json report = parse_report(report_json);
  std::string page = web_assets::kPageHtml;
  const std::string title = "sdafarm plan: " + report["scene"].value("name", std::string("scene"));
  replace(page, "@TITLE@", html_escape(title));
  replace(page, "@REPORT@", script_safe(report.dump()));
  replace(page, "@THREE@", script_safe(read_three_js(three_js_path())));
  replace(page, "@VIEWER@", script_safe(web_assets::kViewerJs));
  return page;
}

std::string tree_dot(const std::string& report_json) {
  const json report = parse_report(report_json);
  if (!report.contains("tree"))
    throw std::runtime_error("the report has no search tree (written before sdafarm recorded it)");
  static const std::map<std::string, std::string> colours = {{"simulated", "#a6d96a"},
                                                             {"cached", "#9ecae1"},
                                                             {"bound", "#d9d9d9"},
                                                             {"last", "#edf8e9"},
                                                             {"active_moved", "#fdae61"},
                                                             {"out_of_workspace", "#f46d43"},
                                                             {"planning_failure", "#c2a5cf"},
                                                             {"unstable_start", "#bf9b7a"},
                                                             {"simulation_failed", "#969696"},
                                                             {"gripper_blocked", "#8c6bb1"}};
  std::vector<std::string> best;
  if (!report["ranked"].empty()) best = report["ranked"][0]["order"].get<std::vector<std::string>>();
  auto id = [](const std::vector<std::string>& path) {
    std::string s = "root";
    for (const auto& name : path) s += "/" + name;
    return dot_quote(s);
  };
  auto on_best = [&](const std::vector<std::string>& path) {
    if (path.size() > best.size()) return false;
    for (std::size_t i = 0; i < path.size(); ++i)
      if (path[i] != best[i]) return false;
    return true;
  };
  std::ostringstream dot;
  dot << "// sda tree: the search tree of " << report["scene"].value("name", std::string("a scene"))
      << ". Render with: dot -Tsvg tree.dot -o tree.svg\n"
      << "digraph search {\n  rankdir=TB;\n  node [shape=box, style=\"rounded,filled\", fontname=Helvetica, "
         "fontsize=10];\n"
      << "  edge [color=\"#999999\"];\n  " << id({}) << " [label=\"root\", fillcolor=white, penwidth=2];\n";
  for (const auto& n : report["tree"]) {
    const auto path = n["path"].get<std::vector<std::string>>();
    const std::string outcome = n["outcome"].get<std::string>();
    std::string label = path.back() + "\\n" + outcome;
    if (n["cost"].is_number() && outcome != "last") {
      char cost[32];
      std::snprintf(cost, sizeof cost, "\\n%.4f", n["cost"].get<double>());
      label += cost;
    }
    const auto colour = colours.count(outcome) ? colours.at(outcome) : std::string("#ffffff");
    std::vector<std::string> parent(path.begin(), path.end() - 1);
    const bool bold = on_best(path);
    dot << "  " << id(path) << " [label=\"" << label << "\", fillcolor=\"" << colour << "\""
        << (bold ? ", penwidth=3, color=\"#1f3f8f\"" : "") << "];\n";
    dot << "  " << id(parent) << " -> " << id(path) << (bold ? " [penwidth=3, color=\"#1f3f8f\"]" : "") << ";\n";
  }
  dot << "}\n";
  return dot.str();
}

}  // namespace sda

#pragma GCC diagnostic pop
