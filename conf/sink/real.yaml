# The real Orcahand on its motor bus (orca.hardware.OrcaHand). Calibrate first: `orca calibrate hand=<family>`.
type: real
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
