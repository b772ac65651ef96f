// Tests apps/cli/command.h: what every command does with its command line — the exit code, and
// what goes to stdout and stderr — before and around its own `run`.
#include "apps/cli/command.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <iostream>
#include <sstream>
#include <stdexcept>

#include "apps/cli/exit_codes.h"
#include "apps/cli/usage_error.h"

namespace sda::cli {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// Runs `command` on `args`, capturing what it prints.
struct Ran {
  int code;
  std::string out, err;
};
Ran ran(const Command& command, const std::vector<std::string>& args) {
  std::ostringstream out, err;
  std::streambuf* old_out = std::cout.rdbuf(out.rdbuf());
  std::streambuf* old_err = std::cerr.rdbuf(err.rdbuf());
  const int code = run_command(command, args);
  std::cout.rdbuf(old_out);
  std::cerr.rdbuf(old_err);
  return {code, out.str(), err.str()};
}

// A command with one positional file and a --count flag; `run` says what it was given.
Command counting(int& count, std::string& seen) {
  Command c{"sda count", "sda count FILE", "counts", "file"};
  c.notes = "\nexit codes: 0 counted, 2 error\n";
  c.options = [&count](boost::program_options::options_description& o) {
    o.add_options()("count", boost::program_options::value(&count)->default_value(1), "how many");
  };
  c.run = [&count, &seen](const CommandLine& line) {
    if (count < 0) throw UsageError("--count must not be negative");
    if (count == 99) throw std::runtime_error("the disk is full");
    seen = line.vm["file"].as<std::string>() + " x" + std::to_string(count) + " by " + line.name;
    return kExitOk;
  };
  return c;
}

TEST(Command, ParsedArgumentsReachRun) {
  int count = 0;
  std::string seen;
  const Ran r = ran(counting(count, seen), {"a.yaml", "--count", "3"});
  EXPECT_EQ(r.code, kExitOk);
  EXPECT_EQ(seen, "a.yaml x3 by sda count");
  EXPECT_EQ(r.err, "");
}

TEST(Command, HelpPrintsTheUsageTheOptionsAndTheNotesAndRunsNothing) {
  int count = 0;
  std::string seen;
  const Ran r = ran(counting(count, seen), {"--help"});
  EXPECT_EQ(r.code, kExitOk);
  EXPECT_THAT(r.out, HasSubstr("sda count FILE — counts"));
  EXPECT_THAT(r.out, HasSubstr("--count"));
  EXPECT_THAT(r.out, HasSubstr("exit codes: 0 counted"));
  EXPECT_EQ(seen, "");
}

TEST(Command, UsageErrorsNameTheCommandAndExit2WithoutRunning) {
  int count = 0;
  std::string seen;
  const Command c = counting(count, seen);
  const Ran missing = ran(c, {});
  EXPECT_EQ(missing.code, kExitError);
  EXPECT_THAT(missing.err, HasSubstr("sda count: expected `sda count FILE`"));
  const Ran unknown = ran(c, {"a.yaml", "--frobnicate"});
  EXPECT_EQ(unknown.code, kExitError);
  EXPECT_THAT(unknown.err, HasSubstr("sda count: unrecognised option '--frobnicate'"));
  const Ran two = ran(c, {"a.yaml", "b.yaml"});
  EXPECT_EQ(two.code, kExitError);
  EXPECT_THAT(two.err, HasSubstr("too many positional options"));
  const Ran bad_value = ran(c, {"a.yaml", "--count", "many"});
  EXPECT_EQ(bad_value.code, kExitError);
  EXPECT_THAT(bad_value.err, HasSubstr("sda count: the argument ('many') for option '--count' is invalid"));
  EXPECT_EQ(seen, "");
}

TEST(Command, WhatRunThrowsBecomesOneLineAndExit2) {
  int count = 0;
  std::string seen;
  const Command c = counting(count, seen);
  const Ran usage = ran(c, {"a.yaml", "--count", "-1"});
  EXPECT_EQ(usage.code, kExitError);
  EXPECT_EQ(usage.err, "sda count: --count must not be negative\n");
  const Ran failure = ran(c, {"a.yaml", "--count", "99"});
  EXPECT_EQ(failure.code, kExitError);
  EXPECT_EQ(failure.err, "sda count: the disk is full\n");
}

TEST(Command, WithoutPositionalArgumentsAnyIsRefused) {
  Command c{"sda-worker", "sda-worker", "works"};
  bool ran_it = false;
  c.run = [&ran_it](const CommandLine&) {
    ran_it = true;
    return kExitOk;
  };
  const Ran stray = ran(c, {"scene.yaml"});
  EXPECT_EQ(stray.code, kExitError);
  EXPECT_FALSE(ran_it);
  EXPECT_EQ(ran(c, {}).code, kExitOk);
  EXPECT_TRUE(ran_it);
}

TEST(Command, AnyNumberOfPositionalArgumentsCanBeTakenAndAMissingOneToldInItsOwnWords) {
  Command c{"sda compare", "sda compare SCENE...", "compares", "scene"};
  c.max_positional = -1;
  c.missing = "expected one or more SCENE files";
  std::size_t given = 0;
  c.run = [&given](const CommandLine& line) {
    given = line.vm["scene"].as<std::vector<std::string>>().size();
    return kExitOk;
  };
  EXPECT_EQ(ran(c, {"a", "b", "c"}).code, kExitOk);
  EXPECT_EQ(given, 3u);
  const Ran none = ran(c, {});
  EXPECT_EQ(none.code, kExitError);
  EXPECT_THAT(none.err, HasSubstr("sda compare: expected one or more SCENE files"));
  EXPECT_THAT(none.err, Not(HasSubstr("expected `")));
}

}  // namespace
}  // namespace sda::cli
