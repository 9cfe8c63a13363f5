# Tunables of the behaviours (escort and following).
behavior:
  escort:
    push_speed:
      type: double
      default: 0.25
      unit: m/s
      min: 0.05
      max: 0.6
      doc: Walking speed of the humanoid while it pushes the wheelchair forward.
    turn_rate:
      type: double
      default: 0.25
      unit: rad/s
      min: 0.05
      max: 1.0
      doc: Turning rate of the humanoid with the wheelchair when turning in place.
    fetch:
      walk_speed:
        type: double
        default: 0.25
        unit: m/s
        min: 0.05
        max: 0.6
        doc: "Walking speed of the humanoid away from the wheelchair (fetching an object)."
        live: false
      turn_rate:
        type: double
        default: 0.4
        unit: rad/s
        min: 0.05
        max: 1.0
        doc: "Turning rate of the humanoid away from the wheelchair."
        live: false
      back_off:
        type: double
        default: 0.45
        unit: m
        min: 0.2
        max: 1.5
        doc: "How far the humanoid steps straight back from the grip bar before it turns away, and where it lines up again on the way back."
        live: false
      search_distance:
        type: double
        default: 2.5
        unit: m
        min: 0.5
        max: 8.0
        doc: "How far along the pointed direction (from the user's hand) the object is looked for."
        live: false
      view_distance:
        type: double
        default: 1.5
        unit: m
        min: 0.0
        max: 5.0
        doc: "The search walk along the pointed direction ends this far short of search_distance: the head camera sees the floor from about 1.3 m ahead."
        live: false
      ray_corridor:
        type: double
        default: 0.5
        unit: m
        min: 0.05
        max: 2.0
        doc: "Objects farther than this from the pointed ray were not what the user pointed at."
        live: false
      reach_distance:
        type: double
        default: 0.5
        unit: m
        min: 0.25
        max: 0.8
        doc: "Distance from the base centre to the object when the humanoid stops to pick it up."
        live: false
      object_confirm:
        type: int
        default: 3
        unit: detections
        min: 1
        max: 50
        doc: "Agreeing detections of the object before the humanoid walks up to it."
        live: false
      bar_alignment_xy:
        type: double
        default: 0.06
        unit: m
        min: 0.005
        max: 0.2
        doc: "After finding the grip bar: if it is farther than this from where the hands hold it, the humanoid steps up to it and looks again (the arms reach 0.10 m and 10 deg from there; the grasp is aimed at the estimate)."
        live: false
      bar_alignment_yaw:
        type: double
        default: 0.1
        unit: rad
        min: 0.005
        max: 0.5
        doc: "The same for the bar's yaw."
        live: false
      bar_confirm:
        type: int
        default: 5
        unit: estimates
        min: 1
        max: 50
        doc: "Converged bar-filter estimates in a row, all within bar_steady_xy and bar_steady_yaw of their mean, before the humanoid decides to grasp or to step up."
        live: false
      bar_steady_xy:
        type: double
        default: 0.005
        unit: m
        min: 0.0005
        max: 0.1
        doc: "A converged bar estimate still creeps towards the truth: the window's estimates must stay this close to their mean position."
        live: false
      bar_steady_yaw:
        type: double
        default: 0.01
        unit: rad
        min: 0.0005
        max: 0.2
        doc: "The same for their yaw."
        live: false
      max_alignments:
        type: int
        default: 3
        unit: times
        min: 0
        max: 20
        doc: "Steps up to the bar before it grasps with the estimate it has."
        live: false
