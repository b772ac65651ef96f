#include "common/farm/wire_schema.h"

#include <map>

namespace sda::wire_schema {
namespace {

Field i8(const char* n) { return {n, Kind::int8}; }
Field i32(const char* n) { return {n, Kind::int32}; }
Field i64(const char* n) { return {n, Kind::int64}; }
Field f64(const char* n, int fixed = 0) { return {n, Kind::float64, nullptr, fixed}; }
Field flag(const char* n) { return {n, Kind::boolean}; }
Field str(const char* n) { return {n, Kind::string}; }
Field sub(const char* n, const Layout& l) { return {n, Kind::nested, &l}; }
Field array(Field f, const char* count) {
  f.count_field = count;
  return f;
}

// The tables below read as lcmtypes/ does, several fields a line: not for clang-format to redo.
// clang-format off
const Layout pose{"pose_t", {f64("position", 3), f64("orientation", 4)}};
const Layout configuration{"configuration_t",
                           {i32("num_objects"), array(i32("objects"), "num_objects"),
                            array(sub("poses", pose), "num_objects")}};
const Layout costs{"costs_t", {f64("pose_shift"), f64("path_length"), f64("swept_volume"), f64("weighted_swept_volume")}};
const Layout bound{"bound_t",
                   {i64("utime"), str("farm_id"), str("plan_id"), i64("seq"), f64("limit"), f64("best"), i32("top_k")}};
const Layout outcome{"outcome_t",
                     {i64("utime"), str("farm_id"), str("plan_id"), i64("seq"), i64("job_id"), str("worker_id"),
                      i8("status"), sub("costs", costs), sub("child", configuration), str("grasp"), str("message"),
                      f64("grasp_time"), f64("release_time"), f64("simulated_time"), f64("wall_time"), i64("steps"),
                      i32("num_attempts"), array(str("attempt_grasps"), "num_attempts"),
                      array(i8("attempt_statuses"), "num_attempts"), array(str("attempt_messages"), "num_attempts"),
                      array(f64("attempt_wall_times"), "num_attempts"), i32("num_dropped"),
                      array(i32("dropped_objects"), "num_dropped"), array(f64("dropped_fall_heights"), "num_dropped"),
                      array(f64("dropped_costs"), "num_dropped"), array(sub("dropped_left_at", pose), "num_dropped")}};
const Layout cache_entry{"cache_entry_t",
                         {i64("utime"), str("farm_id"), str("plan_id"), i64("seq"), str("scene_hash"),
                          sub("configuration", configuration), i32("active"), sub("outcome", outcome)}};
const Layout heartbeat{"heartbeat_t",
                       {i64("utime"), str("farm_id"), str("plan_id"), i64("seq"), str("sender_id"), i8("role"),
                        str("work_endpoint"), i32("threads"), i32("busy"), i64("refused"), str("engine"), i64("jobs")}};
const Layout job{"job_t",
                 {i64("utime"),           str("farm_id"),         str("plan_id"),         i64("seq"),
                  i64("job_id"),          str("scene_hash"),      str("engine"),          sub("configuration", configuration),
                  i32("active"),          i8("cost"),             f64("weights", 6),      f64("budget"),
                  f64("budget_offset"),   flag("live_bounds"),    flag("record_trajectories"),
                  flag("local"),          i64("priority"),        i32("samples"),         f64("position_noise"),
                  f64("rotation_noise"),  i64("sample_seed"),     i8("statistic"),        f64("quantile"),
                  i8("drops"),            sub("context", configuration)}};
const Layout plan_summary{"plan_summary_t",
                          {i64("utime"), str("farm_id"), str("plan_id"), i64("seq"), str("scene_name"),
                           i32("num_steps"), array(str("object_names"), "num_steps"),
                           array(i32("objects"), "num_steps"), array(f64("step_costs"), "num_steps"), f64("cost"),
                           str("status"), f64("lower_bound"), i64("simulated"), i64("full_tree"), f64("wall_time")}};
const Layout progress{"progress_t",
                      {i64("utime"), str("farm_id"), str("plan_id"), i64("seq"), i64("full_tree"), i64("simulated"),
                       i64("pruned"), i64("in_flight"), i32("workers"), f64("best_cost"), f64("lower_bound"),
                       f64("elapsed"), str("scene_name")}};
const Layout scene_file{"scene_file_t", {str("path"), i32("size"), array({"data", Kind::byte}, "size")}};
const Layout scene_blob{"scene_blob_t",
                        {i64("utime"), str("farm_id"), i64("seq"), str("hash"), str("name"), str("yaml"),
                         i32("num_files"), array(sub("files", scene_file), "num_files")}};
const Layout work_request{"work_request_t",
                          {i64("utime"), str("farm_id"), str("worker_id"), i64("seq"), i32("threads"),
                           i32("free_slots"), str("scene_hash"), str("engine"), i32("num_jobs"), array(i64("jobs"), "num_jobs")}};
const Layout plan_request{"plan_request_t",
                          {i64("utime"), str("farm_id"), str("plan_id"), i64("seq"), str("client_id"),
                           str("scene_hash"), str("scene_name"), str("scene_yaml"), i32("num_files"),
                           array(sub("files", scene_file), "num_files"), i32("num_poses"),
                           array(str("object_names"), "num_poses"), array(sub("poses", pose), "num_poses"),
                           i8("settle"), str("policy"), f64("time_limit"), f64("gap"), str("engine")}};
const Layout plan_reply{"plan_reply_t",
                        {i64("utime"), str("farm_id"), str("plan_id"), i64("seq"), str("client_id"), str("status"),
                         str("error"), str("scene_hash"), str("engine"), str("policy"), i32("num_choices"),
                         array(str("choices"), "num_choices"), array(f64("choice_costs"), "num_choices"),
                         array(str("choice_grasps"), "num_choices"), i32("num_steps"), array(str("order"), "num_steps"),
                         array(f64("step_costs"), "num_steps"), str("plan_status"), f64("lower_bound"), f64("gap"),
                         i32("num_left"), array(str("left_objects"), "num_left"),
                         array(str("left_statuses"), "num_left"), array(str("left_messages"), "num_left"),
                         i64("simulations"), i64("reused"), f64("planning_time")}};
// clang-format on

// The fewest bytes one element of a kind can take: what a count is checked against.
std::uint64_t least_size(const Field& f) {
  switch (f.kind) {
    case Kind::int8:
    case Kind::boolean:
    case Kind::byte:
      return 1;
    case Kind::int16:
      return 2;
    case Kind::int32:
    case Kind::string:  // its length
      return 4;
    case Kind::int64:
    case Kind::float64:
      return 8;
    case Kind::nested: {
      std::uint64_t sum = 0;
      for (const Field& g : f.nested->fields)
        if (!g.count_field) sum += least_size(g) * static_cast<std::uint64_t>(g.fixed_count > 0 ? g.fixed_count : 1);
      return sum;
    }
  }
  return 1;
}

class Walker {
 public:
  Walker(const std::uint8_t* bytes, std::size_t size) : bytes_(bytes), size_(size) {}

