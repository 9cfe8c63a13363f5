// The tools behind attendant-session: info, diff, CSV export, and the
// executable's exit codes.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "backend/io/session/csv_export.h"
#include "backend/io/session/session_diff.h"
#include "backend/io/session/session_info.h"
#include "backend/io/session/session_writer.h"
#include "tests/backend/io/session/sample_session.h"
#include "tests/support/run_command.h"
#include "tests/support/test_paths.h"

namespace attendant {
namespace {

using Outcome = testing::CommandOutcome;

Outcome runTool(const std::string& arguments) {
  return testing::runCommand(ATTENDANT_SESSION_BIN, arguments);
}

// A session with chosen events and replies, plus some IMU samples.
void writeDecisions(const std::string& path, const std::vector<std::string>& event_details,
                    const std::vector<bool>& replies) {
  auto writer = session::SessionWriter::create(path, {});
  ASSERT_TRUE(writer.isOk()) << writer.status().message();
  const TopicInfo& events = *findTopic("/events");
  const TopicInfo& reply_topic = *findTopic("/command_reply");
  const TopicInfo& imu_topic = *findTopic("/imu");
  std::int64_t t = 1'000'000;
  for (int i = 0; i < 20; ++i) {
    msg::Imu imu;
    imu.header.stamp = Stamp::fromNanoseconds(t);
    imu.pitch = 0.125 * i;
    imu.linear_acceleration = {0.0, 0.0, 9.81};
    ASSERT_TRUE(writer.value()
                    ->write(imu_topic, imu_topic.encode(&imu), imu.header.stamp, imu.header.stamp)
                    .isOk());
    t += 10'000'000;
  }
  for (std::size_t i = 0; i < event_details.size(); ++i) {
    msg::Event event;
    event.header.stamp = Stamp::fromNanoseconds(t);
    event.kind = "state";
    event.detail = event_details[i];
    ASSERT_TRUE(writer.value()
                    ->write(events, events.encode(&event), event.header.stamp, event.header.stamp)
                    .isOk());
    t += 1'000'000;
  }
  for (std::size_t i = 0; i < replies.size(); ++i) {
    msg::CommandReply reply;
    reply.command_id = i + 1;
    reply.accepted = replies[i];
    const Stamp at = Stamp::fromNanoseconds(t);
    ASSERT_TRUE(writer.value()->write(reply_topic, reply_topic.encode(&reply), at, at).isOk());
    t += 1'000'000;
  }
  ASSERT_TRUE(writer.value()->close().isOk());
}

std::unique_ptr<mcap::McapReader> open(const std::string& path) {
  auto reader = mcap::McapReader::open(path);
  EXPECT_TRUE(reader.isOk()) << reader.status().message();
  return reader.isOk() ? std::move(reader).value() : nullptr;
}

TEST(SessionToolsTest, DiffFindsTheExtraAndChangedDecisions) {
  const std::string dir = testing::scratchDir("SessionToolsTest_Diff");
  writeDecisions(dir + "/a.mcap", {"waiting", "pushing", "stopped"}, {true, false});
  writeDecisions(dir + "/b.mcap", {"waiting", "pushing", "stopped"}, {true, false});
  writeDecisions(dir + "/c.mcap", {"waiting", "turning", "pushing", "stopped"}, {true, true});
  auto a = open(dir + "/a.mcap");
  auto b = open(dir + "/b.mcap");
  auto c = open(dir + "/c.mcap");
  ASSERT_TRUE(a && b && c);

  auto same = session::diffSessions(*a, *b);
  ASSERT_TRUE(same.isOk());
  EXPECT_TRUE(same.value().identical());

  auto differ = session::diffSessions(*a, *c);
  ASSERT_TRUE(differ.isOk());
  EXPECT_FALSE(differ.value().identical());
  ASSERT_EQ(differ.value().topics.size(), 2u);
  const auto& events = differ.value().topics[0];
  EXPECT_EQ(events.topic, "/events");
  // One inserted event, not a shifted tail: the alignment finds it. The
  // events differ also in their stamps after the insertion.
  EXPECT_GE(events.differences, 1u);
  const std::string text = session::formatDiff(differ.value(), "a", "c");
  EXPECT_NE(text.find("turning"), std::string::npos) << text;
  EXPECT_NE(text.find("sessions differ"), std::string::npos);
  const auto& replies = differ.value().topics[1];
  EXPECT_EQ(replies.count_a, 2u);
  EXPECT_GE(replies.differences, 2u);  // reply 2 accepted in c: one removed, one added

  EXPECT_EQ(runTool("diff " + dir + "/a.mcap " + dir + "/b.mcap").exit_code, 0);
  const Outcome tool = runTool("diff " + dir + "/a.mcap " + dir + "/c.mcap");
  EXPECT_EQ(tool.exit_code, 1) << tool.output;
  EXPECT_NE(tool.output.find("turning"), std::string::npos) << tool.output;
}

// The alignment the diff (and the console's comparison dock) is built on:
// common elements paired in order, the others unpaired at their place.
TEST(SessionToolsTest, AlignmentPairsTheCommonElementsInOrder) {
  using Row = std::pair<int, int>;  // -1: absent on that side
  auto rows = [](const std::vector<std::string>& a, const std::vector<std::string>& b) {
    std::vector<Row> out;
    for (const session::AlignedPair& p : session::alignSequences(a, b)) {
      out.emplace_back(p.a ? static_cast<int>(*p.a) : -1, p.b ? static_cast<int>(*p.b) : -1);
    }
    return out;
  };
  EXPECT_EQ(rows({"x", "y", "z"}, {"x", "q", "z", "w"}),
            (std::vector<Row>{{0, 0}, {1, -1}, {-1, 1}, {2, 2}, {-1, 3}}));
  EXPECT_EQ(rows({"x", "y"}, {"x", "y"}), (std::vector<Row>{{0, 0}, {1, 1}}));
  EXPECT_EQ(rows({}, {"x"}), (std::vector<Row>{{-1, 0}}));
  EXPECT_TRUE(rows({}, {}).empty());
}

TEST(SessionToolsTest, CsvExportWritesTheChosenFieldsByReflection) {
  const std::string dir = testing::scratchDir("SessionToolsTest_Csv");
  writeDecisions(dir + "/s.mcap", {"x"}, {});
  auto reader = open(dir + "/s.mcap");
  ASSERT_NE(reader, nullptr);
  std::ostringstream csv;
  session::CsvExportOptions options;
  options.topic = "/imu";
  options.fields = {"pitch", "linear_acceleration.z", "timestamp"};
  auto rows = session::exportCsv(*reader, options, csv);
  ASSERT_TRUE(rows.isOk()) << rows.status().message();
  EXPECT_EQ(rows.value(), 20u);
  std::istringstream lines(csv.str());
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "log_time_ns,pitch,linear_acceleration.z,timestamp");
  auto cells = [](const std::string& row) {
    std::vector<double> out;
    std::stringstream in(row);
    std::string cell;
    while (std::getline(in, cell, ',')) out.push_back(std::stod(cell));
    return out;
  };
  std::getline(lines, line);
  const auto first = cells(line);
  ASSERT_EQ(first.size(), 4u) << line;
  EXPECT_EQ(first[0], 1e6);
  EXPECT_EQ(first[1], 0.0);
  EXPECT_EQ(first[2], 9.81);
  EXPECT_NEAR(first[3], 0.001, 1e-12);
  std::getline(lines, line);
  const auto second = cells(line);
  ASSERT_EQ(second.size(), 4u) << line;
  EXPECT_EQ(second[0], 11e6);
  EXPECT_EQ(second[1], 0.125);
  EXPECT_NEAR(second[3], 0.011, 1e-12);

