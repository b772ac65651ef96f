// Exit codes of every sdafarm program, in one place.
#pragma once

namespace sda::cli {

inline constexpr int kExitOk = 0;
// The answer is no: `plan`/`sda-coordinator` found no order without an infinite-cost step,
// `scene check` found problems, `predict` was rejected, `replay`'s log ends before the plan.
inline constexpr int kExitNo = 1;
inline constexpr int kExitError = 2;  // bad flags or input, or an error while running
// `plan`/`sda-coordinator` stopped at --time-limit or on SIGINT/SIGTERM: the plan printed is the
// best found, with its proven gap, not an optimum (nor one within --gap). `benchmark` stopped
// on SIGINT/SIGTERM: its table holds the piles it finished.
inline constexpr int kExitUnproven = 3;

}  // namespace sda::cli
