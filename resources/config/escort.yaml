# Tunables of the escort perception (seed 000, sections IV and V): visual obstacle,
# grip-bar particle filter, face particle filter and gestures. Same format as default.yaml.
# Frames: robot base frame (x forward, y left, z up).

escort:
  obstacle_corridor_start:
    type: double
    default: 0.55
    unit: "m"
    min: 0.0
    max: 3.0
    doc: "Visual obstacle: x (base frame) where the walking corridor ahead of the wheelchair begins."
    live: false
  obstacle_corridor_length:
    type: double
    default: 2.5
    unit: "m"
    min: 0.2
    max: 6.0
    doc: "Visual obstacle: corridor length along x from its start."
    live: false
  obstacle_corridor_width:
    type: double
    default: 0.8
    unit: "m"
    min: 0.2
    max: 3.0
    doc: "Visual obstacle: full corridor width, centred on y = 0."
    live: false
  obstacle_floor_height:
    type: double
    default: 0.05
    unit: "m"
    min: 0.0
    max: 0.5
    doc: "Visual obstacle: points at or below this height are floor."
    live: false
  obstacle_max_height:
    type: double
    default: 1.6
    unit: "m"
    min: 0.3
    max: 3.0
    doc: "Visual obstacle: points above this height are ignored."
    live: false
  chair_box_min_x:
    type: double
    default: 0.5
    unit: "m"
    min: 0.0
    max: 3.0
    doc: "Excluded wheelchair-and-user box: nearest x (base frame)."
    live: false
  chair_box_max_x:
    type: double
    default: 1.6
    unit: "m"
    min: 0.0
    max: 4.0
    doc: "Excluded wheelchair-and-user box: farthest x; obstacle distances are measured from here (the chair's front)."
    live: false
  chair_box_half_width:
    type: double
    default: 0.4
    unit: "m"
    min: 0.1
    max: 1.5
    doc: "Excluded wheelchair-and-user box: half width."
    live: false
  chair_box_max_height:
    type: double
    default: 1.45
    unit: "m"
    min: 0.3
    max: 2.5
    doc: "Excluded wheelchair-and-user box: top."
    live: false
  obstacle_stop_distance:
    type: double
    default: 0.6
    unit: "m"
    min: 0.05
    max: 5.0
    doc: "Stop when the nearest corridor point is nearer than this ahead of the chair's front."
    live: true
  obstacle_hysteresis:
    type: double
    default: 0.15
    unit: "m"
    min: 0.0
    max: 2.0
    doc: "Resume only when the nearest point is beyond stop distance plus this."
    live: true
  obstacle_stride:
    type: int
    default: 4
    unit: "pixels"
    min: 1
    max: 16
    doc: "Visual obstacle: pixels between sampled depth pixels."
    live: false
  obstacle_min_points:
    type: int
    default: 3
    unit: "1"
    min: 1
    max: 100
    doc: "Visual obstacle: points within 5 cm behind the nearest one needed to accept it (noise rejection)."
    live: false
  bar_particles:
    type: int
    default: 500
    unit: "1"
    min: 10
    max: 10000
    doc: "Grip-bar particle filter: particle count."
    live: false
  bar_sigma_shape:
    type: double
    default: 0.02
    unit: "m"
    min: 0.001
    max: 0.5
    doc: "Grip-bar PF: sigma_shape of p_point = exp(-mean D^2 / (2 sigma_shape^2))."
    live: false
  bar_sigma_edge:
    type: double
    default: 4.0
    unit: "pixels"
    min: 0.1
    max: 100.0
    doc: "Grip-bar PF: sigma_edge of p_edge = exp(-D_edge^2 / (2 sigma_edge^2))."
    live: false
  bar_edge_truncation:
    type: double
    default: 20.0
    unit: "pixels"
    min: 1.0
    max: 200.0
    doc: "Grip-bar PF: largest image distance counted between a model edge sample and a straight edge."
    live: false
  bar_motion_xy:
    type: double
    default: 0.01
    unit: "m"
    min: 0.0
    max: 0.5
    doc: "Grip-bar PF: standard deviation of the position noise added per update."
    live: false
  bar_motion_yaw:
    type: double
    default: 0.01
    unit: "rad"
    min: 0.0
    max: 0.5
    doc: "Grip-bar PF: standard deviation of the yaw noise added per update."
    live: false
  bar_roi_margin:
    type: double
    default: 0.15
    unit: "m"
    min: 0.0
    max: 1.0
    doc: "Grip-bar PF: margin around the predicted model for depth points and the edge region."
    live: false
  bar_point_stride:
    type: int
    default: 5
    unit: "pixels"
    min: 1
    max: 16
    doc: "Grip-bar PF: pixels between sampled depth pixels in the region."
    live: false
  bar_canny_low:
    type: double
    default: 40.0
    unit: "grey levels"
    min: 1.0
    max: 255.0
    doc: "Grip-bar PF: Canny lower hysteresis threshold."
    live: false
  bar_canny_high:
    type: double
    default: 120.0
    unit: "grey levels"
    min: 1.0
    max: 500.0
    doc: "Grip-bar PF: Canny upper hysteresis threshold."
    live: false
  bar_hough_threshold:
    type: int
    default: 20
    unit: "votes"
    min: 1
    max: 500
    doc: "Grip-bar PF: HoughLinesP accumulator threshold."
    live: false
  bar_hough_min_length:
    type: double
    default: 20.0
    unit: "pixels"
    min: 2.0
    max: 640.0
    doc: "Grip-bar PF: shortest straight edge kept."
    live: false
  bar_hough_max_gap:
    type: double
    default: 4.0
    unit: "pixels"
    min: 0.0
    max: 100.0
    doc: "Grip-bar PF: largest gap joined within a straight edge."
    live: false
  bar_converged_xy:
    type: double
    default: 0.025
    unit: "m"
    min: 0.001
    max: 0.5
    doc: "Grip-bar PF: converged when the weighted position spread is below this..."
    live: false
  bar_converged_yaw:
    type: double
    default: 0.045
    unit: "rad"
    min: 0.001
    max: 1.0
    doc: "...and the weighted yaw spread is below this..."
    live: false
  bar_converged_likelihood:
    type: double
    default: 0.02
    unit: "1"
    min: 0.0
    max: 1.0
    doc: "...and the best particle's likelihood is at least this."
    live: false
  face_particles:
    type: int
    default: 300
    unit: "1"
    min: 10
    max: 10000
    doc: "Face PF: particle count."
    live: false
  face_alpha:
    type: double
    default: 5.0
    unit: "1/m"
    min: 0.0
    max: 1000.0
    doc: "Face PF: alpha of p_pos = exp(-alpha |x_pred - x_prev|)."
    live: false
  face_alpha_color:
    type: double
    default: 5.0
    unit: "1"
    min: 0.0
    max: 1000.0
    doc: "Face PF: alpha_c of p_color = exp(-alpha_c (B_H^2 + B_S^2 + B_V^2))."
    live: false
  face_motion:
    type: double
    default: 0.03
    unit: "m"
    min: 0.0
    max: 0.5
    doc: "Face PF: standard deviation of the position noise per update and axis."
    live: false
  face_x_min:
    type: double
    default: 0.6
    unit: "m"
    min: -2.0
    max: 4.0
    doc: "Face PF: X_min of the box a face may be in (base frame)."
    live: false
  face_x_max:
    type: double
    default: 1.3
    unit: "m"
    min: -2.0
    max: 4.0
    doc: "Face PF: X_max."
    live: false
  face_y_min:
    type: double
    default: -0.45
    unit: "m"
    min: -3.0
    max: 3.0
    doc: "Face PF: Y_min (not in the paper; bounds the image region)."
    live: false
  face_y_max:
    type: double
    default: 0.45
    unit: "m"
    min: -3.0
    max: 3.0
    doc: "Face PF: Y_max."
    live: false
  face_z_min:
    type: double
    default: 1.05
    unit: "m"
    min: 0.0
    max: 3.0
    doc: "Face PF: Z_min; above a seated user's collar and hands, so skin there (neck, a pointing hand) does not count as the face."
    live: false
  face_z_max:
    type: double
    default: 1.45
    unit: "m"
    min: 0.0
    max: 3.0
    doc: "Face PF: Z_max."
    live: false
  face_patch_size:
    type: double
    default: 0.08
    unit: "m"
    min: 0.01
    max: 0.5
    doc: "Face PF: side of the square around a particle whose HSV histogram is compared."
    live: false
  face_depth_tolerance:
    type: double
    default: 0.08
    unit: "m"
    min: 0.01
    max: 2.0
    doc: "Face PF: a particle counts only where the measured depth at its pixel is within this of its own depth, so skin seen through the box (hands, arms below it) does not."
    live: false
  face_respawn_fraction:
    type: double
    default: 0.1
    unit: "1"
    min: 0.0
    max: 1.0
    doc: "Face PF: share of particles redrawn uniformly in the box each update, so a face that appears is found."
    live: false
  face_found_weight_sum:
    type: double
    default: 0.6
    unit: "1"
    min: 0.0
    max: 10000.0
    doc: "Face PF: 'face found' when the summed unnormalised weight reaches this (scale with the particle count). Calibrated with the skin model on simulated users of light to dark skin: about 0.8-8 looking back, below 0.2 from behind."
    live: false
  face_skin_hue_deg:
    type: double
    default: 25.0
    unit: "deg"
    min: 0.0
    max: 360.0
    doc: "Face PF skin model (the paper's knowledge-based face colour): mean HSV hue of human skin (0 = red). Default: the centre of 0-50 deg, the skin hue range of Sobottka and Pitas (1998), which holds across skin tones."
    live: false
  face_skin_hue_sigma_deg:
    type: double
    default: 12.5
    unit: "deg"
    min: 2.0
    max: 90.0
    doc: "Face PF skin model: std of the skin hue (default: the 0-50 deg range as +-2 sigma)."
    live: false
  face_skin_saturation:
    type: double
    default: 0.455
    unit: "1"
    min: 0.0
    max: 1.0
    doc: "Face PF skin model: mean HSV saturation (0..1) of skin; default the centre of 0.23-0.68 (Sobottka and Pitas 1998)."
    live: false
  face_skin_saturation_sigma:
    type: double
    default: 0.15
    unit: "1"
    min: 0.02
    max: 1.0
    doc: "Face PF skin model: std of the skin saturation (default: 0.23-0.68 as +-1.5 sigma; light and dark skin are both common)."
    live: false
  face_skin_value:
    type: double
    default: 0.45
    unit: "1"
    min: 0.0
    max: 1.0
    doc: "Face PF skin model: mean HSV value (brightness, 0..1) of a face under indoor light."
    live: false
  face_skin_value_sigma:
    type: double
    default: 0.25
    unit: "1"
    min: 0.02
    max: 1.0
    doc: "Face PF skin model: std of the brightness (shadowed to lit skin)."
    live: false
  gesture_user_min_x:
    type: double
    default: 0.82
    unit: "m"
    min: 0.0
    max: 4.0
    doc: "Gestures: S' (user region above the seat), nearest x."
    live: false
  gesture_user_max_x:
    type: double
    default: 1.7
    unit: "m"
    min: 0.0
    max: 4.0
    doc: "Gestures: S' farthest x."
    live: false
  gesture_user_half_width:
    type: double
    default: 0.75
    unit: "m"
    min: 0.1
    max: 2.0
    doc: "Gestures: S' half width."
    live: false
  gesture_user_min_z:
    type: double
    default: 0.85
    unit: "m"
    min: 0.0
    max: 3.0
    doc: "Gestures: S' bottom (above the seat and the lap)."
    live: false
  gesture_user_max_z:
    type: double
    default: 1.6
    unit: "m"
    min: 0.0
    max: 3.0
    doc: "Gestures: S' top."
    live: false
  gesture_robot_min_x:
    type: double
    default: 0.6
    unit: "m"
    min: 0.0
    max: 4.0
    doc: "Gestures: S''' (the robot's own space in front of its head camera, above the user's shoulders beside the head), nearest x."
    live: false
  gesture_robot_max_x:
    type: double
    default: 1.6
    unit: "m"
    min: 0.0
    max: 4.0
    doc: "Gestures: S''' farthest x."
    live: false
  gesture_robot_half_width:
    type: double
    default: 0.6
    unit: "m"
    min: 0.1
    max: 2.0
    doc: "Gestures: S''' largest |y| (base frame)."
    live: false
  gesture_robot_min_lateral:
    type: double
    default: 0.2
    unit: "m"
    min: 0.0
    max: 1.0
    doc: "Gestures: S''' smallest |y| (base frame), clear of the user's head."
    live: false
  gesture_robot_min_z:
    type: double
    default: 1.08
    unit: "m"
    min: 0.0
    max: 3.0
    doc: "Gestures: S''' bottom."
    live: false
  gesture_robot_max_z:
    type: double
    default: 1.8
    unit: "m"
    min: 0.0
    max: 3.0
    doc: "Gestures: S''' top."
    live: false
  gesture_robot_min_points:
    type: int
    default: 3
    unit: "1"
    min: 1
    max: 100
    doc: "Gestures: points in S''' for an emergency stop."
    live: false
  gesture_max_features:
    type: int
    default: 300
    unit: "1"
    min: 10
    max: 5000
    doc: "Gestures: most corners taken by goodFeaturesToTrack."
    live: false
  gesture_feature_quality:
    type: double
    default: 0.005
    unit: "1"
    min: 0.0001
    max: 1.0
    doc: "Gestures: goodFeaturesToTrack quality level."
    live: false
  gesture_feature_min_distance:
    type: double
    default: 4.0
    unit: "pixels"
    min: 1.0
    max: 50.0
    doc: "Gestures: goodFeaturesToTrack minimum distance."
    live: false
  gesture_head_points:
    type: int
    default: 5
    unit: "1"
    min: 1
    max: 100
    doc: "Gestures: highest points averaged for the head."
    live: false
  gesture_hand_points:
    type: int
    default: 5
    unit: "1"
    min: 1
    max: 100
    doc: "Gestures: k, points averaged for the hand."
    live: false
  gesture_shoulder_points:
    type: int
    default: 5
    unit: "1"
    min: 1
    max: 100
    doc: "Gestures: l, points averaged for the shoulder."
    live: false
  gesture_shoulder_radius:
    type: double
    default: 0.28
    unit: "m"
    min: 0.05
    max: 1.0
    doc: "Gestures: horizontal radius around the head where the shoulder is sought."
    live: false
  gesture_min_extension:
    type: double
    default: 0.36
    unit: "m"
    min: 0.0
    max: 1.5
    doc: "Gestures: smallest horizontal hand-to-shoulder distance of a pointing arm."
    live: false
  gesture_forward_min_deg:
    type: double
    default: 145.0
    unit: "deg"
    min: 90.0
    max: 180.0
    doc: "Gestures: phi at or above this is Go Forward."
    live: false
  gesture_turn_min_deg:
    type: double
    default: 50.0
    unit: "deg"
    min: 0.0
    max: 180.0
    doc: "Gestures: lower end of the turn band of phi."
    live: false
  gesture_turn_max_deg:
    type: double
    default: 135.0
    unit: "deg"
    min: 0.0
    max: 180.0
    doc: "Gestures: upper end of the turn band of phi."
    live: false
  gesture_confirm_frames:
    type: int
    default: 3
    unit: "frames"
    min: 1
    max: 100
    doc: "Gestures: consistent frames before a gesture counts."
    live: false
  # The escort perception stage (backend/perception/escort/escort_perception_stage.h).
  camera_x:
    type: double
    default: 0.05
    unit: "m"
    min: -1.0
    max: 1.0
    doc: "Head RGB-D camera position in the base frame, x (calibration; the simulator's humanoid mount)."
    live: false
  camera_y:
    type: double
    default: 0.0
    unit: "m"
    min: -1.0
    max: 1.0
    doc: "Head RGB-D camera position in the base frame, y."
    live: false
  camera_z:
    type: double
    default: 1.45
    unit: "m"
    min: 0.2
    max: 2.5
    doc: "Head RGB-D camera position in the base frame, z (height)."
    live: false
  camera_pitch_deg:
    type: double
    default: 28.0
    unit: "deg"
    min: -30.0
    max: 90.0
    doc: "Head RGB-D camera pitch, positive looking down."
    live: false
  bar_prior_x:
    type: double
    default: 0.625
    unit: "m"
    min: 0.2
    max: 2.0
    doc: "Grip-bar filter prior: where the bar model frame is expected when holding the bar, x (base frame)."
    live: false
  bar_prior_y:
    type: double
    default: 0.0
    unit: "m"
    min: -1.0
    max: 1.0
    doc: "Grip-bar filter prior, y (base frame)."
    live: false
  bar_prior_sigma_xy:
    type: double
    default: 0.05
    unit: "m"
    min: 0.001
    max: 0.5
    doc: "Grip-bar filter prior: standard deviation of the particles' initial position."
    live: false
  bar_prior_sigma_yaw:
    type: double
    default: 0.08
    unit: "rad"
    min: 0.001
    max: 1.0
    doc: "Grip-bar filter prior: standard deviation of the particles' initial yaw."
    live: false
  bar_restart_frames:
    type: int
    default: 60
    unit: "frames"
    min: 1
    max: 10000
    doc: "Grip-bar filter: consecutive unconverged frames after which it restarts from the prior."
    live: false
  bar_every_frames:
    type: int
    default: 3
    unit: "frames"
    min: 1
    max: 100
    doc: "Grip-bar filter: runs on every n-th camera frame (1 = every frame); it costs about 25 ms per run at 500 particles."
    live: false
  face_confirm_frames:
    type: int
    default: 5
    unit: "frames"
    min: 1
    max: 100
    doc: "Face filter: consecutive frames with the face found before the user counts as looking back."
    live: false
  look_back_is_go_backward:
    type: bool
    default: true
    doc: "Looking back (face found) is sent as Go Backward, as in the paper's experiment VI.B."
    live: false
  gesture_release_frames:
    type: int
    default: 10
    unit: "frames"
    min: 1
    max: 1000
    doc: "Gestures: frames without a gesture (or face) before the same one is sent as a command again."
    live: false
  particles_every_frames:
    type: int
    default: 3
    unit: "frames"
    min: 1
    max: 100
    doc: "Particle sets of the bar and face filters are published on every n-th processed frame."
    live: false
  object_floor_height:
    type: double
    default: 0.04
    unit: "m"
    min: 0.0
    max: 0.3
    doc: "Floor objects: depth points at or below this height are floor (noise included)."
    live: false
  object_max_range:
    type: double
    default: 3.5
    unit: "m"
    min: 0.5
    max: 4.5
    doc: "Floor objects: farthest horizontal distance from the base looked at."
    live: false
  object_cluster_tolerance:
    type: double
    default: 0.08
    unit: "m"
    min: 0.005
    max: 0.3
    doc: "Floor objects: neighbour distance within one Euclidean cluster."
    live: false
  object_min_points:
    type: int
    default: 8
    unit: "points"
    min: 3
    max: 10000
    doc: "Floor objects: smallest cluster that counts."
    live: false
  object_max_extent:
    type: double
    default: 0.35
    unit: "m"
    min: 0.05
    max: 2.0
    doc: "Floor objects: largest horizontal size of a pickable object (walls, furniture and the chair are larger)."
    live: false
  object_min_top:
    type: double
    default: 0.08
    unit: "m"
    min: 0.02
    max: 1.0
    doc: "Floor objects: an object's top is at least this high (flatter clusters are floor noise)."
    live: false
  bar_search_sigma_xy:
    type: double
    default: 0.08
    unit: "m"
    min: 0.001
    max: 0.5
    doc: "Grip-bar filter when coming back to the chair: spread of the particles' initial position around the holding position."
    live: false
  bar_search_sigma_yaw:
    type: double
    default: 0.1
    unit: "rad"
    min: 0.001
    max: 1.0
    doc: "Grip-bar filter when coming back to the chair: spread of the initial yaw."
    live: false
