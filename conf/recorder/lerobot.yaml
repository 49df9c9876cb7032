# Episodes into a LeRobotDataset v3 (lerobot's own writer): 17 joints (rad), one video per task camera, task text.
# `orca record task=cube` uses this; keys: space start, →/s save, ←/r discard & redo, esc/q stop.
type: lerobot
repo_id: null            # '<user>/<name>'; null = local/orca-<task name>
root: null               # null = <pipeline.output_dir>/datasets/<name>
fps: null                # null = the task's fps
cameras: null            # null = every camera of the task
task_text: null          # null = task.text
tactile: null         # store fingertip forces as observation.tactile (15 N values); null = the task's "tactile"
num_episodes: 10
episode_time_s: 30.0
reset_time_s: 0.0
start: auto              # auto | key (wait for space before each episode)
end_on_success: true
success_hold_s: 0.5
success_key: success
discard_failures: false
keyboard: true
resume: true             # append to an existing dataset (after rolling back an interrupted save)
video: true
vcodec: libsvtav1        # libsvtav1 | h264 (hevc does not decode back)
crf: null
image_writer_threads: 4
streaming_encoding: false
raw_mcap: true           # every raw stream into <root>.raw/session-*.mcap (the mcap recorder)
min_free_mb: 100
push_to_hub: false
private: false
