#include "backend/apps/session/session_cli.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>

#include "backend/apps/cli_exit.h"
#include "backend/io/session/csv_export.h"
#include "backend/io/session/mcap_reader.h"
#include "backend/io/session/session_diff.h"
#include "backend/io/session/session_info.h"
#include "backend/io/session/session_metadata.h"
#include "backend/io/session/session_recovery.h"

namespace attendant {
namespace {

using apps::kExitInternal;
using apps::kExitOk;
using apps::kExitUsage;

constexpr int kExitDiffer = 1;

constexpr char kProgram[] = "attendant-session";

int fail(const Status& status) { return apps::reportFailure(kProgram, status); }

Result<std::unique_ptr<mcap::McapReader>> openSession(const std::string& path) {
  auto reader = mcap::McapReader::open(path);
  if (reader.isOk() && !reader.value()->indexed()) {
    std::cerr << kProgram << ": warning: " << path << " has no valid summary ("
              << reader.value()->note() << "); reading what is complete. `" << kProgram
              << " recover` rewrites it with a valid index.\n";
  }
  return reader;
}

std::uint64_t toNanoseconds(double seconds) {
  if (seconds <= 0.0) return 0;
  if (seconds >= 1.8e10) return std::numeric_limits<std::uint64_t>::max();
  return static_cast<std::uint64_t>(std::llround(seconds * 1e9));
}

int runInfo(const std::string& path, bool full, bool verify) {
  auto reader = openSession(path);
  if (!reader.isOk()) return fail(reader.status());
  auto info = session::inspectSession(*reader.value());
  if (!info.isOk()) return fail(info.status());
  std::cout << session::formatSessionInfo(info.value(), full);
  if (verify) {
    Status status = reader.value()->verify();
    if (!status.isOk()) return fail(status);
    std::cout << "verify:       ok (data CRC, chunk CRCs, message indexes, statistics)\n";
  }
  return kExitOk;
}

int runRecover(const std::string& in, const std::string& out) {
  auto report = session::recoverSession(in, out);
  if (!report.isOk()) return fail(report.status());
  const auto& r = report.value();
  std::cout << (r.input_was_indexed ? "input was already valid; rewrote it\n"
                                    : "input had no valid summary; rebuilt it\n")
            << "read " << r.bytes_used << " of " << r.input_bytes << " bytes: " << r.chunks
            << " chunks, " << r.messages << " messages, " << r.metadata << " metadata records, "
            << r.attachments << " attachments\n"
            << "scan: " << r.note << "\n"
            << "wrote " << out << "\n";
  return kExitOk;
}

int runDiff(const std::string& a_path, const std::string& b_path,
            const std::vector<std::string>& topics, std::size_t max_reported) {
  auto a = openSession(a_path);
  if (!a.isOk()) return fail(a.status());
  auto b = openSession(b_path);
  if (!b.isOk()) return fail(b.status());
  session::DiffOptions options;
  if (!topics.empty()) options.topics = topics;
  options.max_reported = max_reported;
  auto diff = session::diffSessions(*a.value(), *b.value(), options);
  if (!diff.isOk()) return fail(diff.status());
  std::cout << session::formatDiff(diff.value(), a_path, b_path);
  return diff.value().identical() ? kExitOk : kExitDiffer;
}

int runExport(const std::string& path, session::CsvExportOptions options,
              const std::string& output) {
  auto reader = openSession(path);
  if (!reader.isOk()) return fail(reader.status());
  std::ofstream file;
  std::ostream* out = &std::cout;
  if (output != "-") {
    file.open(output);
    if (!file) return fail(invalidArgument("cannot write -o '" + output + "'"));
    out = &file;
  }
  auto rows = session::exportCsv(*reader.value(), options, *out);
  if (!rows.isOk()) return fail(rows.status());
  out->flush();
  if (!*out) return fail(Status(StatusCode::kUnavailable, "writing the CSV failed"));
  if (output != "-")
    std::cerr << kProgram << ": wrote " << rows.value() << " rows to " << output << "\n";
  return kExitOk;
}

}  // namespace

int runSessionApp(int argc, char** argv) {
  CLI::App app{"attendant-session: inspect, repair, compare and export recorded sessions (MCAP)."};
  app.set_version_flag("--version", std::string(kProgram) + " " + session::writerLibraryName());
  app.require_subcommand(1);

  std::string file;
  bool full = false;
  bool verify = false;
  CLI::App* info =
      app.add_subcommand("info", "Channels, message counts, rates, time span, metadata");
  info->add_option("FILE", file, "Session file (.mcap)")->required();
  info->add_flag("--full", full, "Print multi-line metadata (config, scenario) in full");
  info->add_flag("--verify", verify,
                 "Also check every CRC, chunk and index (reads the whole file)");

  std::string in;
  std::string out;
  CLI::App* recover =
      app.add_subcommand("recover", "Rewrite a file cut short (crash) with a valid summary");
  recover->add_option("IN", in, "Damaged or truncated session file")->required();
  recover->add_option("OUT", out, "Where to write the rebuilt file")->required();

  std::string a;
  std::string b;
  std::vector<std::string> diff_topics;
  std::size_t max_reported = 50;
  CLI::App* diff = app.add_subcommand(
      "diff",
      "Compare the /events and /command_reply messages of two sessions (exit 1 if they differ)");
  diff->add_option("A", a, "First session file")->required();
  diff->add_option("B", b, "Second session file")->required();
  diff->add_option("--topic", diff_topics, "Topic to compare instead of the defaults; may repeat");
  diff->add_option("--max", max_reported, "Differences printed per topic")->capture_default_str();

  session::CsvExportOptions csv;
  std::string output = "-";
  double start_s = 0.0;
  double end_s = std::numeric_limits<double>::infinity();
  CLI::App* exporter = app.add_subcommand(
      "export-csv", "Write scalar fields of one topic as CSV (one row per message)");
  exporter->add_option("FILE", file, "Session file (.mcap)")->required();
  exporter->add_option("--topic", csv.topic, "Topic, e.g. /imu")->required();
  exporter
      ->add_option("--field", csv.fields,
                   "Field path, e.g. pitch, linear_acceleration.x, ranges[180]; may repeat")
      ->required();
  exporter->add_option("-o,--output", output, "CSV file; '-' for standard output")
      ->capture_default_str();
  exporter->add_option("--start", start_s, "First log time, s");
  exporter->add_option("--end", end_s, "Last log time, s");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << kProgram << ": " << e.what() << "\nRun with --help for the commands.\n";
    return kExitUsage;
  }
  try {
    if (*info) return runInfo(file, full, verify);
    if (*recover) return runRecover(in, out);
    if (*diff) return runDiff(a, b, diff_topics, max_reported);
    csv.start_time = toNanoseconds(start_s);
    csv.end_time = toNanoseconds(end_s);
    return runExport(file, csv, output);
  } catch (const std::exception& error) {
    std::cerr << kProgram << ": internal error: " << error.what() << "\n";
    return kExitInternal;
  }
}

}  // namespace attendant
