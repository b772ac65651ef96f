// Tests common/farm/wire_schema.h: the layouts are lcmtypes/ exactly, every message our encoders
// write walks to its end, and the lengths and counts that used to crash a process are refused
// before the generated decoder allocates or reads anything (issue 14's reproducers).
#include "common/farm/wire_schema.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>

#include "common/farm/wire.h"
#include "common/search/seeded_random.h"
#include "sda/bound_t.hpp"
#include "sda/cache_entry_t.hpp"
#include "sda/heartbeat_t.hpp"
#include "sda/plan_reply_t.hpp"
#include "sda/plan_request_t.hpp"
#include "sda/plan_summary_t.hpp"
#include "sda/progress_t.hpp"

namespace sda {
namespace {

using ::testing::HasSubstr;
using wire_schema::Field;
using wire_schema::Kind;
using wire_schema::Layout;

// lcm-gen's fingerprint of a struct, recomputed from a layout (lcmgen.c, lcm_struct_hash): the
// member names, the primitive types' names and the array dimensions, then the nested types'
// fingerprints added and the sum rotated left by one. Equal to getHash() only if the layout
// has the .lcm file's members, in its order, with its types and dimensions.
std::int64_t hash_update(std::int64_t v, char c) { return ((v << 8) ^ (v >> 55)) + c; }
std::int64_t hash_string(std::int64_t v, const std::string& s) {
  v = hash_update(v, static_cast<char>(s.size()));
  for (char c : s) v = hash_update(v, c);
  return v;
}
const char* lcm_type_name(Kind kind) {
  switch (kind) {
    case Kind::int8:
      return "int8_t";
    case Kind::int16:
      return "int16_t";
    case Kind::int32:
      return "int32_t";
    case Kind::int64:
      return "int64_t";
    case Kind::float64:
      return "double";
    case Kind::boolean:
      return "boolean";
    case Kind::byte:
      return "byte";
    case Kind::string:
      return "string";
    case Kind::nested:
      return nullptr;
  }
  return nullptr;
}
std::uint64_t fingerprint(const Layout& type) {
  std::int64_t v = 0x12345678;
  for (const Field& f : type.fields) {
    v = hash_string(v, f.name);
    if (const char* primitive = lcm_type_name(f.kind)) v = hash_string(v, primitive);
    const bool array = f.fixed_count > 0 || f.count_field;
    v = hash_update(v, array ? 1 : 0);
    if (array) {
      v = hash_update(v, f.count_field ? 1 : 0);  // LCM_CONST = 0, LCM_VAR = 1
      v = hash_string(v, f.count_field ? std::string(f.count_field) : std::to_string(f.fixed_count));
    }
  }
  std::uint64_t hash = static_cast<std::uint64_t>(v);
  for (const Field& f : type.fields)
    if (f.kind == Kind::nested) hash += fingerprint(*f.nested);
  return (hash << 1) + ((hash >> 63) & 1);
}

template <class Message>
void expect_layout_is_the_generated_type() {
  const Layout* layout = wire_schema::layout(Message::getTypeName());
  ASSERT_NE(layout, nullptr) << Message::getTypeName();
  EXPECT_EQ(static_cast<std::int64_t>(fingerprint(*layout)), Message::getHash()) << Message::getTypeName();
}

TEST(WireSchema, EveryLayoutHasItsLcmTypesFingerprint) {
  expect_layout_is_the_generated_type<bound_t>();
  expect_layout_is_the_generated_type<cache_entry_t>();
  expect_layout_is_the_generated_type<configuration_t>();
  expect_layout_is_the_generated_type<costs_t>();
  expect_layout_is_the_generated_type<heartbeat_t>();
  expect_layout_is_the_generated_type<job_t>();
  expect_layout_is_the_generated_type<outcome_t>();
  expect_layout_is_the_generated_type<plan_reply_t>();
  expect_layout_is_the_generated_type<plan_request_t>();
  expect_layout_is_the_generated_type<plan_summary_t>();
  expect_layout_is_the_generated_type<pose_t>();
  expect_layout_is_the_generated_type<progress_t>();
  expect_layout_is_the_generated_type<scene_blob_t>();
  expect_layout_is_the_generated_type<scene_file_t>();
  expect_layout_is_the_generated_type<work_request_t>();
  EXPECT_EQ(wire_schema::layout("nothing_t"), nullptr);
}

std::string random_text(SeededRandom& random) {
  std::string s(static_cast<std::size_t>(random.uniform() * 20), 'x');
  for (char& c : s) c = static_cast<char>('a' + static_cast<int>(random.uniform() * 26));
  return s;
}

configuration_t random_configuration(SeededRandom& random) {
  configuration_t c;
  c.num_objects = static_cast<std::int32_t>(random.uniform() * 6);
  for (int i = 0; i < c.num_objects; ++i) {
    c.objects.push_back(i);
    pose_t p{};
    p.orientation[0] = 1;
    c.poses.push_back(p);
  }
  return c;
}

template <class Message>
void expect_walks_to_its_end(const Message& m) {
  const auto bytes = encode(m);
  EXPECT_EQ(wire_schema::check(*wire_schema::layout(Message::getTypeName()), bytes.data(), bytes.size()), "")
      << Message::getTypeName() << ", " << bytes.size() << " bytes";
}

TEST(WireSchema, EveryEncodedMessageWalksToItsExactEnd) {
  SeededRandom random(14);
  for (int round = 0; round < 50; ++round) {
    job_t job{};
    job.farm_id = random_text(random);
    job.plan_id = random_text(random);
    job.scene_hash = random_text(random);
    job.configuration = random_configuration(random);
    expect_walks_to_its_end(job);

    outcome_t outcome{};
    outcome.worker_id = random_text(random);
    outcome.child = random_configuration(random);
    outcome.grasp = random_text(random);
    outcome.message = random_text(random);
    expect_walks_to_its_end(outcome);

    cache_entry_t entry{};
    entry.scene_hash = random_text(random);
    entry.configuration = random_configuration(random);
    entry.outcome = outcome;
    expect_walks_to_its_end(entry);

    scene_blob_t blob{};
    blob.yaml = random_text(random);
    blob.num_files = static_cast<std::int32_t>(random.uniform() * 3);
    for (int i = 0; i < blob.num_files; ++i) {
      scene_file_t file;
      file.path = random_text(random);
      file.size = static_cast<std::int32_t>(random.uniform() * 100);
      file.data.assign(static_cast<std::size_t>(file.size), 7);
      blob.files.push_back(file);
    }
    expect_walks_to_its_end(blob);

    work_request_t request{};
    request.worker_id = random_text(random);
    request.num_jobs = static_cast<std::int32_t>(random.uniform() * 5);
    request.jobs.assign(static_cast<std::size_t>(request.num_jobs), 3);
    expect_walks_to_its_end(request);

    plan_summary_t summary{};
    summary.scene_name = random_text(random);
    summary.num_steps = static_cast<std::int32_t>(random.uniform() * 5);
    for (int i = 0; i < summary.num_steps; ++i) {
      summary.object_names.push_back(random_text(random));
      summary.objects.push_back(i);
      summary.step_costs.push_back(1.5);
    }
    summary.status = random_text(random);
    expect_walks_to_its_end(summary);

    heartbeat_t beat{};
    beat.sender_id = random_text(random);
    beat.work_endpoint = random_text(random);
    expect_walks_to_its_end(beat);
    expect_walks_to_its_end(bound_t{});
    expect_walks_to_its_end(progress_t{});

    plan_request_t ask{};
    ask.client_id = random_text(random);
    ask.scene_yaml = random_text(random);
    ask.num_files = blob.num_files;
    ask.files = blob.files;
    ask.num_poses = static_cast<std::int32_t>(random.uniform() * 4);
    for (int i = 0; i < ask.num_poses; ++i) {
      ask.object_names.push_back(random_text(random));
      ask.poses.push_back(pose_t{});
    }
    ask.policy = random_text(random);
    expect_walks_to_its_end(ask);

    plan_reply_t reply{};
    reply.error = random_text(random);
    reply.num_choices = static_cast<std::int32_t>(random.uniform() * 4);
    for (int i = 0; i < reply.num_choices; ++i) {
      reply.choices.push_back(random_text(random));
      reply.choice_costs.push_back(0.5);
      reply.choice_grasps.push_back(random_text(random));
    }
    reply.num_steps = reply.num_choices;
    reply.order = reply.choices;
    reply.step_costs = reply.choice_costs;
    reply.num_left = static_cast<std::int32_t>(random.uniform() * 3);
    for (int i = 0; i < reply.num_left; ++i)
      for (auto* list : {&reply.left_objects, &reply.left_statuses, &reply.left_messages})
        list->push_back(random_text(random));
    expect_walks_to_its_end(reply);
  }
}

void put_int32(std::vector<std::uint8_t>& bytes, std::size_t at, std::uint32_t value) {
  for (int i = 0; i < 4; ++i) bytes[at + i] = static_cast<std::uint8_t>(value >> (24 - 8 * i));
}

TEST(WireSchema, AStringLengthOfInt32MinIsRefusedBeforeAnyRead) {
  // An SDA_BOUND whose farm_id length is INT32_MIN made bound_t::_decodeNoHash read 2 GiB past
  // its buffer, and every worker on the group segfaulted.
  bound_t bound;
  bound.farm_id = "sda";
  auto bytes = encode(bound);
  put_int32(bytes, 16, 0x80000000u);  // 8 bytes of fingerprint, 8 of utime, then the length
  EXPECT_THAT([&] { decode<bound_t>(bytes.data(), bytes.size(), "bound"); },
              ::testing::ThrowsMessage<WireError>(HasSubstr("string length -2147483648")));
}

TEST(WireSchema, ACountTooLargeForTheBytesLeftIsRefusedBeforeAllocating) {
  // An outcome whose child has 0x20000000 objects, in 154 bytes: the generated decoder resized
  // to 2 GB, then 4 × count wrapped as an int and passed its own length check.
  outcome_t outcome{};
  auto bytes = encode(outcome);
  // The child's num_objects follows 8 (hash) + 8 + 5 + 5 + 8 + 8 + 5 (empty strings) + 1 + 32.
  const std::size_t at = 8 + 8 + 5 + 5 + 8 + 8 + 5 + 1 + 32;
  ASSERT_EQ(bytes[at + 3], 0);
  put_int32(bytes, at, 0x20000000u);
  EXPECT_THAT([&] { decode<outcome_t>(bytes.data(), bytes.size(), "outcome"); },
              ::testing::ThrowsMessage<WireError>(HasSubstr("configuration_t.num_objects = 536870912 needs more")));
}

TEST(WireSchema, ANegativeCountIsRefused) {
  // A work request with num_jobs −1 ended the coordinator: std::vector::resize threw
  // length_error on its ZeroMQ thread.
  work_request_t request{};
  auto bytes = encode(request);
  const std::size_t at = bytes.size() - 4;  // num_jobs is last, with no jobs after it
  put_int32(bytes, at, 0xffffffffu);
  EXPECT_THAT([&] { decode<work_request_t>(bytes.data(), bytes.size(), "work request"); },
              ::testing::ThrowsMessage<WireError>(HasSubstr("num_jobs is negative")));
}

TEST(WireSchema, RandomBytesNeverPassWithoutBeingOneMessage) {
  // Flipping any byte of a valid job either still decodes to one job (a value changed) or is
  // refused as WireError: nothing else escapes, whatever the byte becomes.
  job_t job{};
  job.farm_id = "sda";
  job.configuration = random_configuration(*std::make_unique<SeededRandom>(3));
  const auto good = encode(job);
  SeededRandom random(5);
  int refused = 0;
  for (std::size_t i = 0; i < good.size(); ++i)
    for (int trial = 0; trial < 8; ++trial) {
      auto bytes = good;
      bytes[i] = static_cast<std::uint8_t>(random.uniform() * 256);
      try {
        decode<job_t>(bytes.data(), bytes.size(), "job");
      } catch (const WireError&) {
        ++refused;
      }
    }
  EXPECT_GT(refused, 0);
}

}  // namespace
}  // namespace sda
