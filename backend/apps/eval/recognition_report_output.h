// JSON and plain-text renderings of `attendant-eval recognition`
// (recognition_scenario_eval.h).
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "backend/core/status.h"
#include "backend/recognition/eval/online_recognition_scorer.h"

namespace attendant {

// What was run, beside the report.
struct RecognitionRunInfo {
  std::string scenario;     // the file
  std::string description;  // the source's description (scenario name and file)
  std::uint64_t seed = 0;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  recognition::ModalityThresholds thresholds;
  std::vector<std::string> recognition_events;  // /events from the recognition stage
};

// {"scenario", "seed", "sim_time_s", "wall_time_s", "camera_frames",
//  "person_frames", "genuine", "impostor", "unmatched", "thresholds",
//  "modalities": {"face"|"body"|"dress"|"fused": {accuracy, far, frr, tp,
//  fp, fn, tn, missing_genuine, missing_impostor, frr_with_missing, eer,
//  far_at_frr_5pct, accept}}, "by_distance": [...], "people": [...],
//  "recognition_events": [...]}. eer and far_at_frr_5pct are null without
// both genuine and impostor scores.
nlohmann::json recognitionReportToJson(const RecognitionRunInfo& run,
                                       const recognition::OnlineRecognitionReport& report);
std::string recognitionReportToText(const RecognitionRunInfo& run,
                                    const recognition::OnlineRecognitionReport& report);

// One CSV line per person-frame: t_s, body_id, person ("" when unmatched),
// is_user, distance_m, face_distance, body_similarity, dress_similarity,
// fused_score, fused_accepted, rule_block; a missing score is an empty field.
// invalidArgument naming the file when it cannot be written.
Status writeRecognitionTrace(const std::string& path,
                             const std::vector<recognition::ScoredPersonFrame>& frames);

}  // namespace attendant
