# The pipeline orca runs: one option per group (swap with e.g. `orca run source=quest sink=sim`).
defaults:
  - hand: dynamixel
  - source: synthetic
  - retargeter: keyvector
  - sink: sim
  - recorder: none
  - viz: none            # a live view: foxglove (WebSocket) or rerun
  - task: null
  - platform: null      # an arm platform for sink=arm: panda, panda_bimanual, openarm
  - _self_

seed: 0

pipeline:
  rate_hz: 100          # scheduler tick rate (Hz)
  duration_s: 5.0       # stop after this long; null = run until Ctrl-C
  max_ticks: null       # or after this many ticks
  deterministic: false  # simulated clock, as fast as possible (tests, replays, batch conversion)
  realtime: false       # run the scheduler thread under SCHED_FIFO where allowed (lower jitter on busy machines)
  wake_on_input: true   # tick at once when a blocking source (camera, socket) delivers, not only on schedule
  status: true          # live status line
  output_dir: outputs   # where recorders write
  wiring: {}            # explicit edges where port types are ambiguous: {"sink.command": "retargeter.joints"}
