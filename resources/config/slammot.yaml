# Tunables of the slammot module: same format as default.yaml (type, default, unit,
# min, max, doc, live).
slammot:
  resolution:
    type: double
    default: 0.05
    unit: "m"
    min: 0.01
    max: 1.0
    doc: Occupancy grid cell size.
    live: false
  log_odds_hit:
    type: double
    default: 0.85
    unit: "1"
    min: 0.01
    max: 5.0
    doc: Log-odds added to the endpoint cell of a laser return.
    live: false
  log_odds_miss:
    type: double
    default: -0.4
    unit: "1"
    min: -5.0
    max: -0.01
    doc: Log-odds added to each cell a beam passes through.
    live: false
  log_odds_min:
    type: double
    default: -2.0
    unit: "1"
    min: -20.0
    max: -0.01
    doc: Lower clamp of a cell's log-odds, so it can become occupied again quickly.
    live: false
  log_odds_max:
    type: double
    default: 3.5
    unit: "1"
    min: 0.01
    max: 20.0
    doc: Upper clamp of a cell's log-odds.
    live: false
  occupied_thresh:
    type: double
    default: 0.65
    unit: "1"
    min: 0.5
    max: 1.0
    doc: Occupancy probability above which a cell is occupied (map_server occupied_thresh).
    live: false
  free_thresh:
    type: double
    default: 0.196
    unit: "1"
    min: 0.0
    max: 0.5
    doc: Occupancy probability below which a cell is free (map_server free_thresh).
    live: false
  max_range:
    type: double
    default: 30.0
    unit: "m"
    min: 0.5
    max: 100.0
    doc: Readings longer than this are treated as no return.
    live: false
  min_range:
    type: double
    default: 0.05
    unit: "m"
    min: 0.0
    max: 5.0
    doc: Readings shorter than this are treated as no return.
    live: false
  linear_window:
    type: double
    default: 0.5
    unit: "m"
    min: 0.0
    max: 5.0
    doc: Largest half-width of the x and y correlative search around the odometry prior.
    live: false
  angular_window:
    type: double
    default: 0.35
    unit: "rad"
    min: 0.0
    max: 3.14
    doc: Largest half-width of the yaw correlative search around the odometry prior.
    live: false
  angular_step:
    type: double
    default: 0.005
    unit: "rad"
    min: 0.0001
    max: 0.1
    doc: Yaw step of the correlative search.
    live: false
  point_spacing:
    type: double
    default: 0.05
    unit: "m"
    min: 0.0
    max: 1.0
    doc: Consecutive scan points closer than this are dropped before matching.
    live: false
  window_sigmas:
    type: double
    default: 3.0
    unit: "1"
    min: 0.5
    max: 20.0
    doc: Half-widths of the correlative search in odometry-prior sigmas (at most linear_window and angular_window).
    live: false
  point_weight:
    type: double
    default: 1.0
    unit: "1"
    min: 0.01
    max: 100.0
    doc: Weight of each scan point's likelihood-field value against the odometry prior's log-density (a point then counts as if its error had the standard deviation field_sigma / sqrt(point_weight)).
    live: false
  odometry_sigma_trans:
    type: double
    default: 0.1
    unit: "1"
    min: 0.0
    max: 2.0
    doc: Odometry noise for the match prior, sigma on x and on y per scan as a fraction of the step length.
    live: false
  odometry_sigma_rot:
    type: double
    default: 0.05
    unit: "1"
    min: 0.0
    max: 2.0
    doc: Odometry noise for the match prior, yaw sigma per scan as a fraction of the step rotation.
    live: false
  odometry_sigma_min_xy:
    type: double
    default: 0.01
    unit: "m"
    min: 0.0001
    max: 1.0
    doc: Smallest odometry sigma on x and on y per scan (added in quadrature to the fraction).
    live: false
  odometry_sigma_min_yaw:
    type: double
    default: 0.005
    unit: "rad"
    min: 0.0001
    max: 1.0
    doc: Smallest odometry yaw sigma per scan (added in quadrature to the fraction).
    live: false
  gauss_newton_iterations:
    type: int
    default: 10
    unit: "1"
    min: 0
    max: 100
    doc: Gauss-Newton refinement iterations on the interpolated likelihood field (0 = none).
    live: false
  min_score:
    type: double
    default: 0.3
    unit: "1"
    min: 0.0
    max: 1.0
    doc: Mean likelihood-field value below which a match is rejected and odometry is used.
    live: false
  moving_free_log_odds:
    type: double
    default: -1.2
    unit: "1"
    min: -20.0
    max: 0.0
    doc: A return whose endpoint cell has log-odds at or below this is in known free space.
    live: false
  moving_clearance:
    type: double
    default: 0.25
    unit: "m"
    min: 0.0
    max: 2.0
    doc: A moving-object candidate has no occupied cell within this distance.
    live: false
  moving_segment_gap:
    type: double
    default: 0.3
    unit: "m"
    min: 0.01
    max: 5.0
    doc: Consecutive returns further apart than this start a new scan segment (moving objects are whole segments).
    live: false
  moving_max_size:
    type: double
    default: 1.2
    unit: "m"
    min: 0.0
    max: 20.0
    doc: Longer scan segments (first to last return) are never moving-object candidates.
    live: false
  field_sigma:
    type: double
    default: 0.1
    unit: "m"
    min: 0.01
    max: 1.0
    doc: Standard deviation of the likelihood field's Gaussian of the obstacle distance.
    live: false
  field_block:
    type: int
    default: 8
    unit: "1"
    min: 1
    max: 64
    doc: Cells per side of a translation block of the coarse matching level.
    live: false
  field_radius:
    type: double
    default: 32.0
    unit: "m"
    min: 1.0
    max: 500.0
    doc: In mapping mode the likelihood field is rebuilt each scan over the cells the search can reach, at most this half-width around the robot.
    live: false
  detect_moving:
    type: bool
    default: true
    doc: Output moving-object candidates; their returns free the space before them but do not mark the map occupied.
    live: false
  people_clearance:
    type: double
    default: 0.35
    unit: "m"
    min: 0.0
    max: 2.0
    doc: In the pipeline, returns this close to a person the people tracker follows do not mark the map (SLAMMOT's tracked moving objects); 0 maps them.
    live: false
  pipeline:
    enabled:
      type: bool
      default: true
      doc: Run the mapping (SLAMMOT) on the shopping robot's laser in the pipeline, publishing /slam/pose and /slam/map.
      live: false
    resolution:
      type: double
      default: 0.05
      unit: "m"
      min: 0.01
      max: 1.0
      doc: "Cell size of the map built in the pipeline (slammot.resolution is for the offline tools). The pose is biased by up to half a cell: on follow_short 2.9 cm RMSE at 5 cm cells, 1.2 cm at 2.5 cm, but a matched scan then costs 2.5-3.8 ms instead of 0.9-1.3 ms (BM_LaserPathWithSlamPerScan)."
      live: false
    match_distance:
      type: double
      default: 0.1
      unit: "m"
      min: 0.0
      max: 5.0
      doc: A scan is matched and mapped once the odometry has moved this far since the last matched scan (gmapping's linearUpdate); in between the pose follows the odometry, so a robot standing still does not creep.
      live: false
    match_angle:
      type: double
      default: 3.0
      unit: "deg"
      min: 0.0
      max: 90.0
      doc: Or turned this much (gmapping's angularUpdate).
      live: false
    map_period:
      type: double
      default: 1.0
      unit: "s"
      min: 0.1
      max: 60.0
      doc: Period of the occupancy map published on /slam/map.
