// Tests common/farm/farm_key.h and message_seal.h: a farm key survives its file, a bad file is
// named, and sealed control-plane messages pass only with the same key, unaltered, once.
#include "common/farm/farm_key.h"

#include <sys/stat.h>
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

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
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("short.key: messages missing")));
  std::string bad = text;
  bad.replace(bad.find("server_public ") + 14, 3, "~~~");
  EXPECT_THAT([&] { parse_farm_key(bad, "bad.key"); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("bad.key:2: server_public must be")));
  EXPECT_THAT([&] { parse_farm_key(text + "colour blue\n", "extra.key"); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("extra.key:7: unknown name 'colour'")));
}

// The last round's hole: a file without its messages line but with another line twice loaded
// with an all-zero HMAC key, which any stranger can seal with.
TEST(FarmKey, FailsClosedOnARepeatedMissingOrAllZeroPart) {
  const std::string text = to_text(generate_farm_key());
  const std::size_t messages = text.find("messages");
  const std::string line2 = text.substr(text.find("server_public"),
                                        text.find('\n', text.find("server_public")) - text.find("server_public") + 1);
  EXPECT_THAT([&] { parse_farm_key(text.substr(0, messages) + line2, "twice.key"); },
              ::testing::ThrowsMessage<std::runtime_error>(
                  HasSubstr("twice.key:6: server_public given twice (first on line 2)")));
  const std::string zeros = text.substr(0, messages) + "messages " + std::string(64, '0') + "\n";
  EXPECT_THAT([&] { parse_farm_key(zeros, "zero.key"); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("zero.key:6: messages is all zeros")));
  std::string zero_curve = text;  // Z85 '0' is the digit of value 0: forty of them are 32 zero bytes
  zero_curve.replace(zero_curve.find("client_secret ") + 14, 40, std::string(40, '0'));
  EXPECT_THAT([&] { parse_farm_key(zero_curve, "zero-curve.key"); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("zero-curve.key:5: client_secret is all zeros")));
  const std::string lacking = text.substr(0, text.find("client_public")) + text.substr(messages);
  EXPECT_THAT([&] { parse_farm_key(lacking, "lacking.key"); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("client_public, client_secret missing")));
}

class FarmKeyFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("sda-farm-key-file-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text, mode_t mode) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    chmod(path.c_str(), mode);
    return path;
  }
  std::filesystem::path dir_;
};

TEST_F(FarmKeyFile, OnlyAPrivateSmallRegularFileIsRead) {
  const FarmKey key = generate_farm_key();
  const std::string private_key = write("private.key", to_text(key), 0600);
  EXPECT_EQ(read_farm_key_file(private_key).message_key, key.message_key);
  for (const mode_t mode : {0644, 0640, 0777, 0602}) {
    const std::string open = write("open.key", to_text(key), mode);
    EXPECT_THAT([&] { read_farm_key_file(open); },
                ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("readable or writable by others")))
        << std::oct << mode;
  }
  const std::string big = write("big.key", to_text(key) + std::string(kMaxKeyFileBytes, '#'), 0600);
  EXPECT_THAT([&] { read_farm_key_file(big); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("more than a key's 4096")));
  // An endless device is refused before a byte of it is read (it once read until killed).
  EXPECT_THAT([&] { read_farm_key_file("/dev/zero"); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("/dev/zero: not a regular file")));
  EXPECT_THAT([&] { read_farm_key_file(""); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("--farm-key is empty")));
}

TEST_F(FarmKeyFile, AnEmptyFlagOrVariableIsAnErrorAndAbsenceIsNoKey) {
  ::unsetenv("SDA_FARM_KEY");
  EXPECT_FALSE(farm_key_from(std::nullopt).has_value());
  EXPECT_THROW(farm_key_from(std::string()), std::runtime_error);
  ::setenv("SDA_FARM_KEY", "", 1);
  EXPECT_THAT([&] { farm_key_from(std::nullopt); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("$SDA_FARM_KEY is set but empty")));
  const FarmKey key = generate_farm_key();
  ::setenv("SDA_FARM_KEY", to_text(key).c_str(), 1);
  EXPECT_EQ(farm_key_from(std::nullopt)->message_key, key.message_key);
  ::unsetenv("SDA_FARM_KEY");
}

