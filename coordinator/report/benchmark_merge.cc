#include "coordinator/report/benchmark_merge.h"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>
#include <utility>

namespace sda {
namespace {

using Flags = std::vector<std::pair<std::string, std::string>>;  // (--flag, its value or "")

// The arguments as flags: each "--name" with the words after it up to the next flag.
Flags flags_of(const std::vector<std::string>& args) {
  Flags out;
  for (const auto& a : args) {
    if (a.rfind("--", 0) == 0 || out.empty())
      out.emplace_back(a, "");
    else
      out.back().second += (out.back().second.empty() ? "" : " ") + a;
  }
  return out;
}

// How many runs and where they went, not what they did.
bool is_bookkeeping(const std::string& flag) {
  return flag == "--piles" || flag == "--out" || flag == "--policies" || flag == "--resume" || flag == "--summarise";
}

// What makes the piles and what the world does to them: equal in every folder compared.
const std::set<std::string> kSamePiles = {"--objects",          "--kind",   "--mix",    "--seed", "--perception-noise",
                                          "--perception-draws", "--replan", "--engine", "--set"};

std::string text_of(const Flags& flags, const std::string& flag) {
  std::string text;
  for (const auto& [name, value] : flags)
    if (name == flag) text += (text.empty() ? "" : ", ") + value;
  return text.empty() ? "(not given)" : text;
}

}  // namespace

std::string variant_label(const std::vector<std::string>& first, const std::vector<std::string>& folder) {
  const Flags a = flags_of(first), b = flags_of(folder);
  const auto has = [](const Flags& f, const std::pair<std::string, std::string>& x) {
    return std::find(f.begin(), f.end(), x) != f.end();
  };
  std::string label;
  const auto add = [&](const std::string& words) { label += (label.empty() ? "" : " ") + words; };
  for (const auto& x : b)
    if (!is_bookkeeping(x.first) && !has(a, x)) add(x.second.empty() ? x.first : x.first + " " + x.second);
  for (const auto& x : a)
    if (!is_bookkeeping(x.first) && !has(b, x)) add("not " + (x.second.empty() ? x.first : x.first + " " + x.second));
  return label;
}

MergedBenchmarks merge_benchmarks(const std::vector<BenchmarkFolder>& folders) {
  if (folders.size() < 2) throw std::invalid_argument("comparing benchmarks needs two folders at least");
  const BenchmarkFolder& first = folders.front();
  const Flags first_flags = flags_of(first.started_by);
  MergedBenchmarks out;
  std::set<std::string> names;
  std::map<std::pair<int, std::string>, const BenchmarkRun*> baseline;  // (pile, policy) → the first run
  std::map<int, int> objects;  // pile → its objects, by the first folder that ran it
  for (const auto& folder : folders) {
    const Flags flags = flags_of(folder.started_by);
    for (const auto& flag : kSamePiles)
      if (text_of(flags, flag) != text_of(first_flags, flag))
        throw std::invalid_argument(folder.name + " was started with " + flag + " " + text_of(flags, flag) + ", " +
                                    first.name + " with " + text_of(first_flags, flag) +
                                    ": not the same piles and perceptions");
    const std::string label = &folder == &first ? "" : variant_label(first.started_by, folder.started_by);
    for (const auto& r : folder.runs) {
      const auto [it, fresh] = objects.emplace(r.pile, r.objects);
      if (!fresh && it->second != r.objects)
        throw std::invalid_argument(folder.name + "'s pile " + std::to_string(r.pile) + " has " +
                                    std::to_string(r.objects) + " objects, " + first.name + "'s " +
                                    std::to_string(it->second) + ": not the same piles");
    }
    std::set<std::string> mine;  // this folder's search variants, as named here
    for (const auto& r : folder.runs) {
      if (!is_search_policy(r.policy)) {
        const auto [it, fresh] = baseline.emplace(std::make_pair(r.pile, r.policy), &r);
        if (fresh) {
          out.runs.push_back(r);
          if (names.insert(r.policy).second) out.policies.push_back(r.policy);
        } else if (it->second->events != r.events || it->second->excess != r.excess) {
          out.notes.push_back(folder.name + "'s " + r.policy + " run of pile " + std::to_string(r.pile) +
                              " differs from the one kept (events " + std::to_string(r.events) + " against " +
                              std::to_string(it->second->events) + ")");
        }
        continue;
      }
      std::string name = r.policy;
      if (&folder != &first) {  // where that name is another folder's, the folder names it
        if (!label.empty()) name += " " + label;
        if (!mine.count(name) && names.count(name)) name = r.policy + " " + folder.name;
      }
      mine.insert(name);
      BenchmarkRun renamed = r;
      renamed.policy = name;
      out.runs.push_back(renamed);
      if (names.insert(name).second) out.policies.push_back(name);
    }
  }
  return out;
}

}  // namespace sda
