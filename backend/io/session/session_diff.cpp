#include "backend/io/session/session_diff.h"

#include <google/protobuf/message.h>

#include <algorithm>
#include <sstream>

#include "backend/io/session/message_decoder.h"

namespace attendant::session {
namespace {

// Alignment tables above this many cells fall back to comparing by position.
constexpr std::size_t kMaxLcsCells = 4'000'000;

Result<std::vector<std::string>> messagesAsText(const mcap::McapReader& reader,
                                                const std::string& topic) {
  std::vector<std::string> out;
  const mcap::Channel* channel = reader.findChannel(topic);
  if (channel == nullptr) return out;  // not recorded: compares as empty
  MessageDecoder decoder(reader);
  mcap::ReadOptions options;
  options.channels = {channel->id};
  Status decode_status;
  Status status = reader.readMessages(options, [&](const mcap::Message& message) {
    auto decoded = decoder.decode(message);
    if (!decoded.isOk()) {
      decode_status = decoded.status();
      return false;
    }
    out.push_back("{" + decoded.value()->ShortDebugString() + "}");
    return true;
  });
  if (!status.isOk()) return status;
  if (!decode_status.isOk()) return decode_status;
  return out;
}

void report(TopicDiff* diff, std::size_t max_reported, const std::string& line) {
  ++diff->differences;
  if (diff->lines.size() < max_reported) diff->lines.push_back(line);
}

std::vector<AlignedPair> alignByPosition(const std::vector<std::string>& a,
                                         const std::vector<std::string>& b) {
  const std::size_t n = a.size();
  const std::size_t m = b.size();
  std::vector<AlignedPair> out;
  for (std::size_t i = 0; i < std::max(n, m); ++i) {
    if (i < n && i < m && a[i] == b[i]) {
      out.push_back({i, i});
      continue;
    }
    if (i < n) out.push_back({i, std::nullopt});
    if (i < m) out.push_back({std::nullopt, i});
  }
  return out;
}

std::vector<AlignedPair> alignByLcs(const std::vector<std::string>& a,
                                    const std::vector<std::string>& b) {
  const std::size_t n = a.size();
  const std::size_t m = b.size();
  // suffix[i][j]: LCS length of a[i..] and b[j..].
  std::vector<std::uint32_t> suffix((n + 1) * (m + 1), 0);
  auto at = [m](std::size_t i, std::size_t j) { return i * (m + 1) + j; };
  for (std::size_t i = n; i-- > 0;) {
    for (std::size_t j = m; j-- > 0;) {
      suffix[at(i, j)] = a[i] == b[j] ? suffix[at(i + 1, j + 1)] + 1
                                      : std::max(suffix[at(i + 1, j)], suffix[at(i, j + 1)]);
    }
  }
  std::vector<AlignedPair> out;
  std::size_t i = 0;
  std::size_t j = 0;
  while (i < n || j < m) {
    if (i < n && j < m && a[i] == b[j]) {
      out.push_back({i++, j++});
    } else if (j == m || (i < n && suffix[at(i + 1, j)] >= suffix[at(i, j + 1)])) {
      out.push_back({i++, std::nullopt});
    } else {
      out.push_back({std::nullopt, j++});
    }
  }
  return out;
}

}  // namespace

std::vector<AlignedPair> alignSequences(const std::vector<std::string>& a,
                                        const std::vector<std::string>& b) {
  if ((a.size() + 1) * (b.size() + 1) <= kMaxLcsCells) return alignByLcs(a, b);
  return alignByPosition(a, b);
}

bool SessionDiff::identical() const {
  return std::all_of(topics.begin(), topics.end(),
                     [](const TopicDiff& t) { return t.differences == 0; });
}

Result<SessionDiff> diffSessions(const mcap::McapReader& a, const mcap::McapReader& b,
                                 const DiffOptions& options) {
  SessionDiff diff;
  for (const auto& topic : options.topics) {
    auto in_a = messagesAsText(a, topic);
    if (!in_a.isOk()) return in_a.status();
    auto in_b = messagesAsText(b, topic);
    if (!in_b.isOk()) return in_b.status();
    TopicDiff result;
    result.topic = topic;
    result.count_a = in_a.value().size();
    result.count_b = in_b.value().size();
    for (const AlignedPair& row : alignSequences(in_a.value(), in_b.value())) {
      if (row.a && row.b) continue;
      if (row.a) {
        report(&result, options.max_reported,
               "- a[" + std::to_string(*row.a) + "] " + in_a.value()[*row.a]);
      } else {
        report(&result, options.max_reported,
               "+ b[" + std::to_string(*row.b) + "] " + in_b.value()[*row.b]);
      }
    }
    diff.topics.push_back(std::move(result));
  }
  return diff;
}

std::string formatDiff(const SessionDiff& diff, const std::string& name_a,
                       const std::string& name_b) {
  std::ostringstream out;
  out << "a: " << name_a << "\nb: " << name_b << "\n";
  for (const auto& topic : diff.topics) {
    out << topic.topic << ": " << topic.count_a << " vs " << topic.count_b << " messages, ";
    if (topic.differences == 0) {
      out << "identical\n";
      continue;
    }
    out << topic.differences << " differ\n";
    for (const auto& line : topic.lines) out << "  " << line << "\n";
    if (topic.differences > topic.lines.size()) {
      out << "  ... " << topic.differences - topic.lines.size() << " more\n";
    }
  }
  out << (diff.identical() ? "sessions agree\n" : "sessions differ\n");
  return out.str();
}

}  // namespace attendant::session