  std::string walk(const Layout& type) {
    std::map<std::string, std::int64_t> integers;  // this struct's integer fields, for counts
    for (const Field& f : type.fields) {
      std::int64_t count = f.fixed_count > 0 ? f.fixed_count : 1;
      if (f.count_field) {
        const auto it = integers.find(f.count_field);
        if (it == integers.end()) return std::string(type.name) + "." + f.name + ": no count field";
        count = it->second;
        if (count < 0)
          return std::string(type.name) + "." + f.count_field + " is negative (" + std::to_string(count) + ")";
        if (static_cast<std::uint64_t>(count) * least_size(f) > left())
          return std::string(type.name) + "." + f.count_field + " = " + std::to_string(count) +
                 " needs more than the " + std::to_string(left()) + " bytes left";
      }
      for (std::int64_t i = 0; i < count; ++i) {
        std::int64_t value = 0;
        if (std::string error = element(f, value); !error.empty())
          return std::string(type.name) + "." + f.name + ": " + error;
        if (count == 1 && !f.count_field && f.fixed_count == 0) integers[f.name] = value;
      }
    }
    return {};
  }

  std::size_t left() const { return size_ - at_; }

 private:
  // Reads one element of `f`; an integer's value lands in `value`.
  std::string element(const Field& f, std::int64_t& value) {
    switch (f.kind) {
      case Kind::int8:
      case Kind::boolean:
      case Kind::byte:
        return integer(1, value);
      case Kind::int16:
        return integer(2, value);
      case Kind::int32:
        return integer(4, value);
      case Kind::int64:
      case Kind::float64:
        return integer(8, value);
      case Kind::string: {
        if (std::string error = integer(4, value); !error.empty()) return error;
        // A length counts the terminating NUL: 0 or less is never written.
        if (value < 1 || static_cast<std::uint64_t>(value) > left())
          return "string length " + std::to_string(value) + " with " + std::to_string(left()) + " bytes left";
        at_ += static_cast<std::size_t>(value);
        return {};
      }
      case Kind::nested:
        return walk(*f.nested);
    }
    return "unknown field kind";
  }

  // A big-endian signed integer of `width` bytes.
  std::string integer(std::size_t width, std::int64_t& value) {
    if (left() < width) return "truncated";
    std::uint64_t u = 0;
    for (std::size_t i = 0; i < width; ++i) u = (u << 8) | bytes_[at_ + i];
    at_ += width;
    const unsigned shift = static_cast<unsigned>(64 - 8 * width);
    value = static_cast<std::int64_t>(u << shift) >> shift;  // sign-extend
    return {};
  }

  const std::uint8_t* bytes_;
  std::size_t size_;
  std::size_t at_ = 0;
};

}  // namespace

const Layout* layout(const std::string& type) {
  static const std::map<std::string, const Layout*> all{{bound.name, &bound},
                                                        {cache_entry.name, &cache_entry},
                                                        {configuration.name, &configuration},
                                                        {costs.name, &costs},
                                                        {heartbeat.name, &heartbeat},
                                                        {job.name, &job},
                                                        {outcome.name, &outcome},
                                                        {plan_reply.name, &plan_reply},
                                                        {plan_request.name, &plan_request},
                                                        {plan_summary.name, &plan_summary},
                                                        {pose.name, &pose},
                                                        {progress.name, &progress},
                                                        {scene_blob.name, &scene_blob},
                                                        {scene_file.name, &scene_file},
                                                        {work_request.name, &work_request}};
  const auto it = all.find(type);
  return it == all.end() ? nullptr : it->second;
}

std::string check(const Layout& type, const std::uint8_t* bytes, std::size_t size) {
  if (size < 8) return "shorter than its 8-byte type hash";
  Walker walker(bytes + 8, size - 8);
  if (std::string error = walker.walk(type); !error.empty()) return error;
  if (walker.left() != 0) return std::to_string(walker.left()) + " bytes after the message";
  return {};
}

}  // namespace sda::wire_schema
