// Tests common/farm/farm_key.h and message_seal.h: a farm key survives its file, a bad file is
// named, and sealed control-plane messages pass only with the same key, unaltered, once.
#include "common/farm/farm_key.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/farm/lcm_bus.h"
#include "common/farm/message_seal.h"
#include "sda/bound_t.hpp"

namespace sda {
namespace {

using ::testing::HasSubstr;

TEST(FarmKey, ItsTextGivesTheSameKeyBackAndTwoKeysDiffer) {
  const FarmKey a = generate_farm_key(), b = generate_farm_key();
  const FarmKey back = parse_farm_key(to_text(a), "a.key");
  EXPECT_EQ(back.server_public, a.server_public);
  EXPECT_EQ(back.server_secret, a.server_secret);
  EXPECT_EQ(back.client_public, a.client_public);
  EXPECT_EQ(back.client_secret, a.client_secret);
  EXPECT_EQ(back.message_key, a.message_key);
  EXPECT_NE(a.server_secret, b.server_secret);
  EXPECT_NE(a.message_key, b.message_key);
}

TEST(FarmKey, ABadFileIsNamedWithItsLine) {
  std::string text = to_text(generate_farm_key());
  EXPECT_THAT([&] { parse_farm_key(text.substr(0, text.find("messages")), "short.key"); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("short.key: needs server_public")));
  std::string bad = text;
  bad.replace(bad.find("server_public ") + 14, 3, "~~~");
  EXPECT_THAT([&] { parse_farm_key(bad, "bad.key"); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("bad.key:2: server_public must be")));
  EXPECT_THAT([&] { parse_farm_key(text + "colour blue\n", "extra.key"); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("extra.key:7: unknown name 'colour'")));
}

std::vector<std::uint8_t> some_message() {
  bound_t bound{};
  bound.farm_id = "sda";
  bound.limit = 3.5;
  return encode(bound);
}

TEST(MessageSeal, OnlyTheSameKeyOpensAnUnalteredMessageAndOnlyOnce) {
  const FarmKey key = generate_farm_key();
  MessageSeal sender(key), receiver(key), stranger(generate_farm_key());
  const auto message = some_message();
  const auto sealed = sender.seal("SDA_BOUND", message);
  std::string why;
  EXPECT_EQ(receiver.open("SDA_BOUND", sealed.data(), sealed.size(), why), static_cast<long>(message.size()));
  EXPECT_EQ(receiver.open("SDA_BOUND", sealed.data(), sealed.size(), why), -1);  // the same bytes again
  EXPECT_EQ(why, "a replay");
  const auto second = sender.seal("SDA_BOUND", message);
  EXPECT_THAT(receiver.open("SDA_PLAN", second.data(), second.size(), why), -1);  // another channel
  EXPECT_EQ(why, "its tag is not this farm key's");
  auto altered = second;
  altered[20] ^= 1;  // in the message
  EXPECT_EQ(receiver.open("SDA_BOUND", altered.data(), altered.size(), why), -1);
  const auto foreign = stranger.seal("SDA_BOUND", message);
  EXPECT_EQ(receiver.open("SDA_BOUND", foreign.data(), foreign.size(), why), -1);  // another farm's key
  EXPECT_EQ(receiver.open("SDA_BOUND", message.data(), message.size(), why), -1);  // no tag at all
  EXPECT_EQ(receiver.open("SDA_BOUND", second.data(), second.size(), why), static_cast<long>(message.size()));
}

TEST(MessageSeal, AKeyedBusHandsOnItsFarmsMessagesAndCountsTheRest) {
  // Two farms with different keys on one group, one bus each: neither hears the other.
  const FarmKey ours = generate_farm_key();
  LcmBus bus("memq://");
  bus.authenticate_with(ours);
  std::vector<double> limits;
  bus.subscribe<bound_t>(kBoundChannel, [&](const bound_t& m) { limits.push_back(m.limit); });
  bound_t bound{};
  bound.farm_id = "sda";
  bound.limit = 2.5;
  bus.publish(kBoundChannel, bound);                       // ours: delivered
  bus.publish_bytes(kBoundChannel, some_message());        // a stranger's, untagged: dropped
  MessageSeal theirs(generate_farm_key());                 // the other farm's, tagged with its key
  bus.publish_bytes(kBoundChannel, theirs.seal(kBoundChannel, some_message()));
  while (bus.handle(50)) {
  }
  EXPECT_EQ(limits, std::vector<double>{2.5});
  EXPECT_EQ(bus.unauthenticated(), 2);
  EXPECT_EQ(bus.malformed(), 0);
}

}  // namespace
}  // namespace sda
