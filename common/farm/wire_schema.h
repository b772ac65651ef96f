// A bounded walk over LCM-encoded bytes, run before the generated decoder sees them.
// The decoders lcm-gen writes trust every length and count they read: a string length of
// INT32_MIN over-reads 2 GiB, a count of 0x20000000 allocates 2 GB and then overflows the
// int that checks it. Here each length and count is checked against the bytes left, in 64-bit
// arithmetic, before anything is allocated. The layouts mirror lcmtypes/*.lcm; the test
// WireSchema.EveryEncodedMessageWalksToItsExactEnd keeps them in step with the generated code.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace sda::wire_schema {

enum class Kind { int8, int16, int32, int64, float64, boolean, byte, string, nested };

struct Layout;

struct Field {
  const char* name;
  Kind kind;
  const Layout* nested = nullptr;     // for Kind::nested
  int fixed_count = 0;                // > 0: an array of this many
  const char* count_field = nullptr;  // an array as long as this earlier integer field
};

struct Layout {
  const char* name;
  std::vector<Field> fields;
};

// The layouts of lcmtypes/, by type name ("job_t"); nullptr for a name that is not one.
const Layout* layout(const std::string& type);

// Empty when `bytes` hold exactly one well-formed message of `type` (its 8-byte hash
// included, not checked here: the generated decoder does that); otherwise what is wrong.
std::string check(const Layout& type, const std::uint8_t* bytes, std::size_t size);

}  // namespace sda::wire_schema
