# Live view in Rerun: spawn a viewer (needs a display), serve over gRPC for `rerun --connect`, or save a .rrd.
type: rerun
mode: spawn          # spawn | serve | save
path: null           # save: default <pipeline.output_dir>/orca-<time>.rrd
grpc_port: 9876      # serve: 0 = any free port (printed at start)
memory_limit: 1GiB   # serve: how much the server keeps for late viewers
jpeg_quality: 80
max_hz: 30