  options.fields = {"linear_acceleration"};
  auto message_field = session::exportCsv(*reader, options, csv);
  ASSERT_FALSE(message_field.isOk());
  EXPECT_NE(message_field.status().message().find("choose one of its fields: x, y, z"),
            std::string::npos)
      << message_field.status().message();
  options.fields = {"pich"};
  auto unknown = session::exportCsv(*reader, options, csv);
  ASSERT_FALSE(unknown.isOk());
  EXPECT_NE(unknown.status().message().find("has no field 'pich'"), std::string::npos);
  options.topic = "/nope";
  auto topic = session::exportCsv(*reader, options, csv);
  ASSERT_FALSE(topic.isOk());
  EXPECT_NE(topic.status().message().find("recorded topics: "), std::string::npos);

  const Outcome tool =
      runTool("export-csv " + dir + "/s.mcap --topic /imu --field pitch -o " + dir + "/pitch.csv");
  EXPECT_EQ(tool.exit_code, 0) << tool.output;
  std::ifstream written(dir + "/pitch.csv");
  std::string header;
  std::getline(written, header);
  EXPECT_EQ(header, "log_time_ns,pitch");
  const Outcome bad_field = runTool("export-csv " + dir + "/s.mcap --topic /imu --field nothing");
  EXPECT_EQ(bad_field.exit_code, 2);
  EXPECT_NE(bad_field.output.find("has no field 'nothing'"), std::string::npos);
}

TEST(SessionToolsTest, InfoListsChannelsCountsRatesAndMetadata) {
  const std::string dir = testing::scratchDir("SessionToolsTest_Info");
  auto sink = mcap::createFileSink(dir + "/s.mcap");
  ASSERT_TRUE(sink.isOk());
  Rng rng(61);
  testing::writeSampleSession(std::move(sink).value(), {}, rng);
  auto reader = open(dir + "/s.mcap");
  ASSERT_NE(reader, nullptr);
  auto info = session::inspectSession(*reader);
  ASSERT_TRUE(info.isOk());
  EXPECT_TRUE(info.value().indexed);
  EXPECT_EQ(info.value().channels.size(), topicRegistry().size());
  for (const auto& channel : info.value().channels) {
    if (channel.topic == "/imu") {
      EXPECT_EQ(channel.messages, 200u);
      EXPECT_NEAR(channel.rate_hz, 100.0, 1.0);
    }
  }
  const std::string text = session::formatSessionInfo(info.value(), false);
  EXPECT_NE(text.find("/camera/color"), std::string::npos);
  EXPECT_NE(text.find("attendant.session"), std::string::npos);
  EXPECT_NE(text.find("schema_version: 1"), std::string::npos) << text;

  const Outcome tool = runTool("info " + dir + "/s.mcap --verify");
  EXPECT_EQ(tool.exit_code, 0) << tool.output;
  EXPECT_NE(tool.output.find("verify:       ok"), std::string::npos) << tool.output;
}

TEST(SessionToolsTest, TheToolRejectsBadInputWithExitTwo) {
  const std::string dir = testing::scratchDir("SessionToolsTest_Errors");
  std::ofstream(dir + "/text.mcap") << "hello\n";
  struct Case {
    std::string arguments;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"", "subcommand"},
      {"info", "FILE"},
      {"frobnicate x", "subcommand"},
      {"info " + dir + "/missing.mcap", "no such file"},
      {"info " + dir + "/text.mcap", "not an MCAP file"},
      {"recover " + dir + "/text.mcap " + dir + "/out.mcap", "not an MCAP file"},
      {"export-csv " + dir + "/text.mcap --topic /imu", "--field"},
  };
  for (const auto& c : cases) {
    const Outcome outcome = runTool(c.arguments);
    EXPECT_EQ(outcome.exit_code, 2) << c.arguments << "\n" << outcome.output;
    EXPECT_NE(outcome.output.find(c.expected), std::string::npos) << c.arguments << "\n"
                                                                  << outcome.output;
  }
  EXPECT_EQ(runTool("--help").exit_code, 0);
}

