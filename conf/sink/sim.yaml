# The MuJoCo-simulated hand (headless). Cameras are off by default: cameras=[top,wrist] publishes Image ports.
type: sim
scene: null          # null = the task's scene (task=cube), else hand_<side>
viewer: false        # true: MuJoCo's passive viewer (needs a display)
collision: null      # the hand's collision set: legacy | primitive | convex | mesh; null = the task's / scene's default
cameras: []          # any of [top, wrist]
camera_width: 224
camera_height: 224
camera_rate_hz: 30   # Hz; null = every tick (two 224x224 cameras render at ~40 fps on 2 cores)
max_catchup_s: 0.1
tactile: false       # true: fingertip touch sensors (N) as Observation.tactile and a 'tactile' port
episode_clock: false # true: restart the physics clock at each episode reset (episodes depend on their seed alone)
