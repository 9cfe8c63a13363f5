#include "tests/backend/control/following/follow_run.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>

#include "backend/runtime/backend.h"
#include "tests/support/test_paths.h"

namespace attendant::testing {

std::string FollowMetrics::summary() const {
  char text[800];
  std::snprintf(text, sizeof(text),
                "distance mean %.3f m min %.3f m, in band %.3f, following %.3f of the time, "
                "wrong-person samples %d events %d, lost %d reacquired %d (max %.1f s), id "
                "switches %d; recognition TP %d FP %d FN %d TN %d undecided %d: accuracy %.4f "
                "FAR %.4f FRR %.4f; wall %.1f s",
                user_distance_mean, user_distance_min, time_in_band_frac, following_frac,
                wrong_person_samples, wrong_person_events, target_lost, reacquired,
                reacquire_time_max, user_id_switches, tp, fp, fn, tn, undecided, accuracy(), far(),
                frr(), wall_seconds);
  return text;
}

FollowMetrics runFollowScenario(const FollowRunOptions& options) {
  FollowMetrics m;
  const auto started = std::chrono::steady_clock::now();
  BackendOptions backend_options;
  backend_options.scenario_path = sourceDir() + "/sessions/scenarios/" + options.scenario;
  backend_options.seed = options.seed;
  for (const auto& assignment : options.config) {
    Status s = backend_options.config.applyAssignment(assignment);
    if (!s.isOk()) {
      m.error = s.toString();
      return m;
    }
  }
  auto created = Backend::create(std::move(backend_options));
  if (!created.isOk()) {
    m.error = created.status().toString();
    return m;
  }
  m.created = true;
  auto& backend = *created.value();

  control::FollowMetricsRecorder recorder;
  auto s1 = backend.subscribe(
      topics::kGroundTruth,
      [&](const std::shared_ptr<const msg::GroundTruth>& t) { recorder.onGroundTruth(t); });
  auto s2 = backend.subscribe(
      topics::kOdometry,
      [&](const std::shared_ptr<const msg::Odometry>& o) { recorder.onOdometry(o); });
  auto s3 = backend.subscribe(topics::kEvents, [&](const std::shared_ptr<const msg::Event>& e) {
    m.events.push_back(std::to_string(e->header.stamp.toSeconds()) + " " + e->kind + ": " +
                       e->detail);
    if (e->source == "recognition" && e->detail.rfind("enrolled", 0) == 0) m.enrollment = e->detail;
    recorder.onEvent(*e);
  });
  auto s4 = backend.subscribe(
      topics::kCommandReply,
      [&](const std::shared_ptr<const msg::CommandReply>& r) { recorder.onCommandReply(*r); });
  auto s5 = backend.subscribe(topics::kFollowState,
                              [&](const std::shared_ptr<const msg::FollowState>& state) {
                                recorder.onFollowState(*state);
                              });
  auto s6 = backend.subscribe(
      topics::kRecognitionFusion,
      [&](const std::shared_ptr<const msg::FusionResult>& fusion) { recorder.onFusion(*fusion); });
  const Stamp until = options.until > 0
                          ? Stamp::fromSeconds(options.until)
                          : Stamp::fromSeconds(backend.sourceInfo().duration.toSeconds());
  backend.runUntil(until);
  static_cast<control::FollowMetrics&>(m) = recorder.result();
  m.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return m;
}

void writeTraceIfRequested(const FollowMetrics& metrics, const std::string& name) {
  const char* dir = std::getenv("ATTENDANT_FOLLOW_TRACE_DIR");
  if (dir == nullptr || *dir == '\0') return;
  std::ofstream out(std::string(dir) + "/" + name + ".csv");
  out << "t,state,target,distance,linear,user_speed,in_camera,in_laser,robot_x,robot_y,user_x,"
         "user_y,target_x,target_y,angular,safety_scale,goal_x,goal_y,search_phase\n";
  for (const auto& s : metrics.trace) {
    out << s.t << ',' << s.state << ',' << s.target << ',' << s.distance << ',' << s.linear << ','
        << s.user_speed << ',' << s.in_camera << ',' << s.in_laser << ',' << s.robot_x << ','
        << s.robot_y << ',' << s.user_x << ',' << s.user_y << ',' << s.target_x << ',' << s.target_y
        << ',' << s.angular << ',' << s.safety_scale << ',' << s.goal_x << ',' << s.goal_y << ','
        << s.search_phase << '\n';
  }
}

}  // namespace attendant::testing
