// Exit codes of every sdafarm program, in one place.
#pragma once

namespace sda::cli {

inline constexpr int kExitOk = 0;
// The answer is no: `plan`/`sda-coordinator` found no order without an infinite-cost step,
// `scene check` found problems, `predict` was rejected, `replay`'s log ends before the plan.
inline constexpr int kExitNo = 1;
inline constexpr int kExitError = 2;  // bad flags or input, or an error while running

}  // namespace sda::cli
