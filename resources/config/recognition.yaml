# Tunables of the recognition module: same format as default.yaml (type, default, unit,
# min, max, doc, live).
recognition:
  face:
    cascade_file:
      type: string
      default: ""
      doc: Haar cascade XML for face detection; empty searches $ATTENDANT_HAAR_DIR and the opencv-data install folders.
      live: false
    scale_factor:
      type: double
      default: 1.1
      unit: "1"
      min: 1.01
      max: 2.0
      doc: Pyramid step of the cascade search; smaller finds more faces but costs more time.
    min_neighbors:
      type: int
      default: 4
      unit: "1"
      min: 1
      max: 30
      doc: Overlapping raw detections needed to report a face; higher rejects more false faces.
    min_face_px:
      type: int
      default: 30
      unit: px
      min: 12
      max: 480
      doc: Smallest face side searched in a full-frame detection (no head joint known).
    head_region_scale:
      type: double
      default: 2.0
      unit: "1"
      min: 1.2
      max: 8.0
      doc: Side of the square searched around the projected head joint, in expected face sizes.
    size_tolerance:
      type: double
      default: 0.3
      unit: "1"
      min: 0.05
      max: 0.9
      doc: Relative band of face sizes searched around the size expected from the head depth.
    crop_width:
      type: int
      default: 32
      unit: px
      min: 16
      max: 256
      doc: Width of the grey, equalised face patch Fisherfaces works on.
      live: false
    crop_height:
      type: int
      default: 40
      unit: px
      min: 16
      max: 256
      doc: Height of the grey, equalised face patch Fisherfaces works on.
      live: false
    blur_sigma:
      type: double
      default: 0.8
      unit: px
      min: 0.0
      max: 5.0
      doc: Gaussian blur of the prepared face patch (0 = none); suppresses pixel noise and small misalignment.
      live: false
    accept_distance:
      type: double
      default: 0.42
      unit: "1"
      min: 0.0
      max: 1.0
      doc: Normalised face distance at or below which the face alone is taken as the user. 0.42 is the EER threshold on ORL with s21-s30 unknown to the model (attendant-eval face --held-out); the nearest-neighbour boundary 0.5 accepts people the model was not trained on, who score about 0.5 (a third of the others' faces in sessions/scenarios/recognition_crowd.yaml).
    raw_distance_threshold:
      type: double
      default: 1000.0
      unit: "1"
      min: 0.0
      max: 1000000.0
      doc: The thesis' threshold on the raw Fisherfaces distance (OpenCV units), for the thesis decision rule.
  body:
    method:
      type: enum
      default: improved
      choices: [baseline, improved]
      doc: Body-size method; baseline is the thesis exactly (per-frame SVM, mean over the window).
      live: false
    svm_c:
      type: double
      default: 32.0
      unit: "1"
      min: 0.0009765625
      max: 65536.0
      doc: C-SVC cost of the baseline method (thesis value 32).
      live: false
    svm_gamma:
      type: double
      default: 8.0
      unit: "1"
      min: 0.0000305
      max: 1024.0
      doc: RBF kernel width of the baseline method on [-1, 1]-scaled features (thesis value 8).
      live: false
    improved_svm_c:
      type: double
      default: 0.5
      unit: "1"
      min: 0.0009765625
      max: 65536.0
      doc: C-SVC cost of the improved method (attendant-eval body-grid on UTKinect e01 chose 0.5).
      live: false
    improved_svm_gamma:
      type: double
      default: 2.0
      unit: "1"
      min: 0.0000305
      max: 1024.0
      doc: RBF kernel width of the improved method (body-grid on UTKinect e01 chose 2).
      live: false
    window:
      type: int
      default: 15
      unit: "1"
      min: 1
      max: 900
      doc: Skeleton frames aggregated into one body-size decision.
    min_usable_fraction:
      type: double
      default: 0.6
      unit: "1"
      min: 0.0
      max: 1.0
      doc: Share of a body-size window's frames that must pass the method's quality checks for a body score; with fewer (turning, feet leaving the image, a new body) the body gives no score, since a median over a few frames falls far from the user's sizes (crowd scenario, 15-frame windows, below 9 usable frames half of the user's windows scored under 0.5, from 9 none did).
    max_samples_per_take:
      type: int
      default: 300
      unit: "1"
      min: 10
      max: 100000
      doc: Training samples kept per enrolled take (evenly spaced); bounds SVM training time.
      live: false
    training_stride:
      type: int
      default: 3
      unit: "1"
      min: 1
      max: 300
      doc: Frames between consecutive training windows of the improved method.
      live: false
    accept_similarity:
      type: double
      default: 0.5
      unit: "1"
      min: 0.0
      max: 1.0
      doc: Body similarity at or above which the body alone is taken as the user.
    require_tracked:
      type: bool
      default: true
      doc: Improved method uses a frame only if every joint the features need is tracked, not inferred.
    min_knee_angle:
      type: double
      default: 140.0
      unit: deg
      min: 0.0
      max: 180.0
      doc: Improved method skips frames with a knee bent more than this (sitting, crouching).
    min_hip_angle:
      type: double
      default: 130.0
      unit: deg
      min: 0.0
      max: 180.0
      doc: Improved method skips frames whose torso-to-thigh angle is below this (bending, sitting).
    max_asymmetry:
      type: double
      default: 0.25
      unit: "1"
      min: 0.0
      max: 2.0
      doc: Improved method skips frames whose left and right arm or leg lengths differ by more than this fraction.
  dress:
    patch_size:
      type: int
      default: 5
      unit: px
      min: 1
      max: 31
      doc: Side of the square patch sampled at each joint (odd; even values are rounded up).
      live: false
    accept_similarity:
      type: double
      default: 0.8
      unit: "1"
      min: 0.0
      max: 1.0
      doc: Dress cosine similarity at or above which the dress alone is taken as the user's.
  fusion:
    rule_file:
      type: string
      default: ""
      doc: FLL rule base of the fuzzy fusion; empty uses resources/fusion/user_fusion.fll.
      live: false
    accept_threshold:
      type: double
      default: 0.75
      unit: "1"
      min: 0.0
      max: 1.0
      doc: Fused user score at or above which the person is accepted as the user (thesis 0.75).