// Returns once the wall clock has passed the microsecond it reads now: what a receiver started
// later than a capture needs, waited for rather than slept.
void wait_for_the_clock_to_move() {
  const auto now = [] {
    return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch());
  };
  const auto start = now();
  while (now() <= start) std::this_thread::yield();
}

std::vector<std::uint8_t> some_message() {
  bound_t bound{};
  bound.farm_id = "sda";
  bound.limit = 3.5;
  return encode(bound);
}

TEST(MessageSeal, OnlyTheSameKeyOpensAnUnalteredMessageAndOnlyOnce) {
  const FarmKey key = generate_farm_key();
  MessageSeal receiver(key), sender(key), stranger(generate_farm_key());
  const auto message = some_message();
  const auto sealed = sender.seal("SDA_BOUND", message);
  SealRefusal why;
  EXPECT_EQ(receiver.open("SDA_BOUND", sealed.data(), sealed.size(), why), static_cast<long>(message.size()));
  EXPECT_EQ(receiver.open("SDA_BOUND", sealed.data(), sealed.size(), why), -1);  // the same bytes again
  EXPECT_EQ(why, SealRefusal::replayed);
  const auto second = sender.seal("SDA_BOUND", message);
  // The channel is in the tag: one of the same length, so that its name counts, not its length.
  EXPECT_THAT(receiver.open("SDA_CACHE", second.data(), second.size(), why), -1);
  EXPECT_EQ(why, SealRefusal::wrong_key);
  auto altered = second;
  altered[20] ^= 1;  // in the message
  EXPECT_EQ(receiver.open("SDA_BOUND", altered.data(), altered.size(), why), -1);
  EXPECT_EQ(why, SealRefusal::wrong_key);
  const auto foreign = stranger.seal("SDA_BOUND", message);
  EXPECT_EQ(receiver.open("SDA_BOUND", foreign.data(), foreign.size(), why), -1);  // another farm's key
  EXPECT_EQ(why, SealRefusal::wrong_key);
  EXPECT_EQ(receiver.open("SDA_BOUND", message.data(), 20, why), -1);  // no room for a tag at all
  EXPECT_EQ(why, SealRefusal::untagged);
  EXPECT_EQ(receiver.open("SDA_BOUND", second.data(), second.size(), why), static_cast<long>(message.size()));
}

TEST(MessageSeal, AnOlderCounterAfterANewerOneIsAReplay) {
  const FarmKey key = generate_farm_key();
  MessageSeal receiver(key), sender(key);
  const auto first = sender.seal("SDA_BOUND", some_message()), second = sender.seal("SDA_BOUND", some_message());
  SealRefusal why;
  EXPECT_GT(receiver.open("SDA_BOUND", second.data(), second.size(), why), 0);
  EXPECT_EQ(receiver.open("SDA_BOUND", first.data(), first.size(), why), -1);  // counter 1 after counter 2
  EXPECT_EQ(why, SealRefusal::replayed);
}

