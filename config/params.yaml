# Default parameters of the unimorph_grasp node (the same values the node declares; test_node_params checks it).
# Use: ros2 run unimorph_grasp_ros server --ros-args --params-file config/params.yaml
/**:
  ros__parameters:
    # topics (read at start-up)
    robot_description_topic: robot_description   # std_msgs/String, transient local + reliable
    cloud_topic: object_cloud                     # sensor_msgs/PointCloud2, sensor-data QoS
    # planning defaults (a request's 0 / empty fields fall back to these)
    planner: auto
    num_grasps: 5
    num_samples: 64
    verify: true            # streaming mode only: requests carry their own flag
    timeout: 60.0           # s, preprocessing + planning + verification
    seed: 0
    anytime:
      max_rounds: 0         # proposal rounds per request at most; 0 = until num_grasps passed or the deadline
      part_size: 16         # candidates per part of a round, each verified as it comes; 0 = the whole round
      prefetch: true        # propose the next part while the verifier checks the current one
      adaptive_first_part: true  # first part of a round sized to the hand's pass rate so far (1-2 parts)
    optimization:
      steps: 75             # Adam steps per round (read at start-up); the library's default is 150
    device: cpu             # learned planners only
    checkpoint: ''          # learned planners only; empty = the shipped checkpoint
    verifier:
      profile: robust       # robust (node default) | paper (reference protocol of the paper's tables)
      workers: 0            # verification processes; 0 = one per CPU core
    # cloud preprocessing, in the cloud's frame (no TF look-up)
    crop_box:
      enabled: false
      min: [-1.0, -1.0, -1.0]
      max: [1.0, 1.0, 1.0]
    remove_table: false     # drop the dominant support plane (clouds that still contain the table)
    table_distance: 0.01
    voxel_size: 0.002       # m, 0 = off
    max_points: 2048        # farthest-point sampling down to this budget
    min_points: 32          # fewer usable points -> INVALID_CLOUD
    # streaming: plan on each new cloud, publish on ~/grasps
    streaming:
      enabled: false
      max_rate: 1.0         # Hz at most (read at start-up); clouds arriving in between are dropped
      max_age: 5.0          # s; older clouds are not planned on
    # hands
    hand_wait: 5.0          # s a request waits for a hand to arrive (one being loaded: up to its timeout)
    hand_root_link: ''      # the hand's root link inside a full robot description; empty = the URDF root
    pose_link: ''           # link whose pose grasp_pose reports (e.g. the arm's flange); empty = the hand root
    hand_override_file: ''  # mapping override YAML; empty = config/hands/<robot name>.yaml when present
    mesh_search_paths: ['']  # folders for package:// and relative mesh URIs ('' entries are ignored)
    # MoveIt-shaped results: straight approach before the grasp pose, retreat after closing [m]
    approach:
      desired_distance: 0.1
      min_distance: 0.05
    retreat:
      desired_distance: 0.1
      min_distance: 0.05
    # the scene (docs/scenes.md): the table the object stands on, where the hand may come from, one camera's view
    support_plane:
      coef: [0.0, 0.0, 0.0, 0.0]  # a b c d in the cloud frame, normal toward free space; all zero = none
      from_table: true      # the plane remove_table found is the support plane
      tolerance: 0.005      # m hand collision points may reach below it
    approach_cone:
      axis: [0.0, 0.0, 0.0]  # hand-toward-object direction in the cloud frame
      half_angle: 0.0       # rad; 0 = any direction
      standoff: 0.0         # m of free approach before the grasp; 0 = not checked
    single_view:
      detect: auto          # auto | always | never: one sensor's view? (auto: only where a sensor could be)
      min_range: 0.1        # m: a frame origin closer than this to the cloud is not a sensor
      completion: mirror_shadow  # mirror_shadow | mirror | shadow | none: the hidden side of a single-view cloud
      shadow_depth: 1.0     # occluded depth: back = nearest + this x smaller extent across the view; ray: x larger
      shadow_bound: back    # back | ray: all rays end at the guessed back, or the cap behind each seen point
      mirror_frame: auto    # auto | view | upright: the back's symmetry plane (upright needs a support plane)
      lean_check: true      # mirror_shadow: a grasp must also hold the mirror alone
    markers:
      max_grasps: 10
      alpha: 0.6
