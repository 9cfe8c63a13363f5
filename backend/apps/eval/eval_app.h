// attendant-eval: command-line evaluation of the recognition modalities and of
// the laser perception (leg detection, SLAM).
//
//   attendant-eval face --train LIST --test LIST [--target L] [--crops] [--held-out L,L..]
//   attendant-eval body --train LIST --test LIST [--target L] [--window N]
//                       [--method baseline|improved]
//   attendant-eval fuse --face-distance F --body B --dress D     (each may be "none")
//   attendant-eval confusion --tp N --fp N --fn N --tn N
//   attendant-eval recognition --scenario FILE [--duration S]  (online test on a simulated
//                              scenario: per-modality and fused confusion, FAR, FRR;
//                              recognition_scenario_eval.h)
//   attendant-eval legs --bag FILE [--scan-topic T] [--truth-topic T] [--match-radius M]
//                       (laser leg detection vs the bag's PoseArray annotation: precision,
//                       recall, false positives per scan; legs_evaluation.h)
//   attendant-eval slam --carmen FILE [--odom-noise-trans X] [--odom-noise-rot Y]
//                       [--max-scans N] [--map-out PATH_PREFIX]
//                       (mapping from noisy odometry vs the log's corrected poses: ATE,
//                       RPE; the map as map_server PGM + YAML; slam_evaluation.h)
// Common: --json, --config FILE, --set key=value, --seed N.
// Exit codes: 0 ok, 1 internal error, 2 usage error, missing file or
// malformed input (the message names the file and line).
#pragma once

namespace attendant {

int runEvalApp(int argc, char** argv);

}  // namespace attendant