TEST(MessageSeal, AMessageOlderOrNewerThanTheMinuteIsStale) {
  const FarmKey key = generate_farm_key();
  std::int64_t now = 1'800'000'000'000'000;  // [µs] a receiver's clock
  std::int64_t sender_clock = now;
  MessageSeal receiver(key, [&] { return now; }), sender(key, [&] { return sender_clock; });
  now += 1'000'000;  // the receiver has listened for a second
  SealRefusal why;
  sender_clock = now - 61'000'000;  // sealed 61 s ago: outside the freshness window
  const auto old = sender.seal("SDA_BOUND", some_message());
  EXPECT_EQ(receiver.open("SDA_BOUND", old.data(), old.size(), why), -1);
  EXPECT_EQ(why, SealRefusal::stale);
  sender_clock = now + 61'000'000;  // a clock a minute ahead
  const auto ahead = sender.seal("SDA_BOUND", some_message());
  EXPECT_EQ(receiver.open("SDA_BOUND", ahead.data(), ahead.size(), why), -1);
  EXPECT_EQ(why, SealRefusal::stale);
  sender_clock = now - 59'000'000;  // inside the window, but sent before the receiver started
  const auto before = sender.seal("SDA_BOUND", some_message());
  EXPECT_EQ(receiver.open("SDA_BOUND", before.data(), before.size(), why), -1);
  EXPECT_EQ(why, SealRefusal::before_start);
  sender_clock = now;
  const auto fresh = sender.seal("SDA_BOUND", some_message());
  EXPECT_GT(receiver.open("SDA_BOUND", fresh.data(), fresh.size(), why), 0);
  EXPECT_EQ(why, SealRefusal::none);
}

// The last round's replay: bytes captured inside the minute and re-sent to a receiver that had
// not heard their sender yet were taken (a dead coordinator listed as planning).
TEST(MessageSeal, ACaptureResentToANewReceiverIsRefused) {
  const FarmKey key = generate_farm_key();
  MessageSeal sender(key), early(key);
  const auto captured = sender.seal("SDA_HEARTBEAT", some_message());
  SealRefusal why;
  EXPECT_GT(early.open("SDA_HEARTBEAT", captured.data(), captured.size(), why), 0);  // heard live
  wait_for_the_clock_to_move();                                                      // past the capture
  MessageSeal late(key);  // started after the capture was made
  EXPECT_EQ(late.open("SDA_HEARTBEAT", captured.data(), captured.size(), why), -1);
  EXPECT_EQ(why, SealRefusal::before_start);
  const auto live = sender.seal("SDA_HEARTBEAT", some_message());  // what the sender says now still counts
  EXPECT_GT(late.open("SDA_HEARTBEAT", live.data(), live.size(), why), 0);
}

TEST(MessageSeal, ALogIsReadByItsTagsAndCountersNotTheClock) {
  const FarmKey key = generate_farm_key();
  std::int64_t then = 1'000'000'000'000'000;  // [µs] long ago
  MessageSeal sender(key, [&] { return then; }), reader(key);
  const auto first = sender.seal("SDA_PLAN", some_message()), second = sender.seal("SDA_PLAN", some_message());
  SealRefusal why;
  EXPECT_EQ(reader.open("SDA_PLAN", first.data(), first.size(), why), -1);  // live, it is stale
  EXPECT_EQ(why, SealRefusal::stale);
  EXPECT_GT(reader.open_logged("SDA_PLAN", first.data(), first.size(), why), 0);
  EXPECT_GT(reader.open_logged("SDA_PLAN", second.data(), second.size(), why), 0);
  EXPECT_EQ(reader.open_logged("SDA_PLAN", first.data(), first.size(), why), -1);  // spliced in again
  EXPECT_EQ(why, SealRefusal::replayed);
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
  bus.publish(kBoundChannel, bound);                 // ours: delivered
  bus.publish_bytes(kBoundChannel, some_message());  // a stranger's, untagged: dropped
  MessageSeal theirs(generate_farm_key());           // the other farm's, tagged with its key
  bus.publish_bytes(kBoundChannel, theirs.seal(kBoundChannel, some_message()));
  while (bus.handle(50)) {
  }
  EXPECT_EQ(limits, std::vector<double>{2.5});
  EXPECT_EQ(bus.unauthenticated(), 2);
  EXPECT_EQ(bus.malformed(), 0);
}

