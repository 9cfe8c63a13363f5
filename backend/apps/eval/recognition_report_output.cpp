#include "backend/apps/eval/recognition_report_output.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "backend/apps/eval/eval_json.h"

namespace attendant {
namespace {

using recognition::ModalityTally;
using recognition::OnlineRecognitionReport;
using recognition::RecognitionTallies;

struct ModalityRow {
  const char* name;
  const ModalityTally* tally;
  std::string accept;  // the accept rule, e.g. "similarity >= 0.500"
};

std::string rule(const char* quantity, const char* op, double threshold) {
  char text[64];
  std::snprintf(text, sizeof text, "%s %s %.3f", quantity, op, threshold);
  return text;
}

std::vector<ModalityRow> rows(const RecognitionRunInfo& run, const OnlineRecognitionReport& report,
                              const RecognitionTallies& t) {
  return {{"face", &t.face, rule("distance", "<=", run.thresholds.face_accept_distance)},
          {"body", &t.body, rule("similarity", ">=", run.thresholds.body_accept_similarity)},
          {"dress", &t.dress, rule("similarity", ">=", run.thresholds.dress_accept_similarity)},
          {"fused", &t.fused, rule("score", ">=", report.fused_accept_threshold)}};
}

nlohmann::json tallyToJson(const ModalityRow& row) {
  const ModalityTally& t = *row.tally;
  nlohmann::json j = confusionToJson(t.counts, t.rates());
  j["accept"] = row.accept;
  j["missing_genuine"] = t.missing_genuine;
  j["missing_impostor"] = t.missing_impostor;
  j["frr_with_missing"] = t.frrWithMissing();
  if (!t.scores.genuine.empty() && !t.scores.impostor.empty()) {
    const recognition::EqualErrorRate eer = recognition::equalErrorRate(t.scores);
    j["eer"] = eer.eer;
    j["threshold_at_eer"] = eer.threshold;
    j["far_at_frr_5pct"] = recognition::farAtFrr(t.scores, 0.05);
  } else {
    j["eer"] = nullptr;
    j["threshold_at_eer"] = nullptr;
    j["far_at_frr_5pct"] = nullptr;
  }
  return j;
}

nlohmann::json talliesToJson(const RecognitionRunInfo& run, const OnlineRecognitionReport& report,
                             const RecognitionTallies& t) {
  nlohmann::json j = {{"genuine", t.genuine}, {"impostor", t.impostor}};
  for (const ModalityRow& row : rows(run, report, t)) j[row.name] = tallyToJson(row);
  return j;
}

// [lo, hi) of distance band `k`, hi < 0 for "no upper edge".
std::pair<double, double> bandEdges(int k) {
  const auto& edges = recognition::kDistanceBandEdges;
  const double lo = k == 0 ? 0.0 : edges[k - 1];
  const double hi = k < static_cast<int>(edges.size()) ? edges[k] : -1.0;
  return {lo, hi};
}

std::string bandName(int k) {
  const auto [lo, hi] = bandEdges(k);
  char text[48];
  if (hi < 0) {
    std::snprintf(text, sizeof text, ">= %.0f m", lo);
  } else {
    std::snprintf(text, sizeof text, "%.0f-%.0f m", lo, hi);
  }
  return text;
}

}  // namespace

nlohmann::json recognitionReportToJson(const RecognitionRunInfo& run,
                                       const OnlineRecognitionReport& report) {
  nlohmann::json j;
  j["scenario"] = run.scenario;
  j["source"] = run.description;
  j["seed"] = run.seed;
  j["sim_time_s"] = run.sim_time_s;
  j["wall_time_s"] = run.wall_time_s;
  j["camera_frames"] = report.camera_frames;
  j["person_frames"] = report.all.genuine + report.all.impostor;
  j["genuine"] = report.all.genuine;
  j["impostor"] = report.all.impostor;
  j["unmatched"] = report.unmatched;
  j["thresholds"] = {{"face_accept_distance", run.thresholds.face_accept_distance},
                     {"body_accept_similarity", run.thresholds.body_accept_similarity},
                     {"dress_accept_similarity", run.thresholds.dress_accept_similarity},
                     {"fused_accept_threshold", report.fused_accept_threshold}};
  nlohmann::json modalities;
  for (const ModalityRow& row : rows(run, report, report.all)) {
    modalities[row.name] = tallyToJson(row);
  }
  j["modalities"] = std::move(modalities);
  nlohmann::json bands = nlohmann::json::array();
  for (int k = 0; k < recognition::kDistanceBands; ++k) {
    nlohmann::json band = talliesToJson(run, report, report.by_distance[k]);
    const auto [lo, hi] = bandEdges(k);
    band["min_m"] = lo;
    band["max_m"] = hi < 0 ? nlohmann::json(nullptr) : nlohmann::json(hi);
    bands.push_back(std::move(band));
  }
  j["by_distance"] = std::move(bands);
  nlohmann::json people = nlohmann::json::array();
  for (const auto& p : report.people) {
    people.push_back({{"person_id", p.person_id},
                      {"name", p.name},
                      {"is_user", p.is_user},
                      {"frames", p.frames},
                      {"fused_accepted", p.fused_accepted},
                      {"fused_missing", p.fused_missing}});
  }
  j["people"] = std::move(people);
  j["recognition_events"] = run.recognition_events;
  return j;
}

std::string recognitionReportToText(const RecognitionRunInfo& run,
                                    const OnlineRecognitionReport& report) {
  std::ostringstream out;
  char line[256];
  std::snprintf(line, sizeof line, "%s, seed %llu: %.1f s simulated in %.1f s wall\n",
                run.description.c_str(), static_cast<unsigned long long>(run.seed), run.sim_time_s,
                run.wall_time_s);
  out << line;
  for (const auto& event : run.recognition_events) out << "  " << event << "\n";
  std::snprintf(
      line, sizeof line,
      "  person-frames %lld: user %lld, others %lld; unmatched body ids %lld; camera "
      "frames %lld\n",
      static_cast<long long>(report.all.genuine + report.all.impostor),
      static_cast<long long>(report.all.genuine), static_cast<long long>(report.all.impostor),
      static_cast<long long>(report.unmatched), static_cast<long long>(report.camera_frames));
  out << line;
  out << "  modality  accept when             TP     FP     FN     TN  accuracy     FAR     FRR"
         "   missing user/others   EER\n";
  for (const ModalityRow& row : rows(run, report, report.all)) {
    const ModalityTally& t = *row.tally;
    const recognition::ErrorRates r = t.rates();
    const bool both = !t.scores.genuine.empty() && !t.scores.impostor.empty();
    char eer[16] = "-";
    if (both) std::snprintf(eer, sizeof eer, "%.4f", recognition::equalErrorRate(t.scores).eer);
    std::snprintf(
        line, sizeof line,
        "  %-8s  %-20s %6lld %6lld %6lld %6lld   %6.2f%%  %6.4f  %6.4f  %8lld / %-8lld  %s\n",
        row.name, row.accept.c_str(), static_cast<long long>(t.counts.tp),
        static_cast<long long>(t.counts.fp), static_cast<long long>(t.counts.fn),
        static_cast<long long>(t.counts.tn), 100.0 * r.accuracy, r.far, r.frr,
        static_cast<long long>(t.missing_genuine), static_cast<long long>(t.missing_impostor), eer);
    out << line;
  }
  out << "  fused by distance to the robot:\n";
  for (int k = 0; k < recognition::kDistanceBands; ++k) {
    const RecognitionTallies& t = report.by_distance[k];
    const recognition::ErrorRates r = t.fused.rates();
    std::snprintf(
        line, sizeof line,
        "    %-8s user %6lld, others %6lld: FAR %.4f, FRR %.4f; missing face %lld, "
        "body %lld, dress %lld\n",
        bandName(k).c_str(), static_cast<long long>(t.genuine), static_cast<long long>(t.impostor),
        r.far, r.frr, static_cast<long long>(t.face.missing()),
        static_cast<long long>(t.body.missing()), static_cast<long long>(t.dress.missing()));
    out << line;
  }
  out << "  per person (fused):\n";
  for (const auto& p : report.people) {
    std::snprintf(
        line, sizeof line, "    %-12s %-5s %6lld frames, accepted %6lld, undecided %lld\n",
        p.name.c_str(), p.is_user ? "user" : "", static_cast<long long>(p.frames),
        static_cast<long long>(p.fused_accepted), static_cast<long long>(p.fused_missing));
    out << line;
  }
  return out.str();
}

Status writeRecognitionTrace(const std::string& path,
                             const std::vector<recognition::ScoredPersonFrame>& frames) {
  std::ofstream out(path);
  if (!out) return invalidArgument("--trace '" + path + "': cannot be written");
  auto field = [&](const std::optional<double>& v) {
    out << ',';
    if (v) out << *v;
  };
  out << "t_s,body_id,person,is_user,distance_m,face_distance,body_similarity,"
         "dress_similarity,fused_score,fused_accepted,rule_block\n";
  out.precision(6);
  for (const auto& f : frames) {
    out << f.stamp.toSeconds() << ',' << f.body_id << ',' << f.name << ',' << (f.is_user ? 1 : 0)
        << ',' << f.distance;
    field(f.face_distance);
    field(f.body_similarity);
    field(f.dress_similarity);
    field(f.fused_score);
    out << ',' << (f.fused_accepted ? 1 : 0) << ',' << f.rule_block << '\n';
  }
  out.close();
  if (!out) return invalidArgument("--trace '" + path + "': writing failed");
  return Status::ok();
}

}  // namespace attendant
