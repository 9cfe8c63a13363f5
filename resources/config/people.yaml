# Tunables of the people module: same format as default.yaml (type, default, unit,
# min, max, doc, live).
#
# Laser people detection and tracking (backend/perception/people): scan
# clustering, leg classification (random forest), leg pairing and the
# multi-person Kalman tracker in the fixed frame.

people:
  clustering:
    max_gap:
      type: double
      default: 0.13
      unit: m
      min: 0.02
      max: 0.5
      doc: Largest distance between two returns of one cluster (leg_tracker's 0.13 m; the classifier was trained with it).
      live: false
    min_points:
      type: int
      default: 3
      unit: "1"
      min: 3
      max: 50
      doc: Clusters with fewer returns are dropped before classification.
      live: false
    max_points:
      type: int
      default: 200
      unit: "1"
      min: 10
      max: 5000
      doc: Clusters with more returns are dropped (walls).
      live: false
    min_range:
      type: double
      default: 0.05
      unit: m
      min: 0.0
      max: 2.0
      doc: Returns closer than this are ignored (the robot's own body, sensor noise).
      live: false
    max_range:
      type: double
      default: 10.0
      unit: m
      min: 1.0
      max: 80.0
      doc: Returns at or beyond this range are ignored; legs further away have too few points to classify.
      live: false
    max_beam_lookahead:
      type: int
      default: 40
      unit: "1"
      min: 1
      max: 200
      doc: Cap on how many beams apart two returns may be and still join one cluster.
      live: false
  detector:
    min_probability:
      type: double
      default: 0.4
      unit: "1"
      min: 0.0
      max: 1.0
      doc: Fraction of forest trees that must vote leg for a cluster to be a leg.
    maintain_probability:
      type: double
      default: 0.1
      unit: "1"
      min: 0.0
      max: 1.0
      doc: A cluster scored from this up to min_probability is a weak leg; it may keep a confirmed track alive (a person standing close in front of furniture scores low) but never starts one. Set it to min_probability or above to switch weak legs off.
      live: false
    max_leg_width:
      type: double
      default: 0.6
      unit: m
      min: 0.1
      max: 2.0
      doc: Clusters whose end points are further apart are not scored as legs.
      live: false
    model_path:
      type: string
      default: ""
      doc: Leg classifier model file (.yml or .yml.gz); empty uses the model built in from resources/models/leg_classifier.yml.gz.
      live: false
  pairing:
    max_leg_distance:
      type: double
      default: 0.7
      unit: m
      min: 0.1
      max: 1.5
      doc: Two legs closer than this may be paired into one person.
    single_leg_min_probability:
      type: double
      default: 0.5
      unit: "1"
      min: 0.0
      max: 1.0
      doc: A leg without a partner still counts as a person when its forest score reaches this.
  tracker:
    process_noise:
      type: double
      default: 1.0
      unit: m^2/s^3
      min: 0.01
      max: 50.0
      doc: White-noise acceleration density of the constant-velocity model; larger follows sharper turns, smaller coasts straighter.
    measurement_sigma:
      type: double
      default: 0.2
      unit: m
      min: 0.01
      max: 1.0
      doc: Standard deviation per axis of a person position from the legs (a lone leg sits up to half a stride from the person's centre).
    camera_sigma:
      type: double
      default: 0.0
      unit: m
      min: 0.0
      max: 2.0
      doc: "Standard deviation per axis of the hip centre of the skeleton associated with a track, used as a position measurement of that track (a person in front of a wall has broken leg clusters, and without the camera the track can slide onto the wall); 0 uses the camera only to keep tracks alive. Off by default: at 0.15 follow_lobby is in band 0.97-0.98 of the time (seeds 11-16, against 0.85-0.98 without) and shopping_trip 0.97, but in follow_corner the longer-lived track leads the search deeper into the room, where the camera, 1.4 m from the user, sees no legs and the face alone does not pass, and seed 41 is not reacquired."
    initial_velocity_sigma:
      type: double
      default: 1.0
      unit: m/s
      min: 0.1
      max: 5.0
      doc: Velocity uncertainty of a newly started track.
    gate_mahalanobis_sq:
      type: double
      default: 9.21
      unit: "1"
      min: 1.0
      max: 100.0
      doc: Squared Mahalanobis gate for associating a detection to a track (chi-square, 2 dof; 9.21 is 99 %).
    max_gate_distance:
      type: double
      default: 1.0
      unit: m
      min: 0.1
      max: 5.0
      doc: No detection further than this from a track's prediction is associated with it, however uncertain the track.
    confirm_hits:
      type: int
      default: 3
      unit: "1"
      min: 1
      max: 50
      doc: Associated detections before a new track is confirmed (reported as a person).
    tentative_max_coast:
      type: double
      default: 0.25
      unit: s
      min: 0.0
      max: 5.0
      doc: An unconfirmed track without detections for longer than this is dropped.
    confirmed_max_coast:
      type: double
      default: 2.0
      unit: s
      min: 0.1
      max: 30.0
      doc: A confirmed track without detections for longer than this is dropped; covers short occlusions (someone passing between robot and user).
    birth_min_separation:
      type: double
      default: 0.4
      unit: m
      min: 0.0
      max: 2.0
      doc: An unassigned detection closer than this to a track updated in the same scan does not start a new track (it is the same person's other leg).
    weak_max_duration:
      type: double
      default: 4.0
      unit: s
      min: 0.1
      max: 600.0
      doc: A confirmed track that only weak legs (people.detector.maintain_probability) have updated for longer than this, with no skeleton of the camera on it either, is dropped, so a track cannot live on leg-like clutter (a door jamb the track slid onto as the user went out of sight; follow_corner seeds 42 and 45 kept such a track 16 s with 30 s here). A person standing with the feet together in the camera's view keeps their track.
  camera_support:
    radius:
      type: double
      default: 0.35
      unit: m
      min: 0.0
      max: 1.0
      doc: A weak leg (between people.detector.maintain_probability and min_probability) this close to where the camera sees a person that no laser track carries counts as a person detection and can start a track (a person standing still with the feet together is one merged cluster that the classifier scores low); 0 turns the camera support off.
      live: false