TEST(MessageSeal, ACapturedMessageRepublishedOnABusIsCountedAndNeverDelivered) {
  const FarmKey key = generate_farm_key();
  MessageSeal before(key);
  const auto captured_early = before.seal(kBoundChannel, some_message());  // sealed before the bus started
  wait_for_the_clock_to_move();
  LcmBus bus("memq://");
  bus.authenticate_with(key);
  int delivered = 0;
  bus.subscribe<bound_t>(kBoundChannel, [&](const bound_t&) { ++delivered; });
  MessageSeal sender(key);
  const auto captured = sender.seal(kBoundChannel, some_message());
  bus.publish_bytes(kBoundChannel, captured);        // the original: delivered
  bus.publish_bytes(kBoundChannel, captured);        // the capture, re-published
  bus.publish_bytes(kBoundChannel, captured_early);  // a capture from before the bus started
  for (const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
       delivered + bus.unauthenticated() < 3 && std::chrono::steady_clock::now() < deadline;)
    bus.handle(50);
  EXPECT_EQ(delivered, 1);
  EXPECT_EQ(bus.refused(SealRefusal::replayed), 1);
  EXPECT_EQ(bus.refused(SealRefusal::before_start), 1);
  EXPECT_EQ(bus.unauthenticated(), 2);
}

TEST(MessageSeal, ALogPlayedBackOnABusIsOpenedByItsTagsAndCounterOrderNotTheClock) {
  // lcm-logplayer six minutes after the run: live, every message is refused as stale; read as a
  // log (farm status --from-log), the farm's messages are delivered in their counters' order,
  // and one spliced in again is still a replay.
  const FarmKey key = generate_farm_key();
  MessageSeal recorded(key, [] {
    return std::chrono::duration_cast<std::chrono::microseconds>(
               (std::chrono::system_clock::now() - std::chrono::minutes(6)).time_since_epoch())
        .count();
  });
  const auto first = recorded.seal(kBoundChannel, some_message());
  const auto second = recorded.seal(kBoundChannel, some_message());
  for (bool from_log : {false, true}) {
    SCOPED_TRACE(from_log ? "read as a log" : "live");
    LcmBus bus("memq://");
    bus.authenticate_with(key, from_log);
    int delivered = 0;
    bus.subscribe<bound_t>(kBoundChannel, [&](const bound_t&) { ++delivered; });
    for (const auto* bytes : {&first, &second, &first}) bus.publish_bytes(kBoundChannel, *bytes);
    for (const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
         delivered + bus.unauthenticated() < 3 && std::chrono::steady_clock::now() < deadline;)
      bus.handle(50);
    EXPECT_EQ(delivered, from_log ? 2 : 0);
    EXPECT_EQ(bus.refused(SealRefusal::stale), from_log ? 0 : 3);
    EXPECT_EQ(bus.refused(SealRefusal::replayed), from_log ? 1 : 0);
  }
}

// The last round's flood took a worker to 762 MB: the inbox holds at most kInboxBytes, and
// every message that did not fit is counted, none lost uncounted.
TEST(LcmBus, AFloodIsBoundedByTheInboxAndEveryDropIsCounted) {
  LcmBus bus("memq://");
  long delivered = 0;
  bus.subscribe<bound_t>(kBoundChannel, [&](const bound_t&) { ++delivered; });
  bound_t big{};
  big.farm_id = std::string(60'000, 'x');  // 60 kB, as the flood's
  const long sent = 1000;                  // 60 MB, nearly four times the inbox
  for (long i = 0; i < sent; ++i) bus.publish(kBoundChannel, big);
  // Nobody handles while the flood lasts: the inbox fills and the rest overflows.
  for (const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
       bus.overflowed() < sent - static_cast<long>(LcmBus::kInboxBytes / 60'000) &&
       std::chrono::steady_clock::now() < deadline;)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  while (bus.handle(200)) {
  }
  EXPECT_LE(delivered, static_cast<long>(LcmBus::kInboxBytes / 60'000));
  EXPECT_GT(delivered, 0);
  EXPECT_EQ(delivered + bus.overflowed(), sent);
}

}  // namespace
}  // namespace sda
