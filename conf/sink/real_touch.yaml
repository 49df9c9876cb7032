# The real Orcahand with its sensing board: fingertip sensors (touch), joint encoders (joint) or both (full).
# Everything of sink=real (conf/sink/real.yaml), plus the last three keys.
type: real_touch
port: auto              # or /dev/ttyUSB0, COM3, or the path `orca emulate` prints
baudrate: null          # null = the hand model's baud rate
calibration_path: null  # null = ~/.orca/calibration/<hand>_<side>_<version>.yaml
watchdog_s: 0.5         # hold where the hand is when no fresh command arrives for this long; 0 = off
thermal_limit_c: 70     # hold with torque off at this temperature...
thermal_hysteresis_c: 10  # ...until every motor is this much cooler
stale_after_s: 0.25
bus_retries: 2
bus_watchdog_s: 0.1      # Dynamixel: motors stop by themselves this long after the host goes silent (kill -9); 0 = off
fast_read: true
overlap_bus: false       # opt-in (the command watchdog hold is wrong with it: known bug) split-phase ticks: goals + read request sent at the end of a tick, reply collected at the next
max_current_ma: null    # null = the hand model's max_current_ma
move_to_neutral: false
cameras: null           # recorded cameras, {name: OpenCV index | /dev/video path | URL}, e.g. {top: 0, wrist: 2}
camera_width: 224       # published (stored) image size: centre crop to this aspect, then resize
camera_height: 224
capture_width: 640      # resolution and rate requested from each camera
capture_height: 480
capture_fps: 30
sensor_port: auto       # the sensing board's port; auto = ask every USB serial port but the motor bus
variant: auto           # auto | touch | joint | full (auto = the board's provisioned code, else probing)
closed_loop: true       # encoder hands: PI trim of the joint targets by the encoder error
