# Tunables of user enrollment (backend/recognition/enrollment): where the
# enrolled user comes from, the background people the user model is trained
# against, and the quality checks of the enrollment procedure. Same format
# as default.yaml.
enrollment:
  store_path:
    type: string
    default: ""
    doc: Enrollment store (SQLite) to load the user from and to store users enrolled with ENROLL_START in; empty enrolls the scenario's user at start from simulated captures and keeps ENROLL_START users in memory only.
    live: false
  user:
    type: string
    default: ""
    doc: Name of the user in the store to follow; empty takes the store's only user.
    live: false
  capture_frames:
    type: int
    default: 150
    unit: "1"
    min: 30
    max: 3000
    doc: Camera frames of an enrollment capture, both the simulated session (30 Hz) of a scenario's user and a live capture started with ENROLL_START.
    live: false
  model_swap_delay:
    type: double
    default: 4.0
    unit: s
    min: 0.0
    max: 60.0
    doc: Source time from the last frame of an ENROLL_START capture to the moment its model replaces the one in use. Training runs on a worker meanwhile and the stage keeps recognising with the old model; if the training is not done by then the stage waits for it there, so the swap is at the same frame for the same scenario and seed on any machine. 0 swaps at the next update (the stage then waits for the whole training).
    live: false
  face_background:
    type: string
    default: "2-3,5-6,8-10,13-14,16-17,19-21,23-24,26,28-30"
    doc: ORL subjects (faces/orl/sN, 1-30) the face model is trained against; must not include the enrolled person (the default leaves out every face the scenarios use).
    live: false
  body_background:
    type: string
    default: "2-10"
    doc: UTKinect subjects (joints_sNN) the body-size model is trained against; must not include the enrolled person.
    live: false
  min_distance:
    type: double
    default: 1.0
    unit: m
    min: 0.5
    max: 4.0
    doc: Nearest hip depth at which enrollment samples are taken.
    live: false
  max_distance:
    type: double
    default: 3.6
    unit: m
    min: 0.8
    max: 6.0
    doc: Farthest hip depth at which enrollment samples are taken.
    live: false
  min_face_sharpness:
    type: double
    default: 20.0
    unit: 1
    min: 0.0
    max: 10000.0
    doc: Variance of the Laplacian (grey levels squared) a face patch needs to be kept; blurred faces are rejected.
    live: false
  max_face_samples:
    type: int
    default: 60
    unit: "1"
    min: 1
    max: 10000
    doc: Face samples kept per enrolled user.
    live: false
  max_skeleton_samples:
    type: int
    default: 600
    unit: "1"
    min: 10
    max: 100000
    doc: Skeleton frames kept per enrolled user.
    live: false