TEST(SessionToolsTest, RecoverRebuildsACutFileThatInfoThenReadsAsIndexed) {
  const std::string dir = testing::scratchDir("SessionToolsTest_Recover");
  auto bytes = std::make_shared<std::string>();
  testing::SampleSessionOptions options;
  options.writer.chunk_size = 8 * 1024;
  Rng rng(62);
  testing::writeSampleSession(std::make_unique<mcap::StringSink>(bytes.get()), options, rng);
  std::ofstream(dir + "/cut.mcap", std::ios::binary)
      .write(bytes->data(), static_cast<std::streamsize>(bytes->size() * 2 / 3));
  const Outcome info = runTool("info " + dir + "/cut.mcap");
  EXPECT_EQ(info.exit_code, 0) << info.output;
  EXPECT_NE(info.output.find("NO VALID SUMMARY"), std::string::npos) << info.output;
  EXPECT_NE(info.output.find("recover"), std::string::npos);
  const Outcome recover = runTool("recover " + dir + "/cut.mcap " + dir + "/fixed.mcap");
  EXPECT_EQ(recover.exit_code, 0) << recover.output;
  const Outcome fixed = runTool("info " + dir + "/fixed.mcap --verify");
  EXPECT_EQ(fixed.exit_code, 0) << fixed.output;
  EXPECT_NE(fixed.output.find("summary valid"), std::string::npos) << fixed.output;
  EXPECT_NE(fixed.output.find("attendant.recovery"), std::string::npos) << fixed.output;
}

}  // namespace
}  // namespace attendant
