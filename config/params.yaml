# Default parameters of the unimorph_grasp node, generated from unimorph_grasp_ros/grasp_service/parameters.py
# (make params); edit the schema, not this file.
# Use: ros2 run unimorph_grasp_ros server --ros-args --params-file config/params.yaml
/**:
  ros__parameters:
    # go through configure and activate at start, so `ros2 run` serves at once; false: wait unconfigured for `ros2
    # lifecycle set` or a lifecycle manager (the managed launch: `autostart:=false`) (read-only)
    autostart: true
    # URDF topic (std_msgs/String, transient local) (read-only)
    robot_description_topic: robot_description
    # object point cloud topic (sensor_msgs/PointCloud2) (read-only)
    cloud_topic: object_cloud
    # default planner name: `auto` (each part of the search to the planner that has verified best on this hand so
    # far; docs/planners.md), `optimization` (the baseline: no learned weights) or `diffusion` (the shipped
    # UniMorphGrasp checkpoint: 10 DDIM steps, each sample refined 50 steps; a hand whose palm faces outside the
    # training hands' spread is planned re-rooted, docs/decisions.md)
    planner: auto
    # grasps returned when a request says 0 (range: what a request may ask for)
    num_grasps: 5
    # candidates proposed per round when a request says 0
    num_samples: 64
    # streaming mode: verify grasps in pybullet (requests carry their own flag)
    verify: true
    # seconds allowed per request when it says 0 (preprocessing + planning + verification)
    timeout: 60.0
    # random seed when a request says 0
    seed: 0
    anytime:
      # proposal rounds per request at most (0 = until num_grasps passed or the deadline)
      max_rounds: 0
      # candidates per part of a round, each verified as it comes (0 = the whole round at once); chosen in
      # docs/decisions.md
      part_size: 16
      # propose the next part while the verifier checks the current one (one part ahead, cancelled when not
      # needed)
      prefetch: true
      # size each round's first part to the candidates the hand needed so far (its pass rate over earlier
      # requests), in whole parts, at most two (docs/decisions.md)
      adaptive_first_part: true
    optimization:
      # Adam steps per round of the optimization planner: 75 halves the time to 5 robust grasps against the
      # library's 150 for barrett_like and allegro_like (docs/decisions.md) (read-only)
      steps: 75
    # torch device for learned planners ("cpu", "cuda"): `diffusion` runs its network there, FK and ranking stay
    # on the CPU; without CUDA, "cuda" fails configure with that reason (read-only)
    device: cpu
    # model checkpoint for learned planners (empty = the one the package ships) (read-only)
    checkpoint: ''
    # folder of hands' own diffusion weights (`unimorph-grasp specialize`), found by the hash of
    # robot_description: a hand with a sound file there is planned on it (auto gives it the first part), every
    # other hand on `checkpoint`; a bad file is refused with its reason in the log and results (empty =
    # $UNIMORPH_SPECIALIZED_DIR or ~/.local/share/unimorph_grasp_ros/specialized; "none" = look nowhere) (read-
    # only)
    checkpoint_dir: ''
    verifier:
      # pybullet check: "robust" (node default) or "paper" (reference protocol)
      profile: robust
      # verification processes (0 = one per CPU core)
      workers: 0
    crop_box:
      # keep only points inside [crop_box.min, crop_box.max] (cloud frame)
      enabled: false
      # crop box lower corner x, y, z [m] in the cloud frame
      min: [-1.0, -1.0, -1.0]
      # crop box upper corner x, y, z [m] in the cloud frame
      max: [1.0, 1.0, 1.0]
    # remove the dominant plane (support surface) and what lies behind it
    remove_table: false
    # plane inlier distance for table removal [m]
    table_distance: 0.01
    # voxel grid downsampling cell [m] (0 = off)
    voxel_size: 0.002
    # point budget after downsampling (farthest-point sampling)
    max_points: 2048
    # fewer usable points than this is INVALID_CLOUD
    min_points: 32
    streaming:
      # plan on every new cloud and publish on ~/grasps
      enabled: false
      # streaming plans per second at most (stale clouds are dropped) (read-only)
      max_rate: 1.0
      # streaming skips clouds received longer ago than this [s]
      max_age: 5.0
    # seconds a request with no hand in service waits for a URDF on robot_description before NO_HAND (one being
    # loaded is waited for up to the request's timeout; action feedback stage `waiting for hand`)
    hand_wait: 5.0
    # root link of the hand inside robot_description (empty = the URDF root: a bare hand); arm joints above it are
    # ignored
    hand_root_link: ''
    # link whose pose grasp_pose reports (empty = the hand root; any link rigidly attached to it, e.g. the arm
    # flange, or a hand link)
    pose_link: ''
    # mapping override YAML (empty = config/hands/<robot name>.yaml if present)
    hand_override_file: ''
    # folders searched for package:// and relative mesh URIs (empty entries are ignored)
    mesh_search_paths: ['']
    approach:
      # approach distance before the grasp pose [m]
      desired_distance: 0.1
      # least approach distance that still counts [m]
      min_distance: 0.05
    retreat:
      # retreat distance after closing [m]
      desired_distance: 0.1
      # least retreat distance that still counts [m]
      min_distance: 0.05
    markers:
      # grasps drawn on ~/markers
      max_grasps: 10
      # marker opacity
      alpha: 0.6
    support_plane:
      # default support plane a b c d (cloud frame, normal toward free space; all zero = none); requests may
      # give their own
      coef: [0.0, 0.0, 0.0, 0.0]
      # the plane `remove_table` found becomes the support plane
      from_table: true
      # how far hand collision points may reach below the support plane [m]
      tolerance: 0.005
    approach_cone:
      # default approach cone axis (hand toward object, cloud frame)
      axis: [0.0, 0.0, 0.0]
      # default approach cone half angle [rad] (0 = any direction)
      half_angle: 0.0
      # free travel required along the approach before the grasp [m] (0 = not checked)
      standoff: 0.0
    single_view:
      # is a cloud one sensor's view? `auto`: only where a sensor could be (a camera optical frame, the
      # request's viewpoint, or a frame origin outside the cloud's bounding box and farther than
      # `single_view.min_range` from it) and the cloud looks like one view from there; `always`; `never` (a full
      # cloud). The request's `single_view` field overrides it (docs/scenes.md)
      detect: auto
      # a frame origin closer than this to any cloud point is not a sensor [m] (depth cameras see from 0.07-0.5
      # m)
      min_range: 0.1
      # hidden side of a single-view cloud: `mirror_shadow` (planners: mirrored in; verifier: mirrored in +
      # occluded volume), `mirror`, `shadow` or `none` (docs/scenes.md)
      completion: mirror_shadow
      # depth of the occluded volume: with `shadow_bound` `back`, x the cloud's smaller extent across the view
      # beyond its nearest depth; with `ray`, x its larger extent behind each seen point (it also ends at the
      # support plane)
      shadow_depth: 1.0
      # where the occluded volume's rays end: `ray` (the depth cap behind each seen point) or `back` (all at one
      # depth, the mirror's guessed back: nearest depth + `shadow_depth` x the smaller extent across the view;
      # docs/scenes.md)
      shadow_bound: back
      # where the hidden back is guessed: `view` (mirror perpendicular to the viewing direction), `upright`
      # (perpendicular to the support plane and the view's horizontal direction: exact for cans and bottles),
      # `auto` (upright unless the camera's view rules out its back; docs/scenes.md)
      mirror_frame: auto
      # with `mirror_shadow`, a verified grasp must also hold the mirror completion alone (the union with the
      # occluded volume gives fingers more to hold than is there; docs/scenes.md)
      lean_check: true
