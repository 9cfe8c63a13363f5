// Comparing what two sessions decided: their /events and /command_reply
// messages, decoded with each file's own schema.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "backend/core/status.h"
#include "backend/io/session/mcap_reader.h"

namespace attendant::session {

struct DiffOptions {
  std::vector<std::string> topics = {"/events", "/command_reply"};
  std::size_t max_reported = 50;  // differences printed per topic
};

struct TopicDiff {
  std::string topic;
  std::uint64_t count_a = 0;
  std::uint64_t count_b = 0;
  std::uint64_t differences = 0;   // messages only in a, only in b
  std::vector<std::string> lines;  // "- a[3] {...}", "+ b[4] {...}"
};

struct SessionDiff {
  std::vector<TopicDiff> topics;
  bool identical() const;
};

// One row of an alignment of two sequences: an element both have (a and b
// set, equal), or one only one of them has.
struct AlignedPair {
  std::optional<std::size_t> a;
  std::optional<std::size_t> b;
};

// Aligns `a` and `b` by longest common subsequence, in order: one extra
// element shows as one unpaired row, not a shifted tail. Sequences whose
// table would be too large (about 4 M cells) are aligned by position.
std::vector<AlignedPair> alignSequences(const std::vector<std::string>& a,
                                        const std::vector<std::string>& b);

// Messages are compared by content in log-time order (text form of the
// decoded protobuf), aligned by longest common subsequence so that one
// extra event shows as one difference, not a shifted tail.
Result<SessionDiff> diffSessions(const mcap::McapReader& a, const mcap::McapReader& b,
                                 const DiffOptions& options = {});
std::string formatDiff(const SessionDiff& diff, const std::string& name_a,
                       const std::string& name_b);

}  // namespace attendant::session
