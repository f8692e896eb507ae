// Exit codes of every gazelight subcommand (0 ok, 1 runtime failure, 2 bad input).
#pragma once

namespace gazelight::apps {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;

}  // namespace gazelight::apps
