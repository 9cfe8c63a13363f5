# Tunables of user following (seed 001): the recognition stage's rates, the
# laser people stage (camera mount, skeleton-to-track association), the user
# identity, the follow controller with its limits and the laser safety
# check, and the re-tracking state machine. Same format as default.yaml.
following:
  recognition:
    face_rate:
      type: double
      default: 10.0
      unit: Hz
      min: 0.5
      max: 30.0
      doc: Face detections per tracked skeleton and second (the head-region search costs a few ms).
    face_hold:
      type: double
      default: 0.5
      unit: s
      min: 0.0
      max: 5.0
      doc: A face score is reused for this long when the face is not searched again.
    body_memory:
      type: double
      default: 10.0
      unit: s
      min: 0.0
      max: 60.0
      doc: The body-size similarity of a skeleton is the median of its window scores over this long; it stands in while the window has too few usable frames (turning on the spot, standing so close that the hands leave the image), and one odd window (hands at the image edge) does not decide. Body sizes do not change, and the tracker gives a re-acquired person a new body id. 0 uses the current window only.
    forget_after:
      type: double
      default: 1.0
      unit: s
      min: 0.1
      max: 10.0
      doc: A skeleton body id not reported for this long is forgotten.
  camera:
    x:
      type: double
      default: 0.1
      unit: m
      min: -1.0
      max: 1.0
      doc: Colour camera position ahead of the base centre (base frame).
      live: false
    y:
      type: double
      default: 0.0
      unit: m
      min: -1.0
      max: 1.0
      doc: Colour camera position left of the base centre (base frame).
      live: false
    z:
      type: double
      default: 1.35
      unit: m
      min: 0.1
      max: 2.5
      doc: Colour camera height above the floor.
      live: false
    pitch:
      type: double
      default: 0.0
      unit: rad
      min: -1.0
      max: 1.0
      doc: Colour camera pitch, positive looking down.
      live: false
  association:
    max_distance:
      type: double
      default: 0.6
      unit: m
      min: 0.1
      max: 2.0
      doc: Largest distance between a skeleton's hip centre and a laser track for the two to be one person.
  identity:
    min_accepts:
      type: int
      default: 3
      unit: "1"
      min: 1
      max: 30
      doc: Accepted recognitions of one skeleton (within accept_window) before its track gets the user's id.
    accept_window:
      type: double
      default: 1.0
      unit: s
      min: 0.1
      max: 10.0
      doc: Time window in which min_accepts accepted recognitions must fall.
    reject_score:
      type: double
      default: 0.45
      unit: 1
      min: 0.0
      max: 1.0
      doc: Fused score at or below which a recognition counts as a clear rejection.
    max_rejects:
      type: int
      default: 20
      unit: "1"
      min: 1
      max: 1000
      doc: Consecutive clear rejections of the skeleton on the user's track before the track loses the user's id.
  controller:
    follow_distance:
      type: double
      default: 1.8
      unit: m
      min: 0.8
      max: 4.0
      doc: Distance kept behind the user (thesis 1.8 m, the Kinect's limit).
    standing_distance:
      type: double
      default: 1.6
      unit: m
      min: 0.8
      max: 4.0
      doc: Distance kept while the user stands; it grows linearly with her speed away from the robot to follow_distance at walking_speed. Waiting a little closer than follow_distance gives the robot, which reacts after the laser tracker's lag and accelerates at about half her rate, room to fall back into when she sets off. Set it to follow_distance for one fixed distance.
    walking_speed:
      type: double
      default: 1.0
      unit: m/s
      min: 0.1
      max: 3.0
      doc: User speed from which follow_distance is kept (see standing_distance).
    distance_gain:
      type: double
      default: 1.5
      unit: 1/s
      min: 0.0
      max: 5.0
      doc: Forward speed per metre of distance beyond follow_distance.
    speed_feedforward:
      type: double
      default: 1.0
      unit: 1
      min: 0.0
      max: 1.5
      doc: Share of the user's own speed (towards or away from the robot) added to the forward speed. Below 1 the robot lags by (1 - share) u / distance_gain behind follow_distance while she walks at u; the stopping-distance cap (min_distance), not this share, keeps it from closing in when she stops.
    heading_gain:
      type: double
      default: 2.0
      unit: 1/s
      min: 0.0
      max: 10.0
      doc: Turn rate per radian of bearing to the user.
    max_linear:
      type: double
      default: 1.4
      unit: m/s
      min: 0.05
      max: 2.0
      doc: Forward speed limit; above the user's walking speed, or a lag (at the start, after a turn) is never made up.
    max_angular:
      type: double
      default: 1.4
      unit: rad/s
      min: 0.05
      max: 3.0
      doc: Turn rate limit.
    max_linear_accel:
      type: double
      default: 1.0
      unit: m/s^2
      min: 0.05
      max: 5.0
      doc: Forward acceleration limit.
    max_linear_decel:
      type: double
      default: 2.0
      unit: m/s^2
      min: 0.05
      max: 8.0
      doc: Braking limit (forward speed falling). Must not exceed what the base brakes at, or the stopping-distance cap (min_distance) lets the robot come closer than it can stop; the simulated diff-drive base brakes at 2 m/s^2 unless the scenario sets max_linear_decel. The laser safety stop is not bound by it.
    min_distance:
      type: double
      default: 1.5
      unit: m
      min: 0.3
      max: 5.0
      doc: "Distance to the user the robot must be able to stop short of: the forward speed v is capped so that v reaction_time + v^2 / (2 max_linear_decel) <= d - min_distance + u^2 / (2 user_decel), u the user's speed away from the robot, d the distance to the user, so a user who stops is not run into and the robot does not end up closer than this."
    user_decel:
      type: double
      default: 1.5
      unit: m/s^2
      min: 0.1
      max: 10.0
      doc: How hard the user is assumed to brake when she stops (people stop from walking within a step or two, 1.5-2.5 m/s^2; the simulated walkers brake at 1.5); with a robot that brakes softer the stopping-distance cap keeps it farther back the faster she walks.
    reaction_time:
      type: double
      default: 0.3
      unit: s
      min: 0.0
      max: 2.0
      doc: Time from the user braking to the robot braking, for the stopping-distance cap (the laser track's speed, a constant-velocity Kalman filter at people.tracker.process_noise 1, lags hers by 0.3-0.4 s when she brakes).
    max_angular_accel:
      type: double
      default: 2.5
      unit: rad/s^2
      min: 0.05
      max: 10.0
      doc: Turn acceleration limit.
    stop_distance:
      type: double
      default: 0.45
      unit: m
      min: 0.1
      max: 2.0
      doc: Laser return this close ahead (inside the corridor) stops forward motion.
    slow_distance:
      type: double
      default: 1.0
      unit: m
      min: 0.2
      max: 4.0
      doc: Laser return this close ahead scales forward speed down linearly to stop_distance.
    corridor_half_width:
      type: double
      default: 0.3
      unit: m
      min: 0.1
      max: 1.0
      doc: Half width of the corridor ahead checked for obstacles (the base's half width plus margin).
  search:
    lost_pause:
      type: double
      default: 0.5
      unit: s
      min: 0.0
      max: 10.0
      doc: Time the robot waits after losing the user before it starts searching.
    goal_tolerance:
      type: double
      default: 1.0
      unit: m
      min: 0.1
      max: 3.0
      doc: Distance to the last position seen at which driving there ends. Not much less than 1 m, as she is usually near where she was last seen, and the camera at 1.4 m from a person sees no legs (no body-size score) and the face alone rarely passes (follow_corner, seeds 41-48 at 0.6 m - 0.9 m take 12-14 s to reacquire in half the seeds).
    turn_rate:
      type: double
      default: 0.7
      unit: rad/s
      min: 0.1
      max: 2.0
      doc: Turn rate while looking around.
    turn_angle:
      type: double
      default: 6.283
      unit: rad
      min: 0.0
      max: 12.6
      doc: How far the robot turns looking for the user at the last position seen.
    wait:
      type: double
      default: 10.0
      unit: s
      min: 0.0
      max: 300.0
      doc: Time it waits after looking around before returning to Tracking.
    drive_timeout:
      type: double
      default: 20.0
      unit: s
      min: 1.0
      max: 300.0
      doc: Longest drive towards the last position seen.
    goal_clearance:
      type: double
      default: 0.35
      unit: m
      min: 0.0
      max: 2.0
      doc: The search drives to the newest position the user was seen at with no laser return closer than this (the base's radius and a margin; the newest scan and what the laser saw stay put over the last 5 s); newer positions at a wall end or door jamb, where a sliding track left them, are skipped.
    opening_lookahead:
      type: double
      default: 1.5
      unit: m
      min: 0.0
      max: 5.0
      doc: How far past the last position seen, in the direction the user was walking there, the search looks for a door she walked into (a gap of at most 2 m between laser returns on either side of her way; the returns are the newest scan and what the laser saw stay put over the last 5 s). If there is one, the drive goes on to the gap's middle and goal_tolerance through it, so that it ends in the doorway (from short of the door its jambs hide the room), and the turn starts towards the side of the room the robot could not see. 0 drives to the last position seen only.
    blocked_timeout:
      type: double
      default: 2.0
      unit: s
      min: 0.1
      max: 60.0
      doc: The drive towards the last position seen gives up and turns to look when the laser safety check has stopped it for this long (a person or a door jamb in the way).
